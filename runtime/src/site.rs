//! The site: the world the vehicle works in (pens, base, water) and the limits it must keep.
//! Both come from the deployment file (`[world]`, `[limits]`) and are shared by every actor.

use std::f64::consts::{FRAC_PI_4, PI, TAU};

use serde::{Deserialize, Serialize};

use crate::msg::{Pose, Position, wrap_angle};
use crate::plan::{Band, DefectKind, Face, Part, Region};

/// World and limits together, and what the vehicle can do in them.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Site {
    /// What is in the water.
    pub world: World,
    /// What the vehicle must never do.
    pub limits: Limits,
    /// The vehicle as plans see it: learnt from its backend when the deployment is prepared
    /// (a vehicle that knows its position, until then).
    #[serde(default)]
    pub vehicle: VehicleProfile,
}

/// What the vehicle can tell of where it is.
#[derive(Debug, Clone, PartialEq, Eq, Default, Serialize, Deserialize)]
#[serde(tag = "kind", rename_all = "snake_case")]
pub enum Navigation {
    /// North, east and depth: a DVL, an acoustic positioning system, or a simulator.
    #[default]
    Position,
    /// Depth and heading only: nothing tells it where it is north and east.
    DepthAndHeading {
        /// What would give it a position, in words an operator can act on.
        missing: String,
    },
}

/// The vehicle as the site's plans see it (from its backend's capabilities).
#[derive(Debug, Clone, PartialEq, Default, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct VehicleProfile {
    /// Backend kind (`sim_bluerov2`, `mavlink`, `blueye` ...); empty when not known.
    #[serde(default)]
    pub backend: String,
    /// What it knows of its position.
    #[serde(default)]
    pub navigation: Navigation,
    /// Its depth rating, m.
    #[serde(default)]
    pub depth_rating_m: Option<f64>,
    /// Its camera (`[vehicle.camera]`).
    #[serde(default)]
    pub camera: CameraSpec,
}

/// `[vehicle.camera]`: the vehicle's camera, described once for every actor that reasons
/// about pictures (the path's row spacing, a close-up's standoff, what perception sees).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct CameraSpec {
    /// Horizontal field of view in water, degrees.
    pub hfov_deg: f64,
    /// Vertical field of view in water, degrees.
    pub vfov_deg: f64,
    /// Width of its frames, px.
    pub width_px: usize,
    /// Height of its frames, px.
    pub height_px: usize,
}

impl Default for CameraSpec {
    fn default() -> Self {
        // A BlueROV2 low-light camera behind a flat port: about 80 x 60 deg in water; the
        // detectors read 320 x 240 frames.
        Self {
            hfov_deg: 80.0,
            vfov_deg: 60.0,
            width_px: 320,
            height_px: 240,
        }
    }
}

impl CameraSpec {
    /// The first value out of range, as (key, what it needs).
    pub fn problem(&self) -> Option<(&'static str, String)> {
        for (key, deg) in [("hfov_deg", self.hfov_deg), ("vfov_deg", self.vfov_deg)] {
            if !(deg.is_finite() && deg > 0.0 && deg < 180.0) {
                return Some((
                    key,
                    format!("must be an angle in (0, 180) degrees, found {deg}"),
                ));
            }
        }
        for (key, px) in [("width_px", self.width_px), ("height_px", self.height_px)] {
            if !(16..=8192).contains(&px) {
                return Some((key, format!("must be 16 to 8192 pixels, found {px}")));
            }
        }
        None
    }
}

impl VehicleProfile {
    /// Why the vehicle cannot go to a place, or `None` when it knows where it is.
    pub fn no_position(&self) -> Option<String> {
        match &self.navigation {
            Navigation::Position => None,
            Navigation::DepthAndHeading { missing } => Some(format!(
                "the vehicle ({}) has no position estimate: it knows its depth and heading, not where it is north and east ({missing})",
                if self.backend.is_empty() {
                    "this backend"
                } else {
                    &self.backend
                }
            )),
        }
    }
}

