//! The recorder: every message of the chosen topics, stamped with the clock's time when it was
//! published, into an MCAP file.
//!
//! Each topic is tapped on the bus ([`ErasedTopic::tap_lazy`]): the tap runs in the
//! publisher's thread, so the stamp is the publish time (under the lockstep clock too, where
//! a subscriber would read the clock later) and nothing is lost to a full queue. The tap only
//! hands a copy of the message over; a thread of its own encodes it and writes the file, so
//! the actors never wait on the encoder or the disk. The writer closes its chunk and flushes it every `flush_s` of real time:
//! a process killed outright loses at most that much, and what was written opens in any MCAP
//! reader that reads a file without its summary (a streaming reader, `mcap recover`).
//!
//! Topics are channels named as on the bus, encoded as JSON, each with its type's JSON schema.
//! Beside them, for Foxglove's 3-D panel: `tf` (the `vehicle` frame from `nav/state`, and the
//! site's frames), `<topic>/pose` for every navigation topic, and `scene` (the pens). See
//! [`crate::foxglove`].

use std::collections::BTreeMap;
use std::fs::File;
use std::io::BufWriter;
use std::path::{Path, PathBuf};
use std::sync::Arc;
use std::sync::Mutex;
use std::sync::atomic::{AtomicBool, Ordering};
use std::thread::JoinHandle;
use std::time::{Duration, Instant};

use aquachat_runtime::bus::{ErasedTopic, Tapped};
use aquachat_runtime::msg::{CameraImage, NavState};
use aquachat_runtime::topics::NAV_STATE;
use aquachat_runtime::{Bus, Clock, Message, Site, TopicKind, TopicSpec};
use mcap::records::{MessageHeader, Metadata};
use mcap::{Compression, WriteOptions, Writer};

use crate::foxglove;

/// The MCAP metadata record that says what made the file, and how to read its times.
pub const METADATA_NAME: &str = "aquachat";
/// Its key that holds the site (world and limits), JSON.
pub const SITE_KEY: &str = "site";

/// Why a recording could not be made or finished.
#[derive(Debug, thiserror::Error)]
pub enum RecordError {
    /// The file could not be created or written.
    #[error("recording {path}: {source}")]
    Io {
        /// The recording's path.
        path: PathBuf,
        /// What failed.
        source: std::io::Error,
    },
    /// The MCAP writer refused a record.
    #[error("recording {path}: {source}")]
    Mcap {
        /// The recording's path.
        path: PathBuf,
        /// What failed.
        source: mcap::McapError,
    },
    /// The bus refused a topic.
    #[error("recording: {0}")]
    Bus(#[from] aquachat_runtime::BusError),
    /// The writer thread died.
    #[error("recording {0}: the writer stopped unexpectedly")]
    Writer(PathBuf),
}

/// What was recorded.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct RecordStats {
    /// The file.
    pub path: PathBuf,
    /// Messages written, the Foxglove channels included.
    pub messages: u64,
    /// Size of the file, bytes.
    pub bytes: u64,
}

/// How to record.
#[derive(Debug, Clone)]
pub struct RecordOptions {
    /// Close the chunk and flush it this often, real time: the most a killed process loses.
    pub flush_every: Duration,
    /// Free-form facts about the run (deployment, host, ...), written to the metadata record.
    pub about: BTreeMap<String, String>,
}

impl Default for RecordOptions {
    fn default() -> Self {
        Self {
            flush_every: Duration::from_secs(1),
            about: BTreeMap::new(),
        }
    }
}

/// A message on its way to the file.
struct Entry {
    topic: usize,
    log_ns: u64,
    msg: Tapped,
}

/// How often the writer takes what the taps queued, real time. Taking a batch on a timer,
/// rather than being woken for each message, keeps the publishers' cost to a push.
const DRAIN_EVERY: Duration = Duration::from_millis(5);

impl Queue {
    /// The taps take nothing more from now on.
    fn close_taps(&self) {
        let _held = self.entries.lock().unwrap_or_else(|p| p.into_inner());
        self.open.store(false, Ordering::Release);
    }
}

/// What the taps and the writer share.
#[derive(Default)]
struct Queue {
    entries: Mutex<Vec<Entry>>,
    /// The taps take nothing more once cleared.
    open: AtomicBool,
    /// The writer takes the last batch and finishes the file once set.
    closing: AtomicBool,
}

