//! Daily vibration exposure against Directive 2002/44/EC (`docs/model.md#daily-exposure`): the
//! whole-body A(8) and daily VDV at the feet, the hand-arm A(8) at the handlebar, their zones
//! and the riding time per day that reaches each action and limit value. Pure functions.
//!
//! The ride so far stands for every ride of the day: its r.m.s. and VDV are scaled from the
//! ride's duration to the daily riding time `exposure.daily`.

use super::iso2631::{zone, EIGHT_HOURS};
use super::limits::Short;

/// Riding time per day reported when the acceleration is zero (no riding time reaches a
/// value) [s]: about 32 years, finite so that every master can store it.
pub const NEVER: f64 = 1e9;

/// The daily riding time and the directive's action and limit values.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ExposureParams {
    /// Riding time per day [s] (default 2 h: see `docs/model.md#daily-exposure`).
    pub daily: f64,
    /// Whole-body exposure action value, A(8) [m/s2] (Directive 2002/44/EC art. 3: 0.5).
    pub wbv_a8_action: f64,
    /// Whole-body exposure limit value, A(8) [m/s2] (1.15).
    pub wbv_a8_limit: f64,
    /// Whole-body exposure action value, VDV [m/s^1.75] (9.1).
    pub wbv_vdv_action: f64,
    /// Whole-body exposure limit value, VDV [m/s^1.75] (21).
    pub wbv_vdv_limit: f64,
    /// Hand-arm exposure action value, A(8) [m/s2] (2.5).
    pub hav_action: f64,
    /// Hand-arm exposure limit value, A(8) [m/s2] (5).
    pub hav_limit: f64,
}

impl Default for ExposureParams {
    fn default() -> Self {
        ExposureParams {
            daily: 2.0 * 3600.0,
            wbv_a8_action: 0.5,
            wbv_a8_limit: 1.15,
            wbv_vdv_action: 9.1,
            wbv_vdv_limit: 21.0,
            hav_action: 2.5,
            hav_limit: 5.0,
        }
    }
}

impl ExposureParams {
    /// Checks that every action value lies at or below its limit value (the limits module
    /// checks each value alone).
    pub fn validate(&self) -> Result<(), String> {
        for (name, action, limit) in [
            ("wbv_a8", self.wbv_a8_action, self.wbv_a8_limit),
            ("wbv_vdv", self.wbv_vdv_action, self.wbv_vdv_limit),
            ("hav", self.hav_action, self.hav_limit),
        ] {
            if action > limit {
                return Err(format!(
                    "exposure.{name}_action = {} must not exceed exposure.{name}_limit = {}",
                    Short(action),
                    Short(limit)
                ));
            }
        }
        Ok(())
    }
}

/// Daily exposure `A(8) = a * sqrt(T / 8 h)` of an r.m.s. `a` [m/s2] over `daily` seconds.
pub fn a8(a_rms: f64, daily: f64) -> f64 {
    a_rms * (daily / EIGHT_HOURS).sqrt()
}

/// Whole-body r.m.s. the directive compares: `max(1.4 awx, awz)` (k = 1.4 horizontally).
pub fn wbv_rms(awx_rms: f64, awz_rms: f64) -> f64 {
    (1.4 * awx_rms).max(awz_rms)
}

/// Whole-body VDV the directive compares: `max(1.4 vdv_x, vdv_z)`.
pub fn wbv_vdv(vdv_x: f64, vdv_z: f64) -> f64 {
    (1.4 * vdv_x).max(vdv_z)
}

/// Daily VDV `vdv * (daily / ride)^(1/4)` of a ride of `ride` seconds repeated over `daily`
/// seconds (VDV^4 adds up over time); 0 before the ride has lasted any time.
pub fn daily_vdv(vdv: f64, ride: f64, daily: f64) -> f64 {
    if ride > 0.0 {
        vdv * (daily / ride).sqrt().sqrt()
    } else {
        0.0
    }
}

/// Riding time per day at which `A(8)` reaches `value`: `8 h (value / a)^2` [s], at most
/// [`NEVER`].
pub fn time_to_a8(a_rms: f64, value: f64) -> f64 {
    if a_rms > 0.0 {
        (EIGHT_HOURS * (value / a_rms).powi(2)).min(NEVER)
    } else {
        NEVER
    }
}

