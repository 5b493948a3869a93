//! The vehicle's own longitudinal acceleration `a` (`docs/model.md#varying-speed`): one more
//! input of the coupled system, constant over each piece, and the Wd filter of the `a` term
//! of every body point's `a_x`. Kept out of the kernels, and skipped while `a` and its filter
//! are zero, so a ride at constant speed does the same work with the same results as a model
//! without it.

use std::collections::HashMap;

use nalgebra::{DMatrix, DVector};

use super::discretize::discretize;
use super::dynamics::{Axis, ContactMode, CHANNELS, CHANNEL_COUNT, MECH};
use super::layout::{pad, Padded, PADDED};
use super::plant::Plant;
use super::snapshot::{Decoder, Encoder};
use super::step_cache::TICKS;
use super::weighting::StateSpace;

/// States of the Wd filter on `a`.
pub const WD_ORDER: usize = 6;

/// Below this the filter on `a` is zero for every purpose (1e-30 m/s2 in `a_wx`): dropping it
/// returns a ride that stopped accelerating to the constant-speed path.
const NEGLIGIBLE: f64 = 1e-30;

/// More step lengths than a ride at varying speed meets (the step cache holds a few
/// thousand): past this the map is cleared rather than grown.
const MAX_STEPS: usize = 8192;

/// The part of a velocity change the rider feels (`docs/inputs.md#speed`).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Limited {
    /// The acceleration felt over the interval, within `[-a_max, a_max]` [m/s2].
    pub accel: f64,
    /// The implied `|a|` when it was clipped [m/s2]: the rest of the change is a jump the
    /// rider does not feel (the speed still follows the master's).
    pub excess: Option<f64>,
}

/// The acceleration felt when the speed changes by `dv` over `h` seconds: `dv / h`, clipped
/// to `±a_max`. Over no time (`h <= 0`) nothing is felt and any change is all excess.
pub fn limited(dv: f64, h: f64, a_max: f64) -> Limited {
    if h > 0.0 {
        clipped(dv / h, a_max)
    } else {
        Limited {
            accel: 0.0,
            excess: (dv != 0.0).then_some(f64::INFINITY),
        }
    }
}

/// An acceleration `a` clipped to `±a_max`.
fn clipped(a: f64, a_max: f64) -> Limited {
    if a.abs() <= a_max {
        Limited {
            accel: a,
            excess: None,
        }
    } else {
        Limited {
            accel: a_max.copysign(a),
            excess: Some(a.abs()),
        }
    }
}

/// What a piece of length `h` in one contact mode adds per unit `a`.
#[derive(Clone, Debug)]
struct AccelStep {
    /// Response of the coupled state, in the kernels' layout.
    coupled: Padded,
    /// The step of the filter on `a`.
    filter: FilterStep,
}

impl AccelStep {
    /// The exact discretisation of the coupled system with the filter on `a` beside it, driven
    /// by a constant unit `a`.
    fn new(plant: &Plant, mode: ContactMode, h: f64) -> Self {
        let d = AccelDiscrete::new(
            &plant.system(mode).a,
            &plant.accel_column,
            &plant.accel_filter,
            h,
        );
        AccelStep {
            coupled: pad(plant, d.coupled.as_slice()),
            filter: d.filter,
        }
    }
}

/// The response to a constant unit vehicle acceleration over a step: of a coupled system
/// `x' = A x + ba a` and of a weighting filter of `a` itself beside it.
#[derive(Clone, Debug)]
pub struct AccelDiscrete {
    /// Response of the coupled state.
    pub coupled: DVector<f64>,
    /// The step of the filter on `a`.
    pub filter: FilterStep,
}

/// One step of a weighting filter of the vehicle acceleration, held over the step.
#[derive(Clone, Debug)]
pub struct FilterStep {
    /// Transition.
    pub phi: [[f64; WD_ORDER]; WD_ORDER],
    /// Response to a unit acceleration.
    pub gamma: [f64; WD_ORDER],
}

