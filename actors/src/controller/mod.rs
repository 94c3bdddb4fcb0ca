//! The controller actor: follows `control/goal` with per-axis PID on pose error (x, y, z in the
//! world frame, yaw), feed-forward of the reference velocity, and the hard standoff guard; the
//! result, rotated into the body frame, is the normalised wrench on `vehicle/command`.
//!
//! It runs on navigation data: every `nav/state` message gives one control step (so its rate
//! is the vehicle's rate). No navigation for `nav_timeout_s` means zero thrust. Navigation
//! without a position (a vehicle that knows only its depth and heading) steers depth and
//! heading only: nothing is pushed north or east on a guess.
//!
//! Several voices may ask for goals; the [`arbiter`] decides which one flies.

pub mod arbiter;
pub mod guard;
pub mod guidance;
pub mod pid;
pub mod route;

use std::time::Duration;

use aquachat_runtime::msg::{
    CaptureReason, CaptureRequest, ControlFeedback, ControlGoal, ControlStatus, GoalState,
    NavState, Pose, VehicleCommand, Wrench, wrap_angle,
};
use aquachat_runtime::topics::{
    CAMERA_CAPTURE, CONTROL_FEEDBACK, CONTROL_GOAL, CONTROL_STATUS, NAV_STATE, VEHICLE_COMMAND,
    VEHICLE_STATUS,
};
use aquachat_runtime::{
    Actor, ActorError, ActorInit, ConfigError, Context, Ports, Publisher, async_trait,
};
use serde::Deserialize;

use arbiter::{Arbiter, Overridden, Verdict};
use guidance::{Guidance, GuidanceConfig, Reference};
use pid::{Pid, PidGains};

/// `[controller]`.
#[derive(Debug, Clone, PartialEq, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct ControllerConfig {
    /// Reference generation.
    pub guidance: GuidanceConfig,
    /// PID gains per axis. Output is normalised thrust (1 = full authority).
    pub gains: AxisGains,
    /// Thrust that holds a speed through the water, per body axis.
    pub feedforward: Feedforward,
    /// `control/feedback` rate, Hz (state changes are sent at once).
    pub feedback_hz: f64,
    /// Zero thrust when navigation is older than this, s.
    pub nav_timeout_s: f64,
    /// The reference keeps this much beyond the site's minimum standoff from any net, m.
    pub guard_margin_m: f64,
}

/// Gains of the four controlled axes.
#[derive(Debug, Clone, Copy, PartialEq, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct AxisGains {
    /// North position.
    pub x: PidGains,
    /// East position.
    pub y: PidGains,
    /// Depth.
    pub z: PidGains,
    /// Heading.
    pub yaw: PidGains,
}

/// Normalised thrust needed to hold a speed `s` on an axis: `lin * s + quad * s * |s|`
/// (m/s for the linear axes, rad/s for yaw). For the kinematic vehicle `lin = 1 / max speed`;
/// for a damped model, damping divided by the axis' authority.
#[derive(Debug, Clone, Copy, PartialEq, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Feedforward {
    /// Surge `[lin, quad]`.
    pub surge: [f64; 2],
    /// Sway.
    pub sway: [f64; 2],
    /// Heave.
    pub heave: [f64; 2],
    /// Yaw.
    pub yaw: [f64; 2],
}

impl Default for ControllerConfig {
    /// Tuned for the `kinematic` vehicle's default limits (1 m/s surge, 0.7 m/s sway and
    /// heave, 1 rad/s yaw, 0.3 s lag).
    fn default() -> Self {
        let axis = |kp, ki, kd| PidGains {
            kp,
            ki,
            kd,
            i_limit: 0.3,
            out_limit: 1.0,
        };
        Self {
            guidance: GuidanceConfig::default(),
            gains: AxisGains {
                x: axis(1.2, 0.05, 0.3),
                y: axis(1.2, 0.05, 0.3),
                z: axis(1.5, 0.05, 0.3),
                yaw: axis(1.5, 0.02, 0.2),
            },
            feedforward: Feedforward {
                surge: [1.0, 0.0],
                sway: [1.0 / 0.7, 0.0],
                heave: [1.0 / 0.7, 0.0],
                yaw: [1.0, 0.0],
            },
            feedback_hz: 10.0,
            nav_timeout_s: 0.5,
            guard_margin_m: 0.15,
        }
    }
}

