//! The autopilot's attitude hold, as ArduSub's STABILIZE and depth-hold modes do on a real
//! BlueROV2: a PD loop on roll and pitch from the AHRS, through the same thrusters.
//!
//! The Heavy's centre of buoyancy is only 1 cm above its centre of gravity, so its righting
//! moment (about 1.3 N m per radian) cannot hold the nose level against the Munk moment and
//! the horizontal thrusters' 8.5 cm offset: without this loop the simulated vehicle pitches
//! by 15 degrees at half a metre per second, as the real one would in MANUAL mode.

use super::Params;

/// Roll and pitch PD gains and limits.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct AttitudeHold {
    kp: [f64; 2],
    kd: [f64; 2],
    max_moment_n_m: f64,
}

impl AttitudeHold {
    /// Gains that give roll and pitch a natural frequency of `bandwidth_rad_s` and damping
    /// ratio `damping`, from the vehicle's inertia and added inertia.
    pub fn for_params(params: &Params, bandwidth_rad_s: f64, damping: f64) -> Self {
        let inertia = [
            params.inertia_kg_m2[0] + params.added_mass[3],
            params.inertia_kg_m2[1] + params.added_mass[4],
        ];
        let w = bandwidth_rad_s;
        Self {
            kp: inertia.map(|i| i * w * w),
            kd: inertia.map(|i| 2.0 * damping * w * i),
            max_moment_n_m: 15.0,
        }
    }

    /// Roll and pitch moments (N m) that bring the vehicle level.
    pub fn moments(&self, roll: f64, pitch: f64, p: f64, q: f64) -> [f64; 2] {
        let m = self.max_moment_n_m;
        let axis = |i: usize, angle: f64, rate: f64| {
            let v = -self.kp[i] * angle - self.kd[i] * rate;
            if v.is_finite() { v.clamp(-m, m) } else { 0.0 }
        };
        [axis(0, roll, p), axis(1, pitch, q)]
    }
}

#[cfg(test)]
mod tests {
    use super::super::{Params, Pose, SensorConfig, Sim};
    use super::*;
    use nalgebra::Vector6;

    /// Surges at half authority for 20 s; returns the largest pitch seen, rad.
    fn max_pitch(hold: Option<AttitudeHold>) -> f64 {
        let params = Params::heavy();
        let mut sim = Sim::new(
            params.clone(),
            SensorConfig::perfect(),
            Default::default(),
            1,
            Pose {
                position: [0.0, 0.0, 2.0],
                yaw: 0.0,
            },
        )
        .unwrap();
        let surge = 0.5 * sim.allocator().authority()[0];
        let mut worst: f64 = 0.0;
        for _ in 0..2000 {
            let t = sim.truth();
            let [roll, pitch, _] = t.euler();
            let [k, m] = hold.map_or([0.0; 2], |h| h.moments(roll, pitch, t.nu[3], t.nu[4]));
            // Heading held by a stiff yaw damper, so only pitch is free.
            let n = -2.0 * t.nu[5];
            sim.set_body_wrench(Vector6::new(surge, 0.0, 0.0, k, m, n));
            sim.step(0.01);
            worst = worst.max(pitch.abs());
        }
        worst
    }

    #[test]
    fn the_hold_keeps_the_heavy_level_where_it_would_pitch_on_its_own() {
        let free = max_pitch(None);
        let held = max_pitch(Some(AttitudeHold::for_params(&Params::heavy(), 4.0, 0.9)));
        assert!(free > 0.1, "free pitch {free}");
        assert!(held < 0.05, "held pitch {held}");
    }
}
