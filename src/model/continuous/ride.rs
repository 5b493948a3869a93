//! One ride integrated by an outside solver: the continuous state at the time the master set,
//! the contact mode (a discrete state, changed only at events), the external road as the
//! front wheel met it, and the ISO quantities sampled at completed integrator steps.

use std::sync::Arc;

use super::clock::SampleClock;
use super::derivatives::{Drive, Rhs};
use super::events::{self, EVENT_INDICATORS};
use super::hands::SampledHands;
use super::jacobian::{Known, RoadPartials};
use super::states::{StateVector, DISTANCE, INT2, INT4, MECH_STATES, PLANT_STATES, STATES};
use super::window::RunningWindow;
use crate::model::dynamics::{ContactMode, RoadSample, CHANNEL_COUNT};
use crate::model::metrics::{fourth_root, rms};
use crate::model::outputs::{ChannelStats, HandsIso, RideState};
use crate::model::plant::Plant;
use crate::model::road::RoadProfile;
use crate::model::road_record::RoadRecord;
use crate::model::simulator::{check_inputs, Inputs, SpeedJump, MTVV_WINDOW};
use crate::model::vehicle_accel::limited;
use crate::model::Params;

/// A ride whose continuous state the master integrates.
#[derive(Clone, Debug)]
pub struct ContinuousRide {
    plant: Arc<Plant>,
    rhs: Arc<Rhs>,
    road: RoadProfile,
    /// The external road as the front wheel met it, against distance.
    record: RoadRecord,
    /// Distance at the last completed step or event: where the next recorded piece starts.
    recorded_from: f64,
    start_time: f64,
    time: f64,
    x: StateVector,
    mode: ContactMode,
    inputs: Inputs,
    window: RunningWindow<CHANNEL_COUNT>,
    /// Largest `|a_w|` at completed steps and events.
    peak: [f64; CHANNEL_COUNT],
    /// Time events of the discrete part.
    clock: SampleClock,
    /// The hand-arm chain, stepped at the discrete instants.
    hands: SampledHands,
    /// The vehicle acceleration since the last tick [m/s2], and the speed and elapsed time
    /// it was taken from: each tick spreads the speed's change since the one before over the
    /// next period, as a Co-Simulation step spreads it over the next step.
    accel: f64,
    speed_at_tick: f64,
    tick_elapsed: f64,
}

/// What an event update changed, and when the next time event is.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct EventUpdate {
    /// The master must restart its integration: a contact change switched the derivatives.
    pub restart: bool,
    /// Time of the next tick of the sample clock.
    pub next_time_event: f64,
    /// A change of speed since the last tick faster than `vehicle.a_max`.
    pub speed_jump: Option<SpeedJump>,
}

impl ContinuousRide {
    /// A ride starting at `start_time` in static equilibrium on the road (as the
    /// Co-Simulation ride does), both tyres on it.
    pub fn new(params: &Params, inputs: Inputs, start_time: f64) -> Result<Self, String> {
        params.validate()?;
        check_inputs(&inputs)?;
        if !start_time.is_finite() {
            return Err(format!("start time {start_time} is not finite"));
        }
        let plant = Arc::new(Plant::new(params));
        let clock = SampleClock::new(&plant, &[], start_time);
        let mut ride = ContinuousRide {
            rhs: Arc::new(Rhs::new(&plant)),
            road: RoadProfile::new(&params.road)?,
            record: RoadRecord::new(0.0, inputs.road_height),
            recorded_from: 0.0,
            start_time,
            time: start_time,
            x: [0.0; STATES],
            mode: ContactMode::BOTH,
            inputs: Inputs {
                road_height_rate: 0.0,
                speed_rate: 0.0,
                ..inputs
            },
            window: RunningWindow::new(MTVV_WINDOW),
            peak: [0.0; CHANNEL_COUNT],
            hands: SampledHands::new(&plant, clock.period()),
            accel: 0.0,
            speed_at_tick: inputs.speed,
            tick_elapsed: 0.0,
            clock,
            plant,
        };
        let road = ride.road_now();
        let x0 = ride.plant.equilibrium_state(road.front, road.rear)?;
        ride.x[..PLANT_STATES].copy_from_slice(x0.as_slice());
        ride.mode = ride.plant.contact_mode(&ride.x, &road);
        ride.hands.start(&ride.x[..MECH_STATES], road, ride.mode);
        Ok(ride)
    }

    /// The derivatives' matrices.
    pub fn rhs(&self) -> &Rhs {
        &self.rhs
    }

    /// Current time [s].
    pub fn time(&self) -> f64 {
        self.time
    }