/// A recorded topic, as the writer thread knows it.
struct Channel {
    id: u16,
    sequence: u32,
    /// A navigation topic: its pose is drawn too (and, for `nav/state`, the vehicle's frame).
    pose: Option<PoseChannels>,
    /// A camera topic: its frames go out as `foxglove.CompressedImage` too, on this channel.
    image: Option<u16>,
}

struct PoseChannels {
    pose: u16,
    transform: Option<u16>,
}

/// A recording in progress. [`close`](Self::close) finishes the file; dropping it does too,
/// reporting a failure only in the log.
pub struct Recorder {
    path: PathBuf,
    queue: Arc<Queue>,
    thread: Option<JoinHandle<Result<RecordStats, RecordError>>>,
}

impl Recorder {
    /// Starts recording `topics` of `bus` to `path` (created, with its folder; an existing
    /// file is replaced). Call it before anything is published that should be in the file.
    pub fn start(
        path: &Path,
        bus: &Bus,
        clock: &Clock,
        topics: &[TopicSpec],
        site: &Site,
        options: RecordOptions,
    ) -> Result<Self, RecordError> {
        let io = |source| RecordError::Io {
            path: path.to_path_buf(),
            source,
        };
        let mcap = |source| RecordError::Mcap {
            path: path.to_path_buf(),
            source,
        };
        if let Some(dir) = path.parent().filter(|d| !d.as_os_str().is_empty()) {
            std::fs::create_dir_all(dir).map_err(io)?;
        }
        let file = File::create(path).map_err(io)?;
        let mut writer = WriteOptions::new()
            .compression(Some(Compression::Lz4))
            // Chunks end on the flush timer; this only bounds one chunk's memory.
            .chunk_size(Some(8 << 20))
            .library(format!("aquachat {}", env!("CARGO_PKG_VERSION")))
            .create(BufWriter::new(file))
            .map_err(mcap)?;
        let mut about = options.about.clone();
        about.insert(
            "clock".into(),
            if clock.is_sim() { "sim" } else { "wall" }.into(),
        );
        // The site, so that a replay draws the same pens and judges the same limits.
        if let Ok(site) = serde_json::to_string(site) {
            about.insert(SITE_KEY.into(), site);
        }
        let base = TimeBase::new(clock);
        about.insert(
            "log_time".into(),
            if clock.is_sim() {
                "nanoseconds of simulated time since the start"
            } else {
                "nanoseconds since the Unix epoch (a clock faster than real time runs on from the Unix time at the start of the recording)"
            }
            .into(),
        );
        writer
            .write_metadata(&Metadata {
                name: METADATA_NAME.into(),
                metadata: about,
            })
            .map_err(mcap)?;
        let mut foxglove_schemas = BTreeMap::new();
        let mut foxglove_channel = |writer: &mut Writer<_>, topic: &str, schema: &'static str| {
            let id = match foxglove_schemas.get(schema) {
                Some(id) => *id,
                None => {
                    let text = foxglove::schema(schema).unwrap_or_default().to_string();
                    let id = writer.add_schema(schema, "jsonschema", text.as_bytes())?;
                    foxglove_schemas.insert(schema, id);
                    id
                }
            };
            writer.add_channel(id, topic, "json", &BTreeMap::new())
        };
        let tf = foxglove_channel(&mut writer, "tf", foxglove::FRAME_TRANSFORM).map_err(mcap)?;
        let scene = foxglove_channel(&mut writer, "scene", foxglove::SCENE_UPDATE).map_err(mcap)?;
        let mut channels = Vec::with_capacity(topics.len());
        for spec in topics {
            let schema = spec.json_schema().to_string();
            let schema_id = writer
                .add_schema(spec.type_name, "jsonschema", schema.as_bytes())
                .map_err(mcap)?;
            let kind = match spec.kind {
                TopicKind::Stream { .. } => "stream",
                TopicKind::Latest => "latest",
            };
            let meta = BTreeMap::from([("delivery".to_string(), kind.to_string())]);
            let id = writer
                .add_channel(schema_id, &spec.name, "json", &meta)
                .map_err(mcap)?;
            let pose = if spec.type_name == NavState::TYPE_NAME {
                let pose = foxglove_channel(
                    &mut writer,
                    &format!("{}/pose", spec.name),
                    foxglove::POSE_IN_FRAME,
                )
                .map_err(mcap)?;
                let transform = (spec.name == NAV_STATE.name()).then_some(tf);
                Some(PoseChannels { pose, transform })
            } else {
                None
            };
            let image = if spec.type_name == CameraImage::TYPE_NAME {
                Some(
                    foxglove_channel(
                        &mut writer,
                        &format!("{}/compressed", spec.name),
                        foxglove::COMPRESSED_IMAGE,
                    )
                    .map_err(mcap)?,
                )
            } else {
                None
            };
            channels.push(Channel {
                id,
                sequence: 0,
                pose,
                image,
            });
        }
        let start_ns = base.nanos(clock.now_s());
        let statics = [
            (tf, foxglove::ned_in_map(start_ns)),
            (scene, foxglove::site_scene(site, start_ns)),
        ];
        for (channel_id, value) in statics {
            let header = MessageHeader {
                channel_id,
                sequence: 0,
                log_time: start_ns,
                publish_time: start_ns,
            };
            writer
                .write_to_known_channel(&header, value.to_string().as_bytes())
                .map_err(mcap)?;
        }

