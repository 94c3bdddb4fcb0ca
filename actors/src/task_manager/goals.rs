//! From plan actions to controller goals: where a target is, and which path inspects a region,
//! worked out from the world geometry and the camera.

use std::f64::consts::TAU;

use aquachat_runtime::msg::{GoalKind, NavState, Pose, Position, Trajectory};
use aquachat_runtime::plan::{Action, Detail, Face, OperatorLimits, Part, Pattern, Region, Target};
use aquachat_runtime::site::{Pen, Site};
use serde::Deserialize;

/// `[task_manager.inspection]`: how inspections are flown.
#[derive(Debug, Clone, PartialEq, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct InspectionConfig {
    /// Path speed at normal detail, m/s.
    pub speed_m_s: f64,
    /// Path speed at high detail, m/s.
    pub high_detail_speed_m_s: f64,
    /// Gone to `[vehicle.camera] vfov_deg`: a value here is an error that says so.
    pub camera_vfov_deg: Option<f64>,
    /// Overlap between neighbouring rows (or helix turns) of pictures, 0..1.
    pub overlap: f64,
    /// The same at high detail.
    pub high_detail_overlap: f64,
    /// Never inspect shallower than this, m (keeps the vehicle clear of the surface).
    pub min_depth_m: f64,
    /// Standoff for `move_to` a cage or a region, m.
    pub approach_standoff_m: f64,
    /// `move_to` tolerance, m.
    pub tolerance_m: f64,
    /// An inspection that saw less of its region than this share (0..1) is flown once
    /// more, closer; if still short, it ends saying how much was seen.
    pub min_coverage: f64,
}

impl Default for InspectionConfig {
    fn default() -> Self {
        Self {
            speed_m_s: 0.3,
            high_detail_speed_m_s: 0.15,
            camera_vfov_deg: None,
            overlap: 0.3,
            high_detail_overlap: 0.6,
            min_depth_m: 0.5,
            approach_standoff_m: 2.0,
            tolerance_m: 0.1,
            min_coverage: 0.9,
        }
    }
}

/// The goal that carries out `action`, or `None` for actions that do not move the vehicle.
/// Its depths keep to the plan's `limits`, whatever the path would otherwise do (a camera
/// footprint taller than a band, the minimum working depth): the plan was checked against
/// the limits, and this makes the flight keep to them too.
pub fn goal_for(
    action: &Action,
    site: &Site,
    here: &NavState,
    cfg: &InspectionConfig,
    limits: &OperatorLimits,
) -> Result<Option<GoalKind>, String> {
    let tolerance_m = cfg.tolerance_m;
    Ok(match action {
        Action::MoveTo { target } => {
            let mut pose = target_pose(target, site, here, cfg)?;
            // The base ends the work: no floor holds it.
            if *target != Target::Base {
                pose.position.z = limits.clamp(pose.position.z);
            }
            pose.position = inside_limits(pose.position, site);
            Some(GoalKind::MoveTo {
                pose,
                speed_m_s: None,
                tolerance_m,
            })
        }
        Action::Inspect {
            region,
            pattern,
            standoff_m,
            detail,
            capture_every_m,
        } => {
            let mut trajectory =
                inspection_path(region, *pattern, *standoff_m, *detail, site, here, cfg)?;
            let (z_start, z_end) = trajectory.depths_mut();
            *z_start = limits.clamp(*z_start);
            *z_end = limits.clamp(*z_end);
            Some(GoalKind::Follow {
                trajectory,
                capture_every_m: *capture_every_m,
            })
        }
        Action::Surface => Some(GoalKind::Surface),
        Action::Hold { duration_s } => Some(GoalKind::Hold {
            duration_s: Some(*duration_s),
        }),
        Action::Capture | Action::Detect { .. } | Action::Report => None,
    })
}

/// How far inside the site's depth limit and geofence a goal at their edge is held. The
/// vehicle overshoots a target by a little (0.12 m at 20 m deep in the simulator), and a
/// limit is a limit: "go to depth 20" on a 20 m site stops 0.25 m short of it.
pub const LIMIT_MARGIN_M: f64 = 0.25;

