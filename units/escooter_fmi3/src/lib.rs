//! escooter_fmi3: the scooter of the escooter crate as an FMI 3.0 FMU, Co-Simulation and Model
//! Exchange. The same model, variable table, guard design and FMU-state format as the FMI 2.0
//! archive; this library exports exactly the fmi3* symbols.
#![warn(missing_docs)]

escooter::export_fmi3!(escooter::fmi2::instance::Scooter);
