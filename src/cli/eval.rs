//! `aquachat eval <deployment> --suite <file.jsonl> [--repeat N] [--json] [--no-flight]`.

use std::path::Path;

use aquachat_actors::planner::Planner;
use aquachat_runtime::Registry;

use super::{EXIT_CONFIG, EXIT_FAILED, report_error};
use crate::eval::{EvalOptions, evaluate, report_json, report_table, suite};

/// The actor kind whose config `eval` plans with.
const PLANNER_KIND: &str = "planner";

pub fn run(
    registry: &Registry,
    path: &Path,
    suite_path: &Path,
    opts: EvalOptions,
    json: bool,
) -> u8 {
    let (deployment, clock) = match super::load_for_planning(registry, path) {
        Ok(d) => d,
        Err(code) => return code,
    };
    let cases = match suite::load(suite_path) {
        Ok(c) => c,
        Err(e) => return report_error(&e),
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
    let results = match evaluate(&deployment, registry, &planner, &cases, opts) {
        Ok(r) => r,
        Err(e) => {
            eprintln!("error: {e}");
            return EXIT_FAILED;
        }
    };
    print!("{}", report_table(&results));
    if json {
        println!("{}", report_json(&results));
    }
    0
}
