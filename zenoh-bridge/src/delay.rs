//! One-way delay of bridged messages. Each message carries, as its Zenoh attachment, the
//! sender's Unix time and host name; the receiver subtracts. Both hosts stamp with the wall
//! clock (unscaled, whatever the deployment's clock factor), so the figure is only as good as
//! the hosts' clock sync (NTP or PTP on real vehicles; exact on one machine).

use std::collections::BTreeMap;
use std::sync::Mutex;
use std::time::{SystemTime, UNIX_EPOCH};

use serde::Serialize;

/// Unix time now, s.
pub fn unix_now_s() -> f64 {
    SystemTime::now()
        .duration_since(UNIX_EPOCH)
        .map(|d| d.as_secs_f64())
        .unwrap_or(0.0)
}

/// The attachment of a message sent now by `host`.
pub fn stamp(host: &str) -> Vec<u8> {
    let mut out = Vec::with_capacity(8 + host.len());
    out.extend_from_slice(&unix_now_s().to_le_bytes());
    out.extend_from_slice(host.as_bytes());
    out
}

/// Sender and send time of an attachment made by [`stamp`].
pub fn read_stamp(bytes: &[u8]) -> Option<(&str, f64)> {
    let (t, host) = bytes.split_at_checked(8)?;
    let t = f64::from_le_bytes(t.try_into().ok()?);
    Some((std::str::from_utf8(host).ok()?, t))
}

/// Delays seen from one host.
#[derive(Debug, Clone, Default, PartialEq, Serialize)]
pub struct DelayFigures {
    /// Messages measured.
    pub samples: u64,
    /// Median one-way delay, ms.
    pub p50_ms: f64,
    /// 99th percentile, ms.
    pub p99_ms: f64,
    /// Largest, ms.
    pub max_ms: f64,
}

/// The most recent delays kept per sender (the percentiles describe these).
const WINDOW: usize = 20_000;

#[derive(Default)]
struct Series {
    samples: u64,
    max_ms: f64,
    recent: Vec<f64>,
    next: usize,
}

/// Delays by sending host: only the deployment's own hosts count (a stamp is outside data;
/// any Zenoh client could name a new host in each message).
#[derive(Default)]
pub struct DelayStats {
    by_host: Mutex<BTreeMap<String, Series>>,
}

impl DelayStats {
    /// Statistics for these hosts only.
    pub fn for_hosts(hosts: &[String]) -> Self {
        Self {
            by_host: Mutex::new(
                hosts
                    .iter()
                    .map(|h| (h.clone(), Series::default()))
                    .collect(),
            ),
        }
    }

    /// Records the delay of a message with attachment `stamp`, received now.
    pub fn record(&self, attachment: &[u8]) {
        let Some((host, sent)) = read_stamp(attachment) else {
            return;
        };
        let ms = (unix_now_s() - sent) * 1e3;
        if !ms.is_finite() {
            return;
        }
        let Ok(mut map) = self.by_host.lock() else {
            return;
        };
        let Some(s) = map.get_mut(host) else {
            return;
        };
        s.samples += 1;
        s.max_ms = s.max_ms.max(ms);
        if s.recent.len() < WINDOW {
            s.recent.push(ms);
        } else {
            s.recent[s.next] = ms;
            s.next = (s.next + 1) % WINDOW;
        }
    }

    /// Figures per sending host.
    pub fn figures(&self) -> BTreeMap<String, DelayFigures> {
        let Ok(map) = self.by_host.lock() else {
            return BTreeMap::new();
        };
        map.iter()
            .filter(|(_, s)| s.samples > 0)
            .map(|(host, s)| {
                let mut v = s.recent.clone();
                v.sort_by(f64::total_cmp);
                let at = |q: f64| {
                    if v.is_empty() {
                        0.0
                    } else {
                        v[((v.len() - 1) as f64 * q).round() as usize]
                    }
                };
                (
                    host.clone(),
                    DelayFigures {
                        samples: s.samples,
                        p50_ms: at(0.5),
                        p99_ms: at(0.99),
                        max_ms: s.max_ms,
                    },
                )
            })
            .collect()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn stamps_round_trip() {
        let s = stamp("vehicle");
        let (host, t) = read_stamp(&s).unwrap();
        assert_eq!(host, "vehicle");
        assert!((unix_now_s() - t).abs() < 5.0);
        assert!(read_stamp(&[1, 2, 3]).is_none());
    }

    #[test]
    fn figures_per_host() {
        let stats = DelayStats::for_hosts(&["topside".into(), "vehicle".into(), "logger".into()]);
        let mut old = 10.0f64.to_le_bytes().to_vec();
        old.extend_from_slice(b"topside");
        stats.record(&old);
        stats.record(&stamp("vehicle"));
        stats.record(&stamp("a-stranger"));
        stats.record(&[0; 3]);
        let f = stats.figures();
        assert_eq!(
            f.len(),
            2,
            "no stranger, and no host that sent nothing: {f:?}"
        );
        assert_eq!(f["vehicle"].samples, 1);
        assert!(f["vehicle"].p50_ms < 1000.0);
        assert!(
            f["topside"].max_ms > 1e9,
            "a stamp from 1970 is a huge delay"
        );
    }
}
