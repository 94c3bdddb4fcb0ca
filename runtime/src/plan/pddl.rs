//! The plan domain in PDDL, written from the same semantics the validator and the task
//! manager run ([`Action::preconditions`], [`Action::effects`]), and a problem and plan for one
//! mission: so a planner or validator nobody here wrote can check our plans.
//!
//! Actions take the places, regions and defect kinds they name as typed parameters; their
//! goals record what was done to which object (`inspected_region ?r`, `checked ?k`), so a plan
//! that skips an asked-for inspection does not reach the goal.

use std::fmt::Write as _;

use super::{Action, DefectKind, Plan, Predicate, Region, Target};
use crate::site::Site;

const ALL_PREDICATES: &[Predicate] = &[
    Predicate::SystemReady,
    Predicate::PlanReady,
    Predicate::Navigated,
    Predicate::RegionDetected,
    Predicate::TrajectoryGenerated,
    Predicate::Inspected,
    Predicate::Captured,
    Predicate::DefectDetected,
    Predicate::ReplanNeeded,
    Predicate::ReportSent,
    Predicate::Surfaced,
];

/// One of each action, for the domain.
fn representatives() -> Vec<Action> {
    vec![
        Action::MoveTo {
            target: Target::Base,
        },
        Action::Inspect {
            region: Region::all(),
            pattern: Default::default(),
            standoff_m: 2.0,
            detail: Default::default(),
            capture_every_m: None,
        },
        Action::Capture,
        Action::Detect {
            defects: vec![DefectKind::Any],
        },
        Action::Report,
        Action::Surface,
        Action::Hold { duration_s: 1.0 },
    ]
}

/// The parameter an action takes in PDDL, and the typed fact it leaves about it.
fn parameter(action: &Action) -> Option<(&'static str, &'static str, &'static str)> {
    match action {
        Action::MoveTo { .. } => Some(("?to", "place", "at")),
        Action::Inspect { .. } => Some(("?r", "region", "inspected_region")),
        Action::Detect { .. } => Some(("?k", "defect-kind", "checked")),
        _ => None,
    }
}

/// The domain.
pub fn domain() -> String {
    let mut s = String::from(
        "; AquaChat plan domain, written from the runtime's plan semantics.\n(define (domain aquachat)\n  (:requirements :strips :typing :disjunctive-preconditions)\n  (:types place region defect-kind)\n  (:predicates\n",
    );
    for p in ALL_PREDICATES {
        let _ = writeln!(s, "    ({p})");
    }
    s.push_str("    (at ?p - place)\n    (inspected_region ?r - region)\n    (checked ?k - defect-kind))\n");
    for action in representatives() {
        let name = action.name();
        let param = parameter(&action);
        let _ = write!(s, "  (:action {name}\n    :parameters (");
        if let Some((var, ty, _)) = param {
            let _ = write!(s, "{var} - {ty}");
        }
        s.push_str(")\n    :precondition (and");
        for group in action.preconditions() {
            match group {
                [one] => {
                    let _ = write!(s, " ({one})");
                }
                many => {
                    s.push_str(" (or");
                    for p in many.iter() {
                        let _ = write!(s, " ({p})");
                    }
                    s.push(')');
                }
            }
        }
        s.push_str(")\n    :effect (and");
        let (add, del) = action.effects();
        for p in add {
            let _ = write!(s, " ({p})");
        }
        for p in del {
            let _ = write!(s, " (not ({p}))");
        }
        if let Some((var, _, fact)) = param {
            let _ = write!(s, " ({fact} {var})");
        }
        s.push_str("))\n");
    }
    s.push_str(")\n");
    s
}

/// A PDDL name for a plan object.
fn place_name(target: &Target, points: &mut usize) -> String {
    match target {
        Target::Base => "base".into(),
        Target::Cage { id } => sanitize(id),
        Target::Region { region } => format!("at_{}", region_name(region)),
        Target::Point { .. } | Target::Depth { .. } => {
            *points += 1;
            format!("point_{points}")
        }
    }
}

fn region_name(r: &Region) -> String {
    let cage = r
        .cage
        .as_deref()
        .map(sanitize)
        .unwrap_or_else(|| "net".into());
    format!("{cage}_{}_{}_{}", r.face, r.band, r.part)
}

fn sanitize(id: &str) -> String {
    let s: String = id
        .chars()
        .map(|c| {
            if c.is_ascii_alphanumeric() || c == '-' || c == '_' {
                c
            } else {
                '_'
            }
        })
        .collect();
    if s.starts_with(|c: char| c.is_ascii_alphabetic()) {
        s
    } else {
        format!("o_{s}")
    }
}

