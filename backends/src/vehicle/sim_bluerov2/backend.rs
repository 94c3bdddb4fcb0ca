//! The `sim_bluerov2` vehicle backend: the 6-DoF model behind the [`VehicleBackend`] trait.
//! Navigation comes from the simulated sensors through the estimator; the true state goes
//! out as well (`sim/truth`), for metrics and plots, never for control.

use aquachat_runtime::ConfigError;
use aquachat_runtime::backend::{Capabilities, Telemetry, VehicleBackend, VehicleError};
use aquachat_runtime::msg::{
    Attitude, BodyRates, BodyVelocity, LinkState, NavState, Position, VehicleMode, VehicleStatus,
    Wrench,
};
use aquachat_runtime::registry::BackendInit;
use aquachat_runtime::site::{BasePose, Navigation};
use async_trait::async_trait;
use nalgebra::{UnitQuaternion, Vector3};
use serde::Deserialize;

use super::{AttitudeHold, CurrentConfig, Params, Pose, SensorConfig, Sim};
use crate::vehicle::sim_core::{BatteryModel, SimCore};

/// `[vehicle.sim_bluerov2]`.
#[derive(Debug, Clone, PartialEq, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct SimBlueRov2Config {
    /// `heavy` (8 thrusters, von Benzon et al. 2022) or `standard` (6 thrusters, Wu 2018).
    pub preset: Preset,
    /// Sensor rates and noise.
    pub sensors: SensorConfig,
    /// Longest integration step, s (at most 0.01: RK4 at 100 Hz or faster).
    pub step_s: f64,
    /// Start here instead of at the world's base.
    pub initial: Option<BasePose>,
    /// Battery capacity, Wh (0 = no battery model).
    pub battery_wh: f64,
    /// Power drawn with the thrusters idle, W.
    pub hotel_load_w: f64,
    /// Autopilot mode at start: `stabilize` (roll and pitch held level, as ArduSub does) or
    /// `manual` (thrust only; the Heavy then pitches freely).
    pub mode: VehicleMode,
    /// Natural frequency of the autopilot's roll and pitch hold, rad/s.
    pub attitude_bandwidth_rad_s: f64,
}

/// Vehicle presets.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Preset {
    /// BlueROV2 Heavy.
    #[default]
    Heavy,
    /// BlueROV2 with the standard 6 thrusters.
    Standard,
}

impl Default for SimBlueRov2Config {
    fn default() -> Self {
        Self {
            preset: Preset::Heavy,
            sensors: SensorConfig::default(),
            step_s: super::MAX_STEP_S,
            initial: None,
            battery_wh: 266.0,
            hotel_load_w: 20.0,
            mode: VehicleMode::Stabilize,
            attitude_bandwidth_rad_s: 4.0,
        }
    }
}

/// Electrical power of a T200 per newton of thrust to the 3/2: about 390 W at 51 N (16 V).
const T200_W_PER_N_1_5: f64 = 1.07;

/// The simulated BlueROV2.
pub struct SimBlueRov2 {
    sim: Sim,
    hold: AttitudeHold,
    mode: VehicleMode,
    core: SimCore,
}

impl SimBlueRov2 {
    /// Registry factory: reads `[vehicle.sim_bluerov2]`; the current comes from the world.
    pub fn factory(init: &BackendInit<'_>) -> Result<Box<dyn VehicleBackend>, ConfigError> {
        let cfg: SimBlueRov2Config = init.config.extract()?;
        init.config.positive("step_s", cfg.step_s)?;
        init.config
            .positive("attitude_bandwidth_rad_s", cfg.attitude_bandwidth_rad_s)?;
        if !matches!(cfg.mode, VehicleMode::Manual | VehicleMode::Stabilize) {
            return Err(init.config.error(
                "mode",
                "the simulated BlueROV2 flies in `manual` or `stabilize`",
            ));
        }
        let params = params_of(cfg.preset);
        let start = cfg.initial.unwrap_or(init.site.world.base);
        let c = init.site.world.water.current;
        let current = CurrentConfig {
            mean: [c.north_m_s, c.east_m_s, c.down_m_s],
            sigma: c.sigma_m_s,
            tau_s: c.tau_s,
        };
        let initial = Pose {
            position: [start.x, start.y, start.z],
            yaw: start.yaw_deg.to_radians(),
        };
        let mut sim = Sim::new(params, cfg.sensors, current, init.seed, initial).map_err(|e| {
            // The model names the field in its own terms; point at the deployment's key.
            let key = if e.field.starts_with("current") {
                "world.water.current".to_string()
            } else {
                e.field.clone()
            };
            init.config.error(&key, e.reason.clone())
        })?;
        sim.set_max_step(cfg.step_s);
        Ok(Box::new(SimBlueRov2 {
            hold: AttitudeHold::for_params(
                &params_of(cfg.preset),
                cfg.attitude_bandwidth_rad_s,
                0.9,
            ),
            sim,
            mode: cfg.mode,
            core: SimCore::new(
                cfg.step_s.min(super::MAX_STEP_S),
                BatteryModel::full(cfg.battery_wh, cfg.hotel_load_w),
            ),
        }))
    }

