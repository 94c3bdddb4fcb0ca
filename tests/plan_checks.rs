//! The task manager checks every plan it receives, whoever sent it: an unsafe plan sent while
//! a mission flies is refused, the mission goes on, and the monitor and the replanner keep
//! following the mission that flies.

mod common;

use std::time::Duration;

use aquachat::builtin_registry;
use aquachat_runtime::msg::{MissionState, SummaryStatus, SystemEventKind};
use aquachat_runtime::plan::{Action, Plan, Target};
use aquachat_runtime::topics::{
    MISSION_PLAN, MISSION_REJECTED, MISSION_STATUS, MISSION_SUMMARY, NAV_STATE, SYSTEM_EVENTS,
};

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn an_unsafe_plan_sent_mid_mission_is_refused_and_the_mission_goes_on() {
    // Real time times 50: the 10 s of holds take 0.2 s.
    let deployment = common::sim_on_wall_clock(50.0);
    let registry = builtin_registry();
    let (bus, supervisor) = common::start(&registry, &deployment);
    let mut statuses = bus.subscribe(&MISSION_STATUS).unwrap();
    let mut summaries = bus.subscribe(&MISSION_SUMMARY).unwrap();
    let mut rejected = bus.subscribe(&MISSION_REJECTED).unwrap();
    let mut events = bus.subscribe(&SYSTEM_EVENTS).unwrap();
    let plans = bus.publisher(&MISSION_PLAN).unwrap();
    let mut nav = bus.subscribe(&NAV_STATE).unwrap();
    let first = tokio::time::timeout(common::PATIENCE, nav.recv()).await;
    assert!(matches!(first, Ok(Some(_))), "the vehicle never reported");

    let hold = |s| Action::Hold { duration_s: s };
    plans.publish(Plan {
        id: 1,
        actions: vec![hold(4.0), hold(6.0)],
        ..Plan::default()
    });
    let running = async {
        while let Some(s) = statuses.recv().await {
            if s.plan_id == 1 && s.state == MissionState::Running {
                return;
            }
        }
    };
    tokio::time::timeout(common::PATIENCE, running)
        .await
        .expect("plan 1 runs");
    // 500 m down: far past the site's 20 m.
    plans.publish(Plan {
        id: 2,
        actions: vec![Action::MoveTo {
            target: Target::Point {
                x: 0.0,
                y: 9.0,
                z: 500.0,
            },
        }],
        ..Plan::default()
    });

    let summary = tokio::time::timeout(common::PATIENCE, summaries.recv())
        .await
        .expect("a summary")
        .expect("the summary topic is open");
    assert_eq!(summary.status, SummaryStatus::Completed, "{summary:?}");
    assert_eq!(
        summary.plan.as_ref().map(|p| p.id),
        Some(1),
        "the summary is the flown mission's, not the refused plan's"
    );
    assert!(
        rejected.try_recv().is_none(),
        "a refusal mid-mission must not end the run as rejected"
    );
    let mut said = Vec::new();
    while let Some(e) = events.try_recv() {
        if let SystemEventKind::Safety { message, .. } = e.kind {
            said.push(message);
        }
    }
    assert!(
        said.iter()
            .any(|m| m.contains("plan 2 is not safe to fly") && m.contains("maximum depth")),
        "{said:?}"
    );
    supervisor
        .shutdown("test over", Duration::from_secs(5))
        .await;
}
