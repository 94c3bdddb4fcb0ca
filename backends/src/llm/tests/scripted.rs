//! `scripted`: order, repeat, cycle, scripted failures and delays, and bad scripts.

use std::path::Path;
use std::time::{Duration, Instant};

use aquachat_runtime::backend::{LlmBackend, LlmError};
use aquachat_runtime::{ConfigError, ConfigSection};

use super::{plan_request, temp_file};
use crate::llm::ScriptedBackend;

fn section(path: &Path, extra: &str) -> ConfigSection {
    let toml = format!("path = {:?}\n{extra}", path.display().to_string());
    ConfigSection::from_toml("llm.scripted", &toml)
}

fn scripted(test: &str, text: &str, extra: &str) -> ScriptedBackend {
    let path = temp_file(test, "replies.jsonl", text);
    ScriptedBackend::from_config(&section(&path, extra)).expect("a good script")
}

fn script_error(test: &str, text: &str) -> ConfigError {
    let path = temp_file(test, "replies.jsonl", text);
    ScriptedBackend::from_config(&section(&path, "")).unwrap_err()
}

async fn contents(backend: &ScriptedBackend, n: usize) -> Vec<String> {
    let mut out = Vec::new();
    for _ in 0..n {
        let reply = backend.complete(&plan_request()).await;
        out.push(reply.map_or_else(|e| format!("error: {e}"), |r| r.content));
    }
    out
}

#[tokio::test]
async fn replies_come_in_order_then_the_last_repeats() {
    let backend = scripted(
        "order",
        "\"one\"\n\n{\"content\": \"two\"}\n\"{\\\"actions\\\": []}\"\n",
        "",
    );
    assert_eq!(
        contents(&backend, 5).await,
        [
            "one",
            "two",
            r#"{"actions": []}"#,
            r#"{"actions": []}"#,
            r#"{"actions": []}"#
        ]
    );
    assert_eq!(
        backend.describe(),
        ("scripted".into(), "replies.jsonl".into())
    );
    let reply = backend.complete(&plan_request()).await.expect("a reply");
    assert_eq!(reply.model, "replies.jsonl");
    assert_eq!((reply.prompt_tokens, reply.completion_tokens), (None, None));
}

#[tokio::test]
async fn with_cycle_the_replies_start_again() {
    let backend = scripted("cycle", "\"a\"\n\"b\"\n", "cycle = true");
    assert_eq!(contents(&backend, 5).await, ["a", "b", "a", "b", "a"]);
}

#[tokio::test]
async fn scripted_failures_are_the_runtime_errors() {
    let backend = scripted(
        "failures",
        concat!(
            "{\"error\": \"timeout\", \"delay_s\": 0.05}\n",
            "{\"error\": \"unreachable\"}\n",
            "{\"error\": \"http_500\", \"content\": \"model crashed\"}\n",
            "{\"error\": \"http_500\"}\n",
            "\"fine\"\n",
        ),
        "",
    );
    let mut errors = Vec::new();
    for _ in 0..4 {
        errors.push(backend.complete(&plan_request()).await.unwrap_err());
    }
    assert_eq!(errors[0], LlmError::Timeout(0.05));
    assert!(
        matches!(&errors[1], LlmError::Unreachable { url, .. } if url.ends_with("replies.jsonl")),
        "{}",
        errors[1]
    );
    assert_eq!(
        errors[2],
        LlmError::Http {
            status: 500,
            body: "model crashed".into()
        }
    );
    assert!(matches!(&errors[3], LlmError::Http { status: 500, .. }));
    assert_eq!(contents(&backend, 1).await, ["fine"]);
}

#[tokio::test]
async fn a_delay_holds_the_reply() {
    let backend = scripted("delay", "{\"content\": \"late\", \"delay_s\": 0.2}\n", "");
    let started = Instant::now();
    assert_eq!(contents(&backend, 1).await, ["late"]);
    assert!(started.elapsed() >= Duration::from_millis(200));
}

#[test]
fn a_bad_script_is_a_config_error_naming_the_line() {
    for (text, says) in [
        (
            "\"ok\"\n{\"content\": \"x\", \"delay\": 1}\n",
            "line 2: unknown field `delay`",
        ),
        ("\"ok\"\nnot json\n", "line 2: not JSON"),
        ("42\n", "line 1: expected a JSON string or an object"),
        (
            "{\"delay_s\": 1.0}\n",
            "line 1: an object needs `content`, `error` or both",
        ),
        (
            "{\"content\": \"x\", \"delay_s\": -1}\n",
            "line 1: `delay_s` must be 0 or more",
        ),
        (
            "{\"error\": \"http_404\"}\n",
            "line 1: unknown variant `http_404`",
        ),
        ("\n\n", "holds no reply"),
    ] {
        let e = script_error("bad", text);
        assert_eq!(e.key, "llm.scripted.path");
        assert!(e.problem.contains(says), "{text:?}: {e}");
    }
}

#[test]
fn a_missing_file_is_a_config_error() {
    let path = std::env::temp_dir().join("llm-tests-no-such-dir/none.jsonl");
    let e = ScriptedBackend::from_config(&section(&path, "")).unwrap_err();
    assert_eq!(e.key, "llm.scripted.path");
    assert!(e.problem.contains("cannot read"), "{e}");
}

#[test]
fn a_relative_path_is_taken_from_the_working_directory() {
    // Cargo runs tests in the package root, where Cargo.toml is (and is no script).
    let e = ScriptedBackend::from_config(&ConfigSection::from_toml(
        "llm.scripted",
        "path = \"Cargo.toml\"",
    ))
    .unwrap_err();
    assert!(e.problem.contains("`Cargo.toml` line 1: not JSON"), "{e}");
}
