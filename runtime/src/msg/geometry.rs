use schemars::JsonSchema;
use serde::{Deserialize, Serialize};

/// A position in the world frame (NED, metres).
#[derive(Debug, Clone, Copy, Default, PartialEq, Serialize, Deserialize, JsonSchema)]
pub struct Position {
    /// North, m.
    pub x: f64,
    /// East, m.
    pub y: f64,
    /// Down, m (depth below the surface).
    pub z: f64,
}

impl Position {
    /// A position from its north, east and down coordinates.
    pub const fn new(x: f64, y: f64, z: f64) -> Self {
        Self { x, y, z }
    }

    /// Straight-line distance to `other`.
    pub fn distance(&self, other: &Position) -> f64 {
        ((self.x - other.x).powi(2) + (self.y - other.y).powi(2) + (self.z - other.z).powi(2))
            .sqrt()
    }

    /// Distance to `other` in the horizontal plane.
    pub fn horizontal_distance(&self, other: &Position) -> f64 {
        (self.x - other.x).hypot(self.y - other.y)
    }
}

/// Attitude as roll, pitch, yaw (ZYX Euler angles, radians).
#[derive(Debug, Clone, Copy, Default, PartialEq, Serialize, Deserialize, JsonSchema)]
pub struct Attitude {
    /// Roll about body x, rad.
    pub roll: f64,
    /// Pitch about body y, rad.
    pub pitch: f64,
    /// Yaw about world z; 0 = north, positive clockwise seen from above, rad.
    pub yaw: f64,
}

/// Linear velocity in the body frame (FRD), m/s.
#[derive(Debug, Clone, Copy, Default, PartialEq, Serialize, Deserialize, JsonSchema)]
pub struct BodyVelocity {
    /// Surge (forward), m/s.
    pub u: f64,
    /// Sway (right), m/s.
    pub v: f64,
    /// Heave (down), m/s.
    pub w: f64,
}

/// Angular velocity in the body frame, rad/s.
#[derive(Debug, Clone, Copy, Default, PartialEq, Serialize, Deserialize, JsonSchema)]
pub struct BodyRates {
    /// Roll rate, rad/s.
    pub p: f64,
    /// Pitch rate, rad/s.
    pub q: f64,
    /// Yaw rate, rad/s.
    pub r: f64,
}

/// A position and a heading: what `move_to` and the trajectories aim at.
#[derive(Debug, Clone, Copy, Default, PartialEq, Serialize, Deserialize, JsonSchema)]
pub struct Pose {
    /// Where.
    pub position: Position,
    /// Heading, rad (0 = north).
    pub yaw: f64,
}

/// Wraps an angle to (-pi, pi].
pub fn wrap_angle(a: f64) -> f64 {
    let two_pi = std::f64::consts::TAU;
    let mut r = a % two_pi;
    if r <= -std::f64::consts::PI {
        r += two_pi;
    } else if r > std::f64::consts::PI {
        r -= two_pi;
    }
    r
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::f64::consts::PI;

    #[test]
    fn wrap_angle_lands_in_half_open_interval() {
        assert_eq!(wrap_angle(PI), PI);
        assert!((wrap_angle(-PI) - PI).abs() < 1e-12);
        assert!((wrap_angle(3.0 * PI) - PI).abs() < 1e-12);
        assert!((wrap_angle(0.5 + 4.0 * PI) - 0.5).abs() < 1e-12);
        assert!((wrap_angle(-0.5 - 2.0 * PI) + 0.5).abs() < 1e-12);
    }
}
