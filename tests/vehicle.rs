//! The vehicle seam read, not assumed: what a backend says it can do reaches the site every
//! actor plans against, a site deeper than the vehicle is rated for does not load, a hardware
//! link will not run on the lockstep clock, and a mode the backend lacks is refused without
//! stopping the vehicle actor.

mod common;

use std::sync::{Arc, Mutex};
use std::time::Duration;

use aquachat::builtin_registry;
use aquachat_runtime::backend::{Capabilities, Telemetry, VehicleBackend, VehicleError};
use aquachat_runtime::msg::{
    LinkState, NavState, SystemEvent, SystemEventKind, VehicleCommand, VehicleMode, VehicleStatus,
    Wrench,
};
use aquachat_runtime::registry::BackendInit;
use aquachat_runtime::site::Navigation;
use aquachat_runtime::topics::{NAV_STATE, SYSTEM_EVENTS, VEHICLE_COMMAND, VEHICLE_STATUS};
use aquachat_runtime::{
    Actor, ActorError, ActorInit, Bus, Clock, ConfigError, Context, Deployment, Ports, Registry,
    Supervisor, async_trait, prepare,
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
    navs: Arc<Mutex<Vec<NavState>>>,
    events: Arc<Mutex<Vec<SystemEvent>>>,
}

impl Seen {
    fn failed(&self) -> Vec<SystemEvent> {
        self.events
            .lock()
            .unwrap()
            .iter()
            .filter(|e| matches!(e.kind, SystemEventKind::ActorFailed { .. }))
            .cloned()
            .collect()
    }
}

struct Watcher(Seen);

#[async_trait]
impl Actor for Watcher {
    fn ports(&self) -> Ports {
        Ports::new()
            .input(&VEHICLE_STATUS)
            .input(&SYSTEM_EVENTS)
            .input(&NAV_STATE)
    }
    async fn run(&mut self, ctx: &Context) -> Result<(), ActorError> {
        let mut statuses = ctx.subscribe(&VEHICLE_STATUS)?;
        let mut events = ctx.subscribe(&SYSTEM_EVENTS)?;
        let mut navs = ctx.subscribe(&NAV_STATE)?;
        loop {
            tokio::select! {
                s = statuses.recv() => { let Some(s) = s else { break }; self.0.statuses.lock().unwrap().push(s); }
                e = events.recv() => { let Some(e) = e else { break }; self.0.events.lock().unwrap().push(e); }
                n = navs.recv() => { let Some(n) = n else { break }; self.0.navs.lock().unwrap().push(n); }
            }
        }
        Ok(())
    }
}

