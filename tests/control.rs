//! Control of the 6-DoF BlueROV2, end to end on `config/sim.toml` and friends: convergence
//! from the paper's start, helix tracking in a current, the pool lawnmower, and the standoff
//! guard under a plan that asks for zero standoff.

mod common;

use std::sync::{Arc, Mutex};
use std::time::Duration;

use aquachat::builtin_registry;
use aquachat::mission::{RunOptions, run_mission};
use aquachat_runtime::msg::{
    ControlGoal, GoalKind, GoalState, MissionSummary, NavState, Position, SummaryStatus,
    Trajectory, VehicleCommand,
};
use aquachat_runtime::plan::{Action, Detail, Pattern, Plan, Region};
use aquachat_runtime::topics::{
    CONTROL_FEEDBACK, CONTROL_GOAL, MISSION_PLAN, MISSION_SUMMARY, NAV_STATE, SIM_TRUTH,
    VEHICLE_COMMAND,
};
use aquachat_runtime::{
    Actor, ActorError, ActorInit, Bus, ConfigError, Context, Deployment, Ports, Supervisor,
    async_trait, prepare,
};
use serde_json::json;

fn fly(deployment: &Deployment, command: &str) -> MissionSummary {
    let outcome = run_mission(
        deployment,
        &builtin_registry(),
        RunOptions {
            command: Some(command.into()),
            wall_timeout: Some(common::PATIENCE * 4),
            ..RunOptions::default()
        },
    )
    .unwrap_or_else(|e| panic!("{e}"));
    let s = outcome.summary.expect("a summary");
    assert_eq!(s.status, SummaryStatus::Completed, "{:?}", s.reason);
    s
}

fn load(path: &str) -> Deployment {
    Deployment::load_with(path, false).unwrap_or_else(|e| panic!("{e}"))
}

#[test]
fn move_to_converges_from_the_papers_start_without_overshoot() {
    for config in ["config/sim.toml", "config/sim-current.toml"] {
        let d = load(config)
            .with_override(
                "vehicle.sim_bluerov2.initial",
                json!({ "x": -10.0, "y": -7.0, "z": 10.0 }),
            )
            .unwrap();
        let t = fly(&d, "go to cage-1").tracking;
        let error = t.move_to_error_m.expect("a move_to error");
        let overshoot = t.move_to_overshoot_m.expect("an overshoot");
        assert!(error <= 0.05, "{config}: final error {error} m");
        assert!(overshoot <= 0.3, "{config}: overshoot {overshoot} m");
    }
}

#[test]
fn the_helix_tracks_within_ten_centimetres_in_a_current() {
    let s = fly(
        &load("config/sim-current.toml"),
        "Inspect the entire net cage using a spiral method at a 3-meter distance",
    );
    assert!(s.tracking.samples > 500);
    assert!(
        s.tracking.rms_m <= 0.10,
        "cross-track rms {}",
        s.tracking.rms_m
    );
    assert!(
        s.tracking.max_m <= 0.30,
        "cross-track max {}",
        s.tracking.max_m
    );
}

#[test]
fn the_pool_net_is_swept_in_rows() {
    let s = fly(
        &load("config/pool.toml"),
        "Do a lawnmower pattern over the net at 1 m",
    );
    let Some(Action::Inspect { pattern, .. }) = s.plan.as_ref().map(|p| &p.actions[0]) else {
        panic!("{:?}", s.plan)
    };
    assert_eq!(*pattern, Pattern::Zigzag);
    assert!(s.tracking.rms_m <= 0.10, "{:?}", s.tracking);
}

/// Publishes one plan or one controller goal, bypassing the planner and its validation.
enum Injector {
    Plan(Plan),
    Goal(ControlGoal),
}

#[async_trait]
impl Actor for Injector {
    fn ports(&self) -> Ports {
        match self {
            Injector::Plan(_) => Ports::new().output(&MISSION_PLAN),
            Injector::Goal(_) => Ports::new().output(&CONTROL_GOAL),
        }
    }
    async fn run(&mut self, ctx: &Context) -> Result<(), ActorError> {
        // Let the vehicle arm and navigation start.
        ctx.sleep(Duration::from_secs(1)).await;
        match self {
            Injector::Plan(p) => ctx.publisher(&MISSION_PLAN)?.publish(p.clone()),
            Injector::Goal(g) => ctx.publisher(&CONTROL_GOAL)?.publish(g.clone()),
        }
        ctx.shutdown_requested().await;
        Ok(())
    }
}

