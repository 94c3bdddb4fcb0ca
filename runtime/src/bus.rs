//! The local bus: one tokio channel per topic, no serialisation inside the process.
//!
//! What is dropped, and when:
//! - [`TopicKind::Stream`]: a `tokio::sync::broadcast` channel. Each subscriber may fall
//!   `capacity` messages behind; past that it loses the oldest ones. The subscriber is told how
//!   many (`Subscription::dropped`) and a warning is logged the first time. Publishing never
//!   waits, whatever the subscribers do.
//! - [`TopicKind::Latest`]: a `tokio::sync::watch` channel. Subscribers see the newest value;
//!   values published while a subscriber was busy are overwritten, which is what a state wants.
//!
//! - Snapshot streams (`Topic::snapshots`, such as `mission/status` and `nav/state`): a stream
//!   that also keeps its last message, and starts each new subscription with it, so an actor
//!   that (re)starts late, or a host that joins late, still learns the current state.
//!
//! Every message is wrapped in an [`Envelope`] that records where it came from, so a bridge
//! (Zenoh) never sends back what it brought in.

use std::any::Any;
use std::collections::HashMap;
use std::future::Future;
use std::sync::atomic::{AtomicBool, Ordering};
use std::sync::{Arc, Mutex, RwLock};

use tokio::sync::{broadcast, watch};

use std::future::poll_fn;

use crate::stop::{Waiter, note_ready, poll_wait};
use crate::topic::{Message, Topic, TopicKind, TopicSpec};

/// Who put a message on the bus: `Origin::LOCAL` for actors of this process, another value
/// for each bridge.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub struct Origin(pub u32);

impl Origin {
    /// Messages published by actors in this process.
    pub const LOCAL: Origin = Origin(0);
}

/// A message as it travels on the local bus.
#[derive(Debug, Clone)]
pub struct Envelope<T> {
    /// The message itself.
    pub msg: T,
    /// Where it entered this process's bus.
    pub origin: Origin,
}

/// Errors of topic lookup: a name used with two types or two kinds.
#[derive(Debug, Clone, thiserror::Error, PartialEq, Eq)]
#[non_exhaustive]
pub enum BusError {
    /// The topic already exists with another message type.
    #[error("topic `{topic}` carries `{existing}`, not `{requested}`")]
    TypeMismatch {
        /// Topic name.
        topic: String,
        /// Type it was first created with.
        existing: &'static str,
        /// Type asked for now.
        requested: &'static str,
    },
    /// The topic already exists with another delivery kind.
    #[error("topic `{topic}` is a {existing:?} topic, not {requested:?}")]
    KindMismatch {
        /// Topic name.
        topic: String,
        /// Kind it was first created with.
        existing: TopicKind,
        /// Kind asked for now.
        requested: TopicKind,
    },
}

/// A topic with its type hidden, for code that moves bytes (bridges, recorders).
pub trait ErasedTopic: Send + Sync + 'static {
    /// The topic's description.
    fn spec(&self) -> &TopicSpec;
    /// For downcasting to the typed topic.
    fn as_any(self: Arc<Self>) -> Arc<dyn Any + Send + Sync>;
    /// Decodes a JSON message and publishes it with the given origin.
    fn publish_json(&self, json: &[u8], origin: Origin) -> Result<(), serde_json::Error>;
    /// Calls `tap` with each message published from now on, as JSON, in the publisher's own
    /// thread, skipping those that came from `skip`. For a bridge that must add no thread
    /// hop to real-time traffic: `tap` must not block. A topic may have several taps; each
    /// message is encoded once for all of them.
    fn tap_json(&self, skip: Option<Origin>, tap: JsonTap);
    /// As [`tap_json`](Self::tap_json), but the message is handed over unencoded, to be
    /// encoded where the tap likes ([`Tapped::encode`]): for a recorder that must stamp each
    /// message with the time it was published and lose none, and must not make the publisher
    /// pay for the encoding.
    fn tap_lazy(&self, skip: Option<Origin>, tap: LazyTap);
    /// Subscribes and yields each message as JSON, skipping those that came from `skip`.
    fn subscribe_json(&self, skip: Option<Origin>) -> Box<dyn JsonSubscription>;
    /// A typed [`Subscription`] behind `Any` (made before the actor that will use it runs).
    fn subscribe_any(&self, stop: Option<Waiter>) -> Box<dyn Any + Send>;
}

