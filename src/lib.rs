//! # aquachat
//!
//! The `aquachat` binary's library: the built-in registry, the command line, and mission runs
//! that tests and custom binaries reuse.

pub mod cli;
pub mod eval;
pub mod mission;
pub mod replay;
pub mod serve;

use aquachat_runtime::Registry;

/// A registry with every built-in actor and backend kind.
pub fn builtin_registry() -> Registry {
    let mut registry = Registry::new();
    aquachat_actors::register(&mut registry);
    aquachat_backends::register(&mut registry);
    aquachat_record::register(&mut registry);
    registry
}