/// One step of the plan in PDDL.
fn step(action: &Action, points: &mut usize) -> (String, Option<(String, &'static str)>) {
    match action {
        Action::MoveTo { target } => {
            let p = place_name(target, points);
            (format!("(move_to {p})"), Some((p, "place")))
        }
        Action::Inspect { region, .. } => {
            let r = region_name(region);
            (format!("(inspect {r})"), Some((r, "region")))
        }
        Action::Detect { defects } => {
            // One `detect` looks for every kind listed; PDDL names the first (the others
            // ride along: the domain cannot tell them apart).
            let k = defects
                .first()
                .copied()
                .unwrap_or(DefectKind::Any)
                .as_str()
                .to_string();
            (format!("(detect {k})"), Some((k, "defect-kind")))
        }
        other => (format!("({})", other.name()), None),
    }
}

/// The problem of flying `plan` at `site` (its objects, the start state, the goal the plan is
/// meant to reach) and the plan itself, as PDDL texts.
pub fn problem_and_plan(plan: &Plan, site: &Site, name: &str) -> (String, String) {
    let mut points = 0;
    let mut objects: Vec<(String, &'static str)> = vec![("base".into(), "place")];
    for id in site.pen_ids() {
        objects.push((sanitize(id), "place"));
    }
    let mut steps = Vec::new();
    let mut goals: Vec<String> = Vec::new();
    for action in &plan.actions {
        let (text, object) = step(action, &mut points);
        if let Some(o) = object
            && !objects.contains(&o)
        {
            objects.push(o);
        }
        match action {
            Action::Inspect { region, .. } => {
                goals.push(format!("(inspected_region {})", region_name(region)))
            }
            Action::Detect { .. } => {
                if let Some(k) = text
                    .strip_prefix("(detect ")
                    .and_then(|t| t.strip_suffix(')'))
                {
                    goals.push(format!("(checked {k})"));
                }
            }
            Action::Capture => goals.push("(captured)".into()),
            Action::Report => goals.push("(report_sent)".into()),
            _ => {}
        }
        steps.push(text);
    }
    // Where the plan ends is part of what was asked.
    match plan.actions.last() {
        Some(Action::Surface) => goals.push("(surfaced)".into()),
        Some(Action::MoveTo { target }) => {
            let mut n = points
                - usize::from(matches!(
                    target,
                    Target::Point { .. } | Target::Depth { .. }
                ));
            goals.push(format!("(at {})", place_name(target, &mut n)));
        }
        _ => {}
    }
    goals.dedup();
    let mut p = format!(
        "(define (problem {})\n  (:domain aquachat)\n  (:objects",
        sanitize(name)
    );
    for ty in ["place", "region", "defect-kind"] {
        let of: Vec<&str> = objects
            .iter()
            .filter(|(_, t)| *t == ty)
            .map(|(n, _)| n.as_str())
            .collect();
        if !of.is_empty() {
            let _ = write!(p, "\n    {} - {ty}", of.join(" "));
        }
    }
    p.push_str(")\n  (:init (system_ready) (plan_ready) (at base))\n  (:goal (and");
    for g in &goals {
        let _ = write!(p, " {g}");
    }
    p.push_str(")))\n");
    let mut plan_text = String::new();
    for s in &steps {
        let _ = writeln!(plan_text, "{s}");
    }
    (p, plan_text)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::plan::Pattern;

    #[test]
    fn the_domain_has_every_action_and_its_preconditions() {
        let d = domain();
        for a in [
            "move_to", "inspect", "capture", "detect", "report", "surface", "hold",
        ] {
            assert!(d.contains(&format!("(:action {a}")), "{a}");
        }
        assert!(
            d.contains(":precondition (and (system_ready) (navigated))"),
            "{d}"
        );
        assert!(d.contains("(or (inspected) (captured))"), "{d}");
    }

    #[test]
    fn a_plan_becomes_objects_steps_and_goals() {
        let plan = Plan {
            actions: vec![
                Action::MoveTo {
                    target: Target::Cage {
                        id: "cage-1".into(),
                    },
                },
                Action::Inspect {
                    region: Region::all(),
                    pattern: Pattern::Helix,
                    standoff_m: 3.0,
                    detail: Default::default(),
                    capture_every_m: None,
                },
                Action::Capture,
            ],
            ..Plan::default()
        };
        let site = Site {
            vehicle: Default::default(),
            world: crate::site::World {
                base: crate::site::BasePose {
                    x: 0.0,
                    y: 0.0,
                    z: 0.0,
                    yaw_deg: 0.0,
                },
                pens: vec![],
                water: Default::default(),
                defects: vec![],
                obstacles: vec![],
                net: Default::default(),
            },
            limits: crate::site::Limits {
                max_depth_m: 20.0,
                min_standoff_m: 0.5,
                max_standoff_m: 10.0,
                max_speed_m_s: 1.0,
                max_hold_s: 600.0,
                geofence: None,
            },
        };
        let (problem, steps) = problem_and_plan(&plan, &site, "p14");
        assert_eq!(
            steps,
            "(move_to cage-1)\n(inspect net_all_all_all)\n(capture)\n"
        );
        assert!(problem.contains("net_all_all_all - region"), "{problem}");
        assert!(
            problem.contains("(:goal (and (inspected_region net_all_all_all) (captured)))"),
            "{problem}"
        );
    }
}