/// `vehicle` on `backend` beside `asker` and a watcher, flown until `until_s` of the clock.
async fn fly_with(
    mut registry: Registry,
    asker: fn() -> Box<dyn Actor>,
    backend: &str,
    until_s: f64,
) -> Seen {
    registry.add_actor(
        "asker",
        "test",
        move |_: &ActorInit<'_>| -> Result<Box<dyn Actor>, ConfigError> { Ok(asker()) },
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
    let deployment = common::deployment(&format!(
        "[actors]\nasker = {{ kind = \"asker\" }}\nwatcher = {{ kind = \"watcher\" }}\n\
         vehicle = {{ kind = \"vehicle\" }}\n[vehicle]\nbackend = \"{backend}\"\ncommand_timeout_s = 5.0\n",
    ));
    let prepared = prepare(&registry, &deployment, None).unwrap_or_else(|e| panic!("{e}"));
    let clock = prepared.clock.clone();
    let sup = Supervisor::start(prepared, &Bus::new());
    let started = std::time::Instant::now();
    while clock.now_s() < until_s {
        assert!(
            started.elapsed() < common::PATIENCE,
            "the simulation stalled"
        );
        tokio::time::sleep(Duration::from_millis(10)).await;
    }
    sup.shutdown("test over", Duration::from_secs(3)).await;
    seen
}

#[tokio::test(flavor = "current_thread")]
async fn a_mode_the_backend_lacks_is_refused_and_the_vehicle_flies_on() {
    let seen = fly_with(builtin_registry(), || Box::new(Asker), "kinematic", 4.0).await;
    let failed = seen.failed();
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

type Calls = Arc<Mutex<Vec<(f64, String)>>>;

/// A vehicle heard only from 0.5 s; the first arming order after that finds its link down,
/// the next one arms it, and every later one and every mode is refused.
struct Fussy {
    clock: Clock,
    calls: Calls,
    arms: u32,
    armed: bool,
}

impl Fussy {
    fn said(&self, what: String) {
        self.calls.lock().unwrap().push((self.clock.now_s(), what));
    }
}

#[async_trait]
impl VehicleBackend for Fussy {
    fn capabilities(&self) -> Capabilities {
        Capabilities {
            kind: "fussy",
            simulated: false,
            axes: [true; 4],
            max_speed_m_s: 1.0,
            max_depth_m: None,
            modes: vec![VehicleMode::Manual, VehicleMode::DepthHold],
            navigation: Navigation::DepthAndHeading {
                missing: "a test vehicle".into(),
            },
        }
    }

    async fn arm(&mut self, armed: bool) -> Result<(), VehicleError> {
        self.arms += 1;
        self.said(format!("arm {armed}"));
        match self.arms {
            1 => Err(VehicleError::Connecting("not heard yet".into())),
            2 => Err(VehicleError::Link("the link dropped".into())),
            3 => {
                self.armed = armed;
                Ok(())
            }
            _ => Err(VehicleError::Rejected("pre-arm check failed".into())),
        }
    }

    async fn set_mode(&mut self, _: VehicleMode) -> Result<(), VehicleError> {
        Err(VehicleError::Rejected("no depth sensor".into()))
    }

    async fn command(&mut self, wrench: Wrench) -> Result<(), VehicleError> {
        self.said(format!("surge {}", wrench.surge));
        Ok(())
    }

    async fn update(&mut self, now_s: f64) -> Result<Telemetry, VehicleError> {
        if now_s < 0.5 {
            return Err(VehicleError::Connecting(
                "nothing heard from the fussy vehicle yet".into(),
            ));
        }
        Ok(Telemetry {
            nav: NavState {
                stamp_s: now_s,
                position_known: false,
                ..NavState::default()
            },
            status: VehicleStatus {
                stamp_s: now_s,
                armed: self.armed,
                backend: "fussy".into(),
                ..VehicleStatus::default()
            },
            truth: None,
        })
    }
}

/// At 1.5 s: arm, depth hold, and a push forward, all in one command.
struct Orders;

#[async_trait]
impl Actor for Orders {
    fn ports(&self) -> Ports {
        Ports::new().output(&VEHICLE_COMMAND)
    }
    async fn run(&mut self, ctx: &Context) -> Result<(), ActorError> {
        let out = ctx.publisher(&VEHICLE_COMMAND)?;
        ctx.sleep(Duration::from_millis(1500)).await;
        out.publish(VehicleCommand {
            stamp_s: ctx.now_s(),
            wrench: Wrench {
                surge: 0.5,
                ..Wrench::ZERO
            },
            arm: Some(true),
            mode: Some(VehicleMode::DepthHold),
        });
        ctx.shutdown_requested().await;
        Ok(())
    }
}

#[tokio::test(flavor = "current_thread")]
async fn a_vehicle_not_heard_is_connecting_arming_waits_for_it_and_a_refusal_stops_nothing() {
    let calls: Calls = Arc::default();
    let mut registry = builtin_registry();
    let log = calls.clone();
    registry.add_vehicle(
        "fussy",
        "a test vehicle",
        move |init: &BackendInit<'_>| -> Result<Box<dyn VehicleBackend>, ConfigError> {
            Ok(Box::new(Fussy {
                clock: init.clock.clone(),
                calls: log.clone(),
                arms: 0,
                armed: false,
            }))
        },
    );
    let seen = fly_with(registry, || Box::new(Orders), "fussy", 2.5).await;
    let failed = seen.failed();
    assert!(
        failed.is_empty(),
        "a refusal failed the vehicle actor: {failed:?}"
    );

    // Before it is heard: connecting, said so, and no navigation.
    let statuses = seen.statuses.lock().unwrap().clone();
    let first = statuses.first().expect("a status");
    assert_eq!(first.link, LinkState::Connecting, "{first:?}");
    assert!(
        first
            .link_error
            .as_deref()
            .is_some_and(|w| w.contains("nothing heard from the fussy vehicle yet")),
        "{first:?}"
    );
    assert!(
        seen.navs.lock().unwrap().iter().all(|n| n.stamp_s >= 0.5),
        "navigation before the vehicle spoke"
    );

    // Arming: at start (not heard), once heard (link down: kept for later), then done.
    let calls = calls.lock().unwrap().clone();
    let arms: Vec<f64> = calls
        .iter()
        .filter(|(_, c)| c == "arm true")
        .map(|(t, _)| *t)
        .collect();
    assert_eq!(arms.len(), 4, "{calls:?}");
    assert!(arms[1] >= 0.5 && arms[2] < 1.0, "{arms:?}");
    assert!(
        statuses
            .last()
            .is_some_and(|s| s.armed && s.link == LinkState::Ok)
    );
    // The refused arm and mode at 1.5 s: the push went out all the same.
    let refused_at = arms[3];
    assert!(
        calls
            .iter()
            .any(|(t, c)| *t >= refused_at && c == "surge 0.5"),
        "the wrench beside a refused order was dropped: {calls:?}"
    );
}
