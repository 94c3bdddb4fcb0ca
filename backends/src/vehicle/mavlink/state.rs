//! What the backend has heard from ArduSub, and what it makes of it: navigation in the
//! site's frame, the vehicle's status, and whether the autopilot has taken the vehicle.
//! Pure: the receive task applies messages, `update` asks for a [`Telemetry`].

use std::collections::VecDeque;

use aquachat_runtime::backend::{Telemetry, VehicleError, check_reading};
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
/// ArduSub's heartbeat period, s: the heartbeat may be this much older than the link
/// timeout, so that one heartbeat lost on the wire is not a lost link while attitude and
/// depth still flow.
const HEARTBEAT_PERIOD_S: f64 = 1.0;
/// GLOBAL_POSITION_INT stands in for VFR_HUD's depth only once VFR_HUD has stopped this
/// long: the two disagree by a few millimetres, and taking both would make the depth jitter.
const HUD_GONE_S: f64 = 0.5;

/// A depth reading.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Depth {
    /// Depth, m, positive down.
    pub m: f64,
    /// Its rate, m/s, positive down.
    pub down_m_s: f64,
    /// When it was heard.
    pub at_s: f64,
    /// From VFR_HUD (else GLOBAL_POSITION_INT).
    pub from_hud: bool,
}

/// The newest of each message that matters.
#[derive(Debug, Clone, Default)]
pub struct Heard {
    /// Armed, mode number, when.
    pub heartbeat: Option<(bool, u32, f64)>,
    /// Attitude (NED) and body rates, and when.
    pub attitude: Option<(Attitude, BodyRates, f64)>,
    /// LOCAL_POSITION_NED: position and velocity, NED, in the vehicle's local frame, and when.
    pub local: Option<([f64; 3], [f64; 3], f64)>,
    /// Depth, from VFR_HUD or GLOBAL_POSITION_INT.
    pub depth: Option<Depth>,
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
                self.depth = Some(Depth {
                    m: -f64::from(v.alt),
                    down_m_s: -f64::from(v.climb),
                    at_s: now_s,
                    from_hud: true,
                });
            }
            MavMessage::GLOBAL_POSITION_INT(g)
                if self
                    .depth
                    .is_none_or(|d| !d.from_hud || now_s - d.at_s > HUD_GONE_S) =>
            {
                self.depth = Some(Depth {
                    m: -f64::from(g.relative_alt) / 1000.0,
                    down_m_s: f64::from(g.vz) / 100.0,
                    at_s: now_s,
                    from_hud: false,
                });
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

/// What ArduSub was told, to tell its own decisions from ours, and what it would not do.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct Intent {
    /// The mode we set, and when ArduSub accepted it.
    pub mode: Option<(u32, f64)>,
    /// Armed or not as we asked, and when ArduSub accepted it.
    pub armed: Option<(bool, f64)>,
    /// The last order refused or unanswered.
    pub refused: Option<Refusal>,
}

/// An order ArduSub did not carry out.
#[derive(Debug, Clone, PartialEq)]
pub struct Refusal {
    /// What happened, in words.
    pub said: String,
    /// What was asked: once the vehicle is so (a pilot did it another way), the refusal is
    /// old news.
    pub wanted: Wanted,
}

/// What an order asked for.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Wanted {
    /// Armed, or disarmed.
    Armed(bool),
    /// This mode.
    Mode(u32),
}

/// How the heard state is read.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Frame {
    /// Where positions come from.
    pub position: PositionSource,
    /// The local origin in the site's frame.
    pub origin: BasePose,
    /// Silence after which a message is stale, s.
    pub timeout_s: f64,
}

