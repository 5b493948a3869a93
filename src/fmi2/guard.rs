//! The one choke point every exported function goes through: pointer checks, the state
//! machine, panic containment, status mapping and logging.

use std::any::Any;
use std::panic::{catch_unwind, AssertUnwindSafe};

use super::ffi::{fmi2Component, fmi2Error, fmi2OK, fmi2Status, fmi2Warning};
use super::slave::{CallResult, Failure, Instance, Slave, INSTANCE_MAGIC};
use super::state_machine::{allowed_in, mask, Call};

/// The live instance behind a component pointer, if it looks like one of ours.
///
/// # Safety
/// `c` must be null or a pointer returned by fmi2Instantiate and not yet freed; a foreign or
/// freed pointer is refused only when its memory still reads as such (best effort).
pub unsafe fn instance<'a, M: Slave>(c: fmi2Component) -> Option<&'a mut Instance<M>> {
    if c.is_null() || !(c as usize).is_multiple_of(std::mem::align_of::<Instance<M>>()) {
        return None;
    }
    // Read only the leading magic word before trusting the memory as an Instance: a reference
    // to foreign bytes would already be undefined behaviour.
    let p = c as *mut Instance<M>;
    // SAFETY: `c` is non-null, aligned and (by the caller's contract) points to memory that
    // held an Instance, whose first field is the magic word; only that word is read, and the
    // memory is trusted as an Instance only when it carries the magic.
    unsafe { (std::ptr::addr_of!((*p).magic).read() == INSTANCE_MAGIC).then(|| &mut *p) }
}

/// Runs `body` on the instance behind `c` if `call` is legal in its state.
///
/// # Safety
/// As for [`instance`].
pub unsafe fn with_instance<M: Slave, F: FnOnce(&mut Instance<M>) -> CallResult>(
    c: fmi2Component,
    call: Call,
    function: &str,
    body: F,
) -> fmi2Status {
    // SAFETY: the caller's contract is that of `instance`.
    let Some(inst) = (unsafe { instance::<M>(c) }) else {
        // Without an instance there is no logger to tell.
        return fmi2Error;
    };
    if !allowed_in(call, inst.interface, inst.state()) {
        let why = if mask(call, inst.interface) == 0 {
            format!("not available in {:?}", inst.interface)
        } else {
            format!("see the FMI 2.0 {:?} state machine", inst.interface)
        };
        let why = format!(
            "{function}: illegal call in state {:?} ({why})",
            inst.state()
        );
        inst.logger.log(fmi2Error, &why);
        return fmi2Error;
    }
    let result = catch_unwind(AssertUnwindSafe(|| body(&mut *inst)));
    match result {
        Ok(Ok(status)) => {
            for w in inst.model.take_warnings() {
                inst.logger.log(fmi2Warning, &format!("{function}: {w}"));
            }
            status
        }
        Ok(Err(Failure { status, message })) => {
            inst.logger.log(status, &format!("{function}: {message}"));
            status
        }
        Err(panic) => {
            inst.poison();
            inst.logger.log(
                fmi2Error,
                &format!(
                    "{function}: internal error ({}); the instance can now only be reset or freed",
                    panic_message(&panic)
                ),
            );
            fmi2Error
        }
    }
}

/// Runs a call that needs no instance, containing any panic.
pub fn contained<T>(fallback: T, body: impl FnOnce() -> T) -> T {
    catch_unwind(AssertUnwindSafe(body)).unwrap_or(fallback)
}

/// The text of a caught panic.
pub fn panic_message(panic: &Box<dyn Any + Send>) -> String {
    if let Some(s) = panic.downcast_ref::<&str>() {
        (*s).to_string()
    } else if let Some(s) = panic.downcast_ref::<String>() {
        s.clone()
    } else {
        "panic".to_string()
    }
}

/// A slice from a C array, refusing null pointers and implausible lengths.
///
/// # Safety
/// `ptr` must point to at least `n` valid elements when it is not null.
pub unsafe fn slice<'a, T>(ptr: *const T, n: usize, what: &str) -> Result<&'a [T], Failure> {
    // SAFETY: the caller's contract is that of `slice_up_to`.
    unsafe { slice_up_to(ptr, n, MAX_ARRAY, what) }
}

/// As [`slice`], with a bound of `max` elements instead of [`MAX_ARRAY`].
///
/// # Safety
/// As for [`slice`].
pub unsafe fn slice_up_to<'a, T>(
    ptr: *const T,
    n: usize,
    max: usize,
    what: &str,
) -> Result<&'a [T], Failure> {
    if n == 0 {
        return Ok(&[]);
    }
    check_array(ptr as usize, std::mem::align_of::<T>(), n, max, what)?;
    // SAFETY: `ptr` is non-null and aligned (checked above) and points to `n` valid elements
    // (the caller's contract); `n` is bounded, so the slice fits the address space.
    Ok(unsafe { std::slice::from_raw_parts(ptr, n) })
}

/// A mutable slice from a C array, refusing null pointers and implausible lengths.
///
/// # Safety
/// `ptr` must point to at least `n` valid elements when it is not null.
pub unsafe fn slice_mut<'a, T>(ptr: *mut T, n: usize, what: &str) -> Result<&'a mut [T], Failure> {
    // SAFETY: the caller's contract is that of `slice_mut_up_to`.
    unsafe { slice_mut_up_to(ptr, n, MAX_ARRAY, what) }
}

/// As [`slice_mut`], with a bound of `max` elements instead of [`MAX_ARRAY`].
///
/// # Safety
/// As for [`slice_mut`].
pub unsafe fn slice_mut_up_to<'a, T>(
    ptr: *mut T,
    n: usize,
    max: usize,
    what: &str,
) -> Result<&'a mut [T], Failure> {
    if n == 0 {
        return Ok(&mut []);
    }
    check_array(ptr as usize, std::mem::align_of::<T>(), n, max, what)?;
    // SAFETY: as in `slice_up_to`; the master does not touch the array during the call.
    Ok(unsafe { std::slice::from_raw_parts_mut(ptr, n) })
}

/// The target of an out-pointer, refusing null and misaligned pointers.
///
/// # Safety
/// `ptr` must be null or point to a writable `T` (alignment is checked here).
pub unsafe fn out<'a, T>(ptr: *mut T, what: &str) -> Result<&'a mut T, Failure> {
    if ptr.is_null() {
        return Err(Failure::error(format!("{what} is NULL")));
    }
    check_array(ptr as usize, std::mem::align_of::<T>(), 1, 1, what)?;
    // SAFETY: `ptr` is non-null and aligned (checked above) and writable (the caller's
    // contract).
    Ok(unsafe { &mut *ptr })
}

/// Longest array any call accepts; longer is taken as a corrupt length.
pub const MAX_ARRAY: usize = 1 << 20;

fn check_array(addr: usize, align: usize, n: usize, max: usize, what: &str) -> Result<(), Failure> {
    if addr == 0 {
        return Err(Failure::error(format!(
            "{what} is NULL but {n} elements were announced"
        )));
    }
    // A misaligned pointer is a caller bug that Rust may not even read through.
    if !addr.is_multiple_of(align) {
        return Err(Failure::error(format!(
            "{what} ({addr:#x}) is not aligned to {align} bytes"
        )));
    }
    if n > max {
        return Err(Failure::error(format!(
            "{what}: {n} elements is not a plausible length (at most {max})"
        )));
    }
    Ok(())
}

/// OK when every element was OK, else the worst status seen.
pub fn worst(a: fmi2Status, b: fmi2Status) -> fmi2Status {
    if a == fmi2OK {
        b
    } else {
        a.max(b)
    }
}
