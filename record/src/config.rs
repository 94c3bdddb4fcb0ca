//! `[record]`: record every run of a deployment.
//!
//! ```toml
//! [record]
//! path = "recordings/{deployment}-{time}.mcap"   # {time}: UTC, 20261224T061500Z
//! flush_s = 1.0                                  # the most a killed run loses, s
//! exclude = ["vehicle/command"]                  # topics left out
//! ```
//!
//! A relative path is taken from the working directory, as `run --record` is.

use std::path::PathBuf;
use std::time::SystemTime;

use aquachat_runtime::{ConfigError, Deployment};
use serde::Deserialize;

/// The deployment's top-level key.
pub const SECTION: &str = "record";

/// `[record]`.
#[derive(Debug, Clone, PartialEq, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RecordConfig {
    /// The file; `{deployment}` and `{time}` are filled in for each run.
    pub path: String,
    /// Close and flush a chunk this often, s of real time.
    #[serde(default = "default_flush_s")]
    pub flush_s: f64,
    /// Topics not to record.
    #[serde(default)]
    pub exclude: Vec<String>,
}

fn default_flush_s() -> f64 {
    1.0
}

impl RecordConfig {
    /// `[record]` of `deployment`, if it has one, checked.
    pub fn from_deployment(deployment: &Deployment) -> Result<Option<Self>, ConfigError> {
        let section = deployment.section(SECTION);
        if !section.exists() {
            return Ok(None);
        }
        let cfg: RecordConfig = section.extract()?;
        if cfg.path.trim().is_empty() {
            return Err(section.error("path", "must name a file, e.g. \"recordings/{time}.mcap\""));
        }
        section.positive_up_to("flush_s", cfg.flush_s, 60.0)?;
        Ok(Some(cfg))
    }

    /// The file for a run of `deployment` starting at `now`.
    pub fn path_for(&self, deployment: &str, now: SystemTime) -> PathBuf {
        let time: String = humantime::format_rfc3339_seconds(now)
            .to_string()
            .chars()
            .filter(|c| !matches!(c, '-' | ':'))
            .collect();
        PathBuf::from(
            self.path
                .replace("{deployment}", deployment)
                .replace("{time}", &time),
        )
    }
}

#[cfg(test)]
pub(crate) mod tests {
    use super::*;
    use std::time::{Duration, UNIX_EPOCH};

    /// The smallest deployment: one actor, the paper's site without its pen.
    pub(crate) const BASE: &str = r#"
[deployment]
name = "pen-test"
[clock]
mode = "sim"
[world]
base = { x = -10.0, y = -7.0 }
[limits]
max_depth_m = 20.0
min_standoff_m = 0.5
[actors]
monitor = { kind = "monitor" }
"#;

    fn load(extra: &str) -> Result<Option<RecordConfig>, ConfigError> {
        let d = Deployment::from_toml_str(&format!("{BASE}{extra}")).expect("a valid deployment");
        RecordConfig::from_deployment(&d)
    }

    #[test]
    fn a_deployment_without_the_section_records_nothing() {
        assert_eq!(load(""), Ok(None));
    }

    #[test]
    fn names_are_filled_in_per_run() {
        let cfg = load("[record]\npath = \"rec/{deployment}-{time}.mcap\"\n")
            .expect("valid")
            .expect("present");
        assert_eq!(cfg.flush_s, 1.0);
        let at = UNIX_EPOCH + Duration::from_secs(1_798_092_900);
        assert_eq!(
            cfg.path_for("pen-test", at),
            PathBuf::from("rec/pen-test-20261224T061500Z.mcap")
        );
    }

    #[test]
    fn bad_values_name_their_key() {
        let e = load("[record]\npath = \"a.mcap\"\nflush_s = 0.0\n").expect_err("zero");
        assert_eq!(e.key, "record.flush_s");
        let e = load("[record]\npath = \"\"\n").expect_err("empty");
        assert_eq!(e.key, "record.path");
        let e = load("[record]\npath = \"a.mcap\"\nflush = 1.0\n").expect_err("misspelt");
        assert!(e.problem.contains("flush_s"), "{e}");
    }
}
