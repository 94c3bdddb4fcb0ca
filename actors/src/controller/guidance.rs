//! Guidance: turns a controller goal into a moving reference (position, heading and their
//! rates) for the PID loops, and says when the goal is reached.
//!
//! The reference moves along a [`Path`] at a speed that ramps up and down within the
//! acceleration limit (a trapezoid, ending at rest where the goal must stop). When the vehicle
//! lags far behind (a current, a slow thruster) the reference waits for it instead of running
//! away. While inspecting, the heading looks at the pen's axis, so the camera faces the net.

use std::f64::consts::{FRAC_PI_2, TAU};

use aquachat_runtime::msg::{
    GoalKind, GoalState, NavState, Pose, Position, Trajectory, wrap_angle,
};
use aquachat_runtime::site::Site;
use serde::Deserialize;

use super::route::{Path, Segment, facing_axis, route_around};

/// `[controller.guidance]`.
#[derive(Debug, Clone, PartialEq, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct GuidanceConfig {
    /// Cruise speed of `move_to` and transits, m/s.
    pub cruise_speed_m_s: f64,
    /// Acceleration of the reference, m/s^2.
    pub accel_m_s2: f64,
    /// Fastest turn of the reference heading, deg/s.
    pub yaw_rate_deg_s: f64,
    /// Transits keep at least this far from any net, m.
    pub clearance_m: f64,
    /// The reference slows when the vehicle lags more than this, m ...
    pub lag_slow_m: f64,
    /// ... and waits when it lags more than this, m.
    pub lag_stop_m: f64,
    /// Ascent speed when surfacing, m/s.
    pub surface_speed_m_s: f64,
    /// A `move_to` is settled below this speed, m/s ...
    pub settle_speed_m_s: f64,
    /// ... held for this long, s ...
    pub settle_time_s: f64,
    /// ... and within this heading error, deg.
    pub yaw_tolerance_deg: f64,
    /// Surfacing is done above this depth, m.
    pub surface_depth_m: f64,
    /// `move_to` tolerance when a goal gives none (zero), m.
    pub tolerance_m: f64,
    /// An inspection path starts once the vehicle is this close to its start, m ...
    pub path_start_tolerance_m: f64,
    /// ... or after waiting this long there, s.
    pub path_start_timeout_s: f64,
}

impl Default for GuidanceConfig {
    fn default() -> Self {
        Self {
            cruise_speed_m_s: 0.5,
            accel_m_s2: 0.15,
            yaw_rate_deg_s: 25.0,
            clearance_m: 0.8,
            lag_slow_m: 0.3,
            lag_stop_m: 1.5,
            surface_speed_m_s: 0.25,
            settle_speed_m_s: 0.05,
            settle_time_s: 2.0,
            yaw_tolerance_deg: 5.0,
            surface_depth_m: 0.15,
            tolerance_m: 0.1,
            path_start_tolerance_m: 0.1,
            path_start_timeout_s: 20.0,
        }
    }
}

/// Where the vehicle should be now, and how that is moving.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Reference {
    /// Position and heading.
    pub pose: Pose,
    /// Velocity of the reference, world NED, m/s.
    pub velocity: [f64; 3],
    /// Rate of the reference heading, rad/s.
    pub yaw_rate: f64,
    /// True while on the inspection path (not transiting to it).
    pub on_path: bool,
}

/// The result of one guidance step.
#[derive(Debug, Clone, PartialEq)]
pub struct Step {
    /// The reference, or `None` for zero thrust (idle).
    pub reference: Option<Reference>,
    /// Goal state.
    pub state: GoalState,
    /// 0..=1.
    pub progress: f64,
    /// Pictures due since the last step (`capture_every_m`).
    pub captures_due: u32,
}

enum Heading {
    /// Turn toward a fixed heading at the rate limit.
    Turn { yaw: f64, to: f64 },
    /// Look at the vertical axis through `(cx, cy)`.
    Face { cx: f64, cy: f64 },
    /// Keep one heading (looking at a flat panel).
    Fixed { yaw: f64 },
}

