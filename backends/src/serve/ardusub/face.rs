//! The simulated BlueROV2 as ArduSub shows itself to a ground station, as plain logic: frames
//! in, frames out, and the thrust the simulator should feel. Where a client would notice, it
//! behaves as ArduSub 4.5 does (sources in [`crate::vehicle::mavlink::ardusub`] and the
//! ArduPilot files named below):
//!
//! - a HEARTBEAT every second as a submarine with the ArduPilot autopilot (`type` 12,
//!   `autopilot` 3, `base_mode` 81, +128 armed, `custom_mode` the mode), `system_status`
//!   CRITICAL until pilot input first arrives and while the pilot-input failsafe is on;
//! - arming and mode changes by COMMAND_LONG, acknowledged (`MAV_CMD_COMPONENT_ARM_DISARM`,
//!   `MAV_CMD_DO_SET_MODE` with the custom-mode flag; an unknown mode fails with "No such
//!   mode"), and "Arming motors" / "Disarming motors";
//! - MANUAL_CONTROL only from the ground station's system id and only addressed to system 1
//!   (anything else is dropped without a word), axes as ArduSub reads them;
//! - the pilot-input failsafe (`failsafe.cpp`): no pilot input for 3 s, "Lost manual control",
//!   neutral input and disarmed; the ground station failsafe: armed and no word from the
//!   ground station for 2.5 s, "MYGCS: 255, heartbeat lost", disarmed;
//! - the streams ArduSub sends unasked (ATTITUDE and VFR_HUD at 10 Hz, GLOBAL_POSITION_INT
//!   and LOCAL_POSITION_NED at 3 Hz, SYS_STATUS at 2 Hz), and MAV_CMD_SET_MESSAGE_INTERVAL;
//! - the modes: MANUAL (thrust as given, no attitude hold), STABILIZE (roll and pitch held
//!   level), ALT_HOLD (vertical input is a climb rate, depth held at neutral), POSHOLD (also
//!   horizontal input a speed, position held at neutral), GUIDED (holds where it is; no
//!   position targets are served), SURFACE (up, then ALT_HOLD at the surface by itself).
//!
//! - what a ground station asks on connecting, as QGroundControl does: AUTOPILOT_VERSION
//!   (ArduSub 4.5.3, MAVLink 2), the parameters it runs on (read-only: a set is answered with
//!   the value in force), and an empty mission.
//!
//! Where it differs, on purpose: yaw input is thrust in every mode (ArduSub's STABILIZE
//! reads it as a rate), the pilot gain is 100 %, and buttons do nothing.

use std::collections::BTreeMap;

use aquachat_runtime::backend::Telemetry;
use aquachat_runtime::msg::{NavState, VehicleMode, Wrench, wrap_angle};
use mavlink::MavHeader;
use mavlink::dialects::ardupilotmega::{
    ATTITUDE_DATA, AUTOPILOT_VERSION_DATA, COMMAND_ACK_DATA, COMMAND_LONG_DATA,
    GLOBAL_POSITION_INT_DATA, HEARTBEAT_DATA, LOCAL_POSITION_NED_DATA, MISSION_COUNT_DATA,
    MavAutopilot, MavCmd, MavMessage, MavModeFlag, MavParamType, MavProtocolCapability, MavResult,
    MavSeverity, MavState, MavSysStatusSensor, MavType, PARAM_VALUE_DATA, STATUSTEXT_DATA,
    SYS_STATUS_DATA, VFR_HUD_DATA,
};

use crate::vehicle::mavlink::ardusub::{self, PilotInput, mode};

/// ArduSub's pilot-input failsafe timeout (`FS_PILOT_TIMEOUT`), s.
const PILOT_TIMEOUT_S: f64 = 3.0;
/// ArduSub 4.5's ground station failsafe timeout, s.
const GCS_TIMEOUT_S: f64 = 2.5;
/// Stick deadband around neutral, in input units (`THR_DZ`-like).
const DEADBAND: i32 = 50;

/// The parameters a ground station reads (the ones this face runs on), with their values.
const PARAMS: [(&str, f32); 6] = [
    ("SYSID_THISMAV", 1.0),
    ("SYSID_MYGCS", 255.0),
    ("FS_PILOT_INPUT", 2.0),
    ("FS_PILOT_TIMEOUT", 3.0),
    ("FS_GCS_ENABLE", 2.0),
    ("JS_GAIN_DEFAULT", 1.0),
];

