//! The scooter as a [`Slave`]: the FMI-side bookkeeping around a [`Simulator`].

use std::path::Path;

use super::ffi::{fmi2Boolean, fmi2EventInfo, fmi2OK, fmi2True};
use super::me::Exchange;
use super::slave::{unknown, Slave};
pub use super::slave::{CallResult, Failure};
use super::state_machine::{Interface, State};
use super::variables::{
    default_inputs, find, Access, Kind, Value, ROAD_HEIGHT_VR, SPEED_VR, STATE_VRS,
};
use super::wording::article;
use crate::model::continuous::{
    indicators, nominals, ContinuousRide, Drive, Known, Rhs, StateVector, DISTANCE,
    EVENT_INDICATORS, INT2, INT4, PLANT_STATES, STATES,
};
use crate::model::dynamics::{CHANNEL_COUNT, MECH};
use crate::model::limits::Short;
use crate::model::outputs::{Part, RideState};
use crate::model::simulator::SpeedJump;
use crate::model::{Inputs, Outputs, Params, Simulator};

/// Everything an instance is, apart from its logger: what fmi2GetFMUstate saves.
#[derive(Clone, Debug)]
pub struct Snapshot {
    /// State-machine state.
    pub state: State,
    /// Parameters as set by the master.
    pub params: Params,
    /// Inputs as set by the master.
    pub inputs: Inputs,
    /// fmi2SetupExperiment start time.
    pub start_time: f64,
    /// fmi2SetupExperiment stop time, if defined.
    pub stop_time: Option<f64>,
    /// The ride, once built (initialisation mode onwards).
    pub sim: Option<Simulator>,
}

/// A scooter instance as the master holds it.
pub type Instance = super::slave::Instance<Scooter>;

/// The scooter model behind the FMI calls.
#[derive(Debug)]
pub struct Scooter {
    /// All simulation data.
    pub data: Snapshot,
    /// Outputs at the current time, each [`Part`] valid where `fresh` says so.
    outputs: Outputs,
    fresh: Fresh,
    /// The interface the master instantiated (kept across fmi2Reset).
    interface: Interface,
    /// The Model Exchange ride, once built (initialisation mode onwards); Model Exchange
    /// saves no FMU states, so it is not part of the [`Snapshot`].
    ride: Option<ContinuousRide>,
    /// Warnings of the last call, for the guard to log ([`Slave::take_warnings`]).
    warnings: Vec<String>,
}

/// Which parts of the held outputs are up to date.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
struct Fresh {
    motion: bool,
    iso: bool,
    hands: bool,
}

impl Fresh {
    /// Nothing up to date.
    const NONE: Fresh = Fresh {
        motion: false,
        iso: false,
        hands: false,
    };

    fn flag(&mut self, part: Part) -> &mut bool {
        match part {
            Part::Motion => &mut self.motion,
            Part::Iso => &mut self.iso,
            Part::Hands => &mut self.hands,
        }
    }
}

impl Snapshot {
    fn fresh() -> Self {
        Snapshot {
            state: State::Instantiated,
            params: Params::default(),
            inputs: default_inputs(),
            start_time: 0.0,
            stop_time: None,
            sim: None,
        }
    }
}

const TIME_TOLERANCE: f64 = 1e-9;

/// Most internal steps a ride may reach: beyond this the grid count loses the precision that
/// snapping communication points to the grid needs, and a huge step would never end.
pub const MAX_GRID_STEPS: f64 = 4_294_967_296.0; // 2^32, about 50 days at solver.step = 1 ms

impl Scooter {
    /// fmi2SetupExperiment.
    pub fn setup_experiment(&mut self, start: f64, stop: Option<f64>) -> CallResult {
        super::clock::check_experiment(start, stop)?;
        self.data.start_time = start;
        self.data.stop_time = stop;
        Ok(fmi2OK)
    }

    /// The ride, built from the current parameters and inputs if needed.
    fn simulator(&mut self) -> Result<&mut Simulator, Failure> {
        if self.data.sim.is_none() {
            let d = &self.data;
            let sim = Simulator::new(&d.params, d.inputs, d.start_time)
                .map_err(|e| Failure::error(format!("cannot initialise the model: {e}")))?;
            self.data.sim = Some(sim);
        }
        Ok(self.data.sim.as_mut().expect("built above"))
    }

