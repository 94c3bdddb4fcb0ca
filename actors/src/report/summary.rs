//! `summary.txt`: what each figure shows and the numbers a reader looks for first.

use std::fmt::Write as _;

use super::metrics::{on_path_position_error, on_path_yaw_error};
use super::trace::MissionTrace;

/// The summary text: the mission, its error statistics, then one line per figure file
/// (`file: what it shows`).
pub(super) fn summary(trace: &MissionTrace, figures: &[(&str, &str)]) -> String {
    let mut text = String::new();
    let title = if trace.title.is_empty() {
        "(untitled)"
    } else {
        trace.title.as_str()
    };
    let on_path = trace.samples.iter().filter(|s| s.on_path).count();
    // Writing to a String cannot fail; the results are ignored for that reason only.
    let _ = writeln!(text, "mission: {title}");
    let _ = writeln!(
        text,
        "samples: {} ({on_path} on the inspection path)",
        trace.samples.len()
    );
    let _ = match on_path_position_error(trace) {
        Some(s) => writeln!(
            text,
            "on-path 3-D position error |e|: RMS {:.3} m, max {:.3} m (on-path samples: {})",
            s.rms, s.max, s.samples
        ),
        None => writeln!(text, "on-path 3-D position error |e|: no on-path samples"),
    };
    if let Some(s) = on_path_yaw_error(trace) {
        let _ = writeln!(
            text,
            "on-path yaw error: RMS {:.2} deg, max {:.2} deg",
            s.rms, s.max
        );
    }
    for (file, shows) in figures {
        let _ = writeln!(text, "{file}: {shows}");
    }
    text
}
