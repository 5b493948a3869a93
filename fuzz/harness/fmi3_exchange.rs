//! The Model Exchange opcodes of target `fmi3_call_sequence` (program bytes from 224 on): a
//! fresh Model Exchange instance, the event and continuous-time mode calls, time, states,
//! derivatives, event indicators, nominals, the counts and the partial derivatives, with
//! fuzzed lengths, pointers and values. Each is checked against the FMI 3.0 table of the
//! instance's interface; accepted calls must set every output argument.

use super::fmi3_sequence::fmi3_exports::*;
use super::fmi3_sequence::{allowed, instantiate_of, interface_of, Machine};
use super::input::Input;
use escooter::fmi3::ffi::*;
use escooter::fmi3::scooter::token;
use escooter::fmi3::state_machine::{Call, Interface};

/// Continuous states and event indicators of the model.
const NX: usize = escooter::model::continuous::STATES;
const NZ: usize = 2;

/// An array length: the right one, none, one, one too many, or absurd.
fn length(input: &mut Input, right: usize) -> usize {
    match input.below(5) {
        0 => right,
        1 => 0,
        2 => 1,
        3 => right + 1,
        _ => usize::MAX,
    }
}

/// A writable pointer, NULL now and then.
fn maybe<T>(input: &mut Input, target: &mut T) -> *mut T {
    if input.u8() < 240 {
        target
    } else {
        std::ptr::null_mut()
    }
}

