//! FMI 3.0 Co-Simulation and Model Exchange plumbing over the same models as [`crate::fmi2`]:
//! the C ABI emitted per shared library by [`export_fmi3!`](crate::export_fmi3), its guard and
//! state-machine table, and the FMI 3.0 modelDescription generator. The variable table, value
//! checks, FMU states and their serialized format, the logger's categories, the Model Exchange
//! side of a model ([`crate::fmi2::me::Exchange`]) and the physics are FMI 2.0's; only what
//! FMI 3.0 changes (types, signatures, the state machine, the XML) is here.
//! [`scooter`] is the scooter's FMI 3.0 face; its shared library is `units/escooter_fmi3`.

// Names follow the C standard (fmi3OK, fmi3Error, ...).
#![allow(non_upper_case_globals)]
// Every unsafe operation in an unsafe function is in its own block with its own SAFETY line.
#![deny(unsafe_op_in_unsafe_fn)]

pub mod abi;
pub mod calls;
pub mod description;
pub mod dialect;
pub mod ffi;
pub mod guard;
pub mod me_abi;
pub mod me_calls;
pub mod scooter;
pub mod slave;
pub mod state_machine;
