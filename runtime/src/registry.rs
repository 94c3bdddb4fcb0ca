//! The registry: actor kinds and backend kinds, each a factory that reads its own config
//! section. The binary registers the built-in kinds; a plugin adds its own with a
//! `register(&mut Registry)` function, and deployment files name them.

use std::collections::BTreeMap;
use std::sync::Arc;

use crate::actor::Actor;
use crate::backend::{LlmBackend, VehicleBackend};
use crate::clock::Clock;
use crate::config::{ConfigError, ConfigSection, closest};
use crate::deployment::Deployment;
use crate::site::{Site, VehicleProfile};

/// What an actor factory is given.
pub struct ActorInit<'a> {
    /// The actor's name in the deployment.
    pub name: &'a str,
    /// Its config section (`[<name>]`).
    pub config: ConfigSection,
    /// World and limits.
    pub site: &'a Arc<Site>,
    /// For factories that need a backend: `registry.vehicle(...)`, `registry.llm(...)`.
    pub registry: &'a Registry,
    /// The whole deployment, for factories that read shared sections (e.g. `[llm]`).
    pub deployment: &'a Deployment,
    /// The deployment's clock, for backends the actor builds.
    pub clock: &'a Clock,
}

/// What a backend factory is given.
pub struct BackendInit<'a> {
    /// Name of the actor that owns the backend.
    pub owner: &'a str,
    /// The backend's config section (e.g. `[vehicle.kinematic]`, `[llm.openai]`).
    pub config: ConfigSection,
    /// World and limits.
    pub site: &'a Arc<Site>,
    /// Seed for the backend's random numbers.
    pub seed: u64,
    /// The deployment's clock: a hardware link's heartbeats and timeouts run on it.
    pub clock: Clock,
}

