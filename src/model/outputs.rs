//! Everything the model reports at a communication point, computed from the simulator state.

use super::dynamics::{channel, Axis, RoadSample, Site, CHANNEL_COUNT};
use super::exposure::{Daily, Ride};
use super::iso2631::{comfort_category, health_index, total_value, zone};
use super::metrics::crest;
use super::params::Point;
use super::plant::Plant;
use super::simulator::Simulator;

/// What the outputs are computed from: a ride at one instant, whether the FMU's own grid
/// integrates it (Co-Simulation) or the master's solver does (Model Exchange).
pub trait RideState {
    /// The plant (parameters and matrices).
    fn plant(&self) -> &Plant;
    /// Mechanical state: positions, then velocities.
    fn mechanics(&self) -> &[f64];
    /// Road under both wheels now.
    fn road_now(&self) -> RoadSample;
    /// Distance travelled [m].
    fn distance(&self) -> f64;
    /// Time since the start of the ride [s].
    fn elapsed(&self) -> f64;
    /// The vehicle's own longitudinal acceleration now [m/s2].
    fn vehicle_acceleration(&self) -> f64;
    /// The ISO 2631-1 statistics of every weighted channel now.
    fn channel_stats(&self) -> ChannelStats;
    /// The ISO 5349-1 hand-arm results now.
    fn hands(&self) -> HandsIso;
}

/// Per weighted channel ([`super::dynamics::CHANNELS`] order): the weighted acceleration now
/// and its statistics since the start.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct ChannelStats {
    /// Weighted acceleration [m/s2].
    pub aw: [f64; CHANNEL_COUNT],
    /// r.m.s. since the start [m/s2].
    pub rms: [f64; CHANNEL_COUNT],
    /// Vibration dose value [m/s^1.75].
    pub vdv: [f64; CHANNEL_COUNT],
    /// Maximum transient vibration value [m/s2].
    pub mtvv: [f64; CHANNEL_COUNT],
    /// Largest `|aw|` so far [m/s2].
    pub peak: [f64; CHANNEL_COUNT],
}

impl RideState for Simulator {
    fn plant(&self) -> &Plant {
        Simulator::plant(self)
    }
    fn hands(&self) -> HandsIso {
        Simulator::hands(self)
    }
    fn mechanics(&self) -> &[f64] {
        Simulator::mechanics(self)
    }
    fn road_now(&self) -> RoadSample {
        Simulator::road_now(self)
    }
    fn distance(&self) -> f64 {
        Simulator::distance(self)
    }
    fn elapsed(&self) -> f64 {
        Simulator::elapsed(self)
    }
    fn vehicle_acceleration(&self) -> f64 {
        Simulator::vehicle_acceleration(self)
    }
    /// Including the part since the last grid sample.
    fn channel_stats(&self) -> ChannelStats {
        let (ch, aw, tail) = (self.channels(), self.weighted(), self.off_grid());
        let (rms, vdv, peak) = if tail > 0.0 {
            (
                ch.rms_with_tail(aw, tail),
                ch.vdv_with_tail(aw, tail),
                ch.peak_with_tail(aw),
            )
        } else {
            (ch.rms(), ch.vdv(), ch.peak())
        };
        ChannelStats {
            aw,
            rms,
            vdv,
            mtvv: ch.mtvv(),
            peak,
        }
    }
}

/// ISO 2631-1 results at one evaluated point (feet or seat).
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct PointIso {
    /// Instantaneous Wk-weighted vertical acceleration [m/s2].
    pub awz: f64,
    /// Instantaneous Wd-weighted longitudinal acceleration [m/s2].
    pub awx: f64,
    /// r.m.s. of `awz` since the start [m/s2].
    pub awz_rms: f64,
    /// r.m.s. of `awx` since the start [m/s2].
    pub awx_rms: f64,
    /// Total value `sqrt(awx_rms^2 + awz_rms^2)` [m/s2].
    pub a_v: f64,
    /// Vibration dose value, vertical [m/s^1.75].
    pub vdv_z: f64,
    /// Vibration dose value, longitudinal [m/s^1.75].
    pub vdv_x: f64,
    /// Maximum transient vibration value (1 s running r.m.s.), vertical [m/s2].
    pub mtvv_z: f64,
    /// Maximum transient vibration value, longitudinal [m/s2].
    pub mtvv_x: f64,
    /// Crest factor of `awz` [1].
    pub crest_z: f64,
    /// Crest factor of `awx` [1].
    pub crest_x: f64,
}

