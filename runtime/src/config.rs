//! Config errors that name the file, the key and what was expected, and the typed view of one
//! config section that actor and backend factories read.

use std::fmt;
use std::path::{Path, PathBuf};

use figment::error::Kind;
use figment::value::{Dict, Value};
use figment::{Figment, Metadata, Source};
use serde::Serialize;
use serde::de::DeserializeOwned;

/// A path in config, resolved against the directory of the file that sets it (with
/// `extends`, the file that actually holds the key); `.relative()` gives the path as written.
pub use figment::value::magic::RelativePathBuf;

/// Prefix of the environment variables merged over the deployment files.
pub const ENV_PREFIX: &str = "AQUACHAT_";

/// A configuration problem: where (file or environment variable), which key, what is wrong.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct ConfigError {
    /// The file, or the environment variable, that holds the bad value.
    pub origin: String,
    /// Dotted key path (`planner.backend`), empty for the file as a whole.
    pub key: String,
    /// What is wrong and what was expected.
    pub problem: String,
}

impl fmt::Display for ConfigError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        if self.key.is_empty() {
            write!(f, "{}: {}", self.origin, self.problem)
        } else {
            write!(f, "{}: `{}`: {}", self.origin, self.key, self.problem)
        }
    }
}

impl std::error::Error for ConfigError {}

impl ConfigError {
    /// A problem with `key` in `origin`.
    pub fn new(
        origin: impl Into<String>,
        key: impl Into<String>,
        problem: impl Into<String>,
    ) -> Self {
        Self {
            origin: origin.into(),
            key: key.into(),
            problem: problem.into(),
        }
    }

    /// Every error figment reports, with `prefix` (the focused section) in front of the key.
    pub(crate) fn from_figment(err: figment::Error, prefix: &str, fallback: &str) -> Vec<Self> {
        err.into_iter()
            .map(|e| Self::one_from_figment(e, prefix, fallback))
            .collect()
    }

    fn one_from_figment(e: figment::Error, prefix: &str, fallback: &str) -> Self {
        let mut path: Vec<String> = prefix
            .split('.')
            .filter(|s| !s.is_empty())
            .map(str::to_string)
            .collect();
        path.extend(e.path.iter().cloned());
        let problem = match &e.kind {
            Kind::UnknownField(field, expected) => {
                // figment's path already ends with the unknown key.
                let mut msg = format!("unknown key `{field}`");
                if let Some(best) = closest(field, expected.iter().copied()) {
                    msg.push_str(&format!(" (did you mean `{best}`?)"));
                }
                if !expected.is_empty() {
                    msg.push_str(&format!("; expected one of {}", quoted(expected)));
                }
                msg
            }
            Kind::MissingField(field) => {
                path.push(field.to_string());
                "missing; this key is required".to_string()
            }
            Kind::UnknownVariant(value, expected) => {
                let mut msg = format!("unknown value `{value}`");
                if let Some(best) = closest(value, expected.iter().copied()) {
                    msg.push_str(&format!(" (did you mean `{best}`?)"));
                }
                msg.push_str(&format!("; expected one of {}", quoted(expected)));
                msg
            }
            Kind::InvalidType(actual, expected) => format!("expected {expected}, found {actual}"),
            Kind::InvalidValue(actual, expected) => format!("expected {expected}, found {actual}"),
            Kind::InvalidLength(n, expected) => format!("expected {expected}, found {n} items"),
            Kind::DuplicateField(field) => format!("`{field}` is given twice"),
            other => other.to_string(),
        };
        let origin = e
            .metadata
            .as_ref()
            .map(|m| origin_of(m, &path))
            .unwrap_or_else(|| fallback.to_string());
        Self {
            origin,
            key: path.join("."),
            problem,
        }
    }
}

/// Several config errors, shown one a line.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct ConfigErrors(pub Vec<ConfigError>);

impl fmt::Display for ConfigErrors {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        for (i, e) in self.0.iter().enumerate() {
            if i > 0 {
                writeln!(f)?;
            }
            write!(f, "{e}")?;
        }
        Ok(())
    }
}

impl std::error::Error for ConfigErrors {}

impl From<ConfigError> for ConfigErrors {
    fn from(e: ConfigError) -> Self {
        ConfigErrors(vec![e])
    }
}

/// Names the source of a value: the file as the user wrote its path, or the environment
/// variable that would set `path`.
pub(crate) fn origin_of(m: &Metadata, path: &[String]) -> String {
    match &m.source {
        Some(Source::File(p)) => display_path(p),
        Some(Source::Custom(s)) => s.clone(),
        _ if m.name.contains("environment") => {
            format!(
                "environment variable {ENV_PREFIX}{}",
                path.join("__").to_ascii_uppercase()
            )
        }
        _ => m.name.to_string(),
    }
}

