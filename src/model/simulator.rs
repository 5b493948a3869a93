//! The step driver: advances the coupled state on a fixed grid aligned to absolute time,
//! feeds the ISO 2631-1 channels, and handles tyre lift-off and off-grid communication points.

use std::sync::Arc;

use super::contact_events;
use super::contact_screen::RATES;
use super::dynamics::{ContactMode, RoadSample, CHANNEL_COUNT, MECH};
use super::hand_arm::HandChain;
use super::layout::{pad, unpad, weighted_outputs, Padded, WeightedOutputs, HERMITE, PADDED};
use super::limits::{self, Short};
use super::metrics::Channels;
use super::outputs::HandsIso;
use super::params::Params;
use super::plant::Plant;
use super::road::RoadProfile;
use super::road_record::RoadRecord;
use super::snapshot::{Decoder, Encoder};
use super::step_cache::{StepCache, TICKS};
use super::vehicle_accel::VehicleAccel;
use crate::kernel::LANES;

/// Halvings of a step while locating a tyre leaving or meeting the road, down to a cell of
/// `step / 2^MAX_BISECTIONS` (7.8 us at the default 2 ms step; the halvings' matrices are all
/// from the step's ladder, `step_cache::PARTS`), in which the change is located as an event.
pub const MAX_BISECTIONS: u32 = 8;
/// ISO 2631-1 running r.m.s. window for the MTVV [s].
pub const MTVV_WINDOW: f64 = 1.0;
/// Communication points closer than this fraction of a step to a grid point are on it: half
/// the resolution of step lengths ([`TICKS`]), 0.06 ns at the default 2 ms.
const GRID_SNAP: f64 = 0.5 / TICKS;

/// Inputs held over a communication step, with optional first derivatives (FMI input
/// interpolation).
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Inputs {
    /// External road height under the front wheel [m].
    pub road_height: f64,
    /// Forward speed [m/s], >= 0.
    pub speed: f64,
    /// d road_height / dt [m/s].
    pub road_height_rate: f64,
    /// d speed / dt [m/s2].
    pub speed_rate: f64,
}

/// The start of a ride on its grid.
const ORIGIN: GridTime = GridTime { n: 0, frac: 0.0 };

/// A time on the internal grid: grid point `n` plus an offset `frac` in `[0, step)`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct GridTime {
    /// Grid points since the start.
    pub n: u64,
    /// Offset beyond grid point `n` [s].
    pub frac: f64,
}

/// Where the current inputs started to apply.
#[derive(Clone, Copy, Debug, PartialEq)]
struct Segment {
    at: GridTime,
    distance: f64,
    inputs: Inputs,
}

/// One scooter ride in progress.
#[derive(Clone, Debug)]
pub struct Simulator {
    plant: Arc<Plant>,
    cache: StepCache,
    weights: WeightedOutputs,
    road: RoadProfile,
    record: RoadRecord,
    channels: Channels<CHANNEL_COUNT>,
    /// The hand-arm chain, stepped with the coupled state.
    hands: HandChain,
    /// The coupled state in the kernels' layout.
    x: Box<Padded>,
    /// Where a step writes the next state; swapped with `x` (pointers only) once accepted.
    next: Box<Padded>,
    mode: ContactMode,
    start_time: f64,
    now: GridTime,
    segment: Segment,
    road_now: RoadSample,
    accel: VehicleAccel,
    /// Contact changes located inside pieces, when asked for ([`Simulator::log_contact_changes`]).
    changes: Option<Vec<ContactChange>>,
}

/// A change of speed faster than `vehicle.a_max` over a step: felt at the bound, the rest
/// taken as a jump the rider does not feel (`docs/inputs.md#speed`).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SpeedJump {
    /// Time of the step's start [s].
    pub time: f64,
    /// The step's length [s].
    pub step: f64,
    /// Velocity change over the step [m/s].
    pub dv: f64,
    /// The acceleration it implies, `|dv| / step` [m/s2].
    pub implied: f64,
}

/// A contact change located inside a piece: its time and the contact mode from then on.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ContactChange {
    /// Time [s].
    pub time: f64,
    /// Contact mode after the change.
    pub mode: ContactMode,
}

