//! The perception actor in small lockstep deployments, with a test actor flying the vehicle
//! past the net the way the simulator would publish it.

use std::time::{Duration, Instant};

use aquachat_runtime::msg::{
    Attitude, CaptureReason, CaptureRequest, Coverage, Detection, EventKind, MissionEvent,
    NavState, Position, Severity,
};
use aquachat_runtime::plan::DefectKind;
use aquachat_runtime::topics::{
    CAMERA_CAPTURE, MISSION_EVENT, PERCEPTION_COVERAGE, PERCEPTION_DETECTION, SIM_TRUTH,
};
use aquachat_runtime::{
    Actor, ActorError, ActorInit, Bus, ConfigError, Context, Deployment, Ports, Registry,
    Supervisor, async_trait, prepare,
};
use serde::Deserialize;

use super::{ABOUT, KIND, Perception};

/// `[fly_by]`: a straight line at constant speed and heading.
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
struct FlyByConfig {
    from: [f64; 3],
    to: [f64; 3],
    yaw_deg: f64,
    speed_m_s: f64,
    /// Also ask for a picture this often, s.
    #[serde(default)]
    capture_every_s: Option<f64>,
}

/// Publishes `sim/truth` at 10 Hz along the line, then falls silent.
struct FlyBy {
    cfg: FlyByConfig,
}

#[async_trait]
impl Actor for FlyBy {
    fn ports(&self) -> Ports {
        Ports::new().output(&SIM_TRUTH).output(&CAMERA_CAPTURE)
    }

    async fn run(&mut self, ctx: &Context) -> Result<(), ActorError> {
        let truth = ctx.publisher(&SIM_TRUTH)?;
        let captures = ctx.publisher(&CAMERA_CAPTURE)?;
        let [a, b] = [self.cfg.from, self.cfg.to].map(|p| Position::new(p[0], p[1], p[2]));
        let duration_s = a.distance(&b) / self.cfg.speed_m_s;
        let mut tick = ctx.interval(Duration::from_millis(100));
        let mut seq = 0;
        let mut next_capture_s = self.cfg.capture_every_s;
        while let Some(t) = tick.tick().await {
            if t > duration_s {
                break;
            }
            let s = t / duration_s;
            let position = Position::new(
                a.x + s * (b.x - a.x),
                a.y + s * (b.y - a.y),
                a.z + s * (b.z - a.z),
            );
            truth.publish(NavState {
                stamp_s: t,
                position,
                attitude: Attitude {
                    yaw: self.cfg.yaw_deg.to_radians(),
                    ..Attitude::default()
                },
                ..NavState::default()
            });
            if let (Some(due), Some(every)) = (next_capture_s, self.cfg.capture_every_s)
                && t >= due - 1e-9
            {
                seq += 1;
                captures.publish(CaptureRequest {
                    stamp_s: t,
                    seq,
                    reason: CaptureReason::Interval,
                    position,
                });
                next_capture_s = Some(due + every);
            }
        }
        ctx.shutdown_requested().await;
        Ok(())
    }
}

fn registry() -> Registry {
    let mut r = Registry::new();
    r.add_actor(KIND, ABOUT, Perception::factory).add_actor(
        "fly_by",
        "test: flies a straight line",
        |init: &ActorInit<'_>| -> Result<Box<dyn Actor>, ConfigError> {
            Ok(Box::new(FlyBy {
                cfg: init.config.extract()?,
            }))
        },
    );
    r
}

/// The paper's cage with a hole on its north side, fouling on its far (south) side, and a
/// buoy beyond the cage; the vehicle passes the north side 2 m off, facing south.
const WORLD: &str = r#"
[deployment]
name = "perception-test"
[clock]
mode = "sim"
seed = 1
[world]
base = { x = -10.0, y = -7.0 }
[[world.pens]]
shape = "cylinder"
id = "cage-1"
center = { x = 0.0, y = 0.0 }
diameter_m = 5.0
depth_m = 5.0
[[world.defects]]
pen = "cage-1"
kind = "hole"
bearing_deg = 0.0
depth_m = 2.0
size_m = 0.3
[[world.defects]]
pen = "cage-1"
kind = "biofouling"
bearing_deg = 180.0
depth_m = 2.0
size_m = 0.5
[[world.obstacles]]
position = { x = -6.0, y = 0.0, z = 2.0 }
radius_m = 0.5
[limits]
max_depth_m = 20.0
min_standoff_m = 0.5
[actors]
perception = { kind = "perception" }
fly_by = { kind = "fly_by" }
"#;

/// The pass: 12 m along the north side in 24 s.
const PASS: &str =
    "from = [4.5, -6.0, 2.0]\nto = [4.5, 6.0, 2.0]\nyaw_deg = 180.0\nspeed_m_s = 0.5\n";

/// What perception published.
#[derive(Debug, Default, PartialEq)]
struct Seen {
    detections: Vec<Detection>,
    events: Vec<MissionEvent>,
    coverage: Vec<Coverage>,
}

