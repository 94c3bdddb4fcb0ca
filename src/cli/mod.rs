//! The command line: `check`, `plan`, `run`, `chat`, `eval`, `sim-serve`, `replay`, `detect`. Exit codes: 0 success, 1 mission failed or
//! aborted, 2 usage or configuration error, 3 command rejected by the planner.

mod chat;
mod check;
mod detect;
mod eval;
mod plan;
mod replay;
mod run;
mod sim_serve;

use std::path::PathBuf;
use std::process::ExitCode;

use aquachat_runtime::Registry;
use clap::{Parser, Subcommand};

/// Exit code: the mission failed or was aborted.
pub const EXIT_FAILED: u8 = 1;
/// Exit code: usage or configuration error.
pub const EXIT_CONFIG: u8 = 2;
/// Exit code: the planner rejected the command.
pub const EXIT_REJECTED: u8 = 3;

/// Talk to an underwater vehicle: plan, check and fly net-pen inspections.
#[derive(Parser, Debug)]
#[command(name = "aquachat", version, about)]
struct Cli {
    #[command(subcommand)]
    command: Command,
}

#[derive(Subcommand, Debug)]
enum Command {
    /// Validate a deployment's config and wiring.
    Check {
        /// Deployment file.
        deployment: PathBuf,
        /// Print the topic graph: each topic's type, producers and consumers, with the host
        /// boundaries (the topics that cross hosts over Zenoh).
        #[arg(long)]
        graph: bool,
        /// This machine is that host: its certificate and user files must be here.
        #[arg(long, value_name = "HOST")]
        host: Option<String>,
    },
    /// Print the plan for a command.
    Plan {
        /// Deployment file.
        deployment: PathBuf,
        /// The command, in plain language.
        command: String,
        /// Print JSON: {"actions": [...]} or {"rejected": "<reason>"}.
        #[arg(long)]
        json: bool,
        /// Show which words of the command produced which slot of the plan.
        #[arg(long)]
        explain: bool,
        /// Also write the PDDL domain, problem and plan into this directory.
        #[arg(long, value_name = "DIR")]
        pddl: Option<PathBuf>,
    },
    /// Run a deployment (a mission when --command is given).
    Run {
        /// Deployment file.
        deployment: PathBuf,
        /// The operator's command.
        #[arg(long)]
        command: Option<String>,
        /// Print one JSON summary on stdout at the end.
        #[arg(long)]
        json: bool,
        /// Give up after this many seconds of real time.
        #[arg(long, value_name = "SECONDS")]
        timeout: Option<f64>,
        /// Write the mission's figures (SVG) into this directory.
        #[arg(long, value_name = "DIR")]
        report: Option<PathBuf>,
        /// Record every topic into this MCAP file (for Foxglove, `mcap`, `replay`), over the
        /// deployment's `[record]` path if it has one.
        #[arg(long, value_name = "FILE")]
        record: Option<PathBuf>,
        /// Fly this plan (JSON, as `plan --json` prints it) instead of planning a command.
        #[arg(long, value_name = "FILE", conflicts_with = "command")]
        plan: Option<PathBuf>,
        /// Go on with the mission the vehicle stopped (its link failsafe, say) from its first
        /// action not done, instead of a new command.
        #[arg(long, conflicts_with_all = ["command", "plan"])]
        resume: bool,
        /// Run only this host's actors; the topics shared with other hosts cross over Zenoh.
        /// A host without the console runs until SIGINT or SIGTERM.
        #[arg(long, value_name = "HOST")]
        host: Option<String>,
    },
    /// Publish a recording (`run --record`) back onto the bus: the mission summed up again,
    /// its figures drawn again with --report.
    Replay {
        /// The recording (MCAP).
        file: PathBuf,
        /// Replay at this many times real time (default: as fast as it goes).
        #[arg(long)]
        speed: Option<f64>,
        /// Sum the mission up again and write its figures (SVG) into this directory.
        #[arg(long, value_name = "DIR")]
        report: Option<PathBuf>,
        /// Print one JSON object at the end.
        #[arg(long)]
        json: bool,
    },
    /// Run the pixel detectors (holes, fouling, vegetation) on image files (PNG, JPEG).
    Detect {
        /// The images.
        #[arg(required = true)]
        images: Vec<PathBuf>,
        /// One JSON object per image: {"image", "detections": [{"kind", "box": [x, y, w, h],
        /// "confidence"}]}.
        #[arg(long)]
        json: bool,
    },
    /// The operator console: plan, confirm, watch, abort.
    Chat {
        /// Deployment file.
        deployment: PathBuf,
        /// A simulated vehicle flies at this many times real time.
        #[arg(long, default_value_t = 10.0)]
        speed: f64,
        /// Keep the deployment's own clock (a simulation then runs as fast as it can).
        #[arg(long)]
        lockstep: bool,
        /// Be this host of a split deployment (topside): its actors run here, the vehicle's
        /// over Zenoh.
        #[arg(long, value_name = "HOST")]
        host: Option<String>,
    },
    /// Score the planner on a suite of commands (PSR, EXESR, planning time).
    Eval {
        /// Deployment file.
        deployment: PathBuf,
        /// Suite of commands with expected plans (JSON lines).
        #[arg(long)]
        suite: PathBuf,
        /// Plan each command this many times.
        #[arg(long, default_value_t = 1)]
        repeat: u32,
        /// Print one JSON object at the end.
        #[arg(long)]
        json: bool,
        /// Do not fly the accepted plans (PSR only).
        #[arg(long)]
        no_flight: bool,
    },
    /// Serve the deployment's simulated vehicle over a real vehicle's protocol, for
    /// QGroundControl, pymavlink, Blueye's SDK or our own backends in another process.
    SimServe {
        /// Deployment file (its world; its simulated vehicle, or `[vehicle.sim_bluerov2]`).
        deployment: PathBuf,
        /// The vehicle to play.
        #[arg(long = "as", value_enum)]
        face: sim_serve::Face,
        /// ArduSub: where to listen, `tcp:ADDR:PORT` or `udp:ADDR:PORT`.
        #[arg(long, default_value = "tcp:127.0.0.1:5760")]
        listen: String,
        /// Blueye: the address to serve the drone's ports on (port 80 among them: give it a
        /// loopback address of its own, such as 127.0.0.2).
        #[arg(long, default_value = "127.0.0.2")]
        address: String,
        /// Simulation steps a second (of the deployment's clock).
        #[arg(long, default_value_t = 100.0)]
        rate: f64,
    },
}