/// A path with a speed profile along it.
struct Profiled {
    path: Path,
    heading: Heading,
    top_speed: f64,
    s: f64,
    v: f64,
    on_path: bool,
}

impl Profiled {
    fn new(path: Path, heading: Heading, top_speed: f64, on_path: bool) -> Self {
        Self {
            path,
            heading,
            top_speed: top_speed.max(0.01),
            s: 0.0,
            v: 0.0,
            on_path,
        }
    }

    fn done(&self) -> bool {
        self.s >= self.path.length() - 1e-6 && self.v < 1e-3
    }

    fn advance(&mut self, dt: f64, lag_m: f64, cfg: &GuidanceConfig) -> Reference {
        let remaining = (self.path.length() - self.s).max(0.0);
        let lag = if lag_m <= cfg.lag_slow_m {
            1.0
        } else {
            (1.0 - (lag_m - cfg.lag_slow_m) / (cfg.lag_stop_m - cfg.lag_slow_m).max(1e-6))
                .clamp(0.0, 1.0)
        };
        let stopping = (2.0 * cfg.accel_m_s2 * remaining).sqrt();
        let target = (self.top_speed * lag).min(stopping);
        let dv = cfg.accel_m_s2 * dt;
        self.v = if target > self.v {
            (self.v + dv).min(target)
        } else {
            (self.v - dv).max(target)
        };
        self.s = (self.s + self.v * dt).min(self.path.length());
        if self.path.length() - self.s < 1e-6 {
            self.v = if remaining < 1e-6 { 0.0 } else { self.v };
        }
        let point = self.path.at(self.s);
        let (position, tangent, bearing_rate) = match point {
            Some(p) => (p.position, p.tangent, p.bearing_per_m * self.v),
            None => (Position::default(), [0.0; 3], 0.0),
        };
        let (yaw, yaw_rate) = match &mut self.heading {
            Heading::Turn { yaw, to } => {
                let max = cfg.yaw_rate_deg_s.to_radians() * dt;
                let step = wrap_angle(*to - *yaw).clamp(-max, max);
                *yaw = wrap_angle(*yaw + step);
                (*yaw, if dt > 0.0 { step / dt } else { 0.0 })
            }
            Heading::Face { cx, cy } => (facing_axis(*cx, *cy, &position), bearing_rate),
            Heading::Fixed { yaw } => (*yaw, 0.0),
        };
        Reference {
            pose: Pose { position, yaw },
            velocity: [
                tangent[0] * self.v,
                tangent[1] * self.v,
                tangent[2] * self.v,
            ],
            yaw_rate,
            on_path: self.on_path,
        }
    }
}

enum Phase {
    /// Moving along a route; then settle at `target` (move_to), or start `next` (follow).
    Route {
        route: Box<Profiled>,
        target: Pose,
        next: Option<Box<Profiled>>,
        /// When the transit's reference reached the path start (the vehicle may still lag).
        arrived_s: Option<f64>,
        /// Since when the vehicle has been settled at the target.
        settled_since_s: Option<f64>,
    },
    /// Holding a pose until a time (or forever).
    Hold { pose: Pose, until_s: Option<f64> },
    /// Zero thrust.
    Idle,
}

/// Guidance for one goal.
pub struct Guidance {
    phase: Phase,
    kind: Kind,
    tolerance_m: f64,
    capture_every_m: Option<f64>,
    captured_to_m: f64,
    last_s: Option<f64>,
    path_length: f64,
    cfg: GuidanceConfig,
}

#[derive(Debug, Clone, Copy, PartialEq)]
enum Kind {
    MoveTo,
    Follow,
    Hold,
    Surface,
    Idle,
}

