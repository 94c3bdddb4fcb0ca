//! What the HTTP backends share: POST a JSON body to one endpoint with a per-request timeout,
//! retry with exponential backoff on 429, 5xx and lost connections, and turn every failure
//! into an [`LlmError`] a person can act on.
//!
//! A timeout is not retried: a server that used the whole limit is busy or the model is slow,
//! and trying again would multiply the operator's wait. Other 4xx are not retried either: the
//! same request gets the same answer.

use std::error::Error as StdError;
use std::time::Duration;

use aquachat_runtime::backend::LlmError;
use reqwest::header::{AUTHORIZATION, HeaderMap, HeaderValue, RETRY_AFTER};
use reqwest::{StatusCode, Url};
use serde::de::DeserializeOwned;
use serde_json::Value;

use super::key::ApiKey;

/// How much of an error body an error carries.
const BODY_CHARS: usize = 300;
/// First backoff; each retry doubles it, up to `MAX_BACKOFF`.
const FIRST_BACKOFF: Duration = Duration::from_millis(500);
const MAX_BACKOFF: Duration = Duration::from_secs(8);
/// The longest `Retry-After` obeyed: an operator is waiting.
const MAX_RETRY_AFTER: Duration = Duration::from_secs(10);

/// One endpoint of one server, with its timeout and retry budget.
pub(super) struct JsonEndpoint {
    client: reqwest::Client,
    url: Url,
    /// The address as errors and logs show it: no user, password or query.
    shown: String,
    timeout: Duration,
    max_retries: u32,
}

/// What one attempt came to.
enum Attempt<T> {
    Done(Result<T, LlmError>),
    /// Worth another try, after `after` if the server said when.
    Retry {
        error: LlmError,
        after: Option<Duration>,
    },
}

impl JsonEndpoint {
    /// An endpoint with its own connection pool. Local servers bypass any proxy the
    /// environment names.
    pub(super) fn new(url: Url, timeout: Duration, max_retries: u32) -> Result<Self, String> {
        let mut builder = reqwest::Client::builder();
        if super::key::is_loopback(&url) {
            builder = builder.no_proxy();
        }
        let client = builder
            .build()
            .map_err(|e| format!("cannot set up the HTTP client: {}", innermost(&e)))?;
        Ok(Self::with_client(client, url, timeout, max_retries))
    }

    /// As [`new`](Self::new) with a client built elsewhere (tests give one a resolver).
    pub(super) fn with_client(
        client: reqwest::Client,
        url: Url,
        timeout: Duration,
        max_retries: u32,
    ) -> Self {
        Self {
            shown: shown_url(&url),
            client,
            url,
            timeout,
            max_retries,
        }
    }

    /// The address as errors show it.
    pub(super) fn shown(&self) -> &str {
        &self.shown
    }

    /// POSTs `body` and reads the reply as `T`, retrying what is worth retrying. `key`, if
    /// any, goes in a bearer `Authorization` header and is scrubbed from every error.
    pub(super) async fn post<T: DeserializeOwned>(
        &self,
        body: &Value,
        key: Option<&ApiKey>,
    ) -> Result<T, LlmError> {
        let mut retry = 0;
        loop {
            let outcome = match tokio::time::timeout(self.timeout, self.attempt(body, key)).await {
                Ok(outcome) => outcome,
                Err(_) => Attempt::Done(Err(LlmError::Timeout(self.timeout.as_secs_f64()))),
            };
            match outcome {
                Attempt::Done(result) => return result,
                Attempt::Retry { error, .. } if retry >= self.max_retries => return Err(error),
                Attempt::Retry { error, after } => {
                    let wait = retry_delay(retry, after);
                    tracing::warn!(
                        url = %self.shown,
                        retry = retry + 1,
                        of = self.max_retries,
                        wait_s = wait.as_secs_f64(),
                        "LLM request failed, trying again: {error}"
                    );
                    tokio::time::sleep(wait).await;
                    retry += 1;
                }
            }
        }
    }

