//! Blueye's conventions converted at the edge, and what the backend has heard made into
//! navigation and status. Pure: the session task applies messages, `update` asks.
//!
//! Blueye's motion input has our wrench's axes and signs (surge forward, sway right, heave
//! down, yaw clockwise), so it maps one to one. Its attitude is in degrees with yaw the
//! compass heading, which is our NED yaw in radians. Body rates come from its IMU
//! (CalibratedImuTel's gyroscope, body frame x forward, y right, z down: ours); where the
//! drone sends none, the yaw rate is taken from successive attitudes, as the depth rate is
//! always taken from successive depths.

use aquachat_runtime::backend::{Telemetry, VehicleError, check_reading};
use aquachat_runtime::msg::{
    Attitude, Battery, BodyRates, BodyVelocity, LinkState, NavState, Position, VehicleMode,
    VehicleStatus, Wrench, wrap_angle,
};
use aquachat_runtime::site::BasePose;

use super::proto::{self, MotionInput};

/// Our wrench as Blueye's motion input.
pub fn motion_of(w: Wrench) -> MotionInput {
    let w = w.clamped();
    MotionInput {
        surge: w.surge as f32,
        sway: w.sway as f32,
        heave: w.heave as f32,
        yaw: w.yaw as f32,
        ..Default::default()
    }
}

/// Blueye's motion input as our wrench (out of range or NaN input made safe).
pub fn wrench_of(m: &MotionInput) -> Wrench {
    Wrench {
        surge: f64::from(m.surge),
        sway: f64::from(m.sway),
        heave: f64::from(m.heave),
        yaw: f64::from(m.yaw),
    }
    .clamped()
}

/// Blueye's attitude (degrees) as ours (radians, yaw 0 north, clockwise).
pub fn attitude_of(a: &proto::Attitude) -> Attitude {
    Attitude {
        roll: wrap_angle(f64::from(a.roll).to_radians()),
        pitch: wrap_angle(f64::from(a.pitch).to_radians()),
        yaw: wrap_angle(f64::from(a.yaw).to_radians()),
    }
}

/// Ours as Blueye's.
pub fn blueye_attitude(a: &Attitude) -> proto::Attitude {
    proto::Attitude {
        roll: wrap_angle(a.roll).to_degrees() as f32,
        pitch: wrap_angle(a.pitch).to_degrees() as f32,
        yaw: wrap_angle(a.yaw).to_degrees() as f32,
    }
}

/// What the backend has heard.
#[derive(Debug, Clone, Default)]
pub struct Heard {
    /// Depth (m, down), its rate (m/s), when.
    pub depth: Option<(f64, f64, f64)>,
    /// Attitude, yaw rate from successive attitudes, when.
    pub attitude: Option<(Attitude, f64, f64)>,
    /// Body rates from the IMU's gyroscope, and when.
    pub gyro: Option<(BodyRates, f64)>,
    /// The rates taken from successive samples.
    depth_rate: RateTracker,
    yaw_rate: RateTracker,
    /// Battery.
    pub battery: Option<Battery>,
    /// Depth, heading, position held by the drone itself.
    pub modes: proto::ControlMode,
    /// A valid position estimate, and when.
    pub position: Option<(proto::PositionEstimate, f64)>,
    /// Our client id on the drone, once connected.
    pub client_id: Option<u32>,
    /// Who holds control now (0: nobody), from the drone.
    pub in_control: Option<u32>,
    /// Who that is, in words, when it is not us.
    pub holder: Option<String>,
}

/// Samples closer than this give no rate (the same sample twice); farther apart than the
/// longest gap, the rate starts again.
const MIN_DT_S: f64 = 1e-3;
const MAX_DT_S: f64 = 1.0;

