//! FMI 2.0 Co-Simulation plumbing: the C ABI, one guard, the state machine, the variable table
//! and the modelDescription generator. Knows nothing of the physics beyond the variable table.

// Names follow the C standard (fmi2OK, fmi2Error, ...).
#![allow(non_upper_case_globals)]
// Every unsafe operation in an unsafe function is in its own block with its own SAFETY line.
#![deny(unsafe_op_in_unsafe_fn)]

pub mod abi;
pub mod calls;
pub mod documentation;
pub mod ffi;
pub mod guard;
pub mod instance;
pub mod logging;
pub mod model_description;
pub mod serialize;
pub mod state_machine;
pub mod variables;