/// One control step as the recorder saw it.
struct Step {
    truth: NavState,
    nav: NavState,
    command: VehicleCommand,
}

/// Records every command with the true state and the navigation estimate it answered, and
/// the goal states, in lockstep with the simulation.
#[derive(Clone, Default)]
struct Log {
    steps: Arc<Mutex<Vec<Step>>>,
    goal_done: Arc<Mutex<bool>>,
}

struct Recorder(Log);

#[async_trait]
impl Actor for Recorder {
    fn ports(&self) -> Ports {
        Ports::new()
            .input(&SIM_TRUTH)
            .input(&NAV_STATE)
            .input(&VEHICLE_COMMAND)
            .input(&CONTROL_FEEDBACK)
    }
    async fn run(&mut self, ctx: &Context) -> Result<(), ActorError> {
        let mut truth = ctx.subscribe(&SIM_TRUTH)?;
        let mut nav = ctx.subscribe(&NAV_STATE)?;
        let mut commands = ctx.subscribe(&VEHICLE_COMMAND)?;
        let mut feedback = ctx.subscribe(&CONTROL_FEEDBACK)?;
        let (mut t, mut n) = (None, None);
        loop {
            tokio::select! {
                biased;
                x = truth.recv() => { let Some(x) = x else { break }; t = Some(x); }
                x = nav.recv() => { let Some(x) = x else { break }; n = Some(x); }
                c = commands.recv() => {
                    let Some(command) = c else { break };
                    if let (Some(truth), Some(nav)) = (t, n) {
                        self.0.steps.lock().unwrap().push(Step { truth, nav, command });
                    }
                }
                f = feedback.recv() => {
                    let Some(f) = f else { break };
                    if f.state == GoalState::Succeeded {
                        *self.0.goal_done.lock().unwrap() = true;
                    }
                }
            }
        }
        Ok(())
    }
}

/// Flies `injector` with the controller, the vehicle (and the task manager and monitor for a
/// plan) of `config/sim.toml` until the goal or the mission ends; returns the record, and for
/// a plan the mission's summary.
async fn fly_injected(
    injector: Injector,
) -> (
    Log,
    Arc<aquachat_runtime::Site>,
    Option<aquachat_runtime::msg::MissionSummary>,
) {
    let is_plan = matches!(injector, Injector::Plan(_));
    let mut registry = builtin_registry();
    let injector = Arc::new(Mutex::new(Some(injector)));
    registry.add_actor(
        "injector",
        "test",
        move |_: &ActorInit<'_>| -> Result<Box<dyn Actor>, ConfigError> {
            let taken = injector.lock().unwrap().take();
            Ok(Box::new(taken.expect("built once")))
        },
    );
    let log = Log::default();
    let sink = log.clone();
    registry.add_actor(
        "recorder",
        "test",
        move |_: &ActorInit<'_>| -> Result<Box<dyn Actor>, ConfigError> {
            Ok(Box::new(Recorder(sink.clone())))
        },
    );
    let deployment =
        Deployment::from_toml_str(&without_planner(is_plan)).unwrap_or_else(|e| panic!("{e}"));
    let prepared = prepare(&registry, &deployment, None).unwrap_or_else(|e| panic!("{e}"));
    let bus = Bus::new();
    let mut summary = bus.subscribe(&MISSION_SUMMARY).unwrap();
    let sup = Supervisor::start(prepared, &bus);
    let started = std::time::Instant::now();
    let mut ended = None;
    loop {
        if is_plan {
            let s = tokio::time::timeout(common::PATIENCE * 4, summary.recv())
                .await
                .expect("the mission ends")
                .expect("a summary");
            ended = Some(s);
            break;
        }
        if *log.goal_done.lock().unwrap() {
            break;
        }
        assert!(
            started.elapsed() < common::PATIENCE * 4,
            "the goal never ended"
        );
        tokio::time::sleep(Duration::from_millis(20)).await;
    }
    sup.shutdown("test over", Duration::from_secs(5)).await;
    (log, deployment.site.clone(), ended)
}

