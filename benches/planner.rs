//! The offline planner, measured: planning time over every command of the hand-written
//! suites (the paper's and the unseen ones, refusals included), planned many times over; and
//! how it reads `tests/suites/generated-commands.jsonl`, commands written from plans by
//! `tests/suites/generate.py` in many operator voices and never used to tune the planner:
//! the share it plans as expected, the share it asks back (unsure, where a plan was
//! expected), the share it gets wrong while sure (a wrong plan flown, or a command it must
//! refuse planned), and the share it refuses though a plan was expected; the same for
//! `tests/suites/blind-commands.jsonl`, 200 commands written from `blind-brief.md` by a writer
//! who never saw the planner, and `tests/suites/blind-probes.jsonl`, 6250 more written so.
//! Plans are judged as a pilot would (`judge_as_pilot`: the scorer's rules, and no region
//! inspected more often than asked). Run: `cargo bench --bench planner`. The last line is one
//! JSON object.

use std::time::Instant;

use aquachat::builtin_registry;
use aquachat::eval::{judge::judge_as_pilot, plan_output, suite};
use aquachat_actors::planner::Planner;
use aquachat_actors::planner::backend::PlanState;
use aquachat_runtime::Deployment;
use serde_json::json;

const ROUNDS: usize = 300;

fn main() {
    let deployment = Deployment::load_with("config/sim.toml", false).expect("config/sim.toml");
    let entry = deployment
        .actors_of_kind("planner")
        .next()
        .expect("a planner");
    let registry = builtin_registry();
    let planner = Planner::from_config(
        &deployment.actor_section(entry),
        deployment.site.clone(),
        &registry,
        &deployment,
        &deployment.make_clock(),
    )
    .expect("planner");
    let mut commands = Vec::new();
    for path in [
        "tests/suites/paper-commands.jsonl",
        "tests/suites/loose-commands.jsonl",
    ] {
        commands.extend(
            suite::load(path.as_ref())
                .expect("suite")
                .into_iter()
                .map(|c| c.command),
        );
    }
    let runtime = tokio::runtime::Builder::new_current_thread()
        .build()
        .expect("runtime");
    let mut times_us = Vec::with_capacity(commands.len() * ROUNDS);
    let mut refused = 0;
    runtime.block_on(async {
        // One warm-up round, not measured.
        for c in &commands {
            let _ = planner.plan(c, 1, PlanState::default()).await;
        }
        for _ in 0..ROUNDS {
            for c in &commands {
                let t = Instant::now();
                let r = planner.plan(c, 1, PlanState::default()).await;
                times_us.push(t.elapsed().as_secs_f64() * 1e6);
                refused += usize::from(r.is_err());
            }
        }
    });
    let reading = runtime.block_on(read_suite(
        &planner,
        "tests/suites/generated-commands.jsonl",
    ));
    let blind = runtime.block_on(read_suite(&planner, "tests/suites/blind-commands.jsonl"));
    let probes = runtime.block_on(read_suite(&planner, "tests/suites/blind-probes.jsonl"));
    times_us.sort_by(f64::total_cmp);
    let pct = |p: f64| times_us[((times_us.len() - 1) as f64 * p).round() as usize];
    let (p50, p99, max) = (pct(0.5), pct(0.99), times_us[times_us.len() - 1]);
    eprintln!(
        "{} commands x {ROUNDS}: p50 {p50:.1} us, p99 {p99:.1} us, max {max:.1} us ({} refusals a round)",
        commands.len(),
        refused / ROUNDS
    );
    println!(
        "{}",
        json!({
            "commands": commands.len(),
            "plans": times_us.len(),
            "plan_time_ms_p50": p50 / 1e3,
            "plan_time_ms_p99": p99 / 1e3,
            "plan_time_ms_max": max / 1e3,
            "backend": "offline",
            "generated": reading,
            "blind": blind,
            "blind_probes": probes,
        })
    );
}

/// How the planner reads a suite, each command planned once.
async fn read_suite(planner: &Planner, path: &str) -> serde_json::Value {
    let cases = suite::load(path.as_ref()).expect("suite");
    let (mut right, mut asked, mut sure_wrong, mut refused) = (0, 0, 0, 0);
    for case in &cases {
        let result = planner.plan(&case.command, 1, PlanState::default()).await;
        let (out, code) = plan_output(&result);
        if judge_as_pilot(&case.expect, &out, code).0 {
            right += 1;
        } else if case.expects_rejection() || out.get("actions").is_some() {
            sure_wrong += 1;
        } else if out.get("question").is_some() {
            asked += 1;
        } else {
            refused += 1;
        }
    }
    let n = cases.len().max(1) as f64;
    let share = |k: usize| (k as f64 / n * 1000.0).round() / 1000.0;
    eprintln!(
        "{path}: {} commands, {right} as expected, {asked} asked back, {sure_wrong} wrong while \
         sure, {refused} refused though a plan was expected",
        cases.len()
    );
    json!({
        "cases": cases.len(),
        "right": share(right),
        "asked": share(asked),
        "sure_wrong": share(sure_wrong),
        "wrongly_refused": share(refused),
    })
}
