//! The hard minimum standoff: whatever the plan and the reference say, the controller never
//! aims inside, or pushes toward, a net closer than the site's `min_standoff_m`.

use aquachat_runtime::msg::Position;
use aquachat_runtime::site::{Pen, Site};

use super::guidance::Reference;

/// Depth margin above and below a net within which it counts as in the way, m.
const DEPTH_MARGIN_M: f64 = 0.5;

/// Moves a reference out of any net's keep-out zone, `margin_m` beyond the minimum standoff
/// (the vehicle tracks its reference only to within a few centimetres, and knows its position
/// only as well as its navigation): radially for a round pen, straight out in front of a
/// panel. Its velocity follows: no part of it toward the net, and around a pen the speed along
/// the net scales with the larger radius, so the feed-forward matches the path actually flown.
pub fn clamp_reference(r: &mut Reference, site: &Site, margin_m: f64) {
    let min = site.limits.min_standoff_m + margin_m.max(0.0);
    for pen in &site.world.pens {
        let p = r.pose.position;
        if !within_depth(pen, &p) {
            continue;
        }
        let v = r.velocity;
        match pen {
            Pen::Cylinder {
                center, diameter_m, ..
            } => {
                let keep_out = diameter_m / 2.0 + min;
                let (dx, dy) = (p.x - center.x, p.y - center.y);
                let radius = dx.hypot(dy);
                if radius >= keep_out {
                    continue;
                }
                let (ux, uy) = if radius > 1e-9 {
                    (dx / radius, dy / radius)
                } else {
                    (1.0, 0.0)
                };
                r.pose.position.x = center.x + ux * keep_out;
                r.pose.position.y = center.y + uy * keep_out;
                let along = (-v[0] * uy + v[1] * ux) * keep_out / radius.max(1e-3);
                let outward = (v[0] * ux + v[1] * uy).max(0.0);
                r.velocity = [outward * ux - along * uy, outward * uy + along * ux, v[2]];
            }
            Pen::Panel {
                top_center,
                width_m,
                facing_deg,
                ..
            } => {
                let f = facing_deg.to_radians();
                let (nx, ny) = (f.cos(), f.sin());
                let (dx, dy) = (p.x - top_center.x, p.y - top_center.y);
                let normal = dx * nx + dy * ny;
                let lateral = (-dx * ny + dy * nx).abs();
                // Only the working side, in front of the panel, is kept clear.
                if lateral <= width_m / 2.0 + min && (0.0..min).contains(&normal) {
                    r.pose.position.x += (min - normal) * nx;
                    r.pose.position.y += (min - normal) * ny;
                    let inward = (v[0] * nx + v[1] * ny).min(0.0);
                    r.velocity = [v[0] - inward * nx, v[1] - inward * ny, v[2]];
                }
            }
        }
    }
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
    use aquachat_runtime::msg::Pose;
    use aquachat_runtime::site::Pen;

    fn reference(p: Position, velocity: [f64; 3]) -> Reference {
        Reference {
            pose: Pose {
                position: p,
                yaw: 0.0,
            },
            velocity,
            ..Reference::default()
        }
    }

    fn clamped(p: Position, velocity: [f64; 3], site: &Site, margin: f64) -> Reference {
        let mut r = reference(p, velocity);
        clamp_reference(&mut r, site, margin);
        r
    }

    #[test]
    fn a_reference_inside_the_keep_out_is_pushed_to_its_edge() {
        let site = paper_site();
        let r = clamped(Position::new(1.0, 0.0, 2.0), [0.0; 3], &site, 0.0);
        assert!((r.pose.position.x - 3.0).abs() < 1e-12 && r.pose.position.y == 0.0);
        let r = clamped(Position::new(1.0, 0.0, 2.0), [0.0; 3], &site, 0.2);
        assert!((r.pose.position.x - 3.2).abs() < 1e-12);
        // Below the net, the pen is no obstacle.
        let deep = Position::new(1.0, 0.0, 9.0);
        assert_eq!(clamped(deep, [0.0; 3], &site, 0.0).pose.position, deep);
    }

    #[test]
    fn a_clamped_reference_moves_along_the_wider_circle_and_never_inward() {
        let site = paper_site();
        // On the net (radius 2.5), moving east at 0.3 m/s and 0.1 m/s inward.
        let r = clamped(Position::new(2.5, 0.0, 2.0), [-0.1, 0.3, 0.05], &site, 0.0);
        assert!(
            (r.velocity[1] - 0.3 * 3.0 / 2.5).abs() < 1e-12,
            "{:?}",
            r.velocity
        );
        assert!(
            r.velocity[0].abs() < 1e-12,
            "no inward part: {:?}",
            r.velocity
        );
        assert_eq!(r.velocity[2], 0.05);
    }

    #[test]
    fn a_reference_too_close_to_a_panel_is_moved_out_in_front() {
        let mut site = paper_site();
        site.world.pens = vec![Pen::Panel {
            id: "net-1".into(),
            top_center: Position::new(0.0, 0.0, 0.0),
            width_m: 3.0,
            height_m: 2.0,
            facing_deg: 180.0,
        }];
        let r = clamped(Position::new(-0.1, 1.0, 1.0), [0.2, 0.1, 0.0], &site, 0.0);
        let p = r.pose.position;
        assert!(
            (p.x + 0.5).abs() < 1e-9 && (p.y - 1.0).abs() < 1e-9,
            "{p:?}"
        );
        assert!(r.velocity[0].abs() < 1e-9 && (r.velocity[1] - 0.1).abs() < 1e-9);
        let behind = Position::new(0.3, 0.0, 1.0);
        assert_eq!(clamped(behind, [0.0; 3], &site, 0.0).pose.position, behind);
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
