//! The backend traits plugins implement: a vehicle interface and an LLM client. The runtime
//! knows no vehicle model and no LLM vendor; backends live in `aquachat-backends` or plugins,
//! and actors get them from the [`Registry`](crate::Registry) by kind name.

use async_trait::async_trait;
use serde::{Deserialize, Serialize};

use crate::msg::{NavState, VehicleMode, VehicleStatus, Wrench};

/// What a vehicle backend can do.
#[derive(Debug, Clone, PartialEq)]
pub struct Capabilities {
    /// Backend kind (`kinematic`, `sim_bluerov2`, `mavlink`, `blueye`).
    pub kind: &'static str,
    /// True when the vehicle is simulated (it then also reports its true state).
    pub simulated: bool,
    /// Which wrench axes move the vehicle: surge, sway, heave, yaw.
    pub axes: [bool; 4],
    /// Top speed through the water, m/s.
    pub max_speed_m_s: f64,
    /// Depth rating, m.
    pub max_depth_m: Option<f64>,
    /// Modes `set_mode` accepts.
    pub modes: Vec<VehicleMode>,
}

/// Everything a backend reports at one update.
#[derive(Debug, Clone, PartialEq)]
pub struct Telemetry {
    /// Navigation estimate (from the vehicle's sensors).
    pub nav: NavState,
    /// Health and mode.
    pub status: VehicleStatus,
    /// The true state, simulated vehicles only.
    pub truth: Option<NavState>,
}

/// A vehicle backend failed.
#[derive(Debug, Clone, thiserror::Error, PartialEq)]
#[non_exhaustive]
pub enum VehicleError {
    /// The link to the vehicle is down or broken.
    #[error("vehicle link: {0}")]
    Link(String),
    /// The vehicle refused a command (not armed, mode not supported).
    #[error("vehicle refused: {0}")]
    Rejected(String),
    /// Nothing heard from the vehicle in time.
    #[error("vehicle did not answer within {0:.1} s")]
    Timeout(f64),
    /// The vehicle reports a fault.
    #[error("vehicle fault: {0}")]
    Fault(String),
}

/// A vehicle: simulated, or a link to real hardware. Driven by the vehicle actor, one call at
/// a time. Every method must return promptly: a link that hangs is a `Timeout`, not a wait.
///
/// The wrench is the common ground: a normalised body wrench, each axis in [-1, 1] of the
/// vehicle's authority. The backend maps it to its thrusters or to its autopilot's input.
#[async_trait]
pub trait VehicleBackend: Send {
    /// What this vehicle can do.
    fn capabilities(&self) -> Capabilities;

    /// Opens the link (serial port, UDP, TCP). Called by the vehicle actor's `start`; the
    /// default does nothing (simulators).
    async fn connect(&mut self) -> Result<(), VehicleError> {
        Ok(())
    }

    /// Arms or disarms the thrusters.
    async fn arm(&mut self, armed: bool) -> Result<(), VehicleError>;

    /// Changes the autopilot mode.
    async fn set_mode(&mut self, mode: VehicleMode) -> Result<(), VehicleError>;

    /// Sets the wrench, held until the next call.
    async fn command(&mut self, wrench: Wrench) -> Result<(), VehicleError>;

    /// Brings the state up to clock time `now_s` and reports it: a simulator integrates its
    /// model up to `now_s`; a hardware link returns the newest telemetry it has.
    async fn update(&mut self, now_s: f64) -> Result<Telemetry, VehicleError>;

    /// Neutral thrust, then disarm. Called when the vehicle actor stops for any reason.
    async fn safe_state(&mut self) -> Result<(), VehicleError> {
        self.command(Wrench::ZERO).await?;
        self.arm(false).await
    }
}

/// One chat message to an LLM.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct ChatMessage {
    /// `system`, `user` or `assistant`.
    pub role: String,
    /// Text.
    pub content: String,
}

/// A completion request.
#[derive(Debug, Clone, PartialEq)]
pub struct LlmRequest {
    /// The conversation so far.
    pub messages: Vec<ChatMessage>,
    /// JSON schema the reply must follow, if the server can enforce one.
    pub schema: Option<serde_json::Value>,
    /// Name of the schema (OpenAI requires one).
    pub schema_name: String,
    /// Sampling temperature.
    pub temperature: Option<f64>,
    /// Reply length limit.
    pub max_tokens: Option<u32>,
}

/// A completion.
#[derive(Debug, Clone, PartialEq)]
pub struct LlmReply {
    /// The reply text (JSON when a schema was given, if the server complied).
    pub content: String,
    /// Model that answered.
    pub model: String,
    /// Tokens in the prompt, if reported.
    pub prompt_tokens: Option<u32>,
    /// Tokens in the reply, if reported.
    pub completion_tokens: Option<u32>,
}

/// An LLM request failed.
#[derive(Debug, Clone, thiserror::Error, PartialEq)]
#[non_exhaustive]
pub enum LlmError {
    /// No connection to the server.
    #[error("cannot reach the LLM server at {url}: {reason}")]
    Unreachable {
        /// Server address.
        url: String,
        /// Why.
        reason: String,
    },
    /// No reply in time.
    #[error("the LLM server did not answer within {0:.1} s")]
    Timeout(f64),
    /// The server answered with an error status.
    #[error("the LLM server answered HTTP {status}: {body}")]
    Http {
        /// Status code.
        status: u16,
        /// Start of the body.
        body: String,
    },
    /// The API key variable is not set.
    #[error("the API key variable `{0}` is not set")]
    MissingKey(String),
    /// The reply could not be understood.
    #[error("the LLM reply could not be read: {0}")]
    BadReply(String),
    /// The model declined to answer (a provider's safety refusal).
    #[error("the model refused: {0}")]
    Refused(String),
}

/// An LLM client (OpenAI-compatible, Ollama, scripted ...).
#[async_trait]
pub trait LlmBackend: Send + Sync {
    /// Backend kind and model, for provenance and logs.
    fn describe(&self) -> (String, String);

    /// One completion.
    async fn complete(&self, request: &LlmRequest) -> Result<LlmReply, LlmError>;
}
