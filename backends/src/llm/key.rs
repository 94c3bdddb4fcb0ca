//! API keys: read from the environment at each request (a key exported after start works),
//! never shown. Nothing here can print a key: [`ApiKey`] has no `Display` and a redacting
//! `Debug`, and error bodies that echo it are scrubbed before they leave the backend.

use std::fmt;
use std::net::IpAddr;

use aquachat_runtime::backend::LlmError;
use reqwest::Url;

/// A secret: usable as a header value, invisible to `{:?}`.
#[derive(Clone, PartialEq, Eq)]
pub struct ApiKey(String);

impl ApiKey {
    /// Wraps a key. Surrounding whitespace (a stray newline from a `.env` file) is dropped.
    pub fn new(key: impl Into<String>) -> Self {
        Self(key.into().trim().to_string())
    }

    pub(super) fn expose(&self) -> &str {
        &self.0
    }

    /// `text` with every copy of the key replaced (a proxy may echo the header back).
    pub(super) fn scrub(&self, text: &str) -> String {
        if self.0.is_empty() {
            text.to_string()
        } else {
            text.replace(&self.0, "<redacted>")
        }
    }
}

impl fmt::Debug for ApiKey {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str("ApiKey(<redacted>)")
    }
}

/// Where a backend gets its key.
#[derive(Clone)]
pub(super) enum KeySource {
    /// This environment variable, read at each request. `optional` when the server is on
    /// this machine: local servers need no key, so an unset variable sends none.
    Env { var: String, optional: bool },
    /// A key handed over by code (tests, or an application with its own secret store).
    Given(ApiKey),
}

impl KeySource {
    /// The key to send now, if any.
    pub(super) fn resolve(&self) -> Result<Option<ApiKey>, LlmError> {
        match self {
            KeySource::Given(key) => Ok(Some(key.clone())),
            KeySource::Env { var, optional } => {
                let key = std::env::var(var)
                    .ok()
                    .map(ApiKey::new)
                    .filter(|k| !k.0.is_empty());
                match key {
                    Some(key) => Ok(Some(key)),
                    None if *optional => Ok(None),
                    None => Err(LlmError::MissingKey(var.clone())),
                }
            }
        }
    }
}

impl fmt::Debug for KeySource {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            KeySource::Env { var, optional } => f
                .debug_struct("Env")
                .field("var", var)
                .field("optional", optional)
                .finish(),
            KeySource::Given(_) => f.write_str("Given(<redacted>)"),
        }
    }
}

/// True when `url` names this machine (`localhost`, 127.0.0.0/8, `[::1]`).
pub(super) fn is_loopback(url: &Url) -> bool {
    match url.host_str() {
        Some("localhost") => true,
        Some(host) => host
            .trim_start_matches('[')
            .trim_end_matches(']')
            .parse::<IpAddr>()
            .is_ok_and(|ip| ip.is_loopback()),
        None => false,
    }
}
