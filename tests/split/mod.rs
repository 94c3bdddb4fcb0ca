//! Helpers for tests that run a deployment split across `aquachat` processes.
//! (Included by tests/distributed.rs, beside `common`.)
#![allow(dead_code)]

use std::path::{Path, PathBuf};
use std::process::{Child, Command, Stdio};
use std::sync::{Arc, Mutex};
use std::time::{Duration, Instant};

use aquachat_zenoh::zenoh;
use serde_json::Value;

pub const HELIX: &str = "Inspect the entire net cage using a spiral method at a 3-meter distance";

/// A scratch directory, removed at the end of the test.
pub struct Scratch(pub PathBuf);

impl Scratch {
    pub fn new(name: &str) -> Self {
        let dir = std::env::temp_dir().join(format!("aquachat-{name}-{}", std::process::id()));
        let _ = std::fs::remove_dir_all(&dir);
        std::fs::create_dir_all(&dir).expect("scratch directory");
        Scratch(dir)
    }
}

impl Drop for Scratch {
    fn drop(&mut self) {
        let _ = std::fs::remove_dir_all(&self.0);
    }
}

/// A free TCP port on loopback (tests run side by side, each on its own port).
pub fn free_port() -> u16 {
    let listener = std::net::TcpListener::bind("127.0.0.1:0").expect("bind");
    listener.local_addr().expect("address").port()
}

/// `config/<file>` copied into `dir` with the vehicle's endpoint moved to `port`.
pub fn deployment(dir: &Path, file: &str, port: u16) -> PathBuf {
    let text = std::fs::read_to_string(
        Path::new(env!("CARGO_MANIFEST_DIR"))
            .join("config")
            .join(file),
    )
    .expect("deployment file");
    let text = text
        .replace("127.0.0.1:7448", &format!("127.0.0.1:{port}"))
        .replace("127.0.0.1:7449", &format!("127.0.0.1:{port}"));
    let path = dir.join(file);
    std::fs::write(&path, text).expect("write deployment");
    path
}

/// One `aquachat run` process; killed if the test ends first.
pub struct Proc {
    pub child: Child,
    pub log: PathBuf,
}

impl Proc {
    /// `aquachat run <dep> [--host host] args`, its clock `factor` times real time.
    pub fn run(
        dep: &Path,
        host: Option<&str>,
        factor: f64,
        args: &[&str],
        env: &[(&str, &str)],
    ) -> Proc {
        let name = host.unwrap_or("all");
        let log = dep.with_file_name(format!("{name}-{}.log", unique()));
        let mut cmd = crate::common::aquachat();
        cmd.arg("run").arg(dep);
        if let Some(h) = host {
            cmd.args(["--host", h]);
        }
        // These tests are of the link, not of the camera: the probability model keeps their
        // missions short (from images, the helix at 3 m is flown twice, the second time
        // closer) on the wall clock they run on.
        cmd.args(args)
            .env("AQUACHAT_PERCEPTION__DETECTOR", "model")
            .env("AQUACHAT_CLOCK__FACTOR", factor.to_string())
            .env("RUST_LOG", "info")
            .stdin(Stdio::null())
            .stdout(Stdio::piped())
            .stderr(std::fs::File::create(&log).expect("log file"));
        for (k, v) in env {
            cmd.env(k, v);
        }
        Proc {
            child: cmd.spawn().expect("aquachat starts"),
            log,
        }
    }

    /// Waits for the process to end: its exit code and what it printed on stdout.
    pub fn finish(mut self, timeout: Duration) -> (i32, String) {
        let started = Instant::now();
        loop {
            match self.child.try_wait() {
                Ok(Some(status)) => {
                    let mut out = String::new();
                    if let Some(mut s) = self.child.stdout.take() {
                        let _ = std::io::Read::read_to_string(&mut s, &mut out);
                    }
                    return (status.code().unwrap_or(-1), out);
                }
                Ok(None) if started.elapsed() < timeout => {
                    std::thread::sleep(Duration::from_millis(50))
                }
                _ => {
                    let _ = self.child.kill();
                    panic!(
                        "`aquachat run` did not finish within {timeout:?}; its log:\n{}",
                        self.log_tail()
                    );
                }
            }
        }
    }

    /// Asks the process to stop, as an operator's Ctrl-C or a service manager would.
    pub fn terminate(&self) {
        let status = Command::new("kill")
            .args(["-TERM", &self.child.id().to_string()])
            .status()
            .expect("kill");
        assert!(status.success());
    }

