//! The actor trait: a long-running task that talks to the rest of the deployment only through
//! typed topics.

use async_trait::async_trait;

use crate::context::{Context, PortError};
use crate::topic::{Message, Topic, TopicSpec};

/// An actor: a planner, a controller, a vehicle interface, a plugin of yours.
///
/// Lifecycle, for each (re)start the supervisor makes:
///
/// 1. the factory registered for the actor's kind builds it from its config section (no I/O
///    there: a config error must surface in `aquachat check`, before anything runs);
/// 2. [`ports`](Actor::ports) is read once, and the whole deployment's wiring is checked;
/// 3. [`start`](Actor::start) runs: subscribe, open devices, connect;
/// 4. [`run`](Actor::run) runs until the actor is done, fails, or shutdown is requested;
/// 5. [`stop`](Actor::stop) runs after `run` ends *however it ended* (`Ok`, `Err`, panic),
///    so it is where a vehicle is put in a safe state.
///
/// An `Err` or a panic from `start` or `run` is a failure: the supervisor reports it on
/// `system/events` and, if the actor's restart policy allows, builds a fresh instance from the
/// factory after a backoff and starts again. Returning `Ok` from `run` means "done": the actor
/// is not restarted.
///
/// Actors never touch each other's state, and never use `tokio::time` or the system clock:
/// time comes from [`Context::now_s`], [`Context::sleep`] and [`Context::interval`], so the
/// same actor runs under the wall clock and the lockstep simulation clock.
///
/// For a simulation to repeat bit for bit, an actor must also decide the same way every time:
/// write `tokio::select! { biased; ... }` (plain `select!` picks a random branch when two
/// are ready at the same instant), and draw random numbers from [`Context::seed`].
#[async_trait]
pub trait Actor: Send + 'static {
    /// The topics this actor reads and writes. [`Context`] refuses to subscribe or publish to
    /// anything not declared here, so the declared graph is the real one.
    fn ports(&self) -> Ports;

    /// Runs once before [`run`](Actor::run). Subscribe and connect here. The default does
    /// nothing.
    async fn start(&mut self, _ctx: &Context) -> Result<(), ActorError> {
        Ok(())
    }

    /// The actor's work. Loops usually end by themselves at shutdown, because
    /// [`Subscription::recv`](crate::Subscription::recv) and [`Ticker::tick`](crate::Ticker::tick)
    /// return `None` then.
    async fn run(&mut self, ctx: &Context) -> Result<(), ActorError>;

    /// Runs after [`run`](Actor::run) ends, whether it returned, failed or panicked. Leave
    /// hardware safe here (neutral thrust, disarm). Keep it short: at shutdown it runs
    /// against a deadline. The default does nothing.
    async fn stop(&mut self, _ctx: &Context) -> Result<(), ActorError> {
        Ok(())
    }
}

/// Why an actor failed.
#[derive(Debug, thiserror::Error)]
#[non_exhaustive]
pub enum ActorError {
    /// Subscribing or publishing to an undeclared or mistyped topic.
    #[error(transparent)]
    Port(#[from] PortError),
    /// A backend (vehicle link, LLM server) failed.
    #[error("{context}: {source}")]
    Backend {
        /// What was being done.
        context: String,
        /// The backend's error.
        #[source]
        source: Box<dyn std::error::Error + Send + Sync>,
    },
    /// Anything else, in words.
    #[error("{0}")]
    Other(String),
}

impl ActorError {
    /// A failure described in words.
    pub fn msg(message: impl Into<String>) -> Self {
        ActorError::Other(message.into())
    }

    /// A backend failure with what was being done.
    pub fn backend(
        context: impl Into<String>,
        source: impl Into<Box<dyn std::error::Error + Send + Sync>>,
    ) -> Self {
        ActorError::Backend {
            context: context.into(),
            source: source.into(),
        }
    }
}

/// One declared input or output.
#[derive(Debug, Clone)]
pub struct Port {
    /// The topic.
    pub spec: TopicSpec,
    /// For inputs: the deployment is invalid without a producer. Outputs are never required.
    pub required: bool,
}

/// The topics an actor reads (inputs) and writes (outputs).
#[derive(Debug, Clone, Default)]
pub struct Ports {
    inputs: Vec<Port>,
    outputs: Vec<Port>,
}

impl Ports {
    /// No ports.
    pub fn new() -> Self {
        Self::default()
    }

    /// An input the actor cannot work without: the wiring check fails if nobody produces it.
    pub fn input<T: Message>(mut self, topic: &Topic<T>) -> Self {
        self.inputs.push(Port {
            spec: topic.spec(),
            required: true,
        });
        self
    }

    /// An input the actor uses when someone produces it.
    pub fn optional_input<T: Message>(mut self, topic: &Topic<T>) -> Self {
        self.inputs.push(Port {
            spec: topic.spec(),
            required: false,
        });
        self
    }

    /// An output.
    pub fn output<T: Message>(mut self, topic: &Topic<T>) -> Self {
        self.outputs.push(Port {
            spec: topic.spec(),
            required: false,
        });
        self
    }

    /// An output whose type is known only at run time (a replay of a recording publishes
    /// what the file holds): published as JSON through [`Context::json_output`].
    ///
    /// [`Context::json_output`]: crate::Context::json_output
    pub fn output_spec(mut self, spec: TopicSpec) -> Self {
        self.outputs.push(Port {
            spec,
            required: false,
        });
        self
    }

    /// Declared inputs.
    pub fn inputs(&self) -> &[Port] {
        &self.inputs
    }

    /// Declared outputs.
    pub fn outputs(&self) -> &[Port] {
        &self.outputs
    }

    pub(crate) fn has_input(&self, name: &str) -> bool {
        self.inputs.iter().any(|p| p.spec.name == name)
    }

    pub(crate) fn has_output(&self, name: &str) -> bool {
        self.outputs.iter().any(|p| p.spec.name == name)
    }
}