/// Builds an actor from its config.
pub type ActorFactory =
    Arc<dyn Fn(&ActorInit<'_>) -> Result<Box<dyn Actor>, ConfigError> + Send + Sync>;
/// Builds a vehicle backend from its config.
pub type VehicleFactory =
    Arc<dyn Fn(&BackendInit<'_>) -> Result<Box<dyn VehicleBackend>, ConfigError> + Send + Sync>;
/// Builds an LLM backend from its config.
pub type LlmFactory =
    Arc<dyn Fn(&BackendInit<'_>) -> Result<Arc<dyn LlmBackend>, ConfigError> + Send + Sync>;
/// Learns, from a deployment, what its vehicle can do (see [`Registry::set_vehicle_profile`]).
pub type VehicleProfiler = Arc<
    dyn Fn(&Deployment, &Registry, &Clock) -> Result<Option<VehicleProfile>, ConfigError>
        + Send
        + Sync,
>;

struct Entry<F> {
    about: &'static str,
    factory: F,
}

impl<F: Clone> Clone for Entry<F> {
    fn clone(&self) -> Self {
        Self {
            about: self.about,
            factory: self.factory.clone(),
        }
    }
}

/// Actor, vehicle and LLM kinds by name. Cheap to clone.
#[derive(Clone, Default)]
pub struct Registry {
    actors: BTreeMap<String, Entry<ActorFactory>>,
    vehicles: BTreeMap<String, Entry<VehicleFactory>>,
    llms: BTreeMap<String, Entry<LlmFactory>>,
    profiler: Option<VehicleProfiler>,
}

impl Registry {
    /// An empty registry.
    pub fn new() -> Self {
        Self::default()
    }

    /// Registers an actor kind. A kind registered again replaces the earlier one (so a user's
    /// binary may swap a built-in actor for its own).
    pub fn add_actor<F>(&mut self, kind: &str, about: &'static str, factory: F) -> &mut Self
    where
        F: Fn(&ActorInit<'_>) -> Result<Box<dyn Actor>, ConfigError> + Send + Sync + 'static,
    {
        if self.actors.contains_key(kind) {
            tracing::info!(
                kind,
                "actor kind registered again; the new factory replaces the old"
            );
        }
        self.actors.insert(
            kind.to_string(),
            Entry {
                about,
                factory: Arc::new(factory),
            },
        );
        self
    }

    /// Registers a vehicle backend kind.
    pub fn add_vehicle<F>(&mut self, kind: &str, about: &'static str, factory: F) -> &mut Self
    where
        F: Fn(&BackendInit<'_>) -> Result<Box<dyn VehicleBackend>, ConfigError>
            + Send
            + Sync
            + 'static,
    {
        self.vehicles.insert(
            kind.to_string(),
            Entry {
                about,
                factory: Arc::new(factory),
            },
        );
        self
    }

    /// Registers an LLM backend kind.
    pub fn add_llm<F>(&mut self, kind: &str, about: &'static str, factory: F) -> &mut Self
    where
        F: Fn(&BackendInit<'_>) -> Result<Arc<dyn LlmBackend>, ConfigError> + Send + Sync + 'static,
    {
        self.llms.insert(
            kind.to_string(),
            Entry {
                about,
                factory: Arc::new(factory),
            },
        );
        self
    }

    /// Says how to learn what a deployment's vehicle can do: the actor kind that drives the
    /// vehicle registers this (the built-in `vehicle` does), and
    /// [`prepare`](crate::prepare) gives every actor a [`Site`] whose
    /// [`vehicle`](Site::vehicle) says it, so plans are checked against the vehicle's own
    /// capabilities (a position estimate, a depth rating).
    pub fn set_vehicle_profile<F>(&mut self, profiler: F) -> &mut Self
    where
        F: Fn(&Deployment, &Registry, &Clock) -> Result<Option<VehicleProfile>, ConfigError>
            + Send
            + Sync
            + 'static,
    {
        self.profiler = Some(Arc::new(profiler));
        self
    }

    /// What the deployment's vehicle can do, as the registered profiler tells it; `None`
    /// when no profiler is registered or the deployment has no vehicle.
    pub fn vehicle_profile(
        &self,
        deployment: &Deployment,
        clock: &Clock,
    ) -> Result<Option<VehicleProfile>, ConfigError> {
        match &self.profiler {
            Some(f) => f(deployment, self, clock),
            None => Ok(None),
        }
    }

    /// Actor kinds with their one-line descriptions.
    pub fn actor_kinds(&self) -> impl Iterator<Item = (&str, &'static str)> {
        self.actors.iter().map(|(k, e)| (k.as_str(), e.about))
    }

    /// Vehicle backend kinds with their descriptions.
    pub fn vehicle_kinds(&self) -> impl Iterator<Item = (&str, &'static str)> {
        self.vehicles.iter().map(|(k, e)| (k.as_str(), e.about))
    }

    /// LLM backend kinds with their descriptions.
    pub fn llm_kinds(&self) -> impl Iterator<Item = (&str, &'static str)> {
        self.llms.iter().map(|(k, e)| (k.as_str(), e.about))
    }

    /// The factory of an actor kind; the error names `at` (the `kind` key) and the known kinds.
    pub fn actor_factory(
        &self,
        kind: &str,
        at: &ConfigSection,
    ) -> Result<ActorFactory, ConfigError> {
        lookup(&self.actors, kind, "actor", at).map(|e| e.factory.clone())
    }

    /// Builds a vehicle backend of `kind`; `at` is the config key that chose it.
    pub fn vehicle(
        &self,
        kind: &str,
        at: &ConfigSection,
        init: &BackendInit<'_>,
    ) -> Result<Box<dyn VehicleBackend>, ConfigError> {
        (lookup(&self.vehicles, kind, "vehicle backend", at)?.factory)(init)
    }

    /// Builds an LLM backend of `kind`; `at` is the config key that chose it.
    pub fn llm(
        &self,
        kind: &str,
        at: &ConfigSection,
        init: &BackendInit<'_>,
    ) -> Result<Arc<dyn LlmBackend>, ConfigError> {
        (lookup(&self.llms, kind, "LLM backend", at)?.factory)(init)
    }

    /// True when an LLM backend of this kind is registered.
    pub fn has_llm(&self, kind: &str) -> bool {
        self.llms.contains_key(kind)
    }
}

fn lookup<'a, F>(
    map: &'a BTreeMap<String, Entry<F>>,
    kind: &str,
    what: &str,
    at: &ConfigSection,
) -> Result<&'a Entry<F>, ConfigError> {
    map.get(kind).ok_or_else(|| {
        let known: Vec<&str> = map.keys().map(String::as_str).collect();
        let hint = closest(kind, known.iter().copied())
            .map(|b| format!(" (did you mean `{b}`?)"))
            .unwrap_or_default();
        let listed = if known.is_empty() {
            "none is registered".to_string()
        } else {
            format!("known kinds: {}", known.join(", "))
        };
        at.error("", format!("unknown {what} kind `{kind}`{hint}; {listed}"))
    })
}