/// What [`ErasedTopic::tap_json`] calls with each message.
pub type JsonTap = Box<dyn Fn(Vec<u8>) + Send + Sync>;

/// What [`ErasedTopic::tap_lazy`] calls with each message.
pub type LazyTap = Box<dyn Fn(Tapped) + Send + Sync>;

/// A message handed to a lazy tap: to be encoded as JSON later, in any thread, or looked at
/// as the type it is.
pub struct Tapped {
    msg: Box<dyn Any + Send>,
    encode: fn(&(dyn Any + Send)) -> Result<Vec<u8>, serde_json::Error>,
}

impl Tapped {
    fn of<T: Message>(msg: T) -> Self {
        Tapped {
            msg: Box::new(msg),
            encode: encode_as::<T>,
        }
    }

    /// The message as JSON.
    pub fn encode(&self) -> Result<Vec<u8>, serde_json::Error> {
        (self.encode)(&*self.msg)
    }

    /// The message, if it is a `T`.
    pub fn downcast_ref<T: Message>(&self) -> Option<&T> {
        self.msg.downcast_ref()
    }
}

fn encode_as<T: Message>(msg: &(dyn Any + Send)) -> Result<Vec<u8>, serde_json::Error> {
    match msg.downcast_ref::<T>() {
        Some(m) => serde_json::to_vec(m),
        // `of` pairs each message with the encoder of its own type.
        None => unreachable!("a tapped message with another type's encoder"),
    }
}

enum Tap {
    Json(JsonTap),
    Lazy(LazyTap),
}

/// A subscription that yields JSON bytes.
pub trait JsonSubscription: Send {
    /// The next message, encoded as JSON; `None` when the topic is closed.
    fn recv(&mut self) -> std::pin::Pin<Box<dyn Future<Output = Option<Vec<u8>>> + Send + '_>>;
}

pub(crate) enum Channel<T> {
    Stream(broadcast::Sender<Envelope<T>>),
    Latest(watch::Sender<Option<Envelope<T>>>),
}

/// A topic's channel with its type known.
///
/// What a publish reads comes first, and fits one cache line with the line to itself: a
/// publish after the thread slept pays for every line it touches.
#[repr(C, align(64))]
pub struct TypedTopic<T> {
    chan: Channel<T>,
    /// Set once the first tap is added: an untapped publish reads only this.
    tapped: AtomicBool,
    /// The synchronous taps (bridges, recorders); written rarely, before the traffic.
    taps: RwLock<Vec<(Option<Origin>, Tap)>>,
    /// The last message of a snapshot stream.
    last: Option<Box<Mutex<Option<Envelope<T>>>>>,
    spec: TopicSpec,
}

pub(crate) fn make_typed<T: Message>(spec: &TopicSpec) -> Arc<dyn ErasedTopic> {
    let chan = match spec.kind {
        TopicKind::Stream { capacity } => Channel::Stream(broadcast::Sender::new(capacity.max(1))),
        TopicKind::Latest => Channel::Latest(watch::Sender::new(None)),
    };
    let last = (spec.snapshot && matches!(spec.kind, TopicKind::Stream { .. }))
        .then(Box::<Mutex<_>>::default);
    Arc::new(TypedTopic::<T> {
        chan,
        tapped: AtomicBool::new(false),
        taps: RwLock::default(),
        last,
        spec: spec.clone(),
    })
}

impl<T: Message> TypedTopic<T> {
    #[inline]
    fn send(&self, env: Envelope<T>) {
        if self.tapped.load(Ordering::Acquire) {
            self.send_tapped(env)
        } else {
            self.deliver(env)
        }
    }

