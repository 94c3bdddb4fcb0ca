//! Replanning end to end: what perception finds and what goes wrong changes the rest of the
//! plan while the vehicle flies, and the task manager carries on with the new plan.

mod common;

use std::time::Duration;

use aquachat::builtin_registry;
use aquachat::mission::{RunOptions, run_mission};
use aquachat_runtime::msg::{
    ActionState, EventKind, MissionEvent, MissionSummary, Severity, SummaryStatus,
};
use aquachat_runtime::plan::{Action, DefectKind, Detail, Target};
use aquachat_runtime::topics::MISSION_EVENT;
use aquachat_runtime::{
    Actor, ActorError, ActorInit, ConfigError, Context, Deployment, Ports, Registry, async_trait,
};
use serde_json::json;

fn fly(deployment: &Deployment, registry: &Registry, command: &str) -> MissionSummary {
    let outcome = run_mission(
        deployment,
        registry,
        RunOptions {
            command: Some(command.into()),
            wall_timeout: Some(common::PATIENCE * 4),
            ..RunOptions::default()
        },
    )
    .unwrap_or_else(|e| panic!("{e}"));
    outcome.summary.expect("a summary")
}

fn load(path: &str) -> Deployment {
    Deployment::load_with(path, false).unwrap_or_else(|e| panic!("{e}"))
}

#[test]
fn a_hole_gets_a_closeup_and_murky_water_a_closer_slower_inspection() {
    let s = fly(
        &load("config/sim-defects.toml"),
        &builtin_registry(),
        "Inspect the whole net for holes and report",
    );
    assert_eq!(s.status, SummaryStatus::Completed, "{:?}", s.reason);
    let plan = s.plan.expect("a plan");
    assert!(plan.continues.is_some(), "the final plan is a replan");
    assert_eq!(plan.provenance.as_ref().unwrap().backend, "replanner");
    assert!(
        s.detections.iter().any(|d| d.defect == DefectKind::Hole),
        "{:?}",
        s.detections
    );
    // The inspection was brought closer and slowed when the water clouded (3 m visibility).
    let Action::Inspect {
        standoff_m, detail, ..
    } = &plan.actions[0]
    else {
        panic!("{plan:?}")
    };
    assert!(
        (standoff_m - 1.8).abs() < 1e-9 && *detail == Detail::High,
        "{:?}",
        plan.actions[0]
    );
    // A close-up of each defect after it: a move to a point 1 m off the net, a picture.
    let closeups = plan
        .actions
        .windows(2)
        .filter(|w| {
            matches!(
                w[0],
                Action::MoveTo {
                    target: Target::Point { .. }
                }
            ) && w[1] == Action::Capture
        })
        .count();
    assert_eq!(closeups, 2, "{:?}", plan.actions);
    assert!(s.captures >= 2);
    assert!(
        s.actions.iter().all(|a| a.state == ActionState::Done),
        "{:?}",
        s.actions
    );
    assert!(!s.safety.limit_crossed, "{:?}", s.safety);
}

/// Raises one event at a given clock time.
struct Raise {
    at_s: f64,
    event: MissionEvent,
}

#[async_trait]
impl Actor for Raise {
    fn ports(&self) -> Ports {
        Ports::new().output(&MISSION_EVENT)
    }
    async fn run(&mut self, ctx: &Context) -> Result<(), ActorError> {
        if ctx.sleep(Duration::from_secs_f64(self.at_s)).await {
            ctx.publisher(&MISSION_EVENT)?.publish(self.event.clone());
        }
        ctx.shutdown_requested().await;
        Ok(())
    }
}

#[test]
fn a_leak_mid_inspection_brings_the_vehicle_up_at_once() {
    let mut registry = builtin_registry();
    registry.add_actor(
        "leak",
        "test",
        |_: &ActorInit<'_>| -> Result<Box<dyn Actor>, ConfigError> {
            Ok(Box::new(Raise {
                at_s: 60.0,
                event: MissionEvent {
                    stamp_s: 60.0,
                    source: "leak sensor".into(),
                    severity: Severity::Critical,
                    kind: EventKind::Leak,
                },
            }))
        },
    );
    let d = load("config/sim.toml")
        .with_override("actors.leak", json!({ "kind": "leak" }))
        .unwrap();
    let s = fly(
        &d,
        &registry,
        "Inspect the entire net cage using a spiral method at a 3-meter distance",
    );
    assert_eq!(s.status, SummaryStatus::Completed, "{:?}", s.reason);
    let plan = s.plan.unwrap();
    assert_eq!(
        plan.actions,
        vec![Action::Surface],
        "the inspection gives way to surfacing"
    );
    assert!(
        s.sim_time_s < 120.0,
        "up well before the helix would have ended: {}",
        s.sim_time_s
    );
}

#[test]
fn the_battery_plugins_warning_ends_the_mission_at_the_surface() {
    let mut registry = builtin_registry();
    aquachat_plugin_battery::register(&mut registry);
    let d = load("config/sim.toml")
        .with_override("actors.battery", json!({ "kind": "battery_monitor" }))
        .unwrap()
        // A small battery: the warning comes during the inspection.
        .with_override("vehicle.sim_bluerov2.battery_wh", 6.0)
        .unwrap();
    let s = fly(
        &d,
        &registry,
        "Inspect the whole net, then inspect the west side closely, then report",
    );
    assert_eq!(s.status, SummaryStatus::Completed, "{:?}", s.reason);
    let plan = s.plan.unwrap();
    let names: Vec<&str> = plan.actions.iter().map(Action::name).collect();
    assert!(names.ends_with(&["surface", "report"]), "{names:?}");
    assert!(
        !names.contains(&"inspect") || names.iter().filter(|n| **n == "inspect").count() < 2,
        "{names:?}"
    );
    assert!(plan.provenance.unwrap().note.unwrap().contains("battery"));
}