impl Guidance {
    /// Plans the reference for `goal`, starting from where the vehicle is.
    pub fn start(goal: &GoalKind, nav: &NavState, site: &Site, cfg: &GuidanceConfig) -> Self {
        let here = Pose {
            position: nav.position,
            yaw: nav.attitude.yaw,
        };
        let route_to = |to: Position, yaw: f64, speed: f64| {
            // Around the nets only from where the vehicle knows it is: without a position it
            // goes straight (up or down, for the goals such a vehicle is given).
            let segments = if nav.position_known {
                route_around(here.position, to, site, cfg.clearance_m)
            } else {
                vec![Segment::Line {
                    from: here.position,
                    to,
                }]
            };
            Profiled::new(
                Path::new(segments),
                Heading::Turn {
                    yaw: here.yaw,
                    to: yaw,
                },
                speed,
                false,
            )
        };
        let (phase, kind, tolerance_m, capture_every_m, path_length) = match goal {
            GoalKind::MoveTo {
                pose,
                speed_m_s,
                tolerance_m,
            } => {
                let speed = speed_m_s
                    .unwrap_or(cfg.cruise_speed_m_s)
                    .min(site.limits.max_speed_m_s);
                let phase = Phase::Route {
                    route: Box::new(route_to(pose.position, pose.yaw, speed)),
                    target: *pose,
                    next: None,
                    arrived_s: None,
                    settled_since_s: None,
                };
                let tolerance = if *tolerance_m > 0.0 {
                    *tolerance_m
                } else {
                    cfg.tolerance_m
                };
                (phase, Kind::MoveTo, tolerance, None, 0.0)
            }
            GoalKind::Follow {
                trajectory,
                capture_every_m,
            } => {
                let (path, heading, speed) = survey_path(trajectory);
                let length = path.length();
                let start = path.at(0.0).map(|p| p.position).unwrap_or(here.position);
                let start_yaw = match heading {
                    Heading::Face { cx, cy } => facing_axis(cx, cy, &start),
                    Heading::Fixed { yaw } | Heading::Turn { to: yaw, .. } => yaw,
                };
                let survey =
                    Profiled::new(path, heading, speed.min(site.limits.max_speed_m_s), true);
                let phase = Phase::Route {
                    route: Box::new(route_to(
                        start,
                        start_yaw,
                        cfg.cruise_speed_m_s.min(site.limits.max_speed_m_s),
                    )),
                    target: Pose {
                        position: start,
                        yaw: start_yaw,
                    },
                    next: Some(Box::new(survey)),
                    arrived_s: None,
                    settled_since_s: None,
                };
                (phase, Kind::Follow, f64::INFINITY, *capture_every_m, length)
            }
            GoalKind::Hold { duration_s } => (
                Phase::Hold {
                    pose: here,
                    until_s: duration_s.map(|d| nav.stamp_s + d.max(0.0)),
                },
                Kind::Hold,
                f64::INFINITY,
                None,
                0.0,
            ),
            GoalKind::Surface => {
                let top = Position::new(here.position.x, here.position.y, 0.0);
                let phase = Phase::Route {
                    route: Box::new(route_to(top, here.yaw, cfg.surface_speed_m_s)),
                    target: Pose {
                        position: top,
                        yaw: here.yaw,
                    },
                    next: None,
                    arrived_s: None,
                    settled_since_s: None,
                };
                (phase, Kind::Surface, f64::INFINITY, None, 0.0)
            }
            _ => (Phase::Idle, Kind::Idle, f64::INFINITY, None, 0.0),
        };
        Self {
            phase,
            kind,
            tolerance_m,
            capture_every_m: capture_every_m.filter(|m| *m > 0.0),
            captured_to_m: 0.0,
            last_s: None,
            path_length,
            cfg: cfg.clone(),
        }
    }

