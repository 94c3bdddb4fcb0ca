//! The vehicle seam read, not assumed: what a backend says it can do reaches the site every
//! actor plans against, a site deeper than the vehicle is rated for does not load, a hardware
//! link will not run on the lockstep clock, and a mode the backend lacks is refused without
//! stopping the vehicle actor.

mod common;

use std::sync::{Arc, Mutex};
use std::time::Duration;

use aquachat::builtin_registry;
use aquachat_runtime::msg::{
    SystemEvent, SystemEventKind, VehicleCommand, VehicleMode, VehicleStatus, Wrench,
};
use aquachat_runtime::site::Navigation;
use aquachat_runtime::topics::{SYSTEM_EVENTS, VEHICLE_COMMAND, VEHICLE_STATUS};
use aquachat_runtime::{
    Actor, ActorError, ActorInit, Bus, ConfigError, Context, Deployment, Ports, Supervisor,
    async_trait, prepare,
};

fn load(path: &str, overrides: &[(&str, &str)]) -> Deployment {
    let mut d = Deployment::load_with(path, false).unwrap_or_else(|e| panic!("{e}"));
    for (k, v) in overrides {
        d = d.with_override(k, *v).unwrap_or_else(|e| panic!("{e}"));
    }
    d
}

#[test]
fn prepare_tells_every_actor_what_the_vehicle_knows() {
    let registry = builtin_registry();
    let site = |d: &Deployment| {
        prepare(&registry, d, None)
            .unwrap_or_else(|e| panic!("{e}"))
            .deployment
            .site
            .vehicle
            .clone()
    };
    let blueye = site(&load("config/blueye.toml", &[]));
    assert_eq!(
        (blueye.backend.as_str(), blueye.depth_rating_m),
        ("blueye", Some(305.0))
    );
    assert!(
        matches!(&blueye.navigation, Navigation::DepthAndHeading { missing } if missing.contains("DVL")),
        "{blueye:?}"
    );
    let ardusub = site(&load("config/ardusub.toml", &[]));
    assert!(matches!(
        ardusub.navigation,
        Navigation::DepthAndHeading { .. }
    ));
    let with_dvl = site(&load(
        "config/ardusub.toml",
        &[("vehicle.mavlink.position", "local_position_ned")],
    ));
    assert_eq!(with_dvl.navigation, Navigation::Position);
    assert_eq!(
        site(&load("config/sim.toml", &[])).navigation,
        Navigation::Position
    );
}

#[test]
fn a_site_deeper_than_the_vehicle_is_rated_for_does_not_load() {
    let deep = load("config/ardusub.toml", &[]).with_override("limits.max_depth_m", 150.0);
    let e = prepare(
        &builtin_registry(),
        &deep.unwrap_or_else(|e| panic!("{e}")),
        None,
    )
    .err()
    .expect("refused")
    .to_string();
    assert!(
        e.contains("limits.max_depth_m")
            && e.contains("150 m is deeper than the mavlink vehicle is rated for (100 m)"),
        "{e}"
    );
}

#[test]
fn a_link_to_real_hardware_does_not_run_on_the_lockstep_clock() {
    let sim_clock = load("config/blueye.toml", &[("clock.mode", "sim")]);
    let e = prepare(&builtin_registry(), &sim_clock, None)
        .err()
        .expect("refused")
        .to_string();
    assert!(
        e.contains("vehicle.blueye") && e.contains("\"wall\""),
        "{e}"
    );
}

/// Sends one command with a mode the kinematic vehicle lacks, then a plain one.
struct Asker;

#[async_trait]
impl Actor for Asker {
    fn ports(&self) -> Ports {
        Ports::new().output(&VEHICLE_COMMAND)
    }
    async fn run(&mut self, ctx: &Context) -> Result<(), ActorError> {
        let out = ctx.publisher(&VEHICLE_COMMAND)?;
        ctx.sleep(Duration::from_secs(1)).await;
        let push = Wrench {
            surge: 0.5,
            ..Wrench::ZERO
        };
        out.publish(VehicleCommand {
            stamp_s: ctx.now_s(),
            wrench: push,
            arm: None,
            mode: Some(VehicleMode::DepthHold),
        });
        ctx.sleep(Duration::from_millis(500)).await;
        out.publish(VehicleCommand {
            stamp_s: ctx.now_s(),
            wrench: push,
            ..VehicleCommand::default()
        });
        ctx.shutdown_requested().await;
        Ok(())
    }
}

#[derive(Clone, Default)]
struct Seen {
    statuses: Arc<Mutex<Vec<VehicleStatus>>>,
    events: Arc<Mutex<Vec<SystemEvent>>>,
}

struct Watcher(Seen);

#[async_trait]
impl Actor for Watcher {
    fn ports(&self) -> Ports {
        Ports::new().input(&VEHICLE_STATUS).input(&SYSTEM_EVENTS)
    }
    async fn run(&mut self, ctx: &Context) -> Result<(), ActorError> {
        let mut statuses = ctx.subscribe(&VEHICLE_STATUS)?;
        let mut events = ctx.subscribe(&SYSTEM_EVENTS)?;
        loop {
            tokio::select! {
                s = statuses.recv() => { let Some(s) = s else { break }; self.0.statuses.lock().unwrap().push(s); }
                e = events.recv() => { let Some(e) = e else { break }; self.0.events.lock().unwrap().push(e); }
            }
        }
        Ok(())
    }
}

#[tokio::test(flavor = "current_thread")]
async fn a_mode_the_backend_lacks_is_refused_and_the_vehicle_flies_on() {
    let mut registry = builtin_registry();
    registry.add_actor(
        "asker",
        "test",
        |_: &ActorInit<'_>| -> Result<Box<dyn Actor>, ConfigError> { Ok(Box::new(Asker)) },
    );
    let seen = Seen::default();
    let sink = seen.clone();
    registry.add_actor(
        "watcher",
        "test",
        move |_: &ActorInit<'_>| -> Result<Box<dyn Actor>, ConfigError> {
            Ok(Box::new(Watcher(sink.clone())))
        },
    );
    let deployment = common::deployment(
        "[actors]\nasker = { kind = \"asker\" }\nwatcher = { kind = \"watcher\" }\n\
         vehicle = { kind = \"vehicle\" }\n[vehicle]\nbackend = \"kinematic\"\ncommand_timeout_s = 5.0\n",
    );
    let prepared = prepare(&registry, &deployment, None).unwrap_or_else(|e| panic!("{e}"));
    let clock = prepared.clock.clone();
    let sup = Supervisor::start(prepared, &Bus::new());
    let started = std::time::Instant::now();
    while clock.now_s() < 4.0 {
        assert!(
            started.elapsed() < common::PATIENCE,
            "the simulation stalled"
        );
        tokio::time::sleep(Duration::from_millis(10)).await;
    }
    sup.shutdown("test over", Duration::from_secs(3)).await;
    let failed: Vec<_> = seen
        .events
        .lock()
        .unwrap()
        .iter()
        .filter(|e| matches!(e.kind, SystemEventKind::ActorFailed { .. }))
        .cloned()
        .collect();
    assert!(failed.is_empty(), "{failed:?}");
    let statuses = seen.statuses.lock().unwrap().clone();
    assert!(
        statuses.len() >= 3,
        "the vehicle kept reporting: {}",
        statuses.len()
    );
    assert!(
        statuses
            .iter()
            .all(|s| s.mode == VehicleMode::Manual && s.armed)
    );
}