/// A rate out of noisy samples: an alpha-beta tracker (a steady-state Kalman filter of a
/// constant-rate model). The difference of two samples 50 ms apart is mostly noise (1 cm of
/// depth noise is 0.28 m/s); with these gains, at 20 samples a second and 1 cm of noise, the
/// rate is within 7 mm/s and follows a steady climb without lag.
#[derive(Debug, Clone, Copy, Default)]
pub struct RateTracker {
    value: f64,
    rate: f64,
    at_s: Option<f64>,
}

const ALPHA: f64 = 0.2;
const BETA: f64 = 0.02;

impl RateTracker {
    /// A sample at `t_s`; `wrap` for angles. Returns the rate.
    pub fn add(&mut self, x: f64, t_s: f64, wrap: bool) -> f64 {
        let diff = |a: f64, b: f64| if wrap { wrap_angle(a - b) } else { a - b };
        match self.at_s {
            Some(at) if t_s - at > MIN_DT_S && t_s - at < MAX_DT_S => {
                let dt = t_s - at;
                let predicted = self.value + self.rate * dt;
                let residual = diff(x, predicted);
                self.value = predicted + ALPHA * residual;
                if wrap {
                    self.value = wrap_angle(self.value);
                }
                self.rate += BETA / dt * residual;
            }
            Some(at) if t_s - at <= MIN_DT_S => return self.rate,
            _ => {
                self.value = x;
                self.rate = 0.0;
            }
        }
        self.at_s = Some(t_s);
        self.rate
    }
}

impl Heard {
    /// A depth heard at `now_s`.
    pub fn depth(&mut self, d: f64, now_s: f64) {
        let r = self.depth_rate.add(d, now_s, false);
        self.depth = Some((d, r, now_s));
    }

    /// An attitude heard at `now_s`.
    pub fn attitude(&mut self, a: Attitude, now_s: f64) {
        let r = self.yaw_rate.add(a.yaw, now_s, true);
        self.attitude = Some((a, r, now_s));
    }

    /// Someone else holds control of the drone (who, in words), or `None` while we do.
    pub fn control_lost(&self) -> Option<String> {
        match (self.client_id, self.in_control) {
            (Some(us), Some(holder)) if holder != us => Some(
                self.holder
                    .clone()
                    .unwrap_or_else(|| format!("client {holder}")),
            ),
            _ => None,
        }
    }

    /// Navigation and status at `now_s`, from an attitude and a depth no older than
    /// `timeout_s`; `origin` places the drone's position estimate (and its heading with it)
    /// in the site, when it is to be used; `who` names the drone in the error when a reading
    /// is missing or stale.
    pub fn telemetry(
        &self,
        origin: Option<&BasePose>,
        armed: bool,
        timeout_s: f64,
        now_s: f64,
        who: &str,
    ) -> Result<Telemetry, VehicleError> {
        check_reading(
            "attitude",
            self.attitude.map(|a| a.2),
            now_s,
            timeout_s,
            who,
        )?;
        check_reading("depth", self.depth.map(|d| d.2), now_s, timeout_s, who)?;
        let (Some((compass, yaw_rate, attitude_s)), Some((depth, depth_rate, depth_s))) =
            (self.attitude, self.depth)
        else {
            return Err(VehicleError::Connecting(format!("{who} not heard yet")));
        };
        let rates = self
            .gyro
            .filter(|(_, heard)| now_s - heard <= timeout_s)
            .map(|(r, _)| r)
            .unwrap_or(BodyRates {
                p: 0.0,
                q: 0.0,
                r: yaw_rate,
            });
        let estimate = origin.and_then(|o| {
            self.position
                .filter(|(p, heard)| p.is_valid && now_s - heard <= timeout_s)
                .map(|(p, _)| (o, p))
        });
        let (position, u, v) = match estimate {
            Some((o, p)) => {
                let (s, c) = o.yaw_deg.to_radians().sin_cos();
                let (n, e) = (f64::from(p.northing), f64::from(p.easting));
                (
                    Position::new(o.x + c * n - s * e, o.y + s * n + c * e, depth),
                    f64::from(p.surge_rate),
                    f64::from(p.sway_rate),
                )
            }
            None => (Position::new(0.0, 0.0, depth), 0.0, 0.0),
        };
        // The heading turns with the positions, whether an estimate came this time or not:
        // one frame for both, always.
        let yaw0 = origin.map_or(0.0, |o| o.yaw_deg.to_radians());
        let nav = NavState {
            stamp_s: attitude_s.min(depth_s),
            position,
            attitude: Attitude {
                yaw: wrap_angle(compass.yaw + yaw0),
                ..compass
            },
            velocity: BodyVelocity {
                u,
                v,
                w: depth_rate,
            },
            rates,
            position_known: estimate.is_some(),
        };
        let m = &self.modes;
        let mode = if m.station_keeping || m.weather_vaning {
            VehicleMode::PositionHold
        } else if m.auto_depth {
            VehicleMode::DepthHold
        } else {
            VehicleMode::Manual
        };
        let in_control = self.control_lost().is_none() && self.client_id.is_some();
        Ok(Telemetry {
            nav,
            status: VehicleStatus {
                stamp_s: now_s,
                armed: armed && in_control,
                mode,
                link: LinkState::Ok,
                battery: self.battery,
                leak: false,
                backend: "blueye".into(),
                autopilot_mode: Some(describe_modes(m)),
                link_error: None,
                failsafe: None,
                refused: None,
            },
            truth: None,
        })
    }
}