    #[inline(never)]
    fn send_tapped(&self, env: Envelope<T>) {
        let taps = self.taps.read().unwrap_or_else(|p| p.into_inner());
        let origin = env.origin;
        if taps.iter().all(|(skip, _)| Some(origin) == *skip) {
            return self.deliver(env);
        }
        let msg = env.msg.clone();
        // Lazy taps before the subscribers: they only take a copy, and a recorder must stamp
        // a message before anything it causes.
        for (skip, tap) in taps.iter() {
            if let Tap::Lazy(tap) = tap
                && Some(origin) != *skip
            {
                tap(Tapped::of(msg.clone()));
            }
        }
        // Local subscribers before the JSON taps: their work (encoding, a put) must not delay
        // them.
        self.deliver(env);
        // Encoded once, for all the JSON taps, and only if there is one.
        let mut json: Option<Option<Vec<u8>>> = None;
        for (skip, tap) in taps.iter() {
            if Some(origin) == *skip {
                continue;
            }
            match tap {
                Tap::Lazy(_) => {}
                Tap::Json(tap) => {
                    let encoded = json.get_or_insert_with(|| match serde_json::to_vec(&msg) {
                        Ok(json) => Some(json),
                        Err(e) => {
                            tracing::error!(topic = %self.spec.name, error = %e, "message does not encode as JSON; not tapped");
                            None
                        }
                    });
                    if let Some(bytes) = encoded {
                        tap(bytes.clone());
                    }
                }
            }
        }
    }

    #[inline]
    fn deliver(&self, env: Envelope<T>) {
        match &self.chan {
            // An error only means nobody listens right now; that is not a failure.
            Channel::Stream(tx) => {
                if let Some(last) = &self.last {
                    *last.lock().unwrap_or_else(|p| p.into_inner()) = Some(env.clone());
                }
                let _ = tx.send(env);
            }
            Channel::Latest(tx) => {
                tx.send_replace(Some(env));
            }
        }
    }

    fn add_tap(&self, skip: Option<Origin>, tap: Tap) {
        self.taps
            .write()
            .unwrap_or_else(|p| p.into_inner())
            .push((skip, tap));
        self.tapped.store(true, Ordering::Release);
    }

    fn receiver(&self) -> Receiver<T> {
        match &self.chan {
            Channel::Stream(tx) => {
                // Subscribe before reading the last message: one published in between then
                // comes twice (a state, said again) rather than not at all.
                let rx = tx.subscribe();
                let last = self
                    .last
                    .as_ref()
                    .and_then(|l| l.lock().unwrap_or_else(|p| p.into_inner()).clone());
                Receiver::Stream(rx, last.map(Box::new))
            }
            Channel::Latest(tx) => {
                let mut rx = tx.subscribe();
                // A new subscriber of a state must see the current state, if there is one.
                if rx.borrow().is_some() {
                    rx.mark_changed();
                }
                Receiver::Latest(rx)
            }
        }
    }
}

impl<T: Message> ErasedTopic for TypedTopic<T> {
    fn spec(&self) -> &TopicSpec {
        &self.spec
    }

    fn as_any(self: Arc<Self>) -> Arc<dyn Any + Send + Sync> {
        self
    }

    fn publish_json(&self, json: &[u8], origin: Origin) -> Result<(), serde_json::Error> {
        let msg: T = serde_json::from_slice(json)?;
        self.send(Envelope { msg, origin });
        Ok(())
    }

    fn tap_json(&self, skip: Option<Origin>, tap: JsonTap) {
        self.add_tap(skip, Tap::Json(tap));
    }

    fn tap_lazy(&self, skip: Option<Origin>, tap: LazyTap) {
        self.add_tap(skip, Tap::Lazy(tap));
    }

