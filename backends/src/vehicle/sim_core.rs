//! What every simulated vehicle does alike, whatever its model: arming gates the wrench, time
//! is stepped up to the clock in steps no longer than the model's, and the battery drains
//! with the power drawn. A model supplies one step; [`SimCore`] does the rest.

use aquachat_runtime::msg::{Battery, Wrench};

/// Arming, stepping and the battery of a simulated vehicle.
#[derive(Debug, Clone)]
pub struct SimCore {
    armed: bool,
    wrench: Wrench,
    time_s: Option<f64>,
    max_step_s: f64,
    battery: BatteryModel,
}

/// A battery drained by a constant hotel load and the power the thrusters draw.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct BatteryModel {
    /// Capacity, Wh (0: the vehicle reports no battery).
    pub capacity_wh: f64,
    /// Power drawn with the thrusters idle, W.
    pub hotel_load_w: f64,
    /// Energy left, Wh.
    pub energy_wh: f64,
}

impl BatteryModel {
    /// A full battery.
    pub fn full(capacity_wh: f64, hotel_load_w: f64) -> Self {
        Self {
            capacity_wh,
            hotel_load_w,
            energy_wh: capacity_wh,
        }
    }

    /// The charge as the vehicle reports it; `None` without a battery model.
    pub fn state(&self) -> Option<Battery> {
        (self.capacity_wh > 0.0).then(|| Battery {
            percent: (100.0 * self.energy_wh / self.capacity_wh).clamp(0.0, 100.0),
            voltage_v: None,
        })
    }
}

impl SimCore {
    /// Disarmed, at rest, not started; steps of at most `max_step_s`.
    pub fn new(max_step_s: f64, battery: BatteryModel) -> Self {
        Self {
            armed: false,
            wrench: Wrench::ZERO,
            time_s: None,
            max_step_s,
            battery,
        }
    }

    /// Arms or disarms; disarming drops the wrench.
    pub fn arm(&mut self, armed: bool) {
        self.armed = armed;
        if !armed {
            self.wrench = Wrench::ZERO;
        }
    }

    /// True when armed.
    pub fn armed(&self) -> bool {
        self.armed
    }

    /// Takes a wrench: clamped to [-1, 1] when armed, zero when not.
    pub fn command(&mut self, wrench: Wrench) {
        self.wrench = if self.armed {
            wrench.clamped()
        } else {
            Wrench::ZERO
        };
    }

    /// The wrench in force.
    pub fn wrench(&self) -> Wrench {
        self.wrench
    }

    /// The battery.
    pub fn battery(&self) -> &BatteryModel {
        &self.battery
    }

    /// Steps the model up to clock time `now_s`: `step(dt, wrench)` advances it by `dt` and
    /// returns the thrusters' power over that step, W. The first call only sets the start.
    pub fn advance(&mut self, now_s: f64, mut step: impl FnMut(f64, &Wrench) -> f64) {
        let mut t = *self.time_s.get_or_insert(now_s);
        while now_s - t > 1e-9 {
            let dt = (now_s - t).min(self.max_step_s);
            let thrust_w = step(dt, &self.wrench);
            self.battery.energy_wh -= (self.battery.hotel_load_w + thrust_w) * dt / 3600.0;
            t += dt;
        }
        self.time_s = Some(now_s);
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_disarmed_vehicle_takes_no_thrust_and_steps_never_exceed_the_limit() {
        let mut core = SimCore::new(0.01, BatteryModel::full(100.0, 36.0));
        let push = Wrench {
            surge: 2.0,
            ..Wrench::ZERO
        };
        core.command(push);
        assert_eq!(core.wrench(), Wrench::ZERO);
        core.arm(true);
        core.command(push);
        assert_eq!(core.wrench().surge, 1.0, "clamped");
        let mut steps = Vec::new();
        core.advance(5.0, |_, _| 0.0);
        core.advance(5.025, |dt, _| {
            steps.push(dt);
            0.0
        });
        assert_eq!(steps.len(), 3);
        assert!(steps.iter().all(|dt| *dt <= 0.01 + 1e-12));
        assert!((steps.iter().sum::<f64>() - 0.025).abs() < 1e-9);
        core.arm(false);
        assert_eq!(core.wrench(), Wrench::ZERO, "disarming drops the wrench");
    }

    #[test]
    fn the_battery_drains_with_the_hotel_load_and_the_thrust() {
        let mut core = SimCore::new(0.5, BatteryModel::full(10.0, 36.0));
        core.advance(0.0, |_, _| 0.0);
        // 100 s at 36 W hotel + 324 W thrust = 10 Wh: the whole battery.
        core.advance(100.0, |_, _| 324.0);
        let left = core.battery().state().map(|b| b.percent);
        assert!(left.is_some_and(|p| p.abs() < 1e-6), "{left:?}");
        assert_eq!(BatteryModel::full(0.0, 20.0).state(), None);
    }
}
