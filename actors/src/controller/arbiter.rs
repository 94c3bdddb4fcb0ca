//! Who commands the vehicle: one place, one order. From the highest:
//!
//! 1. the vehicle's own autopilot, while it reports a failsafe of its own (ArduSub surfacing
//!    on a leak or a lost ground station): no goal is flown and the controller sends neutral
//!    input, so nothing fights the autopilot saving the vehicle;
//! 2. the link failsafe ([`GoalSource::LinkFailsafe`]), from its first goal until it gives
//!    the vehicle back;
//! 3. the operator's abort or surface ([`GoalSource::Operator`]), until the next plan;
//! 4. the mission ([`GoalSource::Mission`]).
//!
//! A voice above the mission holds the vehicle from its first goal until it sends
//! [`GoalKind::Release`]. While it holds, a goal from a voice below it is refused, and a
//! goal of a lower voice that was flying is stopped: both are told so
//! ([`GoalState::Overridden`](aquachat_runtime::msg::GoalState::Overridden)), with the reason
//! the higher voice gave. Pure logic: the controller actor feeds it goals and the vehicle's
//! status, and publishes what it returns.

use std::collections::BTreeMap;

use aquachat_runtime::msg::{ControlGoal, GoalKind, GoalSource, Holder};

/// A goal told it will not be flown (any more).
#[derive(Debug, Clone, PartialEq)]
pub struct Overridden {
    /// Its source.
    pub source: GoalSource,
    /// Its id.
    pub goal_id: u64,
    /// Who holds the vehicle, and why, in words.
    pub why: String,
}

/// What to do with a goal.
#[derive(Debug, Clone, PartialEq)]
pub enum Verdict {
    /// Fly it. A goal of a lower voice that it replaces is told so.
    Fly {
        /// The replaced goal of a lower voice, if one was flying.
        stopped: Option<Overridden>,
    },
    /// Do not fly it: a higher voice holds the vehicle.
    Refuse(Overridden),
    /// A release: its voice no longer holds the vehicle; nothing changes in the water.
    Released,
}

/// The arbiter's state.
#[derive(Debug, Clone, Default)]
pub struct Arbiter {
    /// The voices above the mission that hold the vehicle, with their reasons.
    held: BTreeMap<GoalSource, String>,
    /// The goal flying (or about to), and its source.
    active: Option<(GoalSource, u64)>,
    /// The autopilot's own failsafe, while it is on.
    autopilot: Option<String>,
}

impl Arbiter {
    /// Nobody holds the vehicle.
    pub fn new() -> Self {
        Self::default()
    }

    /// True while the vehicle's own autopilot has taken over: send neutral input only.
    pub fn autopilot_holds(&self) -> bool {
        self.autopilot.is_some()
    }

    /// The voice above the mission that holds the vehicle now (`control/status`); `None`
    /// when the mission may command it, the autopilot apart (which `vehicle/status` tells).
    pub fn holder(&self) -> Option<Holder> {
        self.held.iter().next_back().map(|(source, why)| Holder {
            source: *source,
            why: why.clone(),
        })
    }

    /// A goal arrived.
    pub fn on_goal(&mut self, goal: &ControlGoal) -> Verdict {
        let reason = goal.reason.clone().unwrap_or_default();
        if matches!(goal.kind, GoalKind::Release) {
            self.held.remove(&goal.source);
            return Verdict::Released;
        }
        let refuse = |why: String| {
            Verdict::Refuse(Overridden {
                source: goal.source,
                goal_id: goal.id,
                why,
            })
        };
        if let Some(why) = &self.autopilot {
            return refuse(format!("the vehicle's autopilot has taken over: {why}"));
        }
        if let Some(holder) = self.holder()
            && holder.source > goal.source
        {
            return refuse(holder.describe());
        }
        if goal.source > GoalSource::Mission {
            self.held.insert(goal.source, reason.clone());
        }
        let stopped = self
            .active
            .replace((goal.source, goal.id))
            .filter(|(source, _)| *source < goal.source)
            .map(|(source, goal_id)| Overridden {
                source,
                goal_id,
                why: took_over(goal.source, &reason),
            });
        Verdict::Fly { stopped }
    }

    /// The vehicle's status says whether its autopilot is in a failsafe of its own. When
    /// it goes in, the goal flying is stopped (and returned, to be told).
    pub fn on_autopilot(&mut self, failsafe: Option<&str>) -> Option<Overridden> {
        let was = self.autopilot.is_some();
        self.autopilot = failsafe.map(str::to_string);
        match (was, failsafe) {
            (false, Some(why)) => self.active.take().map(|(source, goal_id)| Overridden {
                source,
                goal_id,
                why: format!("the vehicle's autopilot took over: {why}"),
            }),
            _ => None,
        }
    }

    /// The goal flying ended by itself (succeeded or failed): nothing is active.
    pub fn on_goal_ended(&mut self, goal_id: u64) {
        if self.active.is_some_and(|(_, id)| id == goal_id) {
            self.active = None;
        }
    }
}

