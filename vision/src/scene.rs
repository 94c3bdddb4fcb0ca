//! The nets as surfaces a ray can hit, and the defects as patches on them.
//!
//! A point on a net is named by two coordinates on its surface: `s`, metres along the net
//! (round a cylinder from north, clockwise seen from above; across a panel, metres right of
//! its centre as a vehicle facing it sees it) and `z`, its depth. The mesh, the holes and the
//! fouling are drawn in these coordinates, so they lie on the net however it is seen.
//! Nets are seen from the side they are inspected from (a cylinder from outside), never
//! through.

use std::f64::consts::{FRAC_PI_2, TAU};

use aquachat_runtime::plan::DefectKind;
use aquachat_runtime::site::{NetDefect, Pen, World};
use nalgebra::Vector3;

/// A net's surface.
#[derive(Debug, Clone, PartialEq)]
pub enum Surface {
    /// A vertical cylinder of net.
    Cylinder {
        /// Axis, (north, east) m.
        center: [f64; 2],
        /// Radius, m.
        radius: f64,
        /// Depth of the rim, m.
        top_z: f64,
        /// Depth of the bottom edge, m.
        bottom_z: f64,
    },
    /// A flat vertical panel.
    Panel {
        /// Centre of the top edge, NED m.
        top_center: Vector3<f64>,
        /// Direction the inspected side faces, rad.
        facing: f64,
        /// Width, m.
        width: f64,
        /// Height, m.
        height: f64,
    },
}

/// Where a ray meets a net.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct NetHit {
    /// Index of the pen in the world.
    pub pen: usize,
    /// Along the ray, m.
    pub distance_m: f64,
    /// Along the net, m.
    pub s_m: f64,
    /// Depth, m.
    pub z_m: f64,
    /// Cosine of the angle between the ray and the net's normal (1: head on).
    pub facing_cos: f64,
}

/// A defect drawn on a net.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Patch {
    /// Index of the pen.
    pub pen: usize,
    /// What it is.
    pub kind: DefectKind,
    /// Centre along the net, m.
    pub s_m: f64,
    /// Centre depth, m.
    pub z_m: f64,
    /// Radius, m.
    pub radius_m: f64,
}

/// The world's nets and what is on them.
#[derive(Debug, Clone, PartialEq)]
pub struct Scene {
    /// Each pen's id and surface, in the world's order.
    pub pens: Vec<(String, Surface)>,
    /// The defects.
    pub patches: Vec<Patch>,
}

impl Surface {
    /// The surface of `pen`.
    pub fn of(pen: &Pen) -> Self {
        match pen {
            Pen::Cylinder {
                center,
                diameter_m,
                depth_m,
                top_z,
                ..
            } => Surface::Cylinder {
                center: [center.x, center.y],
                radius: diameter_m / 2.0,
                top_z: *top_z,
                bottom_z: top_z + depth_m,
            },
            Pen::Panel {
                top_center,
                width_m,
                height_m,
                facing_deg,
                ..
            } => Surface::Panel {
                top_center: Vector3::new(top_center.x, top_center.y, top_center.z),
                facing: facing_deg.to_radians(),
                width: *width_m,
                height: *height_m,
            },
        }
    }

    /// The length of the net along `s`, m (a cylinder's circumference, a panel's width).
    pub fn span_m(&self) -> f64 {
        match self {
            Surface::Cylinder { radius, .. } => TAU * radius,
            Surface::Panel { width, .. } => *width,
        }
    }

    /// Where a ray from `origin` along the unit vector `dir` meets this net, if it does
    /// on the side the net is seen from: (distance, s, z, facing cosine).
    pub fn hit(&self, origin: &Vector3<f64>, dir: &Vector3<f64>) -> Option<(f64, f64, f64, f64)> {
        match self {
            Surface::Cylinder {
                center,
                radius,
                top_z,
                bottom_z,
            } => {
                let (px, py) = (origin.x - center[0], origin.y - center[1]);
                let a = dir.x * dir.x + dir.y * dir.y;
                let c = px * px + py * py - radius * radius;
                if a < 1e-12 || c <= 0.0 {
                    return None;
                }
                let b = 2.0 * (dir.x * px + dir.y * py);
                let disc = b * b - 4.0 * a * c;
                if disc < 0.0 {
                    return None;
                }
                let t = (-b - disc.sqrt()) / (2.0 * a);
                let z = origin.z + t * dir.z;
                if t <= 0.0 || z < *top_z || z > *bottom_z {
                    return None;
                }
                let (hx, hy) = (px + t * dir.x, py + t * dir.y);
                let bearing = atan2_fast(hy, hx).rem_euclid(TAU);
                let facing_cos = -(dir.x * hx + dir.y * hy) / radius;
                Some((t, bearing * radius, z, facing_cos))
            }
            Surface::Panel {
                top_center,
                facing,
                width,
                height,
            } => {
                let n = Vector3::new(facing.cos(), facing.sin(), 0.0);
                let towards = dir.dot(&n);
                if towards >= -1e-9 || (origin - top_center).dot(&n) <= 0.0 {
                    return None;
                }
                let t = (top_center - origin).dot(&n) / towards;
                let hit = origin + t * dir;
                // Facing the panel (heading facing + pi), the right hand points along
                // facing - pi/2.
                let right =
                    Vector3::new((facing - FRAC_PI_2).cos(), (facing - FRAC_PI_2).sin(), 0.0);
                let lateral = (hit - top_center).dot(&right);
                let z = hit.z;
                if t <= 0.0
                    || lateral.abs() > width / 2.0
                    || z < top_center.z
                    || z > top_center.z + height
                {
                    return None;
                }
                Some((t, lateral, z, -towards))
            }
        }
    }

