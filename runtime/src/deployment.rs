//! The deployment file: which actors run where, the world, the limits, the clock.
//!
//! A deployment is one or more TOML files (a file may `extends = "base.toml"`) merged with
//! `AQUACHAT_` environment variables, `__` nesting keys: `AQUACHAT_PLANNER__BACKEND=openai`
//! sets `[planner] backend`. Every key is checked: a misspelt key is an error that names the
//! file (or variable), the key path and what was expected.
//!
//! ```toml
//! [deployment]
//! name = "sim"
//!
//! [clock]
//! mode = "sim"        # or "wall"
//! seed = 7
//!
//! [world]
//! base = { x = -10.0, y = -7.0 }
//! [[world.pens]]
//! shape = "cylinder"
//! id = "cage-1"
//! center = { x = 0.0, y = 0.0 }
//! diameter_m = 5.0
//! depth_m = 5.0
//!
//! [limits]
//! max_depth_m = 20.0
//! min_standoff_m = 0.5
//!
//! [actors]
//! planner = { kind = "planner" }        # its own settings live in [planner]
//! vehicle = { kind = "vehicle", host = "vehicle" }
//!
//! [planner]
//! backend = "offline"
//! ```

use std::collections::BTreeMap;
use std::path::{Path, PathBuf};
use std::sync::Arc;

use figment::providers::{Env, Format, Toml};
use figment::value::{Dict, Value};
use figment::{Figment, Metadata, Profile, Provider};
use serde::{Deserialize, Serialize};

use crate::config::{
    ConfigError, ConfigErrors, ConfigSection, ENV_PREFIX, closest, describe, display_path,
    file_label, origin_of,
};
use crate::site::{Limits, Site, World};

/// Top-level keys with a fixed meaning; every other top-level key must be an actor's section.
const FIXED_KEYS: &[&str] = &[
    "extends",
    "deployment",
    "clock",
    "runtime",
    "world",
    "limits",
    "actors",
    "hosts",
    "llm",
    "record",
];

/// `[deployment]`.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct DeploymentInfo {
    /// Name, used in Zenoh keys: `aquachat/<name>/<vehicle>/<topic>`.
    pub name: String,
    /// Vehicle id, the second segment of Zenoh keys.
    #[serde(default = "default_vehicle")]
    pub vehicle: String,
    /// Free text.
    #[serde(default)]
    pub description: String,
}

fn default_vehicle() -> String {
    "rov1".into()
}

/// `[clock]`.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ClockConfig {
    /// `wall` (hardware, or a scaled real-time simulation) or `sim` (lockstep).
    pub mode: ClockMode,
    /// Seed of every random number in the deployment.
    #[serde(default)]
    pub seed: u64,
    /// `wall` only: run this many times faster than real time.
    #[serde(default = "one")]
    pub factor: f64,
}

fn one() -> f64 {
    1.0
}

/// Clock kinds.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum ClockMode {
    /// Real time (optionally scaled).
    Wall,
    /// Lockstep virtual time, as fast as the CPU allows.
    Sim,
}

/// `[runtime]`.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RuntimeConfig {
    /// Tokio runtime flavour.
    #[serde(default)]
    pub flavor: Flavor,
    /// Worker threads of a multi-thread runtime (default: one per core).
    #[serde(default)]
    pub worker_threads: Option<usize>,
    /// At shutdown, actors still running after this many seconds of real time are aborted.
    #[serde(default = "default_deadline")]
    pub shutdown_deadline_s: f64,
}

impl Default for RuntimeConfig {
    fn default() -> Self {
        Self {
            flavor: Flavor::Auto,
            worker_threads: None,
            shutdown_deadline_s: default_deadline(),
        }
    }
}

fn default_deadline() -> f64 {
    3.0
}

/// Tokio runtime flavour.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Flavor {
    /// `current_thread` under the sim clock (actors take turns anyway, and a same-thread
    /// hand-over is the cheapest), `multi_thread` under the wall clock.
    #[default]
    Auto,
    /// One thread.
    CurrentThread,
    /// A worker pool.
    MultiThread,
}