    /// Advances the reference to the time of `nav` and judges the goal.
    pub fn step(&mut self, nav: &NavState) -> Step {
        let dt = match self.last_s {
            Some(t) => (nav.stamp_s - t).clamp(0.0, 1.0),
            None => 0.0,
        };
        self.last_s = Some(nav.stamp_s);
        let cfg = self.cfg.clone();
        let here = nav.position;
        let speed = speed_of(nav);
        match &mut self.phase {
            Phase::Idle => Step {
                reference: None,
                state: GoalState::Succeeded,
                progress: 1.0,
                captures_due: 0,
            },
            Phase::Hold { pose, until_s } => {
                let done = until_s.is_some_and(|t| nav.stamp_s >= t);
                Step {
                    reference: Some(Reference {
                        pose: *pose,
                        ..Reference::default()
                    }),
                    state: if done {
                        GoalState::Succeeded
                    } else {
                        GoalState::Active
                    },
                    progress: 0.0,
                    captures_due: 0,
                }
            }
            Phase::Route {
                route,
                target,
                next,
                arrived_s,
                settled_since_s,
            } => {
                let lag = route
                    .path
                    .at(route.s)
                    .map_or(0.0, |p| p.position.distance(&here));
                let mut reference = route.advance(dt, lag, &cfg);
                let on_survey = route.on_path;
                let mut state = GoalState::Active;
                let mut progress = 0.0;
                let mut captures_due = 0;
                if on_survey {
                    progress = if self.path_length > 0.0 {
                        route.s / self.path_length
                    } else {
                        1.0
                    };
                    if let Some(every) = self.capture_every_m {
                        while route.s >= self.captured_to_m + every - 1e-9 {
                            self.captured_to_m += every;
                            captures_due += 1;
                        }
                    }
                    if route.done() {
                        state = GoalState::Succeeded;
                    }
                } else if route.done() {
                    let waited = nav.stamp_s - *arrived_s.get_or_insert(nav.stamp_s);
                    let at_start = here.distance(&target.position) <= cfg.path_start_tolerance_m;
                    match next.take_if(|_| at_start || waited >= cfg.path_start_timeout_s) {
                        Some(survey) => {
                            *route = survey;
                            if self.capture_every_m.is_some() {
                                // A picture at the very start of the path, then every N m.
                                captures_due += 1;
                            }
                        }
                        None if next.is_some() => {
                            // The reference waits at the path start for the vehicle.
                            reference = Reference {
                                pose: *target,
                                ..Reference::default()
                            };
                        }
                        None => {
                            reference = Reference {
                                pose: *target,
                                ..Reference::default()
                            };
                            let settled = match self.kind {
                                Kind::Surface => here.z <= cfg.surface_depth_m,
                                _ => {
                                    here.distance(&target.position) <= self.tolerance_m
                                        && speed <= cfg.settle_speed_m_s
                                        && wrap_angle(target.yaw - nav.attitude.yaw).abs()
                                            <= cfg.yaw_tolerance_deg.to_radians()
                                }
                            };
                            progress = 1.0;
                            if !settled {
                                *settled_since_s = None;
                            } else if self.kind == Kind::Surface
                                || nav.stamp_s - *settled_since_s.get_or_insert(nav.stamp_s)
                                    >= cfg.settle_time_s
                            {
                                state = GoalState::Succeeded;
                            }
                        }
                    }
                } else if self.kind == Kind::MoveTo || self.kind == Kind::Surface {
                    progress = if route.path.length() > 0.0 {
                        route.s / route.path.length()
                    } else {
                        1.0
                    };
                }
                Step {
                    reference: Some(reference),
                    state,
                    progress: progress.clamp(0.0, 1.0),
                    captures_due,
                }
            }
        }
    }
}

fn speed_of(nav: &NavState) -> f64 {
    let v = &nav.velocity;
    (v.u * v.u + v.v * v.v + v.w * v.w).sqrt()
}