impl Simulator {
    /// A ride starting at `start_time` in static equilibrium on the road.
    pub fn new(params: &Params, inputs: Inputs, start_time: f64) -> Result<Self, String> {
        params.validate()?;
        check_inputs(&inputs)?;
        if !start_time.is_finite() {
            return Err(format!("start time {} is not finite", Short(start_time)));
        }
        let plant = Arc::new(Plant::new(params));
        let road = RoadProfile::new(&params.road)?;
        let channels = Channels::new(params.step, MTVV_WINDOW)?;
        let hands = HandChain::new(&plant);
        let origin = ORIGIN;
        let mut sim = Simulator {
            x: Box::new([0.0; PADDED]),
            next: Box::new([0.0; PADDED]),
            cache: StepCache::new(),
            weights: weighted_outputs(&plant),
            record: RoadRecord::new(0.0, inputs.road_height),
            road,
            channels,
            hands,
            mode: ContactMode::BOTH,
            start_time,
            now: origin,
            segment: Segment {
                at: origin,
                distance: 0.0,
                inputs,
            },
            road_now: RoadSample::default(),
            accel: VehicleAccel::new(inputs.speed_rate),
            changes: None,
            plant,
        };
        sim.record.record(
            0.0,
            inputs.road_height,
            sim.ext_slope(&inputs, inputs.speed),
        );
        sim.road_now = sim.road_at(origin);
        let x0 = sim
            .plant
            .equilibrium_state(sim.road_now.front, sim.road_now.rear)?;
        *sim.x = pad(&sim.plant, x0.as_slice());
        sim.settle();
        sim.channels.push(sim.weighted());
        Ok(sim)
    }

    /// The immutable plant (parameters and matrices).
    pub fn plant(&self) -> &Plant {
        &self.plant
    }

    /// The parameters of this ride.
    pub fn params(&self) -> &Params {
        &self.plant.params
    }

    /// Current time [s], from the grid count.
    pub fn time(&self) -> f64 {
        self.start_time + self.now.n as f64 * self.params().step + self.now.frac
    }

    /// Time elapsed since the start [s].
    pub fn elapsed(&self) -> f64 {
        self.now.n as f64 * self.params().step + self.now.frac
    }

    /// Current coupled state, in the plant's layout (see [`super::dynamics`]).
    pub fn state(&self) -> Vec<f64> {
        unpad(&self.plant, &self.x)
    }

    /// Starts keeping every contact change located inside a piece (for checks: the list grows
    /// with the ride).
    pub fn log_contact_changes(&mut self) {
        self.changes.get_or_insert_with(Vec::new);
    }

    /// The contact changes logged so far.
    pub fn contact_changes(&self) -> &[ContactChange] {
        self.changes.as_deref().unwrap_or(&[])
    }

    /// Current mechanical state: positions, then velocities.
    pub fn mechanics(&self) -> &[f64] {
        &self.x[..MECH]
    }

    /// The weighted accelerations of every ISO channel now, in
    /// [`super::dynamics::CHANNELS`] order.
    #[inline(always)]
    pub fn weighted(&self) -> [f64; CHANNEL_COUNT] {
        let mut aw = self.weights.of(&self.x);
        self.accel.add_weighted(&self.plant, &mut aw);
        aw
    }

    /// The vehicle's own longitudinal acceleration over the last step (or, before the first,
    /// the speed input's derivative) [m/s2] (`docs/model.md#varying-speed`).
    pub fn vehicle_acceleration(&self) -> f64 {
        self.accel.now()
    }

    /// Road under both wheels now.
    pub fn road_now(&self) -> RoadSample {
        self.road_now
    }

    /// The ISO channels, in [`super::dynamics::CHANNELS`] order.
    pub fn channels(&self) -> &Channels<CHANNEL_COUNT> {
        &self.channels
    }

    /// The ISO 5349-1 results at the handlebar now (`docs/model.md#hand-arm`).
    pub fn hands(&self) -> HandsIso {
        self.hands.results(self.now.frac)
    }

    /// Offset from the last grid point [s] (0 on the grid).
    pub fn off_grid(&self) -> f64 {
        self.now.frac
    }

    /// Inputs currently applied.
    pub fn inputs(&self) -> Inputs {
        self.segment.inputs
    }

    /// Distance travelled [m].
    pub fn distance(&self) -> f64 {
        self.distance_at(self.now)
    }

