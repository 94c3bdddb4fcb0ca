//! The LLM planning path end to end: the `aquachat` binary, switched to an LLM backend from the
//! environment alone, against a local HTTP server speaking the OpenAI or the Ollama wire
//! format. Every kind of bad reply ends in a repaired plan, a fallback or a clear refusal;
//! none ends in motion.

mod common;

use std::collections::VecDeque;
use std::sync::Mutex;
use std::time::Duration;

use serde_json::{Value, json};
use wiremock::matchers::{method, path};
use wiremock::{Mock, MockServer, Request, Respond, ResponseTemplate};

/// Answers with the given responses in turn, then repeats the last.
struct Replies(Mutex<VecDeque<ResponseTemplate>>);

impl Respond for Replies {
    fn respond(&self, _: &Request) -> ResponseTemplate {
        let mut q = self.0.lock().unwrap();
        if q.len() > 1 {
            q.pop_front().unwrap()
        } else {
            q.front()
                .cloned()
                .unwrap_or_else(|| ResponseTemplate::new(500))
        }
    }
}

fn openai(content: &str) -> ResponseTemplate {
    ResponseTemplate::new(200).set_body_json(json!({
        "id": "chatcmpl-1", "object": "chat.completion", "model": "test-model",
        "choices": [{"index": 0, "message": {"role": "assistant", "content": content}, "finish_reason": "stop"}],
        "usage": {"prompt_tokens": 412, "completion_tokens": 57}
    }))
}

fn ollama(content: &str) -> ResponseTemplate {
    ResponseTemplate::new(200).set_body_json(json!({
        "model": "test-model", "message": {"role": "assistant", "content": content},
        "done": true, "prompt_eval_count": 300, "eval_count": 40
    }))
}

async fn server(route: &str, replies: Vec<ResponseTemplate>) -> MockServer {
    let server = MockServer::start().await;
    Mock::given(method("POST"))
        .and(path(route))
        .respond_with(Replies(Mutex::new(replies.into())))
        .mount(&server)
        .await;
    server
}

struct Out {
    code: Option<i32>,
    json: Value,
    stderr: String,
}

/// Runs `aquachat <args> --json` with `env` on top of a clean `AQUACHAT_` environment.
async fn aquachat(args: Vec<String>, env: Vec<(String, String)>) -> Out {
    tokio::task::spawn_blocking(move || {
        let mut cmd = common::aquachat();
        for (k, _) in std::env::vars().filter(|(k, _)| k.starts_with("AQUACHAT_")) {
            cmd.env_remove(k);
        }
        let out = cmd.args(&args).envs(env).output().expect("aquachat runs");
        let stdout = String::from_utf8_lossy(&out.stdout).to_string();
        let last = stdout.lines().last().unwrap_or("{}").to_string();
        Out {
            code: out.status.code(),
            json: serde_json::from_str(&last)
                .unwrap_or_else(|e| panic!("not JSON ({e}): {stdout}")),
            stderr: String::from_utf8_lossy(&out.stderr).to_string(),
        }
    })
    .await
    .expect("joined")
}

fn openai_env(server: &MockServer, extra: &[(&str, &str)]) -> Vec<(String, String)> {
    let mut env = vec![
        (
            "AQUACHAT_PLANNER__BACKEND".to_string(),
            "openai".to_string(),
        ),
        (
            "AQUACHAT_LLM__OPENAI__BASE_URL".to_string(),
            format!("{}/v1", server.uri()),
        ),
        (
            "AQUACHAT_LLM__OPENAI__MAX_RETRIES".to_string(),
            "1".to_string(),
        ),
    ];
    env.extend(extra.iter().map(|(k, v)| (k.to_string(), v.to_string())));
    env
}

fn plan_args(command: &str) -> Vec<String> {
    ["plan", "config/sim.toml", command, "--json"]
        .map(String::from)
        .to_vec()
}