    /// The Model Exchange ride about to change: the held outputs are stale.
    fn ride_mut(&mut self) -> Result<&mut ContinuousRide, Failure> {
        self.fresh = Fresh::NONE;
        self.ride()
    }

    /// The Model Exchange ride, built from the current parameters and inputs if needed.
    fn ride(&mut self) -> Result<&mut ContinuousRide, Failure> {
        if self.ride.is_none() {
            let d = &self.data;
            let ride = ContinuousRide::new(&d.params, d.inputs, d.start_time)
                .map_err(|e| Failure::error(format!("cannot initialise the model: {e}")))?;
            self.ride = Some(ride);
        }
        Ok(self.ride.as_mut().expect("built above"))
    }

    /// The outputs with `part` up to date (computed once per communication point).
    fn outputs(&mut self, part: Part) -> Result<&Outputs, Failure> {
        if !*self.fresh.flag(part) {
            if self.interface == Interface::ModelExchange {
                self.ride()?;
                let ride = self.ride.as_ref().expect("built above");
                self.outputs.update(part, ride);
            } else {
                self.simulator()?;
                let sim = self.data.sim.as_ref().expect("built above");
                self.outputs.update(part, sim);
            }
            *self.fresh.flag(part) = true;
        }
        Ok(&self.outputs)
    }

    /// The continuous state and its derivative: the master's in Model Exchange; in
    /// Co-Simulation, the ride's state with its integrals of `a_w^2` and `a_w^4` (from the
    /// r.m.s. and VDV so far).
    fn continuous(&mut self) -> Result<(StateVector, StateVector), Failure> {
        let mut dx = [0.0; STATES];
        if self.interface == Interface::ModelExchange {
            let ride = self.ride()?;
            ride.derivatives(&mut dx);
            return Ok((*ride.state(), dx));
        }
        let sim = self.simulator()?;
        let mut x = [0.0; STATES];
        x[..PLANT_STATES].copy_from_slice(&sim.state());
        let stats = sim.channel_stats();
        for c in 0..CHANNEL_COUNT {
            x[INT2 + c] = stats.rms[c] * stats.rms[c] * sim.elapsed();
            x[INT4 + c] = stats.vdv[c].powi(4);
        }
        x[DISTANCE] = sim.distance();
        let drive = Drive {
            speed: sim.inputs().speed,
            acceleration: sim.vehicle_acceleration(),
        };
        Rhs::new(sim.plant()).eval(sim.mode(), &x, &sim.road_now(), drive, &mut dx);
        Ok((x, dx))
    }

    /// The event indicators now: the Model Exchange ride's, or those of the Co-Simulation
    /// ride's state.
    fn event_indicators(&mut self) -> Result<[f64; EVENT_INDICATORS], Failure> {
        if self.interface == Interface::ModelExchange {
            return Ok(self.ride()?.event_indicators());
        }
        let sim = self.simulator()?;
        let mut x = [0.0; STATES];
        x[..MECH].copy_from_slice(sim.mechanics());
        Ok(indicators(sim.plant(), &x, &sim.road_now()))
    }

    /// Reads one variable.
    pub fn get(&mut self, kind: Kind, vr: u32) -> Result<Value, Failure> {
        let var = find(kind, vr).ok_or_else(|| unknown(kind, vr))?;
        Ok(match var.access {
            Access::Parameter { get, .. } => get(&self.data.params),
            Access::Calculated(get) => get(&self.data.params),
            Access::Input { get, .. } => Value::Real(get(&self.data.inputs)),
            Access::Output(part, get, _) => get(self.outputs(part)?),
            Access::State(i) => Value::Real(self.continuous()?.0[i]),
            Access::Derivative(i) => Value::Real(self.continuous()?.1[i]),
            Access::EventIndicator(i) => Value::Real(self.event_indicators()?[i]),
        })
    }

