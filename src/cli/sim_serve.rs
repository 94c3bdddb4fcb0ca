//! `aquachat sim-serve <deployment> --as ardusub|blueye`: the deployment's simulated vehicle
//! over a real vehicle's protocol, until SIGINT or SIGTERM.
//!
//! The vehicle simulated is the deployment's own when `[vehicle] backend` names a simulator;
//! otherwise (a deployment written for the real vehicle, `backend = "mavlink"`) it is the
//! simulated BlueROV2 of `[vehicle.sim_bluerov2]`, in the same world: one file serves as the
//! simulator and flies it. It runs on the wall clock, at the deployment's `factor` when its
//! clock is `wall` (run both sides with the same `AQUACHAT_CLOCK__FACTOR`).

use std::io::Write;
use std::path::Path;

use aquachat_runtime::deployment::ClockMode;
use aquachat_runtime::{Clock, Deployment, Registry};

use super::{EXIT_CONFIG, report_error};

/// Which vehicle the simulator plays.
#[derive(Debug, Clone, Copy, PartialEq, Eq, clap::ValueEnum)]
pub enum Face {
    /// ArduSub on a BlueROV2, over MAVLink 2.
    Ardusub,
    /// A Blueye drone, over its protocol v3 (HTTP, ZeroMQ, protobuf).
    Blueye,
}

/// What was asked.
pub struct Options {
    pub face: Face,
    pub listen: String,
    pub address: String,
    pub rate_hz: f64,
}

pub fn run(registry: &Registry, path: &Path, opts: Options) -> u8 {
    if !(10.0..=1000.0).contains(&opts.rate_hz) {
        eprintln!(
            "error: --rate {} must be between 10 and 1000 steps a second",
            opts.rate_hz
        );
        return EXIT_CONFIG;
    }
    let deployment = match Deployment::load(path) {
        Ok(d) => d,
        Err(e) => return report_error(&e),
    };
    let factor = match deployment.clock.mode {
        ClockMode::Wall => deployment.clock.factor,
        ClockMode::Sim => 1.0,
    };
    let clock = Clock::wall(factor);
    let (sim, kind) = match crate::serve::simulated_vehicle(&deployment, registry, &clock) {
        Ok(s) => s,
        Err(e) => {
            eprintln!("error: {e}");
            return EXIT_CONFIG;
        }
    };
    let runtime = match tokio::runtime::Builder::new_multi_thread()
        .enable_all()
        .build()
    {
        Ok(rt) => rt,
        Err(e) => return report_error(&e),
    };
    let result = runtime.block_on(async move {
        match opts.face {
            Face::Ardusub => serve_ardusub(sim, clock, opts.listen, opts.rate_hz, kind).await,
            Face::Blueye => serve_blueye(sim, clock, &opts.address, opts.rate_hz, kind).await,
        }
    });
    match result {
        Ok(()) => 0,
        Err(e) => {
            eprintln!("error: {e}");
            EXIT_CONFIG
        }
    }
}

async fn serve_ardusub(
    sim: Box<dyn aquachat_runtime::backend::VehicleBackend>,
    clock: Clock,
    listen: String,
    rate_hz: f64,
    kind: &str,
) -> Result<(), String> {
    use aquachat_backends::serve::ardusub::{Listen, serve};
    let listen = Listen::parse(&listen)?;
    let ready = |at: std::net::SocketAddr| {
        let scheme = match listen {
            Listen::Tcp(_) => "tcp",
            Listen::Udp(_) => "udp",
        };
        // The first line a test or a script waits for.
        println!(
            "sim-serve: the simulated vehicle ({kind}) as ArduSub (system 1) on {scheme}:{at}"
        );
        let _ = std::io::stdout().flush();
    };
    serve(
        sim,
        clock,
        listen,
        rate_hz,
        ready,
        aquachat_runtime::supervisor::shutdown_signal(),
    )
    .await
    .map_err(|e| e.to_string())
}

async fn serve_blueye(
    sim: Box<dyn aquachat_runtime::backend::VehicleBackend>,
    clock: Clock,
    address: &str,
    rate_hz: f64,
    kind: &str,
) -> Result<(), String> {
    let ip: std::net::IpAddr = address.parse().map_err(|_| {
        format!("--address `{address}` is not an IP address (the drone's ports are fixed)")
    })?;
    let ready = || {
        println!(
            "sim-serve: the simulated vehicle ({kind}) as a Blueye drone on {ip} (HTTP 80, ZeroMQ 5555, 5556, 5557)"
        );
        let _ = std::io::stdout().flush();
    };
    aquachat_backends::serve::blueye::serve(
        sim,
        clock,
        ip,
        rate_hz,
        ready,
        aquachat_runtime::supervisor::shutdown_signal(),
    )
    .await
    .map_err(|e| e.to_string())
}