    /// How far `p` is from the nearest point of this net, m (a panel's, from a bound: never
    /// more than the truth).
    pub fn distance_from(&self, p: &Vector3<f64>) -> f64 {
        match self {
            Surface::Cylinder {
                center,
                radius,
                top_z,
                bottom_z,
            } => {
                let radial = ((p.x - center[0]).hypot(p.y - center[1]) - radius).abs();
                let vertical = (top_z - p.z).max(p.z - bottom_z).max(0.0);
                radial.hypot(vertical)
            }
            Surface::Panel {
                top_center,
                width,
                height,
                ..
            } => {
                let middle = top_center + Vector3::new(0.0, 0.0, height / 2.0);
                ((p - middle).norm() - width.hypot(*height) / 2.0).max(0.0)
            }
        }
    }

    /// The point of the net at (`s`, `z`), NED m.
    pub fn point(&self, s: f64, z: f64) -> Vector3<f64> {
        match self {
            Surface::Cylinder { center, radius, .. } => {
                let bearing = s / radius;
                Vector3::new(
                    center[0] + radius * bearing.cos(),
                    center[1] + radius * bearing.sin(),
                    z,
                )
            }
            Surface::Panel {
                top_center, facing, ..
            } => {
                let right =
                    Vector3::new((facing - FRAC_PI_2).cos(), (facing - FRAC_PI_2).sin(), 0.0);
                let p = top_center + s * right;
                Vector3::new(p.x, p.y, z)
            }
        }
    }

    /// How far apart two places along the net are, m (round a cylinder the short way).
    pub fn s_distance(&self, a: f64, b: f64) -> f64 {
        let d = (a - b).abs();
        match self {
            Surface::Cylinder { .. } => d.min(self.span_m() - d),
            Surface::Panel { .. } => d,
        }
    }
}

/// `y.atan2(x)` to within 2e-5 rad (half a millimetre round a 50 m pen, a tenth of a twine),
/// in a third of the time: every pixel of a frame takes one.
pub(crate) fn atan2_fast(y: f64, x: f64) -> f64 {
    use std::f64::consts::PI;
    let (ax, ay) = (x.abs(), y.abs());
    if ax == 0.0 && ay == 0.0 {
        return 0.0;
    }
    // atan on [0, 1] (a minimax polynomial in the ratio's square), folded to each octant.
    let (t, swapped) = if ay > ax {
        (ax / ay, true)
    } else {
        (ay / ax, false)
    };
    let t2 = t * t;
    let mut a = t
        * (0.999_977_26
            + t2 * (-0.332_623_47
                + t2 * (0.193_543_46
                    + t2 * (-0.116_432_87 + t2 * (0.052_653_32 - 0.011_721_20 * t2)))));
    if swapped {
        a = FRAC_PI_2 - a;
    }
    if x < 0.0 {
        a = PI - a;
    }
    if y < 0.0 { -a } else { a }
}

impl Scene {
    /// The nets and defects of `world`; defects on no pen of it are left out.
    pub fn of(world: &World) -> Self {
        let pens: Vec<(String, Surface)> = world
            .pens
            .iter()
            .map(|p| (p.id().to_string(), Surface::of(p)))
            .collect();
        let patches = world
            .defects
            .iter()
            .filter_map(|d| {
                let i = world.pens.iter().position(|p| p.id() == d.pen)?;
                Some(patch(i, &world.pens[i], d))
            })
            .collect();
        Self { pens, patches }
    }

    /// The nearest net along the ray.
    pub fn hit(&self, origin: &Vector3<f64>, dir: &Vector3<f64>) -> Option<NetHit> {
        self.hit_among(0..self.pens.len(), origin, dir)
    }

    /// The pens some part of whose net is within `range_m` of `at`, by index: what a
    /// camera there can see.
    pub fn pens_within(&self, at: &Vector3<f64>, range_m: f64) -> Vec<usize> {
        (self.pens.iter().enumerate())
            .filter(|(_, (_, surface))| surface.distance_from(at) <= range_m)
            .map(|(i, _)| i)
            .collect()
    }