        // Every topic's bus entry before the writer starts: a refusal then leaves nothing
        // running.
        let entries = topics
            .iter()
            .map(|spec| bus.entry(spec))
            .collect::<Result<Vec<_>, _>>()?;
        let queue = Arc::new(Queue::default());
        queue.open.store(true, Ordering::Release);
        let thread = {
            let path = path.to_path_buf();
            let flush_every = options.flush_every;
            let queue = queue.clone();
            std::thread::Builder::new()
                .name("recorder".into())
                .spawn(move || {
                    let result = write_loop(writer, channels, &queue, flush_every, path);
                    if let Err(e) = &result {
                        // Stop taking messages no one will write, and say so now, not at close.
                        queue.close_taps();
                        queue
                            .entries
                            .lock()
                            .unwrap_or_else(|p| p.into_inner())
                            .clear();
                        tracing::error!("{e}; recording stopped");
                    }
                    result
                })
                .map_err(io)?
        };
        for (topic, entry) in entries.iter().enumerate() {
            tap(&**entry, topic, queue.clone(), clock.clone(), base);
        }
        Ok(Self {
            path: path.to_path_buf(),
            queue,
            thread: Some(thread),
        })
    }

    /// The file being written.
    pub fn path(&self) -> &Path {
        &self.path
    }

    /// Stops taking messages and finishes the file (its summary and index).
    pub fn close(mut self) -> Result<RecordStats, RecordError> {
        self.finish()
    }

    fn finish(&mut self) -> Result<RecordStats, RecordError> {
        // The taps outlive the recorder on the bus: they go quiet first.
        self.queue.close_taps();
        self.queue.closing.store(true, Ordering::Release);
        match self.thread.take() {
            Some(t) => {
                t.thread().unpark();
                t.join()
                    .unwrap_or_else(|_| Err(RecordError::Writer(self.path.clone())))
            }
            None => Err(RecordError::Writer(self.path.clone())),
        }
    }
}

impl Drop for Recorder {
    fn drop(&mut self) {
        if self.thread.is_some()
            && let Err(e) = self.finish()
        {
            tracing::error!("{e}");
        }
    }
}

/// From the clock's time to the file's: the sim clock's own seconds since its start; for the
/// wall clock, Unix time, the clock's progress counted on from the start of the recording
/// (a wall clock at `factor` 20 reads 20 times Unix time, which no timestamp holds).
#[derive(Debug, Clone, Copy)]
struct TimeBase {
    clock_start_s: f64,
    unix_start_ns: f64,
}

impl TimeBase {
    fn new(clock: &Clock) -> Self {
        if clock.is_sim() {
            return Self {
                clock_start_s: 0.0,
                unix_start_ns: 0.0,
            };
        }
        let unix = std::time::SystemTime::now()
            .duration_since(std::time::UNIX_EPOCH)
            .map(|d| d.as_nanos() as f64)
            .unwrap_or(0.0);
        Self {
            clock_start_s: clock.now_s(),
            unix_start_ns: unix,
        }
    }

    fn nanos(&self, t_s: f64) -> u64 {
        (self.unix_start_ns + (t_s - self.clock_start_s) * 1e9)
            .round()
            .max(0.0) as u64
    }
}