/// Riding time per day at which the daily VDV reaches `value`: `ride (value / vdv)^4` [s], at
/// most [`NEVER`].
pub fn time_to_vdv(vdv: f64, ride: f64, value: f64) -> f64 {
    if vdv > 0.0 && ride > 0.0 {
        (ride * (value / vdv).powi(4)).min(NEVER)
    } else {
        NEVER
    }
}

/// The daily verdicts of one ride.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Daily {
    /// Whole-body A(8) at the feet [m/s2].
    pub wbv_a8: f64,
    /// Whole-body daily VDV at the feet [m/s^1.75].
    pub wbv_vdv: f64,
    /// Hand-arm A(8) at the handlebar [m/s2].
    pub hav_a8: f64,
    /// Whole-body zone: 0 below the action value, 1 from action to limit, 2 above the limit;
    /// the worse of the A(8) and the VDV criteria.
    pub wbv_zone: i32,
    /// Hand-arm zone, as `wbv_zone`.
    pub hav_zone: i32,
    /// Riding time per day to reach the whole-body action value (the first criterion) [s].
    pub wbv_time_to_action: f64,
    /// Riding time per day to reach the whole-body limit value [s].
    pub wbv_time_to_limit: f64,
    /// Riding time per day to reach the hand-arm action value [s].
    pub hav_time_to_action: f64,
    /// Riding time per day to reach the hand-arm limit value [s].
    pub hav_time_to_limit: f64,
}

/// What one ride so far means for a day.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Ride {
    /// Duration of the ride so far [s].
    pub duration: f64,
    /// `feet.awx_rms`, `feet.awz_rms` [m/s2].
    pub feet_rms: (f64, f64),
    /// `feet.vdv_x`, `feet.vdv_z` [m/s^1.75].
    pub feet_vdv: (f64, f64),
    /// `hands.a_hv` [m/s2].
    pub a_hv: f64,
}

