//! ArduSub's conventions, in one place for the backend that flies it and the simulator that
//! plays it (`sim-serve --as ardusub`). Sources: ArduPilot `ArduSub/mode.h` (mode numbers),
//! `ArduSub/joystick.cpp` `transform_manual_control_to_rc_override` (pilot input),
//! `GCS_MAVLink_Sub.cpp` (heartbeat).
//!
//! MANUAL_CONTROL as ArduSub reads it: `x` forward, `y` right, `r` yaw clockwise seen from
//! above, each in -1000..1000; `z` vertical in 0..1000 with 500 neutral and **1000 up**. Our
//! wrench has heave positive down, so `z = 500 - 500 heave`. ArduSub takes it only from its
//! ground station's system id (`MAV_GCS_SYSID`, `SYSID_MYGCS` before 4.7; 255 by default)
//! and only when `target` is its own system id, and scales it by the pilot gain (0.5 at
//! boot): the vehicle gives its whole thrust to a full input only with the gain at 100 %.

use aquachat_runtime::msg::{VehicleMode, Wrench};

/// ArduSub's flight modes (HEARTBEAT `custom_mode`).
pub mod mode {
    /// Roll and pitch held level; yaw input is a rate demand.
    pub const STABILIZE: u32 = 0;
    /// Body rates.
    pub const ACRO: u32 = 1;
    /// Depth hold ("ALT_HOLD"): vertical input is a climb rate.
    pub const ALT_HOLD: u32 = 2;
    /// Mission.
    pub const AUTO: u32 = 3;
    /// Position targets from a ground station; needs a position estimate.
    pub const GUIDED: u32 = 4;
    /// Circle.
    pub const CIRCLE: u32 = 7;
    /// Rise to the surface (then ALT_HOLD by itself).
    pub const SURFACE: u32 = 9;
    /// Position hold; needs a position estimate.
    pub const POSHOLD: u32 = 16;
    /// Thrust straight from the pilot's input (the mode at boot).
    pub const MANUAL: u32 = 19;
    /// Motor direction detection.
    pub const MOTOR_DETECT: u32 = 20;
    /// Hold the distance to the bottom.
    pub const SURFTRAK: u32 = 21;
}

/// HEARTBEAT `base_mode` bit: armed.
pub const ARMED_FLAG: u8 = 128;

/// ArduSub's name of a mode number, as its ground stations show it.
pub fn mode_name(custom_mode: u32) -> &'static str {
    match custom_mode {
        mode::STABILIZE => "STABILIZE",
        mode::ACRO => "ACRO",
        mode::ALT_HOLD => "ALT_HOLD",
        mode::AUTO => "AUTO",
        mode::GUIDED => "GUIDED",
        mode::CIRCLE => "CIRCLE",
        mode::SURFACE => "SURFACE",
        mode::POSHOLD => "POSHOLD",
        mode::MANUAL => "MANUAL",
        mode::MOTOR_DETECT => "MOTORDETECT",
        mode::SURFTRAK => "SURFTRAK",
        _ => "UNKNOWN",
    }
}

/// Our mode of an ArduSub mode number.
pub fn vehicle_mode(custom_mode: u32) -> VehicleMode {
    match custom_mode {
        mode::MANUAL => VehicleMode::Manual,
        mode::STABILIZE => VehicleMode::Stabilize,
        mode::ALT_HOLD => VehicleMode::DepthHold,
        mode::POSHOLD => VehicleMode::PositionHold,
        mode::GUIDED => VehicleMode::Guided,
        mode::SURFACE => VehicleMode::Surface,
        _ => VehicleMode::Other,
    }
}

/// ArduSub's mode number for one of ours; `None` for [`VehicleMode::Other`].
pub fn mode_number(mode: VehicleMode) -> Option<u32> {
    match mode {
        VehicleMode::Manual => Some(mode::MANUAL),
        VehicleMode::Stabilize => Some(mode::STABILIZE),
        VehicleMode::DepthHold => Some(mode::ALT_HOLD),
        VehicleMode::PositionHold => Some(mode::POSHOLD),
        VehicleMode::Guided => Some(mode::GUIDED),
        VehicleMode::Surface => Some(mode::SURFACE),
        VehicleMode::Other => None,
    }
}

/// The modes that need a position estimate (ArduSub refuses them without one).
pub fn needs_position(mode: VehicleMode) -> bool {
    matches!(mode, VehicleMode::PositionHold | VehicleMode::Guided)
}

/// Pilot input axes as MANUAL_CONTROL carries them.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct PilotInput {
    /// Forward, -1000..1000.
    pub x: i16,
    /// Right, -1000..1000.
    pub y: i16,
    /// Vertical, 0..1000, 500 neutral, 1000 up.
    pub z: i16,
    /// Yaw clockwise, -1000..1000.
    pub r: i16,
}

impl PilotInput {
    /// No input: what keeps ArduSub's pilot-input failsafe quiet while nothing moves.
    pub const NEUTRAL: PilotInput = PilotInput {
        x: 0,
        y: 0,
        z: 500,
        r: 0,
    };

    /// The input for a normalised wrench (clamped first).
    pub fn from_wrench(w: Wrench) -> Self {
        let w = w.clamped();
        let axis = |v: f64| (v * 1000.0).round() as i16;
        PilotInput {
            x: axis(w.surge),
            y: axis(w.sway),
            z: (500.0 - 500.0 * w.heave).round() as i16,
            r: axis(w.yaw),
        }
    }

    /// The wrench this input asks for (out-of-range input clamped), as ArduSub reads it.
    pub fn wrench(self) -> Wrench {
        let axis = |v: i16| (f64::from(v) / 1000.0).clamp(-1.0, 1.0);
        Wrench {
            surge: axis(self.x),
            sway: axis(self.y),
            heave: ((500.0 - f64::from(self.z)) / 500.0).clamp(-1.0, 1.0),
            yaw: axis(self.r),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn heave_down_is_z_below_500_and_the_mapping_goes_both_ways() {
        let w = Wrench {
            surge: 0.5,
            sway: -0.25,
            heave: 1.0,
            yaw: -1.0,
        };
        let p = PilotInput::from_wrench(w);
        assert_eq!(
            p,
            PilotInput {
                x: 500,
                y: -250,
                z: 0,
                r: -1000
            }
        );
        assert_eq!(p.wrench(), w);
        let up = PilotInput::from_wrench(Wrench {
            heave: -1.0,
            ..Wrench::ZERO
        });
        assert_eq!(up.z, 1000, "1000 is full up");
        assert_eq!(PilotInput::from_wrench(Wrench::ZERO), PilotInput::NEUTRAL);
        let wild = PilotInput::from_wrench(Wrench {
            surge: 9.0,
            sway: f64::NAN,
            ..Wrench::ZERO
        });
        assert_eq!((wild.x, wild.y), (1000, 0), "clamped, NaN is nothing");
    }

    #[test]
    fn every_mode_we_name_has_its_number_and_back() {
        for m in [
            VehicleMode::Manual,
            VehicleMode::Stabilize,
            VehicleMode::DepthHold,
            VehicleMode::PositionHold,
            VehicleMode::Guided,
            VehicleMode::Surface,
        ] {
            let n = mode_number(m).expect("a number");
            assert_eq!(vehicle_mode(n), m);
        }
        assert_eq!(mode_name(mode::SURFACE), "SURFACE");
        assert_eq!(vehicle_mode(mode::ACRO), VehicleMode::Other);
    }
}