/// `[world]`: pens, base, water.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct World {
    /// The launch and recovery point; the vehicle starts here.
    pub base: BasePose,
    /// Net pens.
    #[serde(default)]
    pub pens: Vec<Pen>,
    /// Current and visibility.
    #[serde(default)]
    pub water: Water,
    /// Defects on the nets (simulation: what perception can find).
    #[serde(default)]
    pub defects: Vec<NetDefect>,
    /// Things in the water that are not nets (simulation: what the sonar can find).
    #[serde(default)]
    pub obstacles: Vec<Obstacle>,
    /// What the nets are made of (simulation: what the camera renders).
    #[serde(default)]
    pub net: NetMaterial,
}

/// `[world.net]`: the netting of every pen.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct NetMaterial {
    /// Distance between twines, m (the side of a square mesh).
    pub mesh_m: f64,
    /// Width of a twine, m.
    pub twine_m: f64,
}

impl Default for NetMaterial {
    fn default() -> Self {
        // A 60 mm mesh of 6 mm twine: a predator net, or the outer net of a salmon pen. The
        // camera resolves it from 3 m at 320 x 240; finer nets need closer looks or more pixels.
        Self {
            mesh_m: 0.06,
            twine_m: 0.006,
        }
    }
}

/// An obstacle in the water (a mooring line, a lost buoy, a sea lion), as a sphere.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Obstacle {
    /// Centre, NED m.
    pub position: Position,
    /// Radius, m.
    pub radius_m: f64,
}

/// The base pose.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct BasePose {
    /// North, m.
    pub x: f64,
    /// East, m.
    pub y: f64,
    /// Down, m.
    #[serde(default)]
    pub z: f64,
    /// Heading, degrees (0 = north).
    #[serde(default)]
    pub yaw_deg: f64,
}

impl BasePose {
    /// As a pose (radians).
    pub fn pose(&self) -> Pose {
        Pose {
            position: Position::new(self.x, self.y, self.z),
            yaw: self.yaw_deg.to_radians(),
        }
    }
}

/// A horizontal point.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Point2 {
    /// North, m.
    pub x: f64,
    /// East, m.
    pub y: f64,
}

/// A net pen.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(tag = "shape", rename_all = "snake_case", deny_unknown_fields)]
pub enum Pen {
    /// A round pen: a vertical cylinder of net.
    Cylinder {
        /// Id used in commands and plans, e.g. `cage-1`.
        id: String,
        /// Centre of the pen.
        center: Point2,
        /// Diameter, m.
        diameter_m: f64,
        /// Depth of the net below its top, m.
        depth_m: f64,
        /// Depth of the top rim, m (0 = at the surface).
        #[serde(default)]
        top_z: f64,
    },
    /// A flat vertical panel of net (a test net in a pool, one wall of a square pen).
    Panel {
        /// Id.
        id: String,
        /// Centre of the panel's top edge.
        top_center: Position,
        /// Width, m.
        width_m: f64,
        /// Height, m.
        height_m: f64,
        /// Direction the inspected side faces, degrees (0 = the vehicle works north of it).
        facing_deg: f64,
    },
}

impl Pen {
    /// The pen's id.
    pub fn id(&self) -> &str {
        match self {
            Pen::Cylinder { id, .. } | Pen::Panel { id, .. } => id,
        }
    }

    /// Horizontal centre (of the cylinder, or of the panel).
    pub fn center(&self) -> Point2 {
        match self {
            Pen::Cylinder { center, .. } => *center,
            Pen::Panel { top_center, .. } => Point2 {
                x: top_center.x,
                y: top_center.y,
            },
        }
    }

