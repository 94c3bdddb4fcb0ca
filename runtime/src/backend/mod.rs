//! The backend traits plugins implement: a vehicle interface and an LLM client. The runtime
//! knows no vehicle model and no LLM vendor; backends live in `aquachat-backends` or plugins,
//! and actors get them from the [`Registry`](crate::Registry) by kind name.

pub mod link;
mod llm;
mod vehicle;

pub use link::{Latest, LinkWatch, MAX_LINK_TIMEOUT_S, check_link_config, check_reading};
pub use llm::{ChatMessage, LlmBackend, LlmError, LlmReply, LlmRequest};
pub use vehicle::{Capabilities, Telemetry, VehicleBackend, VehicleError};
