//! From a deployment to running actors: build every actor from its config, check the wiring
//! of the whole deployment, keep the actors of one host, make the clock and the tokio runtime.

use std::fmt;

use crate::actor::{Actor, Ports};
use crate::clock::Clock;
use crate::config::ConfigSection;
use crate::config::{ConfigError, ConfigErrors};
use crate::deployment::{ClockMode, Deployment, Flavor, RestartPolicy};
use crate::registry::{ActorFactory, ActorInit, Registry};
use crate::wiring::{self, Graph, Node, WiringError};

/// One actor, built and ready to start.
pub struct PreparedActor {
    /// Name in the deployment.
    pub name: String,
    /// Registered kind.
    pub kind: String,
    /// Host it runs on.
    pub host: String,
    /// Restart policy.
    pub policy: RestartPolicy,
    /// Declared ports.
    pub ports: Ports,
    pub(crate) actor: Box<dyn Actor>,
    pub(crate) factory: ActorFactory,
    pub(crate) config: ConfigSection,
    pub(crate) seed: u64,
}

/// A deployment whose actors are built and whose wiring is checked.
pub struct Prepared {
    /// The deployment, its site telling what the vehicle can do.
    pub deployment: Deployment,
    /// The deployment's clock: the one its actors and backends were built with, and the one
    /// they run on.
    pub clock: Clock,
    /// The registry the actors came from (the supervisor rebuilds failed actors with it).
    pub registry: Registry,
    /// The whole deployment's topic graph (every host).
    pub graph: Graph,
    /// The actors of the selected host (all of them when no host was selected).
    pub actors: Vec<PreparedActor>,
    /// Every actor of the deployment with its host, kind and ports, for `check` and bridges.
    pub all: Vec<(String, String, String, Ports)>,
}

/// Why a deployment cannot start.
#[derive(Debug, Clone)]
pub enum PrepareError {
    /// Bad config.
    Config(ConfigErrors),
    /// Bad wiring.
    Wiring(Vec<WiringError>),
}

impl fmt::Display for PrepareError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            PrepareError::Config(e) => write!(f, "{e}"),
            PrepareError::Wiring(errors) => {
                for (i, e) in errors.iter().enumerate() {
                    if i > 0 {
                        writeln!(f)?;
                    }
                    write!(f, "wiring: {e}")?;
                }
                Ok(())
            }
        }
    }
}

impl std::error::Error for PrepareError {}

impl From<ConfigErrors> for PrepareError {
    fn from(e: ConfigErrors) -> Self {
        PrepareError::Config(e)
    }
}

/// `deployment` with its site telling what the vehicle can do, as the registry's vehicle
/// profiler learns it from the vehicle's backend (see [`Registry::set_vehicle_profile`]);
/// unchanged when the registry has no profiler or the deployment no vehicle.
pub fn with_vehicle_profile(
    registry: &Registry,
    deployment: &Deployment,
    clock: &Clock,
) -> Result<Deployment, ConfigErrors> {
    match registry.vehicle_profile(deployment, clock) {
        Ok(Some(profile)) => Ok(deployment.with_vehicle(profile)),
        Ok(None) => Ok(deployment.clone()),
        Err(e) => Err(ConfigErrors(vec![e])),
    }
}

