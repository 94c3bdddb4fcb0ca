//! The JSON schema of a plan, generated from the plan types, for LLM backends: the shape a
//! model must answer in. Servers enforce schemas loosely or not at all (llama.cpp's grammar
//! ignores numeric bounds), so every reply is still parsed and validated in Rust.

use schemars::JsonSchema;
use serde::{Deserialize, Serialize};
use serde_json::{Map, Value, json};

use super::Action;
use crate::site::Site;

/// What an LLM answers: the actions, or why it will not plan the command.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct PlanReply {
    /// The actions, in order (empty when rejected).
    pub actions: Vec<Action>,
    /// Why the command is not planned (out of scope, unsafe); null for a plan.
    #[serde(default)]
    pub rejected: Option<String>,
}

/// The schema of [`PlanReply`], self-contained (no `$ref`), with the site's limits as bounds.
pub fn plan_schema(site: &Site) -> Value {
    let schema = schemars::schema_for!(PlanReply).to_value();
    let defs = schema
        .get("$defs")
        .and_then(Value::as_object)
        .cloned()
        .unwrap_or_default();
    let mut inlined = inline(&schema, &defs, 0);
    if let Some(o) = inlined.as_object_mut() {
        o.remove("$defs");
        o.remove("$schema");
    }
    collapse_word_lists(&mut inlined);
    bound(&mut inlined, site);
    inlined
}

/// `oneOf` of string constants (how schemars writes a documented unit enum) becomes a plain
/// `enum`: the same constraint in a tenth of the tokens, which small models and grammar-based
/// servers handle better.
fn collapse_word_lists(v: &mut Value) {
    match v {
        Value::Object(o) => {
            let words: Option<Vec<Value>> =
                o.get("oneOf").and_then(Value::as_array).and_then(|alts| {
                    alts.iter()
                        .map(|a| {
                            let a = a.as_object()?;
                            let is_word = a.get("type") == Some(&Value::String("string".into()))
                                && a.keys().all(|k| {
                                    matches!(k.as_str(), "const" | "type" | "description")
                                });
                            is_word.then(|| a.get("const").cloned()).flatten()
                        })
                        .collect()
                });
            if let Some(words) = words {
                o.remove("oneOf");
                o.insert("type".into(), Value::String("string".into()));
                o.insert("enum".into(), Value::Array(words));
            }
            o.values_mut().for_each(collapse_word_lists);
        }
        Value::Array(a) => a.iter_mut().for_each(collapse_word_lists),
        _ => {}
    }
}

/// The same schema in OpenAI's strict form: every object closed and every property
/// required (optional ones nullable), `oneOf` as `anyOf`, no defaults.
pub fn strict(schema: &Value) -> Value {
    match schema {
        Value::Object(o) => {
            let mut out = Map::new();
            for (k, v) in o {
                match k.as_str() {
                    "default" | "format" | "minimum" | "maximum" | "exclusiveMinimum"
                    | "exclusiveMaximum" => {}
                    "oneOf" => {
                        out.insert("anyOf".into(), strict(v));
                    }
                    _ => {
                        out.insert(k.clone(), strict(v));
                    }
                }
            }
            if let Some(props) = out.get("properties").and_then(Value::as_object) {
                let names: Vec<Value> = props.keys().map(|k| Value::String(k.clone())).collect();
                out.insert("required".into(), Value::Array(names));
                out.insert("additionalProperties".into(), Value::Bool(false));
            }
            Value::Object(out)
        }
        Value::Array(a) => Value::Array(a.iter().map(strict).collect()),
        other => other.clone(),
    }
}

fn inline(v: &Value, defs: &Map<String, Value>, depth: usize) -> Value {
    match v {
        Value::Object(o) => {
            if let Some(Value::String(r)) = o.get("$ref")
                && depth < 16
                && let Some(def) = r.strip_prefix("#/$defs/").and_then(|name| defs.get(name))
            {
                let mut resolved = inline(def, defs, depth + 1);
                // Keep a description given beside the reference.
                if let (Some(desc), Some(obj)) = (o.get("description"), resolved.as_object_mut()) {
                    obj.insert("description".into(), desc.clone());
                }
                return resolved;
            }
            Value::Object(
                o.iter()
                    .map(|(k, v)| (k.clone(), inline(v, defs, depth)))
                    .collect(),
            )
        }
        Value::Array(a) => Value::Array(a.iter().map(|v| inline(v, defs, depth)).collect()),
        other => other.clone(),
    }
}

