//! What the backend has heard from ArduSub, and what it makes of it: navigation in the
//! site's frame, the vehicle's status, and whether the autopilot has taken the vehicle.
//! Pure: the receive task applies messages, `update` asks for a [`Telemetry`].

use std::collections::VecDeque;

use aquachat_runtime::backend::Telemetry;
use aquachat_runtime::msg::{
    Attitude, Battery, BodyRates, BodyVelocity, LinkState, NavState, Position, VehicleStatus,
    wrap_angle,
};
use aquachat_runtime::site::BasePose;
use mavlink::dialects::ardupilotmega::MavMessage;

use super::ardusub::{self, ARMED_FLAG};
use super::config::PositionSource;

/// How long a STATUSTEXT warning explains what the autopilot does next, s.
const WARNING_FRESH_S: f64 = 10.0;
/// ArduSub repeats "Leak Detected" every 20 s while wet.
const LEAK_FRESH_S: f64 = 25.0;
/// How long the autopilot may take to follow our own mode or arming command, s.
const FOLLOW_GRACE_S: f64 = 3.0;

/// The newest of each message that matters.
#[derive(Debug, Clone, Default)]
pub struct Heard {
    /// Armed, mode number, when.
    pub heartbeat: Option<(bool, u32, f64)>,
    /// Attitude and body rates, and when.
    pub attitude: Option<(Attitude, BodyRates, f64)>,
    /// LOCAL_POSITION_NED: position and velocity, NED, in the vehicle's local frame, and when.
    pub local: Option<([f64; 3], [f64; 3], f64)>,
    /// Depth, m (positive down), from VFR_HUD or GLOBAL_POSITION_INT.
    pub depth_m: Option<f64>,
    /// Climb rate, m/s (positive up), from VFR_HUD.
    pub climb_m_s: Option<f64>,
    /// Battery, from SYS_STATUS.
    pub battery: Option<Battery>,
    /// Recent warnings (severity WARNING or worse), newest last, with when.
    pub warnings: VecDeque<(String, f64)>,
    /// When a leak was last reported.
    pub leak_s: Option<f64>,
}

impl Heard {
    /// Takes in a message from the autopilot, heard at `now_s`. A message whose numbers are
    /// not numbers (NaN, infinities: a well-formed frame can carry them) is dropped.
    pub fn apply(&mut self, msg: &MavMessage, now_s: f64) {
        let finite = |v: &[f32]| v.iter().all(|x| x.is_finite());
        match msg {
            MavMessage::ATTITUDE(a)
                if !finite(&[
                    a.roll,
                    a.pitch,
                    a.yaw,
                    a.rollspeed,
                    a.pitchspeed,
                    a.yawspeed,
                ]) => {}
            MavMessage::LOCAL_POSITION_NED(p) if !finite(&[p.x, p.y, p.z, p.vx, p.vy, p.vz]) => {}
            MavMessage::VFR_HUD(v) if !finite(&[v.alt, v.climb]) => {}
            MavMessage::HEARTBEAT(hb) => {
                let armed = hb.base_mode.bits() & ARMED_FLAG != 0;
                self.heartbeat = Some((armed, hb.custom_mode, now_s));
            }
            MavMessage::ATTITUDE(a) => {
                self.attitude = Some((
                    Attitude {
                        roll: f64::from(a.roll),
                        pitch: f64::from(a.pitch),
                        yaw: wrap_angle(f64::from(a.yaw)),
                    },
                    BodyRates {
                        p: f64::from(a.rollspeed),
                        q: f64::from(a.pitchspeed),
                        r: f64::from(a.yawspeed),
                    },
                    now_s,
                ))
            }
            MavMessage::LOCAL_POSITION_NED(p) => {
                self.local = Some((
                    [f64::from(p.x), f64::from(p.y), f64::from(p.z)],
                    [f64::from(p.vx), f64::from(p.vy), f64::from(p.vz)],
                    now_s,
                ))
            }
            // Both are negative under water (altitude above the surface).
            MavMessage::VFR_HUD(v) => {
                self.depth_m = Some(-f64::from(v.alt));
                self.climb_m_s = Some(f64::from(v.climb));
            }
            MavMessage::GLOBAL_POSITION_INT(g) if self.climb_m_s.is_none() => {
                self.depth_m = Some(-f64::from(g.relative_alt) / 1000.0);
            }
            // -1 and 65535 mean "not known": no charge is no battery report, not 0 %.
            MavMessage::SYS_STATUS(s) => {
                self.battery = (s.battery_remaining >= 0).then(|| Battery {
                    percent: f64::from(s.battery_remaining).min(100.0),
                    voltage_v: (s.voltage_battery != u16::MAX)
                        .then(|| f64::from(s.voltage_battery) / 1000.0),
                });
            }
            MavMessage::STATUSTEXT(t) => {
                let text = t.text.to_str().unwrap_or("").trim().to_string();
                // RFC 5424 levels: 0 emergency .. 4 warning .. 7 debug.
                if (t.severity as u8) <= 4 && !text.is_empty() {
                    if text.to_ascii_lowercase().contains("leak") {
                        self.leak_s = Some(now_s);
                    }
                    self.warnings.push_back((text, now_s));
                    if self.warnings.len() > 8 {
                        self.warnings.pop_front();
                    }
                }
            }
            _ => {}
        }
    }
}