const AUTOPILOT_VERSION: u32 = 148;
const ATTITUDE: u32 = 30;
const LOCAL_POSITION_NED: u32 = 32;
const GLOBAL_POSITION_INT: u32 = 33;
const VFR_HUD: u32 = 74;
const SYS_STATUS: u32 = 1;

/// Who the face is and whom it obeys.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct FaceConfig {
    /// The vehicle's system id (ArduSub's `MAV_SYSID`).
    pub sysid: u8,
    /// The only system whose pilot input counts (`MAV_GCS_SYSID`).
    pub gcs_sysid: u8,
}

impl Default for FaceConfig {
    fn default() -> Self {
        Self {
            sysid: 1,
            gcs_sysid: 255,
        }
    }
}

/// What the simulator should do now.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Control {
    /// The wrench.
    pub wrench: Wrench,
    /// Armed.
    pub armed: bool,
    /// Roll and pitch held level (everything but MANUAL).
    pub stabilize: bool,
}

/// The face's state.
#[derive(Debug, Clone)]
pub struct ArduSubFace {
    cfg: FaceConfig,
    boot_s: f64,
    mode: u32,
    armed: bool,
    pilot: PilotInput,
    pilot_s: Option<f64>,
    /// On from boot until the first input, as in ArduSub.
    pilot_failsafe: bool,
    gcs_s: Option<f64>,
    gcs_failsafe: bool,
    /// Stream periods by message id, s (absent: not sent).
    periods: BTreeMap<u32, f64>,
    next_due: BTreeMap<u32, f64>,
    next_heartbeat_s: f64,
    /// What ALT_HOLD, POSHOLD and GUIDED hold: depth, and north/east.
    hold_depth: Option<f64>,
    hold_position: Option<[f64; 2]>,
    out: Vec<MavMessage>,
}

fn default_periods() -> BTreeMap<u32, f64> {
    BTreeMap::from([
        (ATTITUDE, 0.1),
        (VFR_HUD, 0.1),
        (GLOBAL_POSITION_INT, 1.0 / 3.0),
        (LOCAL_POSITION_NED, 1.0 / 3.0),
        (SYS_STATUS, 0.5),
    ])
}

impl ArduSubFace {
    /// A vehicle that just booted: MANUAL, disarmed, no pilot yet.
    pub fn new(cfg: FaceConfig, now_s: f64) -> Self {
        Self {
            cfg,
            boot_s: now_s,
            mode: mode::MANUAL,
            armed: false,
            pilot: PilotInput::NEUTRAL,
            pilot_s: None,
            pilot_failsafe: true,
            gcs_s: None,
            gcs_failsafe: false,
            periods: default_periods(),
            next_due: BTreeMap::new(),
            next_heartbeat_s: now_s,
            hold_depth: None,
            hold_position: None,
            out: Vec::new(),
        }
    }

    /// The mode number.
    pub fn mode(&self) -> u32 {
        self.mode
    }

    /// Armed.
    pub fn armed(&self) -> bool {
        self.armed
    }

    /// A frame from a client: what it answers.
    pub fn receive(&mut self, from: &MavHeader, msg: &MavMessage, now_s: f64) -> Vec<MavMessage> {
        let from_gcs = from.system_id == u32::from(self.cfg.gcs_sysid);
        match msg {
            MavMessage::HEARTBEAT(_) if from_gcs => self.gcs_heard(now_s),
            MavMessage::MANUAL_CONTROL(m) if from_gcs && m.target == self.cfg.sysid => {
                self.gcs_heard(now_s);
                // Any i16 may come off the wire; ArduSub reads only its ranges.
                let axis = |v: i16| v.clamp(-1000, 1000);
                self.pilot = PilotInput {
                    x: axis(m.x),
                    y: axis(m.y),
                    z: m.z.clamp(0, 1000),
                    r: axis(m.r),
                };
                self.pilot_s = Some(now_s);
                self.pilot_failsafe = false;
            }
            // What a ground station asks on connecting (QGroundControl's sequence): the
            // parameters, the mission, the autopilot's version (a COMMAND_LONG, below).
            MavMessage::PARAM_REQUEST_LIST(r) if self.for_us(r.target_system) => {
                for i in 0..PARAMS.len() {
                    let msg = self.param_value(i);
                    self.out.push(msg);
                }
            }
            MavMessage::PARAM_REQUEST_READ(r) if self.for_us(r.target_system) => {
                let id = r.param_id.to_str().unwrap_or("");
                let found = usize::try_from(r.param_index)
                    .ok()
                    .filter(|i| *i < PARAMS.len())
                    .or_else(|| PARAMS.iter().position(|(name, _)| *name == id));
                if let Some(i) = found {
                    let msg = self.param_value(i);
                    self.out.push(msg);
                }
            }
            // Parameters here are read-only: a set is answered with the value in force.
            MavMessage::PARAM_SET(r) if self.for_us(r.target_system) => {
                let id = r.param_id.to_str().unwrap_or("");
                if let Some(i) = PARAMS.iter().position(|(name, _)| *name == id) {
                    let msg = self.param_value(i);
                    self.out.push(msg);
                }
            }
            MavMessage::MISSION_REQUEST_LIST(r) if self.for_us(r.target_system) => {
                self.out.push(MavMessage::MISSION_COUNT(MISSION_COUNT_DATA {
                    count: 0,
                    target_system: from.system_id as u8,
                    target_component: from.component_id,
                    mission_type: r.mission_type,
                    ..Default::default()
                }));
            }
            MavMessage::COMMAND_LONG(c) if self.for_us(c.target_system) => {
                let result = self.command(c, now_s);
                self.out.push(MavMessage::COMMAND_ACK(COMMAND_ACK_DATA {
                    command: c.command,
                    result,
                    target_system: from.system_id as u8,
                    target_component: from.component_id,
                    ..Default::default()
                }));
            }
            _ => {}
        }
        std::mem::take(&mut self.out)
    }

