//! The `aquachat` command. All of it lives in the library, so a user's own binary with extra
//! plugins is the same few lines (see `examples/custom_binary.rs`).

fn main() -> std::process::ExitCode {
    aquachat::cli::main(aquachat::builtin_registry())
}