    /// Waits until the process's log says `text` (its bridge is up, say).
    pub fn wait_log(&self, text: &str, timeout: Duration) {
        let started = Instant::now();
        while started.elapsed() < timeout {
            if std::fs::read_to_string(&self.log).is_ok_and(|l| l.contains(text)) {
                return;
            }
            std::thread::sleep(Duration::from_millis(50));
        }
        panic!(
            "`{text}` not in the log within {timeout:?}:\n{}",
            self.log_tail()
        );
    }

    pub fn log_tail(&self) -> String {
        let text = std::fs::read_to_string(&self.log).unwrap_or_default();
        let lines: Vec<&str> = text.lines().collect();
        lines[lines.len().saturating_sub(40)..].join("\n")
    }
}

impl Drop for Proc {
    fn drop(&mut self) {
        let _ = self.child.kill();
        let _ = self.child.wait();
    }
}

fn unique() -> u64 {
    use std::sync::atomic::{AtomicU64, Ordering};
    static N: AtomicU64 = AtomicU64::new(0);
    N.fetch_add(1, Ordering::Relaxed)
}

/// The JSON object on the last line of `out`.
pub fn last_json(out: &str) -> Value {
    let line = out
        .lines()
        .rev()
        .find(|l| l.starts_with('{'))
        .unwrap_or_else(|| panic!("no JSON in:\n{out}"));
    serde_json::from_str(line).unwrap_or_else(|e| panic!("not JSON ({e}): {line}"))
}

/// What a Zenoh client attached to the vehicle's endpoint saw on one key: each sample's
/// arrival time and JSON payload.
#[derive(Clone, Default)]
pub struct Seen(pub Arc<Mutex<Vec<(Instant, Value)>>>);

impl Seen {
    pub fn all(&self) -> Vec<(Instant, Value)> {
        self.0.lock().map(|v| v.clone()).unwrap_or_default()
    }

    /// Waits until `pred` holds for some sample; returns its time.
    pub fn wait_for(&self, timeout: Duration, pred: impl Fn(&Value) -> bool) -> Option<Instant> {
        self.wait_after(None, timeout, pred)
    }

    /// The same, for samples that arrived after `since`.
    pub fn wait_since(
        &self,
        since: Instant,
        timeout: Duration,
        pred: impl Fn(&Value) -> bool,
    ) -> Option<Instant> {
        self.wait_after(Some(since), timeout, pred)
    }

    fn wait_after(
        &self,
        since: Option<Instant>,
        timeout: Duration,
        pred: impl Fn(&Value) -> bool,
    ) -> Option<Instant> {
        let started = Instant::now();
        while started.elapsed() < timeout {
            let found = self
                .all()
                .into_iter()
                .find(|(t, v)| since.is_none_or(|s| *t > s) && pred(v));
            if let Some((t, _)) = found {
                return Some(t);
            }
            std::thread::sleep(Duration::from_millis(20));
        }
        None
    }
}

/// A Zenoh session of the test's own, connected to `endpoint`.
pub async fn observer(endpoint: &str, extra: serde_json::Value) -> zenoh::Session {
    let mut config = serde_json::json!({
        "mode": "client",
        "connect": { "endpoints": [endpoint], "timeout_ms": 30000, "exit_on_failure": true },
        "scouting": { "multicast": { "enabled": false } },
    });
    if let (Some(c), Some(e)) = (config.as_object_mut(), extra.as_object()) {
        for (k, v) in e {
            c.insert(k.clone(), v.clone());
        }
    }
    let config = zenoh::Config::from_json5(&config.to_string()).expect("observer config");
    zenoh::open(config).await.expect("observer session")
}

/// Records every sample on `key` into a [`Seen`].
pub async fn watch(session: &zenoh::Session, key: &str) -> (Seen, zenoh::pubsub::Subscriber<()>) {
    let seen = Seen::default();
    let into = seen.clone();
    let sub = session
        .declare_subscriber(key.to_string())
        .callback(move |sample| {
            if let Ok(v) = serde_json::from_slice::<Value>(&sample.payload().to_bytes())
                && let Ok(mut all) = into.0.lock()
            {
                all.push((Instant::now(), v));
            }
        })
        .await
        .expect("subscriber");
    (seen, sub)
}
