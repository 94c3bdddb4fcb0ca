//! Plan validation: everything is checked before anything moves. Problems are data, so they
//! can be shown to an operator or fed back to an LLM for repair.

use std::fmt;

use schemars::JsonSchema;
use serde::{Deserialize, Serialize};

use super::{Action, Plan, Region, SymbolicState, Target};
use crate::msg::Position;
use crate::site::Site;

/// One problem with a plan.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, JsonSchema)]
pub struct PlanIssue {
    /// Index of the offending action, or `None` for the plan as a whole.
    pub action: Option<usize>,
    /// The field (`standoff_m`, `target.id`, ...), empty for the action itself.
    pub field: String,
    /// What is wrong, in words.
    pub problem: String,
}

impl fmt::Display for PlanIssue {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match (self.action, self.field.is_empty()) {
            (Some(i), false) => write!(f, "action {i}, {}: {}", self.field, self.problem),
            (Some(i), true) => write!(f, "action {i}: {}", self.problem),
            (None, _) => f.write_str(&self.problem),
        }
    }
}

fn issue(action: usize, field: &str, problem: impl Into<String>) -> PlanIssue {
    PlanIssue {
        action: Some(action),
        field: field.to_string(),
        problem: problem.into(),
    }
}

/// Checks a plan against the site and the domain: numbers in range, depth, standoff, site
/// boundary, pens that exist, the limits the operator set for it, and every action's
/// preconditions in order.
pub fn validate(plan: &Plan, site: &Site) -> Vec<PlanIssue> {
    check(plan, site, true)
}

/// What [`validate`] checks but the preconditions: whether the plan is safe to fly from
/// wherever the mission stands (a resumed rest of a plan starts mid-way; the task manager
/// checks each action's preconditions against the state as it goes).
pub fn validate_safety(plan: &Plan, site: &Site) -> Vec<PlanIssue> {
    check(plan, site, false)
}

fn check(plan: &Plan, site: &Site, preconditions: bool) -> Vec<PlanIssue> {
    let mut issues = Vec::new();
    if plan.actions.is_empty() {
        issues.push(PlanIssue {
            action: None,
            field: "actions".into(),
            problem: "the plan has no actions".into(),
        });
    }
    let limits = &site.limits;
    let no_position = site.vehicle.no_position();
    let mut state = SymbolicState::for_vehicle(&site.vehicle);
    for (i, action) in plan.actions.iter().enumerate() {
        let somewhere = match action {
            Action::MoveTo { target } => !matches!(target, Target::Depth { .. }),
            Action::Inspect { .. } => true,
            _ => false,
        };
        if let (Some(why), true) = (&no_position, somewhere) {
            // Every place and every path is north and east of something.
            issues.push(issue(
                i,
                "",
                format!("`{}` needs a position estimate, and {why}", action.name()),
            ));
            state.apply(action);
            continue;
        }
        match action {
            Action::MoveTo { target } => check_target(i, target, site, &mut issues),
            Action::Inspect {
                region,
                standoff_m,
                capture_every_m,
                ..
            } => {
                check_region(i, "region", region, site, &mut issues);
                if !standoff_m.is_finite() || *standoff_m < limits.min_standoff_m {
                    issues.push(issue(
                        i,
                        "standoff_m",
                        format!(
                            "{standoff_m} m is closer than the minimum standoff of {} m",
                            limits.min_standoff_m
                        ),
                    ));
                } else if *standoff_m > limits.max_standoff_m {
                    issues.push(issue(
                        i,
                        "standoff_m",
                        format!(
                            "{standoff_m} m is farther than the maximum standoff of {} m",
                            limits.max_standoff_m
                        ),
                    ));
                }
                if let Some(every) = capture_every_m
                    && (!every.is_finite() || *every <= 0.0 || *every > 100.0)
                {
                    issues.push(issue(
                        i,
                        "capture_every_m",
                        format!(
                            "{every} m is not a usable capture interval (0 < interval <= 100 m)"
                        ),
                    ));
                }
                // The deepest of the pens it may mean: a region with no cage is flown at the
                // nearest pen, known only in flight.
                let bottom = site
                    .pens_for(region)
                    .map(|pen| pen.band_range(region.band).1)
                    .reduce(f64::max);
                if let Some(bottom) = bottom
                    && bottom > limits.max_depth_m
                {
                    issues.push(issue(
                        i,
                        "region.band",
                        format!(
                            "the net reaches {bottom:.1} m, beyond the maximum depth of {} m",
                            limits.max_depth_m
                        ),
                    ));
                }
            }
            Action::Detect { defects } => {
                if defects.is_empty() {
                    issues.push(issue(i, "defects", "no defect kind to look for"));
                }
            }
            Action::Hold { duration_s } => {
                if !duration_s.is_finite() || *duration_s <= 0.0 {
                    issues.push(issue(i, "duration_s", "a hold needs a positive duration"));
                } else if *duration_s > limits.max_hold_s {
                    issues.push(issue(
                        i,
                        "duration_s",
                        format!(
                            "{duration_s} s is longer than the longest hold of {} s",
                            limits.max_hold_s
                        ),
                    ));
                }
            }
            Action::Capture | Action::Report | Action::Surface => {}
        }
        for unmet in state.unmet(action).into_iter().filter(|_| preconditions) {
            issues.push(issue(
                i,
                "",
                format!("`{}` needs `{unmet}` first", action.name()),
            ));
        }
        state.apply(action);
    }
    issues.extend(super::limits::check(&plan.actions, &plan.limits, site));
    issues
}

