//! The recorder and the reader together: what is published is read back, in order, with its
//! publish time, from a finished file and from one cut short.

use std::time::Duration;

use aquachat_runtime::msg::{NavState, Position};
use aquachat_runtime::topics::{MISSION_EVENT, NAV_STATE, SIM_TRUTH};
use aquachat_runtime::{Bus, Clock, Site};

use crate::{RecordOptions, Recorder, Recording};

fn temp_file(name: &str) -> std::path::PathBuf {
    std::env::temp_dir()
        .join(format!("aquachat-record-unit-{}", std::process::id()))
        .join(name)
}

fn site() -> Site {
    aquachat_runtime::Deployment::from_toml_str(crate::config::tests::BASE)
        .map(|d| (*d.site).clone())
        .expect("a site")
}

fn nav(x: f64) -> NavState {
    NavState {
        stamp_s: x,
        position: Position::new(x, 0.0, 2.0),
        ..NavState::default()
    }
}

/// Records `n` navigation fixes, one per 0.1 s of simulated time, on a fresh bus.
fn record(path: &std::path::Path, n: usize, options: RecordOptions) -> crate::RecordStats {
    let spread = options.flush_every.is_zero();
    let bus = Bus::new();
    let clock = Clock::sim();
    let topics = [NAV_STATE.spec(), SIM_TRUTH.spec(), MISSION_EVENT.spec()];
    let recorder = Recorder::start(path, &bus, &clock, &topics, &site(), options).expect("starts");
    let publisher = bus.publisher(&NAV_STATE).expect("a publisher");
    let Clock::Sim(sched) = &clock else {
        unreachable!("a sim clock")
    };
    let rt = tokio::runtime::Builder::new_current_thread()
        .enable_all()
        .build()
        .expect("a runtime");
    let c = clock.clone();
    rt.block_on(sched.gate(async move {
        for i in 0..n {
            publisher.publish(nav(i as f64));
            c.sleep(Duration::from_millis(100)).await;
            if spread && i % 25 == 24 {
                // Real time, longer than the writer's drain period: a new batch, a new chunk.
                std::thread::sleep(Duration::from_millis(12));
            }
        }
    }));
    recorder.close().expect("finishes")
}

#[test]
fn what_is_published_is_read_back_in_order_with_its_publish_time() {
    let path = temp_file("round-trip.mcap");
    let stats = record(&path, 50, RecordOptions::default());
    // Each fix, its pose and the vehicle's frame; the site's frames and its pens.
    assert_eq!(stats.messages, 50 * 3 + 2);
    let read = Recording::read(&path).expect("reads");
    assert_eq!(read.truncated, None);
    assert_eq!(read.about["clock"], "sim");
    assert_eq!(read.counts().get("nav/state"), Some(&50));
    assert_eq!(
        read.counts().get("sim/truth"),
        None,
        "nothing published there"
    );
    for (i, m) in read.messages.iter().enumerate() {
        assert_eq!(m.type_name, "NavState");
        assert_eq!(m.log_ns, i as u64 * 100_000_000);
        let fix: NavState = serde_json::from_slice(&m.json).expect("a NavState");
        assert_eq!(fix, nav(i as f64));
    }
    let _ = std::fs::remove_file(&path);
}

#[test]
fn a_file_cut_short_is_read_up_to_the_cut() {
    let path = temp_file("cut.mcap");
    // A chunk per batch of 25 messages, as a slow run flushing each second would have many.
    let every_message = RecordOptions {
        flush_every: Duration::ZERO,
        ..RecordOptions::default()
    };
    record(&path, 500, every_message);
    let bytes = std::fs::read(&path).expect("written");
    let cut = Recording::from_bytes(&bytes[..bytes.len() / 3]).expect("still opens");
    assert!(cut.truncated.is_some());
    let n = cut.messages.len();
    assert!(n > 10 && n < 500, "{n} messages before the cut");
    // What is read is the start of the run, whole, and nothing after the cut is made up.
    for (i, m) in cut.messages.iter().enumerate() {
        let fix: NavState = serde_json::from_slice(&m.json).expect("a NavState");
        assert_eq!(fix, nav(i as f64));
    }
    let _ = std::fs::remove_file(&path);
}

#[test]
fn a_file_that_cannot_be_made_is_named() {
    let err = Recorder::start(
        std::path::Path::new("/proc/no-such-dir/x.mcap"),
        &Bus::new(),
        &Clock::sim(),
        &[MISSION_EVENT.spec()],
        &site(),
        RecordOptions::default(),
    )
    .err()
    .expect("cannot be created");
    assert!(
        err.to_string().contains("/proc/no-such-dir/x.mcap"),
        "{err}"
    );
}

#[test]
fn each_channel_carries_its_types_schema() {
    let schema = MISSION_EVENT.spec().json_schema();
    assert_eq!(schema["title"], "MissionEvent");
    assert!(schema["properties"]["kind"].is_object(), "{schema}");
}
