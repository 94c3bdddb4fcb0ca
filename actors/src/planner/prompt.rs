//! The planner prompt: the paper's template (environment, vehicle, constraints K, current
//! state, vocabulary) filled in from the site. The template is a file users can read
//! (`actors/src/planner/prompt.md`) and override with `[planner] prompt = "my-prompt.md"`.

use std::fmt::Write as _;

use aquachat_runtime::msg::NavState;
use aquachat_runtime::plan::OperatorLimits;
use aquachat_runtime::site::{Pen, Site};

/// The built-in template.
pub const DEFAULT_TEMPLATE: &str = include_str!("prompt.md");

/// What the model is told about the mission so far (empty for a fresh command).
#[derive(Debug, Clone, Default)]
pub struct PlanState {
    /// Where the vehicle is.
    pub vehicle: Option<NavState>,
    /// The plan being executed, its progress, and what happened (for replanning), in words.
    pub mission: Option<String>,
}

/// A template with `{{placeholders}}`.
#[derive(Debug, Clone)]
pub struct Prompt {
    template: String,
}

impl Prompt {
    /// A prompt from template text.
    pub fn new(template: impl Into<String>) -> Self {
        Self {
            template: template.into(),
        }
    }

    /// The system prompt for `site`, `state` and the limits the operator's command set.
    pub fn render(
        &self,
        site: &Site,
        state: &PlanState,
        limits: &OperatorLimits,
        default_standoff_m: f64,
    ) -> String {
        self.template
            .replace("{{environment}}", &environment(site))
            .replace("{{vehicle}}", &vehicle(site))
            .replace("{{constraints}}", &constraints(site, limits))
            .replace("{{state}}", &describe_state(state))
            .replace("{{vocabulary}}", VOCABULARY)
            .replace("{{default_standoff}}", &format!("{default_standoff_m}"))
    }
}

const VEHICLE: &str = "A BlueROV2-class ROV: it moves forward, sideways, up, down and turns; \
its camera looks forward; it holds depth and heading itself; top speed about 1 m/s.";

/// The vehicle as the model should see it: what it can do, and what it does not know.
fn vehicle(site: &Site) -> String {
    match site.vehicle.no_position() {
        None => VEHICLE.to_string(),
        Some(why) => format!(
            "{VEHICLE} But {why}: it cannot go to a place, so a move_to other than a depth, \
             and every inspect, is refused; hold, capture, move_to a depth and surface fly."
        ),
    }
}

const VOCABULARY: &str = r#"Action := {"action":"move_to", "target": Target}
        | {"action":"inspect", "region": Region, "pattern": "helix"|"zigzag"|"orbit"|"auto",
           "standoff_m": number, "detail": "normal"|"high", "capture_every_m": number|null}
        | {"action":"capture"}        (photographs where the vehicle is; never moves it)
        | {"action":"detect", "defects": ["hole"|"biofouling"|"vegetation"|"any", ...]}
        | {"action":"report"} | {"action":"surface"} | {"action":"hold", "duration_s": number}
Target := {"kind":"base"} | {"kind":"cage","id": a pen id from the environment} | {"kind":"region","region": Region}
        | {"kind":"point","x": north m,"y": east m,"z": depth m}
        | {"kind":"depth","z": depth m}   (straight down or up, where the vehicle is)
Region := {"cage": a pen id or null, "face":"all"|"north"|"east"|"south"|"west",
           "band":"all"|"top"|"middle"|"bottom", "part":"all"|"left"|"center"|"right"}
           (bands are thirds of the net's depth; parts are thirds of a face, left and right
            as seen from the vehicle facing that face)"#;

fn environment(site: &Site) -> String {
    let w = &site.world;
    let mut s = String::new();
    let _ = writeln!(
        s,
        "Coordinates: x north, y east, z down (depth), metres. Base (launch and recovery) at ({:.1}, {:.1}, {:.1}).",
        w.base.x, w.base.y, w.base.z
    );
    if w.pens.is_empty() {
        let _ = writeln!(s, "There are no net pens.");
    }
    for pen in &w.pens {
        match pen {
            Pen::Cylinder {
                id,
                center,
                diameter_m,
                depth_m,
                top_z,
            } => {
                let _ = writeln!(
                    s,
                    "Net pen `{id}`: round, {diameter_m} m across, net from {top_z} m to {} m deep, centred at ({:.1}, {:.1}).",
                    top_z + depth_m,
                    center.x,
                    center.y
                );
            }
            Pen::Panel {
                id,
                top_center,
                width_m,
                height_m,
                facing_deg,
            } => {
                let _ = writeln!(
                    s,
                    "Net panel `{id}`: flat, {width_m} m wide and {height_m} m tall, top edge centred at ({:.1}, {:.1}, {:.1}), inspected side facing {facing_deg} deg.",
                    top_center.x, top_center.y, top_center.z
                );
            }
        }
    }
    let c = &w.water.current;
    let _ = write!(
        s,
        "Water: current {:.2} m/s north, {:.2} m/s east; visibility {:.1} m.",
        c.north_m_s, c.east_m_s, w.water.visibility_m
    );
    s
}

fn constraints(site: &Site, limits: &OperatorLimits) -> String {
    let l = &site.limits;
    let mut s = format!(
        "- deepest: {} m\n- closest to a net (standoff): {} m; farthest useful standoff: {} m\n- longest hold: {} s",
        l.max_depth_m, l.min_standoff_m, l.max_standoff_m, l.max_hold_s
    );
    if let Some(g) = &l.geofence {
        let _ = write!(
            s,
            "\n- stay within north {}..{} m, east {}..{} m",
            g.north_min, g.north_max, g.east_min, g.east_max
        );
    }
    let ids = site.pen_ids();
    if !ids.is_empty() {
        let _ = write!(s, "\n- the only pens are: {}", ids.join(", "));
    }
    if !limits.is_none() {
        let _ = write!(
            s,
            "\n- the operator's limit for this command: {}; every inspect, and every move_to a \
             cage, region or point, keeps to it (a move_to a cage ends at the middle of its net's \
             depth); moving to the base and surfacing are always allowed",
            limits.describe()
        );
    }
    s
}

fn describe_state(state: &PlanState) -> String {
    let mut s = String::new();
    match &state.vehicle {
        Some(n) => {
            let _ = write!(
                s,
                "The vehicle is at ({:.1}, {:.1}, {:.1}), heading {:.0} deg.",
                n.position.x,
                n.position.y,
                n.position.z,
                n.attitude.yaw.to_degrees()
            );
        }
        None => s.push_str("The vehicle is at its base."),
    }
    if let Some(m) = &state.mission {
        s.push('\n');
        s.push_str(m);
    } else {
        s.push_str(" No mission is running.");
    }
    s
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::controller::route::tests_support::paper_site;

    #[test]
    fn every_placeholder_is_filled() {
        let text = Prompt::new(DEFAULT_TEMPLATE).render(
            &paper_site(),
            &PlanState::default(),
            &OperatorLimits::default(),
            2.0,
        );
        assert!(!text.contains("{{"), "{text}");
        assert!(
            text.contains("Net pen `cage-1`: round, 5 m across"),
            "{text}"
        );
        assert!(text.contains("deepest: 20 m"), "{text}");
        assert!(text.contains("(2 m when not said)"), "{text}");
    }
}
