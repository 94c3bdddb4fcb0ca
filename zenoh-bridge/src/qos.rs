//! Quality of service per topic, chosen from the topic's name.
//!
//! - Control and navigation (`control/...`, `vehicle/...`, `nav/...`, `sim/...`): express
//!   (sent at once, never batched), real-time priority, and *drop* under congestion. A goal
//!   or a fix is worth nothing late; the next one supersedes it, and a congested tether
//!   must not queue stale ones in front of it. Inside a process these topics are already
//!   drop-oldest streams.
//! - Everything else (plans, commands, statuses, events, reports, summaries): reliable and
//!   *blocking* congestion control at data priority. A lost plan or status is a mission
//!   that silently does the wrong thing; these are rare and small, so waiting is cheap.

use zenoh::qos::{CongestionControl, Priority};

/// How the bridge publishes one topic.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Qos {
    /// Zenoh priority.
    pub priority: Priority,
    /// What happens when the link cannot keep up.
    pub congestion: CongestionControl,
    /// Skip batching.
    pub express: bool,
}

const REAL_TIME_PREFIXES: &[&str] = &["control/", "vehicle/", "nav/", "sim/"];

impl Qos {
    /// Control and navigation traffic.
    pub const REAL_TIME: Qos = Qos {
        priority: Priority::RealTime,
        congestion: CongestionControl::Drop,
        express: true,
    };

    /// Mission traffic.
    pub const RELIABLE: Qos = Qos {
        priority: Priority::Data,
        congestion: CongestionControl::Block,
        express: false,
    };

    /// The QoS of a topic.
    pub fn for_topic(name: &str) -> Qos {
        if REAL_TIME_PREFIXES.iter().any(|p| name.starts_with(p)) {
            Self::REAL_TIME
        } else {
            Self::RELIABLE
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn control_is_real_time_and_missions_are_reliable() {
        assert_eq!(Qos::for_topic("nav/state"), Qos::REAL_TIME);
        assert_eq!(Qos::for_topic("control/goal"), Qos::REAL_TIME);
        assert_eq!(Qos::for_topic("vehicle/command"), Qos::REAL_TIME);
        assert_eq!(Qos::for_topic("mission/plan"), Qos::RELIABLE);
        assert_eq!(Qos::for_topic("mission/status"), Qos::RELIABLE);
        assert_eq!(Qos::for_topic("navigator/x"), Qos::RELIABLE);
    }
}