/// Where a `move_to` goal stops short of the point the plan named (held inside the site's
/// limits, or the operator's depth limits), said for the action's status; `None` when the
/// goal is the point.
pub fn held_short(action: &Action, goal: &GoalKind) -> Option<String> {
    let (
        Action::MoveTo {
            target: Target::Point { x, y, z },
        },
        GoalKind::MoveTo { pose, .. },
    ) = (action, goal)
    else {
        return None;
    };
    let p = pose.position;
    let moved = (p.x - x).abs() > 1e-6 || (p.y - y).abs() > 1e-6 || (p.z - z).abs() > 1e-6;
    moved.then(|| {
        format!(
            "going to ({:.2}, {:.2}, {:.2}) instead of ({x:.2}, {y:.2}, {z:.2}): a goal is kept \
             {LIMIT_MARGIN_M} m inside the site's depth and fence limits, and within any depth \
             limit the operator set",
            p.x, p.y, p.z
        )
    })
}

/// `p`, kept `LIMIT_MARGIN_M` inside the site's limits where it is nearer them than that.
fn inside_limits(mut p: Position, site: &Site) -> Position {
    let limits = &site.limits;
    if limits.max_depth_m > LIMIT_MARGIN_M {
        p.z = p.z.min(limits.max_depth_m - LIMIT_MARGIN_M);
    }
    if let Some(fence) = &limits.geofence {
        let keep = |v: f64, lo: f64, hi: f64| {
            if hi - lo > 2.0 * LIMIT_MARGIN_M {
                v.clamp(lo + LIMIT_MARGIN_M, hi - LIMIT_MARGIN_M)
            } else {
                v
            }
        };
        p.x = keep(p.x, fence.north_min, fence.north_max);
        p.y = keep(p.y, fence.east_min, fence.east_max);
    }
    p
}

fn pen_of<'a>(region: &Region, site: &'a Site, here: &Position) -> Result<&'a Pen, String> {
    site.pen_for(region, Some(here))
        .ok_or_else(|| match &region.cage {
            Some(id) => format!("there is no pen `{id}` in this world"),
            None => "there is no net pen in this world".to_string(),
        })
}

/// Where a `move_to` target is, and the heading to arrive with.
pub fn target_pose(
    target: &Target,
    site: &Site,
    here: &NavState,
    cfg: &InspectionConfig,
) -> Result<Pose, String> {
    let p = &here.position;
    let clamp_depth = |mut pose: Pose| {
        pose.position.z = pose.position.z.max(cfg.min_depth_m);
        pose
    };
    match target {
        Target::Base => Ok(site.world.base.pose()),
        Target::Cage { id } => {
            let pen = site
                .pen(id)
                .ok_or_else(|| format!("there is no pen `{id}` in this world"))?;
            Ok(clamp_depth(pen.region_pose(
                &Region::all(),
                cfg.approach_standoff_m,
                Some(p),
            )))
        }
        Target::Region { region } => {
            let pen = pen_of(region, site, p)?;
            Ok(clamp_depth(pen.region_pose(
                region,
                cfg.approach_standoff_m,
                Some(p),
            )))
        }
        Target::Point { x, y, z } => Ok(Pose {
            position: Position::new(*x, *y, *z),
            yaw: here.attitude.yaw,
        }),
        Target::Depth { z } => Ok(Pose {
            position: Position::new(p.x, p.y, *z),
            yaw: here.attitude.yaw,
        }),
    }
}

