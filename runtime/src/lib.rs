//! # aquachat-runtime
//!
//! The ground floor of AquaChat: typed actors that talk over typed topics, a supervisor that
//! restarts them, a registry of actor and backend kinds, deployments read from config files,
//! wall and lockstep-simulation clocks, and the message vocabulary every actor shares.
//!
//! Writing an actor plugin takes three things (see `plugins/battery-monitor` for a whole one):
//!
//! 1. a type implementing [`Actor`]: declare its [`Ports`], subscribe and publish through the
//!    [`Context`] it is given;
//! 2. a config struct (`#[derive(Deserialize)] #[serde(deny_unknown_fields)]`) that the factory
//!    reads from the actor's own config section with [`ConfigSection::extract`];
//! 3. a `register(&mut Registry)` function that adds the factory under a kind name.
//!
//! A user's binary then calls the plugin's `register` next to the built-in ones, and any
//! deployment file can name the kind.

pub mod actor;
pub mod backend;
pub mod bus;
pub mod clock;
pub mod config;
pub mod context;
pub mod deployment;
pub mod launch;
pub mod msg;
pub mod plan;
pub mod registry;
pub mod site;
pub mod stop;
pub mod supervisor;
pub mod topic;
pub mod topics;
pub mod wiring;

pub use actor::{Actor, ActorError, Port, Ports};
pub use bus::{Bus, BusError, Publisher, Subscription};
pub use clock::Clock;
pub use config::{ConfigError, ConfigSection};
pub use context::{Context, ContextParts, PortError, Ticker};
pub use deployment::Deployment;
pub use launch::{Prepared, prepare, with_vehicle_profile};
pub use registry::{ActorInit, BackendInit, Registry};
pub use site::Site;
pub use supervisor::Supervisor;
pub use topic::{Message, Topic, TopicKind, TopicSpec};

/// Re-exported for plugins, so they use the same version as the runtime.
pub use async_trait::async_trait;
/// For `#[derive(JsonSchema)]` on a plugin's own messages.
pub use schemars;