    /// Writes one variable; a rejected value leaves everything as it was.
    pub fn set(&mut self, kind: Kind, vr: u32, value: Value) -> CallResult {
        let var = find(kind, vr).ok_or_else(|| unknown(kind, vr))?;
        let state = self.data.state;
        match var.access {
            Access::Parameter { set, .. } => {
                if !matches!(state, State::Instantiated | State::InitializationMode) {
                    return Err(Failure::error(format!(
                        "{} is a fixed parameter: it can only be set before fmi2ExitInitializationMode",
                        var.name
                    )));
                }
                var.check(value).map_err(Failure::discard)?;
                set(&mut self.data.params, value);
                self.data.sim = None;
                self.ride = None;
            }
            Access::Input { set, .. } => {
                let Value::Real(x) = value else {
                    unreachable!("inputs are Real")
                };
                var.check(value).map_err(Failure::discard)?;
                let mut inputs = self.data.inputs;
                set(&mut inputs, x);
                // A new value without a derivative is held over the next step.
                if var.vr == ROAD_HEIGHT_VR {
                    inputs.road_height_rate = 0.0;
                } else {
                    inputs.speed_rate = 0.0;
                }
                self.apply_inputs(inputs)?;
            }
            Access::Calculated(_)
            | Access::Output(..)
            | Access::State(_)
            | Access::Derivative(_)
            | Access::EventIndicator(_) => {
                return Err(Failure::error(format!(
                    "{} is {} {} and cannot be set",
                    var.name,
                    article(var.causality()),
                    var.causality()
                )))
            }
        }
        self.fresh = Fresh::NONE;
        Ok(fmi2OK)
    }

    /// fmi2SetRealInputDerivatives for one input (first order only).
    pub fn set_input_derivative(&mut self, vr: u32, order: i32, value: f64) -> CallResult {
        let var = find(Kind::Real, vr).ok_or_else(|| unknown(Kind::Real, vr))?;
        if !matches!(var.access, Access::Input { .. }) {
            return Err(Failure::error(format!("{} is not an input", var.name)));
        }
        if order != 1 {
            return Err(Failure::error(format!(
                "derivative order {order} of {} is not supported (only 1)",
                var.name
            )));
        }
        let mut inputs = self.data.inputs;
        if var.vr == ROAD_HEIGHT_VR {
            inputs.road_height_rate = value;
        } else {
            inputs.speed_rate = value;
        }
        self.apply_inputs(inputs)?;
        self.fresh = Fresh::NONE;
        Ok(fmi2OK)
    }

    fn apply_inputs(&mut self, inputs: Inputs) -> Result<(), Failure> {
        match self.data.state {
            // Before the first step the inputs define the initial equilibrium: rebuild lazily.
            State::Instantiated | State::InitializationMode => {
                crate::model::simulator::check_inputs(&inputs).map_err(Failure::discard)?;
                self.data.sim = None;
                self.ride = None;
            }
            _ if self.interface == Interface::ModelExchange => {
                if let Some(ride) = self.ride.as_mut() {
                    ride.set_inputs(inputs).map_err(Failure::discard)?;
                }
            }
            _ => {
                if let Some(sim) = self.data.sim.as_mut() {
                    sim.set_inputs(inputs).map_err(Failure::discard)?;
                }
            }
        }
        self.data.inputs = inputs;
        Ok(())
    }

    /// fmi2DoStep.
    pub fn do_step(&mut self, current: f64, step: f64) -> CallResult {
        if !(step.is_finite() && step >= 0.0) {
            return Err(Failure::error(format!(
                "communication step size {} must be finite and >= 0",
                Short(step)
            )));
        }
        let stop = self.data.stop_time;
        let sim = self.simulator()?;
        let now = sim.time();
        let tolerance = TIME_TOLERANCE * now.abs().max(1.0);
        if !current.is_finite() || (current - now).abs() > tolerance {
            return Err(Failure::error(format!(
                "currentCommunicationPoint {} does not match the instance's time {}",
                Short(current),
                Short(now)
            )));
        }
        if let Some(stop) = stop {
            if now + step > stop + TIME_TOLERANCE * stop.abs().max(1.0) {
                return Err(Failure::error(format!(
                    "a step of {} s from t = {} s would pass the stop time {} s set in fmi2SetupExperiment",
                    Short(step),
                    Short(now),
                    Short(stop)
                )));
            }
        }
        let cells = (sim.elapsed() + step) / sim.params().step;
        if cells > MAX_GRID_STEPS {
            return Err(Failure::error(format!(
                "a step of {} s from t = {} s would take the ride past {MAX_GRID_STEPS} internal steps of solver.step = {} s",
                Short(step),
                Short(now),
                Short(sim.params().step)
            )));
        }
        let jump = sim.advance(step).map_err(Failure::error)?;
        let a_max = sim.params().vehicle_a_max;
        self.fresh = Fresh::NONE;
        if let Some(j) = jump {
            self.warnings.push(speed_jump_message(&j, a_max));
        }
        Ok(fmi2OK)
    }
}