    /// fmi2SetTime: the time of the next evaluations.
    pub fn set_time(&mut self, time: f64) -> Result<(), String> {
        if !time.is_finite() {
            return Err(format!("time {time} is not finite"));
        }
        self.time = time;
        Ok(())
    }

    /// The continuous state.
    pub fn state(&self) -> &StateVector {
        &self.x
    }

    /// Sets the continuous state; refused (and nothing changed) unless every value is finite.
    pub fn set_state(&mut self, x: &[f64]) -> Result<(), String> {
        if x.len() != STATES {
            return Err(format!("{} states given, the model has {STATES}", x.len()));
        }
        if let Some(i) = x.iter().position(|v| !v.is_finite()) {
            return Err(format!("state {i} = {} is not finite", x[i]));
        }
        self.x.copy_from_slice(x);
        Ok(())
    }

    /// Current contact mode.
    pub fn mode(&self) -> ContactMode {
        self.mode
    }

    /// Puts the ride into `mode` whatever the contact forces say (tests of each mode's
    /// derivatives).
    pub fn force_mode(&mut self, mode: ContactMode) {
        self.mode = mode;
    }

    /// Inputs currently applied.
    pub fn inputs(&self) -> Inputs {
        self.inputs
    }

    /// New inputs from now on; the ride is unchanged if they are invalid. Input derivatives
    /// are ignored: the master holds `speed` and `road_height` between its updates.
    pub fn set_inputs(&mut self, inputs: Inputs) -> Result<(), String> {
        check_inputs(&inputs)?;
        self.inputs = Inputs {
            road_height_rate: 0.0,
            speed_rate: 0.0,
            ..inputs
        };
        if self.elapsed() <= 0.0 {
            // Before time has moved, a speed is the initial condition, not a change of it.
            self.speed_at_tick = inputs.speed;
        }
        Ok(())
    }

    /// The vehicle's motion along the road now.
    pub fn drive(&self) -> Drive {
        Drive {
            speed: self.inputs.speed,
            acceleration: self.accel,
        }
    }

    /// Road heights and rates under both wheels at distance `s`.
    fn road_at(&self, s: f64) -> RoadSample {
        let v = self.drive().speed;
        let s_rear = s - self.plant.params.wheelbase;
        let (z_front, slope_front) = self.road.height_and_slope(s);
        let (z_rear, slope_rear) = self.road.height_and_slope(s_rear);
        let (ext_rear, ext_slope_rear) = self.record.lookup(s_rear);
        RoadSample {
            front: z_front + self.inputs.road_height,
            front_rate: v * slope_front,
            rear: z_rear + ext_rear,
            rear_rate: v * (slope_rear + ext_slope_rear),
        }
    }

    /// How the road under the wheels moves with the distance and the speed now.
    fn road_partials(&self) -> RoadPartials {
        let s = self.x[DISTANCE];
        let s_rear = s - self.plant.params.wheelbase;
        let v = self.drive().speed;
        let slope = [
            self.road.height_and_slope(s).1,
            self.road.height_and_slope(s_rear).1 + self.record.lookup(s_rear).1,
        ];
        let curvature = [self.road.curvature(s), self.road.curvature(s_rear)];
        RoadPartials {
            du_ds: slope,
            drate_ds: curvature.map(|c| v * c),
            drate_dv: slope,
        }
    }

    /// The time derivative of the road sample now (rates, and their rates).
    fn road_rate(&self) -> RoadSample {
        let road = self.road_now();
        let p = self.road_partials();
        let Drive {
            speed: v,
            acceleration: a,
        } = self.drive();
        RoadSample {
            front: road.front_rate,
            front_rate: v * p.drate_ds[0] + a * p.drate_dv[0],
            rear: road.rear_rate,
            rear_rate: v * p.drate_ds[1] + a * p.drate_dv[1],
        }
    }

    /// The state derivatives now.
    pub fn derivatives(&self, out: &mut StateVector) {
        let road = self.road_now();
        self.rhs.eval(self.mode, &self.x, &road, self.drive(), out);
    }

    /// The event indicators now: the linear contact forces.
    pub fn event_indicators(&self) -> [f64; EVENT_INDICATORS] {
        events::indicators(&self.plant, &self.x, &self.road_now())
    }

    /// The directional derivative of the state derivatives along `knowns` (with seeds).
    pub fn directional(&self, knowns: &[(Known, f64)], out: &mut StateVector) {
        let partials = self.road_partials();
        self.rhs
            .directional(self.mode, &self.x, &partials, knowns, out);
    }

    /// fmi2CompletedIntegratorStep: the master accepted the state, so it is sampled; true if
    /// the step passed a tick of the sample clock (a master that did not stop there).
    pub fn completed_step(&mut self) -> bool {
        self.sample();
        self.clock.due(self.time)
    }