/// ISO 5349-1 hand-arm results at the handlebar (`docs/model.md#hand-arm`).
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct HandsIso {
    /// Instantaneous Wh-weighted longitudinal acceleration [m/s2].
    pub ahw_x: f64,
    /// Instantaneous Wh-weighted vertical acceleration [m/s2].
    pub ahw_z: f64,
    /// r.m.s. of `ahw_x` since the start [m/s2].
    pub ahw_x_rms: f64,
    /// r.m.s. of `ahw_z` since the start [m/s2].
    pub ahw_z_rms: f64,
    /// Vibration total value `sqrt(ahw_x_rms^2 + ahw_z_rms^2)` over the modelled axes [m/s2].
    pub a_hv: f64,
}

/// All outputs of the model.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Outputs {
    /// Unweighted vertical acceleration at the feet [m/s2].
    pub feet_a_z: f64,
    /// Unweighted longitudinal acceleration at the feet [m/s2].
    pub feet_a_x: f64,
    /// Unweighted vertical acceleration at the seat [m/s2].
    pub seat_a_z: f64,
    /// Unweighted longitudinal acceleration at the seat [m/s2].
    pub seat_a_x: f64,
    /// Unweighted vertical acceleration at the hands [m/s2].
    pub hands_a_z: f64,
    /// Unweighted longitudinal acceleration at the hands [m/s2].
    pub hands_a_x: f64,
    /// ISO 2631-1 results at the feet.
    pub feet: PointIso,
    /// ISO 2631-1 results at the seat.
    pub seat: PointIso,
    /// Comfort index = `feet.a_v` [m/s2].
    pub comfort_index: f64,
    /// ISO 2631-1 Annex C comfort category 0–5.
    pub comfort_category: i32,
    /// Health index `max(feet.awz_rms, 1.4 feet.awx_rms)` [m/s2].
    pub health_index: f64,
    /// Health guidance zone: 0 below, 1 inside, 2 above the caution zone.
    pub health_zone: i32,
    /// Lower bound of the caution zone for the exposure [m/s2].
    pub health_lower: f64,
    /// Upper bound of the caution zone for the exposure [m/s2].
    pub health_upper: f64,
    /// ISO 5349-1 results at the handlebar.
    pub hands: HandsIso,
    /// Daily exposure verdicts (Directive 2002/44/EC).
    pub exposure: Daily,
    /// Body vertical displacement from equilibrium [m].
    pub body_z: f64,
    /// Body pitch, nose up [rad].
    pub body_pitch: f64,
    /// Body vertical velocity [m/s].
    pub body_vz: f64,
    /// Body pitch rate [rad/s].
    pub body_pitch_rate: f64,
    /// Front wheel vertical displacement [m].
    pub wheel_front_z: f64,
    /// Front wheel vertical velocity [m/s].
    pub wheel_front_vz: f64,
    /// Front tyre contact force [N].
    pub tire_front_force: f64,
    /// Rear tyre contact force [N].
    pub tire_rear_force: f64,
    /// Front tyre on the road.
    pub tire_front_contact: bool,
    /// Rear tyre on the road.
    pub tire_rear_contact: bool,
    /// Front suspension force, tension positive [N].
    pub suspension_force: f64,
    /// Horizontal fork force `F_s tan(alpha0)` [N].
    pub fork_horizontal_force: f64,
    /// Distance travelled [m].
    pub distance: f64,
    /// Road height under the front wheel [m].
    pub road_front: f64,
    /// Road height under the rear wheel [m].
    pub road_rear: f64,
    /// The vehicle's own longitudinal acceleration over the last step [m/s2].
    pub vehicle_a_x: f64,
}

/// ISO results of every weighted channel.
struct ChannelIso {
    aw: [f64; CHANNEL_COUNT],
    rms: [f64; CHANNEL_COUNT],
    vdv: [f64; CHANNEL_COUNT],
    mtvv: [f64; CHANNEL_COUNT],
    crest: [f64; CHANNEL_COUNT],
}

impl ChannelIso {
    fn new(stats: ChannelStats) -> Self {
        let ChannelStats {
            aw,
            rms,
            vdv,
            mtvv,
            peak,
        } = stats;
        // The crest factor from the r.m.s. just computed.
        let crest = std::array::from_fn(|i| crest(peak[i], rms[i]));
        ChannelIso {
            aw,
            rms,
            vdv,
            mtvv,
            crest,
        }
    }

    /// The results at `site`.
    fn point(&self, site: Site) -> PointIso {
        let (z, x) = (channel(site, Axis::Z), channel(site, Axis::X));
        PointIso {
            awz: self.aw[z],
            awx: self.aw[x],
            awz_rms: self.rms[z],
            awx_rms: self.rms[x],
            a_v: total_value(self.rms[x], self.rms[z]),
            vdv_z: self.vdv[z],
            vdv_x: self.vdv[x],
            mtvv_z: self.mtvv[z],
            mtvv_x: self.mtvv[x],
            crest_z: self.crest[z],
            crest_x: self.crest[x],
        }
    }
}

