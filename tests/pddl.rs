//! Exported plans checked by a validator nobody here wrote: unified-planning's sequential plan
//! validator (PyPI; `.ci/test` installs it). Without it this test fails, on purpose.

mod common;

use std::path::{Path, PathBuf};
use std::process::Command;

use aquachat_runtime::Deployment;
use aquachat_runtime::plan::{Action, Plan, Target, pddl};

fn validator(dirs: &[PathBuf]) -> (i32, String) {
    let out = Command::new("python3")
        .arg("tests/pddl/validate.py")
        .args(dirs)
        .output()
        .expect("python3 runs");
    let text = format!(
        "{}{}",
        String::from_utf8_lossy(&out.stdout),
        String::from_utf8_lossy(&out.stderr)
    );
    let code = out.status.code().unwrap_or(-1);
    assert_ne!(code, 2, "the validator is missing: {text}");
    (code, text)
}

fn tmp(name: &str) -> PathBuf {
    let dir = PathBuf::from(env!("CARGO_TARGET_TMPDIR"))
        .join("pddl")
        .join(name);
    let _ = std::fs::remove_dir_all(&dir);
    dir
}

#[test]
fn every_plan_of_the_paper_suite_is_valid_for_unified_planning() {
    let suite = std::fs::read_to_string("tests/suites/paper-commands.jsonl").unwrap();
    let mut dirs = Vec::new();
    for line in suite.lines().filter(|l| !l.trim().is_empty()) {
        let case: serde_json::Value = serde_json::from_str(line).unwrap();
        let dir = tmp(case["id"].as_str().unwrap());
        let out = common::aquachat()
            .args([
                "plan",
                "config/sim.toml",
                case["command"].as_str().unwrap(),
                "--json",
                "--pddl",
            ])
            .arg(&dir)
            .output()
            .unwrap();
        assert_eq!(
            out.status.code(),
            Some(0),
            "{}",
            String::from_utf8_lossy(&out.stderr)
        );
        dirs.push(dir);
    }
    let (code, text) = validator(&dirs);
    assert_eq!(code, 0, "{text}");
    assert_eq!(text.matches("VALID /").count(), 15, "{text}");
}

#[test]
fn a_plan_that_breaks_a_precondition_is_invalid_for_it_too() {
    // A picture before the vehicle went anywhere: `capture` needs `navigated`.
    let plan = Plan {
        actions: vec![
            Action::Capture,
            Action::MoveTo {
                target: Target::Base,
            },
        ],
        ..Plan::default()
    };
    let site = Deployment::load_with("config/sim.toml", false)
        .unwrap()
        .site;
    let dir = tmp("bad");
    std::fs::create_dir_all(&dir).unwrap();
    let (problem, steps) = pddl::problem_and_plan(&plan, &site, "bad");
    write(&dir, "domain.pddl", &pddl::domain());
    write(&dir, "problem.pddl", &problem);
    write(&dir, "plan.pddl", &steps);
    let (code, text) = validator(&[dir]);
    assert_eq!(code, 1, "{text}");
    assert!(text.starts_with("INVALID"), "{text}");
}

fn write(dir: &Path, name: &str, text: &str) {
    std::fs::write(dir.join(name), text).unwrap();
}
