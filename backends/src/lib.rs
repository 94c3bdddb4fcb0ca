//! # aquachat-backends
//!
//! Vehicle and LLM backends for AquaChat. Each is a factory registered under a kind name;
//! actors get them from the [`Registry`](aquachat_runtime::Registry).

#[cfg(feature = "llm")]
pub mod llm;
pub mod noise;
pub mod serve;
pub mod vehicle;

use aquachat_runtime::Registry;

/// Registers every built-in backend.
pub fn register(registry: &mut Registry) {
    vehicle::register(registry);
    #[cfg(feature = "llm")]
    llm::register(registry);
}