impl FilterStep {
    /// Advances the filter state `y` at acceleration `a`; a state below [`NEGLIGIBLE`]
    /// everywhere is set to rest. Returns whether the state is not at rest.
    pub fn advance(&self, y: &mut [f64; WD_ORDER], a: f64) -> bool {
        let old = *y;
        *y = std::array::from_fn(|r| {
            let free: f64 = (0..WD_ORDER).map(|c| self.phi[r][c] * old[c]).sum();
            free + self.gamma[r] * a
        });
        let active = y.iter().any(|v| v.abs() > NEGLIGIBLE);
        if !active {
            *y = [0.0; WD_ORDER];
        }
        active
    }
}

impl AccelDiscrete {
    /// The exact discretisation over `h` of `a` with column `ba`, and of `filter` on `a`.
    pub fn new(a: &DMatrix<f64>, ba: &DVector<f64>, filter: &StateSpace, h: f64) -> Self {
        assert_eq!(filter.order(), WD_ORDER, "order of the filter on a");
        let n = a.nrows();
        let mut aug = DMatrix::zeros(n + WD_ORDER, n + WD_ORDER);
        aug.view_mut((0, 0), (n, n)).copy_from(a);
        aug.view_mut((n, n), (WD_ORDER, WD_ORDER))
            .copy_from(&filter.a);
        let mut column = DVector::zeros(n + WD_ORDER);
        column.rows_mut(0, n).copy_from(ba);
        column.rows_mut(n, WD_ORDER).copy_from(&filter.b);
        let none = DMatrix::zeros(n + WD_ORDER, 2);
        let d = discretize(&aug, &none, &none, &column, h);
        AccelDiscrete {
            coupled: d.gc.rows(0, n).into_owned(),
            filter: FilterStep {
                phi: std::array::from_fn(|r| std::array::from_fn(|c| d.phi[(n + r, n + c)])),
                gamma: std::array::from_fn(|r| d.gc[n + r]),
            },
        }
    }
}

/// The vehicle acceleration of a ride in progress and the state of its Wd filter.
#[derive(Clone, Debug, Default)]
pub struct VehicleAccel {
    /// Acceleration over the current (or last) step [m/s2].
    now: f64,
    /// Speed changes without a derivative not yet spread over a step [m/s].
    pending: f64,
    /// State of the Wd filter on `a`.
    filter: [f64; WD_ORDER],
    /// The filter state is not zero.
    active: bool,
    steps: HashMap<(ContactMode, u64), Box<AccelStep>>,
}

impl VehicleAccel {
    /// At rest in the filter, accelerating at `a` (the initial speed derivative).
    pub fn new(a: f64) -> Self {
        VehicleAccel {
            now: a,
            ..Default::default()
        }
    }

    /// Acceleration over the current or last step [m/s2].
    pub fn now(&self) -> f64 {
        self.now
    }

    /// Whether a piece must add anything: `a` or its filter is not zero.
    #[inline(always)]
    pub fn is_idle(&self) -> bool {
        self.now == 0.0 && !self.active
    }

    /// A change of the speed input by `dv` without a derivative: spread over the next step.
    pub fn jump(&mut self, dv: f64) {
        self.pending += dv;
    }

    /// A change of the speed before the ride has moved: the initial condition, not an
    /// acceleration. The ride starts accelerating at `rate`.
    pub fn restart(&mut self, rate: f64) {
        self.now = rate;
        self.pending = 0.0;
    }

    /// The acceleration of a step of `dt` seconds with the speed ramping at `rate`: the ramp
    /// plus every jump since the last step, spread over this one (an impulse of exactly the
    /// jump), clipped to `±a_max` ([`limited`]). A step of zero length keeps the jumps for the
    /// next. Returns what was clipped: the velocity change over the step and its implied `|a|`.
    pub fn begin_step(&mut self, rate: f64, dt: f64, a_max: f64) -> Option<(f64, f64)> {
        if dt.is_nan() || dt <= 0.0 {
            return None;
        }
        let dv = self.pending;
        let implied = if dv != 0.0 { rate + dv / dt } else { rate };
        self.pending = 0.0;
        let felt = clipped(implied, a_max);
        self.now = felt.accel;
        felt.excess.map(|a| (dv + rate * dt, a))
    }

