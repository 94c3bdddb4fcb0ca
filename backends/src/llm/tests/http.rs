//! The shared HTTP layer: backoff schedule, truncation, loopback detection, and what a
//! failed name lookup says.

use std::time::Duration;

use aquachat_runtime::backend::LlmError;
use reqwest::Url;
use reqwest::dns::{Name, Resolve, Resolving};
use serde_json::json;

use crate::llm::http::{JsonEndpoint, retry_delay, truncate};
use crate::llm::key::is_loopback;

#[test]
fn the_backoff_doubles_from_half_a_second_and_is_capped() {
    let waits: Vec<f64> = (0..7).map(|r| retry_delay(r, None).as_secs_f64()).collect();
    assert_eq!(waits, [0.5, 1.0, 2.0, 4.0, 8.0, 8.0, 8.0]);
    assert_eq!(retry_delay(u32::MAX, None), Duration::from_secs(8));
}

#[test]
fn retry_after_is_obeyed_up_to_ten_seconds() {
    assert_eq!(
        retry_delay(0, Some(Duration::from_secs(3))),
        Duration::from_secs(3)
    );
    assert_eq!(
        retry_delay(5, Some(Duration::from_secs(3600))),
        Duration::from_secs(10)
    );
}

#[test]
fn truncation_cuts_on_a_character_boundary_and_marks_the_cut() {
    assert_eq!(truncate("short", 300), "short");
    assert_eq!(truncate("ålesund", 3), "åle…");
    assert_eq!(truncate("🐟🐟🐟", 2), "🐟🐟…");
    assert_eq!(truncate("", 0), "");
}

#[test]
fn loopback_addresses_are_recognised() {
    for url in [
        "http://localhost:8080/v1",
        "http://127.0.0.1:11434",
        "http://127.3.2.1",
        "http://[::1]:8000/v1",
    ] {
        assert!(is_loopback(&Url::parse(url).expect("url")), "{url}");
    }
    for url in [
        "https://api.openai.com/v1",
        "http://10.0.0.5:8000",
        "http://0.0.0.0:8000",
        "http://localhost.example.com",
    ] {
        assert!(!is_loopback(&Url::parse(url).expect("url")), "{url}");
    }
}

/// A resolver that knows no name, so a lookup fails without asking the network.
struct NoNames;

impl Resolve for NoNames {
    fn resolve(&self, _name: Name) -> Resolving {
        Box::pin(async {
            Err(std::io::Error::other("failed to lookup address information").into())
        })
    }
}

#[tokio::test]
async fn a_failed_name_lookup_says_which_host_and_what_to_check() {
    let client = reqwest::Client::builder()
        .dns_resolver(std::sync::Arc::new(NoNames))
        .no_proxy()
        .build()
        .expect("client");
    let url = Url::parse("http://llm.nowhere.invalid:8000/v1/chat/completions").expect("url");
    let endpoint = JsonEndpoint::with_client(client, url, Duration::from_secs(5), 0);
    let error = endpoint
        .post::<serde_json::Value>(&json!({}), None)
        .await
        .unwrap_err();
    let LlmError::Unreachable { url, reason } = &error else {
        panic!("{error}");
    };
    assert_eq!(url, "http://llm.nowhere.invalid:8000/v1/chat/completions");
    assert!(
        reason.starts_with("cannot resolve the host name `llm.nowhere.invalid`"),
        "{reason}"
    );
    assert!(reason.ends_with("check base_url"), "{reason}");
}
