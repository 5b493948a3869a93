//! The exported FMI 3.0 functions, emitted for one model by [`export_fmi3!`](crate::export_fmi3):
//! one-to-three-line trampolines into [`super::guard`]. Each function is specified by the FMI
//! 3.0 standard; its contract is documented there.

/// Emits every `extern "C"` fmi3* function of the FMI 3.0 standard for one model type (a
/// [`Fmi3Slave`](crate::fmi3::slave::Fmi3Slave)), in a module `fmi3_exports` re-exported where
/// the macro is invoked: Co-Simulation and Model Exchange in full (the latter through
/// [`fmi3_model_exchange!`](crate::fmi3_model_exchange)), everything else refused with a
/// logged reason. Invoke it once per shared library.
#[macro_export]
macro_rules! export_fmi3 {
    ($model:ty) => {
        #[allow(
            non_snake_case,
            missing_docs,
            clippy::missing_safety_doc,
            clippy::too_many_arguments,
            unused_imports
        )]
        pub mod fmi3_exports {
            use super::*;
            use $crate::fmi3::calls::{self, *};
            use $crate::fmi3::ffi::*;
            use $crate::fmi3::guard::{contained, with_instance};
            use $crate::fmi3::slave::Type3;
            use $crate::fmi3::state_machine::Call;

            type Model = $model;

            #[no_mangle]
            pub extern "C" fn fmi3GetVersion() -> *const fmi3Char {
                c"3.0".as_ptr()
            }

            #[no_mangle]
            pub unsafe extern "C" fn fmi3InstantiateCoSimulation(
                name: fmi3String,
                token: fmi3String,
                resource_path: fmi3String,
                _visible: fmi3Boolean,
                logging_on: fmi3Boolean,
                event_mode_used: fmi3Boolean,
                _early_return_allowed: fmi3Boolean,
                _required_intermediate: *const fmi3ValueReference,
                n_required_intermediate: usize,
                environment: fmi3InstanceEnvironment,
                log_message: fmi3LogMessageCallback,
                _intermediate_update: fmi3IntermediateUpdateCallback,
            ) -> fmi3Instance {
                // SAFETY: the caller keeps this function's FMI 3.0 contract (valid or null
                // pointers, strings NUL-terminated); `contained` catches any panic.
                contained(std::ptr::null_mut(), || unsafe {
                    calls::instantiate::<Model>(
                        name,
                        token,
                        resource_path,
                        event_mode_used != 0,
                        n_required_intermediate,
                        environment,
                        log_message,
                        logging_on != 0,
                    )
                })
            }

            #[no_mangle]
            pub unsafe extern "C" fn fmi3InstantiateScheduledExecution(
                name: fmi3String,
                _token: fmi3String,
                _resource_path: fmi3String,
                _visible: fmi3Boolean,
                _logging_on: fmi3Boolean,
                environment: fmi3InstanceEnvironment,
                log_message: fmi3LogMessageCallback,
                _clock_update: fmi3ClockUpdateCallback,
                _lock: fmi3LockPreemptionCallback,
                _unlock: fmi3UnlockPreemptionCallback,
            ) -> fmi3Instance {
                // SAFETY: as for fmi3InstantiateCoSimulation.
                contained(std::ptr::null_mut(), || unsafe {
                    refuse_instantiation::<Model>(
                        "fmi3InstantiateScheduledExecution",
                        name,
                        environment,
                        log_message,
                    )
                })
            }

            #[no_mangle]
            pub unsafe extern "C" fn fmi3FreeInstance(instance: fmi3Instance) {
                // SAFETY: `instance` is null or from an fmi3Instantiate function (FMI 3.0); the
                // FMI 2.0 body checks it; `contained` catches any panic.
                contained((), || unsafe {
                    $crate::fmi2::calls::free_instance::<Model>(instance, "fmi3FreeInstance")
                })
            }

            #[no_mangle]
            pub unsafe extern "C" fn fmi3SetDebugLogging(
                instance: fmi3Instance,
                on: fmi3Boolean,
                n: usize,
                categories: *const fmi3String,
            ) -> fmi3Status {
                // SAFETY: `instance` is null or from an fmi3Instantiate function and the master
                // passes the arrays as FMI 3.0 defines them; `with_instance` checks `instance`
                // and each callee checks its pointers. So for every call below (and in
                // `fmi3_model_exchange!`).
                unsafe {
                    with_instance::<Model, _>(
                        instance,
                        Call::SetDebugLogging,
                        "fmi3SetDebugLogging",
                        |i| set_debug_logging(i, on, n, categories),
                    )
                }
            }

            #[no_mangle]
            pub unsafe extern "C" fn fmi3EnterInitializationMode(
                instance: fmi3Instance,
                _tolerance_defined: fmi3Boolean,
                _tolerance: fmi3Float64,
                start: fmi3Float64,
                stop_defined: fmi3Boolean,
                stop: fmi3Float64,
            ) -> fmi3Status {
                // SAFETY: see fmi3SetDebugLogging.
                unsafe {
                    with_instance::<Model, _>(
                        instance,
                        Call::EnterInitializationMode,
                        "fmi3EnterInitializationMode",
                        |i| enter_initialization(i, start, stop_defined != 0, stop),
                    )
                }
            }

            #[no_mangle]
            pub unsafe extern "C" fn fmi3ExitInitializationMode(
                instance: fmi3Instance,
            ) -> fmi3Status {
                // SAFETY: see fmi3SetDebugLogging.
                unsafe {
                    with_instance::<Model, _>(
                        instance,
                        Call::ExitInitializationMode,
                        "fmi3ExitInitializationMode",
                        |i| i.exit_initialization(),
                    )
                }
            }

            #[no_mangle]
            pub unsafe extern "C" fn fmi3Terminate(instance: fmi3Instance) -> fmi3Status {
                // SAFETY: see fmi3SetDebugLogging.
                unsafe {
                    with_instance::<Model, _>(instance, Call::Terminate, "fmi3Terminate", |i| {
                        i.terminate()
                    })
                }
            }

            #[no_mangle]
            pub unsafe extern "C" fn fmi3Reset(instance: fmi3Instance) -> fmi3Status {
                // SAFETY: see fmi3SetDebugLogging.
                unsafe {
                    with_instance::<Model, _>(instance, Call::Reset, "fmi3Reset", |i| i.reset())
                }
            }

            $crate::fmi3_get_set! {
                fmi3GetFloat64, fmi3SetFloat64, Set, fmi3Float64, Float64, float64_of, float64;
                fmi3GetInt32, fmi3SetInt32, SetDiscrete, fmi3Int32, Int32, int32_of, int32;
                fmi3GetInt64, fmi3SetInt64, SetDiscrete, fmi3Int64, Enumeration, int64_of, int64;
                fmi3GetBoolean, fmi3SetBoolean, SetDiscrete, fmi3Boolean, Boolean, boolean_of,
                    boolean;
            }

            #[no_mangle]
            pub unsafe extern "C" fn fmi3GetString(
                instance: fmi3Instance,
                vr: *const fmi3ValueReference,
                n_vr: usize,
                values: *mut fmi3String,
                n_values: usize,
            ) -> fmi3Status {
                // SAFETY: see fmi3SetDebugLogging.
                unsafe {
                    with_instance::<Model, _>(instance, Call::Get, "fmi3GetString", |i| {
                        get_strings(i, vr, n_vr, values, n_values)
                    })
                }
            }

            #[no_mangle]
            pub unsafe extern "C" fn fmi3SetString(
                instance: fmi3Instance,
                vr: *const fmi3ValueReference,
                n_vr: usize,
                values: *const fmi3String,
                n_values: usize,
            ) -> fmi3Status {
                // SAFETY: see fmi3SetDebugLogging.
                unsafe {
                    with_instance::<Model, _>(instance, Call::SetDiscrete, "fmi3SetString", |i| {
                        set_strings(i, vr, n_vr, values, n_values)
                    })
                }
            }

            $crate::fmi3_no_such_type! {
                Get: fmi3GetFloat32(_v: *mut fmi3Float32, _n: usize) => "Float32";
                Get: fmi3GetInt8(_v: *mut fmi3Int8, _n: usize) => "Int8";
                Get: fmi3GetUInt8(_v: *mut fmi3UInt8, _n: usize) => "UInt8";
                Get: fmi3GetInt16(_v: *mut fmi3Int16, _n: usize) => "Int16";
                Get: fmi3GetUInt16(_v: *mut fmi3UInt16, _n: usize) => "UInt16";
                Get: fmi3GetUInt32(_v: *mut fmi3UInt32, _n: usize) => "UInt32";
                Get: fmi3GetUInt64(_v: *mut fmi3UInt64, _n: usize) => "UInt64";
                Get: fmi3GetBinary(_s: *mut usize, _v: *mut fmi3Binary, _n: usize) => "Binary";
                Set: fmi3SetFloat32(_v: *const fmi3Float32, _n: usize) => "Float32";
                SetDiscrete: fmi3SetInt8(_v: *const fmi3Int8, _n: usize) => "Int8";
                SetDiscrete: fmi3SetUInt8(_v: *const fmi3UInt8, _n: usize) => "UInt8";
                SetDiscrete: fmi3SetInt16(_v: *const fmi3Int16, _n: usize) => "Int16";
                SetDiscrete: fmi3SetUInt16(_v: *const fmi3UInt16, _n: usize) => "UInt16";
                SetDiscrete: fmi3SetUInt32(_v: *const fmi3UInt32, _n: usize) => "UInt32";
                SetDiscrete: fmi3SetUInt64(_v: *const fmi3UInt64, _n: usize) => "UInt64";
                SetDiscrete: fmi3SetBinary(_s: *const usize, _v: *const fmi3Binary, _n: usize)
                    => "Binary";
            }

            #[no_mangle]
            pub unsafe extern "C" fn fmi3GetFMUState(
                instance: fmi3Instance,
                state: *mut fmi3FMUState,
            ) -> fmi3Status {
                // SAFETY: see fmi3SetDebugLogging.
                unsafe {
                    with_instance::<Model, _>(instance, Call::FmuState, "fmi3GetFMUState", |i| {
                        $crate::fmi2::calls::get_state(i, state)
                    })
                }
            }

            #[no_mangle]
            pub unsafe extern "C" fn fmi3SetFMUState(
                instance: fmi3Instance,
                state: fmi3FMUState,
            ) -> fmi3Status {
                // SAFETY: see fmi3SetDebugLogging.
                unsafe {
                    with_instance::<Model, _>(instance, Call::FmuState, "fmi3SetFMUState", |i| {
                        $crate::fmi2::calls::set_state(i, state)
                    })
                }
            }

            #[no_mangle]
            pub unsafe extern "C" fn fmi3FreeFMUState(
                instance: fmi3Instance,
                state: *mut fmi3FMUState,
            ) -> fmi3Status {
                // SAFETY: see fmi3SetDebugLogging.
                unsafe {
                    with_instance::<Model, _>(instance, Call::FmuState, "fmi3FreeFMUState", |_| {
                        $crate::fmi2::calls::free_state::<Model>(state)
                    })
                }
            }

            #[no_mangle]
            pub unsafe extern "C" fn fmi3SerializedFMUStateSize(
                instance: fmi3Instance,
                state: fmi3FMUState,
                size: *mut usize,
            ) -> fmi3Status {
                // SAFETY: see fmi3SetDebugLogging.
                unsafe {
                    with_instance::<Model, _>(
                        instance,
                        Call::FmuState,
                        "fmi3SerializedFMUStateSize",
                        |_| $crate::fmi2::calls::serialized_size::<Model>(state, size),
                    )
                }
            }

            #[no_mangle]
            pub unsafe extern "C" fn fmi3SerializeFMUState(
                instance: fmi3Instance,
                state: fmi3FMUState,
                bytes: *mut fmi3Byte,
                size: usize,
            ) -> fmi3Status {
                // SAFETY: see fmi3SetDebugLogging; fmi3Byte and fmi2Byte are both one byte.
                unsafe {
                    with_instance::<Model, _>(
                        instance,
                        Call::FmuState,
                        "fmi3SerializeFMUState",
                        |_| {
                            $crate::fmi2::calls::serialize_state::<Model>(state, bytes.cast(), size)
                        },
                    )
                }
            }

            #[no_mangle]
            pub unsafe extern "C" fn fmi3DeserializeFMUState(
                instance: fmi3Instance,
                bytes: *const fmi3Byte,
                size: usize,
                state: *mut fmi3FMUState,
            ) -> fmi3Status {
                // SAFETY: see fmi3SerializeFMUState.
                unsafe {
                    with_instance::<Model, _>(
                        instance,
                        Call::FmuState,
                        "fmi3DeserializeFMUState",
                        |_| {
                            $crate::fmi2::calls::deserialize_state::<Model>(
                                bytes.cast(),
                                size,
                                state,
                            )
                        },
                    )
                }
            }

            #[no_mangle]
            pub unsafe extern "C" fn fmi3DoStep(
                instance: fmi3Instance,
                current: fmi3Float64,
                step: fmi3Float64,
                _no_set_prior: fmi3Boolean,
                event_handling_needed: *mut fmi3Boolean,
                terminate_simulation: *mut fmi3Boolean,
                early_return: *mut fmi3Boolean,
                last_successful_time: *mut fmi3Float64,
            ) -> fmi3Status {
                // SAFETY: see fmi3SetDebugLogging.
                unsafe {
                    with_instance::<Model, _>(instance, Call::DoStep, "fmi3DoStep", |i| {
                        do_step(
                            i,
                            current,
                            step,
                            event_handling_needed,
                            terminate_simulation,
                            early_return,
                            last_successful_time,
                        )
                    })
                }
            }

            $crate::fmi3_refused! {
                EnterStepMode: fmi3EnterStepMode()
                    => "fmi3EnterStepMode (no Event Mode in Co-Simulation)";
                ExitConfigurationMode: fmi3ExitConfigurationMode()
                    => "fmi3ExitConfigurationMode (no configuration mode)";
                Unsupported: fmi3EnterConfigurationMode()
                    => "Configuration Mode (the FMU has no structural parameters)";
                Unsupported: fmi3GetNumberOfVariableDependencies(_vr: fmi3ValueReference,
                    _n: *mut usize)
                    => "Dependencies at run time (ModelStructure lists them)";
                Unsupported: fmi3GetVariableDependencies(_dependent: fmi3ValueReference,
                    _elements: *mut usize, _independents: *mut fmi3ValueReference,
                    _independent_elements: *mut usize, _kinds: *mut fmi3DependencyKind,
                    _n: usize)
                    => "Dependencies at run time (ModelStructure lists them)";
                Unsupported: fmi3GetOutputDerivatives(_vr: *const fmi3ValueReference,
                    _n_vr: usize, _orders: *const fmi3Int32, _values: *mut fmi3Float64,
                    _n_values: usize)
                    => "Output derivatives (maxOutputDerivativeOrder = 0)";
                Unsupported: fmi3GetClock(_vr: *const fmi3ValueReference, _n_vr: usize,
                    _values: *mut fmi3Clock)
                    => "Clocks (the FMU has none)";
                Unsupported: fmi3SetClock(_vr: *const fmi3ValueReference, _n_vr: usize,
                    _values: *const fmi3Clock)
                    => "Clocks (the FMU has none)";
                Unsupported: fmi3GetIntervalDecimal(_vr: *const fmi3ValueReference,
                    _n_vr: usize, _intervals: *mut fmi3Float64,
                    _qualifiers: *mut fmi3IntervalQualifier)
                    => "Clocks (the FMU has none)";
                Unsupported: fmi3GetIntervalFraction(_vr: *const fmi3ValueReference,
                    _n_vr: usize, _counters: *mut fmi3UInt64, _resolutions: *mut fmi3UInt64,
                    _qualifiers: *mut fmi3IntervalQualifier)
                    => "Clocks (the FMU has none)";
                Unsupported: fmi3GetShiftDecimal(_vr: *const fmi3ValueReference, _n_vr: usize,
                    _shifts: *mut fmi3Float64)
                    => "Clocks (the FMU has none)";
                Unsupported: fmi3GetShiftFraction(_vr: *const fmi3ValueReference, _n_vr: usize,
                    _counters: *mut fmi3UInt64, _resolutions: *mut fmi3UInt64)
                    => "Clocks (the FMU has none)";
                Unsupported: fmi3SetIntervalDecimal(_vr: *const fmi3ValueReference,
                    _n_vr: usize, _intervals: *const fmi3Float64)
                    => "Clocks (the FMU has none)";
                Unsupported: fmi3SetIntervalFraction(_vr: *const fmi3ValueReference,
                    _n_vr: usize, _counters: *const fmi3UInt64,
                    _resolutions: *const fmi3UInt64)
                    => "Clocks (the FMU has none)";
                Unsupported: fmi3SetShiftDecimal(_vr: *const fmi3ValueReference, _n_vr: usize,
                    _shifts: *const fmi3Float64)
                    => "Clocks (the FMU has none)";
                Unsupported: fmi3SetShiftFraction(_vr: *const fmi3ValueReference, _n_vr: usize,
                    _counters: *const fmi3UInt64, _resolutions: *const fmi3UInt64)
                    => "Clocks (the FMU has none)";
                Unsupported: fmi3EvaluateDiscreteStates()
                    => "fmi3EvaluateDiscreteStates (providesEvaluateDiscreteStates = false)";
                Unsupported: fmi3ActivateModelPartition(_clock: fmi3ValueReference,
                    _time: fmi3Float64)
                    => "Scheduled Execution";
            }

            $crate::fmi3_model_exchange!();
        }
        pub use fmi3_exports::*;
    };
}

