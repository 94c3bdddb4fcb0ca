//! What goes wrong on the wire, for both HTTP kinds: retries, timeouts, refusals, garbage.

use std::time::{Duration, Instant};

use aquachat_runtime::backend::LlmError;
use wiremock::matchers::{method, path};
use wiremock::{Mock, MockServer, ResponseTemplate};

use super::{Kind, PLAN, hits, plan_request};

/// Each check, as one test per kind: they run in parallel, and a failure names its kind.
macro_rules! for_each_kind {
    ($($check:ident),* $(,)?) => {
        mod openai {
            $(#[tokio::test]
            async fn $check() {
                super::$check(super::Kind::OpenAi).await
            })*
        }
        mod ollama {
            $(#[tokio::test]
            async fn $check() {
                super::$check(super::Kind::Ollama).await
            })*
        }
    };
}

for_each_kind!(
    a_500_then_a_good_reply_is_retried_and_succeeds,
    a_persistent_500_fails_after_max_retries,
    a_429_waits_as_long_as_retry_after_says,
    a_400_is_returned_at_once_with_the_start_of_its_body,
    a_slow_reply_times_out_quickly_and_is_not_retried,
    a_server_not_listening_is_unreachable_with_a_reason_a_person_reads,
    a_malformed_envelope_is_a_bad_reply_and_nothing_panics,
    garbage_error_bodies_are_carried_without_panicking,
);

/// A server answering `first` `times` times, then a good reply.
async fn server_failing(kind: Kind, first: ResponseTemplate, times: u64) -> MockServer {
    let server = MockServer::start().await;
    Mock::given(method("POST"))
        .and(path(kind.path()))
        .respond_with(first)
        .up_to_n_times(times)
        .mount(&server)
        .await;
    Mock::given(method("POST"))
        .and(path(kind.path()))
        .respond_with(ResponseTemplate::new(200).set_body_json(kind.reply(PLAN)))
        .mount(&server)
        .await;
    server
}

async fn a_500_then_a_good_reply_is_retried_and_succeeds(kind: Kind) {
    let server = server_failing(kind, ResponseTemplate::new(500), 1).await;
    let reply = kind
        .backend(&server.uri(), "retry_500", "")
        .complete(&plan_request())
        .await;
    assert_eq!(reply.map(|r| r.content), Ok(PLAN.to_string()), "{kind:?}");
    assert_eq!(hits(&server).await, 2, "{kind:?}");
}

async fn a_persistent_500_fails_after_max_retries(kind: Kind) {
    let failing = ResponseTemplate::new(500).set_body_string("overloaded");
    let server = server_failing(kind, failing, u64::MAX).await;
    let started = Instant::now();
    let error = kind
        .backend(&server.uri(), "persistent_500", "max_retries = 2")
        .complete(&plan_request())
        .await
        .unwrap_err();
    assert_eq!(
        error,
        LlmError::Http {
            status: 500,
            body: "overloaded".into()
        },
        "{kind:?}"
    );
    assert_eq!(hits(&server).await, 3, "{kind:?}: one try and two retries");
    // Backoff 0.5 s, then 1 s.
    assert!(started.elapsed() >= Duration::from_millis(1400), "{kind:?}");
}

async fn a_429_waits_as_long_as_retry_after_says(kind: Kind) {
    let busy = ResponseTemplate::new(429).insert_header("retry-after", "1");
    let server = server_failing(kind, busy, 1).await;
    let started = Instant::now();
    let reply = kind
        .backend(&server.uri(), "retry_after", "")
        .complete(&plan_request())
        .await;
    assert!(reply.is_ok(), "{kind:?}: {reply:?}");
    assert_eq!(hits(&server).await, 2, "{kind:?}");
    // The first backoff alone would be 0.5 s.
    assert!(started.elapsed() >= Duration::from_millis(950), "{kind:?}");
}

async fn a_400_is_returned_at_once_with_the_start_of_its_body(kind: Kind) {
    let long = format!("{{\"error\": \"{}\"}}", "bad request ".repeat(100));
    let server = server_failing(kind, ResponseTemplate::new(400).set_body_string(long), 1).await;
    let started = Instant::now();
    let error = kind
        .backend(&server.uri(), "no_retry_400", "")
        .complete(&plan_request())
        .await
        .unwrap_err();
    let LlmError::Http { status, body } = &error else {
        panic!("{kind:?}: {error}");
    };
    assert_eq!(*status, 400);
    assert!(body.starts_with("{\"error\": \"bad request"), "{body}");
    assert_eq!(
        body.chars().count(),
        301,
        "300 characters and the mark: {body}"
    );
    assert_eq!(hits(&server).await, 1, "{kind:?}: not retried");
    assert!(started.elapsed() < Duration::from_millis(400), "{kind:?}");
}