impl Default for AxisGains {
    fn default() -> Self {
        ControllerConfig::default().gains
    }
}

impl Default for Feedforward {
    fn default() -> Self {
        ControllerConfig::default().feedforward
    }
}

/// The four PID loops and the feed-forward: one control law, no I/O.
#[derive(Debug, Clone)]
pub struct PoseController {
    x: Pid,
    y: Pid,
    z: Pid,
    yaw: Pid,
    ff: Feedforward,
}

impl PoseController {
    /// Loops at rest.
    pub fn new(gains: &AxisGains, ff: Feedforward) -> Self {
        Self {
            x: Pid::new(gains.x),
            y: Pid::new(gains.y),
            z: Pid::new(gains.z),
            yaw: Pid::new(gains.yaw),
            ff,
        }
    }

    /// The body wrench that drives `nav` toward `reference`. The horizontal demand is formed
    /// in the world frame (so the integral keeps compensating a current while the vehicle
    /// turns) and rotated into the body frame; `guard` may edit it in the world frame.
    pub fn wrench(
        &mut self,
        reference: &Reference,
        nav: &NavState,
        dt: f64,
        guard: impl Fn([f64; 2]) -> [f64; 2],
    ) -> Wrench {
        let (s, c) = nav.attitude.yaw.sin_cos();
        let v = &nav.velocity;
        // Body -> world (yaw only; roll and pitch are passively stable and small).
        let (vx, vy) = (c * v.u - s * v.v, s * v.u + c * v.v);
        let r = &reference.pose.position;
        let p = &nav.position;
        let (fx, fy) = if nav.position_known {
            (
                self.x
                    .update(r.x - p.x, reference.velocity[0], vx, dt, 0.0)
                    .output,
                self.y
                    .update(r.y - p.y, reference.velocity[1], vy, dt, 0.0)
                    .output,
            )
        } else {
            // No position: no horizontal loop, and no integral wound up meanwhile.
            self.x.reset();
            self.y.reset();
            (0.0, 0.0)
        };
        let yaw_error = wrap_angle(reference.pose.yaw - nav.attitude.yaw);
        // Reference velocity in the body frame, for the feed-forward.
        let (vr, wr) = (reference.velocity, reference.yaw_rate);
        let u_ref = c * vr[0] + s * vr[1];
        let v_ref = -s * vr[0] + c * vr[1];
        let ff = |k: [f64; 2], x: f64| k[0] * x + k[1] * x * x.abs();
        let fz = self
            .z
            .update(r.z - p.z, vr[2], v.w, dt, ff(self.ff.heave, vr[2]))
            .output;
        let fyaw = self
            .yaw
            .update(yaw_error, wr, nav.rates.r, dt, ff(self.ff.yaw, wr))
            .output;
        let (u_ff, v_ff) = if nav.position_known {
            (ff(self.ff.surge, u_ref), ff(self.ff.sway, v_ref))
        } else {
            (0.0, 0.0)
        };
        let surge = c * fx + s * fy + u_ff;
        let sway = -s * fx + c * fy + v_ff;
        let [gx, gy] = guard([c * surge - s * sway, s * surge + c * sway]);
        Wrench {
            surge: c * gx + s * gy,
            sway: -s * gx + c * gy,
            heave: fz,
            yaw: fyaw,
        }
        .clamped()
    }
}

fn unit(v: [f64; 3]) -> [f64; 3] {
    let n = (v[0] * v[0] + v[1] * v[1] + v[2] * v[2]).sqrt();
    if n > 1e-9 { v.map(|x| x / n) } else { [0.0; 3] }
}