    fn subscribe_json(&self, skip: Option<Origin>) -> Box<dyn JsonSubscription> {
        Box::new(JsonSub {
            sub: Subscription::new(self.spec.name.clone(), self.receiver(), None, skip),
        })
    }

    fn subscribe_any(&self, stop: Option<Waiter>) -> Box<dyn Any + Send> {
        Box::new(Subscription::new(
            self.spec.name.clone(),
            self.receiver(),
            stop,
            None,
        ))
    }
}

struct JsonSub<T> {
    sub: Subscription<T>,
}

impl<T: Message> JsonSubscription for JsonSub<T> {
    fn recv(&mut self) -> std::pin::Pin<Box<dyn Future<Output = Option<Vec<u8>>> + Send + '_>> {
        Box::pin(async move {
            loop {
                let msg = self.sub.recv().await?;
                match serde_json::to_vec(&msg) {
                    Ok(bytes) => return Some(bytes),
                    Err(e) => {
                        tracing::error!(topic = %self.sub.topic, error = %e, "message does not encode as JSON; skipped");
                    }
                }
            }
        })
    }
}

/// The process-wide set of topics. Cheap to clone.
#[derive(Clone, Default)]
pub struct Bus {
    topics: Arc<Mutex<HashMap<String, Arc<dyn ErasedTopic>>>>,
}

impl Bus {
    /// An empty bus.
    pub fn new() -> Self {
        Self::default()
    }

    /// The topic for `spec`, created on first use; errors if the name is taken by another type
    /// or kind.
    pub fn entry(&self, spec: &TopicSpec) -> Result<Arc<dyn ErasedTopic>, BusError> {
        let mut topics = self.topics.lock().unwrap_or_else(|p| p.into_inner());
        if let Some(existing) = topics.get(&spec.name) {
            let have = existing.spec();
            if !have.same_type(spec) {
                return Err(BusError::TypeMismatch {
                    topic: spec.name.clone(),
                    existing: have.type_name,
                    requested: spec.type_name,
                });
            }
            if have.kind != spec.kind {
                return Err(BusError::KindMismatch {
                    topic: spec.name.clone(),
                    existing: have.kind,
                    requested: spec.kind,
                });
            }
            return Ok(existing.clone());
        }
        let created = (spec.make)(spec);
        topics.insert(spec.name.clone(), created.clone());
        Ok(created)
    }

    /// Every topic created so far.
    pub fn topics(&self) -> Vec<Arc<dyn ErasedTopic>> {
        let topics = self.topics.lock().unwrap_or_else(|p| p.into_inner());
        let mut all: Vec<_> = topics.values().cloned().collect();
        all.sort_by(|a, b| a.spec().name.cmp(&b.spec().name));
        all
    }

    fn typed<T: Message>(&self, topic: &Topic<T>) -> Result<Arc<TypedTopic<T>>, BusError> {
        let erased = self.entry(&topic.spec())?;
        // `entry` checked the TypeId, so the downcast cannot fail.
        match erased.as_any().downcast::<TypedTopic<T>>() {
            Ok(typed) => Ok(typed),
            Err(_) => unreachable!("topic type checked by TypeId"),
        }
    }

    /// A publisher for `topic`, outside any actor (tools, tests, the console).
    pub fn publisher<T: Message>(&self, topic: &Topic<T>) -> Result<Publisher<T>, BusError> {
        self.publisher_from(topic, Origin::LOCAL)
    }

    /// A publisher whose messages are marked with `origin` (bridges).
    pub fn publisher_from<T: Message>(
        &self,
        topic: &Topic<T>,
        origin: Origin,
    ) -> Result<Publisher<T>, BusError> {
        Ok(Publisher {
            topic: self.typed(topic)?,
            origin,
        })
    }

    /// A subscription outside any actor. It never ends on shutdown; drop it when done.
    pub fn subscribe<T: Message>(&self, topic: &Topic<T>) -> Result<Subscription<T>, BusError> {
        self.subscribe_with(topic, None)
    }