fn tap(entry: &dyn ErasedTopic, topic: usize, queue: Arc<Queue>, clock: Clock, base: TimeBase) {
    // Lazy: the writer thread encodes, so the publisher pays only for a copy and a push.
    entry.tap_lazy(
        None,
        Box::new(move |msg| {
            let log_ns = base.nanos(clock.now_s());
            // Checked under the lock that closing takes: nothing pushed after the last batch.
            let mut entries = queue.entries.lock().unwrap_or_else(|p| p.into_inner());
            if queue.open.load(Ordering::Acquire) {
                entries.push(Entry { topic, log_ns, msg });
            }
        }),
    );
}

/// The writer thread: messages in, chunks out, a flush every `flush_every`.
fn write_loop(
    mut writer: Writer<BufWriter<File>>,
    mut channels: Vec<Channel>,
    queue: &Queue,
    flush_every: Duration,
    path: PathBuf,
) -> Result<RecordStats, RecordError> {
    let mcap = |source| RecordError::Mcap {
        path: path.clone(),
        source,
    };
    let mut messages = 2u64;
    let mut last_flush = Instant::now();
    let mut unflushed = true;
    let mut batch = Vec::new();
    loop {
        let closing = queue.closing.load(Ordering::Acquire);
        if !closing {
            std::thread::park_timeout(DRAIN_EVERY);
        }
        std::mem::swap(
            &mut *queue.entries.lock().unwrap_or_else(|p| p.into_inner()),
            &mut batch,
        );
        for Entry { topic, log_ns, msg } in batch.drain(..) {
            let json = match msg.encode() {
                Ok(json) => json,
                Err(e) => {
                    tracing::error!(
                        "recording {}: a message does not encode as JSON ({e}); left out",
                        path.display()
                    );
                    continue;
                }
            };
            if let Some(channel) = channels.get_mut(topic) {
                messages += write_message(
                    &mut writer,
                    channel,
                    log_ns,
                    &json,
                    (msg.downcast_ref(), msg.downcast_ref()),
                )
                .map_err(mcap)?;
                unflushed = true;
            }
        }
        if closing {
            break;
        }
        if last_flush.elapsed() >= flush_every {
            if unflushed {
                writer.flush().map_err(mcap)?;
                unflushed = false;
            }
            last_flush = Instant::now();
        }
    }
    writer.finish().map_err(mcap)?;
    drop(writer);
    let bytes = std::fs::metadata(&path)
        .map(|m| m.len())
        .map_err(|source| RecordError::Io {
            path: path.clone(),
            source,
        })?;
    Ok(RecordStats {
        path,
        messages,
        bytes,
    })
}

/// Writes one bus message and what is drawn from it; how many messages that made.
fn write_message(
    writer: &mut Writer<BufWriter<File>>,
    channel: &mut Channel,
    log_ns: u64,
    json: &[u8],
    (nav, image): (Option<&NavState>, Option<&CameraImage>),
) -> Result<u64, mcap::McapError> {
    let put = |writer: &mut Writer<_>, channel_id: u16, sequence: u32, data: &[u8]| {
        let header = MessageHeader {
            channel_id,
            sequence,
            log_time: log_ns,
            publish_time: log_ns,
        };
        writer.write_to_known_channel(&header, data)
    };
    channel.sequence = channel.sequence.wrapping_add(1);
    put(writer, channel.id, channel.sequence, json)?;
    let mut written = 1;
    if let (Some(id), Some(image)) = (channel.image, image) {
        let encoded =
            serde_json::to_vec(&foxglove::compressed_image(image, log_ns)).unwrap_or_default();
        put(writer, id, channel.sequence, &encoded)?;
        written += 1;
    }
    let (Some(pose), Some(nav)) = (&channel.pose, nav) else {
        return Ok(written);
    };
    if !nav.position_known {
        return Ok(written);
    }
    let encoded = serde_json::to_vec(&foxglove::pose_in_frame(nav, log_ns)).unwrap_or_default();
    put(writer, pose.pose, channel.sequence, &encoded)?;
    written += 1;
    if let Some(tf) = pose.transform {
        let encoded =
            serde_json::to_vec(&foxglove::vehicle_transform(nav, log_ns)).unwrap_or_default();
        put(writer, tf, channel.sequence, &encoded)?;
        written += 1;
    }
    Ok(written)
}