#[tokio::test]
async fn an_ollama_404_for_an_unknown_model_is_not_retried() {
    let body = r#"{"error":"model 'qwen9' not found, try pulling it first"}"#;
    let server = server_failing(
        Kind::Ollama,
        ResponseTemplate::new(404).set_body_string(body),
        1,
    )
    .await;
    let error = Kind::Ollama
        .backend(&server.uri(), "not_found", "")
        .complete(&plan_request())
        .await
        .unwrap_err();
    assert_eq!(
        error,
        LlmError::Http {
            status: 404,
            body: body.into()
        }
    );
    assert_eq!(hits(&server).await, 1);
}

async fn a_slow_reply_times_out_quickly_and_is_not_retried(kind: Kind) {
    let slow = ResponseTemplate::new(200)
        .set_body_json(kind.reply(PLAN))
        .set_delay(Duration::from_secs(10));
    let server = server_failing(kind, slow, u64::MAX).await;
    let started = Instant::now();
    let error = kind
        .backend(&server.uri(), "slow", "timeout_s = 0.3")
        .complete(&plan_request())
        .await
        .unwrap_err();
    assert_eq!(error, LlmError::Timeout(0.3), "{kind:?}");
    assert!(started.elapsed() < Duration::from_secs(2), "{kind:?}");
    assert_eq!(hits(&server).await, 1, "{kind:?}");
}

async fn a_server_not_listening_is_unreachable_with_a_reason_a_person_reads(kind: Kind) {
    // A port that was free a moment ago: nothing listens there.
    let port = std::net::TcpListener::bind("127.0.0.1:0")
        .and_then(|l| l.local_addr())
        .map(|a| a.port())
        .expect("a free port");
    let base = format!("http://127.0.0.1:{port}");
    let error = kind
        .backend(&base, "not_listening", "max_retries = 1")
        .complete(&plan_request())
        .await
        .unwrap_err();
    let LlmError::Unreachable { url, reason } = &error else {
        panic!("{kind:?}: {error}");
    };
    assert!(url.starts_with(&base), "{url}");
    assert_eq!(reason, "connection refused: is the server running?");
}

async fn a_malformed_envelope_is_a_bad_reply_and_nothing_panics(kind: Kind) {
    let garbage: Vec<Vec<u8>> = vec![
        b"".to_vec(),
        b"not json".to_vec(),
        b"{}".to_vec(),
        b"[1, 2, 3]".to_vec(),
        b"null".to_vec(),
        br#"{"choices": []}"#.to_vec(),
        br#"{"choices": "many"}"#.to_vec(),
        br#"{"choices": [{"message": {}}]}"#.to_vec(),
        br#"{"choices": [{"message": {"content": 5}}]}"#.to_vec(),
        br#"{"choices": [{"message": {"tool_calls": [{"function": {}}]}}]}"#.to_vec(),
        br#"{"message": 5}"#.to_vec(),
        br#"{"message": {"content": null}}"#.to_vec(),
        br#"{"error": "out of memory"}"#.to_vec(),
        vec![0xff, 0xfe, 0x00, 0x7b],
        "{\"choices\": [{\"message\": {\"content\": \"\u{1F41F}"
            .as_bytes()
            .to_vec(),
    ];
    for body in &garbage {
        let server = MockServer::start().await;
        Mock::given(method("POST"))
            .respond_with(ResponseTemplate::new(200).set_body_bytes(body.clone()))
            .mount(&server)
            .await;
        let result = kind
            .backend(&server.uri(), "garbage", "")
            .complete(&plan_request())
            .await;
        let shown = String::from_utf8_lossy(body);
        assert!(
            matches!(result, Err(LlmError::BadReply(_))),
            "{kind:?} on {shown:?}: {result:?}"
        );
    }
}

async fn garbage_error_bodies_are_carried_without_panicking(kind: Kind) {
    let bytes = vec![0xff; 2000];
    let server = server_failing(kind, ResponseTemplate::new(418).set_body_bytes(bytes), 1).await;
    let error = kind
        .backend(&server.uri(), "garbage_error", "")
        .complete(&plan_request())
        .await
        .unwrap_err();
    assert!(
        matches!(&error, LlmError::Http { status: 418, body } if body.chars().count() == 301),
        "{error}"
    );
}
