//! The kinematic vehicle of the AquaChat paper, equation (1):
//! `x' = v cos(theta), y' = v sin(theta), z' = v_z, theta' = omega`, with each velocity
//! following its demand with a first-order lag and saturating at its limit.
//!
//! The paper's equation has no sway; a BlueROV2 does (it is holonomic in the horizontal
//! plane), and the inspection helix needs it: it moves along the net while looking at it. So
//! the horizontal kinematics here are `x' = u cos(theta) - v sin(theta)`,
//! `y' = u sin(theta) + v cos(theta)`, which is equation (1) when the sway `v` is zero.
//! The water current adds to the ground velocity. This is the fast backend for planning and
//! mission tests; the 6-DoF BlueROV2 is the one that judges control.

use aquachat_runtime::ConfigError;
use aquachat_runtime::backend::{Capabilities, Telemetry, VehicleBackend, VehicleError};
use aquachat_runtime::msg::{
    Attitude, BodyRates, BodyVelocity, LinkState, NavState, Position, VehicleMode, VehicleStatus,
    Wrench, wrap_angle,
};
use aquachat_runtime::registry::BackendInit;
use aquachat_runtime::site::{BasePose, Navigation};
use async_trait::async_trait;
use serde::Deserialize;

use super::sim_core::{BatteryModel, SimCore};
use crate::noise::Gaussian;

/// `[vehicle.kinematic]`.
#[derive(Debug, Clone, PartialEq, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct KinematicConfig {
    /// Top surge speed, m/s (wrench surge = 1).
    pub max_surge_m_s: f64,
    /// Top sway speed, m/s.
    pub max_sway_m_s: f64,
    /// Top heave speed, m/s.
    pub max_heave_m_s: f64,
    /// Top yaw rate, rad/s.
    pub max_yaw_rate_rad_s: f64,
    /// Time constant of the velocity response, s.
    pub time_constant_s: f64,
    /// Integration step, s.
    pub step_s: f64,
    /// Noise on the navigation position, m (0 = navigation is the truth).
    pub position_noise_m: f64,
    /// Noise on the navigation heading, rad.
    pub yaw_noise_rad: f64,
    /// Start here instead of at the world's base.
    pub initial: Option<BasePose>,
    /// Battery capacity, Wh (0 = no battery model).
    pub battery_wh: f64,
    /// Power drawn when idle, W.
    pub hotel_load_w: f64,
    /// Power drawn at full thrust on every axis, W.
    pub thrust_load_w: f64,
}

impl Default for KinematicConfig {
    fn default() -> Self {
        Self {
            max_surge_m_s: 1.0,
            max_sway_m_s: 0.7,
            max_heave_m_s: 0.7,
            max_yaw_rate_rad_s: 1.0,
            time_constant_s: 0.3,
            step_s: 0.01,
            position_noise_m: 0.0,
            yaw_noise_rad: 0.0,
            initial: None,
            battery_wh: 266.0,
            hotel_load_w: 20.0,
            thrust_load_w: 600.0,
        }
    }
}

/// The model's state, world frame.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct KinematicState {
    /// North, east, down, m.
    pub position: Position,
    /// Heading, rad.
    pub yaw: f64,
    /// Body velocities: surge, sway, heave (m/s), yaw rate (rad/s).
    pub velocity: [f64; 4],
}

/// Plain model: integrate the state under a wrench and a current.
#[derive(Debug, Clone)]
pub struct KinematicModel {
    cfg: KinematicConfig,
    /// Current state.
    pub state: KinematicState,
}

impl KinematicModel {
    /// A model at rest at `start`.
    pub fn new(cfg: KinematicConfig, start: BasePose) -> Self {
        Self {
            state: KinematicState {
                position: Position::new(start.x, start.y, start.z),
                yaw: start.yaw_deg.to_radians(),
                velocity: [0.0; 4],
            },
            cfg,
        }
    }

    /// Advances by `dt` under `wrench` (normalised) with a world-frame current.
    pub fn step(&mut self, dt: f64, wrench: &Wrench, current: [f64; 3]) {
        let c = &self.cfg;
        let demand = [
            wrench.surge * c.max_surge_m_s,
            wrench.sway * c.max_sway_m_s,
            wrench.heave * c.max_heave_m_s,
            wrench.yaw * c.max_yaw_rate_rad_s,
        ];
        let alpha = 1.0 - (-dt / c.time_constant_s.max(1e-3)).exp();
        let s = &mut self.state;
        for (v, d) in s.velocity.iter_mut().zip(demand) {
            *v += alpha * (d - *v);
        }
        let [u, v, w, r] = s.velocity;
        let (sy, cy) = s.yaw.sin_cos();
        s.position.x += (u * cy - v * sy + current[0]) * dt;
        s.position.y += (u * sy + v * cy + current[1]) * dt;
        // The surface stops an ascent.
        s.position.z = (s.position.z + (w + current[2]) * dt).max(0.0);
        s.yaw = wrap_angle(s.yaw + r * dt);
    }
}

/// The `kinematic` vehicle backend.
pub struct Kinematic {
    model: KinematicModel,
    core: SimCore,
    mode: VehicleMode,
    current: [f64; 3],
    noise: Gaussian,
}