    fn for_us(&self, target_system: u8) -> bool {
        target_system == self.cfg.sysid || target_system == 0
    }

    /// Parameter `i` of [`PARAMS`], with the values this face runs on.
    fn param_value(&self, i: usize) -> MavMessage {
        let (name, default) = PARAMS[i];
        let value = match name {
            "SYSID_THISMAV" => f32::from(self.cfg.sysid),
            "SYSID_MYGCS" => f32::from(self.cfg.gcs_sysid),
            _ => default,
        };
        MavMessage::PARAM_VALUE(PARAM_VALUE_DATA {
            param_value: value,
            param_count: PARAMS.len() as u16,
            param_index: i as u16,
            param_id: name.into(),
            param_type: MavParamType::MAV_PARAM_TYPE_REAL32,
        })
    }

    fn gcs_heard(&mut self, now_s: f64) {
        self.gcs_s = Some(now_s);
        if std::mem::take(&mut self.gcs_failsafe) {
            self.text(MavSeverity::MAV_SEVERITY_WARNING, "GCS Failsafe Cleared");
        }
    }

    fn command(&mut self, c: &COMMAND_LONG_DATA, now_s: f64) -> MavResult {
        match c.command {
            MavCmd::MAV_CMD_COMPONENT_ARM_DISARM => {
                if c.param1 == 1.0 || c.param1 == 0.0 {
                    self.set_armed(c.param1 == 1.0);
                    MavResult::MAV_RESULT_ACCEPTED
                } else {
                    MavResult::MAV_RESULT_UNSUPPORTED
                }
            }
            MavCmd::MAV_CMD_DO_SET_MODE => {
                if (c.param1 as u32) & 1 == 0 {
                    return MavResult::MAV_RESULT_DENIED;
                }
                let number = c.param2 as u32;
                if ardusub::mode_name(number) == "UNKNOWN" {
                    self.text(
                        MavSeverity::MAV_SEVERITY_WARNING,
                        &format!("No such mode {number}"),
                    );
                    return MavResult::MAV_RESULT_FAILED;
                }
                self.set_mode(number, now_s);
                MavResult::MAV_RESULT_ACCEPTED
            }
            MavCmd::MAV_CMD_REQUEST_MESSAGE if c.param1 as u32 == AUTOPILOT_VERSION => {
                self.out.push(autopilot_version());
                MavResult::MAV_RESULT_ACCEPTED
            }
            MavCmd::MAV_CMD_REQUEST_MESSAGE
                if default_periods().contains_key(&(c.param1 as u32)) =>
            {
                // Sent with the next tick, which has the state to send.
                self.next_due.insert(c.param1 as u32, now_s);
                MavResult::MAV_RESULT_ACCEPTED
            }
            MavCmd::MAV_CMD_SET_MESSAGE_INTERVAL => {
                let id = c.param1 as u32;
                if c.param3 != 0.0 || !default_periods().contains_key(&id) {
                    return MavResult::MAV_RESULT_DENIED;
                }
                // Microseconds; 0 is the default rate, a negative interval stops it.
                let interval = f64::from(c.param2);
                if !interval.is_finite() {
                    return MavResult::MAV_RESULT_DENIED;
                }
                if interval == 0.0 {
                    self.periods.insert(id, default_periods()[&id]);
                } else if interval < 0.0 {
                    self.periods.remove(&id);
                } else {
                    self.periods.insert(id, (interval / 1e6).clamp(0.001, 60.0));
                }
                self.next_due.remove(&id);
                MavResult::MAV_RESULT_ACCEPTED
            }
            _ => MavResult::MAV_RESULT_UNSUPPORTED,
        }
    }