impl Heard {
    /// Navigation and status as of `now_s`, from messages no older than the timeout; `who`
    /// names the vehicle in the error when one is missing or stale. The navigation is stamped
    /// with when the older of its attitude and its depth was heard.
    pub fn telemetry(
        &self,
        intent: &Intent,
        frame: &Frame,
        now_s: f64,
        who: &str,
    ) -> Result<Telemetry, VehicleError> {
        let fresh = |what: &str, at: Option<f64>, max_age_s: f64| {
            check_reading(what, at, now_s, max_age_s, who)
        };
        fresh(
            "heartbeat",
            self.heartbeat.map(|h| h.2),
            frame.timeout_s + HEARTBEAT_PERIOD_S,
        )?;
        fresh("attitude", self.attitude.map(|a| a.2), frame.timeout_s)?;
        fresh("depth", self.depth.map(|d| d.at_s), frame.timeout_s)?;
        let (Some((armed, custom_mode, _)), Some((ned, rates, attitude_s)), Some(depth)) =
            (self.heartbeat, self.attitude, self.depth)
        else {
            return Err(VehicleError::Connecting(format!("{who} not heard yet")));
        };
        let yaw0 = frame.origin.yaw_deg.to_radians();
        let (s0, c0) = yaw0.sin_cos();
        let local = self
            .local
            .filter(|(_, _, at)| now_s - at <= frame.timeout_s)
            .filter(|_| frame.position == PositionSource::LocalPositionNed);
        let position = match local {
            Some((p, _, _)) => Position::new(
                frame.origin.x + c0 * p[0] - s0 * p[1],
                frame.origin.y + s0 * p[0] + c0 * p[1],
                depth.m,
            ),
            None => Position::new(0.0, 0.0, depth.m),
        };
        // Body velocity from the local frame's velocity and the local frame's yaw: the two
        // are in one frame, whatever the site's heading.
        let velocity = match local {
            Some((_, [vn, ve, vd], _)) => {
                let (s, c) = ned.yaw.sin_cos();
                BodyVelocity {
                    u: c * vn + s * ve,
                    v: -s * vn + c * ve,
                    w: vd,
                }
            }
            None => BodyVelocity {
                u: 0.0,
                v: 0.0,
                w: depth.down_m_s,
            },
        };
        let nav = NavState {
            stamp_s: attitude_s.min(depth.at_s),
            position,
            attitude: Attitude {
                yaw: wrap_angle(ned.yaw + yaw0),
                ..ned
            },
            velocity,
            rates,
            position_known: local.is_some(),
        };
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
            refused: intent
                .refused
                .as_ref()
                .filter(|r| match r.wanted {
                    Wanted::Armed(a) => a != armed,
                    Wanted::Mode(m) => m != custom_mode,
                })
                .map(|r| r.said.clone()),
        };
        Ok(Telemetry {
            nav,
            status,
            truth: None,
        })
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
        // SURFACE ends by itself in ALT_HOLD once up (`mode_surface.cpp`): that is our
        // order carried out, not the autopilot's own decision.
        let following = |wanted: u32| {
            wanted == custom_mode
                || (wanted == ardusub::mode::SURFACE && custom_mode == ardusub::mode::ALT_HOLD)
        };
        if let Some((wanted, asked)) = intent.mode
            && !following(wanted)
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
        ATTITUDE_DATA, HEARTBEAT_DATA, LOCAL_POSITION_NED_DATA, MavModeFlag, MavSeverity,
        STATUSTEXT_DATA, VFR_HUD_DATA,
    };

    const WHO: &str = "ArduSub";

    fn heartbeat(armed: bool, mode: u32) -> MavMessage {
        MavMessage::HEARTBEAT(HEARTBEAT_DATA {
            custom_mode: mode,
            base_mode: MavModeFlag::from_bits_retain(81 | if armed { 128 } else { 0 }),
            ..Default::default()
        })
    }

    fn attitude(yaw: f32) -> MavMessage {
        MavMessage::ATTITUDE(ATTITUDE_DATA {
            yaw,
            ..Default::default()
        })
    }

    fn hud(depth: f32) -> MavMessage {
        MavMessage::VFR_HUD(VFR_HUD_DATA {
            alt: -depth,
            ..Default::default()
        })
    }

    /// Heartbeat, attitude and depth at `t`: a vehicle that says all navigation needs.
    fn all_at(h: &mut Heard, t: f64) {
        h.apply(&heartbeat(true, ardusub::mode::STABILIZE), t);
        h.apply(&attitude(0.0), t);
        h.apply(&hud(2.0), t);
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

    fn nav(h: &Heard, f: &Frame, now: f64) -> NavState {
        h.telemetry(&Intent::default(), f, now, WHO)
            .unwrap_or_else(|e| panic!("{e}"))
            .nav
    }

    #[test]
    fn depth_is_the_negated_altitude_and_a_position_only_what_the_vehicle_reports() {
        let mut h = Heard::default();
        all_at(&mut h, 1.0);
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
        let none = nav(&h, &frame(PositionSource::None), 1.1);
        assert!(!none.position_known);
        assert_eq!(none.position.z, 3.5);
        assert!(
            (none.velocity.w + 0.2).abs() < 1e-6,
            "climbing is negative w"
        );
        let with = nav(&h, &frame(PositionSource::LocalPositionNed), 1.1);
        assert!(with.position_known);
        // The local frame turned 90 degrees: its north is the site's east.
        let p = with.position;
        assert!(
            (p.x - 9.0).abs() < 1e-6 && (p.y + 3.0).abs() < 1e-6,
            "{p:?}"
        );
        // Fresh attitude and depth, a position gone quiet.
        h.apply(&attitude(0.0), 3.4);
        h.apply(&hud(3.5), 3.4);
        h.apply(&heartbeat(true, ardusub::mode::STABILIZE), 3.4);
        let stale = nav(&h, &frame(PositionSource::LocalPositionNed), 3.5);
        assert!(!stale.position_known, "a position not heard for 2.5 s");
    }

    #[test]
    fn nothing_is_told_before_the_vehicle_has_said_it() {
        let mut h = Heard::default();
        let f = frame(PositionSource::None);
        let connecting = |h: &Heard, what: &str| {
            let e = h.telemetry(&Intent::default(), &f, 1.0, WHO).unwrap_err();
            assert!(
                matches!(&e, VehicleError::Connecting(w) if w.contains(what)),
                "{what}: {e}"
            );
        };
        connecting(&h, "heartbeat");
        h.apply(&heartbeat(false, ardusub::mode::MANUAL), 0.5);
        connecting(&h, "attitude");
        h.apply(&attitude(0.3), 0.5);
        connecting(&h, "depth");
        h.apply(&hud(4.0), 0.6);
        let t = h
            .telemetry(&Intent::default(), &f, 1.0, WHO)
            .unwrap_or_else(|e| panic!("{e}"));
        assert_eq!(t.nav.position.z, 4.0);
        assert_eq!(
            t.nav.stamp_s, 0.5,
            "as old as the older of attitude and depth"
        );
    }

    #[test]
    fn attitude_or_depth_gone_quiet_is_no_navigation_though_heartbeats_go_on() {
        let mut h = Heard::default();
        let f = frame(PositionSource::None);
        all_at(&mut h, 0.0);
        h.apply(&heartbeat(true, ardusub::mode::STABILIZE), 2.0);
        h.apply(&hud(2.0), 2.5);
        let e = h.telemetry(&Intent::default(), &f, 2.5, WHO).unwrap_err();
        assert!(
            matches!(&e, VehicleError::Link(w) if w == "no attitude from ArduSub for 2.5 s"),
            "{e}"
        );
        h.apply(&attitude(0.0), 2.5);
        assert!(h.telemetry(&Intent::default(), &f, 2.5, WHO).is_ok());
        // Depth: from VFR_HUD, and GLOBAL_POSITION_INT only once VFR_HUD has stopped.
        h.apply(&attitude(0.0), 4.4);
        h.apply(&heartbeat(true, ardusub::mode::STABILIZE), 4.4);
        let e = h.telemetry(&Intent::default(), &f, 4.6, WHO).unwrap_err();
        assert!(e.to_string().contains("no depth"), "{e}");
        let gpi = MavMessage::GLOBAL_POSITION_INT(
            mavlink::dialects::ardupilotmega::GLOBAL_POSITION_INT_DATA {
                relative_alt: -3000,
                vz: 10,
                ..Default::default()
            },
        );
        h.apply(&gpi, 4.6);
        let n = nav(&h, &f, 4.6);
        assert!((n.position.z - 3.0).abs() < 1e-9 && (n.velocity.w - 0.1).abs() < 1e-9);
        // A heartbeat lost on the wire is not a lost link; two are.
        h.apply(&attitude(0.0), 7.0);
        h.apply(&gpi, 7.0);
        assert!(h.telemetry(&Intent::default(), &f, 7.0, WHO).is_ok());
        let e = h.telemetry(&Intent::default(), &f, 7.5, WHO).unwrap_err();
        assert!(e.to_string().contains("no heartbeat"), "{e}");
    }

    #[test]
    fn yaw_is_turned_with_the_positions_and_body_velocity_stays_the_body_s() {
        let mut h = Heard::default();
        all_at(&mut h, 1.0);
        // Heading local north at 1 m/s; the local frame's north is the site's east.
        h.apply(&attitude(0.0), 1.0);
        h.apply(
            &MavMessage::LOCAL_POSITION_NED(LOCAL_POSITION_NED_DATA {
                vx: 1.0,
                ..Default::default()
            }),
            1.0,
        );
        let n = nav(&h, &frame(PositionSource::LocalPositionNed), 1.1);
        assert!(
            (n.attitude.yaw - std::f64::consts::FRAC_PI_2).abs() < 1e-9,
            "heading east in the site: {}",
            n.attitude.yaw
        );
        assert!(
            (n.velocity.u - 1.0).abs() < 1e-9 && n.velocity.v.abs() < 1e-9,
            "straight ahead: {:?}",
            n.velocity
        );
        // Turned to local east, moving local north: sliding to port.
        h.apply(&attitude(std::f32::consts::FRAC_PI_2), 1.1);
        let n = nav(&h, &frame(PositionSource::LocalPositionNed), 1.1);
        assert!((n.attitude.yaw.abs() - std::f64::consts::PI).abs() < 1e-6);
        assert!(
            n.velocity.u.abs() < 1e-6 && (n.velocity.v + 1.0).abs() < 1e-6,
            "{:?}",
            n.velocity
        );
        // And where positions are not used, the same turn of the heading.
        let n = nav(&h, &frame(PositionSource::None), 1.1);
        assert!((n.attitude.yaw.abs() - std::f64::consts::PI).abs() < 1e-6);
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
                face.control(&NavState::default());
            }
        }
        assert!(decoded > 1000, "{decoded} messages decoded");
        // Random heartbeats rarely decode (their enums): one that does, for a status.
        h.apply(&heartbeat(true, ardusub::mode::MANUAL), 0.7);
        let intent = Intent::default();
        let t = h
            .telemetry(&intent, &frame(PositionSource::LocalPositionNed), 0.8, WHO)
            .unwrap_or_else(|e| panic!("random messages of every kind came: {e}"));
        let n = &t.nav;
        for v in [
            n.position.x,
            n.position.y,
            n.position.z,
            n.attitude.yaw,
            n.velocity.u,
            n.velocity.w,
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
            refused: None,
        };
        let f = frame(PositionSource::None);
        let failsafe = |h: &mut Heard, t: f64| {
            h.apply(&attitude(0.0), t);
            h.apply(&hud(2.0), t);
            h.telemetry(&intent, &f, t, WHO)
                .unwrap_or_else(|e| panic!("{e}"))
                .status
                .failsafe
        };
        h.apply(&heartbeat(true, ardusub::mode::MANUAL), 1.0);
        assert_eq!(failsafe(&mut h, 1.0), None, "still following our order");
        h.apply(&heartbeat(true, ardusub::mode::STABILIZE), 2.0);
        assert_eq!(failsafe(&mut h, 3.0), None);
        h.apply(
            &MavMessage::STATUSTEXT(STATUSTEXT_DATA {
                severity: MavSeverity::MAV_SEVERITY_CRITICAL,
                text: "Leak Detected".into(),
                ..Default::default()
            }),
            10.0,
        );
        h.apply(&heartbeat(true, ardusub::mode::SURFACE), 10.1);
        h.apply(&attitude(0.0), 10.2);
        h.apply(&hud(2.0), 10.2);
        let t = h
            .telemetry(&intent, &f, 10.2, WHO)
            .unwrap_or_else(|e| panic!("{e}"));
        assert_eq!(
            t.status.failsafe.as_deref(),
            Some("ArduSub is in SURFACE mode, not STABILIZE as AquaChat set it (Leak Detected)")
        );
        assert!(t.status.leak);
        assert_eq!(t.status.autopilot_mode.as_deref(), Some("SURFACE"));
        h.apply(&heartbeat(false, ardusub::mode::STABILIZE), 40.0);
        assert_eq!(
            failsafe(&mut h, 40.0).as_deref(),
            Some("ArduSub disarmed the vehicle"),
            "an old warning explains nothing"
        );
    }

    #[test]
    fn surface_ending_in_depth_hold_at_the_top_is_our_order_carried_out() {
        let mut h = Heard::default();
        let intent = Intent {
            mode: Some((ardusub::mode::SURFACE, 0.0)),
            armed: Some((true, 0.0)),
            refused: None,
        };
        let f = frame(PositionSource::None);
        all_at(&mut h, 10.0);
        h.apply(&heartbeat(true, ardusub::mode::ALT_HOLD), 10.0);
        let t = h
            .telemetry(&intent, &f, 10.0, WHO)
            .unwrap_or_else(|e| panic!("{e}"));
        assert_eq!(t.status.failsafe, None);
        h.apply(&heartbeat(true, ardusub::mode::MANUAL), 10.0);
        assert!(
            h.telemetry(&intent, &f, 10.0, WHO)
                .is_ok_and(|t| t.status.failsafe.is_some()),
            "any other mode is still the autopilot's own"
        );
    }

    #[test]
    fn a_refusal_is_told_until_the_vehicle_does_what_was_asked() {
        let mut h = Heard::default();
        let f = frame(PositionSource::None);
        all_at(&mut h, 1.0);
        h.apply(&heartbeat(false, ardusub::mode::STABILIZE), 1.0);
        let intent = Intent {
            refused: Some(Refusal {
                said: "ArduSub refused to arm: denied".into(),
                wanted: Wanted::Armed(true),
            }),
            ..Intent::default()
        };
        let refused = |h: &Heard| {
            h.telemetry(&intent, &f, 1.0, WHO)
                .unwrap_or_else(|e| panic!("{e}"))
                .status
                .refused
        };
        assert_eq!(
            refused(&h).as_deref(),
            Some("ArduSub refused to arm: denied")
        );
        // Its pilot armed it from QGroundControl.
        h.apply(&heartbeat(true, ardusub::mode::STABILIZE), 1.0);
        assert_eq!(refused(&h), None);
    }
}
