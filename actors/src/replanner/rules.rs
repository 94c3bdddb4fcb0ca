//! What to do when the world surprises the mission: plain rules from an event and the mission
//! so far to a new tail of the plan. The replanner actor feeds them and publishes the result;
//! the result is validated like any plan, with the done actions in front.

use aquachat_runtime::msg::{EventKind, MissionEvent, MissionStatus, NavState, Position, Severity};
use aquachat_runtime::plan::{Action, Detail, Plan, SymbolicState, Target, validate};
use aquachat_runtime::site::{Pen, Site};
use serde::Deserialize;

/// `[replanner]` settings of the rules.
#[derive(Debug, Clone, PartialEq, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct RulesConfig {
    /// How far from the net a defect is photographed close up, m (at least the minimum
    /// standoff plus the controller's margin is flown).
    pub closeup_standoff_m: f64,
    /// Defects closer together than this are one defect, m.
    pub same_defect_m: f64,
    /// With low visibility, inspect from this fraction of the visibility.
    pub visibility_fraction: f64,
    /// An obstacle this close to the vehicle makes it skip the action it is flying, m.
    pub obstacle_radius_m: f64,
    /// Gone to `[vehicle.camera] vfov_deg` (a close-up of a defect beyond the operator's
    /// depth limit backs off until the defect is in frame): a value here is an error that says
    /// so.
    pub camera_vfov_deg: Option<f64>,
}

impl Default for RulesConfig {
    fn default() -> Self {
        Self {
            closeup_standoff_m: 1.0,
            same_defect_m: 1.0,
            visibility_fraction: 0.6,
            obstacle_radius_m: 6.0,
            camera_vfov_deg: None,
        }
    }
}

/// The mission as the replanner sees it.
pub struct MissionView<'a> {
    /// The plan running.
    pub plan: &'a Plan,
    /// Its progress.
    pub status: &'a MissionStatus,
    /// Where the vehicle is.
    pub vehicle: Option<&'a NavState>,
}

impl MissionView<'_> {
    /// The first action not done: the running one, or the next to run.
    pub fn open(&self) -> usize {
        self.status.current.unwrap_or_else(|| {
            self.status
                .actions
                .iter()
                .position(|a| {
                    !matches!(
                        a.state,
                        aquachat_runtime::msg::ActionState::Done
                            | aquachat_runtime::msg::ActionState::Skipped
                    )
                })
                .unwrap_or(self.plan.actions.len())
        })
    }
}

/// A new tail for the plan: `actions` replace everything from `from_action` on.
#[derive(Debug, Clone, PartialEq)]
pub struct Replan {
    /// The new actions from `from_action`.
    pub actions: Vec<Action>,
    /// Where they start.
    pub from_action: usize,
    /// Why, in words (it goes into the plan's provenance).
    pub why: String,
}

/// What the rules remember between events.
#[derive(Debug, Clone, Default)]
pub struct Memory {
    defects: Vec<Position>,
    surfacing: bool,
}

