//! The key never shows: not in a backend's `Debug`, not in any error's `Display` or `Debug`,
//! not even when a server echoes it back.

use std::time::Duration;

use aquachat_runtime::backend::{LlmBackend, LlmError};
use wiremock::matchers::method;
use wiremock::{Mock, MockServer, Request, ResponseTemplate};

use super::{openai_at, openai_reply, plan_request};
use crate::llm::{ApiKey, OpenAiBackend};

const KEY: &str = "sk-secret-4f9a2c7e1b8d6035";

fn keyed(base: &str, test: &str, extra: &str) -> OpenAiBackend {
    openai_at(base, test, extra).with_api_key(ApiKey::new(KEY))
}

/// Neither the key nor its first half appears anywhere in `text`.
fn assert_no_key(what: &str, text: &str) {
    assert!(
        !text.contains(&KEY[..KEY.len() / 2]),
        "{what} shows the key: {text}"
    );
}

fn assert_error_hides_key(error: &LlmError) {
    assert_no_key("Display", &error.to_string());
    assert_no_key("Debug", &format!("{error:?}"));
}

/// A server that answers `status` with a body quoting the request's Authorization header,
/// as a careless proxy might.
async fn echoing_server(status: u16, padding: usize) -> MockServer {
    let server = MockServer::start().await;
    Mock::given(method("POST"))
        .respond_with(move |request: &Request| {
            let header = request
                .headers
                .get("authorization")
                .and_then(|v| v.to_str().ok())
                .unwrap_or_default()
                .to_string();
            ResponseTemplate::new(status).set_body_string(format!(
                "{}invalid credentials: {header}",
                " ".repeat(padding)
            ))
        })
        .mount(&server)
        .await;
    server
}

#[test]
fn debug_of_a_key_and_of_a_backend_shows_no_key() {
    assert_eq!(format!("{:?}", ApiKey::new(KEY)), "ApiKey(<redacted>)");
    let backend = keyed("http://127.0.0.1:9", "debug", "");
    let shown = format!("{backend:?}");
    assert_no_key("backend Debug", &shown);
    assert!(shown.contains("test-model"), "{shown}");
}

#[tokio::test]
async fn an_error_body_that_echoes_the_key_is_scrubbed() {
    // 401 (returned at once) and 500 (retried, then returned); the padding puts the key
    // across the 300-character cut, so a cut before the scrub would leave half of it.
    for (status, padding) in [(401, 0), (500, 0), (401, 270)] {
        let server = echoing_server(status, padding).await;
        let error = keyed(&server.uri(), "echo", "max_retries = 0")
            .complete(&plan_request())
            .await
            .unwrap_err();
        assert!(matches!(error, LlmError::Http { .. }), "{error}");
        assert_error_hides_key(&error);
        if padding == 0 {
            assert!(error.to_string().contains("Bearer <redacted>"), "{error}");
        }
    }
}

#[tokio::test]
async fn a_bad_envelope_that_echoes_the_key_is_scrubbed() {
    let server = echoing_server(200, 0).await;
    let error = keyed(&server.uri(), "echo_200", "")
        .complete(&plan_request())
        .await
        .unwrap_err();
    assert!(matches!(error, LlmError::BadReply(_)), "{error}");
    assert_error_hides_key(&error);
}

#[tokio::test]
async fn timeout_unreachable_and_missing_key_errors_show_no_key() {
    let server = MockServer::start().await;
    Mock::given(method("POST"))
        .respond_with(
            ResponseTemplate::new(200)
                .set_body_json(openai_reply("late"))
                .set_delay(Duration::from_secs(5)),
        )
        .mount(&server)
        .await;
    let timeout = keyed(&server.uri(), "secret_timeout", "timeout_s = 0.2")
        .complete(&plan_request())
        .await
        .unwrap_err();
    assert_eq!(timeout, LlmError::Timeout(0.2));
    assert_error_hides_key(&timeout);

    let port = std::net::TcpListener::bind("127.0.0.1:0")
        .and_then(|l| l.local_addr())
        .map(|a| a.port())
        .expect("a free port");
    let unreachable = keyed(
        &format!("http://127.0.0.1:{port}"),
        "secret_down",
        "max_retries = 0",
    )
    .complete(&plan_request())
    .await
    .unwrap_err();
    assert!(
        matches!(unreachable, LlmError::Unreachable { .. }),
        "{unreachable}"
    );
    assert_error_hides_key(&unreachable);

    let missing = LlmError::MissingKey("OPENAI_API_KEY".into());
    assert_error_hides_key(&missing);
}

#[tokio::test]
async fn a_key_that_cannot_be_a_header_is_refused_without_quoting_it() {
    let server = MockServer::start().await;
    let backend = openai_at(&server.uri(), "bad_header", "")
        .with_api_key(ApiKey::new(format!("{KEY}\nX-Injected: 1")));
    let error = backend.complete(&plan_request()).await.unwrap_err();
    assert!(matches!(error, LlmError::Unreachable { .. }), "{error}");
    assert_error_hides_key(&error);
    assert_eq!(super::hits(&server).await, 0, "nothing sent");
}

#[test]
fn a_key_pasted_into_api_key_env_is_refused_without_quoting_it() {
    let section = aquachat_runtime::ConfigSection::from_toml(
        "llm.openai",
        &format!("model = \"m\"\napi_key_env = \"{KEY}\""),
    );
    let error = OpenAiBackend::from_config(&section).unwrap_err();
    assert_eq!(error.key, "llm.openai.api_key_env");
    assert_no_key("config error", &error.to_string());
    assert_no_key("config error Debug", &format!("{error:?}"));
}

#[test]
fn the_user_and_password_in_a_base_url_are_not_shown() {
    let backend = openai_at("http://admin:hunter2@127.0.0.1:9", "userinfo", "");
    let shown = format!("{backend:?}");
    assert!(
        !shown.contains("hunter2") && !shown.contains("admin"),
        "{shown}"
    );
    assert_eq!(backend.describe().1, "test-model");
}
