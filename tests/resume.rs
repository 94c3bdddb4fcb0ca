//! A stopped mission goes on from its first action not done when the operator says resume
//! (after the link failsafe stopped it, say), and a resume with nothing to resume is refused.

mod common;

use std::time::Duration;

use aquachat::builtin_registry;
use aquachat_runtime::Subscription;
use aquachat_runtime::msg::{
    ActionState, ControlOrder, MissionControl, MissionState, MissionStatus, Rejection,
};
use aquachat_runtime::plan::{Action, Plan};
use aquachat_runtime::topics::{
    MISSION_CONTROL, MISSION_PLAN, MISSION_REJECTED, MISSION_STATUS, NAV_STATE,
};

async fn until(
    statuses: &mut Subscription<MissionStatus>,
    what: &str,
    pred: impl Fn(&MissionStatus) -> bool,
) -> MissionStatus {
    let wait = async {
        while let Some(s) = statuses.recv().await {
            if pred(&s) {
                return s;
            }
        }
        panic!("mission/status ended before {what}");
    };
    match tokio::time::timeout(common::PATIENCE, wait).await {
        Ok(s) => s,
        Err(_) => panic!("no status with {what} within {:?}", common::PATIENCE),
    }
}

/// Waits for the task manager's refusal of a resume, and checks why.
async fn refused(rejected: &mut Subscription<Rejection>, why: &str) {
    let refusal = tokio::time::timeout(common::PATIENCE, rejected.recv())
        .await
        .ok()
        .flatten()
        .expect("a refusal");
    assert!(refusal.reason.contains(why), "{}", refusal.reason);
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn resume_goes_on_from_the_first_action_not_done() {
    // Real time times 50: each 4 s hold takes 80 ms.
    let deployment = common::sim_on_wall_clock(50.0);
    let registry = builtin_registry();
    let (bus, supervisor) = common::start(&registry, &deployment);
    let mut statuses = bus.subscribe(&MISSION_STATUS).unwrap();
    let mut plans = bus.subscribe(&MISSION_PLAN).unwrap();
    let mut rejected = bus.subscribe(&MISSION_REJECTED).unwrap();
    let orders = bus.publisher(&MISSION_CONTROL).unwrap();
    let order = |order| MissionControl {
        stamp_s: 0.0,
        order,
    };

    let hold = |s| Action::Hold { duration_s: s };
    let plan = Plan {
        id: 1,
        command: Some("hold, then hold longer, then hold again".into()),
        actions: vec![hold(2.0), hold(100.0), hold(3.0)],
        ..Plan::default()
    };
    // Every actor subscribes before any runs: once the vehicle speaks, the plan is heard.
    let mut nav = bus.subscribe(&NAV_STATE).unwrap();
    let first = tokio::time::timeout(common::PATIENCE, nav.recv()).await;
    assert!(matches!(first, Ok(Some(_))), "the vehicle never reported");
    bus.publisher(&MISSION_PLAN).unwrap().publish(plan.clone());
    until(&mut statuses, "the long hold running", |s| {
        s.plan_id == 1
            && s.actions[0].state == ActionState::Done
            && s.actions[1].state == ActionState::Running
    })
    .await;
    orders.publish(order(ControlOrder::Abort {
        reason: "link to topside lost".into(),
    }));
    until(&mut statuses, "plan 1 aborted", |s| {
        s.plan_id == 1 && s.state == MissionState::Aborted
    })
    .await;

    orders.publish(order(ControlOrder::Resume));
    let resumed = until(&mut statuses, "plan 2 running", |s| s.plan_id == 2).await;
    assert_eq!(
        resumed.actions.len(),
        2,
        "the running hold again, then the last: {resumed:?}"
    );
    let mut seen = Vec::new();
    while let Some(p) = plans.try_recv() {
        seen.push(p);
    }
    let rest = seen
        .iter()
        .find(|p| p.id == 2)
        .expect("the resumed plan went out on mission/plan");
    assert_eq!(rest.actions, plan.actions[1..].to_vec());
    assert_eq!(rest.command, plan.command);
    // Resuming a running mission changes nothing, and says so.
    orders.publish(order(ControlOrder::Resume));
    refused(&mut rejected, "plan 2 is running").await;
    orders.publish(order(ControlOrder::Abort {
        reason: "operator".into(),
    }));
    until(&mut statuses, "plan 2 aborted", |s| {
        s.plan_id == 2 && s.state == MissionState::Aborted
    })
    .await;
    orders.publish(order(ControlOrder::Resume));
    let done = until(&mut statuses, "plan 3 completed", |s| {
        s.plan_id == 3 && s.state == MissionState::Completed
    })
    .await;
    assert_eq!(done.actions.len(), 2);
    orders.publish(order(ControlOrder::Resume));
    refused(&mut rejected, "plan 3 completed").await;
    supervisor
        .shutdown("test over", Duration::from_secs(3))
        .await;
}
