//! Vehicle parameters and the two BlueROV2 presets.
//!
//! Heavy (8 thrusters): M. von Benzon, F. F. Sørensen, E. Uth, J. Jouffroy, J. Liniger and
//! S. Pedersen, "An Open-Source Benchmark Simulator: Control of a BlueROV2 Underwater Robot",
//! J. Mar. Sci. Eng. 10 (2022) 1898, Table A1 (hydrodynamics) and its thruster layout.
//!
//! Standard (6 thrusters): C.-J. Wu, "6-DoF Modelling and Control of a Remotely Operated
//! Vehicle", Master's thesis, Flinders University, 2018. See `Params::standard` for what is
//! taken from there and what is assumed.

use serde::{Deserialize, Serialize};

use super::{ConfigError, check_at_least, check_finite, check_positive};

/// One thruster: where it sits and which way its positive (forward, stronger) thrust pushes.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Thruster {
    /// Position of the thrust's point of action from the CG, body FRD, m.
    pub position_m: [f64; 3],
    /// Direction of the force on the vehicle for positive thrust, body FRD (normalised on use).
    pub direction: [f64; 3],
}

/// Everything the model needs to know about one vehicle. Damping and added-mass coefficients
/// are positive magnitudes (Fossen's `-X_u`, `-X_udot`, ...), ordered surge, sway, heave,
/// roll, pitch, yaw.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Params {
    /// Dry mass including ballast, kg.
    pub mass_kg: f64,
    /// Displaced volume, m^3; buoyancy `B = rho g V`.
    pub displaced_volume_m3: f64,
    /// Water density, kg/m^3.
    pub water_density_kg_m3: f64,
    /// Gravitational acceleration, m/s^2.
    pub gravity_m_s2: f64,
    /// Principal moments of inertia about the CG (Ix, Iy, Iz), kg m^2.
    pub inertia_kg_m2: [f64; 3],
    /// Added mass, kg (linear axes) and kg m^2 (angular axes).
    pub added_mass: [f64; 6],
    /// Linear damping, N s/m and N m s/rad.
    pub linear_damping: [f64; 6],
    /// Quadratic damping, N s^2/m^2 and N m s^2/rad^2.
    pub quadratic_damping: [f64; 6],
    /// Centre of buoyancy from the CG, body FRD, m (negative z = above the CG).
    pub buoyancy_centre_m: [f64; 3],
    /// Hull height, m, for the free surface: buoyancy falls linearly from full at
    /// `z = +h/2` to none at `z = -h/2`, so a buoyant vehicle floats instead of flying.
    /// 0 = always fully submerged (the plain Fossen model).
    pub hull_height_m: f64,
    /// Thruster layout; allocation order is this order.
    pub thrusters: Vec<Thruster>,
    /// Largest forward thrust of one thruster, N.
    pub thrust_forward_max_n: f64,
    /// Largest reverse thrust of one thruster, as a positive magnitude, N.
    pub thrust_reverse_max_n: f64,
    /// First-order lag from commanded to delivered thrust, s (0 = instantaneous).
    pub thruster_time_constant_s: f64,
    /// Axes the allocator controls (surge, sway, heave, roll, pitch, yaw); the others are
    /// left to passive stability.
    pub controlled_axes: [bool; 6],
}

/// Blue Robotics T200 at 16 V: 5.25 kgf forward, 4.1 kgf reverse (T200 datasheet).
const T200_FORWARD_N: f64 = 51.5;
const T200_REVERSE_N: f64 = 40.2;
const THRUSTER_TIME_CONSTANT_S: f64 = 0.05;
/// BlueROV2 and Heavy height, 254 mm (Blue Robotics specification).
const HULL_HEIGHT_M: f64 = 0.254;
const DIAGONAL: f64 = std::f64::consts::FRAC_1_SQRT_2;