    fn telemetry(&self, now_s: f64) -> Telemetry {
        let t = self.sim.truth();
        let truth = nav_state(
            now_s,
            &t.position,
            &t.attitude,
            &t.body_velocity(),
            &t.rates(),
        );
        let e = self.sim.estimate();
        let nav = nav_state(now_s, &e.position, &e.attitude, &e.velocity, &e.rates);
        Telemetry {
            nav,
            status: VehicleStatus {
                stamp_s: now_s,
                armed: self.core.armed(),
                mode: self.mode,
                link: LinkState::Ok,
                battery: self.core.battery().state(),
                leak: false,
                backend: "sim_bluerov2".into(),
                autopilot_mode: None,
                link_error: None,
                refused: None,
                failsafe: None,
            },
            truth: Some(truth),
        }
    }
}

fn params_of(preset: Preset) -> Params {
    match preset {
        Preset::Heavy => Params::heavy(),
        Preset::Standard => Params::standard(),
    }
}

fn nav_state(
    stamp_s: f64,
    p: &Vector3<f64>,
    q: &UnitQuaternion<f64>,
    v: &Vector3<f64>,
    w: &Vector3<f64>,
) -> NavState {
    let (roll, pitch, yaw) = q.euler_angles();
    NavState {
        stamp_s,
        position: Position::new(p.x, p.y, p.z),
        attitude: Attitude { roll, pitch, yaw },
        velocity: BodyVelocity {
            u: v.x,
            v: v.y,
            w: v.z,
        },
        rates: BodyRates {
            p: w.x,
            q: w.y,
            r: w.z,
        },
        position_known: true,
    }
}

#[async_trait]
impl VehicleBackend for SimBlueRov2 {
    fn capabilities(&self) -> Capabilities {
        Capabilities {
            kind: "sim_bluerov2",
            simulated: true,
            axes: [true; 4],
            max_speed_m_s: 1.0,
            max_depth_m: Some(100.0),
            modes: vec![VehicleMode::Manual, VehicleMode::Stabilize],
            navigation: Navigation::Position,
        }
    }

    async fn arm(&mut self, armed: bool) -> Result<(), VehicleError> {
        self.core.arm(armed);
        Ok(())
    }

    async fn set_mode(&mut self, mode: VehicleMode) -> Result<(), VehicleError> {
        match mode {
            VehicleMode::Manual | VehicleMode::Stabilize => {
                self.mode = mode;
                Ok(())
            }
            other => Err(VehicleError::Rejected(format!(
                "the simulated BlueROV2 has no {other:?} mode; the controller holds depth and position"
            ))),
        }
    }

    async fn command(&mut self, wrench: Wrench) -> Result<(), VehicleError> {
        self.core.command(wrench);
        Ok(())
    }

    async fn update(&mut self, now_s: f64) -> Result<Telemetry, VehicleError> {
        let stabilize = self.mode == VehicleMode::Stabilize && self.core.armed();
        let (sim, hold) = (&mut self.sim, &self.hold);
        // The autopilot runs at the integration rate, on its own AHRS (the estimate).
        self.core.advance(now_s, |h, w| {
            let mut tau = sim
                .allocator()
                .wrench_from_normalised([w.surge, w.sway, w.heave, w.yaw]);
            if stabilize {
                let e = sim.estimate();
                let (roll, pitch, _) = e.attitude.euler_angles();
                let [k, m] = hold.moments(roll, pitch, e.rates.x, e.rates.y);
                tau[3] += k;
                tau[4] += m;
            }
            sim.set_body_wrench(tau);
            sim.step(h);
            sim.thrusts()
                .iter()
                .map(|f| T200_W_PER_N_1_5 * f.abs().powf(1.5))
                .sum()
        });
        Ok(self.telemetry(now_s))
    }
}