    /// Seconds between ticks of the sample clock.
    pub fn sample_period(&self) -> f64 {
        self.clock.period()
    }

    /// fmi2EnterEventMode: the state before the event is sampled.
    pub fn enter_event(&mut self) {
        self.sample();
    }

    /// fmi2NewDiscreteStates: takes the ticks the time has reached and chooses the contact
    /// mode anew. A new mode switches the derivatives' form (their second derivative jumps),
    /// so the master is asked to restart its integration rather than carry its history across.
    pub fn event_update(&mut self) -> EventUpdate {
        let restart = self.choose_mode();
        let road = self.road_now();
        let accel = self.drive().acceleration;
        self.hands.instant(
            &self.plant,
            self.elapsed(),
            road,
            accel,
            &self.x[..MECH_STATES],
            self.mode,
        );
        let mut ticked = false;
        while self.clock.due(self.time) {
            self.clock.tick();
            ticked = true;
        }
        let mut accel_changed = false;
        let mut speed_jump = None;
        if ticked {
            let (accel, jump) = self.accel_since_tick();
            accel_changed = accel != self.accel;
            self.accel = accel;
            speed_jump = jump;
        }
        EventUpdate {
            restart: restart || accel_changed,
            next_time_event: self.clock.next(),
            speed_jump,
        }
    }

    /// The acceleration from the last tick on: the speed's change since then over the time
    /// since then, felt up to `vehicle.a_max` (as in Co-Simulation), and the change if it
    /// was faster.
    fn accel_since_tick(&mut self) -> (f64, Option<SpeedJump>) {
        let elapsed = self.elapsed();
        let dt = elapsed - self.tick_elapsed;
        let dv = self.inputs.speed - self.speed_at_tick;
        let felt = limited(dv, dt, self.plant.params.vehicle_a_max);
        let jump = felt.excess.map(|implied| SpeedJump {
            time: self.start_time + self.tick_elapsed,
            step: dt,
            dv,
            implied,
        });
        self.speed_at_tick = self.inputs.speed;
        self.tick_elapsed = elapsed;
        (felt.accel, jump)
    }

    /// Chooses the contact mode at an event; true if it changed.
    fn choose_mode(&mut self) -> bool {
        let mut dx = [0.0; STATES];
        self.derivatives(&mut dx);
        let mode = events::mode_at_event(
            &self.plant,
            &self.x,
            &dx,
            &self.road_now(),
            &self.road_rate(),
        );
        let changed = mode != self.mode;
        self.mode = mode;
        changed
    }

    /// Records the road, advances MTVV and the peaks at an accepted state.
    fn sample(&mut self) {
        let s = self.x[DISTANCE];
        // The value held over the step just accepted covers it from its start.
        self.record
            .record(self.recorded_from, self.inputs.road_height, 0.0);
        self.recorded_from = s;
        self.record.forget_before(s - self.plant.params.wheelbase);
        let int2 = std::array::from_fn(|c| self.x[INT2 + c]);
        self.window.push(self.elapsed(), int2);
        for (p, aw) in self.peak.iter_mut().zip(self.rhs.weighted(&self.x)) {
            *p = p.max(aw.abs());
        }
    }
}

impl RideState for ContinuousRide {
    fn plant(&self) -> &Plant {
        &self.plant
    }
    fn mechanics(&self) -> &[f64] {
        &self.x[..MECH_STATES]
    }
    fn road_now(&self) -> RoadSample {
        self.road_at(self.x[DISTANCE])
    }
    fn distance(&self) -> f64 {
        self.x[DISTANCE]
    }
    fn elapsed(&self) -> f64 {
        self.time - self.start_time
    }
    fn vehicle_acceleration(&self) -> f64 {
        self.drive().acceleration
    }
    /// The chain as of the last discrete instant, its r.m.s. held to now.
    fn hands(&self) -> HandsIso {
        self.hands.results(self.elapsed())
    }
    /// r.m.s. and VDV from the integral states, MTVV as sampled, the peak including now.
    fn channel_stats(&self) -> ChannelStats {
        let aw = self.rhs.weighted(&self.x);
        let int2: [f64; CHANNEL_COUNT] = std::array::from_fn(|c| self.x[INT2 + c]);
        ChannelStats {
            aw,
            rms: rms(&int2, self.elapsed()),
            vdv: std::array::from_fn(|c| fourth_root(self.x[INT4 + c])),
            mtvv: self.window.mtvv(),
            peak: std::array::from_fn(|c| self.peak[c].max(aw[c].abs())),
        }
    }
}
