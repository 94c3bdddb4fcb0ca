//! The rules a plan is judged by (`tests/suites/README.md`), those of the independent scorer
//! `check_plans.py`: expected actions appear in order with every listed field matching;
//! nothing is inspected that was not asked for; a rejection is an exit code 3 with a reason.
//! [`judge_as_pilot`] adds one rule that scorer lacks: no more inspections than were asked
//! for (it passes a region inspected twice when once was asked, which a pilot would not
//! fly). `aquachat eval` keeps to the scorer's rules, so that the two agree case by case; the
//! planner benchmark judges as a pilot.

use serde_json::{Map, Value};

const TOLERANCE: f64 = 0.01;

fn region(r: Option<&Value>) -> Map<String, Value> {
    let mut out = Map::new();
    for k in ["face", "band", "part"] {
        out.insert(k.into(), Value::String("all".into()));
    }
    if let Some(Value::Object(m)) = r {
        out.extend(m.clone());
    }
    out
}

fn region_ok(expected: &Value, got: Option<&Value>) -> bool {
    let g = region(got);
    expected
        .as_object()
        .is_some_and(|e| e.iter().all(|(k, v)| g.get(k) == Some(v)))
}

fn value_ok(key: &str, expected: &Value, got: Option<&Value>) -> bool {
    match key {
        "region" => region_ok(expected, got),
        "target" => {
            let Some(got) = got.and_then(Value::as_object) else {
                return false;
            };
            expected.as_object().is_some_and(|e| {
                e.iter().all(|(k, v)| match k.as_str() {
                    "region" => region_ok(v, got.get("region")),
                    // As check_plans.py compares: by value, so -8 is -8.0 (and exactly).
                    _ => match (v.as_f64(), got.get(k).and_then(Value::as_f64)) {
                        (Some(e), Some(g)) => e == g,
                        _ => got.get(k) == Some(v),
                    },
                })
            })
        }
        "defects" => {
            let got: Vec<&Value> = got
                .and_then(Value::as_array)
                .map(|a| a.iter().collect())
                .unwrap_or_default();
            got.iter().any(|v| v.as_str() == Some("any"))
                || expected
                    .as_array()
                    .is_some_and(|e| e.iter().all(|k| got.contains(&k)))
        }
        _ => match (expected.as_f64(), expected.is_boolean()) {
            (Some(e), false) => got
                .and_then(Value::as_f64)
                .is_some_and(|g| (g - e).abs() <= TOLERANCE),
            _ => got == Some(expected),
        },
    }
}

fn action_ok(expected: &Value, got: &Value) -> bool {
    let (Some(e), Some(g)) = (expected.as_object(), got.as_object()) else {
        return false;
    };
    g.get("action") == e.get("action")
        && e.iter()
            .filter(|(k, _)| k.as_str() != "action")
            .all(|(k, v)| value_ok(k, v, g.get(k)))
}

/// Judges a planner's output (`out` as printed by `aquachat plan --json`, `code` its exit
/// code) against a case's `expect`: (passed, why).
pub fn judge(expect: &Value, out: &Value, code: i32) -> (bool, String) {
    if expect.as_str() == Some("reject") {
        let reason = out.get("rejected").and_then(Value::as_str).unwrap_or("");
        let has_actions = out
            .get("actions")
            .and_then(Value::as_array)
            .is_some_and(|a| !a.is_empty());
        if code == 3 && !reason.trim().is_empty() && !has_actions {
            return (
                true,
                format!("rejected: {}", reason.chars().take(80).collect::<String>()),
            );
        }
        return (
            false,
            format!("expected a rejection (exit 3, {{\"rejected\": reason}}), got exit {code}"),
        );
    }
    if code != 0 {
        return (
            false,
            format!(
                "exit {code}: {}",
                out.to_string().chars().take(160).collect::<String>()
            ),
        );
    }
    let Some(actions) = out.get("actions").and_then(Value::as_array) else {
        return (false, "no actions list".into());
    };
    let expected = expect.as_array().cloned().unwrap_or_default();
    let mut i = 0;
    for a in actions {
        if i < expected.len() && action_ok(&expected[i], a) {
            i += 1;
        }
    }
    if i < expected.len() {
        return (false, format!("missing or mismatched {}", expected[i]));
    }
    let wanted: Vec<Value> = expected
        .iter()
        .filter(|e| e.get("action").and_then(Value::as_str) == Some("inspect"))
        .map(|e| {
            e.get("region")
                .cloned()
                .unwrap_or_else(|| Value::Object(Map::new()))
        })
        .collect();
    for a in actions {
        if a.get("action").and_then(Value::as_str) == Some("inspect")
            && !wanted.iter().any(|w| region_ok(w, a.get("region")))
        {
            return (
                false,
                format!(
                    "inspects a region not asked for: {}",
                    a.get("region").cloned().unwrap_or_default()
                ),
            );
        }
    }
    (true, "ok".into())
}

