//! Limits the operator set for one plan, inside the site's: "inspect the net but stay above
//! 3 m" is a plan with `"limits": {"max_depth_m": 3.0}`. They travel with the plan, so every
//! check of it (an LLM's plan, a replan that continues it, a plan from a Zenoh client) holds
//! it to them, whoever wrote its actions.
//!
//! They bound where the work happens: inspections, and moves to a pen, a region or a point.
//! Going back to the base and surfacing end the work, and are not held to a floor.

use schemars::JsonSchema;
use serde::{Deserialize, Serialize};

use super::validate::PlanIssue;
use super::{Action, Region, Target};
use crate::site::Site;

/// Slack on a limit, m: a band ending at 1.67 m is within "above 1.7 m".
pub const LIMIT_SLACK_M: f64 = 0.05;

/// Depths the operator allowed for this plan; `None` leaves the site's limit. An unknown key
/// is an error, not ignored: a vehicle that does not know a limit must not fly without it.
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize, Deserialize, JsonSchema)]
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

    /// Both limits at once: the higher floor and the lower ceiling.
    pub fn tighter(self, other: Self) -> Self {
        let pick = |a: Option<f64>, b: Option<f64>, f: fn(f64, f64) -> f64| match (a, b) {
            (Some(a), Some(b)) => Some(f(a, b)),
            (a, b) => a.or(b),
        };
        Self {
            min_depth_m: pick(self.min_depth_m, other.min_depth_m, f64::max),
            max_depth_m: pick(self.max_depth_m, other.max_depth_m, f64::min),
        }
    }

    /// `z` moved into the limits; the ceiling wins over the floor.
    pub fn clamp(&self, z: f64) -> f64 {
        let z = self.min_depth_m.map_or(z, |m| z.max(m));
        self.max_depth_m.map_or(z, |m| z.min(m))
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

/// `"limits": null` (what a Python client writes for "none") is no limit.
pub(super) fn null_as_none<'de, D: serde::Deserializer<'de>>(
    d: D,
) -> Result<OperatorLimits, D::Error> {
    Option::<OperatorLimits>::deserialize(d).map(Option::unwrap_or_default)
}

fn num(v: f64) -> String {
    let r = (v * 100.0).round() / 100.0;
    format!("{r}")
}

/// The depths an action works at, (from, to), m: one range for each pen it may be flown at
/// (a region that names no cage may be any of them); none for an action the limits do not
/// bound.
fn depths(action: &Action, site: &Site) -> Vec<(f64, f64)> {
    let bands = |region: &Region| -> Vec<(f64, f64)> {
        site.pens_for(region)
            .map(|pen| pen.band_range(region.band))
            .collect()
    };
    // A move to a region or a pen ends at the middle of its band.
    let middles = |region: &Region| -> Vec<(f64, f64)> {
        bands(region)
            .into_iter()
            .map(|(a, b)| (0.5 * (a + b), 0.5 * (a + b)))
            .collect()
    };
    match action {
        Action::Inspect { region, .. } => bands(region),
        Action::MoveTo { target } => match target {
            Target::Base => Vec::new(),
            Target::Cage { id } => middles(&Region {
                cage: Some(id.clone()),
                ..Region::all()
            }),
            Target::Region { region } => middles(region),
            Target::Point { z, .. } | Target::Depth { z } => vec![(*z, *z)],
        },
        _ => Vec::new(),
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
        let Some((from, to)) = depths(action, site)
            .into_iter()
            .find(|(from, to)| !limits.allows(*from, *to))
        else {
            continue;
        };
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
