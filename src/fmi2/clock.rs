//! Communication time of a model that computes its outputs at any time in closed form:
//! fmi2SetupExperiment's start and stop, and the checks of fmi2DoStep's arguments.

use super::slave::Failure;
use super::wording::Short;

/// Relative tolerance on currentCommunicationPoint and the stop time.
const TIME_TOLERANCE: f64 = 1e-9;

/// The checks of fmi2SetupExperiment's times every model shares: a finite start, and a stop
/// (if defined) finite and not before it.
pub fn check_experiment(start: f64, stop: Option<f64>) -> Result<(), Failure> {
    if !start.is_finite() {
        return Err(Failure::error(format!(
            "start time {} is not finite",
            Short(start)
        )));
    }
    if let Some(stop) = stop {
        if !(stop.is_finite() && stop >= start) {
            return Err(Failure::error(format!(
                "stop time {} must be finite and >= start time {}",
                Short(stop),
                Short(start)
            )));
        }
    }
    Ok(())
}

/// Start, stop and current time.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Clock {
    /// fmi2SetupExperiment start time.
    pub start: f64,
    /// fmi2SetupExperiment stop time, if defined.
    pub stop: Option<f64>,
    /// Time of the last completed step.
    pub now: f64,
}

impl Default for Clock {
    fn default() -> Self {
        Clock {
            start: 0.0,
            stop: None,
            now: 0.0,
        }
    }
}

impl Clock {
    /// fmi2SetupExperiment.
    pub fn setup(&mut self, start: f64, stop: Option<f64>) -> Result<(), Failure> {
        check_experiment(start, stop)?;
        *self = Clock {
            start,
            stop,
            now: start,
        };
        Ok(())
    }

    /// The end of a step from `current` of size `step`, refusing inconsistent arguments.
    pub fn step_end(&self, current: f64, step: f64) -> Result<f64, Failure> {
        if !(step.is_finite() && step >= 0.0) {
            return Err(Failure::error(format!(
                "communication step size {} must be finite and >= 0",
                Short(step)
            )));
        }
        let now = self.now;
        if !current.is_finite() || (current - now).abs() > TIME_TOLERANCE * now.abs().max(1.0) {
            return Err(Failure::error(format!(
                "currentCommunicationPoint {} does not match the instance's time {}",
                Short(current),
                Short(now)
            )));
        }
        let end = now + step;
        if let Some(stop) = self.stop {
            if end > stop + TIME_TOLERANCE * stop.abs().max(1.0) {
                return Err(Failure::error(format!(
                    "a step of {} s from t = {} s would pass the stop time {} s set in fmi2SetupExperiment",
                    Short(step),
                    Short(now),
                    Short(stop)
                )));
            }
        }
        if !end.is_finite() {
            return Err(Failure::error(format!(
                "a step of {} s from t = {} s leaves the finite times",
                Short(step),
                Short(now)
            )));
        }
        Ok(end)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn steps_are_checked() {
        let mut c = Clock::default();
        c.setup(1.0, Some(2.0)).unwrap();
        assert_eq!(c.now, 1.0);
        assert_eq!(c.step_end(1.0, 0.5), Ok(1.5));
        assert!(c
            .step_end(1.1, 0.5)
            .unwrap_err()
            .message
            .contains("does not match"));
        assert!(c
            .step_end(1.0, 1.5)
            .unwrap_err()
            .message
            .contains("stop time"));
        assert!(c.step_end(1.0, -1.0).unwrap_err().message.contains(">= 0"));
        assert!(c.setup(0.0, Some(-1.0)).is_err());
        assert!(c.setup(f64::NAN, None).is_err());
    }
}
