//! Across processes: one-way latency of a `nav/state` message from the bus of one process,
//! through the Zenoh bridge over loopback TCP, to a subscriber on the bus of another, at
//! 10 Hz, 100 Hz and back to back; and in the same run, between the same two processes and
//! over the same Zenoh link, a bare Zenoh publisher/subscriber pair at 100 Hz sending the same
//! JSON with the same QoS, read as Zenoh's z_sub reads (what an application would do by
//! hand). Run:
//! `cargo bench --bench zenoh`. The last line is one JSON object.
//!
//! The bench runs itself a second time as the receiving process. Both read the same system
//! clock, so a one-way delay is the receiver's time minus the sender's stamp.

use std::io::{BufRead, BufReader};
use std::process::{Command, Stdio};
use std::sync::{Arc, Mutex};
use std::time::{Duration, SystemTime, UNIX_EPOCH};

use aquachat_runtime::msg::NavState;
use aquachat_runtime::topics::NAV_STATE;
use aquachat_runtime::{
    Actor, ActorError, ActorInit, Bus, ConfigError, Context, Deployment, Ports, Registry,
    async_trait, prepare,
};
use aquachat_zenoh::zenoh::bytes::Encoding;
use aquachat_zenoh::zenoh::qos::{CongestionControl, Priority};
use aquachat_zenoh::{Bridge, BridgePlan};
use serde_json::{Value, json};

const RAW_KEY: &str = "bench/raw/nav";
const RAW_CALLBACK_KEY: &str = "bench/raw-callback/nav";
const SLOW: usize = 60; // at 10 Hz
const PACED: usize = 600; // at 100 Hz, each way
const BURST: usize = 20_000;
// Phases, carried in position.x.
const WARMUP: f64 = 0.0;
const HZ10: f64 = 1.0;
const HZ100: f64 = 2.0;
const BURSTING: f64 = 3.0;
const DONE: f64 = 9.0;

fn unix_s() -> f64 {
    SystemTime::now()
        .duration_since(UNIX_EPOCH)
        .map(|d| d.as_secs_f64())
        .unwrap_or(0.0)
}

fn nav(phase: f64) -> NavState {
    let mut n = NavState {
        stamp_s: unix_s(),
        ..NavState::default()
    };
    n.position.x = phase;
    n
}

/// Declares the ports the bridge plans from; the bench drives the bus itself.
struct Port {
    output: bool,
}

#[async_trait]
impl Actor for Port {
    fn ports(&self) -> Ports {
        if self.output {
            Ports::new().output(&NAV_STATE)
        } else {
            Ports::new().input(&NAV_STATE)
        }
    }
    async fn run(&mut self, ctx: &Context) -> Result<(), ActorError> {
        ctx.shutdown_requested().await;
        Ok(())
    }
}

fn bridge_plan(host: &str, port: u16) -> BridgePlan {
    let text = format!(
        r#"
[deployment]
name = "bench"
vehicle = "rov1"
[clock]
mode = "wall"
[world]
base = {{ x = 0.0, y = 0.0 }}
[limits]
max_depth_m = 20.0
min_standoff_m = 0.5
[hosts.sender]
connect = ["tcp/127.0.0.1:{port}"]
connect_timeout_s = 10.0
[hosts.receiver]
listen = ["tcp/127.0.0.1:{port}"]
[actors]
tx = {{ kind = "tx", host = "sender" }}
rx = {{ kind = "rx", host = "receiver" }}
"#
    );
    let deployment = Deployment::from_toml_str(&text).expect("bench deployment");
    let mut registry = Registry::new();
    registry.add_actor(
        "tx",
        "bench",
        |_: &ActorInit<'_>| -> Result<Box<dyn Actor>, ConfigError> {
            Ok(Box::new(Port { output: true }))
        },
    );
    registry.add_actor(
        "rx",
        "bench",
        |_: &ActorInit<'_>| -> Result<Box<dyn Actor>, ConfigError> {
            Ok(Box::new(Port { output: false }))
        },
    );
    let prepared = prepare(&registry, &deployment, Some(host)).expect("bench wiring");
    BridgePlan::for_host(&deployment, &prepared.graph, host)
        .expect("bench hosts")
        .expect("two hosts")
}

fn runtime() -> tokio::runtime::Runtime {
    tokio::runtime::Builder::new_multi_thread()
        .enable_all()
        .build()
        .expect("tokio runtime")
}

