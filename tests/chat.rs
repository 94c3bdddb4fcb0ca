//! The operator console, driven through its stdin as a person would type.

mod common;

use common::console::Console;

/// The two sessions take turns: a lockstep simulation runs flat out and would starve the
/// wall-clock one of CPU.
static ONE_AT_A_TIME: std::sync::Mutex<()> = std::sync::Mutex::new(());

#[test]
fn plan_confirm_watch_status_history() {
    let _turn = ONE_AT_A_TIME.lock().unwrap_or_else(|p| p.into_inner());
    let mut c = Console::start(&["config/sim.toml", "--lockstep"], &[]);
    c.expect("AquaChat console");
    c.say("Take a close look at the west side");
    c.expect("inspect the west face");
    c.expect("region.face = west  <- west");
    c.say("y");
    c.expect("flying plan 1");
    c.expect("1. inspect Running");
    c.expect("mission Completed");
    c.say("status");
    c.expect("plan 1: Completed");
    c.say("Bake me a cake");
    c.expect("rejected:");
    c.say("Inspect the east side");
    c.expect("capture_every_m");
    c.say("no");
    // The answer follows the question on its line.
    c.expect("fly this plan? [y/N] plan dropped");
    c.say("history");
    c.expect("1  Take a close look at the west side");
    c.expect("3  Inspect the east side");
    c.quit();
}

#[test]
fn an_unsure_reading_is_asked_and_flown_only_on_yes() {
    let _turn = ONE_AT_A_TIME.lock().unwrap_or_else(|p| p.into_inner());
    let mut c = Console::start(&["config/sim.toml", "--lockstep"], &[]);
    c.expect("AquaChat console");
    c.say("hold for 2 seconds by the glorp");
    c.expect("I did not use \"glorp\"");
    c.say("yes");
    c.expect("Did you mean: hold for 2 s? (yes / no / say it again) flying plan 1");
    c.expect("mission Completed");
    // Anything but yes or no is a new command: said again, in other words.
    c.say("hold for 2 seconds by the glorp");
    c.expect("I did not use");
    c.say("hold for 2 seconds");
    c.expect("plan dropped");
    c.expect("hold for 2 s");
    c.say("y");
    c.expect("flying plan 3");
    c.expect("mission Completed");
    // A "no" drops the reading: nothing flies.
    c.say("hold for 2 seconds by the glorp");
    c.expect("I did not use");
    c.say("no");
    c.expect("plan dropped");
    c.say("status");
    c.expect("plan 3: Completed");
    assert!(
        c.never_saw("flying plan 2"),
        "the reading said again was flown"
    );
    assert!(
        c.never_saw("flying plan 4"),
        "the reading answered no was flown"
    );
    c.quit();
}

#[test]
fn abort_stops_the_mission_and_the_vehicle_holds() {
    let _turn = ONE_AT_A_TIME.lock().unwrap_or_else(|p| p.into_inner());
    // On the wall clock at 20x, the helix takes seconds: time to abort it.
    let mut c = Console::start(&["config/sim.toml", "--speed", "20"], &[]);
    c.expect("AquaChat console");
    c.say("Inspect the entire net cage using a spiral method at a 3-meter distance");
    c.expect("capture_every_m");
    c.say("y");
    c.expect("1. inspect Running");
    c.say("abort");
    c.expect("abort sent");
    let line = c.expect("mission Aborted");
    assert!(line.contains("aborted by the operator"), "{line}");
    c.quit();
}