impl Slave for Scooter {
    type Snapshot = Snapshot;
    const MODEL_IDENTIFIER: &'static str = super::model_description::MODEL_IDENTIFIER;
    const MODEL_EXCHANGE: bool = true;

    fn guid() -> &'static str {
        super::model_description::guid()
    }

    fn new(_resources: Option<&Path>) -> Self {
        Scooter {
            data: Snapshot::fresh(),
            outputs: Outputs::default(),
            fresh: Fresh::NONE,
            interface: Interface::CoSimulation,
            ride: None,
            warnings: Vec::new(),
        }
    }

    fn state(&self) -> State {
        self.data.state
    }

    fn set_state(&mut self, state: State) {
        self.data.state = state;
    }

    fn setup_experiment(&mut self, start: f64, stop: Option<f64>) -> CallResult {
        Scooter::setup_experiment(self, start, stop)
    }

    /// Builds the ride (checks every parameter together).
    fn exit_initialization(&mut self) -> CallResult {
        self.simulator()?;
        Ok(fmi2OK)
    }

    fn reset(&mut self) {
        self.data = Snapshot::fresh();
        self.ride = None;
        self.fresh = Fresh::NONE;
    }

    fn poison(&mut self) {
        self.fresh = Fresh::NONE;
    }

    fn take_warnings(&mut self) -> Vec<String> {
        std::mem::take(&mut self.warnings)
    }

    fn get(&mut self, kind: Kind, vr: u32) -> Result<Value, Failure> {
        Scooter::get(self, kind, vr)
    }

    fn set(&mut self, kind: Kind, vr: u32, value: Value) -> CallResult {
        Scooter::set(self, kind, vr, value)
    }

    fn set_input_derivative(&mut self, vr: u32, order: i32, value: f64) -> CallResult {
        Scooter::set_input_derivative(self, vr, order, value)
    }

    fn do_step(&mut self, current: f64, step: f64) -> CallResult {
        Scooter::do_step(self, current, step)
    }

    fn time(&self) -> f64 {
        if let Some(ride) = &self.ride {
            return ride.time();
        }
        self.data
            .sim
            .as_ref()
            .map_or(self.data.start_time, |s| s.time())
    }

    fn exchange(&mut self) -> Option<&mut dyn Exchange> {
        Some(self)
    }

    fn snapshot(&self) -> Snapshot {
        self.data.clone()
    }

    fn restore(&mut self, s: &Snapshot) {
        self.data = s.clone();
        self.fresh = Fresh::NONE;
    }

    fn serialize(s: &Snapshot) -> Vec<u8> {
        super::serialize::serialize(s)
    }

    fn deserialize(bytes: &[u8]) -> Result<Snapshot, String> {
        super::serialize::deserialize(bytes)
    }
}

/// The warning of a speed change faster than `vehicle.a_max` (`docs/inputs.md#speed`).
fn speed_jump_message(j: &SpeedJump, a_max: f64) -> String {
    format!(
        "speed changed by {} m/s in the step of {} s from t = {} s: {} m/s2, above vehicle.a_max = {} m/s2; \
         felt at that bound, the rest taken as a jump the rider does not feel",
        Short(j.dv),
        Short(j.step),
        Short(j.time),
        Short(j.implied),
        Short(a_max)
    )
}

/// A value reference as a known of the directional derivative: a state or an input.
fn known(vr: u32) -> Result<Known, Failure> {
    if let Some(i) = STATE_VRS.iter().position(|&s| s == vr) {
        return Ok(Known::State(i));
    }
    match vr {
        ROAD_HEIGHT_VR => Ok(Known::RoadHeight),
        SPEED_VR => Ok(Known::Speed),
        _ => Err(Failure::error(format!(
            "value reference {vr} is neither a continuous state nor an input"
        ))),
    }
}

