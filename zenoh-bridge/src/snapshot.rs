//! The last state of each imported snapshot topic: fetched from the other hosts when the
//! bridge starts, and again whenever one of them comes back after a lost link.
//!
//! A state sent while the link was down (the vehicle's failsafe aborting the mission, the
//! mission completing during a dropout) never arrives live: Zenoh does not queue across a
//! lost session, and a state topic is not sent again until the state changes. Without the
//! second fetch a topside would wait forever for the end of a mission that ended in the gap.
//!
//! A fetched value is put on the bus only if it is news: not the value last received live
//! (a replanner must not see the same failure twice), and only if nothing arrived live while
//! the query was out (what arrived is newer, or as new).

use std::collections::BTreeSet;
use std::hash::{DefaultHasher, Hash, Hasher};
use std::sync::Arc;
use std::sync::atomic::{AtomicU64, Ordering};
use std::time::Duration;

use aquachat_runtime::bus::ErasedTopic;
use tokio::sync::watch;
use tokio::task::JoinHandle;
use zenoh::Session;
use zenoh::sample::Locality;

use crate::bridge::deliver;

/// What the live import of one snapshot topic has delivered.
#[derive(Debug, Default)]
pub(crate) struct LastSeen {
    /// Messages delivered, live or fetched.
    delivered: AtomicU64,
    /// A hash of the last one's JSON.
    hash: AtomicU64,
}

impl LastSeen {
    /// Notes a message put on the bus.
    pub(crate) fn record(&self, json: &[u8]) {
        self.hash.store(hash(json), Ordering::Relaxed);
        self.delivered.fetch_add(1, Ordering::Release);
    }

    fn is_last(&self, json: &[u8]) -> bool {
        self.delivered.load(Ordering::Acquire) > 0
            && self.hash.load(Ordering::Relaxed) == hash(json)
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

impl SnapshotImport {
    /// Asks the other hosts for the topic's last value and puts what is news on the bus;
    /// returns how many values were put.
    pub(crate) async fn fetch(&self, session: &Session, timeout: Duration) -> usize {
        let before = self.seen.delivered.load(Ordering::Acquire);
        let replies = session
            .get(self.key.clone())
            .allowed_destination(Locality::Remote)
            .timeout(timeout)
            .await;
        let replies = match replies {
            Ok(r) => r,
            Err(e) => {
                tracing::debug!(key = %self.key, error = %e, "no last value");
                return 0;
            }
        };
        let mut n = 0;
        let refused = AtomicU64::new(0);
        while let Ok(reply) = replies.recv_async().await {
            let Ok(sample) = reply.result() else { continue };
            let json = sample.payload().to_bytes();
            if self.seen.delivered.load(Ordering::Acquire) != before || self.seen.is_last(&json) {
                continue;
            }
            if deliver(&*self.entry, &json, &refused) {
                self.seen.record(&json);
                n += 1;
            }
        }
        n
    }
}

/// Fetches every snapshot again each time another host becomes reachable (after the ones
/// reachable now, which the caller has fetched already).
pub(crate) fn refetch_on_return(
    session: Session,
    host: String,
    mut up: watch::Receiver<BTreeSet<String>>,
    imports: Vec<SnapshotImport>,
    timeout: Duration,
) -> JoinHandle<()> {
    tokio::spawn(async move {
        let mut before = up.borrow_and_update().clone();
        while up.changed().await.is_ok() {
            let now = up.borrow_and_update().clone();
            let back: Vec<String> = now.difference(&before).cloned().collect();
            before = now;
            if back.is_empty() {
                continue;
            }
            let mut replayed = 0;
            for import in &imports {
                replayed += import.fetch(&session, timeout).await;
            }
            tracing::info!(
                %host,
                back = %back.join(", "),
                replayed,
                "last states fetched again from a host that came back"
            );
        }
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn only_a_value_other_than_the_last_one_is_news() {
        let seen = LastSeen::default();
        assert!(
            !seen.is_last(b"{\"state\":\"running\"}"),
            "nothing seen yet"
        );
        seen.record(b"{\"state\":\"running\"}");
        assert!(seen.is_last(b"{\"state\":\"running\"}"));
        assert!(!seen.is_last(b"{\"state\":\"aborted\"}"));
    }
}