fn took_over(source: GoalSource, why: &str) -> String {
    if why.is_empty() {
        format!("{} took over the vehicle", source.describe())
    } else {
        format!("{} took over the vehicle: {why}", source.describe())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn goal(source: GoalSource, id: u64, kind: GoalKind, reason: &str) -> ControlGoal {
        ControlGoal {
            stamp_s: 0.0,
            id,
            source,
            kind,
            reason: (!reason.is_empty()).then(|| reason.to_string()),
        }
    }

    fn hold() -> GoalKind {
        GoalKind::Hold { duration_s: None }
    }

    fn mission(id: u64) -> ControlGoal {
        goal(GoalSource::Mission, id, hold(), "")
    }

    #[test]
    fn the_mission_flies_until_a_higher_voice_takes_over_and_then_is_refused() {
        let mut a = Arbiter::new();
        assert_eq!(a.on_goal(&mission(1)), Verdict::Fly { stopped: None });
        assert_eq!(
            a.on_goal(&mission(2)),
            Verdict::Fly { stopped: None },
            "a voice replaces its own goals"
        );
        let lost = goal(GoalSource::LinkFailsafe, 1, hold(), "link to topside lost");
        let Verdict::Fly { stopped: Some(s) } = a.on_goal(&lost) else {
            panic!("the failsafe flies");
        };
        assert_eq!((s.source, s.goal_id), (GoalSource::Mission, 2));
        assert_eq!(
            s.why,
            "the link failsafe took over the vehicle: link to topside lost"
        );
        let Verdict::Refuse(r) = a.on_goal(&mission(3)) else {
            panic!("the mission is refused while the failsafe holds");
        };
        assert_eq!(
            r.why,
            "the link failsafe holds the vehicle: link to topside lost"
        );
        assert_eq!(
            a.on_goal(&goal(GoalSource::Operator, 1, GoalKind::Surface, "abort")),
            Verdict::Refuse(Overridden {
                source: GoalSource::Operator,
                goal_id: 1,
                why: "the link failsafe holds the vehicle: link to topside lost".into()
            }),
            "the operator's order ranks below the link failsafe"
        );
        assert_eq!(
            a.on_goal(&goal(GoalSource::LinkFailsafe, 2, GoalKind::Release, "")),
            Verdict::Released
        );
        assert_eq!(a.holder(), None);
        assert_eq!(
            a.on_goal(&mission(4)),
            Verdict::Fly { stopped: None },
            "a released voice's goal is replaced without a word"
        );
    }

    #[test]
    fn the_order_is_autopilot_link_failsafe_operator_mission() {
        let mut a = Arbiter::new();
        a.on_goal(&mission(1));
        let order = goal(GoalSource::Operator, 1, hold(), "aborted from topside");
        assert!(matches!(
            a.on_goal(&order),
            Verdict::Fly {
                stopped: Some(Overridden {
                    source: GoalSource::Mission,
                    goal_id: 1,
                    ..
                })
            }
        ));
        assert!(matches!(a.on_goal(&mission(2)), Verdict::Refuse(_)));
        let lost = goal(GoalSource::LinkFailsafe, 1, GoalKind::Surface, "link lost");
        assert!(matches!(
            a.on_goal(&lost),
            Verdict::Fly {
                stopped: Some(Overridden {
                    source: GoalSource::Operator,
                    ..
                })
            }
        ));
        // The autopilot above them all: it stops the failsafe's own goal.
        let stopped = a.on_autopilot(Some("ArduSub switched to SURFACE: leak detected"));
        assert_eq!(
            stopped.map(|s| (s.source, s.goal_id)),
            Some((GoalSource::LinkFailsafe, 1))
        );
        assert!(a.autopilot_holds());
        assert!(matches!(
            a.on_goal(&goal(GoalSource::LinkFailsafe, 2, hold(), "link lost")),
            Verdict::Refuse(Overridden { why, .. }) if why.contains("autopilot has taken over: ArduSub switched to SURFACE")
        ));
        assert_eq!(a.on_autopilot(Some("still")), None, "said once");
        assert_eq!(a.on_autopilot(None), None);
        // Back from the autopilot: the link failsafe still holds, the operator below it.
        assert_eq!(a.holder().map(|h| h.source), Some(GoalSource::LinkFailsafe));
        a.on_goal(&goal(GoalSource::LinkFailsafe, 3, GoalKind::Release, ""));
        assert_eq!(a.holder().map(|h| h.source), Some(GoalSource::Operator));
        assert!(matches!(a.on_goal(&mission(3)), Verdict::Refuse(_)));
        a.on_goal(&goal(GoalSource::Operator, 2, GoalKind::Release, ""));
        assert!(matches!(a.on_goal(&mission(4)), Verdict::Fly { .. }));
    }

    #[test]
    fn a_goal_that_ended_by_itself_is_not_told_it_was_stopped() {
        let mut a = Arbiter::new();
        a.on_goal(&mission(1));
        a.on_goal_ended(1);
        assert_eq!(
            a.on_goal(&goal(GoalSource::Operator, 1, GoalKind::Surface, "")),
            Verdict::Fly { stopped: None }
        );
        assert_eq!(a.on_autopilot(Some("leak")).map(|s| s.goal_id), Some(1));
    }
}
