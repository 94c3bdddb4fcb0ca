//! The supervisor: restarts a panicking actor by its policy while the others keep running,
//! reports on `system/events`, and aborts what ignores shutdown at the deadline.

mod common;

use std::sync::Arc;
use std::sync::atomic::{AtomicU32, Ordering};
use std::time::Duration;

use aquachat_runtime::msg::{SystemEvent, SystemEventKind};
use aquachat_runtime::schemars::{self, JsonSchema};
use aquachat_runtime::topics::SYSTEM_EVENTS;
use aquachat_runtime::{
    Actor, ActorError, ActorInit, ConfigError, Context, Ports, Registry, Topic, async_trait,
    message,
};
use serde::{Deserialize, Serialize};

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, JsonSchema)]
struct Tick {
    n: u64,
    stamp_s: f64,
}
message!(Tick, "test.Tick");

const TICKS: Topic<Tick> = Topic::stream("test/ticks", 1024);

/// Ticks at 10 Hz for as long as it lives.
struct Ticker;

#[async_trait]
impl Actor for Ticker {
    fn ports(&self) -> Ports {
        Ports::new().output(&TICKS)
    }
    async fn run(&mut self, ctx: &Context) -> Result<(), ActorError> {
        let out = ctx.publisher(&TICKS)?;
        let mut tick = ctx.interval(Duration::from_millis(100));
        let mut n = 0;
        while let Some(t) = tick.tick().await {
            n += 1;
            out.publish(Tick { n, stamp_s: t });
        }
        Ok(())
    }
}

/// Fails (panics or errs) its first `bad` lives, after `after_s` of clock time; then idles.
struct Flaky {
    life: u32,
    bad: u32,
    panic: bool,
}

#[async_trait]
impl Actor for Flaky {
    fn ports(&self) -> Ports {
        Ports::new()
    }
    async fn run(&mut self, ctx: &Context) -> Result<(), ActorError> {
        ctx.sleep(Duration::from_millis(550)).await;
        if self.life < self.bad {
            if self.panic {
                panic!("flaky actor panics in life {}", self.life);
            }
            return Err(ActorError::msg(format!(
                "flaky actor fails in life {}",
                self.life
            )));
        }
        ctx.shutdown_requested().await;
        Ok(())
    }
}

/// Ignores shutdown: waits on something that is not the runtime.
struct Stubborn;

#[async_trait]
impl Actor for Stubborn {
    fn ports(&self) -> Ports {
        Ports::new()
    }
    async fn run(&mut self, _ctx: &Context) -> Result<(), ActorError> {
        loop {
            tokio::time::sleep(Duration::from_secs(3600)).await;
        }
    }
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct FlakyConfig {
    bad: u32,
    panic: bool,
}

fn registry(lives: Arc<AtomicU32>) -> Registry {
    let mut r = Registry::new();
    r.add_actor(
        "ticker",
        "test",
        |_: &ActorInit<'_>| -> Result<Box<dyn Actor>, ConfigError> { Ok(Box::new(Ticker)) },
    );
    r.add_actor(
        "flaky",
        "test",
        move |init: &ActorInit<'_>| -> Result<Box<dyn Actor>, ConfigError> {
            let cfg: FlakyConfig = init.config.extract()?;
            Ok(Box::new(Flaky {
                life: lives.fetch_add(1, Ordering::SeqCst),
                bad: cfg.bad,
                panic: cfg.panic,
            }))
        },
    );
    r.add_actor(
        "stubborn",
        "test",
        |_: &ActorInit<'_>| -> Result<Box<dyn Actor>, ConfigError> { Ok(Box::new(Stubborn)) },
    );
    r
}

/// Runs `actors` until `until` returns true for the events seen so far; returns the events
/// and the ticks.
async fn run_until(
    actors: &str,
    until: impl Fn(&[SystemEvent]) -> bool,
) -> (Vec<SystemEvent>, Vec<Tick>, Arc<AtomicU32>) {
    let lives = Arc::new(AtomicU32::new(0));
    let deployment = common::deployment(actors);
    let (bus, sup) = common::start(&registry(lives.clone()), &deployment);
    let mut events = bus.subscribe(&SYSTEM_EVENTS).unwrap();
    let mut ticks = bus.subscribe(&TICKS).unwrap();
    let mut seen = Vec::new();
    while !until(&seen) {
        match tokio::time::timeout(common::PATIENCE, events.recv()).await {
            Ok(Some(e)) => seen.push(e),
            _ => panic!("waited too long; events so far: {seen:#?}"),
        }
    }
    // A second more of clock time, to see the ticker go on.
    let t0 = seen.last().map_or(0.0, |e| e.stamp_s);
    let mut all_ticks = Vec::new();
    while all_ticks.last().is_none_or(|t: &Tick| t.stamp_s < t0 + 1.0) {
        match tokio::time::timeout(common::PATIENCE, ticks.recv()).await {
            Ok(Some(t)) => all_ticks.push(t),
            _ => panic!("the ticker stopped"),
        }
    }
    sup.shutdown("test over", Duration::from_secs(5)).await;
    (seen, all_ticks, lives)
}

