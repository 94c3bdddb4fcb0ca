//! Points on a net's surface and the side they can be seen from.
//!
//! A cylinder's net is seen from outside, a panel's from the side it faces (the inspected
//! side): the camera sees the near side of a net only, never through it.

use std::f64::consts::FRAC_PI_2;

use aquachat_runtime::msg::Position;
use aquachat_runtime::site::{NetDefect, Pen, Point2};

/// A point on a net with the normal of the side it is seen from.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct NetPoint {
    /// Where, NED m.
    pub position: Position,
    /// Unit horizontal normal pointing to the side the point can be seen from: (north, east).
    pub normal: [f64; 2],
}

impl NetPoint {
    /// Cosine of the angle between the normal and the line of sight from `eye`; positive
    /// when `eye` is on the side the point is seen from.
    pub fn facing_cos(&self, eye: &Position) -> f64 {
        let (dx, dy, dz) = (
            eye.x - self.position.x,
            eye.y - self.position.y,
            eye.z - self.position.z,
        );
        let d = (dx * dx + dy * dy + dz * dz).sqrt();
        if d <= f64::EPSILON {
            return 0.0;
        }
        (dx * self.normal[0] + dy * self.normal[1]) / d
    }

    /// The point of a cylinder of net (axis at `center`, `radius` m) at `bearing` (rad, from
    /// the axis, 0 = north, clockwise) and depth `z`.
    pub fn on_cylinder(center: Point2, radius: f64, bearing: f64, z: f64) -> Self {
        let (s, c) = bearing.sin_cos();
        Self {
            position: Position::new(center.x + radius * c, center.y + radius * s, z),
            normal: [c, s],
        }
    }

    /// The point of a panel (top edge centred on `top_center`, facing `facing` rad)
    /// `lateral` m along it, positive to the right of a vehicle facing the panel, at depth `z`.
    pub fn on_panel(top_center: &Position, facing: f64, lateral: f64, z: f64) -> Self {
        // Facing the panel (heading facing + pi), the right hand points along facing - pi/2.
        let (ry, rx) = (facing - FRAC_PI_2).sin_cos();
        Self {
            position: Position::new(top_center.x + lateral * rx, top_center.y + lateral * ry, z),
            normal: [facing.cos(), facing.sin()],
        }
    }
}

/// Where a defect of the world sits on its pen's net.
///
/// On a cylinder: at `bearing_deg` from the centre. On a panel a bearing from the panel's
/// centre cannot name a point of the panel itself, so the defect sits where the point half a
/// width away along that bearing projects onto the panel: `lateral = w/2 sin(facing -
/// bearing)`, the centre for `bearing = facing`, an edge for `facing -+ 90 deg`.
pub fn defect_point(pen: &Pen, defect: &NetDefect) -> NetPoint {
    let bearing = defect.bearing_deg.to_radians();
    match pen {
        Pen::Cylinder {
            center, diameter_m, ..
        } => NetPoint::on_cylinder(*center, diameter_m / 2.0, bearing, defect.depth_m),
        Pen::Panel {
            top_center,
            width_m,
            facing_deg,
            ..
        } => {
            let facing = facing_deg.to_radians();
            let lateral = width_m / 2.0 * (facing - bearing).sin();
            NetPoint::on_panel(top_center, facing, lateral, defect.depth_m)
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use aquachat_runtime::plan::DefectKind;

    use super::super::fixtures::{cage, panel};

    fn defect(pen: &str, bearing_deg: f64) -> NetDefect {
        NetDefect {
            pen: pen.into(),
            kind: DefectKind::Hole,
            bearing_deg,
            depth_m: 1.0,
            size_m: 0.3,
        }
    }

    #[test]
    fn a_cylinder_defect_sits_on_the_rim_at_its_bearing() {
        let p = defect_point(&cage(), &defect("cage-1", 90.0));
        assert!(p.position.x.abs() < 1e-9 && (p.position.y - 2.5).abs() < 1e-9);
        assert!((p.normal[1] - 1.0).abs() < 1e-9);
        assert!(p.facing_cos(&Position::new(0.0, 5.0, 1.0)) > 0.99);
        assert!(p.facing_cos(&Position::new(0.0, -5.0, 1.0)) < 0.0);
    }

    #[test]
    fn a_panel_defect_projects_onto_the_panel() {
        // The panel faces south; seen from the south, its right hand is east.
        let centre = defect_point(&panel(), &defect("net-1", 180.0));
        assert!(centre.position.x.abs() < 1e-9 && centre.position.y.abs() < 1e-9);
        let east_edge = defect_point(&panel(), &defect("net-1", 90.0));
        assert!(
            (east_edge.position.y - 3.35 / 2.0).abs() < 1e-9,
            "{east_edge:?}"
        );
        assert!(east_edge.position.x.abs() < 1e-9);
        assert!(centre.facing_cos(&Position::new(-2.0, 0.0, 1.0)) > 0.99);
        assert!(centre.facing_cos(&Position::new(2.0, 0.0, 1.0)) < 0.0);
    }
}