/// Runs `WORLD` with these keys of `[perception]` and more of `[fly_by]` until the clock
/// passes `until_s`.
async fn run(perception: &str, fly_by: &str, until_s: f64) -> Seen {
    let text = format!("{WORLD}\n[perception]\n{perception}\n[fly_by]\n{PASS}{fly_by}\n");
    let deployment = match Deployment::from_toml_str(&text) {
        Ok(d) => d,
        Err(e) => panic!("test deployment does not load:\n{e}"),
    };
    let prepared = match prepare(&registry(), &deployment, None) {
        Ok(p) => p,
        Err(e) => panic!("does not prepare:\n{e}"),
    };
    let bus = Bus::new();
    let clock = prepared.clock.clone();
    let mut detections = bus
        .subscribe(&PERCEPTION_DETECTION)
        .expect("detection topic");
    let mut events = bus.subscribe(&MISSION_EVENT).expect("event topic");
    let mut coverage = bus.subscribe(&PERCEPTION_COVERAGE).expect("coverage topic");
    let sup = Supervisor::start(prepared, &bus);
    let mut seen = Seen::default();
    let give_up = Instant::now() + Duration::from_secs(30);
    while clock.now_s() < until_s {
        assert!(
            Instant::now() < give_up,
            "the simulation stalled at {} s",
            clock.now_s()
        );
        while let Some(c) = coverage.try_recv() {
            seen.coverage.push(c);
        }
        tokio::time::sleep(Duration::from_millis(1)).await;
    }
    let report = sup.shutdown("test over", Duration::from_secs(5)).await;
    assert!(report.aborted.is_empty(), "{report:?}");
    while let Some(c) = coverage.try_recv() {
        seen.coverage.push(c);
    }
    while let Some(d) = detections.try_recv() {
        seen.detections.push(d);
    }
    while let Some(e) = events.try_recv() {
        seen.events.push(e);
    }
    seen
}

fn defects_found(seen: &Seen) -> Vec<(&Detection, Severity)> {
    seen.events
        .iter()
        .filter_map(|e| match &e.kind {
            EventKind::DefectFound { detection } => Some((detection, e.severity)),
            _ => None,
        })
        .collect()
}

#[tokio::test(flavor = "current_thread")]
async fn a_pass_by_the_net_finds_the_hole_once_and_the_buoy_ahead() {
    let seen = run("", "", 40.0).await;
    assert_eq!(seen.detections.len(), 1, "{:?}", seen.detections);
    let hole = &seen.detections[0];
    assert_eq!(
        (hole.defect, hole.pen.as_str()),
        (DefectKind::Hole, "cage-1")
    );
    assert!(
        hole.position.distance(&Position::new(2.5, 0.0, 2.0)) < 0.3,
        "{hole:?}"
    );
    assert!(
        hole.stamp_s > 0.0 && hole.stamp_s < 24.0,
        "found during the pass: {hole:?}"
    );
    let found = defects_found(&seen);
    assert_eq!(
        found,
        vec![(hole, Severity::Warning)],
        "a hole is a warning"
    );
    let obstacles: Vec<_> = seen
        .events
        .iter()
        .filter_map(|e| match &e.kind {
            EventKind::Obstacle { position, radius_m } => Some((*position, *radius_m)),
            _ => None,
        })
        .collect();
    assert_eq!(obstacles, vec![(Position::new(-6.0, 0.0, 2.0), 0.5)]);
    assert!(seen.events.iter().all(|e| e.source == "perception"));
    // The pass has about a quarter of the net in view; the last bit of it is published once
    // the throttle's period is over, after the vehicle has gone. From images, only what the
    // detectors could judge is seen: not the net as the pass nears and leaves it, too far
    // to make out the mesh; the model counts all in view.
    let last = seen.coverage.last().expect("coverage published");
    assert_eq!(last.pen, "cage-1");
    assert!(last.fraction > 0.1 && last.fraction < 0.3, "{last:?}");
    assert!(last.stamp_s > 24.0, "{last:?}");
    let in_view = run("detector = \"model\"", "", 40.0).await;
    let all = in_view.coverage.last().expect("coverage published");
    assert!(all.fraction > 0.2 && all.fraction < 0.35, "{all:?}");
    assert!(all.fraction > last.fraction, "{all:?} against {last:?}");
    assert!(
        !seen
            .events
            .iter()
            .any(|e| matches!(e.kind, EventKind::LowVisibility { .. }))
    );
}

#[tokio::test(flavor = "current_thread")]
async fn murky_water_at_the_net_raises_low_visibility_once() {
    let seen = run(
        "visibility_changes = [\n\
         { from_s = 5.0, visibility_m = 1.5 },\n\
         { from_s = 8.0, visibility_m = 1.0 },\n\
         ]",
        "",
        30.0,
    )
    .await;
    let low: Vec<_> = seen
        .events
        .iter()
        .filter_map(|e| match e.kind {
            EventKind::LowVisibility { visibility_m } => {
                Some((e.stamp_s, visibility_m, e.severity))
            }
            _ => None,
        })
        .collect();
    assert_eq!(low.len(), 1, "{low:?}");
    assert_eq!((low[0].1, low[0].2), (1.5, Severity::Warning));
    assert!(low[0].0 >= 5.0 && low[0].0 < 6.0, "{low:?}");
}

#[tokio::test(flavor = "current_thread")]
async fn with_the_video_off_capture_requests_still_find_the_hole() {
    let seen = run("frame_hz = 0.0", "capture_every_s = 1.0", 30.0).await;
    assert_eq!(seen.detections.len(), 1, "{:?}", seen.detections);
    let t = seen.detections[0].stamp_s;
    assert!(
        (t - t.round()).abs() < 1e-6,
        "found at a capture, on the second: {t}"
    );
    let blind = run("frame_hz = 0.0", "", 30.0).await;
    assert!(blind.detections.is_empty(), "{:?}", blind.detections);
}

#[tokio::test(flavor = "current_thread")]
async fn a_seed_repeats_the_run() {
    let a = run("", "", 30.0).await;
    let b = run("", "", 30.0).await;
    assert_eq!(a.detections, b.detections);
    assert_eq!(a.events, b.events);
}