/// The rules' answer to `event`, or `None` when the plan stands.
pub fn decide(
    event: &MissionEvent,
    view: &MissionView<'_>,
    site: &Site,
    cfg: &RulesConfig,
    memory: &mut Memory,
) -> Option<Replan> {
    if memory.surfacing || view.status.state.is_terminal() {
        return None;
    }
    let open = view.open();
    let actions = &view.plan.actions;
    let tail = |from: usize| actions.get(from..).unwrap_or_default().to_vec();
    let replan = match &event.kind {
        EventKind::DefectFound { detection } => {
            let p = detection.position;
            if memory
                .defects
                .iter()
                .any(|d| d.distance(&p) < cfg.same_defect_m)
            {
                return None;
            }
            memory.defects.push(p);
            let pen = site.pen(&detection.pen)?;
            let mut standoff = cfg.closeup_standoff_m.max(site.limits.min_standoff_m);
            // A defect beyond the operator's depth limits is photographed from the nearest
            // depth within them, from far enough off that it is in frame (the camera looks
            // level); if that is beyond the longest standoff, no close-up.
            let limits = &view.plan.limits;
            let within = limits.clamp(p.z);
            let from = if within == p.z {
                String::new()
            } else {
                let half_fov = (site.vehicle.camera.vfov_deg.clamp(1.0, 179.0) / 2.0).to_radians();
                // A tenth more, so the defect is not at the frame's very edge.
                let needed = 1.1 * (p.z - within).abs() / half_fov.tan();
                if needed > site.limits.max_standoff_m {
                    tracing::info!(
                        depth_m = p.z,
                        limits = %limits.describe(),
                        "defect too far beyond the operator's depth limit for a close-up"
                    );
                    return None;
                }
                standoff = standoff.max(needed);
                format!(" from {within:.1} m and {standoff:.1} m off, within the operator's limit")
            };
            let mut spot = closeup_point(pen, &p, standoff);
            spot.z = within;
            let closeup = [
                Action::MoveTo {
                    target: Target::Point {
                        x: spot.x,
                        y: spot.y,
                        z: spot.z,
                    },
                },
                Action::Capture,
            ];
            // After the running action (which goes on), before the rest.
            let keep = usize::from(view.status.current.is_some());
            let mut new: Vec<Action> = tail(open).into_iter().take(keep).collect();
            new.extend(closeup);
            new.extend(tail(open + keep));
            Replan {
                actions: new,
                from_action: open,
                why: format!(
                    "{} found at depth {:.1} m on {}: close-up picture added{from}",
                    detection.defect, p.z, detection.pen
                ),
            }
        }
        EventKind::LowVisibility { visibility_m } => {
            let closer = (visibility_m * cfg.visibility_fraction).max(site.limits.min_standoff_m);
            let mut changed = false;
            let new: Vec<Action> = tail(open)
                .into_iter()
                .map(|a| match a {
                    Action::Inspect {
                        region,
                        pattern,
                        standoff_m,
                        detail,
                        capture_every_m,
                    } if standoff_m > closer + 1e-9 || detail != Detail::High => {
                        changed = true;
                        Action::Inspect {
                            region,
                            pattern,
                            standoff_m: standoff_m.min(closer),
                            detail: Detail::High,
                            capture_every_m,
                        }
                    }
                    other => other,
                })
                .collect();
            if !changed {
                return None;
            }
            Replan {
                actions: new,
                from_action: open,
                why: format!(
                    "visibility down to {visibility_m:.1} m: inspecting from {closer:.1} m, slower"
                ),
            }
        }
        EventKind::Obstacle { position, radius_m } => {
            let near = view
                .vehicle
                .is_some_and(|v| v.position.distance(position) - radius_m < cfg.obstacle_radius_m);
            let moving = matches!(
                actions.get(open),
                Some(Action::MoveTo { .. } | Action::Inspect { .. })
            );
            if !(near && moving && view.status.current == Some(open)) {
                return None;
            }
            skip(
                view,
                site,
                open,
                format!(
                    "obstacle {radius_m:.1} m across at ({:.1}, {:.1}, {:.1})",
                    position.x, position.y, position.z
                ),
            )
        }
        EventKind::ActionFailed {
            plan_id,
            action,
            reason,
        } => {
            if *plan_id != view.plan.id || *action != open {
                return None;
            }
            skip(
                view,
                site,
                open,
                format!("action {} failed ({reason})", action + 1),
            )
        }
        EventKind::LowBattery { percent } => {
            let now = event.severity >= Severity::Critical;
            memory.surfacing = true;
            surface(view, site, open, now, format!("battery at {percent:.0} %"))
        }
        EventKind::Leak => {
            memory.surfacing = true;
            surface(view, site, open, true, "water in a housing".into())
        }
        EventKind::Fault { message } if event.severity >= Severity::Warning => {
            memory.surfacing = true;
            surface(
                view,
                site,
                open,
                event.severity >= Severity::Critical,
                message.clone(),
            )
        }
        _ => return None,
    };
    Some(replan)
}