/// The path that inspects `region` at `standoff_m`.
///
/// - Round pen, whole circumference: a helix (`auto`, `helix`) from the top of the band to its
///   bottom, descending one camera footprint (less the overlap) per turn; `orbit` circles once
///   at the middle of the band; `zigzag` sweeps rows around the whole circle.
/// - Round pen, one face or part: horizontal rows over the arc, back and forth (a helix over
///   part of a circle is not a helix; `helix` and `orbit` there fly the same rows).
/// - Flat panel: horizontal rows in front of it (`orbit`: one row at mid-depth).
pub fn inspection_path(
    region: &Region,
    pattern: Pattern,
    standoff_m: f64,
    detail: Detail,
    site: &Site,
    here: &NavState,
    cfg: &InspectionConfig,
) -> Result<Trajectory, String> {
    let pen = pen_of(region, site, &here.position)?;
    let (speed, overlap) = match detail {
        Detail::Normal => (cfg.speed_m_s, cfg.overlap),
        Detail::High => (cfg.high_detail_speed_m_s, cfg.high_detail_overlap),
    };
    let footprint = 2.0 * standoff_m * (site.vehicle.camera.vfov_deg.to_radians() / 2.0).tan();
    let spacing = (footprint * (1.0 - overlap.clamp(0.0, 0.95))).max(0.2);
    let (z0, z1) = pen.band_range(region.band);
    // The camera sees half a footprint above and below: keep the path inside the band by that,
    // and at mid-band when the footprint is taller than the band (a far standoff).
    let mid = 0.5 * (z0 + z1);
    let top = (z0 + footprint / 2.0)
        .min(mid)
        .max(cfg.min_depth_m)
        .min(site.limits.max_depth_m);
    let bottom = (z1 - footprint / 2.0)
        .max(mid)
        .max(top)
        .min(site.limits.max_depth_m);
    match pen {
        Pen::Cylinder {
            center, diameter_m, ..
        } => {
            // Never a path inside the keep-out, whatever the plan says (the controller's guard
            // would then have to fight the path the whole way round).
            let radius_m = diameter_m / 2.0 + standoff_m.max(site.limits.min_standoff_m);
            let center = Position::new(center.x, center.y, 0.0);
            let whole = region.face == Face::All && region.part == Part::All;
            let here_bearing = (here.position.y - center.y).atan2(here.position.x - center.x);
            let (a0, a1) = pen.region_arc(region, Some(&here.position));
            Ok(match (whole, pattern) {
                (true, Pattern::Helix | Pattern::Auto) => Trajectory::Helix {
                    center,
                    radius_m,
                    start_azimuth: here_bearing,
                    turns: ((bottom - top) / spacing).ceil().max(1.0),
                    z_start: top,
                    z_end: bottom,
                    speed_m_s: speed,
                },
                (true, Pattern::Orbit) => {
                    let mid = 0.5 * (top + bottom);
                    Trajectory::Helix {
                        center,
                        radius_m,
                        start_azimuth: here_bearing,
                        turns: 1.0,
                        z_start: mid,
                        z_end: mid,
                        speed_m_s: speed,
                    }
                }
                (true, Pattern::Zigzag) => Trajectory::ArcSweep {
                    center,
                    radius_m,
                    azimuth_from: here_bearing,
                    azimuth_to: here_bearing + TAU,
                    z_start: top,
                    z_end: bottom,
                    row_spacing_m: spacing,
                    speed_m_s: speed,
                },
                (false, _) => {
                    // Start at the end of the arc nearer the vehicle.
                    let near_a0 = angular_gap(here_bearing, a0) <= angular_gap(here_bearing, a1);
                    let (from, to) = if near_a0 { (a0, a1) } else { (a1, a0) };
                    let (z_start, z_end) = if pattern == Pattern::Orbit {
                        let mid = 0.5 * (top + bottom);
                        (mid, mid)
                    } else {
                        (top, bottom)
                    };
                    Trajectory::ArcSweep {
                        center,
                        radius_m,
                        azimuth_from: from,
                        azimuth_to: to,
                        z_start,
                        z_end,
                        row_spacing_m: spacing,
                        speed_m_s: speed,
                    }
                }
            })
        }
        Pen::Panel {
            top_center,
            width_m,
            facing_deg,
            ..
        } => {
            // Lateral offsets along the panel, positive to the right of a vehicle facing it.
            let half = width_m / 2.0;
            let (from, to) = match region.part {
                Part::All => (-half, half),
                Part::Left => (-half, -half / 3.0),
                Part::Center => (-half / 3.0, half / 3.0),
                Part::Right => (half / 3.0, half),
            };
            let (z_start, z_end) = if pattern == Pattern::Orbit {
                let mid = 0.5 * (top + bottom);
                (mid, mid)
            } else {
                (top, bottom)
            };
            Ok(Trajectory::Lawnmower {
                top_center: *top_center,
                facing: facing_deg.to_radians(),
                lateral_from_m: from,
                lateral_to_m: to,
                z_start,
                z_end,
                standoff_m: standoff_m.max(site.limits.min_standoff_m),
                row_spacing_m: spacing,
                speed_m_s: speed,
            })
        }
    }
}

