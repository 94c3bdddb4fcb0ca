//! The perception actor: feeds poses, clock ticks and capture requests to the
//! [`Perceiver`] and publishes what it finds.

use std::time::Duration;

use aquachat_runtime::msg::{CameraImage, Coverage, Detection, MissionEvent};
use aquachat_runtime::topics::{
    CAMERA_CAPTURE, CAMERA_IMAGE, MISSION_EVENT, NAV_STATE, PERCEPTION_COVERAGE,
    PERCEPTION_DETECTION, SIM_TRUTH,
};
use aquachat_runtime::{
    Actor, ActorError, ActorInit, ConfigError, Context, Ports, Publisher, async_trait,
};

use super::config::{PerceptionConfig, TickPlan};
use super::perceiver::{Outputs, Perceiver};
use super::tracker::PoseTracker;

/// Warn when no pose has come for this long after the start, s of clock time.
const NO_POSE_WARNING_S: f64 = 10.0;

/// The perception actor.
pub struct Perception {
    cfg: PerceptionConfig,
}

impl Perception {
    /// Registry factory: reads and checks `[perception]`.
    pub fn factory(init: &ActorInit<'_>) -> Result<Box<dyn Actor>, ConfigError> {
        let cfg: PerceptionConfig = init.config.extract()?;
        cfg.check(&init.config)?;
        Ok(Box::new(Perception { cfg }))
    }

    /// An actor with this config (tests, custom binaries).
    pub fn new(cfg: PerceptionConfig) -> Self {
        Self { cfg }
    }
}

struct Publishers {
    detections: Publisher<Detection>,
    coverage: Publisher<Coverage>,
    events: Publisher<MissionEvent>,
    images: Publisher<CameraImage>,
}

impl Publishers {
    fn send(&self, out: Outputs) {
        // Each event after its detection's own message, so a listener of both sees the
        // detection first.
        for d in out.detections {
            self.detections.publish(d);
        }
        for e in out.events {
            self.events.publish(e);
        }
        for c in out.coverage {
            self.coverage.publish(c);
        }
        for i in out.images {
            self.images.publish(i);
        }
    }
}

#[async_trait]
impl Actor for Perception {
    fn ports(&self) -> Ports {
        Ports::new()
            .optional_input(&SIM_TRUTH)
            .optional_input(&NAV_STATE)
            .optional_input(&CAMERA_CAPTURE)
            .output(&PERCEPTION_DETECTION)
            .output(&PERCEPTION_COVERAGE)
            .output(&MISSION_EVENT)
            .output(&CAMERA_IMAGE)
    }

    async fn run(&mut self, ctx: &Context) -> Result<(), ActorError> {
        let mut truth = ctx.sample(&SIM_TRUTH)?;
        let mut nav = ctx.sample(&NAV_STATE)?;
        let mut captures = ctx.subscribe(&CAMERA_CAPTURE)?;
        let out = Publishers {
            detections: ctx.publisher(&PERCEPTION_DETECTION)?,
            coverage: ctx.publisher(&PERCEPTION_COVERAGE)?,
            events: ctx.publisher(&MISSION_EVENT)?,
            images: ctx.publisher(&CAMERA_IMAGE)?,
        };
        let site = ctx.site();
        let perceiver = Perceiver::new(
            &site.world,
            &site.vehicle.camera,
            &self.cfg,
            ctx.seed(),
            ctx.name(),
        );
        for i in perceiver.unplaced_defects() {
            tracing::warn!(
                "world.defects[{i}] names no pen of the world or has a bad size: it cannot be found"
            );
        }
        let mut state = Running::new(perceiver, &self.cfg, ctx.now_s());
        let mut tick = ctx.interval(Duration::from_secs_f64(state.plan.period_s));
        // Poses come at the vehicle's rate and only the newest matters, so they are drained
        // on each tick or capture instead of waking the actor 50 times a second.
        let mut refresh = |poses: &mut PoseTracker, now: f64| {
            if let Some(t) = truth.try_latest() {
                poses.truth(&t, now);
            }
            if let Some(n) = nav.try_latest() {
                poses.nav(&n, now);
            }
        };
        loop {
            tokio::select! {
                biased;
                c = captures.recv() => {
                    if c.is_none() {
                        break;
                    }
                    let now = ctx.now_s();
                    refresh(&mut state.poses, now);
                    out.send(state.on_capture(now));
                }
                t = tick.tick() => {
                    let Some(now) = t else { break };
                    refresh(&mut state.poses, now);
                    out.send(state.on_tick(now));
                }
            }
        }
        Ok(())
    }
}

/// The actor's state while it runs.
struct Running {
    perceiver: Perceiver,
    poses: PoseTracker,
    plan: TickPlan,
    max_pose_age_s: f64,
    started_s: f64,
    ticks_since_frame: u32,
    warned_no_pose: bool,
}

impl Running {
    fn new(perceiver: Perceiver, cfg: &PerceptionConfig, now_s: f64) -> Self {
        Self {
            perceiver,
            poses: PoseTracker::new(),
            plan: cfg.tick_plan(),
            max_pose_age_s: cfg.max_pose_age_s,
            started_s: now_s,
            ticks_since_frame: 0,
            warned_no_pose: false,
        }
    }

    /// A picture was asked for: look now, near a net or not.
    fn on_capture(&mut self, now: f64) -> Outputs {
        let Some(pose) = self.poses.current(now, self.max_pose_age_s) else {
            tracing::debug!("capture request with no fresh pose: nothing to look from");
            return Outputs::default();
        };
        let nav_error = self.poses.nav_error(now, self.max_pose_age_s);
        self.perceiver.capture(&pose, nav_error, now)
    }

    /// Sonar, visibility and coverage on every tick; a video frame on every
    /// `ticks_per_frame`-th while a net is near.
    fn on_tick(&mut self, now: f64) -> Outputs {
        self.ticks_since_frame = self.ticks_since_frame.saturating_add(1);
        let mut out = Outputs {
            coverage: self.perceiver.coverage_updates(now),
            ..Outputs::default()
        };
        let Some(pose) = self.poses.current(now, self.max_pose_age_s) else {
            if !self.warned_no_pose
                && !self.poses.has_any()
                && now - self.started_s >= NO_POSE_WARNING_S
            {
                tracing::warn!(
                    "no pose on sim/truth or nav/state yet: the camera has nothing to look from"
                );
                self.warned_no_pose = true;
            }
            return out;
        };
        out.extend(self.perceiver.watch(&pose, now));
        let frame_due = self
            .plan
            .ticks_per_frame
            .is_some_and(|n| self.ticks_since_frame >= n);
        if frame_due {
            self.ticks_since_frame = 0;
            if self.perceiver.near_a_net(&pose, now) {
                let nav_error = self.poses.nav_error(now, self.max_pose_age_s);
                out.extend(self.perceiver.frame(&pose, nav_error, now));
            }
        }
        out
    }
}
