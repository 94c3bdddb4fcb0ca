//! Bus latency and throughput: a nav-state message from one actor to another through the
//! local bus, and in the same run the same traffic over a bare tokio broadcast channel (the
//! floor the bus sits on). Run: `cargo bench --bench bus`. The last line is one JSON object.
//!
//! Each flavour of tokio runtime is measured: multi-thread (the wall-clock default: sender and
//! receiver wake each other across threads) and current-thread (the sim default).

use std::sync::mpsc as std_mpsc;
use std::time::{Duration, Instant};

use aquachat_runtime::msg::NavState;
use aquachat_runtime::{
    Actor, ActorError, ActorInit, Bus, ConfigError, Context, Deployment, Ports, Registry,
    Supervisor, Topic, async_trait, prepare,
};
use serde_json::json;

const NAV: Topic<NavState> = Topic::stream("bench/nav", 8192);
const PACED: usize = 3000;
const BURST: usize = 200_000;

// Both sides hold the time origin by value, as the raw closures do: a pointer chase inside
// the timed region would charge the bus for a cache miss of the benchmark's own making.
struct Sender {
    origin: Instant,
    paced: bool,
}

struct Receiver {
    origin: Instant,
    expect: usize,
    out: std_mpsc::Sender<(Vec<f64>, f64, u64)>,
}

fn nav(origin: &Instant, seq: usize) -> NavState {
    let mut n = NavState {
        stamp_s: origin.elapsed().as_secs_f64(),
        ..NavState::default()
    };
    n.position.x = seq as f64;
    n
}

#[async_trait]
impl Actor for Sender {
    fn ports(&self) -> Ports {
        Ports::new().output(&NAV)
    }
    async fn run(&mut self, ctx: &Context) -> Result<(), ActorError> {
        let out = ctx.publisher(&NAV)?;
        let count = if self.paced { PACED } else { BURST };
        if self.paced {
            let mut tick = ctx.interval(Duration::from_millis(1));
            for seq in 0..count {
                if tick.tick().await.is_none() {
                    break;
                }
                out.publish(nav(&self.origin, seq));
            }
        } else {
            for seq in 0..count {
                out.publish(nav(&self.origin, seq));
                if seq % 1024 == 1023 {
                    tokio::task::yield_now().await;
                }
            }
        }
        ctx.shutdown_requested().await;
        Ok(())
    }
}

#[async_trait]
impl Actor for Receiver {
    fn ports(&self) -> Ports {
        Ports::new().input(&NAV)
    }
    async fn run(&mut self, ctx: &Context) -> Result<(), ActorError> {
        let mut sub = ctx.subscribe(&NAV)?;
        let mut lat = Vec::with_capacity(self.expect);
        let mut first = None;
        while lat.len() + (sub.dropped() as usize) < self.expect {
            let Some(m) = sub.recv().await else { break };
            let now = self.origin.elapsed().as_secs_f64();
            first.get_or_insert(m.stamp_s);
            lat.push((now - m.stamp_s) * 1e6);
        }
        let span = self.origin.elapsed().as_secs_f64() - first.unwrap_or(0.0);
        let _ = self.out.send((lat, span, sub.dropped()));
        ctx.shutdown_requested().await;
        Ok(())
    }
}

fn pct(v: &mut [f64], p: f64) -> f64 {
    v.sort_by(f64::total_cmp);
    if v.is_empty() {
        return f64::NAN;
    }
    v[((v.len() - 1) as f64 * p).round() as usize]
}

struct Figures {
    p50: f64,
    p99: f64,
    msgs_per_s: f64,
    dropped: u64,
}

fn deployment(mode: &str) -> Deployment {
    Deployment::from_toml_str(&format!(
        r#"
[deployment]
name = "bench"
[clock]
mode = "wall"
[runtime]
flavor = "{mode}"
[world]
base = {{ x = 0.0, y = 0.0 }}
[limits]
max_depth_m = 20.0
min_standoff_m = 0.5
[actors]
rx = {{ kind = "receiver" }}
tx = {{ kind = "sender" }}
"#
    ))
    .expect("bench deployment")
}

fn bus_run(mode: &str, paced: bool) -> Figures {
    let origin = Instant::now();
    let (out, results) = std_mpsc::channel();
    let expect = if paced { PACED } else { BURST };
    let mut registry = Registry::new();
    registry.add_actor(
        "sender",
        "bench",
        move |_: &ActorInit<'_>| -> Result<Box<dyn Actor>, ConfigError> {
            Ok(Box::new(Sender { origin, paced }))
        },
    );
    registry.add_actor(
        "receiver",
        "bench",
        move |_: &ActorInit<'_>| -> Result<Box<dyn Actor>, ConfigError> {
            Ok(Box::new(Receiver {
                origin,
                expect,
                out: out.clone(),
            }))
        },
    );
    let d = deployment(mode);
    let prepared = prepare(&registry, &d, None).expect("prepares");
    let rt = d.build_tokio().expect("runtime");
    let (mut lat, span, dropped) = rt.block_on(async {
        let bus = Bus::new();
        let sup = Supervisor::start(prepared, &bus);
        let got = tokio::task::spawn_blocking(move || results.recv().expect("results"))
            .await
            .expect("join");
        sup.shutdown("bench over", Duration::from_secs(2)).await;
        got
    });
    Figures {
        p50: pct(&mut lat, 0.5),
        p99: pct(&mut lat, 0.99),
        msgs_per_s: lat.len() as f64 / span.max(1e-9),
        dropped,
    }
}

