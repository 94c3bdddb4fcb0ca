//! Who commands the vehicle, with the real controller and vehicle: several voices send goals at
//! scripted times, and the arbiter's order (link failsafe, then the operator's order, then
//! the mission) decides which one flies, telling the others why not.

mod common;

use std::sync::{Arc, Mutex};
use std::time::Duration;

use aquachat::builtin_registry;
use aquachat_runtime::msg::{
    ControlFeedback, ControlGoal, GoalKind, GoalSource, GoalState, NavState, Pose, Position,
};
use aquachat_runtime::topics::{CONTROL_FEEDBACK, CONTROL_GOAL, SIM_TRUTH};
use aquachat_runtime::{
    Actor, ActorError, ActorInit, Bus, ConfigError, Context, Ports, Supervisor, async_trait,
    prepare,
};

/// Sends each goal at its time (s of the simulation clock).
struct Voices(Vec<(f64, ControlGoal)>);

#[async_trait]
impl Actor for Voices {
    fn ports(&self) -> Ports {
        Ports::new().output(&CONTROL_GOAL)
    }
    async fn run(&mut self, ctx: &Context) -> Result<(), ActorError> {
        let out = ctx.publisher(&CONTROL_GOAL)?;
        for (at, goal) in &self.0 {
            ctx.sleep(Duration::from_secs_f64((at - ctx.now_s()).max(0.0)))
                .await;
            out.publish(ControlGoal {
                stamp_s: ctx.now_s(),
                ..goal.clone()
            });
        }
        ctx.shutdown_requested().await;
        Ok(())
    }
}

/// What came back: feedback, and the true state, with their times.
#[derive(Clone, Default)]
struct Seen {
    feedback: Arc<Mutex<Vec<ControlFeedback>>>,
    truth: Arc<Mutex<Vec<NavState>>>,
}

struct Watcher(Seen);

#[async_trait]
impl Actor for Watcher {
    fn ports(&self) -> Ports {
        Ports::new().input(&CONTROL_FEEDBACK).input(&SIM_TRUTH)
    }
    async fn run(&mut self, ctx: &Context) -> Result<(), ActorError> {
        let mut feedback = ctx.subscribe(&CONTROL_FEEDBACK)?;
        let mut truth = ctx.subscribe(&SIM_TRUTH)?;
        loop {
            tokio::select! {
                f = feedback.recv() => { let Some(f) = f else { break }; self.0.feedback.lock().unwrap().push(f); }
                t = truth.recv() => { let Some(t) = t else { break }; self.0.truth.lock().unwrap().push(t); }
            }
        }
        Ok(())
    }
}

fn goal(source: GoalSource, id: u64, kind: GoalKind, reason: &str) -> ControlGoal {
    ControlGoal {
        stamp_s: 0.0,
        id,
        source,
        kind,
        reason: (!reason.is_empty()).then(|| reason.to_string()),
    }
}

fn go_to(x: f64, z: f64) -> GoalKind {
    GoalKind::MoveTo {
        pose: Pose {
            position: Position::new(x, -7.0, z),
            yaw: 0.0,
        },
        speed_m_s: None,
        tolerance_m: 0.05,
    }
}

fn hold() -> GoalKind {
    GoalKind::Hold { duration_s: None }
}