/// A value reference as an unknown of the directional derivative: a state derivative.
fn unknown_derivative(vr: u32) -> Result<usize, Failure> {
    match find(Kind::Real, vr).map(|v| v.access) {
        Some(Access::Derivative(i)) => Ok(i),
        _ => Err(Failure::error(format!(
            "value reference {vr} is no state derivative: directional derivatives are of the \
             state derivatives only"
        ))),
    }
}

fn copy_into(out: &mut [f64], values: &[f64]) {
    out.copy_from_slice(&values[..out.len()]);
}

impl Exchange for Scooter {
    fn continuous_states(&self) -> usize {
        STATES
    }

    fn event_indicators(&self) -> usize {
        EVENT_INDICATORS
    }

    fn select_model_exchange(&mut self) {
        self.interface = Interface::ModelExchange;
    }

    /// Builds the ride (checks every parameter together).
    fn exit_initialization(&mut self) -> CallResult {
        self.ride()?;
        Ok(fmi2OK)
    }

    fn enter_event_mode(&mut self) -> CallResult {
        self.ride_mut()?.enter_event();
        Ok(fmi2OK)
    }

    /// Ticks of the sample clock and contact changes; a contact change is reported as changed
    /// states (their values do not jump, but their derivatives' form does, and a master that
    /// restarts only on changed states must restart there).
    fn new_discrete_states(&mut self, info: &mut fmi2EventInfo) -> CallResult {
        let update = self.ride_mut()?.event_update();
        if let Some(j) = update.speed_jump {
            let a_max = self.data.params.vehicle_a_max;
            self.warnings.push(speed_jump_message(&j, a_max));
        }
        *info = fmi2EventInfo {
            valuesOfContinuousStatesChanged: fmi2Boolean::from(update.restart),
            nextEventTimeDefined: fmi2True,
            nextEventTime: update.next_time_event,
            ..fmi2EventInfo::default()
        };
        Ok(fmi2OK)
    }

    fn completed_integrator_step(&mut self) -> Result<bool, Failure> {
        Ok(self.ride_mut()?.completed_step())
    }

    fn set_time(&mut self, time: f64) -> CallResult {
        self.ride_mut()?.set_time(time).map_err(Failure::error)?;
        Ok(fmi2OK)
    }

    fn set_continuous_states(&mut self, x: &[f64]) -> CallResult {
        self.ride_mut()?.set_state(x).map_err(Failure::error)?;
        Ok(fmi2OK)
    }

    fn get_continuous_states(&mut self, x: &mut [f64]) -> CallResult {
        copy_into(x, self.ride()?.state());
        Ok(fmi2OK)
    }

    fn get_derivatives(&mut self, dx: &mut [f64]) -> CallResult {
        let mut d = [0.0; STATES];
        self.ride()?.derivatives(&mut d);
        copy_into(dx, &d);
        Ok(fmi2OK)
    }

    fn get_event_indicators(&mut self, z: &mut [f64]) -> CallResult {
        copy_into(z, &self.ride()?.event_indicators());
        Ok(fmi2OK)
    }

    fn get_nominals(&mut self, n: &mut [f64]) -> CallResult {
        copy_into(n, &nominals());
        Ok(fmi2OK)
    }

    fn directional_derivative(
        &mut self,
        unknowns: &[u32],
        knowns: &[u32],
        dv_known: &[f64],
        dv_unknown: &mut [f64],
    ) -> CallResult {
        let rows = unknowns
            .iter()
            .map(|&vr| unknown_derivative(vr))
            .collect::<Result<Vec<_>, _>>()?;
        let seeds = knowns
            .iter()
            .zip(dv_known)
            .map(|(&vr, &seed)| Ok((known(vr)?, seed)))
            .collect::<Result<Vec<_>, Failure>>()?;
        let mut d = [0.0; STATES];
        self.ride()?.directional(&seeds, &mut d);
        for (o, i) in dv_unknown.iter_mut().zip(rows) {
            *o = d[i];
        }
        Ok(fmi2OK)
    }
}
