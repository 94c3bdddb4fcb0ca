//! `aquachat plan <deployment> "<command>" [--json]`.

use std::path::Path;

use aquachat_actors::planner::Planner;
use aquachat_actors::planner::backend::PlanState;
use aquachat_runtime::plan::{Action, Band, Face, Part, Plan, Region, Target};
use aquachat_runtime::{Deployment, Registry};

use super::{EXIT_CONFIG, report_error};

/// The actor kind whose config `plan` uses.
const PLANNER_KIND: &str = "planner";

pub fn run(
    registry: &Registry,
    path: &Path,
    command: &str,
    json: bool,
    explain: bool,
    pddl: Option<&Path>,
) -> u8 {
    let (deployment, clock) = match super::load_for_planning(registry, path) {
        Ok(d) => d,
        Err(code) => return code,
    };
    let Some(entry) = deployment.actors_of_kind(PLANNER_KIND).next() else {
        eprintln!("error: the deployment has no actor of kind `{PLANNER_KIND}`");
        return EXIT_CONFIG;
    };
    let planner = match Planner::from_config(
        &deployment.actor_section(entry),
        deployment.site.clone(),
        registry,
        &deployment,
        &clock,
    ) {
        Ok(p) => p,
        Err(e) => return report_error(&e),
    };
    let runtime = match tokio::runtime::Builder::new_current_thread()
        .enable_all()
        .build()
    {
        Ok(rt) => rt,
        Err(e) => return report_error(&e),
    };
    let result = runtime.block_on(planner.plan(command, 1, PlanState::default()));
    if let (Some(dir), Ok(plan)) = (pddl, &result)
        && let Err(e) = write_pddl(dir, plan, &deployment)
    {
        eprintln!("error: {e}");
        return EXIT_CONFIG;
    }
    let (out, code) = crate::eval::plan_output(&result);
    if json {
        println!("{out}");
    } else {
        match &result {
            Ok(plan) => print_plan(plan, explain),
            Err(failure) => println!("rejected: {failure}"),
        }
    }
    u8::try_from(code).unwrap_or(1)
}

fn write_pddl(dir: &Path, plan: &Plan, deployment: &Deployment) -> Result<(), String> {
    use aquachat_runtime::plan::pddl;
    std::fs::create_dir_all(dir).map_err(|e| format!("{}: {e}", dir.display()))?;
    let (problem, steps) = pddl::problem_and_plan(plan, &deployment.site, &deployment.info.name);
    for (name, text) in [
        ("domain.pddl", pddl::domain()),
        ("problem.pddl", problem),
        ("plan.pddl", steps),
    ] {
        let path = dir.join(name);
        std::fs::write(&path, text).map_err(|e| format!("{}: {e}", path.display()))?;
    }
    Ok(())
}

/// Prints a plan for a person: one line an action, where it came from, and with `explain`
/// which words produced which slot.
pub fn print_plan(plan: &Plan, explain: bool) {
    for (i, action) in plan.actions.iter().enumerate() {
        println!("{}. {}", i + 1, describe(action));
    }
    if !plan.limits.is_none() {
        println!("limits: {} (the operator's)", plan.limits.describe());
    }
    if let Some(p) = &plan.provenance {
        println!(
            "planned by {} in {:.2} ms, confidence {:.0}%",
            p.backend,
            p.latency_ms,
            p.confidence * 100.0
        );
        if let Some(note) = &p.note {
            println!("   note: {note}");
        }
        for slot in p.explain.iter().filter(|_| explain) {
            let words = if slot.words.is_empty() {
                "default"
            } else {
                slot.words.as_str()
            };
            println!(
                "   action {} {} = {}  <- {}",
                slot.action + 1,
                slot.slot,
                slot.value,
                words
            );
        }
    }
}

/// A region in words: "the whole net", "the bottom band of the east face, right part".
fn region_words(region: &Region) -> String {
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

fn describe(action: &Action) -> String {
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