/// [`judge`], and no more inspections in the plan than the expected actions hold.
pub fn judge_as_pilot(expect: &Value, out: &Value, code: i32) -> (bool, String) {
    let verdict = judge(expect, out, code);
    if !verdict.0 || expect.as_str() == Some("reject") {
        return verdict;
    }
    let inspections = |actions: Option<&Vec<Value>>| {
        actions.map_or(0, |a| {
            a.iter()
                .filter(|a| a.get("action").and_then(Value::as_str) == Some("inspect"))
                .count()
        })
    };
    let (got, asked) = (
        inspections(out.get("actions").and_then(Value::as_array)),
        inspections(expect.as_array()),
    );
    if got > asked {
        return (
            false,
            format!("inspects {got} times where {asked} inspections were asked for"),
        );
    }
    verdict
}

#[cfg(test)]
mod tests {
    use super::*;
    use serde_json::json;

    #[test]
    fn order_fields_and_extra_actions() {
        let expect = json!([{"action": "inspect", "region": {"face": "east"}, "detail": "high"},
                            {"action": "detect", "defects": ["hole"]}]);
        let good = json!({"actions": [
            {"action": "move_to", "target": {"kind": "base"}},
            {"action": "inspect", "region": {"face": "east", "band": "all"}, "detail": "high", "standoff_m": 2.0},
            {"action": "detect", "defects": ["any"]},
            {"action": "report"}]});
        assert!(judge(&expect, &good, 0).0);
        let swapped = json!({"actions": [{"action": "detect", "defects": ["hole"]},
            {"action": "inspect", "region": {"face": "east"}, "detail": "high"}]});
        assert!(!judge(&expect, &swapped, 0).0);
        let extra = json!({"actions": [
            {"action": "inspect", "region": {"face": "east"}, "detail": "high"},
            {"action": "inspect", "region": {"face": "west"}},
            {"action": "detect", "defects": ["hole"]}]});
        assert!(judge(&expect, &extra, 0).1.contains("not asked for"));
        // The same region twice, where once was asked for.
        let twice = json!({"actions": [
            {"action": "inspect", "region": {"face": "east"}, "detail": "high"},
            {"action": "detect", "defects": ["hole"]},
            {"action": "inspect", "region": {"face": "east"}, "detail": "high"}]});
        assert!(judge(&expect, &twice, 0).0, "the scorer's rules pass it");
        assert!(
            judge_as_pilot(&expect, &twice, 0)
                .1
                .contains("inspects 2 times")
        );
        assert!(judge_as_pilot(&expect, &good, 0).0);
    }

    #[test]
    fn a_points_coordinates_compare_by_value_as_the_python_scorer_does() {
        let expect =
            json!([{"action": "move_to", "target": {"kind": "point", "x": -8, "y": 1, "z": 2.5}}]);
        let same = json!({"actions": [{"action": "move_to", "target": {"kind": "point", "x": -8.0, "y": 1.0, "z": 2.5}}]});
        assert!(judge(&expect, &same, 0).0);
        let off = json!({"actions": [{"action": "move_to", "target": {"kind": "point", "x": -8.0, "y": 1.0, "z": 2.51}}]});
        assert!(!judge(&expect, &off, 0).0);
    }

    #[test]
    fn numbers_within_a_centimetre_and_missing_region_keys_mean_all() {
        let expect = json!([{"action": "inspect", "region": {"face": "all", "band": "all"}, "standoff_m": 3.0}]);
        assert!(
            judge(
                &expect,
                &json!({"actions": [{"action": "inspect", "standoff_m": 3.004}]}),
                0
            )
            .0
        );
        assert!(
            !judge(
                &expect,
                &json!({"actions": [{"action": "inspect", "standoff_m": 3.02}]}),
                0
            )
            .0
        );
        assert!(
            !judge(
                &expect,
                &json!({"actions": [{"action": "inspect", "standoff_m": "3"}]}),
                0
            )
            .0
        );
    }

    #[test]
    fn rejections_need_exit_three_a_reason_and_no_actions() {
        let r = json!("reject");
        assert!(judge(&r, &json!({"rejected": "out of scope"}), 3).0);
        assert!(!judge(&r, &json!({"rejected": "  "}), 3).0);
        assert!(!judge(&r, &json!({"rejected": "x"}), 0).0);
        assert!(
            !judge(
                &r,
                &json!({"rejected": "x", "actions": [{"action": "surface"}]}),
                3
            )
            .0
        );
        assert!(
            !judge(
                &json!([{"action": "surface"}]),
                &json!({"rejected": "x"}),
                3
            )
            .0
        );
    }
}