/// A point `standoff_m` out from the net at `p`, facing it.
fn closeup_point(pen: &Pen, p: &Position, standoff_m: f64) -> Position {
    match pen {
        Pen::Cylinder { center, .. } => {
            let (dx, dy) = (p.x - center.x, p.y - center.y);
            let r = dx.hypot(dy).max(1e-6);
            Position::new(p.x + dx / r * standoff_m, p.y + dy / r * standoff_m, p.z)
        }
        Pen::Panel { facing_deg, .. } => {
            let f = facing_deg.to_radians();
            Position::new(p.x + f.cos() * standoff_m, p.y + f.sin() * standoff_m, p.z)
        }
    }
}

/// The plan without the action at `open`, and without what can no longer run without it.
fn skip(view: &MissionView<'_>, site: &Site, open: usize, why: String) -> Replan {
    let actions = &view.plan.actions;
    let mut new: Vec<Action> = actions.get(open + 1..).unwrap_or_default().to_vec();
    prune(&actions[..open], &mut new, site);
    Replan {
        actions: new,
        from_action: open,
        why: format!("{why}: `{}` skipped", actions[open].name()),
    }
}

/// Surfacing and a report, after the running action or at once.
fn surface(view: &MissionView<'_>, site: &Site, open: usize, now: bool, why: String) -> Replan {
    let actions = &view.plan.actions;
    let keep = usize::from(!now && view.status.current.is_some());
    let mut new: Vec<Action> = actions.get(open..open + keep).unwrap_or_default().to_vec();
    new.push(Action::Surface);
    new.push(Action::Report);
    prune(&actions[..open], &mut new, site);
    Replan {
        actions: new,
        from_action: open,
        why: format!(
            "{why}: surfacing {}",
            if keep == 1 {
                "after the running action"
            } else {
                "now"
            }
        ),
    }
}

/// Drops the actions of `tail` whose preconditions no longer hold after `done` (from where a
/// mission of this site's vehicle starts).
fn prune(done: &[Action], tail: &mut Vec<Action>, site: &Site) {
    let mut state = SymbolicState::for_vehicle(&site.vehicle);
    for a in done {
        state.apply(a);
    }
    tail.retain(|a| {
        let ok = state.unmet(a).is_empty();
        if ok {
            state.apply(a);
        }
        ok
    });
}

