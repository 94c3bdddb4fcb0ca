//! `aquachat replay <file.mcap> [--speed X] [--report DIR] [--json]`.

use std::path::{Path, PathBuf};

use aquachat_runtime::Registry;
use serde_json::json;

use super::{EXIT_CONFIG, report_error};
use crate::replay::{ReplayError, ReplayOptions, replay};

/// What `replay` was asked for.
pub struct Options {
    pub speed: Option<f64>,
    pub report: Option<PathBuf>,
    pub json: bool,
}

pub fn run(registry: &Registry, file: &Path, options: Options) -> u8 {
    if let Some(s) = options.speed
        && !(s.is_finite() && s > 0.0)
    {
        eprintln!("error: --speed must be a positive number, found {s}");
        return EXIT_CONFIG;
    }
    let opts = ReplayOptions {
        speed: options.speed,
        report_dir: options.report.clone(),
    };
    let outcome = match replay(registry, file, &opts) {
        Ok(o) => o,
        Err(ReplayError::Run(e)) => return report_error(&e),
        Err(e) => {
            eprintln!("error: {e}");
            return EXIT_CONFIG;
        }
    };
    let messages: usize = outcome.recorded.values().sum();
    if options.json {
        println!(
            "{}",
            json!({
                "file": file,
                "messages": messages,
                "topics": outcome.recorded,
                "truncated": outcome.truncated,
                "wall_time_s": outcome.wall_time_s,
                "summary": outcome.summary,
            })
        );
        return 0;
    }
    println!(
        "replayed {}: {messages} messages on {} topics in the file, in {:.2} s",
        file.display(),
        outcome.recorded.len(),
        outcome.wall_time_s
    );
    if let Some(why) = &outcome.truncated {
        println!("  the file ends early (its run was stopped outright): {why}");
    }
    if let Some(s) = &outcome.summary {
        let status = serde_json::to_value(s.status)
            .ok()
            .and_then(|v| v.as_str().map(str::to_string))
            .unwrap_or_default();
        println!(
            "  mission {status}: {} actions in {:.1} s of mission time; pictures: {}, defects found: {}",
            s.actions.len(),
            s.sim_time_s,
            s.captures,
            s.detections.len()
        );
    }
    if let Some(dir) = &options.report {
        println!("  {}", super::report_line(dir));
        if outcome.clock == "wall" {
            // The monitor times the mission by the replay's clock, the messages carry the
            // recording's: the two do not meet for a wall-clock recording.
            println!(
                "  note: this was recorded on the wall clock; the summary's mission times are not reliable"
            );
        }
    }
    0
}