fn check_target(i: usize, target: &Target, site: &Site, issues: &mut Vec<PlanIssue>) {
    match target {
        Target::Base => {}
        Target::Cage { id } => {
            if site.pen(id).is_none() {
                issues.push(issue(i, "target.id", unknown_pen(id, site)));
            }
        }
        Target::Region { region } => check_region(i, "target.region", region, site, issues),
        Target::Depth { z } => {
            if !z.is_finite() {
                issues.push(issue(i, "target.z", "the depth must be a number"));
            } else if *z < 0.0 {
                issues.push(issue(
                    i,
                    "target.z",
                    format!("z = {z:.1} m is above the surface"),
                ));
            } else if *z > site.limits.max_depth_m {
                issues.push(issue(
                    i,
                    "target.z",
                    format!(
                        "depth {z:.1} m is beyond the maximum depth of {:.1} m",
                        site.limits.max_depth_m
                    ),
                ));
            }
        }
        Target::Point { x, y, z } => {
            let p = Position::new(*x, *y, *z);
            if ![x, y, z].iter().all(|v| v.is_finite()) {
                issues.push(issue(i, "target", "coordinates must be numbers"));
            } else if let Some(problem) = site.check_position(&p) {
                issues.push(issue(i, "target", problem));
            }
        }
    }
}

fn check_region(i: usize, field: &str, region: &Region, site: &Site, issues: &mut Vec<PlanIssue>) {
    match &region.cage {
        Some(id) if site.pen(id).is_none() => {
            issues.push(issue(i, &format!("{field}.cage"), unknown_pen(id, site)));
        }
        None if site.world.pens.is_empty() => {
            issues.push(issue(i, field, "there is no net pen in this world"));
        }
        _ => {}
    }
}

