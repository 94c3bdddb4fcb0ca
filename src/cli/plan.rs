//! `aquachat plan <deployment> "<command>" [--json]`.

use std::path::Path;

use aquachat_actors::planner::Planner;
use aquachat_actors::planner::backend::{PlanFailure, PlanState};
use aquachat_runtime::plan::Plan;
use aquachat_runtime::plan::words::describe;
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
            Err(PlanFailure::Unsure(unsure)) => {
                println!("rejected: {}", unsure.reason);
                println!("{}", unsure.question);
                if explain {
                    print_plan(&unsure.reading, true);
                }
            }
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