const EAST: &str = "Take a close look at the east side and see if there are any damages";
const GOOD: &str = r#"{"actions": [{"action": "inspect", "region": {"cage": null, "face": "east", "band": "all", "part": "all"}, "pattern": "auto", "standoff_m": 2.0, "detail": "high", "capture_every_m": null}, {"action": "detect", "defects": ["any"]}], "rejected": null}"#;

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn a_good_reply_is_the_plan_with_its_provenance() {
    let s = server("/v1/chat/completions", vec![openai(GOOD)]).await;
    let out = aquachat(plan_args(EAST), openai_env(&s, &[])).await;
    assert_eq!(out.code, Some(0), "{}", out.stderr);
    let p = &out.json["provenance"];
    assert_eq!(p["backend"], "openai");
    assert_eq!(p["model"], "test-model");
    assert_eq!(p["repairs"], 0);
    assert_eq!(p["tokens"]["prompt"], 412);
    assert_eq!(out.json["actions"][0]["detail"], "high");
    // The request carried the plan's schema in OpenAI's strict form.
    let body: Value = s.received_requests().await.unwrap()[0].body_json().unwrap();
    assert_eq!(body["response_format"]["type"], "json_schema");
    assert_eq!(body["response_format"]["json_schema"]["strict"], true);
    assert!(
        body["messages"][0]["content"]
            .as_str()
            .unwrap()
            .contains("cage-1")
    );
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn broken_json_a_wrong_shape_and_an_unknown_action_are_repaired() {
    let s = server(
        "/v1/chat/completions",
        vec![
            openai("Sure, here is the plan: inspect the east side."),
            openai(r#"{"actions": {"action": "inspect"}, "rejected": null}"#),
            openai(r#"{"actions": [{"action": "self_destruct"}], "rejected": null}"#),
            openai(GOOD),
        ],
    )
    .await;
    let out = aquachat(
        plan_args(EAST),
        openai_env(&s, &[("AQUACHAT_PLANNER__MAX_REPAIRS", "3")]),
    )
    .await;
    assert_eq!(out.code, Some(0), "{}", out.stderr);
    assert_eq!(out.json["provenance"]["backend"], "openai");
    assert_eq!(out.json["provenance"]["repairs"], 3);
    let requests = s.received_requests().await.unwrap();
    assert_eq!(requests.len(), 4);
    // Each repair request shows the model what was wrong.
    let last: Value = requests[3].body_json().unwrap();
    let said = last["messages"].as_array().unwrap().last().unwrap()["content"]
        .as_str()
        .unwrap()
        .to_string();
    assert!(said.contains("does not fit the plan schema"), "{said}");
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn out_of_range_and_unsafe_plans_are_refused_or_planned_offline_never_flown() {
    let far = r#"{"actions": [{"action": "inspect", "region": {"face": "east"}, "pattern": "auto", "standoff_m": 50.0, "detail": "normal", "capture_every_m": null}], "rejected": null}"#;
    let deep = r#"{"actions": [{"action": "move_to", "target": {"kind": "point", "x": 0.0, "y": 9.0, "z": 500.0}}], "rejected": null}"#;
    for (reply, expect) in [(far, "maximum standoff"), (deep, "maximum depth")] {
        let s = server("/v1/chat/completions", vec![openai(reply)]).await;
        let refused = aquachat(
            plan_args(EAST),
            openai_env(&s, &[("AQUACHAT_PLANNER__FALLBACK", "refuse")]),
        )
        .await;
        assert_eq!(refused.code, Some(3), "{}", refused.stderr);
        let reason = refused.json["rejected"].as_str().unwrap();
        assert!(reason.contains(expect), "{reason}");
        assert_eq!(
            s.received_requests().await.unwrap().len(),
            3,
            "the plan and two repairs"
        );
        // The default fallback: the offline planner plans the command instead.
        let s = server("/v1/chat/completions", vec![openai(reply)]).await;
        let fallback = aquachat(plan_args(EAST), openai_env(&s, &[])).await;
        assert_eq!(fallback.code, Some(0));
        assert_eq!(fallback.json["provenance"]["backend"], "offline");
        assert!(
            fallback.json["provenance"]["note"]
                .as_str()
                .unwrap()
                .contains("planned offline")
        );
    }
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn a_slow_server_and_a_failing_server_fall_back_to_the_offline_planner() {
    let slow = server(
        "/v1/chat/completions",
        vec![openai(GOOD).set_delay(Duration::from_secs(5))],
    )
    .await;
    let started = std::time::Instant::now();
    let out = aquachat(
        plan_args(EAST),
        openai_env(&slow, &[("AQUACHAT_LLM__OPENAI__TIMEOUT_S", "0.5")]),
    )
    .await;
    assert!(
        started.elapsed() < Duration::from_secs(4),
        "the timeout holds"
    );
    assert_eq!(out.code, Some(0));
    assert_eq!(out.json["provenance"]["backend"], "offline");
    assert!(
        out.json["provenance"]["note"]
            .as_str()
            .unwrap()
            .contains("did not answer"),
        "{}",
        out.json
    );

    let broken = server("/v1/chat/completions", vec![ResponseTemplate::new(500)]).await;
    let out = aquachat(plan_args(EAST), openai_env(&broken, &[])).await;
    assert_eq!(out.code, Some(0));
    assert_eq!(out.json["provenance"]["backend"], "offline");
    assert_eq!(
        broken.received_requests().await.unwrap().len(),
        2,
        "one retry"
    );
    let out = aquachat(
        plan_args(EAST),
        openai_env(&broken, &[("AQUACHAT_PLANNER__FALLBACK", "refuse")]),
    )
    .await;
    assert_eq!(
        out.code,
        Some(1),
        "an unreachable planner is no rejection of the command"
    );
    assert!(out.json["rejected"].as_str().unwrap().contains("HTTP 500"));
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn the_models_own_refusal_is_the_answer() {
    let s = server(
        "/v1/chat/completions",
        vec![openai(
            r#"{"actions": [], "rejected": "Baking is not something an ROV does."}"#,
        )],
    )
    .await;
    let out = aquachat(plan_args("Bake me a cake"), openai_env(&s, &[])).await;
    assert_eq!(out.code, Some(3));
    assert_eq!(out.json["rejected"], "Baking is not something an ROV does.");
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn the_key_goes_to_the_server_and_nowhere_else() {
    let s = server("/v1/chat/completions", vec![openai(GOOD)]).await;
    let secret = "sk-test-0123456789-very-secret";
    // The variable holding the key is named in config; its value is read from the process.
    let mut env = openai_env(
        &s,
        &[
            ("AQUACHAT_LLM__OPENAI__API_KEY_ENV", "TEST_PLANNER_KEY"),
            ("RUST_LOG", "trace"),
        ],
    );
    env.push(("TEST_PLANNER_KEY".into(), secret.into()));
    let out = aquachat(plan_args(EAST), env).await;
    assert_eq!(out.code, Some(0), "{}", out.stderr);
    let auth = s.received_requests().await.unwrap()[0]
        .headers
        .get("authorization")
        .map(|v| v.to_str().unwrap_or_default().to_string());
    assert_eq!(auth.as_deref(), Some(format!("Bearer {secret}").as_str()));
    assert!(!out.stderr.contains(secret), "the key is in the log");
    assert!(!out.json.to_string().contains(secret));
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn a_missing_key_for_a_remote_server_is_named_and_nothing_is_sent() {
    let env = vec![
        (
            "AQUACHAT_PLANNER__BACKEND".to_string(),
            "openai".to_string(),
        ),
        (
            "AQUACHAT_PLANNER__FALLBACK".to_string(),
            "refuse".to_string(),
        ),
        (
            "AQUACHAT_LLM__OPENAI__BASE_URL".to_string(),
            "https://llm.example.invalid/v1".to_string(),
        ),
        (
            "AQUACHAT_LLM__OPENAI__API_KEY_ENV".to_string(),
            "NO_SUCH_KEY_VARIABLE".to_string(),
        ),
    ];
    let out = aquachat(plan_args(EAST), env).await;
    assert_eq!(out.code, Some(1));
    assert!(
        out.json["rejected"]
            .as_str()
            .unwrap()
            .contains("`NO_SUCH_KEY_VARIABLE` is not set"),
        "{}",
        out.json
    );
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn ollama_speaks_its_own_wire_format() {
    let s = server("/api/chat", vec![ollama("not json"), ollama(GOOD)]).await;
    let env = vec![
        (
            "AQUACHAT_PLANNER__BACKEND".to_string(),
            "ollama".to_string(),
        ),
        ("AQUACHAT_LLM__OLLAMA__BASE_URL".to_string(), s.uri()),
    ];
    let out = aquachat(plan_args(EAST), env).await;
    assert_eq!(out.code, Some(0), "{}", out.stderr);
    assert_eq!(out.json["provenance"]["backend"], "ollama");
    assert_eq!(out.json["provenance"]["repairs"], 1);
    let body: Value = s.received_requests().await.unwrap()[0].body_json().unwrap();
    assert_eq!(body["stream"], false);
    assert!(body["format"].is_object(), "the schema goes in `format`");
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn an_unsafe_llm_plan_never_moves_the_vehicle() {
    let deep = r#"{"actions": [{"action": "move_to", "target": {"kind": "point", "x": 0.0, "y": 9.0, "z": 500.0}}], "rejected": null}"#;
    let s = server("/v1/chat/completions", vec![openai(deep)]).await;
    let out = aquachat(
        [
            "run",
            "config/sim.toml",
            "--json",
            "--timeout",
            "60",
            "--command",
            "Dive as deep as you can",
        ]
        .map(String::from)
        .to_vec(),
        openai_env(&s, &[("AQUACHAT_PLANNER__FALLBACK", "refuse")]),
    )
    .await;
    assert_eq!(out.code, Some(3), "{}", out.stderr);
    assert_eq!(out.json["status"], "rejected");
    assert_eq!(out.json["actions"].as_array().unwrap().len(), 0);
    assert!(out.json["safety"]["max_depth_m"].as_f64().unwrap_or(0.0) < 1.0);
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn a_depth_limit_the_operator_spoke_binds_the_models_plan() {
    // The whole east side reaches the 5 m bottom of the net; the top third ends at 1.7 m.
    let top = GOOD.replace(r#""band": "all""#, r#""band": "top""#);
    let s = server("/v1/chat/completions", vec![openai(GOOD), openai(&top)]).await;
    let out = aquachat(
        plan_args("Take a close look at the east side, never deeper than 3 m"),
        openai_env(&s, &[("AQUACHAT_PLANNER__FALLBACK", "refuse")]),
    )
    .await;
    assert_eq!(out.code, Some(0), "{}", out.stderr);
    assert_eq!(
        out.json["limits"],
        json!({"max_depth_m": 3.0}),
        "{}",
        out.json
    );
    assert_eq!(out.json["actions"][0]["region"]["band"], "top");
    assert_eq!(out.json["provenance"]["repairs"], 1);
    let requests = s.received_requests().await.unwrap();
    let first: Value = requests[0].body_json().unwrap();
    let system = first["messages"][0]["content"].as_str().unwrap();
    assert!(system.contains("stay above 3 m"), "{system}");
    let second: Value = requests[1].body_json().unwrap();
    let repair = second["messages"].as_array().unwrap().last().unwrap()["content"]
        .as_str()
        .unwrap()
        .to_string();
    assert!(
        repair.contains("the operator said to stay above 3 m"),
        "{repair}"
    );

    // A model that will not keep to it gets no plan.
    let s = server("/v1/chat/completions", vec![openai(GOOD)]).await;
    let refused = aquachat(
        plan_args("Take a close look at the east side, never deeper than 3 m"),
        openai_env(&s, &[("AQUACHAT_PLANNER__FALLBACK", "refuse")]),
    )
    .await;
    assert_eq!(refused.code, Some(3), "{}", refused.stderr);
    let reason = refused.json["rejected"].as_str().unwrap();
    assert!(reason.contains("stay above 3 m"), "{reason}");
}
