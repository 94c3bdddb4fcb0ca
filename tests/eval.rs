//! `aquachat eval`: the project's scorer agrees with the independent `check_plans.py` case by
//! case, on the paper's suite and on commands the planner was never tuned on, and flies what
//! it accepts.

mod common;

use std::collections::BTreeMap;

use serde_json::Value;

fn eval(suite: &str, flights: bool) -> Value {
    let mut cmd = common::aquachat();
    cmd.args(["eval", "config/sim.toml", "--suite", suite, "--json"]);
    if !flights {
        cmd.arg("--no-flight");
    }
    let out = cmd.output().unwrap();
    assert_eq!(
        out.status.code(),
        Some(0),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let stdout = String::from_utf8_lossy(&out.stdout);
    serde_json::from_str(stdout.lines().last().unwrap()).unwrap()
}

/// `check_plans.py`'s verdict per case id.
fn independent(suite: &str) -> BTreeMap<String, bool> {
    let out = std::process::Command::new("python3")
        .args([
            "tests/suites/check_plans.py",
            "--suite",
            suite,
            "--",
            env!("CARGO_BIN_EXE_aquachat"),
            "plan",
            "config/sim.toml",
            "--json",
        ])
        .output()
        .expect("python3 runs");
    String::from_utf8_lossy(&out.stdout)
        .lines()
        .filter_map(|l| {
            let mut words = l.split_whitespace();
            let verdict = words.next()?;
            let id = words.next()?;
            matches!(verdict, "PASS" | "FAIL").then(|| (id.to_string(), verdict == "PASS"))
        })
        .collect()
}

fn ours(report: &Value) -> BTreeMap<String, bool> {
    report["cases"]
        .as_array()
        .unwrap()
        .iter()
        .map(|c| {
            (
                c["id"].as_str().unwrap().to_string(),
                c["plan_ok"].as_bool().unwrap(),
            )
        })
        .collect()
}

#[test]
fn both_scorers_agree_on_every_case() {
    for suite in [
        "tests/suites/paper-commands.jsonl",
        "tests/suites/loose-commands.jsonl",
        "tests/suites/blind-commands.jsonl",
    ] {
        let report = eval(suite, false);
        let theirs = independent(suite);
        assert!(!theirs.is_empty(), "check_plans.py printed no verdicts");
        assert_eq!(ours(&report), theirs, "{suite}");
    }
}

#[test]
fn the_paper_suite_plans_and_flies_in_full() {
    let report = eval("tests/suites/paper-commands.jsonl", true);
    assert_eq!(report["psr"], 1.0, "{report:#}");
    assert_eq!(report["exesr"], 1.0, "{report:#}");
    assert_eq!(report["by_type"]["structured"]["cases"], 7);
    assert_eq!(report["by_type"]["unstructured"]["cases"], 8);
    assert!(report["plan_time_ms_p99"].as_f64().unwrap() > 0.0);
    for case in report["cases"].as_array().unwrap() {
        assert_eq!(case["exec_ok"], true, "{case}");
    }
}

#[test]
fn commands_never_seen_while_building_the_planner_are_understood() {
    let report = eval("tests/suites/loose-commands.jsonl", false);
    let failed: Vec<&Value> = report["cases"]
        .as_array()
        .unwrap()
        .iter()
        .filter(|c| c["plan_ok"] == false)
        .collect();
    assert!(failed.is_empty(), "{failed:#?}");
    assert!(report["exesr"].is_null(), "nothing flown with --no-flight");
}

#[test]
fn a_broken_suite_line_is_named() {
    let bad = common::scratch(
        "bad-suite.jsonl",
        "{\"id\": \"x\", \"command\": \"go home\", \"expect\": []}\n{not json\n",
    );
    let out = common::aquachat()
        .args(["eval", "config/sim.toml", "--suite"])
        .arg(&bad)
        .output()
        .unwrap();
    assert_eq!(out.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&out.stderr).contains("bad-suite.jsonl:2: not a suite case"));
}
