//! `aquachat eval`: the planner against a suite of commands (PSR, scored as
//! `tests/suites/check_plans.py` scores), each accepted plan flown to the end in the
//! simulator (EXESR: completed, no safety limit crossed), and the planning time.

pub mod judge;
pub mod suite;

use std::time::{Duration, Instant};

use aquachat_actors::planner::Planner;
use aquachat_actors::planner::backend::{PlanFailure, PlanState};
use aquachat_runtime::msg::SummaryStatus;
use aquachat_runtime::plan::Plan;
use aquachat_runtime::{Deployment, Registry};
use serde::Serialize;
use serde_json::{Value, json};

use crate::mission::{RunOptions, run_mission};
use suite::Case;

/// What `aquachat plan --json` prints for a planner result, and its exit code.
pub fn plan_output(result: &Result<Plan, PlanFailure>) -> (Value, i32) {
    match result {
        Ok(plan) => (serde_json::to_value(plan).unwrap_or(Value::Null), 0),
        Err(f @ (PlanFailure::Refused(_) | PlanFailure::Invalid { .. })) => {
            (json!({ "rejected": f.to_string() }), 3)
        }
        Err(PlanFailure::Unsure(u)) => (
            json!({
                "rejected": u.reason,
                "question": u.question,
                "reading": serde_json::to_value(&u.reading).unwrap_or(Value::Null),
            }),
            3,
        ),
        Err(f @ PlanFailure::Unavailable(_)) => (json!({ "rejected": f.to_string() }), 1),
    }
}

/// How to evaluate.
#[derive(Debug, Clone, Copy)]
pub struct EvalOptions {
    /// Plan each command this many times (LLM planners vary).
    pub repeat: u32,
    /// Fly each accepted plan in the simulator.
    pub execute: bool,
}

/// One command's results over its trials.
#[derive(Debug, Clone, Serialize)]
pub struct CaseResult {
    /// Case id.
    pub id: String,
    /// Case type.
    #[serde(rename = "type")]
    pub kind: String,
    /// The command.
    pub command: String,
    /// Trials.
    pub trials: u32,
    /// Trials whose plan passed.
    pub plan_passed: u32,
    /// Accepted plans flown.
    pub flown: u32,
    /// Flown plans that completed without crossing a limit.
    pub flown_ok: u32,
    /// Planning time of each trial, ms.
    pub plan_time_ms: Vec<f64>,
    /// Why the last failing trial failed (or "ok").
    pub why: String,
}

impl CaseResult {
    /// Every trial's plan passed.
    pub fn plan_ok(&self) -> bool {
        self.plan_passed == self.trials
    }

    /// Every flown plan completed safely (`None`: nothing was flown).
    pub fn exec_ok(&self) -> Option<bool> {
        (self.flown > 0).then_some(self.flown_ok == self.flown)
    }
}

/// Runs `cases` with the deployment's planner.
pub fn evaluate(
    deployment: &Deployment,
    registry: &Registry,
    planner: &Planner,
    cases: &[Case],
    opts: EvalOptions,
) -> Result<Vec<CaseResult>, String> {
    let runtime = tokio::runtime::Builder::new_current_thread()
        .enable_all()
        .build()
        .map_err(|e| e.to_string())?;
    let mut results = Vec::new();
    for case in cases {
        let mut r = CaseResult {
            id: case.id.clone(),
            kind: case.kind.clone(),
            command: case.command.clone(),
            trials: opts.repeat.max(1),
            plan_passed: 0,
            flown: 0,
            flown_ok: 0,
            plan_time_ms: Vec::new(),
            why: "ok".into(),
        };
        for trial in 0..r.trials {
            let started = Instant::now();
            let result = runtime.block_on(planner.plan(
                &case.command,
                u64::from(trial) + 1,
                PlanState::default(),
            ));
            r.plan_time_ms.push(started.elapsed().as_secs_f64() * 1e3);
            let (out, code) = plan_output(&result);
            let (passed, why) = judge::judge(&case.expect, &out, code);
            if passed {
                r.plan_passed += 1;
            } else {
                r.why = why;
            }
            if let (true, true, Ok(plan)) = (passed, opts.execute, result) {
                r.flown += 1;
                match fly(deployment, registry, plan) {
                    Ok(()) => r.flown_ok += 1,
                    Err(why) => r.why = format!("plan ok, flight failed: {why}"),
                }
            }
        }
        results.push(r);
    }
    Ok(results)
}