/// Puts the site's limits on the numeric fields a model fills in.
fn bound(v: &mut Value, site: &Site) {
    let l = &site.limits;
    let bounds: [(&str, Value); 4] = [
        (
            "standoff_m",
            json!({"minimum": l.min_standoff_m, "maximum": l.max_standoff_m}),
        ),
        (
            "duration_s",
            json!({"exclusiveMinimum": 0.0, "maximum": l.max_hold_s}),
        ),
        (
            "capture_every_m",
            json!({"exclusiveMinimum": 0.0, "maximum": 100.0}),
        ),
        ("z", json!({"minimum": 0.0, "maximum": l.max_depth_m})),
    ];
    walk(v, &mut |key, schema| {
        for (name, b) in &bounds {
            if key == *name
                && let (Some(s), Some(b)) = (schema.as_object_mut(), b.as_object())
            {
                s.extend(b.clone());
            }
        }
    });
}

fn walk(v: &mut Value, f: &mut impl FnMut(&str, &mut Value)) {
    match v {
        Value::Object(o) => {
            if let Some(Value::Object(props)) = o.get_mut("properties") {
                for (k, p) in props.iter_mut() {
                    f(k, p);
                }
            }
            for (_, child) in o.iter_mut() {
                walk(child, f);
            }
        }
        Value::Array(a) => a.iter_mut().for_each(|c| walk(c, f)),
        _ => {}
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::site::{BasePose, Limits, World};

    fn site() -> Site {
        Site {
            vehicle: Default::default(),
            world: World {
                base: BasePose {
                    x: 0.0,
                    y: 0.0,
                    z: 0.0,
                    yaw_deg: 0.0,
                },
                pens: vec![],
                water: Default::default(),
                defects: vec![],
                obstacles: vec![],
                net: Default::default(),
            },
            limits: Limits {
                max_depth_m: 20.0,
                min_standoff_m: 0.5,
                max_standoff_m: 10.0,
                max_speed_m_s: 1.0,
                max_hold_s: 600.0,
                geofence: None,
            },
        }
    }

    #[test]
    fn the_schema_is_self_contained_and_names_every_action() {
        let s = plan_schema(&site());
        let text = s.to_string();
        assert!(!text.contains("$ref"), "{text}");
        for action in [
            "move_to", "inspect", "capture", "detect", "report", "surface", "hold",
        ] {
            assert!(text.contains(&format!("\"{action}\"")), "{action} missing");
        }
        assert!(text.contains("\"minimum\":0.5"), "standoff bound: {text}");
        assert!(
            text.contains(r#""enum":["all","north","east","south","west"]"#),
            "faces as a word list: {text}"
        );
    }

    #[test]
    fn strict_closes_every_object_and_requires_every_property() {
        let s = strict(&plan_schema(&site()));
        fn check(v: &Value) {
            if let Some(o) = v.as_object() {
                if let Some(props) = o.get("properties").and_then(Value::as_object) {
                    assert_eq!(o.get("additionalProperties"), Some(&Value::Bool(false)));
                    let req = o["required"].as_array().unwrap();
                    assert_eq!(req.len(), props.len());
                }
                assert!(!o.contains_key("oneOf") && !o.contains_key("default"));
                o.values().for_each(check);
            } else if let Some(a) = v.as_array() {
                a.iter().for_each(check);
            }
        }
        check(&s);
    }

    #[test]
    fn a_plan_in_the_json_form_reads_as_a_reply() {
        let reply: PlanReply = serde_json::from_value(json!({"actions": [
            {"action": "inspect", "region": {"face": "east"}, "pattern": "helix",
             "standoff_m": 2.0, "detail": "high", "capture_every_m": null},
            {"action": "detect", "defects": ["hole"]}
        ]}))
        .unwrap();
        assert_eq!(reply.actions.len(), 2);
        assert!(serde_json::from_value::<PlanReply>(json!({"actions": [], "x": 1})).is_err());
    }
}
