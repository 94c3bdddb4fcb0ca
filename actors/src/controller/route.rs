//! Paths as pieces (straight lines and helical arcs around a vertical axis), sampled by
//! distance along them, and routing that goes around a pen instead of through it.

use std::f64::consts::PI;

use aquachat_runtime::msg::{Position, wrap_angle};
use aquachat_runtime::site::{Pen, Site};

/// One piece of a path.
#[derive(Debug, Clone, PartialEq)]
pub enum Segment {
    /// A straight line.
    Line {
        /// Start.
        from: Position,
        /// End.
        to: Position,
    },
    /// A helical arc around the vertical axis through `(cx, cy)`: bearing `a0 -> a1`
    /// (radians, as seen from the axis; 0 = north), depth `z0 -> z1`, both linear in the
    /// distance travelled. `a0 == a1` is a vertical line.
    Arc {
        /// Axis north, m.
        cx: f64,
        /// Axis east, m.
        cy: f64,
        /// Radius, m.
        radius: f64,
        /// Start bearing, rad.
        a0: f64,
        /// End bearing, rad.
        a1: f64,
        /// Start depth, m.
        z0: f64,
        /// End depth, m.
        z1: f64,
    },
}

/// A point of a path: where, which way it goes, and (for arcs) the axis it turns about.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PathPoint {
    /// Position.
    pub position: Position,
    /// Unit tangent (direction of travel), world NED.
    pub tangent: [f64; 3],
    /// Rate of change of the bearing from the axis per metre travelled (0 on lines).
    pub bearing_per_m: f64,
}

impl Segment {
    /// Length, m.
    pub fn length(&self) -> f64 {
        match self {
            Segment::Line { from, to } => from.distance(to),
            Segment::Arc {
                radius,
                a0,
                a1,
                z0,
                z1,
                ..
            } => (radius * (a1 - a0)).hypot(z1 - z0),
        }
    }

    /// The point `s` metres from the start (clamped to the segment).
    pub fn at(&self, s: f64) -> PathPoint {
        let len = self.length();
        let f = if len > 0.0 {
            (s / len).clamp(0.0, 1.0)
        } else {
            1.0
        };
        match self {
            Segment::Line { from, to } => {
                let d = [to.x - from.x, to.y - from.y, to.z - from.z];
                let t = if len > 0.0 {
                    [d[0] / len, d[1] / len, d[2] / len]
                } else {
                    [0.0; 3]
                };
                PathPoint {
                    position: Position::new(
                        from.x + f * d[0],
                        from.y + f * d[1],
                        from.z + f * d[2],
                    ),
                    tangent: t,
                    bearing_per_m: 0.0,
                }
            }
            Segment::Arc {
                cx,
                cy,
                radius,
                a0,
                a1,
                z0,
                z1,
            } => {
                let a = a0 + f * (a1 - a0);
                let position = Position::new(
                    cx + radius * a.cos(),
                    cy + radius * a.sin(),
                    z0 + f * (z1 - z0),
                );
                let (tangent, bearing_per_m) = if len > 0.0 {
                    let da = (a1 - a0) / len;
                    let dz = (z1 - z0) / len;
                    ([-radius * a.sin() * da, radius * a.cos() * da, dz], da)
                } else {
                    ([0.0; 3], 0.0)
                };
                PathPoint {
                    position,
                    tangent,
                    bearing_per_m,
                }
            }
        }
    }

    /// End point.
    pub fn end(&self) -> Position {
        self.at(self.length()).position
    }
}

/// Segments joined end to end, sampled by distance from the start.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct Path {
    segments: Vec<Segment>,
    starts: Vec<f64>,
    length: f64,
}

impl Path {
    /// A path through `segments` in order.
    pub fn new(segments: Vec<Segment>) -> Self {
        let mut starts = Vec::with_capacity(segments.len());
        let mut length = 0.0;
        for s in &segments {
            starts.push(length);
            length += s.length();
        }
        Self {
            segments,
            starts,
            length,
        }
    }

    /// Total length, m.
    pub fn length(&self) -> f64 {
        self.length
    }

    /// The pieces.
    pub fn segments(&self) -> &[Segment] {
        &self.segments
    }

    /// The point `s` metres along (clamped to the path). `None` for an empty path.
    pub fn at(&self, s: f64) -> Option<PathPoint> {
        let s = s.clamp(0.0, self.length);
        let i = match self.starts.binary_search_by(|x| x.total_cmp(&s)) {
            Ok(i) => i,
            Err(i) => i.saturating_sub(1),
        };
        let i = i.min(self.segments.len().checked_sub(1)?);
        Some(self.segments[i].at(s - self.starts[i]))
    }

    /// End point.
    pub fn end(&self) -> Option<Position> {
        self.segments.last().map(Segment::end)
    }
}

/// Bearing of `p` seen from `(cx, cy)`.
pub fn bearing(cx: f64, cy: f64, p: &Position) -> f64 {
    (p.y - cy).atan2(p.x - cx)
}

