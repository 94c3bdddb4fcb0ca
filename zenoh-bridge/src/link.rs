//! Who else is there: each host holds a Zenoh liveliness token, and watches the others'.
//!
//! A token disappears when its host closes its session, or when Zenoh's link lease runs out
//! (a cut tether: `lease_ms` in `[hosts.<name>]`). Each change becomes a [`LinkEvent`] on
//! `system/link` (the failsafe actor acts on it) and a [`SystemEventKind::Link`] on
//! `system/events` (consoles and logs show it).

use std::collections::{BTreeMap, BTreeSet};
use std::sync::{Arc, Mutex};

use aquachat_runtime::msg::{LinkEvent, SystemEvent, SystemEventKind};
use aquachat_runtime::topics::{SYSTEM_EVENTS, SYSTEM_LINK};
use aquachat_runtime::{Bus, Clock, Publisher};
use tokio::sync::watch;
use zenoh::Session;
use zenoh::liveliness::LivelinessToken;
use zenoh::pubsub::Subscriber;
use zenoh::sample::{Sample, SampleKind};

use crate::bridge::BridgeError;
use crate::keys::Keys;

/// This host's token and the watch on the others.
pub struct LinkWatch {
    announcer: Announcer,
    watcher: Mutex<Option<Subscriber<()>>>,
    up: watch::Receiver<BTreeSet<String>>,
}

/// What the liveliness callback keeps.
struct Watch {
    keys: Keys,
    host: String,
    peers: BTreeSet<String>,
    clock: Clock,
    links: Publisher<LinkEvent>,
    events: Publisher<SystemEvent>,
    seen: watch::Sender<BTreeSet<String>>,
    /// Tokens, not hosts, come and go: a host restarted before its old session's lease ran
    /// out holds two for a while, and is gone only when both are.
    tokens: Mutex<BTreeMap<String, usize>>,
}

impl Watch {
    fn on_sample(&self, sample: &Sample) {
        let Some(peer) = self.keys.host_of(sample.key_expr().as_str()) else {
            return;
        };
        if peer == self.host {
            return;
        }
        if !self.peers.contains(peer) {
            tracing::warn!(%peer, "a host this deployment does not name joined the Zenoh network");
            return;
        }
        let now_up = {
            let mut tokens = self.tokens.lock().unwrap_or_else(|p| p.into_inner());
            let count = tokens.entry(peer.to_string()).or_default();
            if sample.kind() == SampleKind::Put {
                *count += 1;
            } else {
                *count = count.saturating_sub(1);
            }
            *count > 0
        };
        let changed = self.seen.send_if_modified(|s| {
            if now_up {
                s.insert(peer.to_string())
            } else {
                s.remove(peer)
            }
        });
        if !changed {
            return;
        }
        let host = &self.host;
        if now_up {
            tracing::info!(%host, %peer, "host reachable");
        } else {
            tracing::warn!(%host, %peer, "host lost (closed its session, or its link lease ran out)");
        }
        let now = self.clock.now_s();
        let down = self
            .peers
            .difference(&self.seen.borrow())
            .cloned()
            .collect();
        self.links.publish(LinkEvent {
            stamp_s: now,
            peer: peer.to_string(),
            up: now_up,
            down,
        });
        self.events.publish(SystemEvent {
            stamp_s: now,
            kind: SystemEventKind::Link {
                host: host.clone(),
                peer: peer.to_string(),
                up: now_up,
            },
        });
    }
}

/// Declares a host's liveliness token when asked: the other hosts then count it as
/// reachable. Ask once the host listens to everything it will (its actors have subscribed)
/// and before it sends anything (its actors run): the token travels after those
/// subscriptions and before that data on the same ordered link, so a host that waits for it
/// misses nothing, and a vehicle never takes a plan from a host it thinks is gone.
#[derive(Clone)]
pub struct Announcer {
    session: Session,
    key: String,
    token: Arc<Mutex<Option<LivelinessToken>>>,
}

impl Announcer {
    /// Declares the token (once); a failure is logged: the other hosts then see this one
    /// as gone, which is the safe side.
    pub async fn announce(self) {
        if self.token.lock().map(|t| t.is_some()).unwrap_or(true) {
            return;
        }
        match self
            .session
            .liveliness()
            .declare_token(self.key.clone())
            .await
        {
            Ok(t) => {
                if let Ok(mut slot) = self.token.lock() {
                    *slot = Some(t);
                }
            }
            Err(e) => {
                tracing::error!(key = %self.key, error = %e, "cannot declare this host's liveliness token")
            }
        }
    }
}

impl LinkWatch {
    /// Starts watching `peers`, and says on `system/link` that none is reachable yet: a
    /// failsafe watching a host that never comes knows it. This host's own token waits for
    /// [`LinkWatch::announce`].
    pub async fn start(
        session: &Session,
        bus: &Bus,
        clock: &Clock,
        keys: &Keys,
        host: &str,
        peers: &[String],
    ) -> Result<Self, BridgeError> {
        let token_key = keys.host(host);
        let watch_key = keys.hosts();
        let links = bus.publisher(&SYSTEM_LINK)?;
        let events = bus.publisher(&SYSTEM_EVENTS)?;
        let (seen, up) = watch::channel(BTreeSet::new());
        let peers: BTreeSet<String> = peers.iter().cloned().collect();
        for peer in &peers {
            links.publish(LinkEvent {
                stamp_s: clock.now_s(),
                peer: peer.clone(),
                up: false,
                down: peers.iter().cloned().collect(),
            });
        }
        let watch = Watch {
            keys: keys.clone(),
            host: host.to_string(),
            peers,
            clock: clock.clone(),
            links,
            events,
            seen,
            tokens: Mutex::default(),
        };
        // From Zenoh's own callback, in the order Zenoh delivers: a host's token is on the
        // bus before anything that host sent after it (the imports are callbacks too).
        let watcher = session
            .liveliness()
            .declare_subscriber(watch_key.clone())
            .history(true)
            .callback(move |sample| watch.on_sample(&sample))
            .await
            .map_err(|e| BridgeError::Declare {
                what: "liveliness subscriber",
                key: watch_key,
                reason: e.to_string(),
            })?;
        Ok(Self {
            announcer: Announcer {
                session: session.clone(),
                key: token_key,
                token: Arc::default(),
            },
            watcher: Mutex::new(Some(watcher)),
            up,
        })
    }

    /// What declares this host's token ([`Announcer::announce`]).
    pub fn announcer(&self) -> Announcer {
        self.announcer.clone()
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
        if let Ok(mut w) = self.watcher.lock() {
            w.take();
        }
    }
}