    /// Current contact mode.
    pub fn mode(&self) -> ContactMode {
        self.mode
    }

    /// The contact mode and the tyres' force rates of a state set from outside a piece.
    fn settle(&mut self) {
        self.mode = self.plant.contact_mode(&self.x[..], &self.road_now);
        let road = self.road_now;
        self.refresh_rates(self.mode, &road);
    }

    /// The tyres' force rates in `mode` under `road`, where a piece's step matrices would
    /// leave them (`contact_screen`).
    fn refresh_rates(&mut self, mode: ContactMode, road: &RoadSample) {
        let r = self
            .plant
            .screen
            .rates(mode, &self.x[..], road, self.accel.now());
        self.x[RATES..RATES + 2].copy_from_slice(&r);
    }

    /// Writes the dynamic state (everything not derived from the parameters).
    pub fn save(&self, e: &mut Encoder) {
        e.f64(self.start_time);
        e.f64s(&self.state());
        e.u8(self.mode.code());
        save_time(e, self.now);
        save_time(e, self.segment.at);
        e.f64(self.segment.distance);
        save_inputs(e, &self.segment.inputs);
        let r = &self.road_now;
        for v in [r.front, r.front_rate, r.rear, r.rear_rate] {
            e.f64(v);
        }
        self.record.save(e);
        self.channels.save(e);
        self.accel.save(e);
        self.hands.save(e);
    }

    /// A ride with `params` continuing from a state written by [`Simulator::save`].
    pub fn load(params: &Params, d: &mut Decoder) -> Result<Self, String> {
        let start_time = d.f64()?;
        let x = d.f64s(1 << 12)?;
        let mode = ContactMode::from_code(d.u8()?);
        let now = load_time(d)?;
        let at = load_time(d)?;
        let distance = d.f64()?;
        let inputs = load_inputs(d)?;
        let mut sim = Simulator::new(params, inputs, start_time)?;
        let valid_time = |t: GridTime| t.frac.is_finite() && t.frac >= 0.0 && t.frac < params.step;
        if x.len() != sim.plant.states()
            || mode.is_none()
            || !x.iter().all(|v| v.is_finite())
            || !valid_time(now)
            || !valid_time(at)
            || at.n > now.n
        {
            return Err("FMU state does not fit this model's parameters".into());
        }
        *sim.x = pad(&sim.plant, &x);
        sim.now = now;
        sim.segment = Segment {
            at,
            distance,
            inputs,
        };
        sim.road_now = RoadSample {
            front: d.f64()?,
            front_rate: d.f64()?,
            rear: d.f64()?,
            rear_rate: d.f64()?,
        };
        sim.record = RoadRecord::load(d)?;
        sim.channels.load(d)?;
        sim.accel = VehicleAccel::load(d)?;
        sim.hands.load(d)?;
        // A function of the state just read, so recomputed rather than trusted.
        sim.settle();
        Ok(sim)
    }

    /// Applies new inputs from now on; the instance is unchanged if they are invalid.
    pub fn set_inputs(&mut self, inputs: Inputs) -> Result<(), String> {
        check_inputs(&inputs)?;
        if inputs == self.segment.inputs {
            return Ok(());
        }
        let distance = self.distance();
        let old = &self.segment.inputs;
        let speed_now = old.speed + old.speed_rate * self.since_segment(self.now);
        if self.now == ORIGIN {
            // Before the ride has moved, the speed is where it starts, not a change.
            self.accel.restart(inputs.speed_rate);
        } else if inputs.speed != speed_now {
            self.accel.jump(inputs.speed - speed_now);
        }
        self.segment = Segment {
            at: self.now,
            distance,
            inputs,
        };
        let slope = self.ext_slope(&inputs, inputs.speed);
        self.record.record(distance, inputs.road_height, slope);
        self.road_now = self.road_at(self.now);
        // A jump of the external road moves the tyres' contact forces.
        self.settle();
        Ok(())
    }

