//! Who else is there: each host holds a Zenoh liveliness token, and watches the others'.
//!
//! A token disappears when its host closes its session, or when Zenoh's link lease runs out
//! (a cut tether: `lease_ms` in `[hosts.<name>]`). Each change becomes a [`LinkEvent`] on
//! `system/link` (the failsafe actor acts on it) and a [`SystemEventKind::Link`] on
//! `system/events` (consoles and logs show it).

use std::collections::BTreeSet;

use aquachat_runtime::msg::{LinkEvent, SystemEvent, SystemEventKind};
use aquachat_runtime::topics::{SYSTEM_EVENTS, SYSTEM_LINK};
use aquachat_runtime::{Bus, Clock};
use tokio::sync::watch;
use tokio::task::JoinHandle;
use zenoh::Session;
use zenoh::liveliness::LivelinessToken;
use zenoh::sample::SampleKind;

use crate::bridge::BridgeError;
use crate::keys::Keys;

/// This host's token and the watch on the others.
pub struct LinkWatch {
    _token: LivelinessToken,
    task: JoinHandle<()>,
    up: watch::Receiver<BTreeSet<String>>,
}

impl LinkWatch {
    /// Declares this host's token and starts watching `peers`.
    pub async fn start(
        session: &Session,
        bus: &Bus,
        clock: &Clock,
        keys: &Keys,
        host: &str,
        peers: &[String],
    ) -> Result<Self, BridgeError> {
        let token_key = keys.host(host);
        let token = session
            .liveliness()
            .declare_token(token_key.clone())
            .await
            .map_err(|e| BridgeError::Declare {
                what: "liveliness token",
                key: token_key,
                reason: e.to_string(),
            })?;
        let watch_key = keys.hosts();
        let watcher = session
            .liveliness()
            .declare_subscriber(watch_key.clone())
            .history(true)
            .await
            .map_err(|e| BridgeError::Declare {
                what: "liveliness subscriber",
                key: watch_key,
                reason: e.to_string(),
            })?;
        let links = bus.publisher(&SYSTEM_LINK)?;
        let events = bus.publisher(&SYSTEM_EVENTS)?;
        let (seen, up) = watch::channel(BTreeSet::new());
        let keys = keys.clone();
        let host = host.to_string();
        let peers: BTreeSet<String> = peers.iter().cloned().collect();
        let clock = clock.clone();
        let task = tokio::spawn(async move {
            while let Ok(sample) = watcher.recv_async().await {
                let Some(peer) = keys.host_of(sample.key_expr().as_str()) else {
                    continue;
                };
                if peer == host {
                    continue;
                }
                if !peers.contains(peer) {
                    tracing::warn!(%peer, "a host this deployment does not name joined the Zenoh network");
                }
                let is_up = sample.kind() == SampleKind::Put;
                let changed = seen.send_if_modified(|s| {
                    if is_up {
                        s.insert(peer.to_string())
                    } else {
                        s.remove(peer)
                    }
                });
                if !changed {
                    continue;
                }
                if is_up {
                    tracing::info!(%host, %peer, "host reachable");
                } else {
                    tracing::warn!(%host, %peer, "host lost (closed its session, or its link lease ran out)");
                }
                let now = clock.now_s();
                links.publish(LinkEvent {
                    stamp_s: now,
                    peer: peer.to_string(),
                    up: is_up,
                });
                events.publish(SystemEvent {
                    stamp_s: now,
                    kind: SystemEventKind::Link {
                        host: host.clone(),
                        peer: peer.to_string(),
                        up: is_up,
                    },
                });
            }
        });
        Ok(Self {
            _token: token,
            task,
            up,
        })
    }

    /// The other hosts reachable now.
    pub fn up(&self) -> Vec<String> {
        self.up.borrow().iter().cloned().collect()
    }

    /// Waits until every one of `peers` is reachable (their tokens are declared after their
    /// subscriptions, on the same ordered link: once a token is seen, so are they).
    pub async fn all_up(&self, peers: &[String]) {
        let mut up = self.up.clone();
        // The sender lives as long as the watch task; if that ends, nobody comes.
        let _ = up.wait_for(|s| peers.iter().all(|p| s.contains(p))).await;
    }

    /// Stops watching (the token goes with the session).
    pub fn stop(&self) {
        self.task.abort();
    }
}
