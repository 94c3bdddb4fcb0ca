//! The paper's commands, scored with the rules of `shared/eval/check_plans.py`.

use std::path::PathBuf;

use serde_json::{Value, json};

use super::*;

const TOL: f64 = 0.01;

fn region(r: Option<&Value>) -> serde_json::Map<String, Value> {
    let mut out = serde_json::Map::new();
    for k in ["face", "band", "part"] {
        out.insert(k.into(), json!("all"));
    }
    if let Some(Value::Object(m)) = r {
        for (k, v) in m {
            out.insert(k.clone(), v.clone());
        }
    }
    out
}

fn region_ok(exp: &Value, got: Option<&Value>) -> bool {
    let g = region(got);
    match exp.as_object() {
        Some(e) => e.iter().all(|(k, v)| g.get(k) == Some(v)),
        None => false,
    }
}

fn value_ok(key: &str, exp: &Value, got: Option<&Value>) -> bool {
    match key {
        "region" => region_ok(exp, got),
        "target" => {
            let Some(got) = got.and_then(Value::as_object) else {
                return false;
            };
            exp.as_object().is_some_and(|e| {
                e.iter().all(|(k, v)| {
                    if k == "region" {
                        region_ok(v, got.get("region"))
                    } else {
                        got.get(k) == Some(v)
                    }
                })
            })
        }
        "defects" => {
            let got: Vec<&Value> = got
                .and_then(Value::as_array)
                .map(|a| a.iter().collect())
                .unwrap_or_default();
            got.contains(&&json!("any"))
                || exp
                    .as_array()
                    .is_some_and(|e| e.iter().all(|k| got.contains(&k)))
        }
        _ => match (exp, got) {
            (Value::Number(e), Some(Value::Number(g))) => {
                matches!((e.as_f64(), g.as_f64()), (Some(e), Some(g)) if (g - e).abs() <= TOL)
            }
            (Value::Number(_), _) => false,
            (e, g) => g == Some(e),
        },
    }
}

fn action_ok(exp: &Value, got: &Value) -> bool {
    if got.get("action") != exp.get("action") {
        return false;
    }
    exp.as_object().is_some_and(|e| {
        e.iter()
            .filter(|(k, _)| k.as_str() != "action")
            .all(|(k, v)| value_ok(k, v, got.get(k)))
    })
}

/// `judge` of check_plans.py: `out` is the planner's JSON, `code` its exit code.
pub(super) fn judge(expect: &Value, out: &Value, code: i32) -> (bool, String) {
    if expect == "reject" {
        let reason = out.get("rejected").and_then(Value::as_str).unwrap_or("");
        let no_actions = match out.get("actions") {
            None | Some(Value::Null) => true,
            Some(Value::Array(a)) => a.is_empty(),
            Some(_) => false,
        };
        if code == 3 && !reason.trim().is_empty() && no_actions {
            return (true, format!("rejected: {reason}"));
        }
        return (false, format!("expected a rejection, got exit {code}"));
    }
    if code != 0 {
        return (false, format!("exit {code}: {out}"));
    }
    let Some(actions) = out.get("actions").and_then(Value::as_array) else {
        return (false, "no actions list".into());
    };
    let expect = expect.as_array().cloned().unwrap_or_default();
    let mut i = 0;
    for a in actions {
        if i < expect.len() && a.is_object() && action_ok(&expect[i], a) {
            i += 1;
        }
    }
    if i < expect.len() {
        return (false, format!("missing or mismatched {}", expect[i]));
    }
    let wanted: Vec<Value> = expect
        .iter()
        .filter(|e| e.get("action") == Some(&json!("inspect")))
        .map(|e| e.get("region").cloned().unwrap_or(json!({})))
        .collect();
    for a in actions {
        if a.get("action") == Some(&json!("inspect"))
            && !wanted.iter().any(|w| region_ok(w, a.get("region")))
        {
            return (
                false,
                format!("inspects a region not asked for: {}", a["region"]),
            );
        }
    }
    (true, "ok".into())
}

/// What `aquachat plan --json` would print, and its exit code.
pub(super) fn cli_output(result: &Result<Draft, Refusal>) -> (Value, i32) {
    match result {
        Ok(d) => (plan_json(d), 0),
        Err(r) => (json!({ "rejected": r.reason }), 3),
    }
}

/// The paper's suite: the copy in the workspace's `tests/suites/` (kept identical to
/// `shared/eval/paper-commands.jsonl`; CI compares them), or where `AQUACHAT_EVAL_SUITE` says.
fn suite_path() -> Option<PathBuf> {
    if let Ok(p) = std::env::var("AQUACHAT_EVAL_SUITE") {
        return Some(PathBuf::from(p));
    }
    let path =
        PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../tests/suites/paper-commands.jsonl");
    path.is_file().then_some(path)
}

#[test]
fn paper_commands_all_pass() {
    let path = suite_path().expect("tests/suites/paper-commands.jsonl not found");
    let text = std::fs::read_to_string(&path).expect("suite readable");
    let planner = one_pen();
    let (mut passed, mut failed) = (0, 0);
    let mut failures = Vec::new();
    for line in text.lines().filter(|l| !l.trim().is_empty()) {
        let case: Value = serde_json::from_str(line).expect("suite line is JSON");
        let command = case["command"].as_str().unwrap_or_default();
        let result = planner.plan(command);
        let (out, code) = cli_output(&result);
        let (ok, why) = judge(&case["expect"], &out, code);
        if ok {
            passed += 1;
        } else {
            failed += 1;
            failures.push(format!(
                "{} {command:?}: {why}\n    got {}",
                case["id"],
                show(&result)
            ));
        }
    }
    println!("{passed} passed, {failed} failed");
    assert!(failures.is_empty(), "{}", failures.join("\n"));
    assert_eq!(passed, 15);
}

#[test]
fn judge_agrees_with_the_python_rules() {
    let exp = json!([{"action": "inspect", "region": {"face": "east"}}]);
    let good = json!({"actions": [{"action": "move_to", "target": {"kind": "base"}},
        {"action": "inspect", "region": {"face": "east", "band": "all", "part": "all"}}]});
    assert!(judge(&exp, &good, 0).0);
    let extra = json!({"actions": [{"action": "inspect", "region": {"face": "east"}},
        {"action": "inspect", "region": {"face": "west"}}]});
    assert!(!judge(&exp, &extra, 0).0);
    assert!(judge(&json!("reject"), &json!({"rejected": "no"}), 3).0);
    assert!(!judge(&json!("reject"), &json!({"rejected": " "}), 3).0);
    let defects = json!([{"action": "detect", "defects": ["hole"]}]);
    assert!(
        judge(
            &defects,
            &json!({"actions": [{"action": "detect", "defects": ["any"]}]}),
            0
        )
        .0
    );
    let num = json!([{"action": "hold", "duration_s": 10.0}]);
    assert!(
        judge(
            &num,
            &json!({"actions": [{"action": "hold", "duration_s": 10.005}]}),
            0
        )
        .0
    );
    assert!(
        !judge(
            &num,
            &json!({"actions": [{"action": "hold", "duration_s": 10.02}]}),
            0
        )
        .0
    );
}
