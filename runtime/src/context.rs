//! What an actor sees of the runtime: typed topics, its site, the clock, the shutdown signal.

use std::any::Any;
use std::collections::HashMap;
use std::sync::{Arc, Mutex};
use std::time::Duration;

use crate::actor::Ports;
use crate::bus::{Bus, BusError, ErasedTopic, Publisher, Subscription};
use crate::clock::{Clock, Interval};
use crate::site::Site;
use crate::stop::{Stop, Waiter};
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
    /// Given when shutdown begins.
    pub stop: Arc<Stop>,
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
    stop: Arc<Stop>,
    waiter: Waiter,
    ports: Ports,
    site: Arc<Site>,
    seed: u64,
    early: Mutex<HashMap<String, Box<dyn Any + Send>>>,
}

impl Context {
    /// A context for one actor. Every declared input is subscribed here, at once: whenever
    /// the actor calls [`subscribe`](Self::subscribe) (in `start` or later in `run`), it gets
    /// every message published since its context was made, so the order in which actors
    /// start cannot lose a message.
    pub fn new(parts: ContextParts) -> Self {
        let mut early: HashMap<String, Box<dyn Any + Send>> = HashMap::new();
        for port in parts.ports.inputs() {
            // A type clash surfaces, with a good message, when the actor subscribes.
            if let Ok(entry) = parts.bus.entry(&port.spec) {
                early.insert(
                    port.spec.name.clone(),
                    entry.subscribe_any(Some(parts.stop.waiter())),
                );
            }
        }
        Self {
            name: parts.name,
            host: parts.host,
            bus: parts.bus,
            clock: parts.clock,
            waiter: parts.stop.waiter(),
            stop: parts.stop,
            ports: parts.ports,
            site: parts.site,
            seed: parts.seed,
            early: Mutex::new(early),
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

    /// Subscribes to a declared input. `recv` on it returns `None` once shutdown begins. The
    /// first subscription to each input holds everything published since the actor's context
    /// was made; later ones start from now.
    pub fn subscribe<T: Message>(&self, topic: &Topic<T>) -> Result<Subscription<T>, PortError> {
        if !self.ports.has_input(topic.name()) {
            return Err(self.undeclared(topic.name(), "input"));
        }
        let early = self
            .early
            .lock()
            .unwrap_or_else(|p| p.into_inner())
            .remove(topic.name());
        if let Some(sub) = early.and_then(|b| b.downcast::<Subscription<T>>().ok()) {
            return Ok(*sub);
        }
        self.bus
            .subscribe_with(topic, Some(self.stop.waiter()))
            .map_err(|source| PortError::Bus {
                actor: self.name.clone(),
                source,
            })
    }

    /// A subscription to a declared input that only wants the newest message now and then
    /// (read with [`Subscription::try_latest`]): a pose an actor looks at on its own events.
    /// What it skips is skipped on purpose, without a warning.
    pub fn sample<T: Message>(&self, topic: &Topic<T>) -> Result<Subscription<T>, PortError> {
        self.subscribe(topic).map(Subscription::sampling)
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

    /// A declared output, typed only at run time: [`ErasedTopic::publish_json`] puts a JSON
    /// message on it (decoded into the topic's type first, so a bad one is refused).
    pub fn json_output(&self, name: &str) -> Result<Arc<dyn ErasedTopic>, PortError> {
        let Some(port) = self.ports.outputs().iter().find(|p| p.spec.name == name) else {
            return Err(self.undeclared(name, "output"));
        };
        self.bus.entry(&port.spec).map_err(|source| PortError::Bus {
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
        self.waiter.or_stop(self.clock.sleep(d)).await.is_some()
    }

    /// Ticks every `period` of clock time until shutdown.
    pub fn interval(&self, period: Duration) -> Ticker {
        Ticker {
            interval: self.clock.interval(period),
            stop: self.stop.waiter(),
        }
    }

    /// Completes when shutdown begins.
    pub async fn shutdown_requested(&self) {
        self.waiter.stopped().await
    }

    /// True once shutdown has begun.
    pub fn is_shutting_down(&self) -> bool {
        self.stop.is_set()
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
    stop: Waiter,
}

impl Ticker {
    /// Waits for the next tick; returns its due time, or `None` once shutdown begins.
    pub async fn tick(&mut self) -> Option<f64> {
        let Self { interval, stop } = self;
        std::future::poll_fn(|cx| stop.poll_unless_stopped(cx, |cx| interval.poll_tick(cx))).await
    }

    /// The period, s.
    pub fn period_s(&self) -> f64 {
        self.interval.period_s()
    }
}