impl Daily {
    /// The daily verdicts of `ride` repeated over `p.daily` seconds a day.
    pub fn of(ride: &Ride, p: &ExposureParams) -> Daily {
        let rms = wbv_rms(ride.feet_rms.0, ride.feet_rms.1);
        let vdv = wbv_vdv(ride.feet_vdv.0, ride.feet_vdv.1);
        let (wbv_a8, hav_a8) = (a8(rms, p.daily), a8(ride.a_hv, p.daily));
        let wbv_vdv = daily_vdv(vdv, ride.duration, p.daily);
        let wbv_time = |a8_value, vdv_value| {
            time_to_a8(rms, a8_value).min(time_to_vdv(vdv, ride.duration, vdv_value))
        };
        Daily {
            wbv_a8,
            wbv_vdv,
            hav_a8,
            wbv_zone: zone(wbv_a8, p.wbv_a8_action, p.wbv_a8_limit).max(zone(
                wbv_vdv,
                p.wbv_vdv_action,
                p.wbv_vdv_limit,
            )),
            hav_zone: zone(hav_a8, p.hav_action, p.hav_limit),
            wbv_time_to_action: wbv_time(p.wbv_a8_action, p.wbv_vdv_action),
            wbv_time_to_limit: wbv_time(p.wbv_a8_limit, p.wbv_vdv_limit),
            hav_time_to_action: time_to_a8(ride.a_hv, p.hav_action),
            hav_time_to_limit: time_to_a8(ride.a_hv, p.hav_limit),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn close(a: f64, b: f64) -> bool {
        (a - b).abs() <= 1e-12 * b.abs().max(1.0)
    }

    #[test]
    fn a8_scales_with_the_square_root_of_time() {
        // 2 h of 1 m/s2: 1 * sqrt(2/8) = 0.5.
        assert!(close(a8(1.0, 7200.0), 0.5));
        assert!(close(a8(0.3, EIGHT_HOURS), 0.3));
        assert!(close(a8(2.0, 0.5 * 3600.0), 0.5));
    }

    #[test]
    fn whole_body_worst_axis() {
        assert!(close(wbv_rms(0.5, 0.6), 0.7));
        assert_eq!(wbv_rms(0.1, 0.6), 0.6);
        assert!(close(wbv_vdv(10.0, 3.0), 14.0));
        assert_eq!(wbv_vdv(1.0, 3.0), 3.0);
    }

    #[test]
    fn daily_vdv_scales_with_the_fourth_root_of_time() {
        // A 450 s ride of VDV 2 repeated over 2 h: 16 rides, 2 * 16^(1/4) = 4.
        assert!(close(daily_vdv(2.0, 450.0, 7200.0), 4.0));
        assert_eq!(daily_vdv(2.0, 0.0, 7200.0), 0.0);
    }

    #[test]
    fn times_invert_the_scalings() {
        // 8 h (2.5/5)^2 = 2 h; 8 h (0.5/0.25)^2 = 32 h.
        assert!(close(time_to_a8(5.0, 2.5), 7200.0));
        assert!(close(time_to_a8(0.25, 0.5), 32.0 * 3600.0));
        // 100 s (9.1/9.1)^4 = 100 s; (18.2/9.1)^4 = 16.
        assert!(close(time_to_vdv(9.1, 100.0, 9.1), 100.0));
        assert!(close(time_to_vdv(9.1, 100.0, 18.2), 1600.0));
        for t in [
            time_to_a8(0.0, 2.5),
            time_to_vdv(0.0, 10.0, 9.1),
            time_to_vdv(1.0, 0.0, 9.1),
            time_to_a8(1e-9, 2.5),
        ] {
            assert_eq!(t, NEVER);
        }
        // Round trip: riding the time to a value gives that value.
        let (a, ride, vdv) = (0.8, 600.0, 3.0);
        assert!(close(a8(a, time_to_a8(a, 1.15)), 1.15));
        assert!(close(
            daily_vdv(vdv, ride, time_to_vdv(vdv, ride, 21.0)),
            21.0
        ));
    }

    #[test]
    fn verdicts_of_a_ride() {
        let p = ExposureParams::default();
        // awx 0.5 -> 0.7 > awz 0.6; 2 h: A(8) 0.35. VDV max(1.4*2, 3) = 3 over 900 s, 8 rides:
        // 3 * 8^(1/4) = 5.045. Hands 4 m/s2: A(8) 2, below 2.5.
        let ride = Ride {
            duration: 900.0,
            feet_rms: (0.5, 0.6),
            feet_vdv: (2.0, 3.0),
            a_hv: 4.0,
        };
        let d = Daily::of(&ride, &p);
        assert!(close(d.wbv_a8, 0.35));
        assert!(close(d.wbv_vdv, 3.0 * 8f64.powf(0.25)));
        assert!(close(d.hav_a8, 2.0));
        assert_eq!((d.wbv_zone, d.hav_zone), (0, 0));
        // A(8) reaches 0.5 after 8 h (0.5/0.7)^2 = 4.08 h; VDV reaches 9.1 after
        // 900 (9.1/3)^4 = 76,270 s: A(8) comes first.
        assert!(close(
            d.wbv_time_to_action,
            EIGHT_HOURS * (0.5f64 / 0.7).powi(2)
        ));
        assert!(close(
            d.wbv_time_to_limit,
            EIGHT_HOURS * (1.15f64 / 0.7).powi(2)
        ));
        assert!(close(
            d.hav_time_to_action,
            EIGHT_HOURS * (2.5f64 / 4.0).powi(2)
        ));
        assert!(close(
            d.hav_time_to_limit,
            EIGHT_HOURS * (5.0f64 / 4.0).powi(2)
        ));
        // A shocky ride: VDV 12 over 900 s is above 9.1 at once while A(8) stays low, and its
        // action time 900 (9.1/12)^4 = 297.6 s is the VDV one.
        let shocks = Ride {
            feet_vdv: (0.0, 12.0),
            ..ride
        };
        let d = Daily::of(&shocks, &p);
        assert_eq!(d.wbv_zone, 1);
        assert!(close(d.wbv_time_to_action, 900.0 * (9.1f64 / 12.0).powi(4)));
        // Above the limits: hands 12 m/s2 over 2 h is A(8) 6 > 5.
        let rough = Ride { a_hv: 12.0, ..ride };
        assert_eq!(Daily::of(&rough, &p).hav_zone, 2);
        // Standing still: nothing is reached.
        let still = Ride {
            duration: 0.0,
            feet_rms: (0.0, 0.0),
            feet_vdv: (0.0, 0.0),
            a_hv: 0.0,
        };
        let d = Daily::of(&still, &p);
        assert_eq!((d.wbv_zone, d.hav_zone, d.wbv_a8), (0, 0, 0.0));
        assert_eq!((d.wbv_time_to_action, d.hav_time_to_limit), (NEVER, NEVER));
    }

    #[test]
    fn action_above_limit_is_rejected() {
        assert!(ExposureParams::default().validate().is_ok());
        let bad = ExposureParams {
            hav_action: 6.0,
            ..Default::default()
        };
        assert!(bad.validate().unwrap_err().contains("exposure.hav_action"));
    }
}
