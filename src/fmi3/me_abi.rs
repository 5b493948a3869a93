//! The exported FMI 3.0 Model Exchange functions, emitted inside
//! [`export_fmi3!`](crate::export_fmi3) by [`fmi3_model_exchange!`](crate::fmi3_model_exchange):
//! one-to-three-line trampolines into [`super::guard`], whose table refuses each in a
//! Co-Simulation instance. Each function is specified by the FMI 3.0 standard.

/// The fmi3* functions of Model Exchange, for the `Model` of the enclosing
/// [`export_fmi3!`](crate::export_fmi3) (whose imports they use). Bodies FMI 3.0 shares with
/// FMI 2.0 are the FMI 2.0 ones.
#[doc(hidden)]
#[macro_export]
macro_rules! fmi3_model_exchange {
    () => {
        #[no_mangle]
        pub unsafe extern "C" fn fmi3InstantiateModelExchange(
            name: fmi3String,
            token: fmi3String,
            resource_path: fmi3String,
            _visible: fmi3Boolean,
            logging_on: fmi3Boolean,
            environment: fmi3InstanceEnvironment,
            log_message: fmi3LogMessageCallback,
        ) -> fmi3Instance {
            // SAFETY: as for fmi3InstantiateCoSimulation.
            contained(std::ptr::null_mut(), || unsafe {
                $crate::fmi3::me_calls::instantiate::<Model>(
                    name,
                    token,
                    resource_path,
                    environment,
                    log_message,
                    logging_on != 0,
                )
            })
        }

        #[no_mangle]
        pub unsafe extern "C" fn fmi3EnterEventMode(instance: fmi3Instance) -> fmi3Status {
            // SAFETY: see fmi3SetDebugLogging.
            unsafe {
                with_instance::<Model, _>(
                    instance,
                    Call::EnterEventMode,
                    "fmi3EnterEventMode",
                    |i| $crate::fmi2::me_calls::enter_event_mode(i),
                )
            }
        }

        #[no_mangle]
        pub unsafe extern "C" fn fmi3UpdateDiscreteStates(
            instance: fmi3Instance,
            need_update: *mut fmi3Boolean,
            terminate: *mut fmi3Boolean,
            nominals_changed: *mut fmi3Boolean,
            values_changed: *mut fmi3Boolean,
            next_defined: *mut fmi3Boolean,
            next_time: *mut fmi3Float64,
        ) -> fmi3Status {
            // SAFETY: see fmi3SetDebugLogging.
            unsafe {
                with_instance::<Model, _>(
                    instance,
                    Call::UpdateDiscreteStates,
                    "fmi3UpdateDiscreteStates",
                    |i| {
                        $crate::fmi3::me_calls::update_discrete_states(
                            i,
                            need_update,
                            terminate,
                            nominals_changed,
                            values_changed,
                            next_defined,
                            next_time,
                        )
                    },
                )
            }
        }

        #[no_mangle]
        pub unsafe extern "C" fn fmi3EnterContinuousTimeMode(instance: fmi3Instance) -> fmi3Status {
            // SAFETY: see fmi3SetDebugLogging.
            unsafe {
                with_instance::<Model, _>(
                    instance,
                    Call::EnterContinuousTimeMode,
                    "fmi3EnterContinuousTimeMode",
                    |i| $crate::fmi2::me_calls::enter_continuous_time_mode(i),
                )
            }
        }

        #[no_mangle]
        pub unsafe extern "C" fn fmi3CompletedIntegratorStep(
            instance: fmi3Instance,
            _no_set_prior: fmi3Boolean,
            enter_event: *mut fmi3Boolean,
            terminate: *mut fmi3Boolean,
        ) -> fmi3Status {
            // SAFETY: see fmi3SetDebugLogging.
            unsafe {
                with_instance::<Model, _>(
                    instance,
                    Call::CompletedIntegratorStep,
                    "fmi3CompletedIntegratorStep",
                    |i| {
                        $crate::fmi3::me_calls::completed_integrator_step(i, enter_event, terminate)
                    },
                )
            }
        }

        #[no_mangle]
        pub unsafe extern "C" fn fmi3SetTime(
            instance: fmi3Instance,
            time: fmi3Float64,
        ) -> fmi3Status {
            // SAFETY: see fmi3SetDebugLogging.
            unsafe {
                with_instance::<Model, _>(instance, Call::SetTime, "fmi3SetTime", |i| {
                    $crate::fmi2::me_calls::set_time(i, time)
                })
            }
        }

        #[no_mangle]
        pub unsafe extern "C" fn fmi3SetContinuousStates(
            instance: fmi3Instance,
            x: *const fmi3Float64,
            n: usize,
        ) -> fmi3Status {
            // SAFETY: see fmi3SetDebugLogging.
            unsafe {
                with_instance::<Model, _>(
                    instance,
                    Call::SetContinuousStates,
                    "fmi3SetContinuousStates",
                    |i| $crate::fmi2::me_calls::set_continuous_states(i, x, n),
                )
            }
        }

        $crate::fmi3_per_state! {
            GetContinuousStateDerivatives: fmi3GetContinuousStateDerivatives => Derivatives;
            GetContinuousStates: fmi3GetContinuousStates => States;
            GetNominals: fmi3GetNominalsOfContinuousStates => Nominals;
        }

        #[no_mangle]
        pub unsafe extern "C" fn fmi3GetEventIndicators(
            instance: fmi3Instance,
            z: *mut fmi3Float64,
            n: usize,
        ) -> fmi3Status {
            // SAFETY: see fmi3SetDebugLogging.
            unsafe {
                with_instance::<Model, _>(
                    instance,
                    Call::GetEventIndicators,
                    "fmi3GetEventIndicators",
                    |i| $crate::fmi2::me_calls::get_event_indicators(i, z, n),
                )
            }
        }

        #[no_mangle]
        pub unsafe extern "C" fn fmi3GetNumberOfEventIndicators(
            instance: fmi3Instance,
            n: *mut usize,
        ) -> fmi3Status {
            // SAFETY: see fmi3SetDebugLogging.
            unsafe {
                with_instance::<Model, _>(
                    instance,
                    Call::GetNumber,
                    "fmi3GetNumberOfEventIndicators",
                    |i| {
                        use $crate::fmi3::me_calls::{number_of, Count};
                        number_of(i, Count::EventIndicators, n)
                    },
                )
            }
        }

        #[no_mangle]
        pub unsafe extern "C" fn fmi3GetNumberOfContinuousStates(
            instance: fmi3Instance,
            n: *mut usize,
        ) -> fmi3Status {
            // SAFETY: see fmi3SetDebugLogging.
            unsafe {
                with_instance::<Model, _>(
                    instance,
                    Call::GetNumber,
                    "fmi3GetNumberOfContinuousStates",
                    |i| {
                        use $crate::fmi3::me_calls::{number_of, Count};
                        number_of(i, Count::ContinuousStates, n)
                    },
                )
            }
        }

        $crate::fmi3_partial_derivative! {
            fmi3GetDirectionalDerivative => directional_derivative;
            fmi3GetAdjointDerivative => adjoint_derivative;
        }
    };
}