/// What AquaChat last asked of the autopilot, to tell its own decisions from ours.
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct Intent {
    /// The mode we set, and when we asked.
    pub mode: Option<(u32, f64)>,
    /// Armed or not as we asked, and when.
    pub armed: Option<(bool, f64)>,
}

/// How the heard state is read.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Frame {
    /// Where positions come from.
    pub position: PositionSource,
    /// The local origin in the site's frame.
    pub origin: BasePose,
    /// Silence after which a position is stale, s.
    pub timeout_s: f64,
}

impl Heard {
    /// Navigation and status as of `now_s`. The navigation is stamped with when its
    /// attitude was heard: its age is the age of what the vehicle said (before any, it is
    /// stamped at the clock's origin, as old as can be, and nobody takes it for fresh).
    pub fn telemetry(&self, intent: &Intent, frame: &Frame, now_s: f64) -> Telemetry {
        let (attitude, rates, heard_s) =
            self.attitude
                .unwrap_or((Attitude::default(), BodyRates::default(), 0.0));
        let yaw0 = frame.origin.yaw_deg.to_radians();
        let (s0, c0) = yaw0.sin_cos();
        let local = self
            .local
            .filter(|(_, _, at)| now_s - at <= frame.timeout_s)
            .filter(|_| frame.position == PositionSource::LocalPositionNed);
        let (position, world_v) = match local {
            Some((p, v, _)) => (
                Position::new(
                    frame.origin.x + c0 * p[0] - s0 * p[1],
                    frame.origin.y + s0 * p[0] + c0 * p[1],
                    self.depth_m.unwrap_or(p[2]),
                ),
                Some([c0 * v[0] - s0 * v[1], s0 * v[0] + c0 * v[1], v[2]]),
            ),
            None => (Position::new(0.0, 0.0, self.depth_m.unwrap_or(0.0)), None),
        };
        let velocity = match world_v {
            // World to body, yaw only (roll and pitch are held near level).
            Some([vn, ve, vd]) => {
                let (s, c) = attitude.yaw.sin_cos();
                BodyVelocity {
                    u: c * vn + s * ve,
                    v: -s * vn + c * ve,
                    w: vd,
                }
            }
            None => BodyVelocity {
                u: 0.0,
                v: 0.0,
                w: -self.climb_m_s.unwrap_or(0.0),
            },
        };
        let nav = NavState {
            stamp_s: heard_s,
            position,
            attitude,
            velocity,
            rates,
            position_known: local.is_some(),
        };
        let (armed, custom_mode) = self
            .heartbeat
            .map(|(a, m, _)| (a, m))
            .unwrap_or((false, ardusub::mode::MANUAL));
        let status = VehicleStatus {
            stamp_s: now_s,
            armed,
            mode: ardusub::vehicle_mode(custom_mode),
            link: LinkState::Ok,
            battery: self.battery,
            leak: self.leak_s.is_some_and(|at| now_s - at <= LEAK_FRESH_S),
            backend: "mavlink".into(),
            autopilot_mode: Some(ardusub::mode_name(custom_mode).to_string()),
            link_error: None,
            failsafe: self.took_over(intent, now_s),
        };
        Telemetry {
            nav,
            status,
            truth: None,
        }
    }

