//! Typed publish/subscribe between actors of one deployment, under both clocks.

mod common;

use std::time::Duration;

use aquachat_runtime::schemars::{self, JsonSchema};
use aquachat_runtime::{
    Actor, ActorError, ActorInit, ConfigError, Context, Ports, Registry, Topic, async_trait,
    message,
};
use serde::{Deserialize, Serialize};

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, JsonSchema)]
struct Ping {
    seq: u32,
    stamp_s: f64,
}
message!(Ping, "test.Ping");

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, JsonSchema)]
struct Pong {
    seq: u32,
    doubled: u64,
    ping_stamp_s: f64,
    stamp_s: f64,
}
message!(Pong, "test.Pong");

const PING: Topic<Ping> = Topic::stream("test/ping", 16);
const PONG: Topic<Pong> = Topic::stream("test/pong", 64);

/// Publishes `count` pings, one every 100 ms of clock time.
struct Pinger {
    count: u32,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct PingerConfig {
    count: u32,
}

#[async_trait]
impl Actor for Pinger {
    fn ports(&self) -> Ports {
        Ports::new().output(&PING)
    }

    async fn run(&mut self, ctx: &Context) -> Result<(), ActorError> {
        let out = ctx.publisher(&PING)?;
        let mut tick = ctx.interval(Duration::from_millis(100));
        for seq in 0..self.count {
            let Some(t) = tick.tick().await else { break };
            out.publish(Ping { seq, stamp_s: t });
        }
        ctx.shutdown_requested().await;
        Ok(())
    }
}

/// Answers every ping with a pong.
struct Ponger;

#[async_trait]
impl Actor for Ponger {
    fn ports(&self) -> Ports {
        Ports::new().input(&PING).output(&PONG)
    }

    async fn run(&mut self, ctx: &Context) -> Result<(), ActorError> {
        let mut pings = ctx.subscribe(&PING)?;
        let out = ctx.publisher(&PONG)?;
        while let Some(p) = pings.recv().await {
            out.publish(Pong {
                seq: p.seq,
                doubled: u64::from(p.seq) * 2,
                ping_stamp_s: p.stamp_s,
                stamp_s: ctx.now_s(),
            });
        }
        Ok(())
    }
}

fn registry() -> Registry {
    let mut r = Registry::new();
    r.add_actor(
        "pinger",
        "test",
        |init: &ActorInit<'_>| -> Result<Box<dyn Actor>, ConfigError> {
            let cfg: PingerConfig = init.config.extract()?;
            Ok(Box::new(Pinger { count: cfg.count }))
        },
    );
    r.add_actor(
        "ponger",
        "test",
        |_: &ActorInit<'_>| -> Result<Box<dyn Actor>, ConfigError> { Ok(Box::new(Ponger)) },
    );
    r
}

const ACTORS: &str = r#"
[actors]
a_ponger = { kind = "ponger" }
z_pinger = { kind = "pinger" }
[z_pinger]
count = 20
"#;

async fn collect_pongs(deployment: aquachat_runtime::Deployment) -> Vec<Pong> {
    let (bus, sup) = common::start(&registry(), &deployment);
    let mut pongs = bus.subscribe(&PONG).unwrap();
    let mut seen = Vec::new();
    while seen.len() < 20 {
        match tokio::time::timeout(common::PATIENCE, pongs.recv()).await {
            Ok(Some(p)) => seen.push(p),
            _ => panic!("only {} pongs arrived", seen.len()),
        }
    }
    let report = sup.shutdown("test over", Duration::from_secs(5)).await;
    assert!(report.aborted.is_empty(), "{report:?}");
    seen
}

fn check(pongs: &[Pong]) {
    for (i, p) in pongs.iter().enumerate() {
        assert_eq!(p.seq, i as u32, "in order, none lost");
        assert_eq!(p.doubled, 2 * i as u64, "typed payload intact");
        // Answered at the same clock time the ping was stamped (sim) or soon after (wall).
        assert!(p.stamp_s >= p.ping_stamp_s);
    }
}

#[tokio::test(flavor = "current_thread")]
async fn typed_messages_flow_between_actors_under_the_sim_clock() {
    let pongs = collect_pongs(common::deployment(ACTORS)).await;
    check(&pongs);
    // Lockstep: the answer comes at the very instant of the ping, and pings are 100 ms apart.
    for (i, p) in pongs.iter().enumerate() {
        assert_eq!(p.stamp_s, p.ping_stamp_s);
        assert!(
            (p.ping_stamp_s - 0.1 * (i + 1) as f64).abs() < 1e-9,
            "{p:?}"
        );
    }
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn typed_messages_flow_between_actors_under_the_wall_clock() {
    let pongs = collect_pongs(common::wall_deployment(ACTORS)).await;
    check(&pongs);
}