    /// Depth range of the net: (top, bottom), m.
    pub fn depth_range(&self) -> (f64, f64) {
        match self {
            Pen::Cylinder { depth_m, top_z, .. } => (*top_z, top_z + depth_m),
            Pen::Panel {
                top_center,
                height_m,
                ..
            } => (top_center.z, top_center.z + height_m),
        }
    }

    /// Depth range of a band: (from, to), m.
    pub fn band_range(&self, band: Band) -> (f64, f64) {
        let (top, bottom) = self.depth_range();
        let third = (bottom - top) / 3.0;
        match band {
            Band::All => (top, bottom),
            Band::Top => (top, top + third),
            Band::Middle => (top + third, top + 2.0 * third),
            Band::Bottom => (top + 2.0 * third, bottom),
        }
    }

    /// Horizontal distance from `p` to the net surface; negative inside a cylinder, or behind
    /// a panel.
    pub fn distance_to_net(&self, p: &Position) -> f64 {
        match self {
            Pen::Cylinder {
                center, diameter_m, ..
            } => (p.x - center.x).hypot(p.y - center.y) - diameter_m / 2.0,
            Pen::Panel {
                top_center,
                width_m,
                facing_deg,
                ..
            } => {
                let (nx, ny) = (facing_deg.to_radians().cos(), facing_deg.to_radians().sin());
                let (dx, dy) = (p.x - top_center.x, p.y - top_center.y);
                let normal = dx * nx + dy * ny;
                let lateral = (-dx * ny + dy * nx).abs() - width_m / 2.0;
                if lateral <= 0.0 {
                    normal
                } else {
                    normal.signum() * normal.hypot(lateral)
                }
            }
        }
    }

    /// The arc of bearings (seen from the centre) a region covers: (from, to), rad, with
    /// `to > from`. For a cylinder only; `face = all` with a `part` is taken relative to
    /// `toward` (the side nearest the vehicle).
    pub fn region_arc(&self, region: &Region, toward: Option<&Position>) -> (f64, f64) {
        let c = self.center();
        let face_center = match region.face {
            Face::North => 0.0,
            Face::East => PI / 2.0,
            Face::South => PI,
            Face::West => -PI / 2.0,
            Face::All => {
                if region.part == Part::All {
                    return (0.0, TAU);
                }
                toward.map_or(0.0, |p| (p.y - c.y).atan2(p.x - c.x))
            }
        };
        let (lo, hi) = (face_center - FRAC_PI_4, face_center + FRAC_PI_4);
        let third = (hi - lo) / 3.0;
        // Facing the net from outside, lower bearings are on the vehicle's right.
        match region.part {
            Part::All => (lo, hi),
            Part::Right => (lo, lo + third),
            Part::Center => (lo + third, lo + 2.0 * third),
            Part::Left => (lo + 2.0 * third, hi),
        }
    }

    /// A pose at `standoff_m` from the net, at the middle of `region`, facing the net.
    pub fn region_pose(&self, region: &Region, standoff_m: f64, toward: Option<&Position>) -> Pose {
        let (z0, z1) = self.band_range(region.band);
        let z = 0.5 * (z0 + z1);
        match self {
            Pen::Cylinder {
                center, diameter_m, ..
            } => {
                let (a0, a1) = self.region_arc(region, toward);
                let a = if a1 - a0 >= TAU - 1e-9 {
                    toward.map_or(0.0, |p| (p.y - center.y).atan2(p.x - center.x))
                } else {
                    0.5 * (a0 + a1)
                };
                let r = diameter_m / 2.0 + standoff_m;
                Pose {
                    position: Position::new(center.x + r * a.cos(), center.y + r * a.sin(), z),
                    yaw: wrap_angle(a + PI),
                }
            }
            Pen::Panel {
                top_center,
                width_m,
                facing_deg,
                ..
            } => {
                let f = facing_deg.to_radians();
                let lateral = match region.part {
                    Part::All | Part::Center => 0.0,
                    // Facing the panel (heading f + pi), the right hand points along f - pi/2.
                    Part::Right => width_m / 3.0,
                    Part::Left => -width_m / 3.0,
                };
                let (nx, ny) = (f.cos(), f.sin());
                let (rx, ry) = ((f - PI / 2.0).cos(), (f - PI / 2.0).sin());
                Pose {
                    position: Position::new(
                        top_center.x + standoff_m * nx + lateral * rx,
                        top_center.y + standoff_m * ny + lateral * ry,
                        z,
                    ),
                    yaw: wrap_angle(f + PI),
                }
            }
        }
    }
}