    fn set_armed(&mut self, armed: bool) {
        if armed != self.armed {
            self.armed = armed;
            self.text(
                MavSeverity::MAV_SEVERITY_INFO,
                if armed {
                    "Arming motors"
                } else {
                    "Disarming motors"
                },
            );
        }
    }

    fn set_mode(&mut self, number: u32, now_s: f64) {
        if number != self.mode {
            self.mode = number;
            self.hold_depth = None;
            self.hold_position = None;
            // ArduSub tells every mode change at once.
            self.next_heartbeat_s = now_s;
        }
    }

    fn text(&mut self, severity: MavSeverity, text: &str) {
        self.out.push(MavMessage::STATUSTEXT(STATUSTEXT_DATA {
            severity,
            text: text.into(),
            ..Default::default()
        }));
    }

    /// Time passes: failsafes, the heartbeat and the streams due.
    pub fn tick(&mut self, now_s: f64, t: &Telemetry) -> Vec<MavMessage> {
        if !self.pilot_failsafe && self.pilot_s.is_some_and(|at| now_s - at > PILOT_TIMEOUT_S) {
            self.pilot_failsafe = true;
            self.pilot = PilotInput::NEUTRAL;
            self.text(MavSeverity::MAV_SEVERITY_CRITICAL, "Lost manual control");
            self.set_armed(false);
        }
        if self.armed
            && !self.gcs_failsafe
            && self.gcs_s.is_some_and(|at| now_s - at > GCS_TIMEOUT_S)
        {
            self.gcs_failsafe = true;
            let text = format!("MYGCS: {}, heartbeat lost", self.cfg.gcs_sysid);
            self.text(MavSeverity::MAV_SEVERITY_WARNING, &text);
            self.set_armed(false);
        }
        if self.mode == mode::SURFACE && t.nav.position.z < 0.05 {
            // ArduSub's own move once up (`mode_surface.cpp`).
            self.set_mode(mode::ALT_HOLD, now_s);
        }
        if now_s >= self.next_heartbeat_s {
            self.next_heartbeat_s = now_s + 1.0;
            self.out.push(self.heartbeat());
        }
        let due: Vec<u32> = self
            .periods
            .iter()
            .filter(|(id, _)| self.next_due.get(id).is_none_or(|at| now_s >= *at))
            .map(|(id, _)| *id)
            .collect();
        for id in due {
            let period = self.periods[&id];
            let next = self.next_due.get(&id).map_or(now_s, |at| at + period);
            // Behind (a slow step): skip ahead rather than burst.
            self.next_due
                .insert(id, if next <= now_s { now_s + period } else { next });
            if let Some(msg) = self.stream(id, now_s, t) {
                self.out.push(msg);
            }
        }
        std::mem::take(&mut self.out)
    }

    fn heartbeat(&self) -> MavMessage {
        let mut base = 81u8;
        if matches!(
            self.mode,
            mode::AUTO | mode::GUIDED | mode::CIRCLE | mode::POSHOLD
        ) {
            base |= 8;
        }
        if self.armed {
            base |= ardusub::ARMED_FLAG;
        }
        let status = if self.pilot_failsafe || self.gcs_failsafe {
            MavState::MAV_STATE_CRITICAL
        } else if self.armed {
            MavState::MAV_STATE_ACTIVE
        } else {
            MavState::MAV_STATE_STANDBY
        };
        MavMessage::HEARTBEAT(HEARTBEAT_DATA {
            custom_mode: self.mode,
            mavtype: MavType::MAV_TYPE_SUBMARINE,
            autopilot: MavAutopilot::MAV_AUTOPILOT_ARDUPILOTMEGA,
            base_mode: MavModeFlag::from_bits_retain(base),
            system_status: status,
            mavlink_version: 3,
        })
    }