pub(super) fn step(m: &mut Machine, op: u8, input: &mut Input) {
    let c = m.c;
    match op % 11 {
        0 => {
            // A fresh Model Exchange instance (or Co-Simulation, to come back).
            let interface = if input.u8() < 200 {
                Interface::ModelExchange
            } else {
                Interface::CoSimulation
            };
            let fresh = instantiate_of(interface, token(), 0);
            assert!(!fresh.is_null(), "a {interface:?} instance");
            assert_eq!(interface_of(fresh), interface);
            unsafe { fmi3FreeInstance(m.c) };
            m.c = fresh;
        }
        1 => {
            m.checked(Call::EnterEventMode, || unsafe { fmi3EnterEventMode(c) });
        }
        2 => {
            let (mut a, mut b, mut d, mut e, mut g, mut t) = (9u8, 9u8, 9u8, 9u8, 9u8, f64::NAN);
            let pa = maybe(input, &mut a);
            let pt = maybe(input, &mut t);
            let legal = allowed(Call::UpdateDiscreteStates, c);
            let status = m.checked(Call::UpdateDiscreteStates, || unsafe {
                fmi3UpdateDiscreteStates(c, pa, &mut b, &mut d, &mut e, &mut g, pt)
            });
            if legal && !pa.is_null() && !pt.is_null() {
                assert_eq!(status, fmi3OK);
                // Every output set: no update needed, the sample clock's next tick defined.
                assert_eq!((a, b, d, g), (0, 0, 0, 1), "every output set");
                assert!(e <= 1 && t.is_finite() && t > 0.0, "every output set");
            }
        }
        3 => {
            m.checked(Call::EnterContinuousTimeMode, || unsafe {
                fmi3EnterContinuousTimeMode(c)
            });
        }
        4 => {
            let (mut event, mut stop) = (9u8, 9u8);
            let pe = maybe(input, &mut event);
            let legal = allowed(Call::CompletedIntegratorStep, c);
            let status = m.checked(Call::CompletedIntegratorStep, || unsafe {
                fmi3CompletedIntegratorStep(c, 1, pe, &mut stop)
            });
            if legal && !pe.is_null() {
                assert_eq!(status, fmi3OK);
                // An event is asked for once the time has passed a tick of the sample clock.
                assert!(event <= 1 && stop == 0, "both outputs set");
            }
        }
        5 => {
            let t = input.f64();
            m.checked(Call::SetTime, || unsafe { fmi3SetTime(c, t) });
        }
        6 => {
            // The current state nudged by a fuzzed value at a fuzzed place.
            let mut x = [0.0; NX];
            unsafe { fmi3GetContinuousStates(c, x.as_mut_ptr(), NX) };
            let (at, dx) = (input.below(NX), input.f64());
            x[at] += dx;
            let n = length(input, NX);
            let p = if n == NX + 1 {
                std::ptr::null()
            } else if n > NX + 1 {
                x[..1].as_ptr()
            } else {
                x.as_ptr()
            };
            m.checked(Call::SetContinuousStates, || unsafe {
                fmi3SetContinuousStates(c, p, n)
            });
        }
        7 => {
            let mut out = [0.0; NX + 1];
            let n = length(input, NX);
            let p = if n > NX + 1 {
                std::ptr::null_mut()
            } else {
                out.as_mut_ptr()
            };
            let which = input.below(3);
            let call = [
                Call::GetContinuousStateDerivatives,
                Call::GetContinuousStates,
                Call::GetNominals,
            ][which];
            m.checked(call, || unsafe {
                match which {
                    0 => fmi3GetContinuousStateDerivatives(c, p, n),
                    1 => fmi3GetContinuousStates(c, p, n),
                    _ => fmi3GetNominalsOfContinuousStates(c, p, n),
                }
            });
            assert!(out.iter().all(|v| !v.is_nan()) || which == 0);
        }
        8 => {
            let mut z = [0.0; NZ + 1];
            let n = length(input, NZ);
            let p = if n > NZ + 1 {
                std::ptr::null_mut()
            } else {
                z.as_mut_ptr()
            };
            m.checked(Call::GetEventIndicators, || unsafe {
                fmi3GetEventIndicators(c, p, n)
            });
        }
        9 => {
            let mut n = 99usize;
            let p = maybe(input, &mut n);
            let states = input.u8() < 128;
            let legal = allowed(Call::GetNumber, c);
            let status = m.checked(Call::GetNumber, || unsafe {
                if states {
                    fmi3GetNumberOfContinuousStates(c, p)
                } else {
                    fmi3GetNumberOfEventIndicators(c, p)
                }
            });
            if legal && !p.is_null() {
                assert_eq!(status, fmi3OK);
                assert_eq!(n, if states { NX } else { NZ });
            }
        }
        _ => {
            // Directional or adjoint derivative: fuzzed value references (often derivatives
            // and states), lengths and seeds.
            let pick = |m: &Machine, input: &mut Input| match input.below(3) {
                0 => 700 + input.below(NX) as u32,
                1 => escooter::fmi2::variables::STATE_VRS[input.below(NX)],
                _ => m.vr(input),
            };
            let unknowns = [pick(m, input), pick(m, input)];
            let knowns = [pick(m, input), pick(m, input), 2];
            let (nu, nk) = (input.below(3), input.below(4));
            let adjoint = input.bool();
            // Seed and sensitivity as long as the standard wants, or a fuzzed length (all
            // within the buffers below).
            let (seed_len, sens_len) = if adjoint { (nu, nk) } else { (nk, nu) };
            let mut fuzzed = |right: usize| {
                if input.u8() < 220 {
                    right
                } else {
                    input.below(5)
                }
            };
            let (n_seed, n_sens) = (fuzzed(seed_len), fuzzed(sens_len));
            let seed = [input.f64(), input.f64(), 1.0, 0.5];
            let mut out = [0.0; 4];
            let f = if adjoint {
                fmi3GetAdjointDerivative
            } else {
                fmi3GetDirectionalDerivative
            };
            m.checked(Call::Derivative, || unsafe {
                f(
                    c,
                    unknowns.as_ptr(),
                    nu,
                    knowns.as_ptr(),
                    nk,
                    seed.as_ptr(),
                    n_seed,
                    out.as_mut_ptr(),
                    n_sens,
                )
            });
        }
    }
}
