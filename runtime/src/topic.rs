//! Typed topics: a name, one message type, and how the bus delivers it.

use std::any::TypeId;
use std::borrow::Cow;
use std::fmt;
use std::marker::PhantomData;

use serde::Serialize;
use serde::de::DeserializeOwned;

/// A message that can travel on a topic.
///
/// Inside a process a message is cloned, never serialised; it is turned into JSON only when it
/// leaves the process (Zenoh, recordings). `TYPE_NAME` is the stable name other processes and
/// the wiring check see; keep it unchanged when the Rust path of the type moves. Its JSON
/// schema goes with every recording's channel, so that any reader can decode the messages
/// (derive it: `#[derive(JsonSchema)]`, with `schemars` re-exported as
/// [`crate::schemars`]).
pub trait Message:
    Clone + Send + Sync + Serialize + DeserializeOwned + schemars::JsonSchema + 'static
{
    /// Stable, language-neutral name of the type, e.g. `"NavState"`.
    const TYPE_NAME: &'static str;
}

/// How the bus delivers a topic, and what it drops when a subscriber falls behind.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum TopicKind {
    /// Every message, in order, to every subscriber. Each subscriber has a queue of `capacity`
    /// messages; a subscriber that falls further behind loses the *oldest* ones (it is told how
    /// many, and the loss is counted). The publisher never waits.
    Stream {
        /// Messages a subscriber may fall behind before the oldest are dropped.
        capacity: usize,
    },
    /// Only the newest value matters (a state). A subscriber sees the latest value; values
    /// published while it was busy are overwritten, never queued. The publisher never waits.
    Latest,
}

/// A named, typed channel: `Topic<NavState>` named `nav/state`.
///
/// Topics are plain values, usually `const`s (see [`crate::topics`]); two `Topic`s with the
/// same name must carry the same type, which the wiring check enforces before anything runs.
pub struct Topic<T> {
    name: Cow<'static, str>,
    kind: TopicKind,
    snapshot: bool,
    _type: PhantomData<fn() -> T>,
}

impl<T> Topic<T> {
    /// A stream topic with room for `capacity` unread messages per subscriber.
    pub const fn stream(name: &'static str, capacity: usize) -> Self {
        Self {
            name: Cow::Borrowed(name),
            kind: TopicKind::Stream { capacity },
            snapshot: false,
            _type: PhantomData,
        }
    }

    /// Marks a stream whose every message is the publisher's whole state (a mission status, a
    /// navigation fix), so a subscriber in another process that joins late may be handed the
    /// last one. Latest-value topics are snapshots anyway; an event stream must not be one
    /// (replaying "defect found" would make the replanner act twice).
    pub const fn snapshots(mut self) -> Self {
        self.snapshot = true;
        self
    }

    /// A latest-value topic.
    pub const fn latest(name: &'static str) -> Self {
        Self {
            name: Cow::Borrowed(name),
            kind: TopicKind::Latest,
            snapshot: true,
            _type: PhantomData,
        }
    }

    /// A topic whose name is only known at run time (e.g. read from a plugin's config).
    pub fn named(name: impl Into<String>, kind: TopicKind) -> Self {
        Self {
            name: Cow::Owned(name.into()),
            kind,
            snapshot: kind == TopicKind::Latest,
            _type: PhantomData,
        }
    }

    /// The topic's name, e.g. `nav/state`.
    pub fn name(&self) -> &str {
        &self.name
    }

    /// How the topic is delivered.
    pub fn kind(&self) -> TopicKind {
        self.kind
    }
}

impl<T: Message> Topic<T> {
    /// The type-erased description the wiring check and the bridge work with.
    pub fn spec(&self) -> TopicSpec {
        TopicSpec {
            name: self.name.to_string(),
            kind: self.kind,
            snapshot: self.snapshot,
            type_name: T::TYPE_NAME,
            type_id: TypeId::of::<T>(),
            make: crate::bus::make_typed::<T>,
            schema: json_schema::<T>,
        }
    }
}

impl<T> Clone for Topic<T> {
    fn clone(&self) -> Self {
        Self {
            name: self.name.clone(),
            kind: self.kind,
            snapshot: self.snapshot,
            _type: PhantomData,
        }
    }
}

impl<T> fmt::Debug for Topic<T> {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.debug_struct("Topic")
            .field("name", &self.name)
            .field("kind", &self.kind)
            .finish()
    }
}

/// A topic with its type erased: what ports declare and the bus indexes.
#[derive(Clone)]
pub struct TopicSpec {
    /// Topic name.
    pub name: String,
    /// Delivery kind.
    pub kind: TopicKind,
    /// Each message is a whole state: a late joiner may be given the last one.
    pub snapshot: bool,
    /// [`Message::TYPE_NAME`] of the carried type.
    pub type_name: &'static str,
    pub(crate) type_id: TypeId,
    pub(crate) make: fn(&TopicSpec) -> std::sync::Arc<dyn crate::bus::ErasedTopic>,
    schema: fn() -> serde_json::Value,
}

fn json_schema<T: Message>() -> serde_json::Value {
    schemars::schema_for!(T).to_value()
}

impl TopicSpec {
    /// The JSON schema (draft 2020-12) of the carried type, titled with its Rust name.
    pub fn json_schema(&self) -> serde_json::Value {
        (self.schema)()
    }

    /// True when both specs describe the same Rust type.
    pub fn same_type(&self, other: &TopicSpec) -> bool {
        self.type_id == other.type_id
    }
}

impl fmt::Debug for TopicSpec {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.debug_struct("TopicSpec")
            .field("name", &self.name)
            .field("kind", &self.kind)
            .field("type_name", &self.type_name)
            .finish()
    }
}