/// `[world.water]`.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Water {
    /// Mean current, world frame, m/s.
    #[serde(default)]
    pub current: Current,
    /// Horizontal visibility, m.
    #[serde(default = "default_visibility")]
    pub visibility_m: f64,
}

impl Default for Water {
    fn default() -> Self {
        Self {
            current: Current::default(),
            visibility_m: default_visibility(),
        }
    }
}

fn default_visibility() -> f64 {
    8.0
}

/// Water current: a constant mean plus a first-order Gauss-Markov wander.
#[derive(Debug, Clone, Copy, Default, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Current {
    /// Towards north, m/s.
    #[serde(default)]
    pub north_m_s: f64,
    /// Towards east, m/s.
    #[serde(default)]
    pub east_m_s: f64,
    /// Downwards, m/s.
    #[serde(default)]
    pub down_m_s: f64,
    /// Standard deviation of the wander around the mean, m/s (0 = constant).
    #[serde(default)]
    pub sigma_m_s: f64,
    /// Time constant of the wander, s.
    #[serde(default = "default_tau")]
    pub tau_s: f64,
}

fn default_tau() -> f64 {
    30.0
}

/// A defect on a net (what simulated perception can find).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct NetDefect {
    /// Which pen.
    pub pen: String,
    /// What kind.
    pub kind: DefectKind,
    /// Bearing from the pen centre, degrees.
    pub bearing_deg: f64,
    /// Depth, m.
    pub depth_m: f64,
    /// Size, m.
    #[serde(default = "default_defect_size")]
    pub size_m: f64,
}

fn default_defect_size() -> f64 {
    0.3
}

/// `[limits]`: hard limits every plan and every command must keep.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Limits {
    /// Deepest the vehicle may go, m.
    pub max_depth_m: f64,
    /// Closest it may come to a net, m.
    pub min_standoff_m: f64,
    /// Farthest standoff that still makes sense for inspection, m.
    #[serde(default = "default_max_standoff")]
    pub max_standoff_m: f64,
    /// Fastest it may go through the water, m/s.
    #[serde(default = "default_max_speed")]
    pub max_speed_m_s: f64,
    /// Longest single hold, s.
    #[serde(default = "default_max_hold")]
    pub max_hold_s: f64,
    /// Site boundary (a north/east box); unlimited when absent.
    #[serde(default)]
    pub geofence: Option<Geofence>,
}

fn default_max_standoff() -> f64 {
    10.0
}
fn default_max_speed() -> f64 {
    1.0
}
fn default_max_hold() -> f64 {
    600.0
}

/// The site boundary.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Geofence {
    /// Southern edge, m north.
    pub north_min: f64,
    /// Northern edge, m north.
    pub north_max: f64,
    /// Western edge, m east.
    pub east_min: f64,
    /// Eastern edge, m east.
    pub east_max: f64,
}

impl Geofence {
    /// True when `p` is inside (horizontally).
    pub fn contains(&self, p: &Position) -> bool {
        (self.north_min..=self.north_max).contains(&p.x)
            && (self.east_min..=self.east_max).contains(&p.y)
    }
}

impl Site {
    /// The pen with this id.
    pub fn pen(&self, id: &str) -> Option<&Pen> {
        self.world.pens.iter().find(|p| p.id() == id)
    }

