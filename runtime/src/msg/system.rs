use schemars::JsonSchema;
use serde::{Deserialize, Serialize};

/// `system/events`: what the runtime itself reports. Nobody needs to react to these for a
/// mission to run; consoles show them, recorders keep them, monitors may act on them.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, JsonSchema)]
pub struct SystemEvent {
    /// Clock time, s.
    pub stamp_s: f64,
    /// The event.
    pub kind: SystemEventKind,
}
crate::message!(SystemEvent, "SystemEvent");

/// `system/link`: another host of the deployment is reachable, or is not any more. Each
/// event also carries the whole picture (`down`), so the latest one alone says where the link
/// stands: a host's bridge publishes one per other host as it starts (none reachable yet).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, JsonSchema)]
pub struct LinkEvent {
    /// Clock time, s.
    pub stamp_s: f64,
    /// The other host.
    pub peer: String,
    /// True when it is reachable.
    pub up: bool,
    /// Every other host of the deployment not reachable now.
    #[serde(default)]
    pub down: Vec<String>,
}
crate::message!(LinkEvent, "LinkEvent");

/// The runtime's events.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, JsonSchema)]
#[serde(tag = "event", rename_all = "snake_case")]
#[non_exhaustive]
pub enum SystemEventKind {
    /// An actor's `start` is about to run (`attempt` 0 the first time).
    ActorStarted {
        /// Actor name.
        actor: String,
        /// Restart count.
        attempt: u32,
    },
    /// An actor's `run` returned `Ok`: it is done and will not be restarted.
    ActorFinished {
        /// Actor name.
        actor: String,
    },
    /// An actor returned an error or panicked.
    ActorFailed {
        /// Actor name.
        actor: String,
        /// The error or panic message.
        error: String,
        /// True for a panic.
        panicked: bool,
        /// Seconds until the restart, or `None` when it will not be restarted.
        restart_in_s: Option<f64>,
    },
    /// An actor failed more often than its policy allows; it stays stopped.
    ActorGaveUp {
        /// Actor name.
        actor: String,
        /// Failures seen.
        failures: u32,
    },
    /// Shutdown began (signal, end of mission, operator).
    ShutdownRequested {
        /// Why.
        reason: String,
    },
    /// Actors still running at the shutdown deadline were aborted.
    ActorsAborted {
        /// Their names.
        actors: Vec<String>,
    },
    /// Another host of the deployment came or went (its Zenoh liveliness token).
    Link {
        /// This host.
        host: String,
        /// The other host.
        peer: String,
        /// True when it came.
        up: bool,
    },
    /// A safety transition (link lost, hold, surface) on a host.
    Safety {
        /// Host name.
        host: String,
        /// What happened.
        message: String,
    },
}
