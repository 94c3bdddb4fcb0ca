//! The last state of each imported snapshot topic: fetched from the other hosts when the
//! bridge starts, and again whenever one of them comes back after a lost link.
//!
//! A state sent while the link was down (the vehicle's failsafe aborting the mission, the
//! mission completing during a dropout) never arrives live: Zenoh does not queue across a
//! lost session, and a state topic is not sent again until the state changes. Without the
//! second fetch a topside would wait forever for the end of a mission that ended in the gap.
//!
//! Each value reaches the bus once: a fetched value is put on it only if it is not the one
//! delivered last and nothing arrived live while the query was out (what arrived is as new
//! or newer); a live sample that repeats the value just fetched (the exporter answered the
//! query before its put went out) is dropped. One lock per topic orders the two paths.

use std::hash::{DefaultHasher, Hash, Hasher};
use std::sync::atomic::AtomicU64;
use std::sync::{Arc, Mutex, MutexGuard};
use std::time::Duration;

use aquachat_runtime::Subscription;
use aquachat_runtime::bus::ErasedTopic;
use aquachat_runtime::msg::LinkEvent;
use tokio::task::JoinHandle;
use zenoh::Session;
use zenoh::sample::Locality;

use crate::bridge::deliver;

/// What one snapshot topic has put on the bus, and how.
#[derive(Debug, Default, Clone, Copy, PartialEq)]
struct Seen {
    /// Values delivered, live or fetched.
    delivered: u64,
    /// A hash of the last one's JSON.
    hash: u64,
    /// The last one was fetched: its live copy may still be on the way.
    fetched: bool,
}

impl Seen {
    /// Whether a live sample is news; `false` only for the live copy of a fetched value.
    fn admit_live(&mut self, hash: u64) -> bool {
        let copy = self.fetched && self.hash == hash;
        self.fetched = false;
        !copy
    }

    /// Whether a fetched value is news, `before` being `delivered` when the query went out.
    fn admit_fetched(&self, hash: u64, before: u64) -> bool {
        self.delivered == before && !(self.delivered > 0 && self.hash == hash)
    }

    fn record(&mut self, hash: u64, fetched: bool) {
        self.delivered += 1;
        self.hash = hash;
        self.fetched = fetched;
    }
}

/// The live and the fetched path of one snapshot topic, through one lock.
#[derive(Debug, Default)]
pub(crate) struct LastSeen(Mutex<Seen>);

impl LastSeen {
    fn lock(&self) -> MutexGuard<'_, Seen> {
        self.0.lock().unwrap_or_else(|p| p.into_inner())
    }

    /// A sample that arrived live.
    pub(crate) fn live(&self, entry: &dyn ErasedTopic, json: &[u8], refused: &AtomicU64) {
        let h = hash(json);
        let mut seen = self.lock();
        if seen.admit_live(h) && deliver(entry, json, refused) {
            seen.record(h, false);
        }
    }

    fn fetched(&self, entry: &dyn ErasedTopic, json: &[u8], before: u64) -> bool {
        let h = hash(json);
        let mut seen = self.lock();
        if !seen.admit_fetched(h, before) {
            return false;
        }
        let put = deliver(entry, json, &AtomicU64::new(0));
        if put {
            seen.record(h, true);
        }
        put
    }
}

fn hash(json: &[u8]) -> u64 {
    let mut h = DefaultHasher::new();
    json.hash(&mut h);
    h.finish()
}

/// One imported snapshot topic.
pub(crate) struct SnapshotImport {
    pub(crate) entry: Arc<dyn ErasedTopic>,
    pub(crate) key: String,
    pub(crate) seen: Arc<LastSeen>,
}

/// What one fetch brought.
#[derive(Debug, Default, Clone, Copy)]
pub(crate) struct Fetched {
    /// Replies received.
    pub replies: usize,
    /// Of them, put on the bus.
    pub delivered: usize,
}