    fn stream(&self, id: u32, now_s: f64, t: &Telemetry) -> Option<MavMessage> {
        let n = &t.nav;
        let boot_ms = ((now_s - self.boot_s).max(0.0) * 1000.0) as u32;
        let [vn, ve, vd] = world_velocity(n);
        Some(match id {
            ATTITUDE => MavMessage::ATTITUDE(ATTITUDE_DATA {
                time_boot_ms: boot_ms,
                roll: n.attitude.roll as f32,
                pitch: n.attitude.pitch as f32,
                yaw: n.attitude.yaw as f32,
                rollspeed: n.rates.p as f32,
                pitchspeed: n.rates.q as f32,
                yawspeed: n.rates.r as f32,
            }),
            VFR_HUD => MavMessage::VFR_HUD(VFR_HUD_DATA {
                groundspeed: vn.hypot(ve) as f32,
                alt: -n.position.z as f32,
                climb: -vd as f32,
                heading: wrap_angle(n.attitude.yaw).to_degrees().rem_euclid(360.0) as i16,
                throttle: 50,
                ..Default::default()
            }),
            GLOBAL_POSITION_INT => MavMessage::GLOBAL_POSITION_INT(GLOBAL_POSITION_INT_DATA {
                time_boot_ms: boot_ms,
                relative_alt: (-n.position.z * 1000.0) as i32,
                vx: (vn * 100.0) as i16,
                vy: (ve * 100.0) as i16,
                vz: (vd * 100.0) as i16,
                hdg: (wrap_angle(n.attitude.yaw).to_degrees().rem_euclid(360.0) * 100.0) as u16,
                ..Default::default()
            }),
            // The simulated BlueROV2 has a DVL and an acoustic fix: it knows where it is.
            LOCAL_POSITION_NED if n.position_known => {
                MavMessage::LOCAL_POSITION_NED(LOCAL_POSITION_NED_DATA {
                    time_boot_ms: boot_ms,
                    x: n.position.x as f32,
                    y: n.position.y as f32,
                    z: n.position.z as f32,
                    vx: vn as f32,
                    vy: ve as f32,
                    vz: vd as f32,
                })
            }
            SYS_STATUS => {
                let b = t.status.battery;
                MavMessage::SYS_STATUS(SYS_STATUS_DATA {
                    onboard_control_sensors_present: MavSysStatusSensor::empty(),
                    onboard_control_sensors_enabled: MavSysStatusSensor::empty(),
                    onboard_control_sensors_health: MavSysStatusSensor::empty(),
                    voltage_battery: b
                        .and_then(|b| b.voltage_v)
                        .map_or(u16::MAX, |v| (v * 1000.0) as u16),
                    current_battery: -1,
                    battery_remaining: b.map_or(-1, |b| b.percent.round() as i8),
                    ..Default::default()
                })
            }
            _ => return None,
        })
    }

    /// The thrust for the simulator, after the mode's own control.
    pub fn control(&mut self, nav: &NavState) -> Control {
        if !self.armed {
            return Control {
                wrench: Wrench::ZERO,
                armed: false,
                stabilize: self.mode != mode::MANUAL,
            };
        }
        let p = self.pilot;
        let mut w = p.wrench();
        // In i32: the input is clamped when it arrives, and this holds whatever it is.
        let near = |v: i16, centre: i32| (i32::from(v) - centre).abs() < DEADBAND;
        let neutral_z = near(p.z, 500);
        let neutral_xy = near(p.x, 0) && near(p.y, 0);
        match self.mode {
            mode::ALT_HOLD | mode::POSHOLD | mode::GUIDED | mode::SURFTRAK => {
                w.heave = self.depth_control(nav, neutral_z || self.mode == mode::GUIDED);
                if matches!(self.mode, mode::POSHOLD | mode::GUIDED) {
                    let hold = neutral_xy || self.mode == mode::GUIDED;
                    let [surge, sway] = self.position_control(nav, hold);
                    w.surge = surge;
                    w.sway = sway;
                }
            }
            mode::SURFACE => {
                w.heave = -0.8;
            }
            _ => {}
        }
        Control {
            wrench: w.clamped(),
            armed: true,
            stabilize: self.mode != mode::MANUAL,
        }
    }

    /// Vertical thrust: the depth held at neutral input, else a climb-rate demand.
    fn depth_control(&mut self, nav: &NavState, hold: bool) -> f64 {
        let world_w = world_velocity(nav)[2];
        if hold {
            let target = *self.hold_depth.get_or_insert(nav.position.z);
            (0.8 * (target - nav.position.z) - 0.8 * world_w).clamp(-0.6, 0.6)
        } else {
            self.hold_depth = None;
            // Full input is 0.5 m/s down or up.
            let demand = (500.0 - f64::from(self.pilot.z)) / 500.0 * 0.5;
            (1.5 * (demand - world_w)).clamp(-1.0, 1.0)
        }
    }