fn angular_gap(a: f64, b: f64) -> f64 {
    aquachat_runtime::msg::wrap_angle(a - b).abs()
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::controller::route::tests_support::paper_site;
    use aquachat_runtime::plan::Band;

    fn at(x: f64, y: f64) -> NavState {
        NavState {
            position: Position::new(x, y, 0.0),
            ..NavState::default()
        }
    }

    #[test]
    fn a_goal_at_the_edge_of_the_limits_is_held_inside_them() {
        let mut site = paper_site();
        site.limits.geofence = Some(aquachat_runtime::site::Geofence {
            north_min: -50.0,
            north_max: 50.0,
            east_min: -50.0,
            east_max: 50.0,
        });
        let goal_at = |x: f64, y: f64, z: f64| {
            let action = Action::MoveTo {
                target: Target::Point { x, y, z },
            };
            let goal = goal_for(
                &action,
                &site,
                &at(0.0, 0.0),
                &InspectionConfig::default(),
                &OperatorLimits::default(),
            )
            .unwrap()
            .expect("a goal");
            let GoalKind::MoveTo { pose, .. } = &goal else {
                panic!("{goal:?}")
            };
            (pose.position, held_short(&action, &goal))
        };
        let (p, note) = goal_at(50.0, -50.0, site.limits.max_depth_m);
        assert!(note.is_some_and(|n| n.contains("19.75")));
        assert!(
            (p.z - (site.limits.max_depth_m - LIMIT_MARGIN_M)).abs() < 1e-9,
            "{p:?}"
        );
        assert!((p.x - (50.0 - LIMIT_MARGIN_M)).abs() < 1e-9, "{p:?}");
        assert!((p.y - (-50.0 + LIMIT_MARGIN_M)).abs() < 1e-9, "{p:?}");
        // Well inside the limits, a goal is where the plan put it, and nothing is said.
        let (p, note) = goal_at(10.0, 5.0, 3.0);
        assert_eq!(p, Position::new(10.0, 5.0, 3.0));
        assert_eq!(note, None);
    }

    #[test]
    fn paper_helix_at_three_metres() {
        let site = paper_site();
        let t = inspection_path(
            &Region::all(),
            Pattern::Helix,
            3.0,
            Detail::Normal,
            &site,
            &at(-10.0, -7.0),
            &InspectionConfig::default(),
        )
        .unwrap();
        let Trajectory::Helix {
            radius_m,
            turns,
            z_start,
            z_end,
            start_azimuth,
            ..
        } = t
        else {
            panic!("not a helix: {t:?}")
        };
        assert_eq!(radius_m, 5.5);
        assert!(turns >= 1.0);
        assert!(z_start >= 0.5 && z_end <= 5.0 && z_end >= z_start);
        // Starts on the vehicle's side of the pen.
        assert!((start_azimuth - (-7.0f64).atan2(-10.0)).abs() < 1e-12);
    }

    #[test]
    fn a_face_is_swept_in_rows_over_its_arc() {
        let site = paper_site();
        let region = Region {
            face: Face::East,
            ..Region::all()
        };
        let t = inspection_path(
            &region,
            Pattern::Auto,
            2.0,
            Detail::High,
            &site,
            &at(0.0, 10.0),
            &InspectionConfig::default(),
        )
        .unwrap();
        let Trajectory::ArcSweep {
            azimuth_from,
            azimuth_to,
            speed_m_s,
            ..
        } = t
        else {
            panic!("not a sweep: {t:?}")
        };
        let (lo, hi) = (azimuth_from.min(azimuth_to), azimuth_from.max(azimuth_to));
        assert!((lo - std::f64::consts::FRAC_PI_4).abs() < 1e-9);
        assert!((hi - 3.0 * std::f64::consts::FRAC_PI_4).abs() < 1e-9);
        assert_eq!(speed_m_s, 0.15);
    }

    #[test]
    fn moving_to_a_cage_stops_at_the_standoff_on_the_near_side() {
        let site = paper_site();
        let pose = target_pose(
            &Target::Cage {
                id: "cage-1".into(),
            },
            &site,
            &at(-10.0, 0.0),
            &InspectionConfig::default(),
        )
        .unwrap();
        assert!((pose.position.x + 4.5).abs() < 1e-9 && pose.position.y.abs() < 1e-9);
        assert!(pose.yaw.abs() < 1e-9, "faces north, toward the pen");
        assert!(
            target_pose(
                &Target::Cage {
                    id: "cage-7".into()
                },
                &site,
                &at(0.0, 0.0),
                &InspectionConfig::default()
            )
            .is_err()
        );
    }

    fn depths(goal: Option<GoalKind>) -> (f64, f64) {
        match goal {
            Some(GoalKind::Follow { mut trajectory, .. }) => {
                let (a, b) = trajectory.depths_mut();
                (*a, *b)
            }
            Some(GoalKind::MoveTo { pose, .. }) => (pose.position.z, pose.position.z),
            other => panic!("{other:?}"),
        }
    }

    #[test]
    fn a_band_is_flown_inside_itself_even_from_far_off() {
        // At 4 m off, the camera sees 4.6 m of net: more than the 1.7 m top band.
        let site = paper_site();
        let top = Region {
            band: Band::Top,
            ..Region::all()
        };
        let t = inspection_path(
            &top,
            Pattern::Helix,
            4.0,
            Detail::Normal,
            &site,
            &at(-10.0, -7.0),
            &InspectionConfig::default(),
        )
        .unwrap();
        let Trajectory::Helix { z_start, z_end, .. } = t else {
            panic!("{t:?}")
        };
        let (lo, hi) = site.world.pens[0].band_range(Band::Top);
        assert!(
            z_start >= lo && z_end <= hi,
            "{z_start}..{z_end} outside {lo}..{hi}"
        );
    }

    #[test]
    fn goals_keep_to_the_operators_depth_limits() {
        let site = paper_site();
        let here = at(-10.0, -7.0);
        let cfg = InspectionConfig::default();
        let limits = |min: Option<f64>, max: Option<f64>| OperatorLimits {
            min_depth_m: min,
            max_depth_m: max,
        };
        let inspect = Action::Inspect {
            region: Region::all(),
            pattern: Pattern::Helix,
            standoff_m: 2.0,
            detail: Detail::Normal,
            capture_every_m: None,
        };
        let free =
            depths(goal_for(&inspect, &site, &here, &cfg, &OperatorLimits::default()).unwrap());
        assert!(
            free.1 > 3.5,
            "the whole net, down to its bottom band: {free:?}"
        );
        let (a, b) =
            depths(goal_for(&inspect, &site, &here, &cfg, &limits(None, Some(3.0))).unwrap());
        assert!(a >= 0.5 && b <= 3.0, "{a}..{b}");
        let (a, _) =
            depths(goal_for(&inspect, &site, &here, &cfg, &limits(Some(2.0), None)).unwrap());
        assert!(a >= 2.0, "{a}");
        let cage = Action::MoveTo {
            target: Target::Cage {
                id: "cage-1".into(),
            },
        };
        let (z, _) = depths(goal_for(&cage, &site, &here, &cfg, &limits(None, Some(1.0))).unwrap());
        assert_eq!(z, 1.0, "the approach rises to the ceiling");
        let home = Action::MoveTo {
            target: Target::Base,
        };
        let (z, _) = depths(goal_for(&home, &site, &here, &cfg, &limits(Some(2.0), None)).unwrap());
        assert_eq!(z, 0.0, "no floor holds the way home");
    }
}
