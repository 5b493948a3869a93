//! The scooter as a continuous system for an outside integrator (FMI Model Exchange): the
//! state vector, its derivatives in the current contact mode, the exact Jacobian, the
//! contact forces as event indicators, and the ride around them. Knows nothing of FMI.
//!
//! State layout ([`states`]): the coupled state of the plant (mechanics, then the weighting
//! filters), per ISO channel the integrals of `a_w^2` and `a_w^4`, then the distance.

mod clock;
mod derivatives;
mod events;
mod hands;
mod jacobian;
mod ride;
pub mod states;
mod window;

pub use clock::SampleClock;
pub use derivatives::{Drive, Rhs};
pub use events::{indicators, mode_at_event, EVENT_INDICATORS};
pub use jacobian::{Known, RoadPartials};
pub use ride::{ContinuousRide, EventUpdate};
pub use states::{nominals, StateVector, ACCEL_FILTER, DISTANCE, INT2, INT4, PLANT_STATES, STATES};
pub use window::RunningWindow;