    /// Horizontal thrust, body frame: the position held at neutral input, else a speed
    /// demand.
    fn position_control(&mut self, nav: &NavState, hold: bool) -> [f64; 2] {
        let [vn, ve, _] = world_velocity(nav);
        let (s, c) = nav.attitude.yaw.sin_cos();
        let [fn_, fe] = if hold && nav.position_known {
            let t = *self
                .hold_position
                .get_or_insert([nav.position.x, nav.position.y]);
            [
                0.8 * (t[0] - nav.position.x) - 0.8 * vn,
                0.8 * (t[1] - nav.position.y) - 0.8 * ve,
            ]
        } else {
            self.hold_position = None;
            // Full input is 0.5 m/s, in the body frame.
            let (u, v) = (
                f64::from(self.pilot.x) / 1000.0 * 0.5,
                f64::from(self.pilot.y) / 1000.0 * 0.5,
            );
            let (dn, de) = (c * u - s * v, s * u + c * v);
            [1.5 * (dn - vn), 1.5 * (de - ve)]
        };
        [c * fn_ + s * fe, -s * fn_ + c * fe]
    }
}

/// What the face says it is: ArduSub 4.5.3 (official), MAVLink 2, parameters cast to float
/// as ArduPilot sends them.
fn autopilot_version() -> MavMessage {
    MavMessage::AUTOPILOT_VERSION(AUTOPILOT_VERSION_DATA {
        capabilities: MavProtocolCapability::MAV_PROTOCOL_CAPABILITY_MAVLINK2
            | MavProtocolCapability::MAV_PROTOCOL_CAPABILITY_PARAM_ENCODE_C_CAST,
        flight_sw_version: (4 << 24) | (5 << 16) | (3 << 8) | 255,
        uid: 0x00ac_0ac7,
        ..Default::default()
    })
}

/// Velocity over ground in the world frame (yaw only).
fn world_velocity(n: &NavState) -> [f64; 3] {
    let (s, c) = n.attitude.yaw.sin_cos();
    let v = &n.velocity;
    [c * v.u - s * v.v, s * v.u + c * v.v, v.w]
}