/// The four vectored horizontal thrusters at the corners, 45 degrees to the centre line,
/// oriented so that forward thrust on all four moves the vehicle forward and each has the
/// long (0.1888 m) yaw arm of the von Benzon layout. `depth_m` is their z from the CG.
fn vectored_horizontals(depth_m: f64) -> [Thruster; 4] {
    let at = |x: f64, y: f64, dy: f64| Thruster {
        position_m: [x, y, depth_m],
        direction: [DIAGONAL, dy * DIAGONAL, 0.0],
    };
    [
        at(0.156, 0.111, -1.0),   // front starboard
        at(0.156, -0.111, 1.0),   // front port
        at(-0.156, 0.111, 1.0),   // rear starboard
        at(-0.156, -0.111, -1.0), // rear port
    ]
}

/// A vertical thruster whose forward thrust pushes the vehicle down (+z): the stronger
/// direction then works against positive buoyancy, as a pilot diving needs. Which way the
/// real props are mounted is not documented in the sources; authority is taken as the weaker
/// direction anyway (see `Allocator::authority`).
fn vertical(x: f64, y: f64) -> Thruster {
    Thruster {
        position_m: [x, y, 0.0],
        direction: [0.0, 0.0, 1.0],
    }
}

impl Params {
    /// BlueROV2 Heavy, von Benzon et al. 2022, Table A1, with rho = 1000 kg/m^3 and
    /// g = 9.82 m/s^2 as in that paper.
    ///
    /// Note: with these numbers `W = 132.57 N` and `B = 131.59 N`, so the vehicle is
    /// slightly *negatively* buoyant (`B - W = -0.98 N`) and sinks at about 2.6 cm/s with
    /// thrusters off (the linear + quadratic heave damping balance).
    ///
    /// Also: with `Y_vdot > X_udot` and no linear sway or yaw damping, straight surge is
    /// directionally unstable (Munk moment; e-folding ~1.5 s at 0.6 m/s). Without heading
    /// control the vehicle ends in a slow turn; any yaw loop removes it.
    ///
    /// Thruster positions: horizontals at (±0.156, ±0.111, 0.085) m and verticals at
    /// (±0.120, ±0.218, 0) m, the layout behind the von Benzon thruster matrix (its yaw arm
    /// 0.1888 m and roll/pitch arms 0.06 m follow from these).
    pub fn heavy() -> Self {
        let mut thrusters = vectored_horizontals(0.085).to_vec();
        thrusters.extend([
            vertical(0.120, 0.218),
            vertical(0.120, -0.218),
            vertical(-0.120, 0.218),
            vertical(-0.120, -0.218),
        ]);
        Self {
            mass_kg: 13.5,
            displaced_volume_m3: 0.0134,
            water_density_kg_m3: 1000.0,
            gravity_m_s2: 9.82,
            inertia_kg_m2: [0.26, 0.23, 0.37],
            added_mass: [6.36, 7.12, 18.68, 0.189, 0.135, 0.222],
            linear_damping: [13.7, 0.0, 33.0, 0.0, 0.8, 0.0],
            quadratic_damping: [141.0, 217.0, 190.0, 1.19, 0.47, 1.5],
            buoyancy_centre_m: [0.0, 0.0, -0.01],
            hull_height_m: HULL_HEIGHT_M,
            thrusters,
            thrust_forward_max_n: T200_FORWARD_N,
            thrust_reverse_max_n: T200_REVERSE_N,
            thruster_time_constant_s: THRUSTER_TIME_CONSTANT_S,
            controlled_axes: [true; 6],
        }
    }