impl SnapshotImport {
    /// Asks the other hosts for the topic's last value and puts what is news on the bus.
    pub(crate) async fn fetch(&self, session: &Session, timeout: Duration) -> Fetched {
        let before = self.seen.lock().delivered;
        let replies = session
            .get(self.key.clone())
            .allowed_destination(Locality::Remote)
            .timeout(timeout)
            .await;
        let replies = match replies {
            Ok(r) => r,
            Err(e) => {
                tracing::debug!(key = %self.key, error = %e, "no last value");
                return Fetched::default();
            }
        };
        let mut got = Fetched::default();
        while let Ok(reply) = replies.recv_async().await {
            let Ok(sample) = reply.result() else { continue };
            got.replies += 1;
            if self
                .seen
                .fetched(&*self.entry, &sample.payload().to_bytes(), before)
            {
                got.delivered += 1;
            }
        }
        got
    }
}

/// Fetches every snapshot again each time another host becomes reachable. `links` is
/// subscribed before the bridge's first fetch, so no return is missed, and it is a stream,
/// so a host that drops and returns during a fetch is fetched again after it.
pub(crate) fn refetch_on_return(
    session: Session,
    host: String,
    mut links: Subscription<LinkEvent>,
    imports: Vec<SnapshotImport>,
    timeout: Duration,
) -> JoinHandle<()> {
    tokio::spawn(async move {
        while let Some(event) = links.recv().await {
            if !event.up {
                continue;
            }
            let mut back = vec![event.peer];
            while let Some(e) = links.try_recv() {
                if e.up && !back.contains(&e.peer) {
                    back.push(e.peer);
                }
            }
            let delivered = fetch_all(&session, &imports, timeout).await;
            if delivered > 0 {
                tracing::info!(
                    %host,
                    back = %back.join(", "),
                    replayed = delivered,
                    "states sent while the link was down, fetched from a host that came back"
                );
            }
        }
    })
}

/// Fetches every topic; one that got no reply is asked again after 250, 500 and 1000 ms (a
/// host's token can arrive before all its queryables are known here, and under load that
/// takes a while). Returns how many values were put on the bus.
async fn fetch_all(session: &Session, imports: &[SnapshotImport], timeout: Duration) -> usize {
    let mut delivered = 0;
    let mut unanswered = Vec::new();
    for import in imports {
        let got = import.fetch(session, timeout).await;
        delivered += got.delivered;
        if got.replies == 0 {
            unanswered.push(import);
        }
    }
    for wait_ms in [250, 500, 1000] {
        if unanswered.is_empty() {
            break;
        }
        tokio::time::sleep(Duration::from_millis(wait_ms)).await;
        let mut still = Vec::new();
        for import in unanswered {
            let got = import.fetch(session, timeout).await;
            delivered += got.delivered;
            if got.replies == 0 {
                still.push(import);
            }
        }
        unanswered = still;
    }
    delivered
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn each_value_is_delivered_once_and_a_newer_live_one_wins() {
        let (running, aborted, done) = (hash(b"running"), hash(b"aborted"), hash(b"done"));
        let mut s = Seen::default();
        // The first fetch at start: nothing seen yet, so it is news.
        assert!(s.admit_fetched(running, 0));
        s.record(running, true);
        // Its live copy, if the exporter answered the query before putting it, is not.
        assert!(!s.admit_live(running));
        // A new state live is news, and so is a later live repeat of nothing fetched.
        assert!(s.admit_live(aborted));
        s.record(aborted, false);
        // After a dropout the same state fetched again is not news ...
        let before = s.delivered;
        assert!(!s.admit_fetched(aborted, before));
        // ... a state sent in the gap is ...
        assert!(s.admit_fetched(done, before));
        // ... unless something arrived live while the query was out: that is as new.
        let mut raced = s;
        raced.record(running, false);
        assert!(!raced.admit_fetched(done, before));
    }

    #[test]
    fn a_fetched_value_with_no_live_copy_does_not_swallow_the_next_live_one() {
        let mut s = Seen::default();
        s.record(hash(b"aborted"), true);
        assert!(s.admit_live(hash(b"running")), "a different value");
        s.record(hash(b"running"), false);
        assert!(
            s.admit_live(hash(b"running")),
            "live repeats are the sender's business"
        );
    }
}
