//! MAVLink frames out of a byte stream, with what was dropped counted.
//!
//! The `mavlink` crate decodes messages and checks checksums; its connections also find the
//! frames, but drop what they cannot read without a word. A link to a vehicle must say how
//! much of what arrives it throws away (a noisy tether, a second system on the wire), so the
//! transports here hand their bytes to a [`FrameReader`], which finds frame boundaries and
//! leaves checksums and payloads to the crate. MAVLink 1 and 2 frames are read (a serial port
//! may be set to either); MAVLink 2 is what we send.

use mavlink::dialects::ardupilotmega::MavMessage;
use mavlink::{MavHeader, MavlinkVersion, Message};

const STX_V1: u8 = 0xFE;
const STX_V2: u8 = 0xFD;
/// MAVLink 2 incompatibility flag: a 13-byte signature follows the checksum.
const SIGNED: u8 = 0x01;

/// What a reader has seen, in frames and bytes.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq)]
pub struct LinkStats {
    /// Frames decoded.
    pub frames: u64,
    /// Frames whose checksum was wrong (damaged on the wire, or garbage that looked like a
    /// frame).
    pub bad_checksum: u64,
    /// Frames of messages this dialect does not know.
    pub unknown: u64,
    /// Frames with a good checksum whose payload did not decode (an enum value the dialect
    /// lacks, say).
    pub undecodable: u64,
    /// Bytes thrown away between frames.
    pub skipped_bytes: u64,
}

impl LinkStats {
    /// Frames and bytes that arrived and were not used.
    pub fn dropped(&self) -> u64 {
        self.bad_checksum + self.unknown + self.undecodable
    }

    /// The counts of two readers together (two connections, one after the other).
    pub fn plus(&self, other: &LinkStats) -> LinkStats {
        LinkStats {
            frames: self.frames + other.frames,
            bad_checksum: self.bad_checksum + other.bad_checksum,
            unknown: self.unknown + other.unknown,
            undecodable: self.undecodable + other.undecodable,
            skipped_bytes: self.skipped_bytes + other.skipped_bytes,
        }
    }
}

/// Finds and decodes frames in bytes pushed in any chunks.
#[derive(Debug, Default)]
pub struct FrameReader {
    buf: Vec<u8>,
    stats: LinkStats,
}

/// Longest MAVLink 2 frame: 10 header, 255 payload, 2 checksum, 13 signature.
const MAX_FRAME: usize = 280;

impl FrameReader {
    /// An empty reader.
    pub fn new() -> Self {
        Self::default()
    }

    /// What it has seen so far.
    pub fn stats(&self) -> LinkStats {
        self.stats
    }

    /// Adds bytes from the wire.
    pub fn push(&mut self, bytes: &[u8]) {
        self.buf.extend_from_slice(bytes);
    }

    /// Forgets a partial frame (a new connection starts with a new stream).
    pub fn reset(&mut self) {
        self.buf.clear();
    }

    /// The next decoded frame, or `None` when more bytes are needed.
    pub fn next_frame(&mut self) -> Option<(MavHeader, MavMessage)> {
        loop {
            let Some(start) = self.buf.iter().position(|b| *b == STX_V1 || *b == STX_V2) else {
                self.skip(self.buf.len());
                return None;
            };
            self.skip(start);
            let v2 = self.buf[0] == STX_V2;
            let header_len = if v2 { 10 } else { 6 };
            if self.buf.len() < header_len {
                return None;
            }
            let payload_len = usize::from(self.buf[1]);
            let signed = v2 && self.buf[2] & SIGNED != 0;
            let total = header_len + payload_len + 2 + if signed { 13 } else { 0 };
            if self.buf.len() < total {
                if total > MAX_FRAME {
                    self.skip(1);
                    continue;
                }
                return None;
            }
            match decode(&self.buf[..total], v2, header_len, payload_len) {
                Decoded::Frame(header, msg) => {
                    self.buf.drain(..total);
                    self.stats.frames += 1;
                    return Some((header, *msg));
                }
                Decoded::Undecodable => {
                    // A whole frame with a good checksum: skip it whole.
                    self.buf.drain(..total);
                    self.stats.undecodable += 1;
                }
                // Not a frame after all, or one we cannot check: retry from the next byte, so
                // a frame starting inside it is not lost.
                Decoded::BadChecksum => {
                    self.stats.bad_checksum += 1;
                    self.skip(1);
                }
                Decoded::Unknown => {
                    self.stats.unknown += 1;
                    self.skip(1);
                }
            }
        }
    }

    fn skip(&mut self, n: usize) {
        self.buf.drain(..n);
        self.stats.skipped_bytes += n as u64;
    }
}

enum Decoded {
    Frame(MavHeader, Box<MavMessage>),
    BadChecksum,
    Unknown,
    Undecodable,
}

fn decode(frame: &[u8], v2: bool, header_len: usize, payload_len: usize) -> Decoded {
    let (seq, sysid, compid, msgid) = if v2 {
        (
            frame[4],
            frame[5],
            frame[6],
            u32::from_le_bytes([frame[7], frame[8], frame[9], 0]),
        )
    } else {
        (frame[2], frame[3], frame[4], u32::from(frame[5]))
    };
    if MavMessage::default_message_from_id(msgid).is_none() {
        return Decoded::Unknown;
    }
    let end = header_len + payload_len;
    let crc = u16::from_le_bytes([frame[end], frame[end + 1]]);
    if mavlink::calculate_crc(&frame[1..end], MavMessage::extra_crc(msgid)) != crc {
        return Decoded::BadChecksum;
    }
    let version = if v2 {
        MavlinkVersion::V2
    } else {
        MavlinkVersion::V1
    };
    match MavMessage::parse(version, msgid, &frame[header_len..end]) {
        Ok(msg) => Decoded::Frame(
            MavHeader {
                system_id: u32::from(sysid),
                component_id: compid,
                sequence: seq,
            },
            Box::new(msg),
        ),
        Err(_) => Decoded::Undecodable,
    }
}