/// The controller actor.
pub struct Controller {
    cfg: ControllerConfig,
}

impl Controller {
    /// Registry factory: reads `[controller]`.
    pub fn factory(init: &ActorInit<'_>) -> Result<Box<dyn Actor>, ConfigError> {
        let cfg: ControllerConfig = init.config.extract()?;
        init.config.positive("feedback_hz", cfg.feedback_hz)?;
        init.config.positive("nav_timeout_s", cfg.nav_timeout_s)?;
        Ok(Box::new(Controller { cfg }))
    }
}

struct Outputs {
    command: Publisher<VehicleCommand>,
    feedback: Publisher<ControlFeedback>,
    status: Publisher<ControlStatus>,
    capture: Publisher<CaptureRequest>,
}

impl Outputs {
    /// Tells a goal's voice that it will not be flown (any more).
    fn overridden(&self, o: Overridden, stamp_s: f64, at: Pose) {
        tracing::info!(source = ?o.source, goal = o.goal_id, why = %o.why, "goal overridden");
        self.feedback.publish(ControlFeedback {
            stamp_s,
            goal_id: o.goal_id,
            source: o.source,
            state: GoalState::Overridden,
            progress: 0.0,
            reference: at,
            error_m: 0.0,
            on_path: false,
            tangent: [0.0; 3],
            message: Some(o.why),
        });
    }
}

struct Active {
    id: u64,
    source: aquachat_runtime::msg::GoalSource,
    guidance: Guidance,
    state: GoalState,
    last_feedback_s: f64,
}

#[async_trait]
impl Actor for Controller {
    fn ports(&self) -> Ports {
        Ports::new()
            .input(&NAV_STATE)
            .input(&CONTROL_GOAL)
            .optional_input(&VEHICLE_STATUS)
            .output(&VEHICLE_COMMAND)
            .output(&CONTROL_FEEDBACK)
            .output(&CONTROL_STATUS)
            .output(&CAMERA_CAPTURE)
    }