    pub(crate) fn subscribe_with<T: Message>(
        &self,
        topic: &Topic<T>,
        stop: Option<Waiter>,
    ) -> Result<Subscription<T>, BusError> {
        let typed = self.typed(topic)?;
        Ok(Subscription::new(
            topic.name().to_string(),
            typed.receiver(),
            stop,
            None,
        ))
    }
}

/// Publishes messages of one type on one topic. Never blocks.
pub struct Publisher<T> {
    topic: Arc<TypedTopic<T>>,
    origin: Origin,
}

impl<T> Clone for Publisher<T> {
    fn clone(&self) -> Self {
        Self {
            topic: self.topic.clone(),
            origin: self.origin,
        }
    }
}

impl<T: Message> Publisher<T> {
    /// Sends `msg` to every current subscriber.
    #[inline]
    pub fn publish(&self, msg: T) {
        self.topic.send(Envelope {
            msg,
            origin: self.origin,
        });
    }

    /// The topic's name.
    pub fn topic(&self) -> &str {
        &self.topic.spec.name
    }
}

enum Receiver<T> {
    /// The channel, and the snapshot to deliver first (boxed: it is used once, and the
    /// receiver it sits beside is read with every message).
    Stream(broadcast::Receiver<Envelope<T>>, Option<Box<Envelope<T>>>),
    Latest(watch::Receiver<Option<Envelope<T>>>),
}

/// Receives the messages of one topic.
///
/// From an actor's [`Context`](crate::Context), `recv` returns `None` once shutdown is
/// requested, so `while let Some(msg) = sub.recv().await` ends by itself.
// What `recv` reads first and together; the name, used only to log, last.
#[repr(C)]
pub struct Subscription<T> {
    rx: Receiver<T>,
    stop: Option<Waiter>,
    skip: Option<Origin>,
    dropped: u64,
    sampling: bool,
    topic: String,
}

impl<T: Message> Subscription<T> {
    fn new(topic: String, rx: Receiver<T>, stop: Option<Waiter>, skip: Option<Origin>) -> Self {
        Self {
            topic,
            rx,
            stop,
            skip,
            dropped: 0,
            sampling: false,
        }
    }

    /// Marks the subscription as sampling: its owner only wants the newest message now and
    /// then ([`try_latest`](Self::try_latest)), so losing the older ones is the point, not a
    /// problem worth a warning.
    pub fn sampling(mut self) -> Self {
        self.sampling = true;
        self
    }

    /// The topic's name.
    pub fn topic(&self) -> &str {
        &self.topic
    }

    /// Messages this subscriber lost by falling behind (stream topics only).
    pub fn dropped(&self) -> u64 {
        self.dropped
    }

    /// Waits for the next message. `None` when shutdown is requested or the topic closed.
    ///
    /// One future around the channel's own, with the shutdown check inside its poll: the
    /// path a message takes from publisher to actor is the bus's latency, and every layer of
    /// future on it is code to fetch after the thread has slept.
    #[inline]
    pub async fn recv(&mut self) -> Option<T> {
        let Self {
            topic,
            rx,
            stop,
            skip,
            dropped,
            sampling,
        } = self;
        let stop = stop.as_ref();
        loop {
            let env = match rx {
                Receiver::Stream(_, pending @ Some(_)) => {
                    note_ready(stop);
                    *pending.take()?
                }
                Receiver::Stream(rx, None) => {
                    let mut next = std::pin::pin!(rx.recv());
                    match poll_fn(|cx| poll_wait(stop, cx, |cx| next.as_mut().poll(cx))).await? {
                        Ok(env) => env,
                        Err(broadcast::error::RecvError::Lagged(n)) => {
                            note_lag(topic, dropped, n, *sampling);
                            continue;
                        }
                        Err(broadcast::error::RecvError::Closed) => return None,
                    }
                }
                Receiver::Latest(rx) => {
                    {
                        let mut changed = std::pin::pin!(rx.changed());
                        poll_fn(|cx| poll_wait(stop, cx, |cx| changed.as_mut().poll(cx)))
                            .await?
                            .ok()?;
                    }
                    match rx.borrow_and_update().clone() {
                        Some(env) => env,
                        None => continue,
                    }
                }
            };
            if Some(env.origin) != *skip {
                return Some(env.msg);
            }
        }
    }