    /// Standard BlueROV2 (6 thrusters, ArduSub "vectored" frame: surge, sway, heave, roll
    /// and yaw controllable; pitch is passive).
    ///
    /// From Wu 2018: mass 11.5 kg, buoyancy 114.8 N (here V = 0.0117 m^3 at rho = 1000,
    /// g = 9.82, so `B - W = +1.96 N`, close to Wu's +2 N), inertia (0.16, 0.16, 0.16) kg m^2,
    /// CB 2 cm above CG, added mass (5.5, 12.7, 14.57, 0.12, 0.12, 0.12), linear damping
    /// (4.03, 6.22, 5.18, 0.07, 0.07, 0.07), quadratic damping
    /// (18.18, 21.66, 36.99, 1.55, 1.55, 1.55).
    ///
    /// Assumed (uncertain): horizontal thrusters at (±0.156, ±0.111, 0) m, i.e. the Heavy's
    /// plan-view positions but level with the CG, because with the Heavy's 8.5 cm offset
    /// the uncontrolled pitch moment of full surge (~9.6 N m) would exceed the 2.3 N m the
    /// CB offset can right; verticals at (0, ±0.105, 0) m (from the open BlueROV2 Gazebo
    /// model, which puts them near mid-length at about ±0.105 m).
    pub fn standard() -> Self {
        let mut thrusters = vectored_horizontals(0.0).to_vec();
        thrusters.extend([vertical(0.0, 0.105), vertical(0.0, -0.105)]);
        Self {
            mass_kg: 11.5,
            displaced_volume_m3: 0.0117,
            water_density_kg_m3: 1000.0,
            gravity_m_s2: 9.82,
            inertia_kg_m2: [0.16, 0.16, 0.16],
            added_mass: [5.5, 12.7, 14.57, 0.12, 0.12, 0.12],
            linear_damping: [4.03, 6.22, 5.18, 0.07, 0.07, 0.07],
            quadratic_damping: [18.18, 21.66, 36.99, 1.55, 1.55, 1.55],
            buoyancy_centre_m: [0.0, 0.0, -0.02],
            hull_height_m: HULL_HEIGHT_M,
            thrusters,
            thrust_forward_max_n: T200_FORWARD_N,
            thrust_reverse_max_n: T200_REVERSE_N,
            thruster_time_constant_s: THRUSTER_TIME_CONSTANT_S,
            controlled_axes: [true, true, true, true, false, true],
        }
    }

    /// Weight `W = m g`, N.
    pub fn weight_n(&self) -> f64 {
        self.mass_kg * self.gravity_m_s2
    }

    /// Buoyancy `B = rho g V`, N.
    pub fn buoyancy_n(&self) -> f64 {
        self.water_density_kg_m3 * self.gravity_m_s2 * self.displaced_volume_m3
    }

    /// Checks every field the model divides by or integrates with.
    pub fn validate(&self) -> Result<(), ConfigError> {
        check_positive("params.mass_kg", self.mass_kg)?;
        check_at_least("params.displaced_volume_m3", self.displaced_volume_m3, 0.0)?;
        check_positive("params.water_density_kg_m3", self.water_density_kg_m3)?;
        check_positive("params.gravity_m_s2", self.gravity_m_s2)?;
        for (i, v) in self.inertia_kg_m2.iter().enumerate() {
            check_positive(&format!("params.inertia_kg_m2[{i}]"), *v)?;
        }
        let per_axis = [
            ("added_mass", &self.added_mass),
            ("linear_damping", &self.linear_damping),
            ("quadratic_damping", &self.quadratic_damping),
        ];
        for (name, values) in per_axis {
            for (i, v) in values.iter().enumerate() {
                check_at_least(&format!("params.{name}[{i}]"), *v, 0.0)?;
            }
        }
        for (i, v) in self.buoyancy_centre_m.iter().enumerate() {
            check_finite(&format!("params.buoyancy_centre_m[{i}]"), *v)?;
        }
        check_at_least("params.hull_height_m", self.hull_height_m, 0.0)?;
        if self.thrusters.is_empty() {
            return Err(ConfigError::new(
                "params.thrusters",
                "needs at least one thruster",
            ));
        }
        for (i, t) in self.thrusters.iter().enumerate() {
            for (j, v) in t.position_m.iter().enumerate() {
                check_finite(&format!("params.thrusters[{i}].position_m[{j}]"), *v)?;
            }
            let norm = t.direction.iter().map(|d| d * d).sum::<f64>().sqrt();
            if !(norm.is_finite() && norm > 1e-9) {
                return Err(ConfigError::new(
                    format!("params.thrusters[{i}].direction"),
                    "must be a finite, non-zero vector",
                ));
            }
        }
        check_positive("params.thrust_forward_max_n", self.thrust_forward_max_n)?;
        check_positive("params.thrust_reverse_max_n", self.thrust_reverse_max_n)?;
        check_at_least(
            "params.thruster_time_constant_s",
            self.thruster_time_constant_s,
            0.0,
        )
    }
}
