//! A PID controller that knows nothing of vehicles or actors.
//!
//! - The derivative acts on the measured rate, never on the error of a stepping setpoint, so a
//!   new goal gives no derivative kick; the reference's own rate (a moving reference) enters as
//!   `reference_rate`.
//! - Anti-windup by conditional integration: while the output is saturated, the integral only
//!   moves in the direction that brings it out of saturation. The integral term is also
//!   bounded by `i_limit` on its own.
//! - The output is saturated to `[-out_limit, out_limit]`.

use serde::Deserialize;

/// Gains and limits of one axis.
#[derive(Debug, Clone, Copy, PartialEq, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct PidGains {
    /// Proportional gain, output per unit of error.
    pub kp: f64,
    /// Integral gain, output per unit of error-second.
    #[serde(default)]
    pub ki: f64,
    /// Derivative gain, output per unit of rate error.
    #[serde(default)]
    pub kd: f64,
    /// Largest magnitude of the integral term alone.
    #[serde(default = "default_i_limit")]
    pub i_limit: f64,
    /// Largest magnitude of the output.
    #[serde(default = "default_out_limit")]
    pub out_limit: f64,
}

fn default_i_limit() -> f64 {
    0.3
}
fn default_out_limit() -> f64 {
    1.0
}

/// One axis of PID control.
#[derive(Debug, Clone, PartialEq)]
pub struct Pid {
    gains: PidGains,
    integral: f64,
}

/// The terms of one update, for logging and tests.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct PidTerms {
    /// Proportional term.
    pub p: f64,
    /// Integral term.
    pub i: f64,
    /// Derivative term.
    pub d: f64,
    /// Saturated output (feed-forward included).
    pub output: f64,
}

impl Pid {
    /// A controller at rest.
    pub fn new(gains: PidGains) -> Self {
        Self {
            gains,
            integral: 0.0,
        }
    }

    /// Forgets the integral (a new goal far from the last one).
    pub fn reset(&mut self) {
        self.integral = 0.0;
    }

    /// One step. `error` = reference - measurement (already wrapped for angles);
    /// `reference_rate` and `measured_rate` are their time derivatives; `feedforward` is
    /// added before saturation. A non-positive or non-finite `dt` does not integrate.
    pub fn update(
        &mut self,
        error: f64,
        reference_rate: f64,
        measured_rate: f64,
        dt: f64,
        feedforward: f64,
    ) -> PidTerms {
        let g = &self.gains;
        let clean = |v: f64| if v.is_finite() { v } else { 0.0 };
        let (error, reference_rate, measured_rate, feedforward) = (
            clean(error),
            clean(reference_rate),
            clean(measured_rate),
            clean(feedforward),
        );
        let p = g.kp * error;
        let d = g.kd * (reference_rate - measured_rate);
        let i_max = if g.ki > 0.0 { g.i_limit / g.ki } else { 0.0 };
        let unsaturated = p + g.ki * self.integral + d + feedforward;
        let saturated_high = unsaturated > g.out_limit;
        let saturated_low = unsaturated < -g.out_limit;
        let winds_up = (saturated_high && error > 0.0) || (saturated_low && error < 0.0);
        if dt.is_finite() && dt > 0.0 && g.ki > 0.0 && !winds_up {
            self.integral = (self.integral + error * dt).clamp(-i_max, i_max);
        }
        let i = g.ki * self.integral;
        let output = (p + i + d + feedforward).clamp(-g.out_limit, g.out_limit);
        PidTerms { p, i, d, output }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn gains() -> PidGains {
        PidGains {
            kp: 2.0,
            ki: 0.5,
            kd: 0.1,
            i_limit: 0.3,
            out_limit: 1.0,
        }
    }

    #[test]
    fn output_saturates() {
        let mut pid = Pid::new(gains());
        assert_eq!(pid.update(10.0, 0.0, 0.0, 0.1, 0.0).output, 1.0);
        assert_eq!(pid.update(-10.0, 0.0, 0.0, 0.1, 0.0).output, -1.0);
    }

    #[test]
    fn integral_does_not_wind_up_while_saturated() {
        let mut pid = Pid::new(gains());
        for _ in 0..1000 {
            pid.update(10.0, 0.0, 0.0, 0.1, 0.0);
        }
        // Saturated the whole time: the integral never grew, so the first step back inside
        // the band is pure proportional action.
        let t = pid.update(0.1, 0.0, 0.0, 0.1, 0.0);
        assert!(t.i.abs() < 0.01, "{t:?}");
    }

    #[test]
    fn integral_is_bounded() {
        let mut pid = Pid::new(PidGains { kp: 0.0, ..gains() });
        for _ in 0..10_000 {
            pid.update(1.0, 0.0, 0.0, 0.1, 0.0);
        }
        assert!((pid.update(1.0, 0.0, 0.0, 0.1, 0.0).i - 0.3).abs() < 1e-12);
    }

    #[test]
    fn derivative_acts_on_rates_not_on_error_steps() {
        let mut pid = Pid::new(gains());
        let before = pid.update(0.0, 0.0, 0.0, 0.1, 0.0);
        let step = pid.update(0.2, 0.0, 0.0, 0.1, 0.0);
        assert_eq!(before.d, 0.0);
        assert_eq!(step.d, 0.0);
        assert!((pid.update(0.0, 0.0, 1.0, 0.1, 0.0).d + 0.1).abs() < 1e-12);
    }

    #[test]
    fn closes_a_first_order_loop_without_steady_error() {
        // Plant: x' = u - 0.2 (a constant disturbance), the integral must cancel it.
        let mut pid = Pid::new(gains());
        let (mut x, dt) = (0.0, 0.01);
        for _ in 0..6000 {
            let u = pid.update(1.0 - x, 0.0, 0.0, dt, 0.0).output;
            x += (u - 0.2) * dt;
        }
        assert!((x - 1.0).abs() < 1e-3, "x = {x}");
    }

    #[test]
    fn nan_inputs_do_not_poison_the_state() {
        let mut pid = Pid::new(gains());
        let t = pid.update(f64::NAN, f64::INFINITY, 0.0, f64::NAN, f64::NAN);
        assert_eq!(t.output, 0.0);
        let t = pid.update(0.1, 0.0, 0.0, 0.1, 0.0);
        assert!((t.output - 0.205).abs() < 1e-12, "{t:?}");
    }
}
