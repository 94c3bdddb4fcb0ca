//! `report.md`: the report as text a farmer can read in any editor or mail.

use std::fmt::Write as _;

use super::{InspectionReport, capitalised, coverage, duration, place, safety_words, size};

/// The Markdown text of `r`.
pub fn render(r: &InspectionReport) -> String {
    let mut t = String::new();
    // Writing to a String cannot fail; the results are ignored for that reason only.
    let _ = writeln!(t, "# Net inspection\n");
    if let Some(c) = &r.command {
        let _ = writeln!(t, "Asked: \"{c}\"\n");
    }
    let _ = writeln!(
        t,
        "Mission {} in {}{}.\n",
        r.status,
        duration(r.mission_time_s),
        r.reason
            .as_deref()
            .map(|w| format!(": {w}"))
            .unwrap_or_default()
    );
    let _ = writeln!(t, "## The nets\n");
    for p in &r.pens {
        let seen = p
            .seen
            .map(|s| format!(", {:.0}% of the net seen", s * 100.0))
            .unwrap_or_default();
        let counts = match (p.holes, p.fouling) {
            (0, 0) => String::new(),
            (h, 0) => format!(": {h} hole{}", if h == 1 { "" } else { "s" }),
            (0, f) => format!(": {f} fouled patch{}", if f == 1 { "" } else { "es" }),
            (h, f) => format!(
                ": {h} hole{}, {f} fouled patch{}",
                if h == 1 { "" } else { "s" },
                if f == 1 { "" } else { "es" }
            ),
        };
        let _ = writeln!(t, "- **{}**: {}{counts}{seen}", p.pen, p.condition.words());
    }
    if let Some(f) = r.coverage.requested {
        let _ = writeln!(
            t,
            "\n{:.0}% of the net you asked to inspect was seen.",
            f * 100.0
        );
    }
    for (pen, grid) in &r.grids {
        let _ = writeln!(
            t,
            "\n{}, the net unrolled (bearing from north across, depth down; # seen, . not):\n\n```\n{}```",
            pen.id(),
            coverage::net_text(grid)
        );
    }
    let _ = writeln!(t, "\n## Defects\n");
    if r.findings.is_empty() {
        let _ = writeln!(t, "None found.");
    } else {
        let _ = writeln!(
            t,
            "| # | what | pen | where | size | sure | found at | picture |"
        );
        let _ = writeln!(t, "|---|---|---|---|---|---|---|---|");
        for (i, f) in r.findings.iter().enumerate() {
            let _ = writeln!(
                t,
                "| {} | {} | {} | {} | {} | {:.0}% | {} | {} |",
                i + 1,
                f.kind,
                f.pen,
                place(f),
                f.size_m.map(size).unwrap_or_else(|| "?".into()),
                f.confidence * 100.0,
                duration(f.found_at_s),
                f.picture
                    .as_deref()
                    .map(|p| format!("![{}]({p})", f.kind))
                    .unwrap_or_default()
            );
        }
    }
    let _ = writeln!(t, "\n## What the vehicle did\n");
    for s in &r.steps {
        let when = match (s.started_s, s.finished_s) {
            (Some(a), Some(b)) => format!(" ({} to {})", duration(a), duration(b)),
            (Some(a), None) => format!(" (from {})", duration(a)),
            _ => String::new(),
        };
        let note = s
            .note
            .as_deref()
            .map(|n| format!(": {n}"))
            .unwrap_or_default();
        let _ = writeln!(t, "{}. {} {}{when}{note}", s.number, s.action, s.state);
    }
    if !r.replans.is_empty() {
        let _ = writeln!(t, "\nThe plan changed on the way:\n");
        for p in &r.replans {
            let _ = writeln!(
                t,
                "- at {} (plan {}): {}",
                duration(p.at_s),
                p.plan_id,
                p.reason
            );
        }
    }
    if !r.picture_files.is_empty() {
        let _ = writeln!(t, "\n## Pictures taken\n");
        for file in &r.picture_files {
            let _ = writeln!(t, "- ![picture]({file})");
        }
    }
    let _ = writeln!(t, "\n## Safety\n");
    let _ = writeln!(
        t,
        "{}; {}. Pictures taken: {}.",
        capitalised(&safety_words(r)),
        if r.limit_crossed {
            "A LIMIT OF THE SITE WAS CROSSED"
        } else {
            "no limit of the site crossed"
        },
        r.pictures
    );
    t
}
