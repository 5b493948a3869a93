//! Pure physics: parameters, the linear scooter dynamics, its exact discretisation, the ISO 8608
//! road and the ISO 2631-1 evaluation. Knows nothing of FMI.
#![forbid(unsafe_code)]

pub mod discretize;
pub mod iso2631;
pub mod metrics;
pub mod road;
pub mod weighting;