/// fmi3GetContinuousStateDerivatives, fmi3GetContinuousStates and
/// fmi3GetNominalsOfContinuousStates: the FMI 2.0 body of each.
#[doc(hidden)]
#[macro_export]
macro_rules! fmi3_per_state {
    ($($call:ident: $name:ident => $what:ident;)*) => {$(
        #[no_mangle]
        pub unsafe extern "C" fn $name(
            instance: fmi3Instance,
            values: *mut fmi3Float64,
            n: usize,
        ) -> fmi3Status {
            // SAFETY: see fmi3SetDebugLogging.
            unsafe {
                with_instance::<Model, _>(instance, Call::$call, stringify!($name), |i| {
                    use $crate::fmi2::me_calls::{get_per_state, PerState};
                    get_per_state(i, PerState::$what, values, n)
                })
            }
        }
    )*};
}

/// fmi3GetDirectionalDerivative and fmi3GetAdjointDerivative, which share a signature.
#[doc(hidden)]
#[macro_export]
macro_rules! fmi3_partial_derivative {
    ($($name:ident => $body:ident;)*) => {$(
        #[no_mangle]
        pub unsafe extern "C" fn $name(
            instance: fmi3Instance,
            unknowns: *const fmi3ValueReference,
            n_unknowns: usize,
            knowns: *const fmi3ValueReference,
            n_knowns: usize,
            seed: *const fmi3Float64,
            n_seed: usize,
            sensitivity: *mut fmi3Float64,
            n_sensitivity: usize,
        ) -> fmi3Status {
            // SAFETY: see fmi3SetDebugLogging.
            unsafe {
                with_instance::<Model, _>(instance, Call::Derivative, stringify!($name), |i| {
                    $crate::fmi3::me_calls::$body(
                        i, unknowns, n_unknowns, knowns, n_knowns, seed, n_seed, sensitivity,
                        n_sensitivity,
                    )
                })
            }
        }
    )*};
}