    /// Advances by `dt` seconds (any length; the internal grid stays aligned to absolute time).
    /// Returns the change of speed over the step if it was faster than `vehicle.a_max`.
    pub fn advance(&mut self, dt: f64) -> Result<Option<SpeedJump>, String> {
        if !(dt >= 0.0 && dt.is_finite()) {
            return Err(format!("step size {} must be finite and >= 0", Short(dt)));
        }
        let rate = self.segment.inputs.speed_rate;
        let jump = self
            .accel
            .begin_step(rate, dt, self.params().vehicle_a_max)
            .map(|(dv, implied)| SpeedJump {
                time: self.time(),
                step: dt,
                dv,
                implied,
            });
        let target = self.grid_time(self.elapsed() + dt);
        while self.now != target {
            if self.now.n == target.n {
                self.partial_step(target);
            } else if self.now.frac > 0.0 {
                self.partial_step(GridTime {
                    n: self.now.n + 1,
                    frac: 0.0,
                });
            } else {
                self.grid_step();
            }
        }
        Ok(jump)
    }

    /// The grid time of an elapsed time, snapped to the grid when within [`GRID_SNAP`].
    fn grid_time(&self, elapsed: f64) -> GridTime {
        let h = self.params().step;
        let cells = elapsed / h;
        // Conversions rather than floor/round, which are library calls on baseline x86-64
        // (elapsed >= 0: truncation is floor, adding 1/2 rounds).
        let nearest = (cells + 0.5) as u64;
        if (cells - nearest as f64).abs() <= GRID_SNAP {
            return GridTime {
                n: nearest,
                frac: 0.0,
            };
        }
        let n = cells as u64;
        GridTime {
            n,
            frac: (elapsed - n as f64 * h).clamp(0.0, h),
        }
    }

    /// Seconds from the start of the current input segment to `at`.
    #[inline(always)]
    fn since_segment(&self, at: GridTime) -> f64 {
        // Integer difference first: exact, and a cheaper conversion than two from u64.
        let cells = (at.n - self.segment.at.n) as i64 as f64;
        cells * self.params().step + (at.frac - self.segment.at.frac)
    }

    #[inline(always)]
    fn distance_at(&self, at: GridTime) -> f64 {
        let tau = self.since_segment(at);
        let i = &self.segment.inputs;
        self.segment.distance + i.speed * tau + 0.5 * i.speed_rate * tau * tau
    }

    /// Slope in distance of the external road held over a segment (0 when standing still).
    #[inline(always)]
    fn ext_slope(&self, inputs: &Inputs, speed: f64) -> f64 {
        if speed > 0.0 {
            inputs.road_height_rate / speed
        } else {
            0.0
        }
    }

    /// Road heights and rates under both wheels at a grid time of the current segment.
    #[inline(always)]
    fn road_at(&self, at: GridTime) -> RoadSample {
        let tau = self.since_segment(at);
        let i = &self.segment.inputs;
        let speed = i.speed + i.speed_rate * tau;
        let s = self.distance_at(at);
        let s_rear = s - self.params().wheelbase;
        let (z_front, slope_front) = self.road.height_and_slope(s);
        let (z_rear, slope_rear) = self.road.height_and_slope(s_rear);
        let (ext_rear, ext_slope_rear) = self.record.lookup(s_rear);
        RoadSample {
            front: z_front + i.road_height + i.road_height_rate * tau,
            front_rate: speed * slope_front + i.road_height_rate,
            rear: z_rear + ext_rear,
            rear_rate: speed * (slope_rear + ext_slope_rear),
        }
    }

    #[inline(always)]
    fn hermite(a: &RoadSample, b: &RoadSample) -> [f64; HERMITE] {
        [
            a.front,
            a.front_rate,
            b.front,
            b.front_rate,
            a.rear,
            a.rear_rate,
            b.rear,
            b.rear_rate,
        ]
    }

    /// One full internal step from grid point n to n+1.
    #[inline(always)]
    fn grid_step(&mut self) {
        let next = GridTime {
            n: self.now.n + 1,
            frac: 0.0,
        };
        let i = self.segment.inputs;
        if i.road_height_rate != 0.0 && i.speed_rate != 0.0 {
            // A ramp at varying speed is not linear in distance: record it piece by piece.
            let tau = self.since_segment(self.now);
            let speed = i.speed + i.speed_rate * tau;
            let slope = self.ext_slope(&i, speed);
            let height = i.road_height + i.road_height_rate * tau;
            self.record.record(self.distance(), height, slope);
        }
        self.step_to(next);
    }

    /// A step to `target`: within the current cell, or to the next grid point.
    #[inline(always)]
    fn partial_step(&mut self, target: GridTime) {
        self.step_to(target);
    }