/// The mode the simulator's own autopilot flies: attitude held, or not.
pub fn sim_mode(control: &Control) -> VehicleMode {
    if control.stabilize {
        VehicleMode::Stabilize
    } else {
        VehicleMode::Manual
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use aquachat_runtime::msg::VehicleStatus;
    use mavlink::dialects::ardupilotmega::MANUAL_CONTROL_DATA;

    fn gcs() -> MavHeader {
        MavHeader {
            system_id: 255,
            component_id: 25,
            sequence: 0,
        }
    }

    fn telemetry(z: f64) -> Telemetry {
        let mut nav = NavState::default();
        nav.position.z = z;
        Telemetry {
            nav,
            status: VehicleStatus::default(),
            truth: None,
        }
    }

    fn command(command: MavCmd, p1: f32, p2: f32) -> MavMessage {
        MavMessage::COMMAND_LONG(COMMAND_LONG_DATA {
            command,
            param1: p1,
            param2: p2,
            target_system: 1,
            target_component: 1,
            ..Default::default()
        })
    }

    fn pilot(target: u8, z: i16) -> MavMessage {
        MavMessage::MANUAL_CONTROL(MANUAL_CONTROL_DATA {
            target,
            z,
            ..Default::default()
        })
    }

    fn acks(out: &[MavMessage]) -> Vec<(MavCmd, MavResult)> {
        out.iter()
            .filter_map(|m| match m {
                MavMessage::COMMAND_ACK(a) => Some((a.command, a.result)),
                _ => None,
            })
            .collect()
    }

    #[test]
    fn it_arms_changes_mode_and_answers_every_command() {
        let mut f = ArduSubFace::new(FaceConfig::default(), 0.0);
        let out = f.receive(
            &gcs(),
            &command(MavCmd::MAV_CMD_COMPONENT_ARM_DISARM, 1.0, 0.0),
            0.1,
        );
        assert_eq!(
            acks(&out),
            [(
                MavCmd::MAV_CMD_COMPONENT_ARM_DISARM,
                MavResult::MAV_RESULT_ACCEPTED
            )]
        );
        assert!(f.armed());
        let out = f.receive(&gcs(), &command(MavCmd::MAV_CMD_DO_SET_MODE, 1.0, 2.0), 0.2);
        assert_eq!(acks(&out)[0].1, MavResult::MAV_RESULT_ACCEPTED);
        assert_eq!(f.mode(), mode::ALT_HOLD);
        let out = f.receive(&gcs(), &command(MavCmd::MAV_CMD_DO_SET_MODE, 1.0, 5.0), 0.3);
        assert_eq!(acks(&out)[0].1, MavResult::MAV_RESULT_FAILED, "no mode 5");
        assert!(out.iter().any(|m| matches!(m, MavMessage::STATUSTEXT(t) if t.text.to_str().is_ok_and(|s| s == "No such mode 5"))));
        // A mode change is told at once.
        let beat = f.tick(0.3, &telemetry(1.0));
        assert!(beat.iter().any(|m| matches!(m, MavMessage::HEARTBEAT(h) if h.custom_mode == 2 && h.base_mode.bits() & 128 != 0)));
    }

    #[test]
    fn a_ground_station_connecting_gets_the_version_the_parameters_and_no_mission() {
        use mavlink::dialects::ardupilotmega::{
            MISSION_REQUEST_LIST_DATA, PARAM_REQUEST_LIST_DATA, PARAM_REQUEST_READ_DATA,
        };
        let mut f = ArduSubFace::new(FaceConfig::default(), 0.0);
        let out = f.receive(
            &gcs(),
            &command(MavCmd::MAV_CMD_REQUEST_MESSAGE, 148.0, 0.0),
            0.0,
        );
        assert!(out.iter().any(|m| matches!(m, MavMessage::AUTOPILOT_VERSION(v) if v.capabilities.contains(MavProtocolCapability::MAV_PROTOCOL_CAPABILITY_MAVLINK2))));
        let list = MavMessage::PARAM_REQUEST_LIST(PARAM_REQUEST_LIST_DATA {
            target_system: 1,
            target_component: 1,
        });
        let params: Vec<(String, f32, u16)> = f
            .receive(&gcs(), &list, 0.1)
            .into_iter()
            .filter_map(|m| match m {
                MavMessage::PARAM_VALUE(p) => Some((
                    p.param_id.to_str().unwrap_or("").to_string(),
                    p.param_value,
                    p.param_count,
                )),
                _ => None,
            })
            .collect();
        assert_eq!(params.len(), PARAMS.len());
        assert!(params.contains(&("SYSID_MYGCS".into(), 255.0, PARAMS.len() as u16)));
        let read = MavMessage::PARAM_REQUEST_READ(PARAM_REQUEST_READ_DATA {
            param_index: -1,
            target_system: 1,
            target_component: 1,
            param_id: "FS_PILOT_TIMEOUT".into(),
        });
        assert!(
            matches!(&f.receive(&gcs(), &read, 0.2)[..], [MavMessage::PARAM_VALUE(p)] if p.param_value == 3.0)
        );
        let missions = MavMessage::MISSION_REQUEST_LIST(MISSION_REQUEST_LIST_DATA {
            target_system: 1,
            target_component: 1,
            ..Default::default()
        });
        assert!(
            matches!(&f.receive(&gcs(), &missions, 0.3)[..], [MavMessage::MISSION_COUNT(c)] if c.count == 0)
        );
    }

    #[test]
    fn pilot_input_counts_only_from_the_ground_station_to_this_vehicle() {
        let mut f = ArduSubFace::new(FaceConfig::default(), 0.0);
        f.receive(
            &gcs(),
            &command(MavCmd::MAV_CMD_COMPONENT_ARM_DISARM, 1.0, 0.0),
            0.0,
        );
        let other = MavHeader {
            system_id: 254,
            ..gcs()
        };
        f.receive(&other, &pilot(1, 0), 0.1);
        f.receive(&gcs(), &pilot(0, 0), 0.1);
        assert_eq!(f.control(&NavState::default()).wrench, Wrench::ZERO);
        f.receive(&gcs(), &pilot(1, 0), 0.2);
        assert_eq!(
            f.control(&NavState::default()).wrench.heave,
            1.0,
            "z 0 is full down"
        );
    }

    #[test]
    fn pilot_input_at_the_ends_of_its_range_is_clamped_never_a_panic() {
        use mavlink::dialects::ardupilotmega::MANUAL_CONTROL_DATA;
        let mut f = ArduSubFace::new(FaceConfig::default(), 0.0);
        f.receive(
            &gcs(),
            &command(MavCmd::MAV_CMD_COMPONENT_ARM_DISARM, 1.0, 0.0),
            0.0,
        );
        let mut nav = NavState::default();
        nav.position.z = 2.0;
        for (v, z) in [
            (i16::MIN, i16::MIN),
            (i16::MAX, i16::MAX),
            (i16::MIN, i16::MAX),
        ] {
            let wild = MavMessage::MANUAL_CONTROL(MANUAL_CONTROL_DATA {
                target: 1,
                x: v,
                y: v,
                z,
                r: v,
                ..Default::default()
            });
            f.receive(&gcs(), &wild, 0.1);
            for m in [2.0, 16.0, 4.0, 9.0, 19.0, 0.0] {
                f.receive(&gcs(), &command(MavCmd::MAV_CMD_DO_SET_MODE, 1.0, m), 0.1);
                let w = f.control(&nav).wrench;
                for a in [w.surge, w.sway, w.heave, w.yaw] {
                    assert!((-1.0..=1.0).contains(&a), "{w:?}");
                }
            }
        }
        let full = f.control(&nav).wrench;
        assert_eq!(
            (full.surge, full.heave),
            (-1.0, -1.0),
            "full astern, full up"
        );
    }

    #[test]
    fn three_seconds_without_pilot_input_disarm_it() {
        let mut f = ArduSubFace::new(FaceConfig::default(), 0.0);
        let t = telemetry(2.0);
        let boot = f.tick(0.0, &t);
        assert!(boot.iter().any(|m| matches!(m, MavMessage::HEARTBEAT(h) if h.system_status == MavState::MAV_STATE_CRITICAL)), "critical until a pilot is heard");
        f.receive(
            &gcs(),
            &command(MavCmd::MAV_CMD_COMPONENT_ARM_DISARM, 1.0, 0.0),
            0.5,
        );
        f.receive(&gcs(), &pilot(1, 500), 1.0);
        f.receive(
            &gcs(),
            &MavMessage::HEARTBEAT(HEARTBEAT_DATA::default()),
            3.8,
        );
        assert!(
            f.tick(3.9, &t)
                .iter()
                .all(|m| !matches!(m, MavMessage::STATUSTEXT(_)))
        );
        assert!(f.armed());
        let out = f.tick(4.1, &t);
        assert!(!f.armed());
        assert!(out.iter().any(|m| matches!(m, MavMessage::STATUSTEXT(s) if s.text.to_str().is_ok_and(|s| s == "Lost manual control"))));
    }

    #[test]
    fn streams_follow_the_requested_interval() {
        let mut f = ArduSubFace::new(FaceConfig::default(), 0.0);
        // ATTITUDE at 50 Hz, LOCAL_POSITION_NED stopped.
        f.receive(
            &gcs(),
            &command(MavCmd::MAV_CMD_SET_MESSAGE_INTERVAL, 30.0, 20_000.0),
            0.0,
        );
        f.receive(
            &gcs(),
            &command(MavCmd::MAV_CMD_SET_MESSAGE_INTERVAL, 32.0, -1.0),
            0.0,
        );
        let t = telemetry(1.0);
        let mut attitudes = 0;
        let mut locals = 0;
        for k in 0..100 {
            for m in f.tick(f64::from(k) * 0.01, &t) {
                match m {
                    MavMessage::ATTITUDE(_) => attitudes += 1,
                    MavMessage::LOCAL_POSITION_NED(_) => locals += 1,
                    _ => {}
                }
            }
        }
        assert_eq!((attitudes, locals), (50, 0));
    }

    #[test]
    fn depth_hold_holds_at_neutral_and_surface_ends_in_depth_hold() {
        let mut f = ArduSubFace::new(FaceConfig::default(), 0.0);
        f.receive(
            &gcs(),
            &command(MavCmd::MAV_CMD_COMPONENT_ARM_DISARM, 1.0, 0.0),
            0.0,
        );
        f.receive(&gcs(), &command(MavCmd::MAV_CMD_DO_SET_MODE, 1.0, 2.0), 0.0);
        f.receive(&gcs(), &pilot(1, 500), 0.0);
        let mut nav = NavState::default();
        nav.position.z = 2.0;
        assert_eq!(f.control(&nav).wrench.heave, 0.0, "at the held depth");
        nav.position.z = 2.5;
        assert!(f.control(&nav).wrench.heave < 0.0, "pushed back up");
        f.receive(&gcs(), &command(MavCmd::MAV_CMD_DO_SET_MODE, 1.0, 9.0), 0.1);
        assert!(f.control(&nav).wrench.heave < 0.0);
        f.tick(0.2, &telemetry(0.0));
        assert_eq!(f.mode(), mode::ALT_HOLD);
    }
}
