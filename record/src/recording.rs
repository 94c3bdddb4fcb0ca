//! Reading a recording back: its messages in the order they were published, and what the
//! recorder wrote about the run.
//!
//! A file whose writer was killed has no summary and may end inside a record: it is read from
//! the start up to the last whole chunk, and [`Recording::truncated`] says so.

use std::collections::BTreeMap;
use std::path::{Path, PathBuf};

use mcap::read::Options;
use mcap::records::Record;

use crate::foxglove;
use crate::recorder::METADATA_NAME;

/// Why a recording cannot be read.
#[derive(Debug, thiserror::Error)]
pub enum ReadError {
    /// The file could not be read.
    #[error("{path}: {source}")]
    Io {
        /// The file.
        path: PathBuf,
        /// What failed.
        source: std::io::Error,
    },
    /// Not an MCAP file, or broken before its first message.
    #[error("{path}: not a readable MCAP recording: {source}")]
    Mcap {
        /// The file.
        path: PathBuf,
        /// What failed.
        source: mcap::McapError,
    },
}

/// One recorded message of a bus topic.
#[derive(Debug, Clone, PartialEq)]
pub struct Recorded {
    /// The topic, as on the bus.
    pub topic: String,
    /// The type's name (the channel's schema name), e.g. `NavState`.
    pub type_name: String,
    /// The clock's time when it was published, ns (see the `log_time` metadata).
    pub log_ns: u64,
    /// The message, JSON.
    pub json: Vec<u8>,
}

/// A recording, read whole.
#[derive(Debug, Clone, Default)]
pub struct Recording {
    /// The bus messages, by publish time (in publish order where times are equal). The
    /// channels drawn for Foxglove (`tf`, `scene`, `*/pose`) are left out: they are made
    /// from these.
    pub messages: Vec<Recorded>,
    /// What the recorder wrote about the run (`clock`, `deployment`, ...).
    pub about: BTreeMap<String, String>,
    /// Set when the file ends early (its writer was killed): what stopped the reading.
    pub truncated: Option<String>,
}

impl Recording {
    /// Reads the file at `path`.
    pub fn read(path: &Path) -> Result<Self, ReadError> {
        let bytes = std::fs::read(path).map_err(|source| ReadError::Io {
            path: path.to_path_buf(),
            source,
        })?;
        Self::from_bytes(&bytes).map_err(|source| ReadError::Mcap {
            path: path.to_path_buf(),
            source,
        })
    }

    /// Reads a recording held in memory.
    pub fn from_bytes(bytes: &[u8]) -> Result<Self, mcap::McapError> {
        let mut out = Recording::default();
        let mut channels: BTreeMap<u16, (String, String)> = BTreeMap::new();
        let mut schemas: BTreeMap<u16, String> = BTreeMap::new();
        let flat =
            mcap::read::ChunkFlattener::new_with_options(bytes, Options::IgnoreEndMagic.into())?;
        for record in flat {
            let record = match record {
                Ok(r) => r,
                Err(e) => {
                    if out.messages.is_empty() && channels.is_empty() {
                        return Err(e);
                    }
                    out.truncated = Some(e.to_string());
                    break;
                }
            };
            match record {
                Record::Schema { header, .. } => {
                    schemas.insert(header.id, header.name);
                }
                Record::Channel(c) => {
                    let type_name = schemas.get(&c.schema_id).cloned().unwrap_or_default();
                    channels.insert(c.id, (c.topic, type_name));
                }
                Record::Metadata(m) if m.name == METADATA_NAME => out.about = m.metadata,
                Record::Message { header, data } => {
                    let Some((topic, type_name)) = channels.get(&header.channel_id) else {
                        continue;
                    };
                    if is_drawn(type_name) {
                        continue;
                    }
                    out.messages.push(Recorded {
                        topic: topic.clone(),
                        type_name: type_name.clone(),
                        log_ns: header.log_time,
                        json: data.into_owned(),
                    });
                }
                _ => {}
            }
        }
        // Chunks hold messages in publish order already; a stable sort keeps it for equal times.
        out.messages.sort_by_key(|m| m.log_ns);
        Ok(out)
    }

    /// The number of messages of each topic.
    pub fn counts(&self) -> BTreeMap<&str, usize> {
        let mut counts = BTreeMap::new();
        for m in &self.messages {
            *counts.entry(m.topic.as_str()).or_default() += 1;
        }
        counts
    }
}

fn is_drawn(type_name: &str) -> bool {
    [
        foxglove::POSE_IN_FRAME,
        foxglove::FRAME_TRANSFORM,
        foxglove::SCENE_UPDATE,
    ]
    .contains(&type_name)
}
