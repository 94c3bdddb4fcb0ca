//! The plan domain as executable semantics: the predicates of the paper's PDDL domain, and
//! each action's preconditions and effects. The validator runs a plan through it before
//! anything moves; the task manager runs each action through it as it goes.
//!
//! One slip of the paper is fixed: its `capture` requires `move_to` (an action) where it means
//! `navigated` (the state `move_to` leaves behind).

use std::fmt;

use super::Action;

/// A fact of the symbolic state.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Predicate {
    /// The vehicle is armed, navigating and fit to work.
    SystemReady,
    /// A plan has been accepted.
    PlanReady,
    /// The vehicle reached a destination (a `move_to` or the end of an inspection).
    Navigated,
    /// The region to inspect was located in the world.
    RegionDetected,
    /// A path over that region was generated.
    TrajectoryGenerated,
    /// A region was inspected (imaged along a path).
    Inspected,
    /// A picture was taken.
    Captured,
    /// Imagery was searched for defects.
    DefectDetected,
    /// Something happened that the plan did not foresee.
    ReplanNeeded,
    /// The report went out.
    ReportSent,
    /// The vehicle is at the surface.
    Surfaced,
}

impl Predicate {
    /// The PDDL name.
    pub fn name(self) -> &'static str {
        match self {
            Predicate::SystemReady => "system_ready",
            Predicate::PlanReady => "plan_ready",
            Predicate::Navigated => "navigated",
            Predicate::RegionDetected => "region_detected",
            Predicate::TrajectoryGenerated => "trajectory_generated",
            Predicate::Inspected => "inspected",
            Predicate::Captured => "captured",
            Predicate::DefectDetected => "defect_detected",
            Predicate::ReplanNeeded => "replan_needed",
            Predicate::ReportSent => "report_sent",
            Predicate::Surfaced => "surfaced",
        }
    }
}

impl fmt::Display for Predicate {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.name())
    }
}

/// A precondition: every group must hold, and within a group at least one predicate.
pub type Precondition = &'static [&'static [Predicate]];

use Predicate::*;

impl Action {
    /// What must hold before this action (conjunction of disjunctions).
    pub fn preconditions(&self) -> Precondition {
        match self {
            Action::MoveTo { .. } | Action::Inspect { .. } | Action::Hold { .. } => {
                &[&[SystemReady]]
            }
            Action::Surface => &[&[SystemReady]],
            Action::Capture => &[&[SystemReady], &[Navigated]],
            Action::Detect { .. } => &[&[Inspected, Captured]],
            Action::Report => &[&[Inspected, Captured, DefectDetected]],
        }
    }

    /// Facts the action makes true, and facts it makes false.
    pub fn effects(&self) -> (&'static [Predicate], &'static [Predicate]) {
        match self {
            Action::MoveTo { .. } => (&[Navigated], &[Surfaced]),
            Action::Inspect { .. } => (
                &[RegionDetected, TrajectoryGenerated, Inspected, Navigated],
                &[Surfaced],
            ),
            Action::Capture => (&[Captured], &[]),
            Action::Detect { .. } => (&[DefectDetected], &[]),
            Action::Report => (&[ReportSent], &[]),
            Action::Surface => (&[Surfaced], &[Navigated]),
            Action::Hold { .. } => (&[], &[]),
        }
    }
}

/// A set of true predicates.
#[derive(Debug, Clone, Default, PartialEq, Eq)]
pub struct SymbolicState {
    facts: Vec<Predicate>,
}

impl SymbolicState {
    /// The state at the start of a mission: the system is ready, a plan is in hand, nothing
    /// else has happened.
    pub fn initial() -> Self {
        Self {
            facts: vec![SystemReady, PlanReady],
        }
    }

    /// The state at the start of a mission flown by this vehicle: [`initial`](Self::initial),
    /// and for a vehicle that cannot go to a place by itself (no position estimate), also
    /// `navigated`: it is where its pilot put it, and may take pictures there.
    pub fn for_vehicle(vehicle: &crate::site::VehicleProfile) -> Self {
        let mut state = Self::initial();
        if vehicle.no_position().is_some() {
            state.set(Navigated);
        }
        state
    }

    /// True when `p` holds.
    pub fn holds(&self, p: Predicate) -> bool {
        self.facts.contains(&p)
    }

    /// Makes `p` true.
    pub fn set(&mut self, p: Predicate) {
        if !self.holds(p) {
            self.facts.push(p);
        }
    }

    /// Makes `p` false.
    pub fn clear(&mut self, p: Predicate) {
        self.facts.retain(|f| *f != p);
    }

    /// The groups of `action`'s precondition that do not hold, as text (`navigated`,
    /// `inspected or captured`). Empty when the action may run.
    pub fn unmet(&self, action: &Action) -> Vec<String> {
        action
            .preconditions()
            .iter()
            .filter(|group| !group.iter().any(|p| self.holds(*p)))
            .map(|group| {
                group
                    .iter()
                    .map(|p| p.name())
                    .collect::<Vec<_>>()
                    .join(" or ")
            })
            .collect()
    }

    /// Applies `action`'s effects.
    pub fn apply(&mut self, action: &Action) {
        let (add, del) = action.effects();
        for p in del {
            self.clear(*p);
        }
        for p in add {
            self.set(*p);
        }
    }

    /// The true predicates.
    pub fn facts(&self) -> &[Predicate] {
        &self.facts
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn capture_needs_navigated_not_an_action() {
        let mut s = SymbolicState::initial();
        assert_eq!(s.unmet(&Action::Capture), vec!["navigated".to_string()]);
        s.apply(&Action::MoveTo {
            target: crate::plan::Target::Base,
        });
        assert!(s.unmet(&Action::Capture).is_empty());
        s.apply(&Action::Surface);
        assert!(!s.holds(Navigated));
    }

    #[test]
    fn detect_needs_imagery() {
        let mut s = SymbolicState::initial();
        let detect = Action::Detect { defects: vec![] };
        assert_eq!(s.unmet(&detect), vec!["inspected or captured".to_string()]);
        s.set(Captured);
        assert!(s.unmet(&detect).is_empty());
    }
}
