//! Plans in a pilot's words: what `aquachat plan` prints, and what a question back to the
//! operator quotes ("Did you mean: hold for 30 s?").

use super::{Action, Band, Face, Part, Region, Target};

/// A region in words: "the whole net", "the bottom band of the east face, right part".
pub fn region_words(region: &Region) -> String {
    let mut words = match (region.band, region.face) {
        (Band::All, Face::All) => "the whole net".to_string(),
        (Band::All, face) => format!("the {face} face"),
        (band, Face::All) => format!("the {band} band all around"),
        (band, face) => format!("the {band} band of the {face} face"),
    };
    if region.part != Part::All {
        words.push_str(&format!(", {} part", region.part));
    }
    if let Some(cage) = &region.cage {
        words.push_str(&format!(" of {cage}"));
    }
    words
}

/// One action in full: every value the vehicle will fly.
pub fn describe(action: &Action) -> String {
    match action {
        Action::Inspect {
            region,
            pattern,
            standoff_m,
            detail,
            capture_every_m,
        } => {
            let mut s = format!(
                "inspect {} ({pattern} path, {standoff_m:.2} m from the net, {detail} detail",
                region_words(region)
            );
            if let Some(every) = capture_every_m {
                s.push_str(&format!(", a picture every {every:.2} m"));
            }
            s.push(')');
            s
        }
        other => brief(other),
    }
}

/// One action in a few words, for a question: an inspection without its path and spacing.
pub fn brief(action: &Action) -> String {
    match action {
        Action::MoveTo { target } => match target {
            Target::Base => "move to base".into(),
            Target::Cage { id } => format!("move to {id}"),
            Target::Region { region } => format!("move to {}", region_words(region)),
            Target::Point { x, y, z } => format!("move to ({x:.1}, {y:.1}, {z:.1})"),
            Target::Depth { z } => format!("go to {z:.1} m deep, where it is"),
        },
        Action::Inspect {
            region,
            standoff_m,
            detail,
            ..
        } => {
            let detail = match detail {
                super::Detail::High => ", high detail",
                super::Detail::Normal => "",
            };
            format!(
                "inspect {} at {standoff_m:.1} m{detail}",
                region_words(region)
            )
        }
        Action::Capture => "take a picture".into(),
        Action::Detect { defects } => format!(
            "look for {}",
            defects
                .iter()
                .map(|d| d.as_str())
                .collect::<Vec<_>>()
                .join(", ")
        ),
        Action::Report => "send the report".into(),
        Action::Surface => "surface".into(),
        Action::Hold { duration_s } => format!("hold for {duration_s} s"),
    }
}

/// A whole plan in a few words: "hold for 30 s, then surface".
pub fn brief_plan(actions: &[Action]) -> String {
    let parts: Vec<String> = actions.iter().map(brief).collect();
    parts.join(", then ")
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_plan_reads_as_a_pilot_would_say_it() {
        let plan = [
            Action::Hold { duration_s: 30.0 },
            Action::MoveTo {
                target: Target::Base,
            },
            Action::Surface,
        ];
        assert_eq!(
            brief_plan(&plan),
            "hold for 30 s, then move to base, then surface"
        );
    }
}