    /// Whether ArduSub has taken the vehicle from us: a mode we did not set, or disarmed
    /// when we armed it, past the time it may take to follow us. In words, with the warning
    /// that explains it where one came.
    fn took_over(&self, intent: &Intent, now_s: f64) -> Option<String> {
        let (armed, custom_mode, _) = self.heartbeat?;
        let why = self
            .warnings
            .iter()
            .rev()
            .find(|(_, at)| now_s - at <= WARNING_FRESH_S)
            .map(|(text, _)| format!(" ({text})"))
            .unwrap_or_default();
        if let Some((wanted, asked)) = intent.mode
            && wanted != custom_mode
            && now_s - asked > FOLLOW_GRACE_S
        {
            return Some(format!(
                "ArduSub is in {} mode, not {} as AquaChat set it{why}",
                ardusub::mode_name(custom_mode),
                ardusub::mode_name(wanted)
            ));
        }
        if let Some((true, asked)) = intent.armed
            && !armed
            && now_s - asked > FOLLOW_GRACE_S
        {
            return Some(format!("ArduSub disarmed the vehicle{why}"));
        }
        None
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use mavlink::dialects::ardupilotmega::{
        HEARTBEAT_DATA, LOCAL_POSITION_NED_DATA, MavModeFlag, MavSeverity, STATUSTEXT_DATA,
        VFR_HUD_DATA,
    };

    fn heartbeat(armed: bool, mode: u32) -> MavMessage {
        MavMessage::HEARTBEAT(HEARTBEAT_DATA {
            custom_mode: mode,
            base_mode: MavModeFlag::from_bits_retain(81 | if armed { 128 } else { 0 }),
            ..Default::default()
        })
    }

    fn frame(position: PositionSource) -> Frame {
        Frame {
            position,
            origin: BasePose {
                x: 10.0,
                y: -5.0,
                z: 0.0,
                yaw_deg: 90.0,
            },
            timeout_s: 2.0,
        }
    }

    #[test]
    fn depth_is_the_negated_altitude_and_a_position_only_what_the_vehicle_reports() {
        let mut h = Heard::default();
        h.apply(
            &MavMessage::VFR_HUD(VFR_HUD_DATA {
                alt: -3.5,
                climb: 0.2,
                ..Default::default()
            }),
            1.0,
        );
        h.apply(
            &MavMessage::LOCAL_POSITION_NED(LOCAL_POSITION_NED_DATA {
                x: 2.0,
                y: 1.0,
                z: 3.4,
                vx: 0.5,
                ..Default::default()
            }),
            1.0,
        );
        let none = h.telemetry(&Intent::default(), &frame(PositionSource::None), 1.1);
        assert!(!none.nav.position_known);
        assert_eq!(none.nav.position.z, 3.5);
        assert!(
            (none.nav.velocity.w + 0.2).abs() < 1e-6,
            "climbing is negative w"
        );
        let with = h.telemetry(
            &Intent::default(),
            &frame(PositionSource::LocalPositionNed),
            1.1,
        );
        assert!(with.nav.position_known);
        // The local frame turned 90 degrees: its north is the site's east.
        let p = with.nav.position;
        assert!(
            (p.x - 9.0).abs() < 1e-6 && (p.y + 3.0).abs() < 1e-6,
            "{p:?}"
        );
        let stale = h.telemetry(
            &Intent::default(),
            &frame(PositionSource::LocalPositionNed),
            3.5,
        );
        assert!(!stale.nav.position_known, "a position not heard for 2.5 s");
    }

    #[test]
    fn every_message_of_the_dialect_with_random_payloads_leaves_the_state_sane() {
        use mavlink::{MavlinkVersion, Message};
        let mut state = 0x2545_f491_4f6c_dd1d_u64;
        let mut next = || {
            state ^= state << 13;
            state ^= state >> 7;
            state ^= state << 17;
            state
        };
        let mut h = Heard::default();
        let mut face = crate::serve::ardusub::face::ArduSubFace::new(Default::default(), 0.0);
        let header = mavlink::MavHeader {
            system_id: 255,
            component_id: 25,
            sequence: 0,
        };
        let mut decoded = 0;
        for id in 0..13_000u32 {
            if MavMessage::default_message_from_id(id).is_none() {
                continue;
            }
            for round in 0..8 {
                let payload: Vec<u8> = (0..255).map(|_| next() as u8).collect();
                let Ok(msg) = MavMessage::parse(MavlinkVersion::V2, id, &payload) else {
                    continue;
                };
                decoded += 1;
                let t = f64::from(round) * 0.1;
                h.apply(&msg, t);
                face.receive(&header, &msg, t);
            }
        }
        assert!(decoded > 1000, "{decoded} messages decoded");
        let intent = Intent::default();
        let t = h.telemetry(&intent, &frame(PositionSource::LocalPositionNed), 0.8);
        let n = &t.nav;
        for v in [
            n.position.x,
            n.position.y,
            n.position.z,
            n.attitude.yaw,
            n.velocity.u,
            n.rates.r,
        ] {
            assert!(v.is_finite(), "{n:?}");
        }
    }

    #[test]
    fn a_mode_we_did_not_set_is_the_autopilot_taking_over_and_says_why() {
        let mut h = Heard::default();
        let intent = Intent {
            mode: Some((ardusub::mode::STABILIZE, 0.0)),
            armed: Some((true, 0.0)),
        };
        h.apply(&heartbeat(true, ardusub::mode::MANUAL), 1.0);
        let f = frame(PositionSource::None);
        assert_eq!(
            h.telemetry(&intent, &f, 1.0).status.failsafe,
            None,
            "still following our order"
        );
        h.apply(&heartbeat(true, ardusub::mode::STABILIZE), 2.0);
        assert_eq!(h.telemetry(&intent, &f, 5.0).status.failsafe, None);
        h.apply(
            &MavMessage::STATUSTEXT(STATUSTEXT_DATA {
                severity: MavSeverity::MAV_SEVERITY_CRITICAL,
                text: "Leak Detected".into(),
                ..Default::default()
            }),
            10.0,
        );
        h.apply(&heartbeat(true, ardusub::mode::SURFACE), 10.1);
        let t = h.telemetry(&intent, &f, 10.2);
        assert_eq!(
            t.status.failsafe.as_deref(),
            Some("ArduSub is in SURFACE mode, not STABILIZE as AquaChat set it (Leak Detected)")
        );
        assert!(t.status.leak);
        assert_eq!(t.status.autopilot_mode.as_deref(), Some("SURFACE"));
        h.apply(&heartbeat(false, ardusub::mode::STABILIZE), 40.0);
        assert_eq!(
            h.telemetry(&intent, &f, 40.0).status.failsafe.as_deref(),
            Some("ArduSub disarmed the vehicle"),
            "an old warning explains nothing"
        );
    }
}