#[tokio::test(flavor = "current_thread")]
async fn the_link_failsafe_outranks_the_operator_who_outranks_the_mission() {
    use GoalSource::{LinkFailsafe, Mission, Operator};
    let script = vec![
        (1.0, goal(Mission, 1, go_to(-30.0, 2.0), "")),
        (8.0, goal(LinkFailsafe, 1, hold(), "link to topside lost")),
        (
            10.0,
            goal(Operator, 1, GoalKind::Surface, "aborted from the console"),
        ),
        (11.0, goal(Mission, 2, go_to(-30.0, 2.0), "")),
        (14.0, goal(LinkFailsafe, 2, GoalKind::Release, "")),
        (
            15.0,
            goal(Operator, 2, GoalKind::Surface, "surfacing from the console"),
        ),
        (30.0, goal(Mission, 3, go_to(-30.0, 2.0), "")),
        (32.0, goal(Operator, 3, GoalKind::Release, "")),
        (33.0, goal(Mission, 4, go_to(-4.0, 1.0), "")),
    ];
    let mut registry = builtin_registry();
    let voices = Arc::new(Mutex::new(Some(Voices(script))));
    registry.add_actor(
        "voices",
        "test",
        move |_: &ActorInit<'_>| -> Result<Box<dyn Actor>, ConfigError> {
            Ok(Box::new(voices.lock().unwrap().take().expect("built once")))
        },
    );
    let seen = Seen::default();
    let sink = seen.clone();
    registry.add_actor(
        "watcher",
        "test",
        move |_: &ActorInit<'_>| -> Result<Box<dyn Actor>, ConfigError> {
            Ok(Box::new(Watcher(sink.clone())))
        },
    );
    // The paper's world, the kinematic vehicle and its controller, and the two test actors.
    let deployment = common::deployment(
        "[actors]\nvoices = { kind = \"voices\" }\nwatcher = { kind = \"watcher\" }\n\
         controller = { kind = \"controller\" }\nvehicle = { kind = \"vehicle\" }\n\
         [vehicle]\nbackend = \"kinematic\"\n",
    );
    let prepared = prepare(&registry, &deployment, None).unwrap_or_else(|e| panic!("{e}"));
    let clock = prepared.clock.clone();
    let bus = Bus::new();
    let sup = Supervisor::start(prepared, &bus);
    let started = std::time::Instant::now();
    while clock.now_s() < 40.0 {
        assert!(
            started.elapsed() < common::PATIENCE * 4,
            "the simulation stalled"
        );
        tokio::time::sleep(Duration::from_millis(20)).await;
    }
    sup.shutdown("test over", Duration::from_secs(5)).await;

    let feedback = seen.feedback.lock().unwrap().clone();
    let truth = seen.truth.lock().unwrap().clone();
    let overridden = |source: GoalSource, id: u64| {
        feedback
            .iter()
            .find(|f| f.source == source && f.goal_id == id && f.state == GoalState::Overridden)
            .and_then(|f| f.message.clone())
    };
    let flew = |source: GoalSource, id: u64| {
        feedback
            .iter()
            .any(|f| f.source == source && f.goal_id == id && f.state == GoalState::Active)
    };
    let at = |t: f64| {
        truth
            .iter()
            .find(|n| n.stamp_s >= t)
            .map(|n| n.position)
            .unwrap_or_else(|| panic!("no state at {t}"))
    };

    // The mission flew until the failsafe took the vehicle, and was told why.
    assert!(flew(Mission, 1));
    assert_eq!(
        overridden(Mission, 1).as_deref(),
        Some("the link failsafe took over the vehicle: link to topside lost")
    );
    // While the failsafe holds, neither the operator nor the mission moves the vehicle.
    assert_eq!(
        overridden(Operator, 1).as_deref(),
        Some("the link failsafe holds the vehicle: link to topside lost")
    );
    assert!(overridden(Mission, 2).is_some_and(|m| m.starts_with("the link failsafe holds")));
    let held = at(9.0);
    assert!(
        at(13.5).distance(&held) < 0.2,
        "held from {held:?} to {:?}",
        at(13.5)
    );
    // Released: the operator's surface flies, and then holds the vehicle against the mission.
    assert!(flew(Operator, 2));
    assert!(at(29.0).z < 0.3, "surfaced: {:?}", at(29.0));
    assert_eq!(
        overridden(Mission, 3).as_deref(),
        Some("the operator's order holds the vehicle: surfacing from the console")
    );
    // The operator's order given back, the mission flies again.
    assert!(flew(Mission, 4) && overridden(Mission, 4).is_none());
    assert!(
        at(39.5).x > at(33.0).x + 1.0,
        "the mission's move flies: from {:?} to {:?}",
        at(33.0),
        at(39.5)
    );
}