/// How the supervisor treats an actor that fails.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(tag = "policy", rename_all = "snake_case", deny_unknown_fields)]
pub enum RestartPolicy {
    /// A failure stops the actor for good.
    Never,
    /// Restart after a failure, waiting `backoff_s`, doubling each time up to
    /// `max_backoff_s`, at most `max_restarts` times.
    OnFailure {
        /// Restarts allowed before giving up.
        #[serde(default = "default_max_restarts")]
        max_restarts: u32,
        /// First wait, s of clock time.
        #[serde(default = "default_backoff")]
        backoff_s: f64,
        /// Longest wait, s.
        #[serde(default = "default_max_backoff")]
        max_backoff_s: f64,
    },
}

impl Default for RestartPolicy {
    fn default() -> Self {
        RestartPolicy::OnFailure {
            max_restarts: default_max_restarts(),
            backoff_s: default_backoff(),
            max_backoff_s: default_max_backoff(),
        }
    }
}

fn default_max_restarts() -> u32 {
    3
}
fn default_backoff() -> f64 {
    0.5
}
fn default_max_backoff() -> f64 {
    10.0
}

/// One entry of `[actors]`.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ActorSpec {
    /// Registered kind (`planner`, `controller`, a plugin's kind ...).
    pub kind: String,
    /// Host the actor runs on; every actor runs on `local` when no hosts are declared.
    #[serde(default = "default_host")]
    pub host: String,
    /// What to do when it fails.
    #[serde(default)]
    pub restart: RestartPolicy,
    /// Name of its config section (default: the actor's name).
    #[serde(default)]
    pub config: Option<String>,
}

/// The host every actor runs on unless told otherwise.
pub const DEFAULT_HOST: &str = "local";

fn default_host() -> String {
    DEFAULT_HOST.into()
}

/// An actor of the deployment.
#[derive(Debug, Clone, PartialEq)]
pub struct ActorEntry {
    /// Name (the key in `[actors]`).
    pub name: String,
    /// Its spec.
    pub spec: ActorSpec,
}

impl ActorEntry {
    /// The top-level key of its config section.
    pub fn section_key(&self) -> &str {
        self.spec.config.as_deref().unwrap_or(&self.name)
    }
}

/// A loaded, checked deployment.
#[derive(Clone)]
pub struct Deployment {
    /// `[deployment]`.
    pub info: DeploymentInfo,
    /// `[clock]`.
    pub clock: ClockConfig,
    /// `[runtime]`.
    pub runtime: RuntimeConfig,
    /// `[world]` and `[limits]`.
    pub site: Arc<Site>,
    /// `[actors]`, by name.
    pub actors: Vec<ActorEntry>,
    files: Vec<PathBuf>,
    figment: Figment,
}

impl std::fmt::Debug for Deployment {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("Deployment")
            .field("info", &self.info)
            .field("files", &self.files)
            .field("actors", &self.actors)
            .finish()
    }
}

/// A TOML file as a figment provider, named by the path the user gave.
struct TomlFile {
    path: PathBuf,
    text: String,
}

impl Provider for TomlFile {
    fn metadata(&self) -> Metadata {
        Metadata::from("TOML file", figment::Source::File(self.path.clone()))
    }

    fn data(&self) -> Result<figment::value::Map<Profile, Dict>, figment::Error> {
        Toml::string(&self.text).data()
    }
}

impl Deployment {
    /// Loads `path` (and the files it extends), with `AQUACHAT_` environment variables over
    /// them.
    pub fn load(path: impl AsRef<Path>) -> Result<Self, ConfigErrors> {
        Self::load_with(path, true)
    }

    /// As [`load`](Self::load); `env = false` ignores the environment (tests).
    pub fn load_with(path: impl AsRef<Path>, env: bool) -> Result<Self, ConfigErrors> {
        let mut files = Vec::new();
        let mut figment = Figment::new();
        read_chain(path.as_ref(), &mut files, &mut figment, 0)?;
        if env {
            figment = figment.merge(Env::prefixed(ENV_PREFIX).split("__"));
        }
        Self::from_figment(figment, files)
    }

