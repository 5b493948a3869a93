//! The exported FMI 2.0 functions, emitted for one model by [`export_fmi2!`](crate::export_fmi2):
//! one-to-three-line trampolines into [`super::guard`]. Each function is specified by the FMI
//! 2.0 standard; its contract is documented there.

/// Emits the 50-odd `extern "C"` fmi2* functions of FMI 2.0 Co-Simulation and Model Exchange
/// for one model type (a [`Slave`](crate::fmi2::slave::Slave); Model Exchange calls reach its
/// [`Exchange`](crate::fmi2::me::Exchange) side, if it has one), in a module `fmi2_exports`
/// re-exported where the macro is invoked. Invoke it once per shared library: each FMU binary
/// exports exactly one model's symbols.
#[macro_export]
macro_rules! export_fmi2 {
    ($model:ty) => {
        #[allow(
            non_snake_case,
            missing_docs,
            clippy::missing_safety_doc,
            unused_imports
        )]
        pub mod fmi2_exports {
            use super::*;
            use $crate::fmi2::calls::{self, *};
            use $crate::fmi2::ffi::*;
            use $crate::fmi2::guard::{contained, with_instance};
            use $crate::fmi2::me_calls::{self, PerState};
            use $crate::fmi2::state_machine::Call;
            use $crate::fmi2::value::{Kind, Value};

            type Model = $model;

            #[no_mangle]
            pub extern "C" fn fmi2GetTypesPlatform() -> *const fmi2Char {
                static_str(c"default")
            }

            #[no_mangle]
            pub extern "C" fn fmi2GetVersion() -> *const fmi2Char {
                static_str(c"2.0")
            }

            #[no_mangle]
            pub unsafe extern "C" fn fmi2Instantiate(
                name: fmi2String,
                fmu_type: fmi2Type,
                guid: fmi2String,
                resource_location: fmi2String,
                functions: *const fmi2CallbackFunctions,
                _visible: fmi2Boolean,
                logging_on: fmi2Boolean,
            ) -> fmi2Component {
                // SAFETY: the caller keeps this function's FMI 2.0 contract (valid or null
                // pointers, strings NUL-terminated); `contained` catches any panic.
                contained(std::ptr::null_mut(), || unsafe {
                    calls::instantiate::<Model>(
                        name,
                        fmu_type,
                        guid,
                        resource_location,
                        functions,
                        logging_on,
                    )
                })
            }

            #[no_mangle]
            pub unsafe extern "C" fn fmi2FreeInstance(c: fmi2Component) {
                // SAFETY: the caller keeps this function's FMI 2.0 contract (valid or null
                // pointers, strings NUL-terminated); `contained` catches any panic.
                contained((), || unsafe {
                    free_instance::<Model>(c, "fmi2FreeInstance")
                })
            }

            #[no_mangle]
            pub unsafe extern "C" fn fmi2SetDebugLogging(
                c: fmi2Component,
                on: fmi2Boolean,
                n: usize,
                categories: *const fmi2String,
            ) -> fmi2Status {
                // SAFETY: `c` is null or from fmi2Instantiate and the master passes `categories` as
                // the FMI 2.0 standard defines them for this call; `with_instance` checks `c` and
                // each callee checks its pointers.
                unsafe {
                    with_instance::<Model, _>(
                        c,
                        Call::SetDebugLogging,
                        "fmi2SetDebugLogging",
                        |i| set_debug_logging(i, on, n, categories),
                    )
                }
            }

            #[no_mangle]
            pub unsafe extern "C" fn fmi2SetupExperiment(
                c: fmi2Component,
                tolerance_defined: fmi2Boolean,
                tolerance: fmi2Real,
                start: fmi2Real,
                stop_defined: fmi2Boolean,
                stop: fmi2Real,
            ) -> fmi2Status {
                // SAFETY: `c` is null or from fmi2Instantiate (the FMI 2.0 contract);
                // `with_instance` checks it before use.
                unsafe {
                    with_instance::<Model, _>(
                        c,
                        Call::SetupExperiment,
                        "fmi2SetupExperiment",
                        |i| {
                            setup_experiment(
                                i,
                                tolerance_defined,
                                tolerance,
                                start,
                                stop_defined,
                                stop,
                            )
                        },
                    )
                }
            }

            #[no_mangle]
            pub unsafe extern "C" fn fmi2EnterInitializationMode(c: fmi2Component) -> fmi2Status {
                // SAFETY: `c` is null or from fmi2Instantiate (the FMI 2.0 contract);
                // `with_instance` checks it before use.
                unsafe {
                    with_instance::<Model, _>(
                        c,
                        Call::EnterInitializationMode,
                        "fmi2EnterInitializationMode",
                        |i| i.enter_initialization(),
                    )
                }
            }

            #[no_mangle]
            pub unsafe extern "C" fn fmi2ExitInitializationMode(c: fmi2Component) -> fmi2Status {
                // SAFETY: `c` is null or from fmi2Instantiate (the FMI 2.0 contract);
                // `with_instance` checks it before use.
                unsafe {
                    with_instance::<Model, _>(
                        c,
                        Call::ExitInitializationMode,
                        "fmi2ExitInitializationMode",
                        |i| i.exit_initialization(),
                    )
                }
            }

            #[no_mangle]
            pub unsafe extern "C" fn fmi2Terminate(c: fmi2Component) -> fmi2Status {
                // SAFETY: `c` is null or from fmi2Instantiate (the FMI 2.0 contract);
                // `with_instance` checks it before use.
                unsafe {
                    with_instance::<Model, _>(c, Call::Terminate, "fmi2Terminate", |i| {
                        i.terminate()
                    })
                }
            }

            #[no_mangle]
            pub unsafe extern "C" fn fmi2Reset(c: fmi2Component) -> fmi2Status {
                // SAFETY: `c` is null or from fmi2Instantiate (the FMI 2.0 contract);
                // `with_instance` checks it before use.
                unsafe { with_instance::<Model, _>(c, Call::Reset, "fmi2Reset", |i| i.reset()) }
            }

            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetReal(
                c: fmi2Component,
                vr: *const fmi2ValueReference,
                n: usize,
                value: *mut fmi2Real,
            ) -> fmi2Status {
                // SAFETY: `c` is null or from fmi2Instantiate and the master passes `vr`, `value`
                // as the FMI 2.0 standard defines them for this call; `with_instance` checks `c`
                // and each callee checks its pointers.
                unsafe {
                    with_instance::<Model, _>(c, Call::Get, "fmi2GetReal", |i| {
                        get(i, Kind::Real, vr, n, value, real_of)
                    })
                }
            }

            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetInteger(
                c: fmi2Component,
                vr: *const fmi2ValueReference,
                n: usize,
                value: *mut fmi2Integer,
            ) -> fmi2Status {
                // SAFETY: `c` is null or from fmi2Instantiate and the master passes `vr`, `value`
                // as the FMI 2.0 standard defines them for this call; `with_instance` checks `c`
                // and each callee checks its pointers.
                unsafe {
                    with_instance::<Model, _>(c, Call::Get, "fmi2GetInteger", |i| {
                        get(i, Kind::Integer, vr, n, value, integer_of)
                    })
                }
            }

            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetBoolean(
                c: fmi2Component,
                vr: *const fmi2ValueReference,
                n: usize,
                value: *mut fmi2Boolean,
            ) -> fmi2Status {
                // SAFETY: `c` is null or from fmi2Instantiate and the master passes `vr`, `value`
                // as the FMI 2.0 standard defines them for this call; `with_instance` checks `c`
                // and each callee checks its pointers.
                unsafe {
                    with_instance::<Model, _>(c, Call::Get, "fmi2GetBoolean", |i| {
                        get(i, Kind::Boolean, vr, n, value, boolean_of)
                    })
                }
            }

            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetString(
                c: fmi2Component,
                vr: *const fmi2ValueReference,
                n: usize,
                value: *mut fmi2String,
            ) -> fmi2Status {
                // SAFETY: `c` is null or from fmi2Instantiate and the master passes `vr`, `_value`
                // as the FMI 2.0 standard defines them for this call; `with_instance` checks `c`
                // and each callee checks its pointers.
                unsafe {
                    with_instance::<Model, _>(c, Call::Get, "fmi2GetString", |i| {
                        get_strings(i, vr, n, value)
                    })
                }
            }

            #[no_mangle]
            pub unsafe extern "C" fn fmi2SetReal(
                c: fmi2Component,
                vr: *const fmi2ValueReference,
                n: usize,
                value: *const fmi2Real,
            ) -> fmi2Status {
                // SAFETY: `c` is null or from fmi2Instantiate and the master passes `vr`, `value`
                // as the FMI 2.0 standard defines them for this call; `with_instance` checks `c`
                // and each callee checks its pointers.
                unsafe {
                    with_instance::<Model, _>(c, Call::SetInput, "fmi2SetReal", |i| {
                        set(i, Kind::Real, vr, n, value, Value::Real)
                    })
                }
            }

            #[no_mangle]
            pub unsafe extern "C" fn fmi2SetInteger(
                c: fmi2Component,
                vr: *const fmi2ValueReference,
                n: usize,
                value: *const fmi2Integer,
            ) -> fmi2Status {
                // SAFETY: `c` is null or from fmi2Instantiate and the master passes `vr`, `value`
                // as the FMI 2.0 standard defines them for this call; `with_instance` checks `c`
                // and each callee checks its pointers.
                unsafe {
                    with_instance::<Model, _>(c, Call::SetDiscrete, "fmi2SetInteger", |i| {
                        set(i, Kind::Integer, vr, n, value, Value::Integer)
                    })
                }
            }

            #[no_mangle]
            pub unsafe extern "C" fn fmi2SetBoolean(
                c: fmi2Component,
                vr: *const fmi2ValueReference,
                n: usize,
                value: *const fmi2Boolean,
            ) -> fmi2Status {
                // SAFETY: `c` is null or from fmi2Instantiate and the master passes `vr`, `value`
                // as the FMI 2.0 standard defines them for this call; `with_instance` checks `c`
                // and each callee checks its pointers.
                unsafe {
                    with_instance::<Model, _>(c, Call::SetDiscrete, "fmi2SetBoolean", |i| {
                        set(i, Kind::Boolean, vr, n, value, |b| {
                            Value::Boolean(b != fmi2False)
                        })
                    })
                }
            }

            #[no_mangle]
            pub unsafe extern "C" fn fmi2SetString(
                c: fmi2Component,
                vr: *const fmi2ValueReference,
                n: usize,
                value: *const fmi2String,
            ) -> fmi2Status {
                // SAFETY: `c` is null or from fmi2Instantiate and the master passes `vr`, `_value`
                // as the FMI 2.0 standard defines them for this call; `with_instance` checks `c`
                // and each callee checks its pointers.
                unsafe {
                    with_instance::<Model, _>(c, Call::SetDiscrete, "fmi2SetString", |i| {
                        set_strings(i, vr, n, value)
                    })
                }
            }

            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetFMUstate(
                c: fmi2Component,
                state: *mut fmi2FMUstate,
            ) -> fmi2Status {
                // SAFETY: `c` is null or from fmi2Instantiate and the master passes `state` as the
                // FMI 2.0 standard defines them for this call; `with_instance` checks `c` and each
                // callee checks its pointers.
                unsafe {
                    with_instance::<Model, _>(c, Call::FmuState, "fmi2GetFMUstate", |i| {
                        get_state(i, state)
                    })
                }
            }

            #[no_mangle]
            pub unsafe extern "C" fn fmi2SetFMUstate(
                c: fmi2Component,
                state: fmi2FMUstate,
            ) -> fmi2Status {
                // SAFETY: `c` is null or from fmi2Instantiate (the FMI 2.0 contract);
                // `with_instance` checks it before use.
                unsafe {
                    with_instance::<Model, _>(c, Call::FmuState, "fmi2SetFMUstate", |i| {
                        set_state(i, state)
                    })
                }
            }

            #[no_mangle]
            pub unsafe extern "C" fn fmi2FreeFMUstate(
                c: fmi2Component,
                state: *mut fmi2FMUstate,
            ) -> fmi2Status {
                // SAFETY: `c` is null or from fmi2Instantiate and the master passes `state` as the
                // FMI 2.0 standard defines them for this call; `with_instance` checks `c` and each
                // callee checks its pointers.
                unsafe {
                    with_instance::<Model, _>(c, Call::FmuState, "fmi2FreeFMUstate", |_| {
                        free_state::<Model>(state)
                    })
                }
            }

            #[no_mangle]
            pub unsafe extern "C" fn fmi2SerializedFMUstateSize(
                c: fmi2Component,
                state: fmi2FMUstate,
                size: *mut usize,
            ) -> fmi2Status {
                // SAFETY: `c` is null or from fmi2Instantiate and the master passes `size` as the
                // FMI 2.0 standard defines them for this call; `with_instance` checks `c` and each
                // callee checks its pointers.
                unsafe {
                    with_instance::<Model, _>(
                        c,
                        Call::FmuState,
                        "fmi2SerializedFMUstateSize",
                        |_| serialized_size::<Model>(state, size),
                    )
                }
            }

            #[no_mangle]
            pub unsafe extern "C" fn fmi2SerializeFMUstate(
                c: fmi2Component,
                state: fmi2FMUstate,
                bytes: *mut fmi2Byte,
                size: usize,
            ) -> fmi2Status {
                // SAFETY: `c` is null or from fmi2Instantiate and the master passes `bytes` as the
                // FMI 2.0 standard defines them for this call; `with_instance` checks `c` and each
                // callee checks its pointers.
                unsafe {
                    with_instance::<Model, _>(c, Call::FmuState, "fmi2SerializeFMUstate", |_| {
                        serialize_state::<Model>(state, bytes, size)
                    })
                }
            }

            #[no_mangle]
            pub unsafe extern "C" fn fmi2DeSerializeFMUstate(
                c: fmi2Component,
                bytes: *const fmi2Byte,
                size: usize,
                state: *mut fmi2FMUstate,
            ) -> fmi2Status {
                // SAFETY: `c` is null or from fmi2Instantiate and the master passes `bytes`,
                // `state` as the FMI 2.0 standard defines them for this call; `with_instance`
                // checks `c` and each callee checks its pointers.
                unsafe {
                    with_instance::<Model, _>(c, Call::FmuState, "fmi2DeSerializeFMUstate", |_| {
                        deserialize_state::<Model>(bytes, size, state)
                    })
                }
            }

            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetDirectionalDerivative(
                c: fmi2Component,
                unknowns: *const fmi2ValueReference,
                n_unknowns: usize,
                knowns: *const fmi2ValueReference,
                n_knowns: usize,
                dv_known: *const fmi2Real,
                dv_unknown: *mut fmi2Real,
            ) -> fmi2Status {
                // SAFETY: `c` is null or from fmi2Instantiate and the master passes `unknowns`,
                // `knowns`, `dv_known`, `dv_unknown` as the FMI 2.0 standard defines them for
                // this call; `with_instance` checks `c` and each callee checks its pointers.
                unsafe {
                    with_instance::<Model, _>(
                        c,
                        Call::DirectionalDerivative,
                        "fmi2GetDirectionalDerivative",
                        |i| {
                            me_calls::directional_derivative(
                                i, unknowns, n_unknowns, knowns, n_knowns, dv_known, dv_unknown,
                            )
                        },
                    )
                }
            }

            #[no_mangle]
            pub unsafe extern "C" fn fmi2SetRealInputDerivatives(
                c: fmi2Component,
                vr: *const fmi2ValueReference,
                n: usize,
                order: *const fmi2Integer,
                value: *const fmi2Real,
            ) -> fmi2Status {
                // SAFETY: `c` is null or from fmi2Instantiate and the master passes `vr`, `order`,
                // `value` as the FMI 2.0 standard defines them for this call; `with_instance`
                // checks `c` and each callee checks its pointers.
                unsafe {
                    with_instance::<Model, _>(
                        c,
                        Call::SetRealInputDerivatives,
                        "fmi2SetRealInputDerivatives",
                        |i| set_input_derivatives(i, vr, n, order, value),
                    )
                }
            }

            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetRealOutputDerivatives(
                c: fmi2Component,
                _vr: *const fmi2ValueReference,
                _n: usize,
                _order: *const fmi2Integer,
                _value: *mut fmi2Real,
            ) -> fmi2Status {
                // SAFETY: `c` is null or from fmi2Instantiate and the master passes `_vr`,
                // `_order`, `_value` as the FMI 2.0 standard defines them for this call;
                // `with_instance` checks `c` and each callee checks its pointers.
                unsafe {
                    with_instance::<Model, _>(
                        c,
                        Call::GetRealOutputDerivatives,
                        "fmi2GetRealOutputDerivatives",
                        |_| unsupported("output derivatives (maxOutputDerivativeOrder = 0)"),
                    )
                }
            }

            #[no_mangle]
            pub unsafe extern "C" fn fmi2DoStep(
                c: fmi2Component,
                current: fmi2Real,
                step: fmi2Real,
                _no_set_prior: fmi2Boolean,
            ) -> fmi2Status {
                // SAFETY: `c` is null or from fmi2Instantiate (the FMI 2.0 contract);
                // `with_instance` checks it before use.
                unsafe {
                    with_instance::<Model, _>(c, Call::DoStep, "fmi2DoStep", |i| {
                        do_step(i, current, step)
                    })
                }
            }

            #[no_mangle]
            pub unsafe extern "C" fn fmi2CancelStep(c: fmi2Component) -> fmi2Status {
                // SAFETY: `c` is null or from fmi2Instantiate (the FMI 2.0 contract);
                // `with_instance` checks it before use.
                unsafe {
                    with_instance::<Model, _>(c, Call::CancelStep, "fmi2CancelStep", |_| {
                        unsupported("fmi2CancelStep (steps are synchronous)")
                    })
                }
            }

            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetStatus(
                c: fmi2Component,
                kind: fmi2StatusKind,
                value: *mut fmi2Status,
            ) -> fmi2Status {
                // SAFETY: `c` is null or from fmi2Instantiate and the master passes `value` as the
                // FMI 2.0 standard defines them for this call; `with_instance` checks `c` and each
                // callee checks its pointers.
                unsafe {
                    with_instance::<Model, _>(c, Call::Status, "fmi2GetStatus", |_| {
                        status(value, (kind == fmi2DoStepStatus).then_some(fmi2OK), kind)
                    })
                }
            }

            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetRealStatus(
                c: fmi2Component,
                kind: fmi2StatusKind,
                value: *mut fmi2Real,
            ) -> fmi2Status {
                // SAFETY: `c` is null or from fmi2Instantiate and the master passes `value` as the
                // FMI 2.0 standard defines them for this call; `with_instance` checks `c` and each
                // callee checks its pointers.
                unsafe {
                    with_instance::<Model, _>(c, Call::Status, "fmi2GetRealStatus", |i| {
                        status(
                            value,
                            (kind == fmi2LastSuccessfulTime).then(|| i.time()),
                            kind,
                        )
                    })
                }
            }

            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetIntegerStatus(
                c: fmi2Component,
                kind: fmi2StatusKind,
                value: *mut fmi2Integer,
            ) -> fmi2Status {
                // SAFETY: `c` is null or from fmi2Instantiate and the master passes `value` as the
                // FMI 2.0 standard defines them for this call; `with_instance` checks `c` and each
                // callee checks its pointers.
                unsafe {
                    with_instance::<Model, _>(c, Call::Status, "fmi2GetIntegerStatus", |_| {
                        status(value, None, kind)
                    })
                }
            }

            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetBooleanStatus(
                c: fmi2Component,
                kind: fmi2StatusKind,
                value: *mut fmi2Boolean,
            ) -> fmi2Status {
                // SAFETY: `c` is null or from fmi2Instantiate and the master passes `value` as the
                // FMI 2.0 standard defines them for this call; `with_instance` checks `c` and each
                // callee checks its pointers.
                unsafe {
                    with_instance::<Model, _>(c, Call::Status, "fmi2GetBooleanStatus", |_| {
                        status(value, (kind == fmi2Terminated).then_some(fmi2False), kind)
                    })
                }
            }

            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetStringStatus(
                c: fmi2Component,
                kind: fmi2StatusKind,
                value: *mut fmi2String,
            ) -> fmi2Status {
                // SAFETY: `c` is null or from fmi2Instantiate and the master passes `value` as the
                // FMI 2.0 standard defines them for this call; `with_instance` checks `c` and each
                // callee checks its pointers.
                unsafe {
                    with_instance::<Model, _>(c, Call::Status, "fmi2GetStringStatus", |_| {
                        status(
                            value,
                            (kind == fmi2PendingStatus).then_some(c"".as_ptr()),
                            kind,
                        )
                    })
                }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2EnterEventMode(c: fmi2Component) -> fmi2Status {
                // SAFETY: `c` is null or from fmi2Instantiate (the FMI 2.0 contract);
                // `with_instance` checks it before use.
                unsafe {
                    with_instance::<Model, _>(c, Call::EnterEventMode, "fmi2EnterEventMode", |i| {
                        me_calls::enter_event_mode(i)
                    })
                }
            }

            #[no_mangle]
            pub unsafe extern "C" fn fmi2NewDiscreteStates(
                c: fmi2Component,
                info: *mut fmi2EventInfo,
            ) -> fmi2Status {
                // SAFETY: `c` is null or from fmi2Instantiate and the master passes `info` as the
                // FMI 2.0 standard defines it for this call; `with_instance` checks `c` and the
                // callee checks `info`.
                unsafe {
                    with_instance::<Model, _>(
                        c,
                        Call::NewDiscreteStates,
                        "fmi2NewDiscreteStates",
                        |i| me_calls::new_discrete_states(i, info),
                    )
                }
            }

            #[no_mangle]
            pub unsafe extern "C" fn fmi2EnterContinuousTimeMode(c: fmi2Component) -> fmi2Status {
                // SAFETY: `c` is null or from fmi2Instantiate (the FMI 2.0 contract);
                // `with_instance` checks it before use.
                unsafe {
                    with_instance::<Model, _>(
                        c,
                        Call::EnterContinuousTimeMode,
                        "fmi2EnterContinuousTimeMode",
                        |i| me_calls::enter_continuous_time_mode(i),
                    )
                }
            }

            #[no_mangle]
            pub unsafe extern "C" fn fmi2CompletedIntegratorStep(
                c: fmi2Component,
                _no_set_prior: fmi2Boolean,
                enter_event: *mut fmi2Boolean,
                terminate: *mut fmi2Boolean,
            ) -> fmi2Status {
                // SAFETY: `c` is null or from fmi2Instantiate and the master passes
                // `enter_event`, `terminate` as the FMI 2.0 standard defines them for this call;
                // `with_instance` checks `c` and the callee checks its pointers.
                unsafe {
                    with_instance::<Model, _>(
                        c,
                        Call::CompletedIntegratorStep,
                        "fmi2CompletedIntegratorStep",
                        |i| me_calls::completed_integrator_step(i, enter_event, terminate),
                    )
                }
            }

            #[no_mangle]
            pub unsafe extern "C" fn fmi2SetTime(c: fmi2Component, time: fmi2Real) -> fmi2Status {
                // SAFETY: `c` is null or from fmi2Instantiate (the FMI 2.0 contract);
                // `with_instance` checks it before use.
                unsafe {
                    with_instance::<Model, _>(c, Call::SetTime, "fmi2SetTime", |i| {
                        me_calls::set_time(i, time)
                    })
                }
            }

            #[no_mangle]
            pub unsafe extern "C" fn fmi2SetContinuousStates(
                c: fmi2Component,
                x: *const fmi2Real,
                nx: usize,
            ) -> fmi2Status {
                // SAFETY: `c` is null or from fmi2Instantiate and the master passes `x` as the
                // FMI 2.0 standard defines it for this call; `with_instance` checks `c` and the
                // callee checks `x` and `nx`.
                unsafe {
                    with_instance::<Model, _>(
                        c,
                        Call::SetContinuousStates,
                        "fmi2SetContinuousStates",
                        |i| me_calls::set_continuous_states(i, x, nx),
                    )
                }
            }

            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetDerivatives(
                c: fmi2Component,
                dx: *mut fmi2Real,
                nx: usize,
            ) -> fmi2Status {
                // SAFETY: `c` is null or from fmi2Instantiate and the master passes `dx` as the
                // FMI 2.0 standard defines it for this call; `with_instance` checks `c` and the
                // callee checks `dx` and `nx`.
                unsafe {
                    with_instance::<Model, _>(c, Call::GetDerivatives, "fmi2GetDerivatives", |i| {
                        me_calls::get_per_state(i, PerState::Derivatives, dx, nx)
                    })
                }
            }

            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetEventIndicators(
                c: fmi2Component,
                z: *mut fmi2Real,
                ni: usize,
            ) -> fmi2Status {
                // SAFETY: `c` is null or from fmi2Instantiate and the master passes `z` as the
                // FMI 2.0 standard defines it for this call; `with_instance` checks `c` and the
                // callee checks `z` and `ni`.
                unsafe {
                    with_instance::<Model, _>(
                        c,
                        Call::GetEventIndicators,
                        "fmi2GetEventIndicators",
                        |i| me_calls::get_event_indicators(i, z, ni),
                    )
                }
            }

            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetContinuousStates(
                c: fmi2Component,
                x: *mut fmi2Real,
                nx: usize,
            ) -> fmi2Status {
                // SAFETY: `c` is null or from fmi2Instantiate and the master passes `x` as the
                // FMI 2.0 standard defines it for this call; `with_instance` checks `c` and the
                // callee checks `x` and `nx`.
                unsafe {
                    with_instance::<Model, _>(
                        c,
                        Call::GetContinuousStates,
                        "fmi2GetContinuousStates",
                        |i| me_calls::get_per_state(i, PerState::States, x, nx),
                    )
                }
            }

            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetNominalsOfContinuousStates(
                c: fmi2Component,
                nominals: *mut fmi2Real,
                nx: usize,
            ) -> fmi2Status {
                // SAFETY: `c` is null or from fmi2Instantiate and the master passes `nominals` as
                // the FMI 2.0 standard defines it for this call; `with_instance` checks `c` and
                // the callee checks `nominals` and `nx`.
                unsafe {
                    with_instance::<Model, _>(
                        c,
                        Call::GetNominals,
                        "fmi2GetNominalsOfContinuousStates",
                        |i| me_calls::get_per_state(i, PerState::Nominals, nominals, nx),
                    )
                }
            }
        }
        pub use fmi2_exports::*;
    };
}

#[cfg(feature = "scooter-abi")]
crate::export_fmi2!(crate::fmi2::instance::Scooter);