/// The receiving process: records (phase, delay µs, arrival s) of every message, through the
/// bridge and raw, and prints them as one JSON line when the sender says it is done.
fn receiver(port: u16) {
    let rt = runtime();
    rt.block_on(async {
        let bus = Bus::new();
        let clock = aquachat_runtime::Clock::wall(1.0);
        let mut sub = bus.subscribe(&NAV_STATE).expect("subscribe");
        let bridge = Bridge::start(bridge_plan("receiver", port), &bus, &clock, false)
            .await
            .expect("receiver bridge");
        let raw: Arc<Mutex<Vec<(f64, f64)>>> = Arc::default();
        let into = raw.clone();
        // Zenoh's own z_sub: the default handler, read by a task with `recv_async`, as an
        // application (or an actor) reads it.
        let raw_sub = bridge
            .session()
            .declare_subscriber(RAW_KEY)
            .await
            .expect("raw subscriber");
        // And the lowest floor there is: the measurement taken inside Zenoh's callback, with
        // no task to wake.
        let callback: Arc<Mutex<Vec<(f64, f64)>>> = Arc::default();
        let into_cb = callback.clone();
        let _raw_callback_sub = bridge
            .session()
            .declare_subscriber(RAW_CALLBACK_KEY)
            .callback(move |sample| {
                let now = unix_s();
                if let Ok(n) = serde_json::from_slice::<NavState>(&sample.payload().to_bytes())
                    && let Ok(mut v) = into_cb.lock()
                {
                    v.push(((now - n.stamp_s) * 1e6, now));
                }
            })
            .await
            .expect("raw callback subscriber");
        let raw_task = tokio::spawn(async move {
            while let Ok(sample) = raw_sub.recv_async().await {
                let now = unix_s();
                if let Ok(n) = serde_json::from_slice::<NavState>(&sample.payload().to_bytes())
                    && let Ok(mut v) = into.lock()
                {
                    v.push(((now - n.stamp_s) * 1e6, now));
                }
            }
        });
        bridge.announcer().announce().await;
        println!("ready");
        let mut bridged: Vec<(f64, f64, f64)> = Vec::new();
        while let Some(n) = sub.recv().await {
            let now = unix_s();
            if n.position.x == DONE {
                break;
            }
            bridged.push((n.position.x, (now - n.stamp_s) * 1e6, now));
        }
        raw_task.abort();
        let raw = raw.lock().map(|v| v.clone()).unwrap_or_default();
        let callback = callback.lock().map(|v| v.clone()).unwrap_or_default();
        println!(
            "{}",
            json!({ "bridged": bridged, "raw": raw, "raw_callback": callback })
        );
        bridge.close().await;
    });
}

fn pct(v: &mut [f64], p: f64) -> f64 {
    v.sort_by(f64::total_cmp);
    if v.is_empty() {
        return f64::NAN;
    }
    v[((v.len() - 1) as f64 * p).round() as usize]
}