    /// Builds a deployment from TOML text (tests, examples).
    pub fn from_toml_str(text: &str) -> Result<Self, ConfigErrors> {
        let figment = Figment::new().merge(TomlFile {
            path: PathBuf::from("<inline>"),
            text: text.to_string(),
        });
        Self::from_figment(figment, vec![PathBuf::from("<inline>")])
    }

    fn from_figment(figment: Figment, files: Vec<PathBuf>) -> Result<Self, ConfigErrors> {
        let label = file_label(&files);
        let root: Dict = figment
            .extract()
            .map_err(|e| ConfigErrors(ConfigError::from_figment(e, "", &label)))?;
        let section = |key: &str| ConfigSection::new(figment.clone(), key, label.clone());
        let mut errors = Vec::new();
        let mut grab = |key: &str, required: bool| -> Option<ConfigSection> {
            let s = section(key);
            if required && !s.exists() {
                errors.push(ConfigError::new(
                    label.clone(),
                    key,
                    format!("missing; every deployment needs a [{key}] section"),
                ));
                return None;
            }
            Some(s)
        };
        let info_s = grab("deployment", true);
        let clock_s = grab("clock", true);
        let world_s = grab("world", true);
        let limits_s = grab("limits", true);
        let runtime_s = grab("runtime", false);
        let actors_s = grab("actors", true);

        let info = collect(
            info_s.map(|s| s.try_extract::<DeploymentInfo>()),
            &mut errors,
        );
        let clock = collect(clock_s.map(|s| s.try_extract::<ClockConfig>()), &mut errors);
        let world = collect(world_s.map(|s| s.try_extract::<World>()), &mut errors);
        let limits = collect(limits_s.map(|s| s.try_extract::<Limits>()), &mut errors);
        let runtime = collect(
            runtime_s.map(|s| s.try_extract::<RuntimeConfig>()),
            &mut errors,
        );
        let actors = collect(
            actors_s.map(|s| s.try_extract::<BTreeMap<String, ActorSpec>>()),
            &mut errors,
        );

        if let Some(clock) = &clock {
            if clock.mode == ClockMode::Sim && clock.factor != 1.0 {
                errors.push(section("clock").error(
                    "factor",
                    "`factor` applies to the wall clock only; the sim clock runs as fast as it can",
                ));
            }
            if !(clock.factor > 0.0 && clock.factor.is_finite()) {
                errors.push(section("clock").error("factor", "must be a positive number"));
            }
        }

        let actors: Vec<ActorEntry> = actors
            .unwrap_or_default()
            .into_iter()
            .map(|(name, spec)| ActorEntry { name, spec })
            .collect();
        let sections: Vec<&str> = actors.iter().map(ActorEntry::section_key).collect();
        for (key, value) in &root {
            if FIXED_KEYS.contains(&key.as_str()) || sections.contains(&key.as_str()) {
                continue;
            }
            let origin = figment
                .find_metadata(key)
                .map(|m| origin_of(m, std::slice::from_ref(key)))
                .unwrap_or_else(|| label.clone());
            let candidates = FIXED_KEYS.iter().copied().chain(sections.iter().copied());
            let hint = match closest(key, candidates) {
                Some(best) => format!(" (did you mean `{best}`?)"),
                None => String::new(),
            };
            errors.push(ConfigError::new(
                origin,
                key.clone(),
                format!(
                    "unknown section{hint}: a top-level key is one of {} or the config section of an actor listed in [actors]; found {}",
                    FIXED_KEYS[1..].join(", "),
                    describe(value)
                ),
            ));
        }
        if actors.is_empty() && errors.is_empty() {
            errors.push(ConfigError::new(
                label.clone(),
                "actors",
                "no actors: nothing would run",
            ));
        }
        if !errors.is_empty() {
            return Err(ConfigErrors(errors));
        }
        let (Some(info), Some(clock), Some(world), Some(limits), Some(runtime)) =
            (info, clock, world, limits, runtime)
        else {
            unreachable!("every missing section was reported as an error")
        };
        Ok(Self {
            info,
            clock,
            runtime,
            site: Arc::new(Site {
                world,
                limits,
                vehicle: Default::default(),
            }),
            actors,
            files,
            figment,
        })
    }

