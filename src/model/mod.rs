//! Pure physics: parameters, the linear scooter dynamics, its exact discretisation, the ISO 8608
//! road, the ISO 2631-1 and ISO 5349-1 evaluation and the daily exposure. Knows nothing of FMI.
#![forbid(unsafe_code)]

pub mod contact_events;
pub mod contact_screen;
pub mod continuous;
pub mod discretize;
pub mod dynamics;
pub mod exposure;
pub mod frequency;
pub mod hand_arm;
pub mod iso2631;
pub mod layout;
pub mod limits;
pub mod metrics;
pub mod outputs;
pub mod params;
pub mod plant;
pub mod road;
pub mod road_record;
pub mod simulator;
pub mod snapshot;
pub mod step_cache;
pub mod vehicle_accel;
pub mod weighting;

pub use outputs::Outputs;
pub use params::Params;
pub use simulator::{Inputs, Simulator};