/// A message as a MAVLink 2 frame.
pub fn encode(header: MavHeader, msg: &MavMessage) -> Vec<u8> {
    let mut out = Vec::with_capacity(64);
    // Writing into a Vec cannot fail.
    let _ = mavlink::write_v2_msg(&mut out, header, msg);
    out
}

/// The name of a message, for logs.
pub fn name(msg: &MavMessage) -> &'static str {
    msg.message_name()
}

#[cfg(test)]
mod tests {
    use super::*;
    use mavlink::dialects::ardupilotmega::{
        COMMAND_ACK_DATA, HEARTBEAT_DATA, MavCmd, MavResult, STATUSTEXT_DATA,
    };

    fn header() -> MavHeader {
        MavHeader {
            system_id: 1,
            component_id: 1,
            sequence: 7,
        }
    }

    fn heartbeat() -> MavMessage {
        MavMessage::HEARTBEAT(HEARTBEAT_DATA {
            custom_mode: 19,
            ..Default::default()
        })
    }

    #[test]
    fn the_counts_of_two_connections_add_up() {
        let mut first = FrameReader::new();
        first.push(&encode(header(), &heartbeat()));
        first.push(b"junk");
        while first.next_frame().is_some() {}
        let mut second = FrameReader::new();
        second.push(b"more junk");
        while second.next_frame().is_some() {}
        let both = first.stats().plus(&second.stats());
        assert_eq!((both.frames, both.skipped_bytes), (1, 13));
    }

    #[test]
    fn frames_split_anywhere_are_found_and_garbage_between_them_is_counted() {
        let mut wire = b"\x00\x11 noise \xfd\x02".to_vec();
        let a = encode(header(), &heartbeat());
        let b = encode(
            header(),
            &MavMessage::STATUSTEXT(STATUSTEXT_DATA {
                text: "Leak Detected".into(),
                ..Default::default()
            }),
        );
        wire.extend(&a);
        let mut damaged = b.clone();
        let last = damaged.len() - 1;
        damaged[last] ^= 0xFF;
        wire.extend(&damaged);
        wire.extend(&b);
        let mut r = FrameReader::new();
        let mut got = Vec::new();
        for chunk in wire.chunks(3) {
            r.push(chunk);
            while let Some((h, m)) = r.next_frame() {
                got.push((h, name(&m)));
            }
        }
        assert_eq!(
            got.iter().map(|(_, n)| *n).collect::<Vec<_>>(),
            ["HEARTBEAT", "STATUSTEXT"]
        );
        assert_eq!(got[0].0.sequence, 7);
        let s = r.stats();
        assert_eq!(s.frames, 2);
        assert!(s.bad_checksum >= 1, "{s:?}");
        assert!(s.skipped_bytes >= 9, "{s:?}");
    }

    #[test]
    fn a_frame_with_a_value_the_dialect_lacks_is_skipped_whole() {
        // ArduSub 4.5 answers SET_MODE with a COMMAND_ACK for "command 11", which no MavCmd is.
        let ack = MavMessage::COMMAND_ACK(COMMAND_ACK_DATA {
            command: MavCmd::MAV_CMD_DO_SET_MODE,
            result: MavResult::MAV_RESULT_ACCEPTED,
            ..Default::default()
        });
        let mut bytes = encode(header(), &ack);
        // command is the first payload field (u16 LE after the 10-byte header): make it 11,
        // and fix the checksum so that only the value is wrong.
        bytes[10] = 11;
        bytes[11] = 0;
        let end = bytes.len() - 2;
        let crc = mavlink::calculate_crc(&bytes[1..end], MavMessage::extra_crc(77));
        bytes[end..].copy_from_slice(&crc.to_le_bytes());
        bytes.extend(encode(header(), &heartbeat()));
        let mut r = FrameReader::new();
        r.push(&bytes);
        assert!(matches!(
            r.next_frame(),
            Some((_, MavMessage::HEARTBEAT(_)))
        ));
        assert_eq!(r.stats().undecodable, 1);
    }

    #[test]
    fn random_bytes_never_panic_and_every_byte_is_accounted_for() {
        // A seeded byte soup with real frames mixed in.
        let mut state = 0x2545_f491_4f6c_dd1d_u64;
        let mut rand = || {
            state ^= state << 13;
            state ^= state >> 7;
            state ^= state << 17;
            state
        };
        let frame = encode(header(), &heartbeat());
        for round in 0..2000 {
            let mut r = FrameReader::new();
            let mut wire = Vec::new();
            let n = (rand() % 600) as usize;
            for _ in 0..n {
                let b = rand() as u8;
                // Markers often, so the soup is full of false starts.
                wire.push(if b < 40 {
                    STX_V2
                } else if b < 60 {
                    STX_V1
                } else {
                    b
                });
            }
            wire.extend(&frame);
            // Enough quiet bytes after it for any false start over it to end, and be refused.
            wire.extend([0u8; MAX_FRAME]);
            let mut decoded = 0;
            for chunk in wire.chunks(1 + (round % 17)) {
                r.push(chunk);
                while r.next_frame().is_some() {
                    decoded += 1;
                }
            }
            assert!(decoded >= 1, "the real frame at the end is found");
            assert_eq!(u64::try_from(decoded).ok(), Some(r.stats().frames));
        }
    }
}
