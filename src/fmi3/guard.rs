//! The choke point every exported FMI 3.0 function goes through: the FMI 2.0 guard's design
//! (pointer check, state machine, panic containment, status mapping, logging) over the FMI 3.0
//! table, in the column of the interface the instance was created for. Pointer and array
//! checks are the FMI 2.0 guard's own.

use std::panic::{catch_unwind, AssertUnwindSafe};

use super::dialect::in_fmi3_terms;
use super::ffi::{fmi3Error, fmi3Instance, fmi3Status, fmi3Warning};
use super::state_machine::{allowed_in, interface_name, mask, name, Call};
use crate::fmi2::guard::{instance, panic_message};
use crate::fmi2::slave::{CallResult, Failure, Instance, Slave};

pub use crate::fmi2::guard::{contained, out, slice, slice_mut};

/// Runs `body` on the instance behind `c` if `call` is legal in its state.
///
/// # Safety
/// `c` must be null or a pointer returned by fmi3InstantiateCoSimulation or
/// fmi3InstantiateModelExchange and not yet freed (as for [`crate::fmi2::guard::instance`]).
pub unsafe fn with_instance<M: Slave, F: FnOnce(&mut Instance<M>) -> CallResult>(
    c: fmi3Instance,
    call: Call,
    function: &str,
    body: F,
) -> fmi3Status {
    // SAFETY: the caller's contract is that of `instance`.
    let Some(inst) = (unsafe { instance::<M>(c) }) else {
        // Without an instance there is no logger to tell.
        return fmi3Error;
    };
    if !allowed_in(call, inst.interface, inst.state()) {
        let interface = interface_name(inst.interface);
        let why = if mask(call, inst.interface) == 0 {
            format!("not available in {interface}")
        } else {
            format!("see the FMI 3.0 {interface} state machine")
        };
        let state = name(inst.state());
        inst.logger.log(
            fmi3Error,
            &format!("{function}: illegal call in state {state} ({why})"),
        );
        return fmi3Error;
    }
    match catch_unwind(AssertUnwindSafe(|| body(&mut *inst))) {
        Ok(Ok(status)) => {
            for w in inst.model.take_warnings() {
                inst.logger
                    .log(fmi3Warning, &format!("{function}: {}", in_fmi3_terms(&w)));
            }
            status
        }
        Ok(Err(Failure { status, message })) => {
            let message = in_fmi3_terms(&message);
            inst.logger.log(status, &format!("{function}: {message}"));
            status
        }
        Err(panic) => {
            inst.poison();
            inst.logger.log(
                fmi3Error,
                &format!(
                    "{function}: internal error ({}); the instance can now only be reset or freed",
                    in_fmi3_terms(&panic_message(&panic))
                ),
            );
            fmi3Error
        }
    }
}