/// A route from `from` to `to` that does not pass closer than `clearance_m` to the net of any
/// round pen it would otherwise cut through: out to a circle around the pen, along the circle,
/// then in to `to`.
pub fn route_around(from: Position, to: Position, site: &Site, clearance_m: f64) -> Vec<Segment> {
    for pen in &site.world.pens {
        let Pen::Cylinder {
            center, diameter_m, ..
        } = pen
        else {
            continue;
        };
        let keep_out = diameter_m / 2.0 + clearance_m;
        if !crosses_circle(&from, &to, center.x, center.y, keep_out) {
            continue;
        }
        // Radially in (or out) to the keep-out circle, around it, radially to the target:
        // not the shortest way, but never closer than the clearance.
        let r = keep_out;
        let a_from = bearing(center.x, center.y, &from);
        let a_to = bearing(center.x, center.y, &to);
        let a1 = a_from + wrap_angle(a_to - a_from);
        let entry = Position::new(
            center.x + r * a_from.cos(),
            center.y + r * a_from.sin(),
            from.z,
        );
        let exit = Position::new(center.x + r * a1.cos(), center.y + r * a1.sin(), to.z);
        let mut segments = Vec::new();
        if from.distance(&entry) > 1e-6 {
            segments.push(Segment::Line { from, to: entry });
        }
        segments.push(Segment::Arc {
            cx: center.x,
            cy: center.y,
            radius: r,
            a0: a_from,
            a1,
            z0: from.z,
            z1: to.z,
        });
        if exit.distance(&to) > 1e-6 {
            segments.push(Segment::Line { from: exit, to });
        }
        return segments;
    }
    vec![Segment::Line { from, to }]
}

/// True when the horizontal segment `a -> b` passes within `r` of `(cx, cy)`.
fn crosses_circle(a: &Position, b: &Position, cx: f64, cy: f64, r: f64) -> bool {
    let (dx, dy) = (b.x - a.x, b.y - a.y);
    let len2 = dx * dx + dy * dy;
    let t = if len2 > 0.0 {
        (((cx - a.x) * dx + (cy - a.y) * dy) / len2).clamp(0.0, 1.0)
    } else {
        0.0
    };
    let (px, py) = (a.x + t * dx, a.y + t * dy);
    (px - cx).hypot(py - cy) < r - 1e-9
}

/// Heading that looks from `p` at the axis `(cx, cy)`.
pub fn facing_axis(cx: f64, cy: f64, p: &Position) -> f64 {
    wrap_angle(bearing(cx, cy, p) + PI)
}

#[cfg(test)]
pub(crate) mod tests_support {
    use aquachat_runtime::site::{BasePose, Limits, Pen, Point2, Site, World};

    /// The paper's world: one 5 m pen at the origin, base at (-10, -7).
    pub(crate) fn paper_site() -> Site {
        Site {
            vehicle: Default::default(),
            world: World {
                base: BasePose {
                    x: -10.0,
                    y: -7.0,
                    z: 0.0,
                    yaw_deg: 0.0,
                },
                pens: vec![Pen::Cylinder {
                    id: "cage-1".into(),
                    center: Point2 { x: 0.0, y: 0.0 },
                    diameter_m: 5.0,
                    depth_m: 5.0,
                    top_z: 0.0,
                }],
                water: Default::default(),
                defects: vec![],
                obstacles: vec![],
                net: Default::default(),
            },
            limits: Limits {
                max_depth_m: 20.0,
                min_standoff_m: 0.5,
                max_standoff_m: 10.0,
                max_speed_m_s: 1.0,
                max_hold_s: 600.0,
                geofence: None,
            },
        }
    }
}

#[cfg(test)]
mod tests {
    use super::tests_support::paper_site;
    use super::*;
    use std::f64::consts::TAU;

    #[test]
    fn helix_points_lie_on_the_cylinder_and_descend() {
        let seg = Segment::Arc {
            cx: 0.0,
            cy: 0.0,
            radius: 5.5,
            a0: 0.0,
            a1: TAU * 2.0,
            z0: 0.5,
            z1: 4.5,
        };
        let len = seg.length();
        assert!((len - (5.5 * TAU * 2.0_f64).hypot(4.0)).abs() < 1e-9);
        for k in 0..=20 {
            let p = seg.at(len * k as f64 / 20.0);
            assert!((p.position.x.hypot(p.position.y) - 5.5).abs() < 1e-9);
            let t = p.tangent;
            assert!(((t[0] * t[0] + t[1] * t[1] + t[2] * t[2]).sqrt() - 1.0).abs() < 1e-9);
        }
        assert!((seg.end().z - 4.5).abs() < 1e-12);
    }

    #[test]
    fn path_is_continuous_across_segments() {
        let a = Position::new(0.0, 0.0, 1.0);
        let b = Position::new(3.0, 4.0, 1.0);
        let c = Position::new(3.0, 4.0, 3.0);
        let path = Path::new(vec![
            Segment::Line { from: a, to: b },
            Segment::Line { from: b, to: c },
        ]);
        assert_eq!(path.length(), 7.0);
        assert_eq!(path.at(5.0).unwrap().position, b);
        assert_eq!(path.at(6.0).unwrap().position, Position::new(3.0, 4.0, 2.0));
        assert_eq!(path.at(99.0).unwrap().position, c);
        assert!(Path::new(vec![]).at(0.0).is_none());
    }

    #[test]
    fn a_route_through_the_pen_goes_around_it() {
        let site = paper_site();
        let from = Position::new(-10.0, 0.0, 2.0);
        let to = Position::new(5.0, 0.0, 2.0);
        let route = Path::new(route_around(from, to, &site, 0.8));
        let steps = 400;
        for k in 0..=steps {
            let p = route
                .at(route.length() * k as f64 / steps as f64)
                .unwrap()
                .position;
            assert!(
                p.x.hypot(p.y) >= 2.5 + 0.8 - 1e-6,
                "{p:?} inside the keep-out"
            );
        }
        assert!(route.end().unwrap().distance(&to) < 1e-9);
        // A clear line stays a line.
        let clear = route_around(from, Position::new(-10.0, 8.0, 2.0), &site, 0.8);
        assert_eq!(clear.len(), 1);
    }
}
