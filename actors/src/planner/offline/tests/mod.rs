//! Tests of the whole planner: the paper's suite, paraphrases, refusals, fuzzing, timing.

mod fuzz;
mod paraphrases;
mod timing;

use std::sync::Arc;

use aquachat_runtime::Site;
use aquachat_runtime::plan::Plan;
use aquachat_runtime::site::{BasePose, Limits, Pen, Point2, Water, World};

use super::{Draft, OfflineConfig, OfflinePlanner, Refusal, UNSURE};

pub(super) fn cylinder(id: &str, x: f64, y: f64) -> Pen {
    Pen::Cylinder {
        id: id.into(),
        center: Point2 { x, y },
        diameter_m: 5.0,
        depth_m: 5.0,
        top_z: 0.0,
    }
}

/// The paper's site: one pen `cage-1`, 5 m wide and deep, at the origin.
pub(super) fn site_with(pens: Vec<Pen>) -> Site {
    Site {
        vehicle: Default::default(),
        world: World {
            base: BasePose {
                x: -10.0,
                y: -7.0,
                z: 0.0,
                yaw_deg: 0.0,
            },
            pens,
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

pub(super) fn one_pen() -> OfflinePlanner {
    OfflinePlanner::new(
        Arc::new(site_with(vec![cylinder("cage-1", 0.0, 0.0)])),
        OfflineConfig::default(),
    )
}

pub(super) fn two_pens() -> OfflinePlanner {
    OfflinePlanner::new(
        Arc::new(site_with(vec![
            cylinder("cage-1", 0.0, 0.0),
            cylinder("cage-2", 0.0, 20.0),
        ])),
        OfflineConfig::default(),
    )
}

/// The JSON form of a draft's plan, as the checker sees it.
pub(super) fn plan_json(draft: &Draft) -> serde_json::Value {
    let plan = Plan {
        actions: draft.actions.clone(),
        limits: draft.limits,
        ..Plan::default()
    };
    serde_json::to_value(&plan).unwrap_or_default()
}

/// A one-line description for failure messages.
pub(super) fn show(result: &Result<Draft, Refusal>) -> String {
    match result {
        Ok(d) => format!("{} (confidence {})", plan_json(d)["actions"], d.confidence),
        Err(r) => format!("REFUSED: {}", r.reason),
    }
}