/// The inspection path of a trajectory, where it looks, and its speed.
fn survey_path(trajectory: &Trajectory) -> (Path, Heading, f64) {
    match trajectory {
        Trajectory::Helix {
            center,
            radius_m,
            start_azimuth,
            turns,
            z_start,
            z_end,
            speed_m_s,
        } => {
            let sweep = turns.clamp(-100.0, 100.0) * TAU;
            let arc = |a0: f64, a1: f64, z0: f64, z1: f64| Segment::Arc {
                cx: center.x,
                cy: center.y,
                radius: *radius_m,
                a0,
                a1,
                z0,
                z1,
            };
            let (a0, a1) = (*start_azimuth, start_azimuth + sweep);
            let descent = arc(a0, a1, *z_start, *z_end);
            // A helix alone sees its first and last rows only where it starts and ends: a
            // wedge of the rim's band and of the bottom's goes unseen. A level turn at each
            // end sees them all round.
            let segments = if (z_end - z_start).abs() > 1e-6 && sweep.abs() > 1e-9 {
                let turn = TAU * sweep.signum();
                vec![
                    arc(a0 - turn, a0, *z_start, *z_start),
                    descent,
                    arc(a1, a1 + turn, *z_end, *z_end),
                ]
            } else {
                vec![descent]
            };
            let heading = Heading::Face {
                cx: center.x,
                cy: center.y,
            };
            (Path::new(segments), heading, *speed_m_s)
        }
        Trajectory::ArcSweep {
            center,
            radius_m,
            azimuth_from,
            azimuth_to,
            z_start,
            z_end,
            row_spacing_m,
            speed_m_s,
        } => {
            let depth = z_end - z_start;
            let rows = if depth.abs() < 1e-6 || *row_spacing_m <= 0.0 {
                1
            } else {
                ((depth.abs() / row_spacing_m).ceil() as usize + 1).min(200)
            };
            let step = if rows > 1 {
                depth / (rows - 1) as f64
            } else {
                0.0
            };
            let mut segments = Vec::with_capacity(rows * 2);
            for k in 0..rows {
                let z = z_start + step * k as f64;
                let (a0, a1) = if k % 2 == 0 {
                    (*azimuth_from, *azimuth_to)
                } else {
                    (*azimuth_to, *azimuth_from)
                };
                if k > 0 {
                    segments.push(Segment::Arc {
                        cx: center.x,
                        cy: center.y,
                        radius: *radius_m,
                        a0,
                        a1: a0,
                        z0: z - step,
                        z1: z,
                    });
                }
                segments.push(Segment::Arc {
                    cx: center.x,
                    cy: center.y,
                    radius: *radius_m,
                    a0,
                    a1,
                    z0: z,
                    z1: z,
                });
            }
            let heading = Heading::Face {
                cx: center.x,
                cy: center.y,
            };
            (Path::new(segments), heading, *speed_m_s)
        }
        Trajectory::Lawnmower {
            top_center,
            facing,
            lateral_from_m,
            lateral_to_m,
            z_start,
            z_end,
            standoff_m,
            row_spacing_m,
            speed_m_s,
        } => {
            let (n, r) = (
                (facing.cos(), facing.sin()),
                ((facing - FRAC_PI_2).cos(), (facing - FRAC_PI_2).sin()),
            );
            let at = |lateral: f64, z: f64| {
                Position::new(
                    top_center.x + standoff_m * n.0 + lateral * r.0,
                    top_center.y + standoff_m * n.1 + lateral * r.1,
                    z,
                )
            };
            let (rows, step) = rows(*z_start, *z_end, *row_spacing_m);
            let mut segments = Vec::with_capacity(rows * 2);
            let mut last: Option<Position> = None;
            for k in 0..rows {
                let z = z_start + step * k as f64;
                let (a, b) = if k % 2 == 0 {
                    (*lateral_from_m, *lateral_to_m)
                } else {
                    (*lateral_to_m, *lateral_from_m)
                };
                let (from, to) = (at(a, z), at(b, z));
                if let Some(prev) = last {
                    segments.push(Segment::Line {
                        from: prev,
                        to: from,
                    });
                }
                segments.push(Segment::Line { from, to });
                last = Some(to);
            }
            let heading = Heading::Fixed {
                yaw: wrap_angle(facing + std::f64::consts::PI),
            };
            (Path::new(segments), heading, *speed_m_s)
        }
        // Trajectory is non-exhaustive across crates; an unknown shape holds in place.
        _ => (Path::new(vec![]), Heading::Fixed { yaw: 0.0 }, 0.0),
    }
}