/// The typed get and set functions of [`export_fmi3!`](crate::export_fmi3), one pair per FMI
/// 3.0 type the model has.
#[doc(hidden)]
#[macro_export]
macro_rules! fmi3_get_set {
    ($($get:ident, $set:ident, $set_call:ident, $t:ty, $type3:ident, $read:ident,
        $write:ident;)*) => {$(
        #[no_mangle]
        pub unsafe extern "C" fn $get(
            instance: fmi3Instance,
            vr: *const fmi3ValueReference,
            n_vr: usize,
            values: *mut $t,
            n_values: usize,
        ) -> fmi3Status {
            // SAFETY: see fmi3SetDebugLogging.
            unsafe {
                with_instance::<Model, _>(instance, Call::Get, stringify!($get), |i| {
                    get(i, Type3::$type3, vr, n_vr, values, n_values, $read)
                })
            }
        }

        #[no_mangle]
        pub unsafe extern "C" fn $set(
            instance: fmi3Instance,
            vr: *const fmi3ValueReference,
            n_vr: usize,
            values: *const $t,
            n_values: usize,
        ) -> fmi3Status {
            // SAFETY: see fmi3SetDebugLogging.
            unsafe {
                with_instance::<Model, _>(instance, Call::$set_call, stringify!($set), |i| {
                    set(i, Type3::$type3, vr, n_vr, values, n_values, $write)
                })
            }
        }
    )*};
}