    /// The next message if one is waiting, without waiting.
    pub fn try_recv(&mut self) -> Option<T> {
        loop {
            let env = match &mut self.rx {
                Receiver::Stream(_, pending @ Some(_)) => *pending.take()?,
                Receiver::Stream(rx, None) => match rx.try_recv() {
                    Ok(env) => env,
                    Err(broadcast::error::TryRecvError::Lagged(n)) => {
                        self.note_lag(n);
                        continue;
                    }
                    Err(_) => return None,
                },
                Receiver::Latest(rx) => {
                    if !rx.has_changed().unwrap_or(false) {
                        return None;
                    }
                    rx.borrow_and_update().clone()?
                }
            };
            if Some(env.origin) != self.skip {
                return Some(env.msg);
            }
        }
    }

    /// Takes every waiting message and returns the newest, or `None` if nothing new arrived.
    /// What a periodic actor wants from a state stream (e.g. `nav/state` in a controller).
    pub fn try_latest(&mut self) -> Option<T> {
        let mut newest = None;
        while let Some(msg) = self.try_recv() {
            newest = Some(msg);
        }
        newest
    }

    fn note_lag(&mut self, n: u64) {
        note_lag(&self.topic, &mut self.dropped, n, self.sampling);
    }
}

#[cold]
fn note_lag(topic: &str, dropped: &mut u64, n: u64, sampling: bool) {
    if sampling {
        *dropped += n;
        return;
    }
    if *dropped == 0 {
        tracing::warn!(
            topic,
            dropped = n,
            "subscriber fell behind; oldest messages dropped"
        );
    } else {
        tracing::debug!(topic, dropped = n, "subscriber fell behind again");
    }
    *dropped += n;
}

#[cfg(test)]
mod tests {
    use super::*;
    use schemars::JsonSchema;
    use serde::{Deserialize, Serialize};

    #[derive(Debug, Clone, PartialEq, Serialize, Deserialize, JsonSchema)]
    struct Ping(u32);
    impl Message for Ping {
        const TYPE_NAME: &'static str = "Ping";
    }
    #[derive(Debug, Clone, PartialEq, Serialize, Deserialize, JsonSchema)]
    struct Pong(u32);
    impl Message for Pong {
        const TYPE_NAME: &'static str = "Pong";
    }

    #[tokio::test]
    async fn stream_delivers_in_order_to_every_subscriber() {
        let bus = Bus::new();
        let topic = Topic::<Ping>::stream("t", 8);
        let mut a = bus.subscribe(&topic).unwrap();
        let mut b = bus.subscribe(&topic).unwrap();
        let tx = bus.publisher(&topic).unwrap();
        for i in 0..3 {
            tx.publish(Ping(i));
        }
        for i in 0..3 {
            assert_eq!(a.recv().await, Some(Ping(i)));
            assert_eq!(b.recv().await, Some(Ping(i)));
        }
        assert_eq!(a.try_recv(), None);
    }

    #[tokio::test]
    async fn slow_subscriber_loses_oldest_and_publisher_never_waits() {
        let bus = Bus::new();
        let topic = Topic::<Ping>::stream("t", 4);
        let mut slow = bus.subscribe(&topic).unwrap();
        let tx = bus.publisher(&topic).unwrap();
        for i in 0..10 {
            tx.publish(Ping(i));
        }
        assert_eq!(slow.recv().await, Some(Ping(6)));
        assert_eq!(slow.dropped(), 6);
        assert_eq!(slow.try_latest(), Some(Ping(9)));
    }