/// A path relative to the working directory when it is below it.
pub(crate) fn display_path(p: &Path) -> String {
    std::env::current_dir()
        .ok()
        .and_then(|cwd| p.strip_prefix(&cwd).ok().map(Path::to_path_buf))
        .unwrap_or_else(|| p.to_path_buf())
        .display()
        .to_string()
}

fn quoted(words: &[&str]) -> String {
    words
        .iter()
        .map(|w| format!("`{w}`"))
        .collect::<Vec<_>>()
        .join(", ")
}

/// The candidate closest to `word`, if it is close enough to be a typo.
pub fn closest<'a>(word: &str, candidates: impl IntoIterator<Item = &'a str>) -> Option<&'a str> {
    candidates
        .into_iter()
        .map(|c| (strsim::damerau_levenshtein(word, c), c))
        .filter(|(d, c)| *d <= 2.max(c.len() / 4) && *d < c.len())
        .min_by_key(|(d, _)| *d)
        .map(|(_, c)| c)
}

/// One section of the merged deployment config (files + environment), e.g. `[planner]` or
/// `[vehicle.kinematic]`. Factories read their settings from it.
#[derive(Clone)]
pub struct ConfigSection {
    figment: Figment,
    path: String,
    fallback: String,
}

impl fmt::Debug for ConfigSection {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.debug_struct("ConfigSection")
            .field("path", &self.path)
            .finish()
    }
}

impl ConfigSection {
    pub(crate) fn new(
        figment: Figment,
        path: impl Into<String>,
        fallback: impl Into<String>,
    ) -> Self {
        Self {
            figment,
            path: path.into(),
            fallback: fallback.into(),
        }
    }

    /// A section built from TOML text, for tests and examples.
    pub fn from_toml(path: &str, toml: &str) -> Self {
        use figment::providers::{Format, Toml};
        let inner: Dict = Figment::from(Toml::string(toml))
            .extract()
            .unwrap_or_default();
        Self::new(
            Figment::from(Overlay::new("<test config>", path, inner)),
            path,
            "<test config>",
        )
    }

    /// Dotted path of the section (`planner`, `vehicle.kinematic`).
    pub fn path(&self) -> &str {
        &self.path
    }

    /// True when the files or the environment say anything about this section.
    pub fn exists(&self) -> bool {
        self.figment.contains(&self.path)
    }

    /// Deserialises the section. A missing section deserialises from an empty table, so
    /// `#[serde(default)]` structs get their defaults. Use `#[serde(deny_unknown_fields)]`:
    /// a misspelt key must be an error.
    pub fn extract<T: DeserializeOwned>(&self) -> Result<T, ConfigError> {
        self.try_extract().map_err(|mut errors| errors.0.remove(0))
    }

    /// As [`extract`](Self::extract), with every error.
    pub fn try_extract<T: DeserializeOwned>(&self) -> Result<T, ConfigErrors> {
        match self.figment.find_value(&self.path) {
            Ok(Value::Dict(..)) | Err(_) => {}
            Ok(other) => {
                return Err(self
                    .error("", format!("expected a table, found {}", describe(&other)))
                    .into());
            }
        }
        let focused = self.figment.focus(&self.path);
        focused
            .extract::<T>()
            .map_err(|e| ConfigErrors(ConfigError::from_figment(e, &self.path, &self.fallback)))
    }

    /// The section `key` below this one.
    pub fn sub(&self, key: &str) -> ConfigSection {
        Self::new(
            self.figment.clone(),
            join(&self.path, key),
            self.fallback.clone(),
        )
    }

    /// Keys directly below this section.
    pub fn keys(&self) -> Vec<String> {
        match self.figment.find_value(&self.path) {
            Ok(Value::Dict(_, d)) => d.keys().cloned().collect(),
            _ => Vec::new(),
        }
    }

    /// An error about `key` of this section (empty for the section itself), attributed to the
    /// file or variable that set it.
    pub fn error(&self, key: &str, problem: impl Into<String>) -> ConfigError {
        let full = join(&self.path, key);
        let path: Vec<String> = full.split('.').map(str::to_string).collect();
        let origin = self
            .figment
            .find_metadata(&full)
            .or_else(|| self.figment.find_metadata(&self.path))
            .map(|m| origin_of(m, &path))
            .unwrap_or_else(|| self.fallback.clone());
        ConfigError::new(origin, full, problem)
    }

    /// Checks that `value` (the value of `key`) is a finite number above zero.
    pub fn positive(&self, key: &str, value: f64) -> Result<(), ConfigError> {
        if value.is_finite() && value > 0.0 {
            Ok(())
        } else {
            Err(self.error(key, format!("must be a positive number, found {value}")))
        }
    }

    /// Checks that `value` (the value of `key`) is above zero and at most `max`: a number of
    /// seconds that becomes a timer must fit one, and a timeout longer than `max` would leave
    /// a fault unseen for too long.
    pub fn positive_up_to(&self, key: &str, value: f64, max: f64) -> Result<(), ConfigError> {
        self.positive(key, value)?;
        if value <= max {
            Ok(())
        } else {
            Err(self.error(key, format!("must be at most {max}, found {value}")))
        }
    }