/// Rows between two depths no farther apart than `spacing`: their count and depth step.
fn rows(z_start: f64, z_end: f64, spacing: f64) -> (usize, f64) {
    let depth = z_end - z_start;
    let rows = if depth.abs() < 1e-6 || spacing <= 0.0 {
        1
    } else {
        ((depth.abs() / spacing).ceil() as usize + 1).min(200)
    };
    let step = if rows > 1 {
        depth / (rows - 1) as f64
    } else {
        0.0
    };
    (rows, step)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::controller::route::tests_support::paper_site;
    use aquachat_runtime::msg::{Attitude, BodyVelocity};

    fn nav_at(t: f64, p: Position, yaw: f64) -> NavState {
        NavState {
            stamp_s: t,
            position: p,
            attitude: Attitude {
                yaw,
                ..Attitude::default()
            },
            velocity: BodyVelocity::default(),
            ..NavState::default()
        }
    }

    /// Follows the reference perfectly and returns the references seen.
    fn fly(g: &mut Guidance, from: Position, seconds: f64) -> (Vec<Reference>, GoalState, u32) {
        let (mut p, mut yaw, dt) = (from, 0.0, 0.05);
        let mut seen = Vec::new();
        let mut captures = 0;
        let mut t = 0.0;
        let mut state = GoalState::Active;
        while t < seconds {
            let step = g.step(&nav_at(t, p, yaw));
            captures += step.captures_due;
            state = step.state;
            if let Some(r) = step.reference {
                p = r.pose.position;
                yaw = r.pose.yaw;
                seen.push(r);
            }
            if state == GoalState::Succeeded {
                break;
            }
            t += dt;
        }
        (seen, state, captures)
    }

    #[test]
    fn move_to_ramps_within_limits_and_ends_on_target() {
        let site = paper_site();
        let cfg = GuidanceConfig::default();
        let target = Pose {
            position: Position::new(-10.0, 7.0, 3.0),
            yaw: 1.0,
        };
        let start = Position::new(-10.0, -7.0, 0.0);
        let goal = GoalKind::MoveTo {
            pose: target,
            speed_m_s: None,
            tolerance_m: 0.05,
        };
        let mut g = Guidance::start(&goal, &nav_at(0.0, start, 0.0), &site, &cfg);
        let (refs, state, _) = fly(&mut g, start, 600.0);
        assert_eq!(state, GoalState::Succeeded);
        let last = refs.last().unwrap();
        assert!(last.pose.position.distance(&target.position) < 1e-9);
        let top = refs
            .iter()
            .map(|r| r.velocity.iter().map(|v| v * v).sum::<f64>().sqrt())
            .fold(0.0, f64::max);
        assert!(
            top <= cfg.cruise_speed_m_s + 1e-9 && top > 0.4,
            "top speed {top}"
        );
    }

    #[test]
    fn without_a_position_the_surface_is_straight_up_whatever_the_numbers_say() {
        // A vehicle that knows no position reports (0, 0): the pen's centre, inside its net.
        // It must not be routed out of a net it is not in.
        let site = paper_site();
        let here = Position::new(0.0, 0.0, 3.0);
        let nav = NavState {
            position_known: false,
            ..nav_at(0.0, here, 0.0)
        };
        let mut g = Guidance::start(&GoalKind::Surface, &nav, &site, &GuidanceConfig::default());
        let (refs, state, _) = fly(&mut g, here, 120.0);
        assert_eq!(state, GoalState::Succeeded);
        assert!(
            refs.iter()
                .all(|r| r.pose.position.x == 0.0 && r.pose.position.y == 0.0),
            "straight up"
        );
    }

    #[test]
    fn helix_looks_at_the_net_and_triggers_captures_every_metre() {
        let site = paper_site();
        let cfg = GuidanceConfig::default();
        let goal = GoalKind::Follow {
            trajectory: Trajectory::Helix {
                center: Position::default(),
                radius_m: 5.5,
                start_azimuth: 0.0,
                turns: 1.0,
                z_start: 1.0,
                z_end: 4.0,
                speed_m_s: 0.3,
            },
            capture_every_m: Some(1.0),
        };
        let start = Position::new(5.5, 0.0, 1.0);
        let mut g = Guidance::start(
            &goal,
            &nav_at(0.0, start, std::f64::consts::PI),
            &site,
            &cfg,
        );
        let (refs, state, captures) = fly(&mut g, start, 2000.0);
        assert_eq!(state, GoalState::Succeeded);
        // A level turn at 1 m, the helix down to 4 m, a level turn at 4 m.
        let length = 2.0 * 5.5 * TAU + (5.5 * TAU).hypot(3.0);
        assert_eq!(captures, 1 + length.floor() as u32);
        let on_path: Vec<f64> = (refs.iter().filter(|r| r.on_path))
            .map(|r| r.pose.position.z)
            .collect();
        let at = |z: f64| on_path.iter().filter(|d| (*d - z).abs() < 1e-9).count();
        assert!(
            at(1.0) > on_path.len() / 5 && at(4.0) > on_path.len() / 5,
            "level turns at both ends"
        );
        for r in refs.iter().filter(|r| r.on_path) {
            let p = r.pose.position;
            assert!((p.x.hypot(p.y) - 5.5).abs() < 1e-6);
            let looking = facing_axis(0.0, 0.0, &p);
            assert!(wrap_angle(r.pose.yaw - looking).abs() < 1e-9);
        }
    }

    #[test]
    fn arc_sweep_alternates_rows_and_covers_the_depth_range() {
        let (path, _, _) = survey_path(&Trajectory::ArcSweep {
            center: Position::default(),
            radius_m: 4.0,
            azimuth_from: -0.5,
            azimuth_to: 0.5,
            z_start: 1.0,
            z_end: 3.0,
            row_spacing_m: 1.0,
            speed_m_s: 0.2,
        });
        // Three rows and two descents between them.
        assert_eq!(path.segments().len(), 5);
        assert!((path.end().unwrap().z - 3.0).abs() < 1e-12);
        assert!((path.length() - (3.0 * 4.0 + 2.0)).abs() < 1e-9);
    }

    #[test]
    fn lawnmower_rows_cover_the_panel_face_on() {
        let (path, heading, _) = survey_path(&Trajectory::Lawnmower {
            top_center: Position::new(0.0, 0.0, 0.2),
            facing: std::f64::consts::PI,
            lateral_from_m: -1.5,
            lateral_to_m: 1.5,
            z_start: 0.6,
            z_end: 1.8,
            standoff_m: 1.0,
            row_spacing_m: 0.5,
            speed_m_s: 0.2,
        });
        // Four rows of 3 m with three 0.4 m steps down between them, 1 m south of the net.
        assert_eq!(path.segments().len(), 7);
        assert!((path.length() - (4.0 * 3.0 + 1.2)).abs() < 1e-9);
        for k in 0..=50 {
            let p = path.at(path.length() * k as f64 / 50.0).unwrap().position;
            assert!((p.x + 1.0).abs() < 1e-9, "{p:?}");
        }
        let Heading::Fixed { yaw } = heading else {
            panic!("a panel is looked at with one heading")
        };
        assert!(yaw.abs() < 1e-9, "looks north at a net facing south");
    }

    #[test]
    fn the_reference_waits_for_a_lagging_vehicle() {
        let site = paper_site();
        let cfg = GuidanceConfig::default();
        let goal = GoalKind::MoveTo {
            pose: Pose {
                position: Position::new(-10.0, 5.0, 0.0),
                yaw: 0.0,
            },
            speed_m_s: None,
            tolerance_m: 0.1,
        };
        let stuck = Position::new(-10.0, -7.0, 0.0);
        let mut g = Guidance::start(&goal, &nav_at(0.0, stuck, 0.0), &site, &cfg);
        let mut last = Position::default();
        for k in 0..2000 {
            // The vehicle never moves.
            if let Some(r) = g.step(&nav_at(k as f64 * 0.05, stuck, 0.0)).reference {
                last = r.pose.position;
            }
        }
        assert!(
            last.distance(&stuck) <= cfg.lag_stop_m + 0.05,
            "ran away to {last:?}"
        );
    }
}