impl Kinematic {
    /// Registry factory: reads `[vehicle.kinematic]`.
    pub fn factory(init: &BackendInit<'_>) -> Result<Box<dyn VehicleBackend>, ConfigError> {
        let cfg: KinematicConfig = init.config.extract()?;
        for (key, v) in [
            ("max_surge_m_s", cfg.max_surge_m_s),
            ("max_sway_m_s", cfg.max_sway_m_s),
            ("max_heave_m_s", cfg.max_heave_m_s),
            ("max_yaw_rate_rad_s", cfg.max_yaw_rate_rad_s),
            ("time_constant_s", cfg.time_constant_s),
            ("step_s", cfg.step_s),
        ] {
            init.config.positive(key, v)?;
        }
        let start = cfg.initial.unwrap_or(init.site.world.base);
        let c = init.site.world.water.current;
        Ok(Box::new(Kinematic {
            core: SimCore::new(
                cfg.step_s,
                BatteryModel::full(cfg.battery_wh, cfg.hotel_load_w),
            ),
            model: KinematicModel::new(cfg, start),
            mode: VehicleMode::Manual,
            current: [c.north_m_s, c.east_m_s, c.down_m_s],
            noise: Gaussian::new(init.seed, 0),
        }))
    }

    fn telemetry(&mut self, now_s: f64) -> Telemetry {
        let s = self.model.state;
        let truth = NavState {
            stamp_s: now_s,
            position: s.position,
            attitude: Attitude {
                roll: 0.0,
                pitch: 0.0,
                yaw: s.yaw,
            },
            velocity: BodyVelocity {
                u: s.velocity[0],
                v: s.velocity[1],
                w: s.velocity[2],
            },
            rates: BodyRates {
                p: 0.0,
                q: 0.0,
                r: s.velocity[3],
            },
            position_known: true,
        };
        let cfg = &self.model.cfg;
        let (pn, yn) = (cfg.position_noise_m, cfg.yaw_noise_rad);
        let mut nav = truth;
        nav.position.x += self.noise.scaled(pn);
        nav.position.y += self.noise.scaled(pn);
        nav.position.z = (nav.position.z + self.noise.scaled(pn * 0.1)).max(0.0);
        nav.attitude.yaw = wrap_angle(nav.attitude.yaw + self.noise.scaled(yn));
        Telemetry {
            nav,
            status: VehicleStatus {
                stamp_s: now_s,
                armed: self.core.armed(),
                mode: self.mode,
                link: LinkState::Ok,
                battery: self.core.battery().state(),
                leak: false,
                backend: "kinematic".into(),
                autopilot_mode: None,
                link_error: None,
                refused: None,
                failsafe: None,
            },
            truth: Some(truth),
        }
    }
}

#[async_trait]
impl VehicleBackend for Kinematic {
    fn capabilities(&self) -> Capabilities {
        Capabilities {
            kind: "kinematic",
            simulated: true,
            axes: [true; 4],
            max_speed_m_s: self.model.cfg.max_surge_m_s,
            max_depth_m: None,
            modes: vec![VehicleMode::Manual],
            navigation: Navigation::Position,
        }
    }

    async fn arm(&mut self, armed: bool) -> Result<(), VehicleError> {
        self.core.arm(armed);
        Ok(())
    }

    async fn set_mode(&mut self, mode: VehicleMode) -> Result<(), VehicleError> {
        if mode != VehicleMode::Manual {
            return Err(VehicleError::Rejected(format!(
                "the kinematic vehicle has no {mode:?} mode"
            )));
        }
        self.mode = mode;
        Ok(())
    }

    async fn command(&mut self, wrench: Wrench) -> Result<(), VehicleError> {
        self.core.command(wrench);
        Ok(())
    }

    async fn update(&mut self, now_s: f64) -> Result<Telemetry, VehicleError> {
        let (model, current) = (&mut self.model, self.current);
        self.core.advance(now_s, |dt, w| {
            model.step(dt, w, current);
            let effort = (w.surge.abs() + w.sway.abs() + w.heave.abs() + w.yaw.abs()) / 4.0;
            effort * model.cfg.thrust_load_w
        });
        Ok(self.telemetry(now_s))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn model() -> KinematicModel {
        KinematicModel::new(
            KinematicConfig::default(),
            BasePose {
                x: 0.0,
                y: 0.0,
                z: 1.0,
                yaw_deg: 90.0,
            },
        )
    }

    #[test]
    fn surge_at_east_heading_moves_east_at_the_speed_limit() {
        let mut m = model();
        let full = Wrench {
            surge: 1.0,
            ..Wrench::ZERO
        };
        for _ in 0..1000 {
            m.step(0.01, &full, [0.0; 3]);
        }
        assert!((m.state.velocity[0] - 1.0).abs() < 1e-9);
        // 10 s at 1 m/s, less the lag of one time constant.
        assert!(
            (m.state.position.y - (10.0 - 0.3)).abs() < 0.01,
            "{:?}",
            m.state
        );
        assert!(m.state.position.x.abs() < 1e-9);
    }

    #[test]
    fn first_order_response_reaches_63_percent_in_one_time_constant() {
        let mut m = model();
        let half = Wrench {
            heave: 0.5,
            ..Wrench::ZERO
        };
        for _ in 0..30 {
            m.step(0.01, &half, [0.0; 3]);
        }
        let v = m.state.velocity[2] / (0.5 * 0.7);
        assert!((v - (1.0 - (-1.0f64).exp())).abs() < 1e-9, "{v}");
    }

    #[test]
    fn current_drifts_the_vehicle_and_the_surface_stops_it() {
        let mut m = model();
        for _ in 0..100 {
            m.step(0.01, &Wrench::ZERO, [0.2, 0.0, -1.0]);
        }
        assert!((m.state.position.x - 0.2).abs() < 1e-9);
        assert_eq!(m.state.position.z, 0.0);
    }
}
