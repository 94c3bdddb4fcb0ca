//! The hard minimum standoff: whatever the plan and the reference say, the controller never
//! aims inside, or pushes toward, a net closer than the site's `min_standoff_m`.

use aquachat_runtime::msg::Position;
use aquachat_runtime::site::{Pen, Site};

/// Depth margin above and below a net within which it counts as in the way, m.
const DEPTH_MARGIN_M: f64 = 0.5;

/// Moves `p` radially out of any pen's keep-out zone (net radius + minimum standoff).
pub fn clamp_reference(p: Position, site: &Site) -> Position {
    let mut p = p;
    for pen in &site.world.pens {
        let Pen::Cylinder {
            center, diameter_m, ..
        } = pen
        else {
            continue;
        };
        if !within_depth(pen, &p) {
            continue;
        }
        let keep_out = diameter_m / 2.0 + site.limits.min_standoff_m;
        let (dx, dy) = (p.x - center.x, p.y - center.y);
        let r = dx.hypot(dy);
        if r < keep_out {
            let (ux, uy) = if r > 1e-9 {
                (dx / r, dy / r)
            } else {
                (1.0, 0.0)
            };
            p.x = center.x + ux * keep_out;
            p.y = center.y + uy * keep_out;
        }
    }
    p
}

/// Removes from a horizontal force demand (world frame) any part that pushes a vehicle at `p`
/// toward a net it is already closer to than the minimum standoff, and adds a push outward
/// that grows with the intrusion. Returns the corrected demand.
pub fn limit_force(p: &Position, force: [f64; 2], site: &Site) -> [f64; 2] {
    let mut f = force;
    for pen in &site.world.pens {
        if !within_depth(pen, p) {
            continue;
        }
        let d = pen.distance_to_net(p);
        let min = site.limits.min_standoff_m;
        if d >= min {
            continue;
        }
        let Some(n) = outward_normal(pen, p) else {
            continue;
        };
        let inward = -(f[0] * n[0] + f[1] * n[1]);
        if inward > 0.0 {
            f[0] += inward * n[0];
            f[1] += inward * n[1];
        }
        let push = ((min - d) / min.max(0.1)).clamp(0.0, 1.0);
        f[0] += push * n[0];
        f[1] += push * n[1];
    }
    f
}

fn within_depth(pen: &Pen, p: &Position) -> bool {
    let (top, bottom) = pen.depth_range();
    p.z >= top - DEPTH_MARGIN_M && p.z <= bottom + DEPTH_MARGIN_M
}

fn outward_normal(pen: &Pen, p: &Position) -> Option<[f64; 2]> {
    match pen {
        Pen::Cylinder { center, .. } => {
            let (dx, dy) = (p.x - center.x, p.y - center.y);
            let r = dx.hypot(dy);
            (r > 1e-9).then(|| [dx / r, dy / r])
        }
        Pen::Panel { facing_deg, .. } => {
            let f = facing_deg.to_radians();
            Some([f.cos(), f.sin()])
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::controller::route::tests_support::paper_site;

    #[test]
    fn a_reference_inside_the_keep_out_is_pushed_to_its_edge() {
        let site = paper_site();
        let p = clamp_reference(Position::new(1.0, 0.0, 2.0), &site);
        assert!((p.x - 3.0).abs() < 1e-12 && p.y == 0.0);
        // Below the net, the pen is no obstacle.
        let deep = Position::new(1.0, 0.0, 9.0);
        assert_eq!(clamp_reference(deep, &site), deep);
    }

    #[test]
    fn no_force_toward_the_net_once_too_close() {
        let site = paper_site();
        let close = Position::new(2.8, 0.0, 2.0);
        let f = limit_force(&close, [-1.0, 0.3], &site);
        assert!(f[0] > 0.0, "{f:?}");
        assert!((f[1] - 0.3).abs() < 1e-12);
        let far = Position::new(6.0, 0.0, 2.0);
        assert_eq!(limit_force(&far, [-1.0, 0.3], &site), [-1.0, 0.3]);
    }
}