    /// This section with `key` set to `value`, over whatever the files and environment say
    /// (how the command line overrides config).
    pub fn with(&self, key: &str, value: impl Serialize) -> ConfigSection {
        let figment =
            self.figment
                .clone()
                .merge(Overlay::new("command line", &join(&self.path, key), value));
        Self::new(figment, self.path.clone(), self.fallback.clone())
    }
}

/// A value set at a key path by code (the command line, tests), named for error messages.
pub(crate) struct Overlay {
    label: &'static str,
    inner: figment::providers::Serialized<Value>,
}

impl Overlay {
    pub(crate) fn new(label: &'static str, key: &str, value: impl Serialize) -> Self {
        let value = Value::serialize(value).unwrap_or_else(|_| Value::from(Dict::new()));
        Self {
            label,
            inner: figment::providers::Serialized::default(key, value),
        }
    }
}

impl figment::Provider for Overlay {
    fn metadata(&self) -> Metadata {
        Metadata::named(self.label)
    }

    fn data(&self) -> Result<figment::value::Map<figment::Profile, Dict>, figment::Error> {
        self.inner.data()
    }
}

fn join(a: &str, b: &str) -> String {
    match (a.is_empty(), b.is_empty()) {
        (true, _) => b.to_string(),
        (_, true) => a.to_string(),
        _ => format!("{a}.{b}"),
    }
}

pub(crate) fn describe(v: &Value) -> &'static str {
    match v {
        Value::String(..) => "a string",
        Value::Char(..) => "a character",
        Value::Bool(..) => "a boolean",
        Value::Num(..) => "a number",
        Value::Empty(..) => "nothing",
        Value::Dict(..) => "a table",
        Value::Array(..) => "an array",
    }
}

/// Where the deployment files came from, for errors not tied to one key.
pub(crate) fn file_label(paths: &[PathBuf]) -> String {
    paths
        .last()
        .map(|p| display_path(p))
        .unwrap_or_else(|| "<no file>".into())
}

#[cfg(test)]
mod tests {
    use super::*;
    use serde::Deserialize;

    #[derive(Debug, Deserialize, PartialEq)]
    #[serde(deny_unknown_fields)]
    struct Pid {
        kp: f64,
        #[serde(default)]
        ki: f64,
    }

    #[test]
    fn unknown_key_is_named_with_its_full_path_and_a_suggestion() {
        let s = ConfigSection::from_toml("controller.pid", "kp = 1.0\nkii = 0.1\n");
        let e = s.extract::<Pid>().unwrap_err();
        assert_eq!(e.key, "controller.pid.kii");
        assert_eq!(e.origin, "<test config>");
        assert!(e.problem.contains("did you mean `ki`"), "{e}");
    }

    #[test]
    fn wrong_type_and_missing_key_are_named() {
        let e = ConfigSection::from_toml("pid", "kp = \"fast\"")
            .extract::<Pid>()
            .unwrap_err();
        assert_eq!(e.key, "pid.kp");
        assert!(e.problem.contains("found string"), "{e}");
        let e = ConfigSection::from_toml("pid", "ki = 1.0")
            .extract::<Pid>()
            .unwrap_err();
        assert_eq!(e.key, "pid.kp");
        assert!(e.problem.contains("required"), "{e}");
    }

    #[test]
    fn missing_section_gives_defaults() {
        #[derive(Debug, Deserialize, Default, PartialEq)]
        #[serde(default, deny_unknown_fields)]
        struct Opt {
            rate_hz: f64,
        }
        let s = ConfigSection::from_toml("other", "rate_hz = 5.0").sub("absent");
        assert!(!s.exists());
        assert_eq!(s.extract::<Opt>().unwrap(), Opt::default());
    }

    #[test]
    fn overrides_win() {
        let s = ConfigSection::from_toml("pid", "kp = 1.0").with("kp", 2.5);
        assert_eq!(s.extract::<Pid>().unwrap().kp, 2.5);
    }

    #[test]
    fn a_bounded_number_names_its_key_and_its_bound() {
        let s = ConfigSection::from_toml("vehicle.mavlink", "");
        assert!(s.positive_up_to("ack_timeout_s", 1.0, 10.0).is_ok());
        let e = s.positive_up_to("ack_timeout_s", 1e20, 10.0).unwrap_err();
        assert_eq!(e.key, "vehicle.mavlink.ack_timeout_s");
        assert!(e.problem.contains("at most 10"), "{e}");
        assert!(s.positive_up_to("ack_timeout_s", f64::NAN, 10.0).is_err());
    }

    #[test]
    fn closest_suggests_only_near_misses() {
        assert_eq!(
            closest("plannr", ["planner", "controller"]),
            Some("planner")
        );
        assert_eq!(closest("banana", ["planner", "controller"]), None);
    }
}