fn failed(e: &SystemEvent) -> Option<(bool, Option<f64>, &str)> {
    match &e.kind {
        SystemEventKind::ActorFailed {
            panicked,
            restart_in_s,
            error,
            ..
        } => Some((*panicked, *restart_in_s, error)),
        _ => None,
    }
}

#[tokio::test(flavor = "current_thread")]
async fn a_panicking_actor_is_restarted_and_the_others_keep_running() {
    let actors = r#"
[actors]
flaky = { kind = "flaky", restart = { policy = "on_failure", max_restarts = 3, backoff_s = 0.2 } }
ticker = { kind = "ticker" }
[flaky]
bad = 1
panic = true
"#;
    let restarted = |seen: &[SystemEvent]| {
        seen.iter().any(|e| {
            matches!(&e.kind, SystemEventKind::ActorStarted { actor, attempt: 1 } if actor == "flaky")
        })
    };
    let (events, ticks, lives) = run_until(actors, restarted).await;
    let (panicked, restart_in, error) = events.iter().find_map(failed).expect("a failure event");
    assert!(panicked);
    assert_eq!(restart_in, Some(0.2));
    assert!(error.contains("flaky actor panics in life 0"), "{error}");
    assert_eq!(
        lives.load(Ordering::SeqCst),
        2,
        "a fresh instance was built"
    );
    // The ticker never missed a beat: ticks 1..n, 100 ms apart, through the panic.
    for (i, t) in ticks.iter().enumerate() {
        assert_eq!(t.n, i as u64 + 1);
        assert!((t.stamp_s - 0.1 * t.n as f64).abs() < 1e-9);
    }
    let fail_at = events.iter().find(|e| failed(e).is_some()).unwrap().stamp_s;
    let restart_at = events
        .iter()
        .find(|e| restarted(std::slice::from_ref(e)))
        .unwrap()
        .stamp_s;
    assert!(
        (restart_at - fail_at - 0.2).abs() < 1e-9,
        "backoff of 0.2 s of clock time"
    );
}

#[tokio::test(flavor = "current_thread")]
async fn policy_never_stops_for_good() {
    let actors = r#"
[actors]
flaky = { kind = "flaky", restart = { policy = "never" } }
ticker = { kind = "ticker" }
[flaky]
bad = 5
panic = false
"#;
    let (events, _, lives) =
        run_until(actors, |seen| seen.iter().any(|e| failed(e).is_some())).await;
    let (panicked, restart_in, _) = events.iter().find_map(failed).unwrap();
    assert!(!panicked);
    assert_eq!(restart_in, None);
    assert_eq!(lives.load(Ordering::SeqCst), 1);
}

#[tokio::test(flavor = "current_thread")]
async fn restarts_are_bounded_and_back_off() {
    let actors = r#"
[actors]
flaky = { kind = "flaky", restart = { policy = "on_failure", max_restarts = 2, backoff_s = 0.1, max_backoff_s = 0.15 } }
ticker = { kind = "ticker" }
[flaky]
bad = 10
panic = false
"#;
    let gave_up = |seen: &[SystemEvent]| {
        seen.iter()
            .any(|e| matches!(e.kind, SystemEventKind::ActorGaveUp { failures: 3, .. }))
    };
    let (events, _, lives) = run_until(actors, gave_up).await;
    let delays: Vec<Option<f64>> = events.iter().filter_map(failed).map(|f| f.1).collect();
    assert_eq!(delays, vec![Some(0.1), Some(0.15), None]);
    assert_eq!(lives.load(Ordering::SeqCst), 3);
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn an_actor_that_ignores_shutdown_is_aborted_at_the_deadline() {
    let deployment = common::wall_deployment(
        "[actors]\nstubborn = { kind = \"stubborn\" }\nticker = { kind = \"ticker\" }\n",
    );
    let (_bus, sup) = common::start(&registry(Arc::new(AtomicU32::new(0))), &deployment);
    tokio::time::sleep(Duration::from_millis(200)).await;
    let started = std::time::Instant::now();
    let report = sup.shutdown("test over", Duration::from_millis(300)).await;
    assert_eq!(report.aborted, vec!["stubborn".to_string()]);
    assert!(started.elapsed() < Duration::from_secs(5));
}