    /// Adds the response to `a` over a piece of length `h` in `mode` to the mechanical part of
    /// a state (a trial step looking for a contact change).
    pub fn add_to_mechanics(&mut self, plant: &Plant, mode: ContactMode, h: f64, x: &mut [f64]) {
        let a = self.now;
        if a == 0.0 {
            return;
        }
        let s = step_of(&mut self.steps, plant, mode, h);
        for (x, g) in x[..MECH].iter_mut().zip(&s.coupled[..MECH]) {
            *x += g * a;
        }
    }

    /// Adds the response to `a` over a piece of length `h` in `mode` to a coupled state.
    pub fn add_to_state(&mut self, plant: &Plant, mode: ContactMode, h: f64, x: &mut Padded) {
        let a = self.now;
        if a == 0.0 {
            return;
        }
        let s = step_of(&mut self.steps, plant, mode, h);
        for (x, g) in x.iter_mut().zip(&s.coupled[..PADDED]) {
            *x += g * a;
        }
    }

    /// Advances the filter on `a` over an accepted piece of length `h`.
    pub fn advance_filter(&mut self, plant: &Plant, mode: ContactMode, h: f64) {
        if self.is_idle() {
            return;
        }
        let a = self.now;
        let s = step_of(&mut self.steps, plant, mode, h);
        self.active = s.filter.advance(&mut self.filter, a);
    }

    /// Adds the Wd-weighted `a` to the longitudinal channels.
    pub fn add_weighted(&self, plant: &Plant, aw: &mut [f64; CHANNEL_COUNT]) {
        if !self.active {
            return;
        }
        let c = &plant.accel_filter.c;
        let wa: f64 = (0..WD_ORDER).map(|i| c[i] * self.filter[i]).sum();
        for (aw, (_, axis)) in aw.iter_mut().zip(CHANNELS) {
            if axis == Axis::X {
                *aw += wa;
            }
        }
    }

    /// Writes the acceleration, the jumps not yet spread and the filter state.
    pub fn save(&self, e: &mut Encoder) {
        e.f64(self.now);
        e.f64(self.pending);
        e.f64s(&self.filter);
    }

    /// Reads what [`VehicleAccel::save`] wrote.
    pub fn load(d: &mut Decoder) -> Result<Self, String> {
        let now = d.f64()?;
        let pending = d.f64()?;
        let filter = d.f64s(WD_ORDER)?;
        let filter: [f64; WD_ORDER] = filter
            .try_into()
            .map_err(|_| "FMU state: filter of the vehicle acceleration has the wrong size")?;
        if !(now.is_finite() && pending.is_finite() && filter.iter().all(|v| v.is_finite())) {
            return Err("FMU state: vehicle acceleration is not finite".into());
        }
        Ok(VehicleAccel {
            now,
            pending,
            active: filter.iter().any(|v| *v != 0.0),
            filter,
            steps: HashMap::new(),
        })
    }
}

/// The matrices of a piece of length `h` in `mode`, at the step cache's resolution of lengths.
fn step_of<'a>(
    steps: &'a mut HashMap<(ContactMode, u64), Box<AccelStep>>,
    plant: &Plant,
    mode: ContactMode,
    h: f64,
) -> &'a AccelStep {
    let key = (h / plant.params.step * TICKS + 0.5) as u64;
    if steps.len() >= MAX_STEPS && !steps.contains_key(&(mode, key)) {
        steps.clear();
    }
    steps.entry((mode, key)).or_insert_with(|| {
        let resolved = key as f64 / TICKS * plant.params.step;
        Box::new(AccelStep::new(plant, mode, resolved))
    })
}