    /// Advances from `now` to `target` (at most the end of the current cell), then records a
    /// grid sample if `target` is a grid point.
    #[inline(always)]
    fn step_to(&mut self, target: GridTime) {
        let h = self.params().step;
        let end = if target.n == self.now.n {
            target.frac
        } else {
            h
        };
        let road_end = self.road_at(target);
        let start = self.now.frac;
        self.mode = self.piece(Piece {
            a: start,
            len: end - start,
            road_a: self.road_now,
            road_b: road_end,
            mode: self.mode,
            depth: 0,
        });
        self.now = target;
        self.road_now = road_end;
        if target.frac == 0.0 {
            self.hands.grid_point();
            self.channels.push(self.weighted());
            let rear = self.distance() - self.params().wheelbase;
            self.record.forget_before(rear);
        }
    }

    /// Integrates a piece of the current cell in the contact mode at its start; if a tyre
    /// leaves or meets the road within it, bisects, down to `len / 2^MAX_BISECTIONS`. Returns
    /// the contact mode at the end.
    ///
    /// The halves of a piece have exactly half its length (scaling by 2 is exact), so the
    /// pieces of a bisected internal step are exact halvings of it with matrices found in O(1).
    #[inline(always)]
    fn piece(&mut self, p: Piece) -> ContactMode {
        if p.len * TICKS < 0.5 * self.params().step {
            // Shorter than step lengths resolve (two communication points a rounding apart).
            return p.mode;
        }
        let hermite = Self::hermite(&p.road_a, &p.road_b);
        let step = self.cache.get(&self.plant, p.mode, p.len);
        if p.depth > 0 {
            // Inside a bisection the mode is likely to change again: look at the mechanics
            // alone (a quarter of the work) before stepping everything.
            let mut mech = step.main.apply_lead(&self.x, &hermite);
            if !self.accel.is_idle() {
                self.accel
                    .add_to_mechanics(&self.plant, p.mode, p.len, &mut mech);
            }
            let end = self.plant.contact_mode(&mech, &p.road_b);
            if !self.accel.is_idle() {
                let r = (self.plant.screen).rates(p.mode, &mech, &p.road_b, self.accel.now());
                mech[RATES..RATES + 2].copy_from_slice(&r);
            }
            if end != p.mode || hides_change(&self.plant, &p, &self.x[..], &mech, &hermite) {
                if p.depth < MAX_BISECTIONS {
                    return self.bisect(p);
                }
                return self.locate(p, &hermite);
            }
            self.hands
                .step(&step.main, &step.hands, &self.x, &hermite, &mut self.next);
            // The force rates of the end as screened (with the vehicle acceleration's part).
            self.next[RATES..RATES + 2].copy_from_slice(&mech[RATES..RATES + 2]);
            self.accept(p);
            return end;
        }
        // The hand-arm chain's step too, though a contact change may yet reject the piece
        // (rarely: cheaper than looking the matrices up again once it is accepted).
        self.hands
            .step(&step.main, &step.hands, &self.x, &hermite, &mut self.next);
        if !self.accel.is_idle() {
            self.accel
                .add_to_state(&self.plant, p.mode, p.len, &mut self.next);
        }
        let end = self.plant.contact_mode(&self.next[..], &p.road_b);
        if !self.accel.is_idle() {
            let r = (self.plant.screen).rates(p.mode, &self.next[..], &p.road_b, self.accel.now());
            self.next[RATES..RATES + 2].copy_from_slice(&r);
        }
        if end == p.mode && !hides_change(&self.plant, &p, &self.x[..], &self.next[..], &hermite) {
            self.accept_next(p);
            return end;
        }
        if p.depth == MAX_BISECTIONS {
            // A piece of a cell (communication points inside it): located there.
            return self.locate(p, &hermite);
        }
        self.bisect(p)
    }

    /// Takes the state a piece wrote into `next` (the vehicle acceleration's part still to add).
    #[inline(always)]
    fn accept(&mut self, p: Piece) {
        if !self.accel.is_idle() {
            self.accel
                .add_to_state(&self.plant, p.mode, p.len, &mut self.next);
        }
        self.accept_next(p);
    }

