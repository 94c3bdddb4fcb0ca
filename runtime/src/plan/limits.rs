//! Limits the operator set for one plan, inside the site's: "inspect the net but stay above
//! 3 m" is a plan with `"limits": {"max_depth_m": 3.0}`. They travel with the plan, so every
//! check of it (an LLM's plan, a replan that continues it, a plan from a Zenoh client) holds
//! it to them, whoever wrote its actions.
//!
//! They bound where the work happens: inspections, and moves to a pen, a region or a point.
//! Going back to the base and surfacing end the work, and are not held to a floor.

use serde::{Deserialize, Serialize};

use super::validate::PlanIssue;
use super::{Action, Region, Target};
use crate::site::Site;

/// Slack on a limit, m: a band ending at 1.67 m is within "above 1.7 m".
pub const LIMIT_SLACK_M: f64 = 0.05;

/// Depths the operator allowed for this plan; `None` leaves the site's limit.
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct OperatorLimits {
    /// No shallower than this, m ("stay deeper than 2 m").
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub min_depth_m: Option<f64>,
    /// No deeper than this, m ("stay above 3 m", "max depth 3 m").
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub max_depth_m: Option<f64>,
}

impl OperatorLimits {
    /// No limit set.
    pub fn is_none(&self) -> bool {
        self.min_depth_m.is_none() && self.max_depth_m.is_none()
    }

    /// Whether work from depth `from` to depth `to` stays within the limits.
    pub fn allows(&self, from: f64, to: f64) -> bool {
        self.min_depth_m.is_none_or(|m| from >= m - LIMIT_SLACK_M)
            && self.max_depth_m.is_none_or(|m| to <= m + LIMIT_SLACK_M)
    }

    /// The limits in words: "stay above 3 m".
    pub fn describe(&self) -> String {
        match (self.min_depth_m, self.max_depth_m) {
            (Some(a), Some(b)) => format!("stay between {} and {} m deep", num(a), num(b)),
            (Some(a), None) => format!("stay deeper than {} m", num(a)),
            (None, Some(b)) => format!("stay above {} m", num(b)),
            (None, None) => "go anywhere within the site's limits".into(),
        }
    }

    /// What is wrong with the limits themselves, if anything.
    fn problem(&self) -> Option<String> {
        let bad = |v: Option<f64>| v.is_some_and(|v| !v.is_finite() || v < 0.0);
        if bad(self.min_depth_m) || bad(self.max_depth_m) {
            return Some("depth limits must be depths of zero or more metres".into());
        }
        if let (Some(a), Some(b)) = (self.min_depth_m, self.max_depth_m)
            && a > b + LIMIT_SLACK_M
        {
            return Some(format!(
                "the vehicle cannot stay deeper than {} m and above {} m at once",
                num(a),
                num(b)
            ));
        }
        if self.max_depth_m.is_some_and(|b| b <= 0.0) {
            return Some("a depth limit of 0 m leaves no water to work in".into());
        }
        None
    }
}

fn num(v: f64) -> String {
    let r = (v * 100.0).round() / 100.0;
    format!("{r}")
}

/// The depths an action works at, (from, to), m; `None` for an action the limits do not bound.
fn depths(action: &Action, site: &Site) -> Option<(f64, f64)> {
    let band_of = |region: &Region| {
        site.pen_for(region, None)
            .map(|pen| pen.band_range(region.band))
    };
    // A move to a region or a pen ends at the middle of its band.
    let middle = |region: &Region| band_of(region).map(|(a, b)| (0.5 * (a + b), 0.5 * (a + b)));
    match action {
        Action::Inspect { region, .. } => band_of(region),
        Action::MoveTo { target } => match target {
            Target::Base => None,
            Target::Cage { id } => middle(&Region {
                cage: Some(id.clone()),
                ..Region::all()
            }),
            Target::Region { region } => middle(region),
            Target::Point { z, .. } => Some((*z, *z)),
        },
        _ => None,
    }
}

/// The plan's actions against its own limits.
pub(super) fn check(actions: &[Action], limits: &OperatorLimits, site: &Site) -> Vec<PlanIssue> {
    if limits.is_none() {
        return Vec::new();
    }
    if let Some(problem) = limits.problem() {
        return vec![PlanIssue {
            action: None,
            field: "limits".into(),
            problem,
        }];
    }
    let mut issues = Vec::new();
    for (i, action) in actions.iter().enumerate() {
        let Some((from, to)) = depths(action, site) else {
            continue;
        };
        if limits.allows(from, to) {
            continue;
        }
        let (field, what) = match action {
            Action::Inspect { .. } => (
                "region.band",
                format!("works from {} to {} m deep", num(from), num(to)),
            ),
            _ => ("target", format!("goes to {} m deep", num(to))),
        };
        issues.push(PlanIssue {
            action: Some(i),
            field: field.into(),
            problem: format!("{what}, but the operator said to {}", limits.describe()),
        });
    }
    issues
}
