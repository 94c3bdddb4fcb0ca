//! Config errors through the command line: exit code 2 and one line that names the file (or
//! environment variable), the key and what was expected.

mod common;

use std::process::Output;

fn stderr(out: &Output) -> String {
    String::from_utf8_lossy(&out.stderr).into_owned()
}

fn check(path: &std::path::Path) -> Output {
    common::aquachat()
        .arg("check")
        .arg(path)
        .output()
        .expect("aquachat runs")
}

#[test]
fn the_default_deployment_checks() {
    let out = common::aquachat()
        .args(["check", "config/sim.toml"])
        .output()
        .unwrap();
    assert!(out.status.success(), "{}", stderr(&out));
    let text = String::from_utf8_lossy(&out.stdout);
    assert!(text.starts_with("ok: deployment `sim`: 8 actors"), "{text}");
}

#[test]
fn an_unknown_key_names_file_key_and_suggestion() {
    let text = common::sim_toml().replace("feedback_hz = 10.0", "feedbak_hz = 10.0");
    let path = common::scratch("typo.toml", &text);
    let out = check(&path);
    assert_eq!(out.status.code(), Some(2));
    let err = stderr(&out);
    assert!(err.contains("typo.toml"), "{err}");
    assert!(err.contains("`controller.feedbak_hz`"), "{err}");
    assert!(err.contains("did you mean `feedback_hz`"), "{err}");
}

#[test]
fn a_wrong_type_names_the_key_and_the_expected_type() {
    let text = common::sim_toml().replace("rate_hz = 50.0", "rate_hz = \"fast\"");
    let path = common::scratch("wrong_type.toml", &text);
    let out = check(&path);
    assert_eq!(out.status.code(), Some(2));
    let err = stderr(&out);
    assert!(err.contains("wrong_type.toml: `vehicle.rate_hz`"), "{err}");
    assert!(err.contains("found string \"fast\""), "{err}");
}

#[test]
fn a_missing_file_is_named() {
    let out = common::aquachat()
        .args(["check", "config/no-such-file.toml"])
        .output()
        .unwrap();
    assert_eq!(out.status.code(), Some(2));
    assert_eq!(
        stderr(&out).trim(),
        "error: config/no-such-file.toml: no such file"
    );
}

#[test]
fn an_unknown_section_is_an_error() {
    let text = format!("{}\n[controler]\nfeedback_hz = 5.0\n", common::sim_toml());
    let out = check(&common::scratch("section.toml", &text));
    assert_eq!(out.status.code(), Some(2));
    let err = stderr(&out);
    assert!(
        err.contains("`controler`: unknown section (did you mean `controller`?)"),
        "{err}"
    );
}

#[test]
fn the_environment_overrides_and_its_errors_name_the_variable() {
    let out = common::aquachat()
        .args(["check", "config/sim.toml"])
        .env("AQUACHAT_PLANNER__BACKEND", "offlin")
        .output()
        .unwrap();
    assert_eq!(out.status.code(), Some(2));
    let err = stderr(&out);
    assert!(
        err.contains("environment variable AQUACHAT_PLANNER__BACKEND"),
        "{err}"
    );
    assert!(err.contains("did you mean `offline`"), "{err}");
    // A good value from the environment is taken.
    let out = common::aquachat()
        .args(["check", "config/sim.toml"])
        .env("AQUACHAT_VEHICLE__RATE_HZ", "20")
        .output()
        .unwrap();
    assert!(out.status.success(), "{}", stderr(&out));
}

#[test]
fn an_unknown_vehicle_backend_lists_the_known_ones() {
    let text =
        common::sim_toml().replace("backend = \"sim_bluerov2\"", "backend = \"sim_bluerov\"");
    let out = check(&common::scratch("backend.toml", &text));
    assert_eq!(out.status.code(), Some(2));
    let err = stderr(&out);
    assert!(
        err.contains(
            "`vehicle.backend`: unknown vehicle backend kind `sim_bluerov` (did you mean `sim_bluerov2`?)"
        ),
        "{err}"
    );
}