    /// Takes the complete state in `next` (and the hand-arm chain's) and advances the filter of
    /// the vehicle acceleration.
    #[inline(always)]
    fn accept_next(&mut self, p: Piece) {
        self.hands
            .accept(&self.plant, p.mode, p.len, self.accel.now());
        std::mem::swap(&mut self.x, &mut self.next);
        if !self.accel.is_idle() {
            self.accel.advance_filter(&self.plant, p.mode, p.len);
        }
    }

    /// A cell of the last bisection in which the contact mode changed: the changes located on
    /// the cell's own solution and the cell stepped through them (`contact_events`).
    #[inline(never)]
    fn locate(&mut self, p: Piece, hermite: &[f64; HERMITE]) -> ContactMode {
        let plant = self.plant.clone();
        let events = &plant.events;
        let road = contact_events::road_of(hermite, p.len);
        let accel = self.accel.now();
        let mut mode = p.mode;
        let mut at = 0.0;
        let mut x = *self.x;
        // The series sees the state alone (the force rates would count in its scale).
        x[RATES..LANES].fill(0.0);
        let cell_start = self.elapsed() - self.now.frac + p.a;
        for _ in 0..contact_events::MAX_CHANGES {
            let u = contact_events::shift(&road, at);
            let Some(change) = events.first_change(&x, &u, accel, mode, p.len - at) else {
                break;
            };
            let len = change.after;
            let y = events.system(mode).advance(&x, &u, accel, len);
            self.hands.step_exact(&plant, mode, &x[..], &u, len);
            self.hands.accept(&plant, mode, len, accel);
            x = y;
            at += len;
            mode = change.mode;
            if let Some(log) = &mut self.changes {
                log.push(ContactChange {
                    time: self.start_time + cell_start + at,
                    mode,
                });
            }
        }
        let u = contact_events::shift(&road, at);
        let len = p.len - at;
        *self.next = events.system(mode).advance(&x, &u, accel, len);
        self.hands.step_exact(&plant, mode, &x[..], &u, len);
        self.hands.accept(&plant, mode, len, accel);
        std::mem::swap(&mut self.x, &mut self.next);
        if !self.accel.is_idle() {
            // The filter of the vehicle acceleration does not see the contact.
            self.accel.advance_filter(&plant, p.mode, p.len);
        }
        let mode = self.plant.contact_mode(&self.x[..], &p.road_b);
        self.refresh_rates(mode, &p.road_b);
        mode
    }

    /// The two halves of a piece in which the contact mode changed (rare: kept out of line).
    #[inline(never)]
    fn bisect(&mut self, p: Piece) -> ContactMode {
        let len = 0.5 * p.len;
        let mid = p.a + len;
        // The piece's own cubic road at its middle: the halves ride the same road as the whole,
        // so where bisections fall changes nothing. Except where the external road's record
        // changes slope under the rear wheel inside the piece, which no cubic through the
        // piece's ends follows: there the halves sample the road itself.
        let at = |frac| GridTime {
            n: self.now.n,
            frac,
        };
        let wheelbase = self.params().wheelbase;
        let rear = |frac| self.distance_at(at(frac)) - wheelbase;
        let road_mid = if self.record.has_knot_within(rear(p.a), rear(p.a + p.len)) {
            self.road_at(at(mid))
        } else {
            hermite_middle(&p.road_a, &p.road_b, p.len)
        };
        let depth = p.depth + 1;
        let mode = self.piece(Piece {
            len,
            road_b: road_mid,
            depth,
            ..p
        });
        self.piece(Piece {
            a: mid,
            len,
            road_a: road_mid,
            road_b: p.road_b,
            mode,
            depth,
        })
    }
}

/// Whether a tyre may leave the road and meet it again (or the reverse) inside a piece
/// that ends in the mode it started in, `end` the mechanical state at its end
/// (`contact_screen`).
#[inline(always)]
fn hides_change(
    plant: &Plant,
    p: &Piece,
    start: &[f64],
    end: &[f64],
    hermite: &[f64; HERMITE],
) -> bool {
    plant.params.tire_liftoff
        && plant.screen.may_hide_change(
            p.mode,
            start[..LANES].try_into().expect("a leading block"),
            end[..LANES].try_into().expect("a leading block"),
            &p.road_a,
            &p.road_b,
            hermite,
            p.len,
        )
}

