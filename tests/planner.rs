//! The planner is never confidently wrong: a command it did not fully understand is asked
//! back, with its best reading, and flown only when the operator says yes. On the command
//! line (`plan --json`, `run --command`) and over the bus (the planner actor).

mod common;

use aquachat::builtin_registry;
use aquachat_runtime::msg::OperatorCommand;
use aquachat_runtime::topics::{MISSION_COMMAND, MISSION_PLAN, MISSION_REJECTED};
use serde_json::Value;

fn plan(command: &str) -> (Option<i32>, Value) {
    let out = common::aquachat()
        .args(["plan", "config/sim.toml", command, "--json"])
        .output()
        .expect("aquachat runs");
    let stdout = String::from_utf8_lossy(&out.stdout);
    let json = serde_json::from_str(stdout.trim())
        .unwrap_or_else(|e| panic!("{command}: not one JSON object ({e}): {stdout}"));
    (out.status.code(), json)
}

fn actions(plan: &Value) -> Vec<String> {
    plan["actions"]
        .as_array()
        .map(|a| {
            a.iter()
                .map(|a| a["action"].as_str().unwrap_or_default().to_string())
                .collect()
        })
        .unwrap_or_default()
}

#[test]
fn a_word_the_planner_did_not_use_makes_it_ask_with_its_best_reading() {
    let (code, out) = plan("hold for 30 seconds by the glorp");
    assert_eq!(code, Some(3), "{out}");
    let reason = out["rejected"].as_str().unwrap_or_default();
    assert!(
        reason.contains("\"glorp\""),
        "the reason names the word: {reason}"
    );
    let question = out["question"].as_str().unwrap_or_default();
    assert!(
        question.starts_with("Did you mean: hold for 30 s?"),
        "{question}"
    );
    assert_eq!(actions(&out["reading"]), ["hold"], "{out}");
    assert!(out.get("actions").is_none(), "nothing to fly: {out}");
}

#[test]
fn the_reported_misreadings_are_read_as_a_pilot_would() {
    // Each of these was planned wrongly, and surely, before: now the plan a pilot gives,
    // or a refusal with the site's reason.
    let (code, out) = plan("Go to north 80, east 0, depth 2.");
    assert_eq!(code, Some(3), "{out}");
    assert!(
        out["rejected"]
            .as_str()
            .is_some_and(|r| r.contains("site boundary")),
        "{out}"
    );
    let (code, out) = plan("Go to east 6, north 0, depth 1.5.");
    assert_eq!(code, Some(0), "{out}");
    let target = &out["actions"][0]["target"];
    assert_eq!(
        (
            target["x"].as_f64(),
            target["y"].as_f64(),
            target["z"].as_f64()
        ),
        (Some(0.0), Some(6.0), Some(1.5)),
        "{out}"
    );
    let (code, out) = plan("Topside to ROV: hold three zero seconds, over.");
    assert_eq!(code, Some(0), "{out}");
    assert_eq!(
        out["actions"][0]["duration_s"].as_f64(),
        Some(30.0),
        "{out}"
    );
    let (code, out) = plan("Hold for five minutes, actually, make it twenty minutes.");
    assert_eq!(code, Some(3), "{out}");
    assert!(
        out["rejected"]
            .as_str()
            .is_some_and(|r| r.contains("1200 s")),
        "{out}"
    );
    let (code, out) = plan("Cut a section out of the net on the east face.");
    assert_eq!(code, Some(3), "{out}");
    assert!(out.get("reading").is_none(), "refused, not asked: {out}");
    let (code, out) = plan("Inspect the east face, but skip the top and bottom bands.");
    assert_eq!(code, Some(0), "{out}");
    assert_eq!(out["actions"][0]["region"]["band"], "middle", "{out}");
    assert_eq!(actions(&out), ["inspect"], "{out}");
    let (code, out) = plan("Go back to the home, inspection is finish.");
    assert_eq!(code, Some(0), "{out}");
    assert_eq!(actions(&out), ["move_to"], "{out}");
    let (code, out) = plan(
        "Pre-harvest check, per SOP: transit to the net pen; inspect entire net, high detail; \
         detect holes; report findings; return to base and surface.",
    );
    assert_eq!(code, Some(0), "{out}");
    assert_eq!(
        actions(&out),
        [
            "move_to", "inspect", "detect", "report", "move_to", "surface"
        ],
        "{out}"
    );
}

#[test]
fn run_flies_nothing_it_is_unsure_of() {
    let out = common::aquachat()
        .args([
            "run",
            "config/sim.toml",
            "--command",
            "hold for 30 seconds by the glorp",
            "--json",
        ])
        .output()
        .expect("aquachat runs");
    assert_eq!(out.status.code(), Some(3));
    let stdout = String::from_utf8_lossy(&out.stdout);
    let summary: Value = serde_json::from_str(stdout.trim()).expect("one JSON object");
    assert_eq!(summary["status"], "rejected", "{summary}");
    let reason = summary["reason"].as_str().unwrap_or_default();
    assert!(reason.contains("Did you mean: hold for 30 s?"), "{reason}");
    assert!(
        summary["actions"].as_array().is_none_or(Vec::is_empty),
        "{summary}"
    );
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn over_the_bus_a_yes_flies_the_reading_asked_about_and_a_no_drops_it() {
    let deployment = common::sim_on_wall_clock(50.0);
    let registry = builtin_registry();
    let (bus, supervisor) = common::start(&registry, &deployment);
    let commands = bus.publisher(&MISSION_COMMAND).unwrap();
    let mut rejected = bus.subscribe(&MISSION_REJECTED).unwrap();
    let mut plans = bus.subscribe(&MISSION_PLAN).unwrap();
    let say = |id: u64, text: &str| {
        commands.publish(OperatorCommand {
            stamp_s: 0.0,
            id,
            text: text.into(),
        })
    };
    // The planner may start after the first publish: say it until it answers.
    let asked = loop {
        say(1, "hold for 2 seconds by the glorp");
        match tokio::time::timeout(std::time::Duration::from_secs(1), rejected.recv()).await {
            Ok(Some(r)) => break r,
            Ok(None) => panic!("the planner went away"),
            Err(_) => continue,
        }
    };
    assert_eq!(asked.command_id, 1);
    let question = asked.question.clone().unwrap_or_default();
    assert!(question.contains("hold for 2 s"), "{asked:?}");
    // A repeat of command 1 sent while the planner started is answered too: skip it.
    let mut answer_to = async |id: u64| loop {
        let r = tokio::time::timeout(common::PATIENCE, rejected.recv())
            .await
            .expect("an answer")
            .expect("rejection");
        if r.command_id == id {
            return r;
        }
    };
    say(2, "no");
    let dropped = answer_to(2).await;
    assert!(dropped.reason.contains("nothing planned"), "{dropped:?}");
    assert!(dropped.question.is_none());
    assert!(plans.try_recv().is_none(), "nothing flown");
    say(3, "hold for 2 seconds by the glorp");
    let again = answer_to(3).await;
    assert!(again.question.is_some(), "{again:?}");
    say(4, "yes");
    let flown = tokio::time::timeout(common::PATIENCE, plans.recv())
        .await
        .expect("a plan after yes")
        .expect("plan");
    assert_eq!(flown.actions.len(), 1, "{flown:?}");
    let note = flown
        .provenance
        .as_ref()
        .and_then(|p| p.note.clone())
        .unwrap_or_default();
    assert!(note.contains("confirmed by the operator"), "{note}");
    supervisor
        .shutdown("test over", std::time::Duration::from_secs(3))
        .await;
}