    /// The pen a region means: the named one, else the nearest to `near`, else the first.
    pub fn pen_for(&self, region: &Region, near: Option<&Position>) -> Option<&Pen> {
        if let Some(id) = &region.cage {
            return self.pen(id);
        }
        match near {
            Some(p) => self.world.pens.iter().min_by(|a, b| {
                a.distance_to_net(p)
                    .abs()
                    .total_cmp(&b.distance_to_net(p).abs())
            }),
            None => self.world.pens.first(),
        }
    }

    /// Every pen a region may mean when the plan is checked: the named one, or, when it names
    /// none, any of them (which is nearest is known only in flight).
    pub fn pens_for<'a>(&'a self, region: &'a Region) -> impl Iterator<Item = &'a Pen> + 'a {
        self.world
            .pens
            .iter()
            .filter(move |p| region.cage.as_deref().is_none_or(|id| p.id() == id))
    }

    /// Ids of all pens, for error messages.
    pub fn pen_ids(&self) -> Vec<&str> {
        self.world.pens.iter().map(Pen::id).collect()
    }

    /// The first limit `p` breaks, in words, or `None`.
    pub fn check_position(&self, p: &Position) -> Option<String> {
        if p.z > self.limits.max_depth_m {
            return Some(format!(
                "depth {:.1} m is beyond the maximum depth of {:.1} m",
                p.z, self.limits.max_depth_m
            ));
        }
        if p.z < 0.0 {
            return Some(format!("z = {:.1} m is above the surface", p.z));
        }
        if let Some(fence) = &self.limits.geofence
            && !fence.contains(p)
        {
            return Some(format!(
                "({:.1}, {:.1}) is outside the site boundary",
                p.x, p.y
            ));
        }
        for pen in &self.world.pens {
            let (top, bottom) = pen.depth_range();
            let d = pen.distance_to_net(p);
            if p.z >= top - 0.5 && p.z <= bottom + 0.5 && d < self.limits.min_standoff_m {
                return Some(format!(
                    "({:.1}, {:.1}, {:.1}) is {:.2} m from the net of {}, closer than the minimum standoff of {:.2} m",
                    p.x,
                    p.y,
                    p.z,
                    d.max(0.0),
                    pen.id(),
                    self.limits.min_standoff_m
                ));
            }
        }
        None
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn cage() -> Pen {
        Pen::Cylinder {
            id: "cage-1".into(),
            center: Point2 { x: 0.0, y: 0.0 },
            diameter_m: 5.0,
            depth_m: 5.0,
            top_z: 0.0,
        }
    }

    #[test]
    fn bands_split_the_depth_in_thirds() {
        let (a, b) = cage().band_range(Band::Bottom);
        assert!((a - 10.0 / 3.0).abs() < 1e-9 && (b - 5.0).abs() < 1e-9);
    }

    #[test]
    fn north_face_pose_looks_south_from_the_north() {
        let region = Region {
            face: Face::North,
            ..Region::all()
        };
        let pose = cage().region_pose(&region, 1.5, None);
        assert!((pose.position.x - 4.0).abs() < 1e-9 && pose.position.y.abs() < 1e-9);
        assert!((pose.yaw.abs() - PI).abs() < 1e-9);
    }

    #[test]
    fn right_part_is_on_the_right_hand_of_a_vehicle_facing_the_net() {
        // North of the net facing south, the right hand points west (negative east).
        let region = Region {
            face: Face::North,
            part: Part::Right,
            ..Region::all()
        };
        let pose = cage().region_pose(&region, 1.0, None);
        assert!(pose.position.y < -0.5, "{pose:?}");
    }

    #[test]
    fn distance_to_net_is_negative_inside() {
        let pen = cage();
        assert!((pen.distance_to_net(&Position::new(4.0, 0.0, 1.0)) - 1.5).abs() < 1e-9);
        assert!(pen.distance_to_net(&Position::new(0.0, 1.0, 1.0)) < 0.0);
    }
}