fn main() {
    let args: Vec<String> = std::env::args().collect();
    if let Some(i) = args.iter().position(|a| a == "--receiver") {
        let port = args
            .get(i + 1)
            .and_then(|p| p.parse().ok())
            .expect("--receiver PORT");
        receiver(port);
        return;
    }
    let port = std::net::TcpListener::bind("127.0.0.1:0")
        .and_then(|l| l.local_addr())
        .map(|a| a.port())
        .expect("free port");
    let exe = std::env::current_exe().expect("bench binary");
    let mut child = Command::new(exe)
        .args(["--receiver", &port.to_string()])
        .stdout(Stdio::piped())
        .spawn()
        .expect("receiver process");
    let mut lines = BufReader::new(child.stdout.take().expect("stdout")).lines();
    let ready = lines.next().and_then(Result::ok);
    assert_eq!(ready.as_deref(), Some("ready"), "receiver did not start");

    let rt = runtime();
    let sent_burst = rt.block_on(async {
        let bus = Bus::new();
        let clock = aquachat_runtime::Clock::wall(1.0);
        let bridge = Bridge::start(bridge_plan("sender", port), &bus, &clock, true)
            .await
            .expect("sender bridge");
        bridge.announcer().announce().await;
        let tx = bus.publisher(&NAV_STATE).expect("publisher");
        let raw = bridge
            .session()
            .declare_publisher(RAW_KEY)
            .encoding(Encoding::APPLICATION_JSON)
            .congestion_control(CongestionControl::Drop)
            .priority(Priority::RealTime)
            .express(true)
            .await
            .expect("raw publisher");
        let raw_callback = bridge
            .session()
            .declare_publisher(RAW_CALLBACK_KEY)
            .encoding(Encoding::APPLICATION_JSON)
            .congestion_control(CongestionControl::Drop)
            .priority(Priority::RealTime)
            .express(true)
            .await
            .expect("raw callback publisher");
        let paced = |hz: f64| {
            let mut t = tokio::time::interval(Duration::from_secs_f64(1.0 / hz));
            t.set_missed_tick_behavior(tokio::time::MissedTickBehavior::Delay);
            t
        };
        let mut tick = paced(100.0);
        for _ in 0..100 {
            tick.tick().await;
            tx.publish(nav(WARMUP));
        }
        let mut tick = paced(10.0);
        for _ in 0..SLOW {
            tick.tick().await;
            tx.publish(nav(HZ10));
        }
        // The bridge and the bare pairs take turns, message by message, so all see the same
        // machine at the same moments.
        let mut tick = paced(300.0);
        for i in 0..3 * PACED {
            tick.tick().await;
            match i % 3 {
                0 => tx.publish(nav(HZ100)),
                1 => {
                    let body = serde_json::to_vec(&nav(HZ100)).expect("json");
                    raw.put(body).await.expect("raw put");
                }
                _ => {
                    let body = serde_json::to_vec(&nav(HZ100)).expect("json");
                    raw_callback.put(body).await.expect("raw put");
                }
            }
        }
        tokio::time::sleep(Duration::from_millis(200)).await;
        // Back to back: as fast as the sender can go while the bridge's task keeps up with
        // the local bus (nav/state drops the oldest messages of a subscriber 32 behind).
        // On a worker thread, where a yield lets the bridge's task run.
        let burst_tx = tx.clone();
        let burst = tokio::spawn(async move {
            for _ in 0..BURST {
                burst_tx.publish(nav(BURSTING));
                tokio::task::yield_now().await;
            }
        });
        let _ = burst.await;
        tokio::time::sleep(Duration::from_millis(500)).await;
        for _ in 0..20 {
            tx.publish(nav(DONE));
            tokio::time::sleep(Duration::from_millis(50)).await;
        }
        bridge.close().await;
        BURST
    });
    let report = lines
        .map_while(Result::ok)
        .find(|l| l.starts_with('{'))
        .expect("receiver report");
    let _ = child.wait();
    let report: Value = serde_json::from_str(&report).expect("report JSON");
    let bridged: Vec<(f64, f64, f64)> =
        serde_json::from_value(report["bridged"].clone()).expect("bridged");
    let mut raw: Vec<f64> = serde_json::from_value::<Vec<(f64, f64)>>(report["raw"].clone())
        .expect("raw")
        .into_iter()
        .map(|(d, _)| d)
        .collect();
    let mut raw_callback: Vec<f64> =
        serde_json::from_value::<Vec<(f64, f64)>>(report["raw_callback"].clone())
            .expect("raw callback")
            .into_iter()
            .map(|(d, _)| d)
            .collect();
    let phase = |p: f64| -> Vec<f64> {
        bridged
            .iter()
            .filter(|(ph, _, _)| *ph == p)
            .map(|(_, d, _)| *d)
            .collect()
    };
    let (mut slow, mut fast, mut burst) = (phase(HZ10), phase(HZ100), phase(BURSTING));
    // From the first burst message's send (its arrival less its delay) to the last arrival.
    let burst_msgs: Vec<&(f64, f64, f64)> = bridged
        .iter()
        .filter(|(ph, _, _)| *ph == BURSTING)
        .collect();
    let burst_span = match (burst_msgs.first(), burst_msgs.last()) {
        (Some((_, delay, first)), Some((_, _, last))) => (last - (first - delay * 1e-6)).max(1e-9),
        _ => f64::NAN,
    };
    let received = burst.len();
    let figures = json!({
        "p50_us_10hz": pct(&mut slow, 0.5),
        "p99_us_10hz": pct(&mut slow, 0.99),
        "p50_us_100hz": pct(&mut fast, 0.5),
        "p99_us_100hz": pct(&mut fast, 0.99),
        "raw_p50_us_100hz": pct(&mut raw, 0.5),
        "raw_p99_us_100hz": pct(&mut raw, 0.99),
        "raw_callback_p50_us_100hz": pct(&mut raw_callback, 0.5),
        "raw_callback_p99_us_100hz": pct(&mut raw_callback, 0.99),
        "p50_us_burst": pct(&mut burst, 0.5),
        "p99_us_burst": pct(&mut burst, 0.99),
        "msgs_per_s": received as f64 / burst_span,
        "burst_sent": sent_burst,
        "burst_received": received,
        "samples_10hz": slow.len(),
        "samples_100hz": fast.len(),
        "raw_samples_100hz": raw.len(),
    });
    let ratio = figures["p50_us_100hz"].as_f64().unwrap_or(f64::NAN)
        / figures["raw_p50_us_100hz"].as_f64().unwrap_or(f64::NAN);
    eprintln!(
        "bridged p50 {:.0} us at 100 Hz vs bare Zenoh {:.0} us (ratio {ratio:.2}); 10 Hz p50 {:.0} us; burst {} of {} at {:.0} msgs/s",
        figures["p50_us_100hz"].as_f64().unwrap_or(f64::NAN),
        figures["raw_p50_us_100hz"].as_f64().unwrap_or(f64::NAN),
        figures["p50_us_10hz"].as_f64().unwrap_or(f64::NAN),
        received,
        sent_burst,
        figures["msgs_per_s"].as_f64().unwrap_or(f64::NAN),
    );
    let mut figures = figures;
    figures["ratio_100hz"] = json!(ratio);
    figures["ratio_100hz_vs_callback"] = json!(
        figures["p50_us_100hz"].as_f64().unwrap_or(f64::NAN)
            / figures["raw_callback_p50_us_100hz"]
                .as_f64()
                .unwrap_or(f64::NAN)
    );
    println!("{figures}");
}