    async fn run(&mut self, ctx: &Context) -> Result<(), ActorError> {
        let mut nav_in = ctx.subscribe(&NAV_STATE)?;
        let mut goals = ctx.subscribe(&CONTROL_GOAL)?;
        let mut statuses = ctx.subscribe(&VEHICLE_STATUS)?;
        let out = Outputs {
            command: ctx.publisher(&VEHICLE_COMMAND)?,
            feedback: ctx.publisher(&CONTROL_FEEDBACK)?,
            status: ctx.publisher(&CONTROL_STATUS)?,
            capture: ctx.publisher(&CAMERA_CAPTURE)?,
        };
        let site = ctx.site().clone();
        let mut law = PoseController::new(&self.cfg.gains, self.cfg.feedforward);
        let mut active: Option<Active> = None;
        let mut pending: Option<ControlGoal> = None;
        let mut last_nav: Option<NavState> = None;
        let mut captures: u64 = 0;
        let mut arbiter = Arbiter::new();
        out.status.publish(ControlStatus {
            stamp_s: ctx.now_s(),
            holder: None,
        });
        let here = |nav: &Option<NavState>| {
            nav.map(|n| Pose {
                position: n.position,
                yaw: n.attitude.yaw,
            })
            .unwrap_or_default()
        };
        let timeout = Duration::from_secs_f64(self.cfg.nav_timeout_s);
        loop {
            tokio::select! {
                biased;
                goal = goals.recv() => {
                    let Some(goal) = goal else { break };
                    let before = arbiter.holder();
                    let verdict = arbiter.on_goal(&goal);
                    if arbiter.holder() != before {
                        out.status.publish(ControlStatus { stamp_s: ctx.now_s(), holder: arbiter.holder() });
                    }
                    match verdict {
                        Verdict::Fly { stopped } => {
                            if let Some(o) = stopped {
                                out.overridden(o, ctx.now_s(), here(&last_nav));
                            }
                            pending = Some(goal);
                        }
                        Verdict::Refuse(o) => out.overridden(o, ctx.now_s(), here(&last_nav)),
                        Verdict::Released => {}
                    }
                }
                st = statuses.recv() => {
                    let Some(st) = st else { break };
                    if let Some(o) = arbiter.on_autopilot(st.failsafe.as_deref()) {
                        tracing::warn!(why = %o.why, "the autopilot took over: neutral input only");
                        out.overridden(o, ctx.now_s(), here(&last_nav));
                        active = None;
                        pending = None;
                    }
                }
                nav = nav_in.recv() => {
                    let Some(nav) = nav else { break };
                    let dt = last_nav.map_or(0.0, |l| (nav.stamp_s - l.stamp_s).clamp(0.0, 0.5));
                    last_nav = Some(nav);
                    if let Some(goal) = pending.take() {
                        active = Some(Active {
                            id: goal.id,
                            source: goal.source,
                            guidance: Guidance::start(&goal.kind, &nav, &site, &self.cfg.guidance),
                            state: GoalState::Active,
                            last_feedback_s: f64::NEG_INFINITY,
                        });
                    }
                    let Some(goal) = active.as_mut().filter(|_| !arbiter.autopilot_holds()) else {
                        out.command.publish(VehicleCommand { stamp_s: nav.stamp_s, ..VehicleCommand::default() });
                        continue;
                    };
                    let step = goal.guidance.step(&nav);
                    let wrench = match &step.reference {
                        // The standoff guard knows where the nets are only from where the
                        // vehicle is.
                        Some(reference) if nav.position_known => {
                            let mut reference = *reference;
                            guard::clamp_reference(&mut reference, &site, self.cfg.guard_margin_m);
                            law.wrench(&reference, &nav, dt, |f| guard::limit_force(&nav.position, f, &site))
                        }
                        Some(reference) => law.wrench(reference, &nav, dt, |f| f),
                        None => Wrench::ZERO,
                    };
                    out.command.publish(VehicleCommand { stamp_s: nav.stamp_s, wrench, ..VehicleCommand::default() });
                    for _ in 0..step.captures_due {
                        captures += 1;
                        out.capture.publish(CaptureRequest {
                            stamp_s: nav.stamp_s,
                            seq: captures,
                            reason: CaptureReason::Interval,
                            position: nav.position,
                        });
                    }
                    let changed = step.state != goal.state;
                    let due = nav.stamp_s - goal.last_feedback_s >= 1.0 / self.cfg.feedback_hz - 1e-9;
                    if changed && step.state != GoalState::Active {
                        arbiter.on_goal_ended(goal.id);
                    }
                    if changed || due {
                        goal.state = step.state;
                        goal.last_feedback_s = nav.stamp_s;
                        let reference = step.reference.unwrap_or_default();
                        out.feedback.publish(ControlFeedback {
                            stamp_s: nav.stamp_s,
                            goal_id: goal.id,
                            source: goal.source,
                            state: step.state,
                            progress: step.progress,
                            reference: reference.pose,
                            error_m: reference.pose.position.distance(&nav.position),
                            on_path: reference.on_path,
                            tangent: unit(reference.velocity),
                            message: None,
                        });
                    }
                }
                _ = ctx.clock().sleep(timeout), if last_nav.is_some() => {
                    tracing::warn!(timeout_s = self.cfg.nav_timeout_s, "no navigation data: zero thrust");
                    out.command.publish(VehicleCommand { stamp_s: ctx.now_s(), ..VehicleCommand::default() });
                    last_nav = None;
                }
            }
        }
        Ok(())
    }

    async fn stop(&mut self, ctx: &Context) -> Result<(), ActorError> {
        ctx.publisher(&VEHICLE_COMMAND)?.publish(VehicleCommand {
            stamp_s: ctx.now_s(),
            ..VehicleCommand::default()
        });
        Ok(())
    }
}