fn raw_run(mode: &str, paced: bool) -> Figures {
    let rt = deployment(mode).build_tokio().expect("runtime");
    rt.block_on(async {
        let origin = Instant::now();
        let (tx, mut rx) = tokio::sync::broadcast::channel::<NavState>(8192);
        let count = if paced { PACED } else { BURST };
        let receiver = tokio::spawn(async move {
            let mut lat = Vec::with_capacity(count);
            let mut dropped = 0u64;
            let mut first = None;
            while lat.len() + (dropped as usize) < count {
                match rx.recv().await {
                    Ok(m) => {
                        first.get_or_insert(m.stamp_s);
                        lat.push((origin.elapsed().as_secs_f64() - m.stamp_s) * 1e6);
                    }
                    Err(tokio::sync::broadcast::error::RecvError::Lagged(n)) => dropped += n,
                    Err(_) => break,
                }
            }
            (
                lat,
                origin.elapsed().as_secs_f64() - first.unwrap_or(0.0),
                dropped,
            )
        });
        let sender = tokio::spawn(async move {
            if paced {
                let mut tick = tokio::time::interval(Duration::from_millis(1));
                for seq in 0..count {
                    tick.tick().await;
                    let _ = tx.send(nav(&origin, seq));
                }
            } else {
                for seq in 0..count {
                    let _ = tx.send(nav(&origin, seq));
                    if seq % 1024 == 1023 {
                        tokio::task::yield_now().await;
                    }
                }
            }
            tx
        });
        let (mut lat, span, dropped) = receiver.await.expect("join");
        drop(sender.await);
        Figures {
            p50: pct(&mut lat, 0.5),
            p99: pct(&mut lat, 0.99),
            msgs_per_s: lat.len() as f64 / span.max(1e-9),
            dropped,
        }
    })
}

fn main() {
    let mut out = serde_json::Map::new();
    for mode in ["multi_thread", "current_thread"] {
        // Interleave bus and raw runs, nine each, and keep the median of each figure, so
        // that a noisy moment on the machine does not favour one side. (Run to run, a p50
        // here moves by a tenth; fewer runs left the ratio at the mercy of one of them.)
        let mut bus_paced = Vec::new();
        let mut raw_paced = Vec::new();
        for _ in 0..9 {
            bus_paced.push(bus_run(mode, true));
            raw_paced.push(raw_run(mode, true));
        }
        let bus_burst = bus_run(mode, false);
        let raw_burst = raw_run(mode, false);
        let med = |v: &[Figures], f: fn(&Figures) -> f64| {
            let mut x: Vec<f64> = v.iter().map(f).collect();
            pct(&mut x, 0.5)
        };
        let prefix = if mode == "multi_thread" {
            ""
        } else {
            "current_thread_"
        };
        let (p50, raw_p50) = (med(&bus_paced, |f| f.p50), med(&raw_paced, |f| f.p50));
        let figures = [
            ("p50_us", p50),
            ("p99_us", med(&bus_paced, |f| f.p99)),
            ("raw_p50_us", raw_p50),
            ("raw_p99_us", med(&raw_paced, |f| f.p99)),
            ("msgs_per_s", bus_burst.msgs_per_s),
            ("raw_msgs_per_s", raw_burst.msgs_per_s),
            ("burst_p50_us", bus_burst.p50),
            ("raw_burst_p50_us", raw_burst.p50),
        ];
        eprintln!("{mode}:");
        for (k, v) in figures {
            eprintln!("  {k:>18} {v:12.2}");
            out.insert(format!("{prefix}{k}"), json!((v * 100.0).round() / 100.0));
        }
        let ratio = p50 / raw_p50;
        eprintln!("  {:>18} {ratio:12.3}", "p50 / raw_p50");
        out.insert(
            format!("{prefix}ratio_p50"),
            json!((ratio * 1000.0).round() / 1000.0),
        );
        out.insert(format!("{prefix}burst_dropped"), json!(bus_burst.dropped));
        out.insert(
            format!("{prefix}raw_burst_dropped"),
            json!(raw_burst.dropped),
        );
    }
    out.insert("runtime".into(), json!("multi_thread (unprefixed figures)"));
    out.insert("paced_hz".into(), json!(1000));
    out.insert("message".into(), json!("NavState"));
    println!("{}", serde_json::Value::Object(out));
}