/// The cubic Hermite road through `a` and `b` over `len` at its middle.
fn hermite_middle(a: &RoadSample, b: &RoadSample, len: f64) -> RoadSample {
    let value = |y0: f64, d0: f64, y1: f64, d1: f64| 0.5 * (y0 + y1) + 0.125 * len * (d0 - d1);
    let rate = |y0: f64, d0: f64, y1: f64, d1: f64| 1.5 * (y1 - y0) / len - 0.25 * (d0 + d1);
    RoadSample {
        front: value(a.front, a.front_rate, b.front, b.front_rate),
        front_rate: rate(a.front, a.front_rate, b.front, b.front_rate),
        rear: value(a.rear, a.rear_rate, b.rear, b.rear_rate),
        rear_rate: rate(a.rear, a.rear_rate, b.rear, b.rear_rate),
    }
}

/// A piece `[a, a + len]` of the current cell, with the road at both ends, the contact mode
/// at its start and how many bisections led to it.
#[derive(Clone, Copy, Debug)]
struct Piece {
    a: f64,
    len: f64,
    road_a: RoadSample,
    road_b: RoadSample,
    mode: ContactMode,
    depth: u32,
}

fn save_time(e: &mut Encoder, t: GridTime) {
    e.u64(t.n);
    e.f64(t.frac);
}

fn load_time(d: &mut Decoder) -> Result<GridTime, String> {
    Ok(GridTime {
        n: d.u64()?,
        frac: d.f64()?,
    })
}

/// Writes inputs with their derivatives.
pub fn save_inputs(e: &mut Encoder, i: &Inputs) {
    for v in [i.road_height, i.speed, i.road_height_rate, i.speed_rate] {
        e.f64(v);
    }
}

/// Reads inputs written by [`save_inputs`].
pub fn load_inputs(d: &mut Decoder) -> Result<Inputs, String> {
    let i = Inputs {
        road_height: d.f64()?,
        speed: d.f64()?,
        road_height_rate: d.f64()?,
        speed_rate: d.f64()?,
    };
    check_inputs(&i)?;
    Ok(i)
}

/// Rejects inputs the model cannot ride on.
pub fn check_inputs(i: &Inputs) -> Result<(), String> {
    limits::ROAD_HEIGHT.check(i.road_height)?;
    limits::SPEED.check(i.speed)?;
    limits::ROAD_HEIGHT_RATE.check(i.road_height_rate)?;
    limits::SPEED_RATE.check(i.speed_rate)?;
    Ok(())
}

/// Perturbation of a ride in progress, for measuring how nearby rides diverge.
impl Simulator {
    /// Adds `dv` [m/s or rad/s] to the velocity of mechanical degree of freedom `dof` (0 body
    /// heave, 1 body pitch, 2 front wheel); the contact mode follows the new state.
    pub fn perturb_velocity(&mut self, dof: usize, dv: f64) {
        assert!(dof < MECH / 2, "no mechanical degree of freedom {dof}");
        self.x[MECH / 2 + dof] += dv;
        self.settle();
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A master's 1 ms steps far into a ride (its times rounded at 1e-11 s) keep using the
    /// same cached matrices: never a new discretisation per step.
    #[test]
    fn off_grid_steps_reuse_matrices_deep_into_a_ride() {
        let inputs = Inputs {
            speed: 5.0,
            ..Default::default()
        };
        let linear = Params {
            tire_liftoff: false,
            ..Params::default()
        };
        let mut sim = Simulator::new(&linear, inputs, 0.0).unwrap();
        let h = sim.params().step;
        sim.now.n = (2e5 / h) as u64; // 200,000 s: ulp 2.9e-11 s
        let start = sim.time();
        let mut held_after_warm_up = 0;
        for k in 0..2000 {
            let t = start + k as f64 * 1e-3;
            sim.advance(t + 1e-3 - sim.time()).unwrap();
            assert!((sim.time() - (t + 1e-3)).abs() < 1e-10, "step {k}");
            if k == 10 {
                held_after_warm_up = sim.cache.len();
            }
        }
        // The internal step and its halvings (one ladder), nothing else, and no more later.
        let ladder = crate::model::step_cache::PARTS.trailing_zeros() as usize + 1;
        assert_eq!(sim.cache.len(), held_after_warm_up);
        assert!(sim.cache.len() <= ladder, "{} matrices", sim.cache.len());
    }
}
