//! What an actor sees of the runtime: typed topics, its site, the clock, the shutdown signal.

use std::sync::Arc;
use std::time::Duration;

use tokio_util::sync::CancellationToken;

use crate::actor::Ports;
use crate::bus::{Bus, BusError, Publisher, Subscription};
use crate::clock::{Clock, Interval, mark_context_wait};
use crate::site::Site;
use crate::topic::{Message, Topic};

/// Subscribing or publishing outside the declared ports.
#[derive(Debug, Clone, thiserror::Error, PartialEq, Eq)]
#[non_exhaustive]
pub enum PortError {
    /// The topic is not among the actor's declared inputs or outputs.
    #[error("actor `{actor}` did not declare `{topic}` as an {direction}; add it to `ports()`")]
    Undeclared {
        /// Actor name.
        actor: String,
        /// Topic name.
        topic: String,
        /// `input` or `output`.
        direction: &'static str,
    },
    /// The topic exists with another type or kind.
    #[error("actor `{actor}`: {source}")]
    Bus {
        /// Actor name.
        actor: String,
        /// The mismatch.
        source: BusError,
    },
}

/// Everything a [`Context`] is made of.
pub struct ContextParts {
    /// Actor name.
    pub name: String,
    /// Host name.
    pub host: String,
    /// The bus.
    pub bus: Bus,
    /// The clock.
    pub clock: Clock,
    /// Cancelled when shutdown begins.
    pub shutdown: CancellationToken,
    /// The actor's declared ports.
    pub ports: Ports,
    /// World and limits.
    pub site: Arc<Site>,
    /// Random seed.
    pub seed: u64,
}

/// An actor's handle on the runtime. Given to every hook of [`Actor`](crate::Actor).
pub struct Context {
    name: String,
    host: String,
    bus: Bus,
    clock: Clock,
    shutdown: CancellationToken,
    ports: Ports,
    site: Arc<Site>,
    seed: u64,
}

impl Context {
    /// A context for an actor outside a deployment (unit tests of an actor, tools).
    pub fn new(parts: ContextParts) -> Self {
        Self {
            name: parts.name,
            host: parts.host,
            bus: parts.bus,
            clock: parts.clock,
            shutdown: parts.shutdown,
            ports: parts.ports,
            site: parts.site,
            seed: parts.seed,
        }
    }

    /// The actor's name in the deployment.
    pub fn name(&self) -> &str {
        &self.name
    }

    /// The host the actor runs on.
    pub fn host(&self) -> &str {
        &self.host
    }

    /// Subscribes to a declared input. `recv` on it returns `None` once shutdown begins.
    pub fn subscribe<T: Message>(&self, topic: &Topic<T>) -> Result<Subscription<T>, PortError> {
        if !self.ports.has_input(topic.name()) {
            return Err(self.undeclared(topic.name(), "input"));
        }
        self.bus
            .subscribe_with(topic, Some(self.shutdown.clone()))
            .map_err(|source| PortError::Bus {
                actor: self.name.clone(),
                source,
            })
    }

    /// A publisher for a declared output.
    pub fn publisher<T: Message>(&self, topic: &Topic<T>) -> Result<Publisher<T>, PortError> {
        if !self.ports.has_output(topic.name()) {
            return Err(self.undeclared(topic.name(), "output"));
        }
        self.bus.publisher(topic).map_err(|source| PortError::Bus {
            actor: self.name.clone(),
            source,
        })
    }

    fn undeclared(&self, topic: &str, direction: &'static str) -> PortError {
        PortError::Undeclared {
            actor: self.name.clone(),
            topic: topic.to_string(),
            direction,
        }
    }

    /// The deployment's clock.
    pub fn clock(&self) -> &Clock {
        &self.clock
    }

    /// Clock time now, s.
    pub fn now_s(&self) -> f64 {
        self.clock.now_s()
    }

    /// Waits `d` of clock time; returns `false` if shutdown began first.
    pub async fn sleep(&self, d: Duration) -> bool {
        let stop = mark_context_wait(self.shutdown.clone().cancelled_owned());
        tokio::select! {
            biased;
            _ = stop => false,
            _ = self.clock.sleep(d) => true,
        }
    }

    /// Ticks every `period` of clock time until shutdown.
    pub fn interval(&self, period: Duration) -> Ticker {
        Ticker {
            interval: self.clock.interval(period),
            shutdown: self.shutdown.clone(),
        }
    }

    /// Completes when shutdown begins.
    pub async fn shutdown_requested(&self) {
        mark_context_wait(self.shutdown.clone().cancelled_owned()).await
    }

    /// True once shutdown has begun.
    pub fn is_shutting_down(&self) -> bool {
        self.shutdown.is_cancelled()
    }

    /// World and limits.
    pub fn site(&self) -> &Arc<Site> {
        &self.site
    }

    /// A seed for this actor's random numbers: fixed by the deployment's seed and the actor's
    /// name, so runs repeat and actors do not share streams.
    pub fn seed(&self) -> u64 {
        self.seed
    }
}

/// Periodic ticks that end at shutdown.
pub struct Ticker {
    interval: Interval,
    shutdown: CancellationToken,
}

impl Ticker {
    /// Waits for the next tick; returns its due time, or `None` once shutdown begins.
    pub async fn tick(&mut self) -> Option<f64> {
        let stop = mark_context_wait(self.shutdown.clone().cancelled_owned());
        tokio::select! {
            biased;
            _ = stop => None,
            t = self.interval.tick() => Some(t),
        }
    }

    /// The period, s.
    pub fn period_s(&self) -> f64 {
        self.interval.period_s()
    }
}