/// Parses the command line and runs it with `registry`. What a custom binary calls.
pub fn main(registry: Registry) -> ExitCode {
    init_logging();
    let cli = Cli::parse();
    let code = match cli.command {
        Command::Check {
            deployment,
            graph,
            host,
        } => check::run(&registry, &deployment, graph, host.as_deref()),
        Command::Plan {
            deployment,
            command,
            json,
            explain,
            pddl,
        } => plan::run(
            &registry,
            &deployment,
            &command,
            json,
            explain,
            pddl.as_deref(),
        ),
        Command::Run {
            deployment,
            command,
            json,
            timeout,
            report,
            record,
            plan,
            resume,
            host,
        } => run::run(
            &registry,
            &deployment,
            run::Options {
                command,
                json,
                timeout,
                report,
                record,
                plan,
                resume,
                host,
            },
        ),
        Command::Replay {
            file,
            speed,
            report,
            json,
        } => replay::run(
            &registry,
            &file,
            replay::Options {
                speed,
                report,
                json,
            },
        ),
        Command::Detect { images, json } => detect::run(&images, json),
        Command::Chat {
            deployment,
            speed,
            lockstep,
            host,
        } => chat::run(
            &registry,
            &deployment,
            chat::Options {
                speed,
                lockstep,
                host,
            },
        ),
        Command::Eval {
            deployment,
            suite,
            repeat,
            json,
            no_flight,
        } => eval::run(
            &registry,
            &deployment,
            &suite,
            crate::eval::EvalOptions {
                repeat,
                execute: !no_flight,
            },
            json,
        ),
        Command::SimServe {
            deployment,
            face,
            listen,
            address,
            rate,
        } => sim_serve::run(
            &registry,
            &deployment,
            sim_serve::Options {
                face,
                listen,
                address,
                rate_hz: rate,
            },
        ),
    };
    ExitCode::from(code)
}

fn init_logging() {
    use tracing_subscriber::EnvFilter;
    let filter = EnvFilter::try_from_default_env().unwrap_or_else(|_| EnvFilter::new("warn"));
    let _ = tracing_subscriber::fmt()
        .with_env_filter(filter)
        .with_writer(std::io::stderr)
        .with_target(false)
        .try_init();
}

/// Prints a config or preparation error the way users should see it: one line each.
/// The deployment at `path` with its site telling what the vehicle can do (see
/// [`aquachat_runtime::with_vehicle_profile`]), and its clock: what a planner outside a
/// running deployment needs.
fn load_for_planning(
    registry: &Registry,
    path: &std::path::Path,
) -> Result<(aquachat_runtime::Deployment, aquachat_runtime::Clock), u8> {
    let deployment = aquachat_runtime::Deployment::load(path).map_err(|e| report_error(&e))?;
    let clock = deployment.make_clock();
    let deployment = aquachat_runtime::with_vehicle_profile(registry, &deployment, &clock)
        .map_err(|e| report_error(&e))?;
    Ok((deployment, clock))
}

/// Where the monitor wrote the inspection report, or that it did not (its log says why).
fn report_line(dir: &std::path::Path) -> String {
    let html = dir.join("report.html");
    if html.exists() {
        format!(
            "report: {} (and report.md, report.json, the figures)",
            html.display()
        )
    } else {
        format!(
            "report: none written in {} (the log says why)",
            dir.display()
        )
    }
}

fn report_error(e: &dyn std::fmt::Display) -> u8 {
    for line in e.to_string().lines() {
        eprintln!("error: {line}");
    }
    EXIT_CONFIG
}