/// Builds every actor of `deployment` (so every config error shows, whatever the host),
/// checks the wiring, and keeps the actors of `host` (all when `None`). The actors see the
/// site with what the vehicle can do ([`with_vehicle_profile`]) and the clock of
/// [`Prepared::clock`].
pub fn prepare(
    registry: &Registry,
    deployment: &Deployment,
    host: Option<&str>,
) -> Result<Prepared, PrepareError> {
    let clock = deployment.make_clock();
    let deployment = &with_vehicle_profile(registry, deployment, &clock)?;
    if let Some(host) = host {
        let hosts = deployment.hosts();
        if !hosts.iter().any(|h| h == host) {
            return Err(ConfigErrors(vec![ConfigError::new(
                "--host",
                "",
                format!(
                    "no actor runs on host `{host}`; hosts: {}",
                    hosts.join(", ")
                ),
            )])
            .into());
        }
    }
    let mut errors = Vec::new();
    let mut built = Vec::new();
    for entry in &deployment.actors {
        let at = deployment.section(&format!("actors.{}.kind", entry.name));
        let factory = match registry.actor_factory(&entry.spec.kind, &at) {
            Ok(f) => f,
            Err(e) => {
                errors.push(e);
                continue;
            }
        };
        let config = deployment.actor_section(entry);
        let init = ActorInit {
            name: &entry.name,
            config: config.clone(),
            site: &deployment.site,
            registry,
            deployment,
            clock: &clock,
        };
        match factory(&init) {
            Ok(actor) => built.push((entry, actor, factory, config)),
            Err(e) => errors.push(e),
        }
    }
    // Every `[llm.<kind>]` section must name a registered backend and read cleanly, used or
    // not: a typo in a section nobody uses today must not wait for the day someone does.
    let llm = deployment.section("llm");
    for kind in llm.keys() {
        let at = llm.sub(&kind);
        if !registry.has_llm(&kind) {
            let known: Vec<&str> = registry.llm_kinds().map(|(k, _)| k).collect();
            errors.push(at.error(
                "",
                format!(
                    "unknown LLM backend kind `{kind}`; known kinds: {}",
                    if known.is_empty() {
                        "none".to_string()
                    } else {
                        known.join(", ")
                    }
                ),
            ));
            continue;
        }
        let init = crate::registry::BackendInit {
            owner: "llm",
            config: at.clone(),
            site: &deployment.site,
            seed: 0,
            clock: clock.clone(),
        };
        if let Err(e) = registry.llm(&kind, &at, &init) {
            errors.push(e);
        }
    }
    if !errors.is_empty() {
        return Err(ConfigErrors(errors).into());
    }
    let ports: Vec<Ports> = built.iter().map(|(_, a, _, _)| a.ports()).collect();
    let nodes: Vec<Node<'_>> = built
        .iter()
        .zip(&ports)
        .map(|((entry, ..), ports)| Node {
            name: &entry.name,
            host: &entry.spec.host,
            ports,
        })
        .collect();
    let graph = wiring::check(&nodes).map_err(PrepareError::Wiring)?;
    let all = built
        .iter()
        .zip(&ports)
        .map(|((e, ..), p)| {
            (
                e.name.clone(),
                e.spec.host.clone(),
                e.spec.kind.clone(),
                p.clone(),
            )
        })
        .collect();
    let actors = built
        .into_iter()
        .zip(ports)
        .filter(|((entry, ..), _)| host.is_none_or(|h| entry.spec.host == h))
        .map(|((entry, actor, factory, config), ports)| PreparedActor {
            name: entry.name.clone(),
            kind: entry.spec.kind.clone(),
            host: entry.spec.host.clone(),
            policy: entry.spec.restart,
            ports,
            actor,
            factory,
            config,
            seed: deployment.actor_seed(&entry.name),
        })
        .collect();
    Ok(Prepared {
        deployment: deployment.clone(),
        clock,
        registry: registry.clone(),
        graph,
        actors,
        all,
    })
}

impl Deployment {
    /// A fresh clock of the configured kind.
    pub fn make_clock(&self) -> Clock {
        match self.clock.mode {
            ClockMode::Sim => Clock::sim(),
            ClockMode::Wall => Clock::wall(self.clock.factor),
        }
    }

    /// The tokio runtime the deployment asks for (see [`Flavor`]).
    pub fn build_tokio(&self) -> std::io::Result<tokio::runtime::Runtime> {
        self.build_tokio_for(false)
    }

    /// As [`build_tokio`](Self::build_tokio), with a worker pool whatever the flavour says
    /// when `multi_thread` (Zenoh needs one).
    pub fn build_tokio_for(&self, multi_thread: bool) -> std::io::Result<tokio::runtime::Runtime> {
        let multi = multi_thread
            || match self.runtime.flavor {
                Flavor::Auto => self.clock.mode == ClockMode::Wall,
                Flavor::CurrentThread => false,
                Flavor::MultiThread => true,
            };
        let mut builder = if multi {
            let mut b = tokio::runtime::Builder::new_multi_thread();
            if let Some(n) = self.runtime.worker_threads {
                b.worker_threads(n.max(1));
            }
            b
        } else {
            tokio::runtime::Builder::new_current_thread()
        };
        builder.enable_all().build()
    }
}