    /// The nearest net along the ray of the pens `among`.
    pub fn hit_among(
        &self,
        among: impl IntoIterator<Item = usize>,
        origin: &Vector3<f64>,
        dir: &Vector3<f64>,
    ) -> Option<NetHit> {
        let mut best: Option<NetHit> = None;
        for pen in among {
            let Some((_, surface)) = self.pens.get(pen) else {
                continue;
            };
            if let Some((t, s, z, facing_cos)) = surface.hit(origin, dir)
                && best.is_none_or(|b| t < b.distance_m)
            {
                best = Some(NetHit {
                    pen,
                    distance_m: t,
                    s_m: s,
                    z_m: z,
                    facing_cos,
                });
            }
        }
        best
    }

    /// The defect drawn at (`s`, `z`) of `pen`, if any.
    pub fn patch_at(&self, pen: usize, s: f64, z: f64) -> Option<&Patch> {
        let surface = &self.pens.get(pen)?.1;
        self.patches.iter().find(|p| {
            p.pen == pen && {
                let ds = surface.s_distance(s, p.s_m);
                let dz = z - p.z_m;
                ds * ds + dz * dz <= p.radius_m * p.radius_m
            }
        })
    }
}

/// Where `defect` sits on `pen` (as the simulated perception places it: a cylinder's at its
/// bearing; a panel's where its bearing points across the panel).
fn patch(index: usize, pen: &Pen, defect: &NetDefect) -> Patch {
    let bearing = defect.bearing_deg.to_radians();
    let s_m = match pen {
        Pen::Cylinder { diameter_m, .. } => bearing.rem_euclid(TAU) * diameter_m / 2.0,
        Pen::Panel {
            width_m,
            facing_deg,
            ..
        } => width_m / 2.0 * (facing_deg.to_radians() - bearing).sin(),
    };
    Patch {
        pen: index,
        kind: defect.kind,
        s_m,
        z_m: defect.depth_m,
        radius_m: defect.size_m.max(0.0) / 2.0,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn cage() -> Surface {
        Surface::Cylinder {
            center: [0.0, 0.0],
            radius: 2.5,
            top_z: 0.0,
            bottom_z: 5.0,
        }
    }

    #[test]
    fn a_ray_meets_the_near_side_of_a_cylinder_head_on() {
        let (t, s, z, cos) = cage()
            .hit(&Vector3::new(5.5, 0.0, 2.0), &Vector3::new(-1.0, 0.0, 0.0))
            .expect("a hit");
        assert!((t - 3.0).abs() < 1e-12 && s.abs() < 1e-12 && (z - 2.0).abs() < 1e-12);
        assert!((cos - 1.0).abs() < 1e-12);
        // East of the axis, s is a quarter of the way round.
        let (_, s, _, _) = cage()
            .hit(&Vector3::new(0.0, 5.0, 2.0), &Vector3::new(0.0, -1.0, 0.0))
            .expect("a hit");
        assert!((s - TAU * 2.5 / 4.0).abs() < 1e-9, "{s}");
    }

    #[test]
    fn rays_that_pass_by_or_under_the_net_or_start_inside_it_meet_nothing() {
        let from = Vector3::new(5.5, 0.0, 2.0);
        assert!(
            cage().hit(&from, &Vector3::new(0.0, 1.0, 0.0)).is_none(),
            "past it"
        );
        let down = Vector3::new(-1.0, 0.0, 2.0).normalize();
        assert!(cage().hit(&from, &down).is_none(), "under the bottom edge");
        assert!(
            cage()
                .hit(&Vector3::new(0.0, 0.0, 2.0), &Vector3::new(1.0, 0.0, 0.0))
                .is_none()
        );
    }

    #[test]
    fn a_panel_is_hit_from_its_facing_side_only() {
        let panel = Surface::Panel {
            top_center: Vector3::new(0.0, 0.0, 0.2),
            facing: std::f64::consts::PI,
            width: 3.0,
            height: 2.0,
        };
        let (t, s, _, _) = panel
            .hit(&Vector3::new(-2.0, 1.0, 1.0), &Vector3::new(1.0, 0.0, 0.0))
            .expect("from the south");
        assert!((t - 2.0).abs() < 1e-12);
        // Facing north at it, east is the right hand.
        assert!((s - 1.0).abs() < 1e-12);
        assert!(
            panel
                .hit(&Vector3::new(2.0, 1.0, 1.0), &Vector3::new(-1.0, 0.0, 0.0))
                .is_none()
        );
        assert!((panel.point(1.0, 1.0) - Vector3::new(0.0, 1.0, 1.0)).norm() < 1e-12);
    }

    #[test]
    fn the_fast_arctangent_keeps_to_its_bound_all_round() {
        for i in 0..=3600 {
            let a = f64::from(i).to_radians() / 10.0 - std::f64::consts::PI;
            for r in [1e-6, 0.3, 25.0] {
                let (y, x) = (r * a.sin(), r * a.cos());
                let err = (atan2_fast(y, x) - y.atan2(x)).abs();
                assert!(err < 2e-5, "{a} rad at {r} m: {err}");
            }
        }
        assert_eq!(atan2_fast(0.0, 0.0), 0.0);
    }

    #[test]
    fn distances_along_a_cylinder_go_the_short_way_round() {
        let span = cage().span_m();
        assert!((cage().s_distance(0.1, span - 0.1) - 0.2).abs() < 1e-12);
    }
}
