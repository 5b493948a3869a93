//! Where each continuous state sits, and the nominal value of each (its magnitude on a
//! rough road, for the integrator's absolute tolerances).

use crate::model::dynamics::{CHANNEL_COUNT, MECH};
use crate::model::vehicle_accel::WD_ORDER;

/// States of the coupled plant: the mechanics and the Wk (heave), Wk (pitch) and Wd (pitch)
/// filters of 8, 8 and 6 states ([`crate::model::weighting::state_space`]).
pub const PLANT_STATES: usize = MECH + 8 + 8 + 6;
/// Mechanical states (positions, then velocities) at the start of the state.
pub const MECH_STATES: usize = MECH;
/// First of the integrals of `a_w^2`, one per channel in
/// [`crate::model::dynamics::CHANNELS`] order [m2/s3].
pub const INT2: usize = PLANT_STATES;
/// First of the integrals of `a_w^4`, one per channel [m4/s7].
pub const INT4: usize = INT2 + CHANNEL_COUNT;
/// The distance travelled [m].
pub const DISTANCE: usize = INT4 + CHANNEL_COUNT;
/// First state of the Wd filter of the vehicle acceleration's own part of every `a_x`
/// (after the distance, so that the other states keep the places they have at constant speed).
pub const ACCEL_FILTER: usize = DISTANCE + 1;
/// Number of continuous states.
pub const STATES: usize = ACCEL_FILTER + WD_ORDER;

/// One value per continuous state.
pub type StateVector = [f64; STATES];

/// Nominal values: millimetres and milliradians for the positions, centimetres per second for
/// the velocities, the size of a weighted acceleration for the filter states, and 1 for the
/// integrals and the distance, which grow from zero (their relative tolerance governs).
pub fn nominals() -> StateVector {
    let mut n = [1.0; STATES];
    n[..3].fill(1e-3);
    n[3..MECH].fill(1e-2);
    n[MECH..PLANT_STATES].fill(0.1);
    n[ACCEL_FILTER..].fill(0.1);
    n
}