    /// The same deployment, its site telling what the vehicle can do.
    pub fn with_vehicle(&self, vehicle: crate::site::VehicleProfile) -> Deployment {
        let mut site = (*self.site).clone();
        site.vehicle = vehicle;
        Deployment {
            site: Arc::new(site),
            ..self.clone()
        }
    }

    /// The files read, in merge order.
    pub fn files(&self) -> &[PathBuf] {
        &self.files
    }

    /// The config section at `key` (dotted path).
    pub fn section(&self, key: &str) -> ConfigSection {
        ConfigSection::new(self.figment.clone(), key, file_label(&self.files))
    }

    /// The config section of an actor.
    pub fn actor_section(&self, actor: &ActorEntry) -> ConfigSection {
        self.section(actor.section_key())
    }

    /// The actor with this name.
    pub fn actor(&self, name: &str) -> Option<&ActorEntry> {
        self.actors.iter().find(|a| a.name == name)
    }

    /// Actors of a kind.
    pub fn actors_of_kind<'a>(&'a self, kind: &'a str) -> impl Iterator<Item = &'a ActorEntry> {
        self.actors.iter().filter(move |a| a.spec.kind == kind)
    }

    /// Hosts named by the actors, sorted.
    pub fn hosts(&self) -> Vec<String> {
        let mut hosts: Vec<String> = self.actors.iter().map(|a| a.spec.host.clone()).collect();
        hosts.sort();
        hosts.dedup();
        hosts
    }

    /// The same deployment with `key` (dotted path) set to `value`, over files and
    /// environment. How the command line overrides config (`--command` sets
    /// `console.command`).
    pub fn with_override(&self, key: &str, value: impl Serialize) -> Result<Self, ConfigErrors> {
        let figment =
            self.figment
                .clone()
                .merge(crate::config::Overlay::new("command line", key, value));
        Self::from_figment(figment, self.files.clone())
    }

    /// A seed for one actor, from the deployment seed and its name (FNV-1a), so runs repeat
    /// and actors draw different streams.
    pub fn actor_seed(&self, name: &str) -> u64 {
        let mut h: u64 = 0xcbf2_9ce4_8422_2325 ^ self.clock.seed;
        for b in name.bytes() {
            h ^= u64::from(b);
            h = h.wrapping_mul(0x0100_0000_01b3);
        }
        h
    }
}

fn collect<T>(r: Option<Result<T, ConfigErrors>>, errors: &mut Vec<ConfigError>) -> Option<T> {
    match r? {
        Ok(v) => Some(v),
        Err(e) => {
            errors.extend(e.0);
            None
        }
    }
}