/// The drone's own control modes, in words.
pub fn describe_modes(m: &proto::ControlMode) -> String {
    let mut on = Vec::new();
    for (flag, name) in [
        (m.auto_depth, "auto depth"),
        (m.auto_heading, "auto heading"),
        (m.auto_altitude, "auto altitude"),
        (m.station_keeping, "station keeping"),
        (m.weather_vaning, "weather vaning"),
    ] {
        if flag {
            on.push(name);
        }
    }
    if on.is_empty() {
        "manual".into()
    } else {
        on.join(", ")
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn our_wrench_is_blueyes_motion_input_sign_for_sign() {
        // Heave positive is down and yaw positive clockwise on both sides (the SDK's
        // motion.py: "a positive set point makes the drone move downwards" / "rotate
        // clockwise").
        let w = Wrench {
            surge: 0.5,
            sway: -0.25,
            heave: 0.75,
            yaw: -1.0,
        };
        let m = motion_of(w);
        assert_eq!((m.surge, m.sway, m.heave, m.yaw), (0.5, -0.25, 0.75, -1.0));
        assert_eq!(wrench_of(&m), w);
        let wild = wrench_of(&MotionInput {
            surge: f32::NAN,
            heave: 7.0,
            ..Default::default()
        });
        assert_eq!((wild.surge, wild.heave), (0.0, 1.0));
    }

    #[test]
    fn a_compass_heading_in_degrees_is_ned_yaw_in_radians() {
        let east = attitude_of(&proto::Attitude {
            roll: 0.0,
            pitch: 0.0,
            yaw: 90.0,
        });
        assert!((east.yaw - std::f64::consts::FRAC_PI_2).abs() < 1e-6);
        let west = attitude_of(&proto::Attitude {
            yaw: -90.0,
            ..Default::default()
        });
        assert!((west.yaw + std::f64::consts::FRAC_PI_2).abs() < 1e-6);
        assert!((blueye_attitude(&east).yaw - 90.0).abs() < 1e-4);
    }

    #[test]
    fn rates_come_from_successive_samples_and_control_held_elsewhere_is_lost() {
        let mut h = Heard::default();
        // Descending at 1 m/s and turning clockwise at 20 deg/s across south, for 4 s.
        for k in 0..=80 {
            let t = 10.0 + f64::from(k) * 0.05;
            h.depth(2.0 + (t - 10.0), t);
            let yaw = (179.0 + 20.0 * (t - 10.0) + 180.0).rem_euclid(360.0) - 180.0;
            let a = proto::Attitude {
                yaw: yaw as f32,
                ..Default::default()
            };
            h.attitude(attitude_of(&a), t);
        }
        let t = h
            .telemetry(None, true, 2.0, 14.0, "the drone")
            .unwrap_or_else(|e| panic!("{e}"));
        assert!(
            (t.nav.velocity.w - 1.0).abs() < 0.01,
            "{:?}",
            t.nav.velocity
        );
        assert!(
            (t.nav.rates.r - 20f64.to_radians()).abs() < 0.01,
            "across 180 the short way: {}",
            t.nav.rates.r
        );
        assert!(!t.nav.position_known);
        assert!(!t.status.armed, "not connected: not ours to arm");
        h.client_id = Some(3);
        h.in_control = Some(3);
        assert!(
            h.telemetry(None, true, 2.0, 14.0, "the drone")
                .is_ok_and(|t| t.status.armed)
        );
        h.in_control = Some(7);
        h.holder = Some("Blueye App on a phone".into());
        assert_eq!(h.control_lost().as_deref(), Some("Blueye App on a phone"));
    }

    #[test]
    fn nothing_is_told_before_the_drone_has_said_it_nor_after_it_went_quiet() {
        let mut h = Heard::default();
        let told = |h: &Heard, now: f64| h.telemetry(None, true, 2.0, now, "the drone");
        assert!(
            matches!(told(&h, 0.0), Err(VehicleError::Connecting(w)) if w == "no attitude from the drone yet")
        );
        h.attitude(Attitude::default(), 0.0);
        assert!(
            matches!(told(&h, 0.0), Err(VehicleError::Connecting(w)) if w.contains("no depth"))
        );
        h.depth(3.0, 0.1);
        let t = told(&h, 0.5).unwrap_or_else(|e| panic!("{e}"));
        assert_eq!((t.nav.position.z, t.nav.stamp_s), (3.0, 0.0));
        h.depth(3.0, 2.5);
        assert!(
            matches!(told(&h, 2.5), Err(VehicleError::Link(w)) if w == "no attitude from the drone for 2.5 s"),
            "the depth goes on, the attitude stopped"
        );
    }

    #[test]
    fn the_heading_turns_with_the_position_estimate() {
        let mut h = Heard::default();
        h.attitude(
            attitude_of(&proto::Attitude {
                yaw: 0.0,
                ..Default::default()
            }),
            1.0,
        );
        h.depth(2.0, 1.0);
        h.position = Some((
            proto::PositionEstimate {
                northing: 1.0,
                surge_rate: 0.5,
                is_valid: true,
                ..Default::default()
            },
            1.0,
        ));
        // The estimate's north is the site's east.
        let origin = BasePose {
            x: 0.0,
            y: 0.0,
            z: 0.0,
            yaw_deg: 90.0,
        };
        let n = h
            .telemetry(Some(&origin), true, 2.0, 1.0, "the drone")
            .unwrap_or_else(|e| panic!("{e}"))
            .nav;
        assert!(
            n.position_known && (n.position.y - 1.0).abs() < 1e-6,
            "{n:?}"
        );
        assert!(
            (n.attitude.yaw - std::f64::consts::FRAC_PI_2).abs() < 1e-6,
            "heading the estimate's north is heading the site's east: {}",
            n.attitude.yaw
        );
        assert_eq!(n.velocity.u, 0.5, "surge is the body's, in any frame");
        // The estimate gone, the heading stays in the site's frame.
        h.position = None;
        let n = h
            .telemetry(Some(&origin), true, 2.0, 1.0, "the drone")
            .unwrap_or_else(|e| panic!("{e}"))
            .nav;
        assert!(!n.position_known && (n.attitude.yaw - std::f64::consts::FRAC_PI_2).abs() < 1e-6);
    }
}