/// The two parts of [`Outputs`], each computed on its own: a master that reads only the
/// motion (accelerations, forces, positions) at every step never pays for the ISO 2631-1
/// statistics.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Part {
    /// Accelerations, forces, contact, body and wheel states, distance, road heights.
    Motion,
    /// The ISO 2631-1 results at the feet and seat, the comfort and health verdicts.
    Iso,
    /// The ISO 5349-1 results at the hands and the daily exposure.
    Hands,
}

impl Part {
    /// Every part.
    pub const ALL: [Part; 3] = [Part::Motion, Part::Iso, Part::Hands];
}

impl Outputs {
    /// The outputs of a ride at its current time.
    pub fn of(sim: &impl RideState) -> Outputs {
        let mut o = Outputs::default();
        for part in Part::ALL {
            o.update(part, sim);
        }
        o
    }

    /// Recomputes the fields of `part` from `sim`; the other part's fields are left as they are.
    pub fn update(&mut self, part: Part, sim: &impl RideState) {
        match part {
            Part::Motion => self.motion(sim),
            Part::Iso => self.iso(sim),
            Part::Hands => self.hands(sim),
        }
    }

    fn motion(&mut self, sim: &impl RideState) {
        let plant = sim.plant();
        let p = &plant.params;
        let mech = &plant.mech;
        let x = sim.mechanics();
        let (q, dq) = (&x[0..3], &x[3..6]);
        let road = sim.road_now();
        let f_s = mech.suspension_force(q, dq);
        let (mut f_front, mut f_rear) = mech.contact_forces(q, dq, &road);
        let (front_contact, rear_contact) = (f_front > 0.0, f_rear > 0.0);
        if p.tire_liftoff {
            f_front = f_front.max(0.0);
            f_rear = f_rear.max(0.0);
        }
        let mut ddq = mech.accelerations(f_s, f_front, f_rear);
        let a = sim.vehicle_acceleration();
        // Skipped at constant speed: adding zeros could turn a -0.0 into +0.0.
        if a != 0.0 {
            ddq += mech.accel_ddq() * a;
        }
        let acc = |pt: Point, axis| match axis {
            Axis::X if a != 0.0 => a + mech.point_acceleration(&ddq, pt, axis),
            _ => mech.point_acceleration(&ddq, pt, axis),
        };
        self.feet_a_z = acc(p.feet, Axis::Z);
        self.feet_a_x = acc(p.feet, Axis::X);
        self.seat_a_z = acc(p.seat, Axis::Z);
        self.seat_a_x = acc(p.seat, Axis::X);
        self.hands_a_z = acc(p.hands, Axis::Z);
        self.hands_a_x = acc(p.hands, Axis::X);
        self.body_z = q[0];
        self.body_pitch = q[1];
        self.body_vz = dq[0];
        self.body_pitch_rate = dq[1];
        self.wheel_front_z = q[2];
        self.wheel_front_vz = dq[2];
        self.tire_front_force = f_front;
        self.tire_rear_force = f_rear;
        self.tire_front_contact = front_contact;
        self.tire_rear_contact = rear_contact;
        self.suspension_force = f_s;
        self.fork_horizontal_force = mech.fork_horizontal_force(f_s);
        self.distance = sim.distance();
        self.road_front = road.front;
        self.road_rear = road.rear;
        self.vehicle_a_x = a;
    }

    fn iso(&mut self, sim: &impl RideState) {
        let p = &sim.plant().params;
        let iso = ChannelIso::new(sim.channel_stats());
        let (feet, seat) = (iso.point(Site::Feet), iso.point(Site::Seat));
        let health_index = health_index(feet.awx_rms, feet.awz_rms);
        let exposure = if p.health_exposure > 0.0 {
            p.health_exposure
        } else {
            sim.elapsed()
        };
        // Shorter than one internal step (the very start, a subnormal health.exposure) the
        // bounds would overflow: one step keeps them finite.
        let exposure = exposure.max(p.step);
        let (health_lower, health_upper) = p.health.bounds(exposure);
        self.comfort_index = feet.a_v;
        self.comfort_category = comfort_category(feet.a_v);
        self.health_index = health_index;
        self.health_zone = zone(health_index, health_lower, health_upper);
        self.health_lower = health_lower;
        self.health_upper = health_upper;
        self.feet = feet;
        self.seat = seat;
    }

    /// The hand-arm results and the daily exposure, which needs the feet's results too.
    fn hands(&mut self, sim: &impl RideState) {
        let p = &sim.plant().params;
        let iso = ChannelIso::new(sim.channel_stats());
        let feet = iso.point(Site::Feet);
        self.hands = sim.hands();
        let ride = Ride {
            duration: sim.elapsed(),
            feet_rms: (feet.awx_rms, feet.awz_rms),
            feet_vdv: (feet.vdv_x, feet.vdv_z),
            a_hv: self.hands.a_hv,
        };
        self.exposure = Daily::of(&ride, &p.exposure);
    }
}
