//! The example plugin, linked the way a user's binary links it, raises its event in a real
//! deployment.

mod common;

use std::time::Duration;

use aquachat_runtime::msg::{EventKind, Severity};
use aquachat_runtime::topics::MISSION_EVENT;

#[tokio::test(flavor = "current_thread")]
async fn the_battery_plugin_warns_then_raises_a_critical_event() {
    let mut registry = aquachat::builtin_registry();
    aquachat_plugin_battery::register(&mut registry);
    // A tiny battery drains in minutes of simulated time.
    let deployment = common::deployment(
        r#"
[actors]
vehicle = { kind = "vehicle" }
battery = { kind = "battery_monitor" }
[vehicle]
backend = "kinematic"
[vehicle.kinematic]
battery_wh = 0.5
hotel_load_w = 20.0
[battery]
warn_percent = 40.0
critical_percent = 20.0
"#,
    );
    let (bus, sup) = common::start(&registry, &deployment);
    let mut events = bus.subscribe(&MISSION_EVENT).unwrap();
    let mut seen = Vec::new();
    while seen.len() < 2 {
        match tokio::time::timeout(common::PATIENCE, events.recv()).await {
            Ok(Some(e)) => seen.push(e),
            _ => panic!("events so far: {seen:?}"),
        }
    }
    sup.shutdown("test over", Duration::from_secs(5)).await;
    assert_eq!(seen[0].severity, Severity::Warning);
    assert_eq!(seen[1].severity, Severity::Critical);
    assert_eq!(seen[0].source, "battery");
    let EventKind::LowBattery { percent } = seen[1].kind else {
        panic!("{:?}", seen[1])
    };
    assert!(percent < 20.0 && percent > 19.0, "{percent}");
    // 0.5 Wh at 20 W lasts 90 s: 40 % is left after 54 s, 20 % after 72 s.
    assert!((seen[0].stamp_s - 54.0).abs() < 0.1, "{}", seen[0].stamp_s);
    assert!((seen[1].stamp_s - 72.0).abs() < 0.1, "{}", seen[1].stamp_s);
}

#[test]
fn a_bad_plugin_config_is_refused_by_name() {
    let mut registry = aquachat::builtin_registry();
    aquachat_plugin_battery::register(&mut registry);
    let deployment = common::deployment(
        "[actors]\nbattery = { kind = \"battery_monitor\" }\n[battery]\nwarn_percent = 10.0\ncritical_percent = 20.0\n",
    );
    let err = aquachat_runtime::prepare(&registry, &deployment, None)
        .err()
        .expect("refused");
    assert!(
        err.to_string()
            .contains("`battery.critical_percent`: must be below warn_percent"),
        "{err}"
    );
}