/// Get and set functions of [`export_fmi3!`](crate::export_fmi3) for the FMI 3.0 types the
/// model has no variable of.
#[doc(hidden)]
#[macro_export]
macro_rules! fmi3_no_such_type {
    ($($call:ident: $name:ident($($arg:ident: $ty:ty),*) => $type_name:literal;)*) => {$(
        #[no_mangle]
        pub unsafe extern "C" fn $name(
            instance: fmi3Instance,
            vr: *const fmi3ValueReference,
            n_vr: usize,
            $($arg: $ty),*
        ) -> fmi3Status {
            // SAFETY: see fmi3SetDebugLogging.
            unsafe {
                with_instance::<Model, _>(instance, Call::$call, stringify!($name), |_| {
                    no_such_type($type_name, vr, n_vr)
                })
            }
        }
    )*};
}

/// The functions of [`export_fmi3!`](crate::export_fmi3) for capabilities the FMU does not
/// have: checked against the state machine, then refused with the reason.
#[doc(hidden)]
#[macro_export]
macro_rules! fmi3_refused {
    ($($call:ident: $name:ident($($arg:ident: $ty:ty),*) => $why:expr;)*) => {$(
        #[no_mangle]
        pub unsafe extern "C" fn $name(instance: fmi3Instance, $($arg: $ty),*) -> fmi3Status {
            // SAFETY: see fmi3SetDebugLogging.
            unsafe {
                with_instance::<Model, _>(instance, Call::$call, stringify!($name), |_| {
                    unsupported($why)
                })
            }
        }
    )*};
}
