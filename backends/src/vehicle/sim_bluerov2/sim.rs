//! The whole simulated vehicle: model, thrusters, current, sensors and navigation, stepped
//! by the caller.

use nalgebra::{Vector3, Vector6};
use serde::{Deserialize, Serialize};

use super::current::{Current, CurrentConfig};
use super::dynamics::{Model, State};
use super::estimator::{Estimate, Navigator};
use super::params::Params;
use super::sensors::{SensorConfig, Sensors};
use super::thrusters::{Allocator, ThrusterBank, sanitise_unit};
use super::{ConfigError, check_finite};

/// Default and longest integration sub-step, s: `step(dt)` splits `dt` into equal sub-steps
/// no longer than this (100 Hz), well inside RK4's stability region for this vehicle.
pub const MAX_STEP_S: f64 = 0.01;

/// Shortest sub-step `set_max_step` accepts, s: below it the cost grows with no gain.
const MIN_STEP_S: f64 = 1e-4;

/// Longest time one `step` call advances, s: a runaway `dt` must not hang the caller.
const MAX_CALL_S: f64 = 3600.0;

/// Where the vehicle starts: NED position (m) and yaw (rad), level and at rest.
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Pose {
    /// North, east, down, m.
    pub position: [f64; 3],
    /// Heading, rad, 0 = north.
    pub yaw: f64,
}

/// A simulated BlueROV2. Deterministic for a seed: no clock, no threads, no global state.
#[derive(Debug, Clone)]
pub struct Sim {
    model: Model,
    allocator: Allocator,
    thrusters: ThrusterBank,
    current: Current,
    sensors: Sensors,
    navigator: Navigator,
    truth: State,
    wrench: [f64; 4],
    max_step_s: f64,
    time_s: f64,
}

impl Sim {
    /// A vehicle at rest at `initial`, thrusters off. Fails with the first configuration
    /// value it cannot run with.
    pub fn new(
        params: Params,
        sensors: SensorConfig,
        current: CurrentConfig,
        seed: u64,
        initial: Pose,
    ) -> Result<Self, ConfigError> {
        params.validate()?;
        sensors.validate()?;
        current.validate()?;
        for (i, v) in initial.position.iter().enumerate() {
            check_finite(&format!("initial.position[{i}]"), *v)?;
        }
        check_finite("initial.yaw", initial.yaw)?;

        let truth = State::at_rest(Vector3::from(initial.position), initial.yaw);
        let allocator = Allocator::new(&params);
        Ok(Self {
            model: Model::new(&params),
            thrusters: ThrusterBank::new(
                allocator.thruster_count(),
                params.thruster_time_constant_s,
            ),
            allocator,
            current: Current::new(&current, seed),
            sensors: Sensors::new(&sensors, seed),
            navigator: Navigator::new(&truth, sensors.usbl_fix_gain),
            truth,
            wrench: [0.0; 4],
            max_step_s: MAX_STEP_S,
            time_s: 0.0,
        })
    }

    /// Demands the normalised body wrench `[surge, sway, heave, yaw]`, each in [-1, 1]
    /// (clamped; NaN counts as 0), times `Allocator::authority`. Held until the next call.
    pub fn set_wrench(&mut self, normalised: [f64; 4]) {
        let tau = self.allocator.wrench_from_normalised(normalised);
        self.allocator
            .allocate_into(&tau, self.thrusters.commanded_mut());
        self.wrench = normalised.map(sanitise_unit);
    }

    /// Demands a full 6-DoF body wrench `[X, Y, Z, K, M, N]` (N, N m), as an autopilot that
    /// also controls roll and pitch would; allocated like [`set_wrench`](Self::set_wrench),
    /// keeping its direction when a thruster saturates. Non-finite components count as 0.
    pub fn set_body_wrench(&mut self, tau: Vector6<f64>) {
        let tau = tau.map(|v| if v.is_finite() { v } else { 0.0 });
        self.allocator
            .allocate_into(&tau, self.thrusters.commanded_mut());
        let authority = self.allocator.authority();
        let axes = [0usize, 1, 2, 5];
        self.wrench = std::array::from_fn(|i| {
            let a = authority[i];
            if a > 0.0 {
                sanitise_unit(tau[axes[i]] / a)
            } else {
                0.0
            }
        });
    }

    /// Sets the longest integration sub-step, clamped to [0.1 ms, `MAX_STEP_S`]; NaN is
    /// ignored.
    pub fn set_max_step(&mut self, max_step_s: f64) {
        if !max_step_s.is_nan() {
            self.max_step_s = max_step_s.clamp(MIN_STEP_S, MAX_STEP_S);
        }
    }

    /// Advances the vehicle by `dt` seconds in equal sub-steps no longer than the max step
    /// (`MAX_STEP_S` unless set). A non-finite or non-positive `dt` does nothing; more than
    /// an hour is cut to an hour.
    pub fn step(&mut self, dt: f64) {
        if !(dt.is_finite() && dt > 0.0) {
            return;
        }
        let dt = dt.min(MAX_CALL_S);
        // The slack keeps 0.07 / 0.01 = 7.000000000000001 at 7 sub-steps, not 8.
        let count = (dt / self.max_step_s * (1.0 - 1e-12)).ceil().max(1.0);
        let h = dt / count;
        for _ in 0..count as u64 {
            self.substep(h);
        }
    }

    fn substep(&mut self, h: f64) {
        // Thrust averaged over the sub-step and current held over it.
        self.thrusters.step(h);
        let tau: Vector6<f64> = self.allocator.wrench_of(self.thrusters.mean());
        let water = self.current.velocity_ned();
        self.truth = self.model.step_rk4(&self.truth, &tau, &water, h);
        self.current.step(h);
        self.time_s += h;
        let readings = self.sensors.sample(self.time_s, h, &self.truth);
        self.navigator.update(h, &readings);
    }

    /// The true state, for metrics and tests.
    pub fn truth(&self) -> &State {
        &self.truth
    }

    /// The navigation estimate from the sensors, for control.
    pub fn estimate(&self) -> &Estimate {
        self.navigator.estimate()
    }

    /// Delivered thrust per thruster, N, in `Params::thrusters` order.
    pub fn thrusts(&self) -> &[f64] {
        self.thrusters.actual()
    }

    /// The normalised wrench in force, after clamping.
    pub fn wrench(&self) -> [f64; 4] {
        self.wrench
    }

    /// The allocator, for its authority and the thruster geometry.
    pub fn allocator(&self) -> &Allocator {
        &self.allocator
    }

    /// The model, for energy and derivatives.
    pub fn model(&self) -> &Model {
        &self.model
    }

    /// True water velocity in NED now, m/s.
    pub fn current_ned(&self) -> Vector3<f64> {
        self.current.velocity_ned()
    }

    /// Simulated time since `new`, s.
    pub fn time_s(&self) -> f64 {
        self.time_s
    }
}