fn fly(deployment: &Deployment, registry: &Registry, plan: Plan) -> Result<(), String> {
    let outcome = run_mission(
        deployment,
        registry,
        RunOptions {
            plan: Some(plan),
            wall_timeout: Some(Duration::from_secs(120)),
            ..RunOptions::default()
        },
    )
    .map_err(|e| e.to_string())?;
    let s = outcome
        .summary
        .ok_or_else(|| outcome.cut_short.unwrap_or_else(|| "no summary".into()))?;
    match (s.status, s.safety.limit_crossed) {
        (SummaryStatus::Completed, false) => Ok(()),
        (SummaryStatus::Completed, true) => {
            Err(format!("a safety limit was crossed: {:?}", s.safety))
        }
        (status, _) => Err(format!("{status:?}: {}", s.reason.unwrap_or_default())),
    }
}

fn percentile(values: &[f64], p: f64) -> f64 {
    let mut v: Vec<f64> = values.iter().copied().filter(|x| x.is_finite()).collect();
    if v.is_empty() {
        return 0.0;
    }
    v.sort_by(f64::total_cmp);
    v[((v.len() - 1) as f64 * p).round() as usize]
}

fn rates(results: &[&CaseResult]) -> (f64, Option<f64>) {
    let trials: u32 = results.iter().map(|r| r.trials).sum();
    let passed: u32 = results.iter().map(|r| r.plan_passed).sum();
    let flown: u32 = results.iter().map(|r| r.flown).sum();
    let flown_ok: u32 = results.iter().map(|r| r.flown_ok).sum();
    let psr = if trials > 0 {
        f64::from(passed) / f64::from(trials)
    } else {
        0.0
    };
    let exesr = (flown > 0).then(|| f64::from(flown_ok) / f64::from(flown));
    (psr, exesr)
}

/// The `--json` object: totals, totals by type, and each case.
pub fn report_json(results: &[CaseResult]) -> Value {
    let all: Vec<&CaseResult> = results.iter().collect();
    let (psr, exesr) = rates(&all);
    let times: Vec<f64> = results
        .iter()
        .flat_map(|r| r.plan_time_ms.clone())
        .collect();
    let mut kinds: Vec<&str> = results.iter().map(|r| r.kind.as_str()).collect();
    kinds.sort();
    kinds.dedup();
    let by_type: serde_json::Map<String, Value> = kinds
        .iter()
        .map(|k| {
            let of: Vec<&CaseResult> = results.iter().filter(|r| r.kind == *k).collect();
            let (psr, exesr) = rates(&of);
            (
                k.to_string(),
                json!({ "cases": of.len(), "psr": psr, "exesr": exesr }),
            )
        })
        .collect();
    let cases: Vec<Value> = results
        .iter()
        .map(|r| {
            json!({
                "id": r.id,
                "type": r.kind,
                "plan_ok": r.plan_ok(),
                "exec_ok": r.exec_ok(),
                "plan_time_ms": percentile(&r.plan_time_ms, 0.5),
                "trials": r.trials,
                "why": r.why,
            })
        })
        .collect();
    json!({
        "psr": psr,
        // `null` when nothing was flown (`--no-flight`, or every plan refused).
        "exesr": exesr,
        "plan_time_ms_p50": percentile(&times, 0.5),
        "plan_time_ms_p99": percentile(&times, 0.99),
        "by_type": by_type,
        "cases": cases,
    })
}

/// A table like the paper's Table 3.
pub fn report_table(results: &[CaseResult]) -> String {
    let mut s = format!(
        "{:<5} {:<13} {:<60} {:>5} {:>6} {:>9}\n",
        "id", "type", "command", "plan", "flight", "plan ms"
    );
    let mark = |ok: Option<bool>| match ok {
        Some(true) => "ok",
        Some(false) => "FAIL",
        None => "-",
    };
    for r in results {
        let mut command: String = r.command.chars().take(58).collect();
        if r.command.chars().count() > 58 {
            command.push_str("..");
        }
        s.push_str(&format!(
            "{:<5} {:<13} {:<60} {:>5} {:>6} {:>9.3}\n",
            r.id,
            r.kind,
            command,
            mark(Some(r.plan_ok())),
            mark(r.exec_ok()),
            percentile(&r.plan_time_ms, 0.5)
        ));
    }
    let json = report_json(results);
    s.push('\n');
    let pct = |v: &Value| {
        v.as_f64()
            .map_or("-".to_string(), |x| format!("{:.0}%", x * 100.0))
    };
    if let Some(by) = json["by_type"].as_object() {
        for (k, v) in by {
            s.push_str(&format!(
                "{k:<13} cases {:>3}   PSR {:>5}   EXESR {:>5}\n",
                v["cases"],
                pct(&v["psr"]),
                pct(&v["exesr"])
            ));
        }
    }
    s.push_str(&format!(
        "{:<13} cases {:>3}   PSR {:>5}   EXESR {:>5}   planning p50 {:.3} ms, p99 {:.3} ms\n",
        "all",
        results.len(),
        pct(&json["psr"]),
        pct(&json["exesr"]),
        json["plan_time_ms_p50"].as_f64().unwrap_or(0.0),
        json["plan_time_ms_p99"].as_f64().unwrap_or(0.0)
    ));
    s
}