/// The whole new plan for a replan of `view`, validated; the problems when it does not.
pub fn assemble(
    view: &MissionView<'_>,
    replan: &Replan,
    id: u64,
    site: &Site,
) -> Result<Plan, String> {
    let mut actions: Vec<Action> = view.plan.actions[..replan.from_action].to_vec();
    actions.extend(replan.actions.iter().cloned());
    let plan = Plan {
        actions,
        id,
        command: view.plan.command.clone(),
        provenance: None,
        continues: Some(aquachat_runtime::plan::Continuation {
            plan_id: view.plan.id,
            from_action: replan.from_action,
        }),
        limits: view.plan.limits,
    };
    let issues = validate(&plan, site);
    if issues.is_empty() {
        Ok(plan)
    } else {
        Err(issues
            .iter()
            .map(ToString::to_string)
            .collect::<Vec<_>>()
            .join("; "))
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::controller::route::tests_support::paper_site;
    use aquachat_runtime::msg::{ActionState, ActionStatus, Detection, MissionState};
    use aquachat_runtime::plan::{DefectKind, Pattern, Region};

    fn inspect() -> Action {
        Action::Inspect {
            region: Region::all(),
            pattern: Pattern::Helix,
            standoff_m: 2.0,
            detail: Detail::Normal,
            capture_every_m: None,
        }
    }

    fn mission(actions: Vec<Action>, running: usize) -> (Plan, MissionStatus) {
        let status = MissionStatus {
            stamp_s: 10.0,
            plan_id: 1,
            state: MissionState::Running,
            current: Some(running),
            actions: actions
                .iter()
                .enumerate()
                .map(|(index, a)| ActionStatus {
                    index,
                    action: a.name().into(),
                    state: match index.cmp(&running) {
                        std::cmp::Ordering::Less => ActionState::Done,
                        std::cmp::Ordering::Equal => ActionState::Running,
                        std::cmp::Ordering::Greater => ActionState::Pending,
                    },
                    started_s: None,
                    finished_s: None,
                    note: None,
                })
                .collect(),
            reason: None,
        };
        (
            Plan {
                id: 1,
                actions,
                ..Plan::default()
            },
            status,
        )
    }

    fn event(kind: EventKind, severity: Severity) -> MissionEvent {
        MissionEvent {
            stamp_s: 10.0,
            source: "test".into(),
            severity,
            kind,
        }
    }

    fn hole_at(x: f64) -> EventKind {
        EventKind::DefectFound {
            detection: Detection {
                stamp_s: 10.0,
                defect: DefectKind::Hole,
                position: Position::new(x, 0.0, 2.0),
                pen: "cage-1".into(),
                confidence: 0.9,
                size_m: Some(0.3),
                picture: None,
            },
        }
    }

    #[test]
    fn a_defect_gets_a_closeup_after_the_running_inspection_once() {
        let site = paper_site();
        let (plan, status) = mission(
            vec![
                inspect(),
                Action::Detect {
                    defects: vec![DefectKind::Any],
                },
                Action::Report,
            ],
            0,
        );
        let view = MissionView {
            plan: &plan,
            status: &status,
            vehicle: None,
        };
        let mut memory = Memory::default();
        let r = decide(
            &event(hole_at(2.5), Severity::Warning),
            &view,
            &site,
            &RulesConfig::default(),
            &mut memory,
        )
        .unwrap();
        assert_eq!(r.from_action, 0);
        assert_eq!(r.actions[0], inspect(), "the inspection goes on");
        let Action::MoveTo {
            target: Target::Point { x, .. },
        } = r.actions[1]
        else {
            panic!("{r:?}")
        };
        assert!((x - 3.5).abs() < 1e-9, "1 m out from the hole");
        assert_eq!(r.actions[2], Action::Capture);
        assert_eq!(r.actions.len(), 5);
        assert!(assemble(&view, &r, 2, &site).is_ok());
        // The same hole seen again changes nothing.
        assert!(
            decide(
                &event(hole_at(2.6), Severity::Warning),
                &view,
                &site,
                &RulesConfig::default(),
                &mut memory
            )
            .is_none()
        );
    }

    #[test]
    fn low_visibility_brings_the_inspections_closer_and_slower() {
        let site = paper_site();
        let (plan, status) = mission(vec![inspect(), inspect()], 0);
        let view = MissionView {
            plan: &plan,
            status: &status,
            vehicle: None,
        };
        let r = decide(
            &event(
                EventKind::LowVisibility { visibility_m: 2.0 },
                Severity::Warning,
            ),
            &view,
            &site,
            &RulesConfig::default(),
            &mut Memory::default(),
        )
        .unwrap();
        for a in &r.actions {
            let Action::Inspect {
                standoff_m, detail, ..
            } = a
            else {
                panic!()
            };
            assert!((standoff_m - 1.2).abs() < 1e-9 && *detail == Detail::High);
        }
    }

    #[test]
    fn a_failed_inspection_is_skipped_with_what_needed_it() {
        let site = paper_site();
        let (plan, status) = mission(
            vec![
                inspect(),
                Action::Detect {
                    defects: vec![DefectKind::Hole],
                },
                Action::Surface,
            ],
            0,
        );
        let view = MissionView {
            plan: &plan,
            status: &status,
            vehicle: None,
        };
        let failed = EventKind::ActionFailed {
            plan_id: 1,
            action: 0,
            reason: "stalled".into(),
        };
        let r = decide(
            &event(failed, Severity::Warning),
            &view,
            &site,
            &RulesConfig::default(),
            &mut Memory::default(),
        )
        .unwrap();
        assert_eq!(
            r.actions,
            vec![Action::Surface],
            "detect needs the inspection: dropped"
        );
        assert!(r.why.contains("skipped"));
    }

    #[test]
    fn a_leak_surfaces_now_and_a_low_battery_warning_after_the_running_action() {
        let site = paper_site();
        let (plan, status) = mission(
            vec![
                Action::MoveTo {
                    target: Target::Base,
                },
                inspect(),
                Action::Report,
            ],
            1,
        );
        let view = MissionView {
            plan: &plan,
            status: &status,
            vehicle: None,
        };
        let r = decide(
            &event(EventKind::Leak, Severity::Critical),
            &view,
            &site,
            &RulesConfig::default(),
            &mut Memory::default(),
        )
        .unwrap();
        assert_eq!(
            r.actions,
            vec![Action::Surface],
            "no report: nothing was imaged yet"
        );
        let mut memory = Memory::default();
        let r = decide(
            &event(EventKind::LowBattery { percent: 25.0 }, Severity::Warning),
            &view,
            &site,
            &RulesConfig::default(),
            &mut memory,
        )
        .unwrap();
        assert_eq!(r.actions, vec![inspect(), Action::Surface, Action::Report]);
        assert!(
            decide(
                &event(EventKind::Leak, Severity::Critical),
                &view,
                &site,
                &RulesConfig::default(),
                &mut memory
            )
            .is_none(),
            "already surfacing"
        );
    }

    #[test]
    fn a_replan_keeps_to_the_depth_limits_of_the_plan_it_continues() {
        let site = paper_site();
        let top = Action::Inspect {
            region: Region {
                band: aquachat_runtime::plan::Band::Top,
                ..Region::all()
            },
            pattern: Pattern::Zigzag,
            standoff_m: 2.0,
            detail: Detail::Normal,
            capture_every_m: None,
        };
        let (mut plan, status) = mission(vec![top, Action::Report], 0);
        plan.limits.max_depth_m = Some(3.0);
        let view = MissionView {
            plan: &plan,
            status: &status,
            vehicle: None,
        };
        let deep_hole_at = |y: f64| EventKind::DefectFound {
            detection: Detection {
                position: Position::new(2.5, y, 4.0),
                ..match hole_at(2.5) {
                    EventKind::DefectFound { detection } => detection,
                    _ => unreachable!(),
                }
            },
        };
        let r = decide(
            &event(deep_hole_at(0.0), Severity::Warning),
            &view,
            &site,
            &RulesConfig::default(),
            &mut Memory::default(),
        )
        .unwrap();
        let Action::MoveTo {
            target: Target::Point { x, z, .. },
        } = r.actions[1]
        else {
            panic!("{r:?}")
        };
        assert_eq!(z, 3.0, "photographed from the limit, not from 4 m");
        // 1 m above it, with a 60 deg camera: 1.1 x 1 m / tan 30 deg = 1.9 m off the net.
        assert!(
            (x - (2.5 + 1.1 / 30f64.to_radians().tan())).abs() < 1e-9,
            "{x}"
        );
        assert!(r.why.contains("within the operator's limit"), "{}", r.why);
        let new = assemble(&view, &r, 2, &site).unwrap();
        assert_eq!(new.limits, plan.limits, "the replan carries the limits on");

        // A replan that leaves them (an LLM's, say) does not validate.
        let mut deeper = r.clone();
        deeper.actions[1] = Action::MoveTo {
            target: Target::Point {
                x: 3.5,
                y: 0.0,
                z: 4.0,
            },
        };
        let why = assemble(&view, &deeper, 2, &site).unwrap_err();
        assert!(why.contains("the operator said to stay above 3 m"), "{why}");

        // Where backing off far enough would pass the longest standoff, no close-up.
        let mut tight = paper_site();
        tight.limits.max_standoff_m = 1.5;
        let again = decide(
            &event(deep_hole_at(3.0), Severity::Warning),
            &view,
            &tight,
            &RulesConfig::default(),
            &mut Memory::default(),
        );
        assert!(again.is_none(), "{again:?}");
    }
}