fn unknown_pen(id: &str, site: &Site) -> String {
    let known = site.pen_ids();
    if known.is_empty() {
        format!("there is no pen `{id}`: this world has no pens")
    } else {
        format!(
            "there is no pen `{id}`; this world has {}",
            known.join(", ")
        )
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::plan::{Band, Detail, OperatorLimits, Pattern};
    use crate::site::{BasePose, Limits, Pen, Point2, Water, World};

    fn site() -> Site {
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
                water: Water::default(),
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

    fn inspect(standoff_m: f64) -> Action {
        Action::Inspect {
            region: Region::all(),
            pattern: Pattern::Helix,
            standoff_m,
            detail: Detail::Normal,
            capture_every_m: None,
        }
    }

    fn plan(actions: Vec<Action>) -> Plan {
        Plan {
            actions,
            ..Plan::default()
        }
    }

    #[test]
    fn a_good_plan_has_no_issues() {
        let p = plan(vec![
            Action::MoveTo {
                target: Target::Cage {
                    id: "cage-1".into(),
                },
            },
            inspect(3.0),
            Action::Capture,
            Action::Report,
        ]);
        assert_eq!(validate(&p, &site()), vec![]);
    }

    #[test]
    fn each_problem_is_named_with_its_action_and_field() {
        let p = plan(vec![
            Action::MoveTo {
                target: Target::Point {
                    x: 0.0,
                    y: 0.0,
                    z: 500.0,
                },
            },
            inspect(0.05),
            Action::MoveTo {
                target: Target::Cage {
                    id: "cage-9".into(),
                },
            },
        ]);
        let issues = validate(&p, &site());
        let fields: Vec<_> = issues
            .iter()
            .map(|i| (i.action, i.field.as_str()))
            .collect();
        assert_eq!(
            fields,
            vec![
                (Some(0), "target"),
                (Some(1), "standoff_m"),
                (Some(2), "target.id")
            ]
        );
        assert!(issues[0].problem.contains("maximum depth"));
        assert!(issues[2].problem.contains("cage-1"));
    }

    #[test]
    fn a_vehicle_without_a_position_estimate_is_sent_nowhere_but_still_holds_and_surfaces() {
        let mut blind = site();
        blind.vehicle = crate::site::VehicleProfile {
            backend: "blueye".into(),
            navigation: crate::site::Navigation::DepthAndHeading {
                missing: "no DVL is fitted".into(),
            },
            depth_rating_m: Some(300.0),
            camera: Default::default(),
        };
        let p = plan(vec![
            Action::MoveTo {
                target: Target::Cage {
                    id: "cage-1".into(),
                },
            },
            inspect(2.0),
        ]);
        let issues = validate(&p, &blind);
        assert_eq!(issues.len(), 2, "{issues:?}");
        for (i, (issue, name)) in issues.iter().zip(["move_to", "inspect"]).enumerate() {
            assert_eq!(issue.action, Some(i));
            assert!(
                issue
                    .problem
                    .contains(&format!("`{name}` needs a position estimate"))
                    && issue.problem.contains("blueye")
                    && issue.problem.contains("no DVL is fitted"),
                "{issue}"
            );
        }
        // Where its pilot put it, it may hold, change depth, take pictures and come up.
        let here = plan(vec![
            Action::Hold { duration_s: 10.0 },
            Action::MoveTo {
                target: Target::Depth { z: 3.0 },
            },
            Action::Capture,
            Action::Surface,
        ]);
        assert_eq!(validate(&here, &blind), vec![]);
        let deep = plan(vec![Action::MoveTo {
            target: Target::Depth { z: 25.0 },
        }]);
        assert!(validate(&deep, &blind)[0].problem.contains("maximum depth"));
        assert_eq!(
            validate(&p, &site()),
            vec![],
            "with a position, the same plan flies"
        );
    }

    #[test]
    fn preconditions_are_checked_in_order() {
        let issues = validate(&plan(vec![Action::Capture]), &site());
        assert_eq!(issues.len(), 1);
        assert!(issues[0].problem.contains("navigated"), "{issues:?}");
    }

    #[test]
    fn a_point_inside_the_net_is_refused() {
        let p = plan(vec![Action::MoveTo {
            target: Target::Point {
                x: 0.0,
                y: 0.0,
                z: 2.0,
            },
        }]);
        let issues = validate(&p, &site());
        assert!(issues[0].problem.contains("minimum standoff"), "{issues:?}");
    }

    fn within(min_depth_m: Option<f64>, max_depth_m: Option<f64>, actions: Vec<Action>) -> Plan {
        Plan {
            limits: OperatorLimits {
                min_depth_m,
                max_depth_m,
            },
            ..plan(actions)
        }
    }

    fn inspect_band(band: Band) -> Action {
        Action::Inspect {
            region: Region {
                band,
                ..Region::all()
            },
            pattern: Pattern::Auto,
            standoff_m: 2.0,
            detail: Detail::Normal,
            capture_every_m: None,
        }
    }

    #[test]
    fn the_operators_depth_limits_hold_every_move_and_inspection() {
        let cage = Action::MoveTo {
            target: Target::Cage {
                id: "cage-1".into(),
            },
        };
        let home = Action::MoveTo {
            target: Target::Base,
        };
        // The 5 m net's bands: 0-1.67, 1.67-3.33, 3.33-5 m; a pen is approached at 2.5 m.
        let p = within(
            None,
            Some(3.0),
            vec![
                cage.clone(),
                inspect_band(Band::All),
                inspect_band(Band::Top),
                home.clone(),
                Action::Surface,
            ],
        );
        let issues = validate(&p, &site());
        assert_eq!(issues.len(), 1, "{issues:?}");
        assert_eq!(
            (issues[0].action, issues[0].field.as_str()),
            (Some(1), "region.band")
        );
        assert!(
            issues[0].problem.contains("from 0 to 5 m deep")
                && issues[0].problem.contains("stay above 3 m"),
            "{}",
            issues[0]
        );

        let deep = within(
            Some(2.0),
            None,
            vec![
                cage,
                inspect_band(Band::Top),
                inspect_band(Band::Bottom),
                home,
            ],
        );
        let issues = validate(&deep, &site());
        assert_eq!(issues.len(), 1, "{issues:?}");
        assert_eq!(issues[0].action, Some(1));
        assert!(
            issues[0].problem.contains("stay deeper than 2 m"),
            "{}",
            issues[0]
        );

        let point = |z: f64| Action::MoveTo {
            target: Target::Point { x: 5.0, y: 5.0, z },
        };
        let p = within(None, Some(3.0), vec![point(3.02), point(4.0)]);
        let issues = validate(&p, &site());
        assert_eq!(
            issues.len(),
            1,
            "within the slack, then 1 m below: {issues:?}"
        );
        assert_eq!(
            (issues[0].action, issues[0].field.as_str()),
            (Some(1), "target")
        );
        assert!(
            issues[0].problem.contains("goes to 4 m deep"),
            "{}",
            issues[0]
        );
    }

    #[test]
    fn a_region_with_no_cage_is_held_to_the_limits_at_every_pen() {
        // Which pen a region without a cage means is known only in flight (the nearest).
        let mut two = site();
        two.world.pens.push(Pen::Cylinder {
            id: "cage-2".into(),
            center: Point2 { x: 20.0, y: 0.0 },
            diameter_m: 5.0,
            depth_m: 12.0,
            top_z: 0.0,
        });
        let p = within(None, Some(2.0), vec![inspect_band(Band::Top)]);
        let issues = validate(&p, &two);
        assert_eq!(issues.len(), 1, "cage-2's top band goes to 4 m: {issues:?}");
        let mut named = p.clone();
        if let Action::Inspect { region, .. } = &mut named.actions[0] {
            region.cage = Some("cage-1".into());
        }
        assert_eq!(
            validate(&named, &two),
            vec![],
            "cage-1's top band ends at 1.7 m"
        );
    }

    #[test]
    fn two_sets_of_limits_combine_to_the_tighter() {
        let a = OperatorLimits {
            min_depth_m: Some(1.0),
            max_depth_m: Some(4.0),
        };
        let b = OperatorLimits {
            min_depth_m: Some(2.0),
            max_depth_m: None,
        };
        let both = a.tighter(b);
        assert_eq!((both.min_depth_m, both.max_depth_m), (Some(2.0), Some(4.0)));
        assert_eq!(OperatorLimits::default().tighter(b), b);
    }

    #[test]
    fn limits_that_cannot_hold_are_a_problem_of_the_plan() {
        for (min, max, words) in [
            (Some(3.0), Some(2.0), "at once"),
            (None, Some(-1.0), "zero or more"),
            (Some(f64::NAN), None, "zero or more"),
            (None, Some(0.0), "no water"),
        ] {
            let issues = validate(&within(min, max, vec![inspect_band(Band::Top)]), &site());
            assert_eq!(issues.len(), 1, "{min:?}..{max:?}: {issues:?}");
            assert_eq!(
                (issues[0].action, issues[0].field.as_str()),
                (None, "limits")
            );
            assert!(issues[0].problem.contains(words), "{}", issues[0]);
        }
    }

    #[test]
    fn limits_travel_in_the_plan_json_only_when_set() {
        let bare = serde_json::to_value(plan(vec![Action::Surface])).unwrap();
        assert!(bare.get("limits").is_none(), "{bare}");
        let bound = within(None, Some(3.0), vec![Action::Surface]);
        let json = serde_json::to_value(&bound).unwrap();
        assert_eq!(json["limits"], serde_json::json!({"max_depth_m": 3.0}));
        let back: Plan = serde_json::from_value(json).unwrap();
        assert_eq!(back, bound);
        let null = serde_json::json!({"actions": [{"action": "surface"}], "limits": null});
        assert!(
            serde_json::from_value::<Plan>(null)
                .unwrap()
                .limits
                .is_none()
        );
        let typo =
            serde_json::json!({"actions": [{"action": "surface"}], "limits": {"max_depth": 3}});
        assert!(
            serde_json::from_value::<Plan>(typo).is_err(),
            "a misspelt limit must not pass"
        );
    }
}
