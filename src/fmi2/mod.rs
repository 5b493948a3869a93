//! FMI 2.0 Co-Simulation and Model Exchange plumbing, generic over a model ([`slave::Slave`],
//! [`me::Exchange`]): the C ABI emitted per shared library by
//! [`export_fmi2!`](crate::export_fmi2), one guard, the state machine, the logger and the
//! modelDescription generator. The scooter's variable table and its
//! adapter (`variables`, `instance`, `serialize`, `model_description`, `documentation`) are
//! the one model compiled into this crate's own library.

// Names follow the C standard (fmi2OK, fmi2Error, ...).
#![allow(non_upper_case_globals)]
// Every unsafe operation in an unsafe function is in its own block with its own SAFETY line.
#![deny(unsafe_op_in_unsafe_fn)]

pub mod abi;
pub mod calls;
pub mod clock;
pub mod csv_table;
pub mod description;
pub mod documentation;
pub mod ffi;
pub mod framing;
pub mod guard;
pub mod instance;
pub mod logging;
pub mod markdown;
pub mod me;
pub mod me_calls;
pub mod model_description;
pub mod serialize;
pub mod slave;
pub mod state_machine;
pub mod table;
pub mod value;
pub mod variables;
pub mod wording;