    async fn attempt<T: DeserializeOwned>(&self, body: &Value, key: Option<&ApiKey>) -> Attempt<T> {
        let mut request = self.client.post(self.url.clone()).json(body);
        if let Some(key) = key {
            match bearer(key) {
                Some(header) => request = request.header(AUTHORIZATION, header),
                None => {
                    return Attempt::Done(Err(LlmError::Unreachable {
                        url: self.shown.clone(),
                        reason: "the API key holds characters an HTTP header cannot carry \
                                 (a line break inside it?)"
                            .into(),
                    }));
                }
            }
        }
        let response = match request.send().await {
            Ok(response) => response,
            Err(e) => return self.transport_failure(&e),
        };
        let status = response.status();
        let retry_after = retry_after(response.headers());
        let bytes = match response.bytes().await {
            Ok(bytes) => bytes,
            Err(e) => return self.transport_failure(&e),
        };
        // Scrubbed before it is cut, so no part of a key survives at the cut.
        let scrubbed = || {
            let text = String::from_utf8_lossy(&bytes);
            match key {
                Some(key) => truncate(&key.scrub(&text), BODY_CHARS),
                None => truncate(&text, BODY_CHARS),
            }
        };
        if status.is_success() {
            return Attempt::Done(serde_json::from_slice(&bytes).map_err(|e| {
                LlmError::BadReply(format!(
                    "unexpected reply from {}: {e}; the reply starts: {}",
                    self.shown,
                    scrubbed()
                ))
            }));
        }
        let error = LlmError::Http {
            status: status.as_u16(),
            body: scrubbed(),
        };
        match status {
            StatusCode::TOO_MANY_REQUESTS => Attempt::Retry {
                error,
                after: retry_after,
            },
            s if s.is_server_error() => Attempt::Retry { error, after: None },
            _ => Attempt::Done(Err(error)),
        }
    }

    fn transport_failure<T>(&self, e: &reqwest::Error) -> Attempt<T> {
        let error = LlmError::Unreachable {
            url: self.shown.clone(),
            reason: transport_reason(e),
        };
        if e.is_builder() {
            Attempt::Done(Err(error))
        } else {
            Attempt::Retry { error, after: None }
        }
    }
}

/// The `Authorization` value, or None when the key cannot be a header.
fn bearer(key: &ApiKey) -> Option<HeaderValue> {
    let mut value = HeaderValue::from_str(&format!("Bearer {}", key.expose())).ok()?;
    // Keeps the value out of hyper's and reqwest's debug output.
    value.set_sensitive(true);
    Some(value)
}

/// The wait before retry number `retry` (0 for the first): the server's `Retry-After` if it
/// gave one, capped, or the exponential backoff.
pub(super) fn retry_delay(retry: u32, retry_after: Option<Duration>) -> Duration {
    match retry_after {
        Some(after) => after.min(MAX_RETRY_AFTER),
        None => FIRST_BACKOFF
            .saturating_mul(2u32.saturating_pow(retry))
            .min(MAX_BACKOFF),
    }
}

/// `Retry-After` in seconds. The HTTP-date form is rare on APIs and left to the backoff.
fn retry_after(headers: &HeaderMap) -> Option<Duration> {
    let seconds: f64 = headers
        .get(RETRY_AFTER)?
        .to_str()
        .ok()?
        .trim()
        .parse()
        .ok()?;
    Duration::try_from_secs_f64(seconds).ok()
}

/// Why a request never got an answer, in words a person can act on.
pub(super) fn transport_reason(e: &reqwest::Error) -> String {
    let chain = || causes(e);
    let refused = chain().any(|e| {
        e.downcast_ref::<std::io::Error>()
            .is_some_and(|io| io.kind() == std::io::ErrorKind::ConnectionRefused)
    });
    if refused {
        return "connection refused: is the server running?".into();
    }
    // hyper-util names a failed lookup "dns error"; the resolver's own words come after.
    if chain().any(|e| e.to_string() == "dns error") {
        let host = e.url().and_then(Url::host_str).unwrap_or("the server");
        return format!(
            "cannot resolve the host name `{host}` ({}): check base_url",
            innermost(e)
        );
    }
    if e.is_connect() {
        return format!("cannot connect: {}", innermost(e));
    }
    if e.is_builder() {
        return format!("cannot build the request: {}", innermost(e));
    }
    format!(
        "the connection failed before the reply was complete: {}",
        innermost(e)
    )
}

/// `e` and its causes, outermost first.
fn causes<'a>(
    e: &'a (dyn StdError + 'static),
) -> impl Iterator<Item = &'a (dyn StdError + 'static)> {
    std::iter::successors(Some(e), |e| (*e).source())
}

/// The deepest cause: reqwest's own message repeats the URL and says little.
fn innermost(e: &(dyn StdError + 'static)) -> String {
    causes(e)
        .last()
        .map(ToString::to_string)
        .unwrap_or_default()
}

/// `base` with `tail` added to its path; a query (Azure's `api-version`) stays.
pub(super) fn below(base: &Url, tail: &str) -> Url {
    let mut url = base.clone();
    let path = format!("{}/{tail}", base.path().trim_end_matches('/'));
    url.set_path(&path);
    url
}

/// `url` without user, password or query, which may hold secrets.
fn shown_url(url: &Url) -> String {
    let mut shown = url.clone();
    // Both fail only for URLs that cannot have them, which then have none to hide.
    let _ = shown.set_username("");
    let _ = shown.set_password(None);
    shown.set_query(None);
    shown.to_string()
}

/// The first `max` characters of `text`, marked when cut.
pub(super) fn truncate(text: &str, max: usize) -> String {
    match text.char_indices().nth(max) {
        Some((cut, _)) => format!("{}…", &text[..cut]),
        None => text.to_string(),
    }
}