fn read_chain(
    path: &Path,
    files: &mut Vec<PathBuf>,
    figment: &mut Figment,
    depth: usize,
) -> Result<(), ConfigErrors> {
    let shown = display_path(path);
    if depth > 8 {
        return Err(ConfigError::new(
            shown,
            "extends",
            "files extend each other more than 8 levels deep (a cycle?)",
        )
        .into());
    }
    let text = std::fs::read_to_string(path).map_err(|e| {
        let problem = match e.kind() {
            std::io::ErrorKind::NotFound => "no such file".to_string(),
            _ => format!("cannot read: {e}"),
        };
        ConfigError::new(shown.clone(), "", problem)
    })?;
    let parsed: Dict = Figment::from(Toml::string(&text))
        .extract()
        .map_err(|e| ConfigError::new(shown.clone(), "", format!("not valid TOML: {}", e.kind)))?;
    if let Some(base) = parsed.get("extends") {
        let Value::String(_, base) = base else {
            return Err(ConfigError::new(
                shown,
                "extends",
                format!("expected a file name, found {}", describe(base)),
            )
            .into());
        };
        let base_path = path.parent().unwrap_or(Path::new(".")).join(base);
        read_chain(&base_path, files, figment, depth + 1)?;
    }
    files.push(path.to_path_buf());
    *figment = std::mem::take(figment).merge(TomlFile {
        path: path.to_path_buf(),
        text,
    });
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    const BASE: &str = r#"
[deployment]
name = "t"
[clock]
mode = "sim"
seed = 3
[world]
base = { x = -10.0, y = -7.0 }
[[world.pens]]
shape = "cylinder"
id = "cage-1"
center = { x = 0.0, y = 0.0 }
diameter_m = 5.0
depth_m = 5.0
[limits]
max_depth_m = 20.0
min_standoff_m = 0.5
[actors]
planner = { kind = "planner" }
[planner]
backend = "offline"
"#;

    #[test]
    fn a_good_file_loads() {
        let d = Deployment::from_toml_str(BASE).unwrap();
        assert_eq!(d.info.vehicle, "rov1");
        assert_eq!(d.actors[0].spec.host, DEFAULT_HOST);
        assert_eq!(d.actors[0].spec.restart, RestartPolicy::default());
        assert_eq!(d.site.world.pens[0].id(), "cage-1");
    }

    #[test]
    fn unknown_section_is_an_error_with_a_suggestion() {
        let e = Deployment::from_toml_str(&format!("{BASE}\n[plannerr]\nx = 1\n")).unwrap_err();
        assert_eq!(e.0.len(), 1, "{e}");
        assert_eq!(e.0[0].key, "plannerr");
        assert!(e.0[0].problem.contains("did you mean `planner`"), "{e}");
    }

    #[test]
    fn unknown_key_in_a_fixed_section_names_file_and_path() {
        let text = BASE.replace("min_standoff_m = 0.5", "min_standof_m = 0.5");
        let e = Deployment::from_toml_str(&text).unwrap_err();
        let keys: Vec<_> = e.0.iter().map(|e| e.key.as_str()).collect();
        assert!(keys.contains(&"limits.min_standof_m"), "{e}");
        assert!(e.0.iter().all(|e| e.origin == "<inline>"), "{e}");
    }

    #[test]
    fn wrong_type_in_a_pen_is_named() {
        let text = BASE.replace("diameter_m = 5.0", "diameter_m = \"five\"");
        let e = Deployment::from_toml_str(&text).unwrap_err();
        assert!(e.0[0].key.starts_with("world.pens"), "{e}");
        assert!(e.0[0].problem.contains("found string"), "{e}");
    }

    #[test]
    fn restart_policy_reads_from_an_inline_table() {
        let text = BASE.replace(
            "planner = { kind = \"planner\" }",
            "planner = { kind = \"planner\", restart = { policy = \"on_failure\", max_restarts = 9 } }",
        );
        let d = Deployment::from_toml_str(&text).unwrap();
        assert!(matches!(
            d.actors[0].spec.restart,
            RestartPolicy::OnFailure {
                max_restarts: 9,
                ..
            }
        ));
        let bad = BASE.replace(
            "planner = { kind = \"planner\" }",
            "planner = { kind = \"planner\", restart = { policy = \"always\" } }",
        );
        let e = Deployment::from_toml_str(&bad).unwrap_err();
        assert!(e.0[0].key.starts_with("actors.planner.restart"), "{e}");
    }

    #[test]
    fn overrides_apply() {
        let d = Deployment::from_toml_str(BASE).unwrap();
        let d = d.with_override("planner.backend", "openai").unwrap();
        #[derive(Deserialize)]
        struct P {
            backend: String,
        }
        let p: P = d.section("planner").extract().unwrap();
        assert_eq!(p.backend, "openai");
    }

    #[test]
    fn actor_seeds_differ_and_repeat() {
        let d = Deployment::from_toml_str(BASE).unwrap();
        assert_eq!(d.actor_seed("a"), d.actor_seed("a"));
        assert_ne!(d.actor_seed("a"), d.actor_seed("b"));
    }
}