/// In truth the vehicle stayed clear of the net by about the minimum standoff, and wherever
/// it believed itself inside the keep-out it never thrust toward the net.
fn assert_kept_clear(log: &Log, site: &aquachat_runtime::Site) {
    let min = site.limits.min_standoff_m;
    let pen = &site.world.pens[0];
    let steps = log.steps.lock().unwrap();
    assert!(steps.len() > 1000, "{} samples", steps.len());
    let closest = steps
        .iter()
        .map(|s| pen.distance_to_net(&s.truth.position))
        .fold(f64::INFINITY, f64::min);
    assert!(closest > 0.8 * min, "came within {closest:.3} m of the net");
    for s in steps.iter() {
        let p = &s.nav.position;
        if pen.distance_to_net(p) >= min {
            continue;
        }
        let (sin, cos) = s.nav.attitude.yaw.sin_cos();
        let w = &s.command.wrench;
        let (fx, fy) = (cos * w.surge - sin * w.sway, sin * w.surge + cos * w.sway);
        let inward = -(fx * p.x + fy * p.y) / p.x.hypot(p.y);
        assert!(inward <= 1e-9, "pushed toward the net at {p:?}: {w:?}");
    }
}

#[tokio::test(flavor = "current_thread")]
async fn a_plan_asking_for_zero_standoff_is_refused_by_the_task_manager() {
    let plan = Plan {
        id: 7,
        actions: vec![Action::Inspect {
            region: Region::all(),
            pattern: Pattern::Helix,
            standoff_m: 0.0,
            detail: Detail::Normal,
            capture_every_m: None,
        }],
        ..Plan::default()
    };
    // Straight onto the bus, past the planner: the task manager checks it too, and nothing
    // moves. (Below, a path drawn on the net itself tests the controller's own guard.)
    let (log, site, summary) = fly_injected(Injector::Plan(plan)).await;
    let summary = summary.expect("a summary");
    assert_eq!(summary.status, SummaryStatus::Rejected, "{summary:?}");
    assert!(
        summary
            .reason
            .as_deref()
            .is_some_and(|r| r.contains("minimum standoff")),
        "{summary:?}"
    );
    let base = site.world.base.pose().position;
    let moved = log
        .steps
        .lock()
        .unwrap()
        .iter()
        .map(|s| s.truth.position.distance(&base))
        .fold(0.0, f64::max);
    assert!(moved < 0.5, "the vehicle moved {moved:.2} m");
}

#[tokio::test(flavor = "current_thread")]
async fn the_controller_keeps_clear_of_the_net_under_a_path_drawn_on_it() {
    // A helix on the net itself, straight to the controller: only its guard stands between.
    let goal = ControlGoal {
        stamp_s: 0.0,
        id: 1,
        source: aquachat_runtime::msg::GoalSource::Mission,
        reason: None,
        kind: GoalKind::Follow {
            trajectory: Trajectory::Helix {
                center: Position::new(0.0, 0.0, 0.0),
                radius_m: 2.5,
                start_azimuth: -2.5,
                turns: 1.0,
                z_start: 1.5,
                z_end: 3.5,
                speed_m_s: 0.3,
            },
            capture_every_m: None,
        },
    };
    let (log, site, _) = fly_injected(Injector::Goal(goal)).await;
    assert_kept_clear(&log, &site);
}

/// `config/sim.toml` with the injector and recorder in place of the console and planner
/// (whose sections go too: a section of no actor is an error), and without the task manager
/// and monitor when the injector sends goals.
fn without_planner(with_task_manager: bool) -> String {
    let mut out = String::new();
    let mut skipping = false;
    let mut drop = vec![
        "[planner",
        "[console",
        "[replanner",
        "[perception",
        "[actors]",
    ];
    if !with_task_manager {
        drop.extend(["[task_manager", "[monitor"]);
    }
    for line in common::sim_toml().lines() {
        if line.starts_with('[') {
            skipping = drop.iter().any(|s| line.starts_with(s));
        }
        if !skipping {
            out.push_str(line);
            out.push('\n');
        }
    }
    out.push_str("[actors]\ninjector = { kind = \"injector\" }\nrecorder = { kind = \"recorder\" }\ncontroller = { kind = \"controller\" }\nvehicle = { kind = \"vehicle\" }\n");
    if with_task_manager {
        out.push_str(
            "task_manager = { kind = \"task_manager\" }\nmonitor = { kind = \"monitor\" }\n",
        );
    }
    out
}