    #[tokio::test]
    async fn latest_topic_keeps_only_newest_and_greets_late_subscribers() {
        let bus = Bus::new();
        let topic = Topic::<Ping>::latest("state");
        let tx = bus.publisher(&topic).unwrap();
        tx.publish(Ping(1));
        tx.publish(Ping(2));
        let mut late = bus.subscribe(&topic).unwrap();
        assert_eq!(late.recv().await, Some(Ping(2)));
        assert_eq!(late.try_recv(), None);
        tx.publish(Ping(3));
        assert_eq!(late.try_recv(), Some(Ping(3)));
    }

    #[tokio::test]
    async fn snapshot_stream_starts_late_subscribers_with_the_last_message() {
        let bus = Bus::new();
        let status = Topic::<Ping>::stream("status", 8).snapshots();
        let events = Topic::<Ping>::stream("events", 8);
        let (tx, ev) = (
            bus.publisher(&status).unwrap(),
            bus.publisher(&events).unwrap(),
        );
        let mut early = bus.subscribe(&status).unwrap();
        tx.publish(Ping(1));
        tx.publish(Ping(2));
        ev.publish(Ping(7));
        let mut late = bus.subscribe(&status).unwrap();
        assert_eq!(
            late.recv().await,
            Some(Ping(2)),
            "the last state, not the history"
        );
        assert_eq!(late.try_recv(), None);
        tx.publish(Ping(3));
        assert_eq!(late.recv().await, Some(Ping(3)));
        assert_eq!(early.try_latest(), Some(Ping(3)));
        let mut late_events = bus.subscribe(&events).unwrap();
        assert_eq!(
            late_events.try_recv(),
            None,
            "an event stream does not replay"
        );
    }

    #[test]
    fn taps_see_each_message_as_json_in_the_publishers_thread_except_their_own() {
        let bus = Bus::new();
        let topic = Topic::<Ping>::stream("t", 4);
        let entry = bus.entry(&topic.spec()).unwrap();
        let bridge: Arc<Mutex<Vec<String>>> = Arc::default();
        let recorder: Arc<Mutex<Vec<String>>> = Arc::default();
        let into = bridge.clone();
        entry.tap_json(
            Some(Origin(1)),
            Box::new(move |json| into.lock().unwrap().push(String::from_utf8(json).unwrap())),
        );
        let into = recorder.clone();
        entry.tap_lazy(
            None,
            Box::new(move |msg| {
                let json = msg.encode().unwrap();
                into.lock().unwrap().push(String::from_utf8(json).unwrap())
            }),
        );
        bus.publisher(&topic).unwrap().publish(Ping(5));
        entry.publish_json(b"6", Origin(1)).unwrap();
        assert_eq!(
            *bridge.lock().unwrap(),
            vec!["5".to_string()],
            "synchronous, and not what the tap's owner brought in"
        );
        assert_eq!(
            *recorder.lock().unwrap(),
            vec!["5".to_string(), "6".to_string()],
            "a tap that skips nothing sees what a bridge brought in too"
        );
    }

    #[test]
    fn one_name_cannot_carry_two_types() {
        let bus = Bus::new();
        bus.publisher(&Topic::<Ping>::stream("t", 4)).unwrap();
        let err = bus.subscribe(&Topic::<Pong>::stream("t", 4)).err().unwrap();
        assert_eq!(
            err,
            BusError::TypeMismatch {
                topic: "t".into(),
                existing: "Ping",
                requested: "Pong"
            }
        );
    }

    #[tokio::test]
    async fn json_face_skips_own_origin() {
        let bus = Bus::new();
        let topic = Topic::<Ping>::stream("t", 8);
        let entry = bus.entry(&topic.spec()).unwrap();
        let mut json = entry.subscribe_json(Some(Origin(7)));
        entry.publish_json(b"5", Origin(7)).unwrap();
        bus.publisher(&topic).unwrap().publish(Ping(6));
        assert_eq!(json.recv().await, Some(b"6".to_vec()));
        assert!(entry.publish_json(b"\"x\"", Origin(7)).is_err());
    }
}
