use schemars::JsonSchema;
use serde::{Deserialize, Serialize};

use super::{Pose, Position};

/// `control/goal`: what the task manager (or a failsafe) asks the controller to do.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, JsonSchema)]
pub struct ControlGoal {
    /// Clock time, s.
    pub stamp_s: f64,
    /// Unique per goal of its source; feedback refers to it.
    pub id: u64,
    /// Who asks: a goal replaces the active one only when its source ranks as high or
    /// higher than the source that holds the vehicle (see [`GoalSource`]).
    #[serde(default)]
    pub source: GoalSource,
    /// The goal.
    pub kind: GoalKind,
    /// Why a voice above the mission asks ("link to topside lost"): what the voices it
    /// overrides are told.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub reason: Option<String>,
}
crate::message!(ControlGoal, "ControlGoal");

/// The voices that may command the vehicle, lowest first. The controller's arbiter keeps
/// to this order: a goal from a lower voice never replaces the goal of a higher one that
/// holds the vehicle, and is refused ([`GoalState::Overridden`]). Above them all is the
/// vehicle's own autopilot: while it reports a failsafe (`vehicle/status`), no goal is flown.
#[derive(
    Debug,
    Clone,
    Copy,
    Default,
    PartialEq,
    Eq,
    PartialOrd,
    Ord,
    Hash,
    Serialize,
    Deserialize,
    JsonSchema,
)]
#[serde(rename_all = "snake_case")]
pub enum GoalSource {
    /// The mission: the task manager flying a plan.
    #[default]
    Mission,
    /// The operator's own order to abort (hold) or surface: it holds the vehicle until the
    /// next plan starts.
    Operator,
    /// The link failsafe: it holds the vehicle from the loss of the link until its return.
    LinkFailsafe,
}

impl GoalSource {
    /// Who this is, in words.
    pub fn describe(self) -> &'static str {
        match self {
            GoalSource::Mission => "the mission",
            GoalSource::Operator => "the operator's order",
            GoalSource::LinkFailsafe => "the link failsafe",
        }
    }
}

/// The goals a controller understands.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, JsonSchema)]
#[serde(tag = "goal", rename_all = "snake_case")]
#[non_exhaustive]
pub enum GoalKind {
    /// Go to a pose along a straight line and settle there.
    MoveTo {
        /// Where to end, and the heading to end with.
        pose: Pose,
        /// Cruise speed; the controller's default when absent.
        #[serde(default)]
        speed_m_s: Option<f64>,
        /// Done when within this distance (and settled).
        tolerance_m: f64,
    },
    /// Fly a path (transit to its start first), looking at the net.
    Follow {
        /// The path.
        trajectory: Trajectory,
        /// Publish a capture trigger every this many metres along the path.
        #[serde(default)]
        capture_every_m: Option<f64>,
    },
    /// Keep the current position and heading, for a time or until the next goal.
    Hold {
        /// How long; until replaced when absent.
        #[serde(default)]
        duration_s: Option<f64>,
    },
    /// Rise to the surface at the current horizontal position.
    Surface,
    /// Zero thrust (the vehicle drifts). For emergencies and the end of a mission.
    Idle,
    /// Not a motion: the source gives the vehicle back. What it last asked for goes on until
    /// a lower source asks for something else.
    Release,
}

/// A reference path for inspection, in world coordinates. The controller's guidance turns it
/// into a time-parametrised reference; heading always points at the path's `center` axis
/// (the net), so the camera looks at the net.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, JsonSchema)]
#[serde(tag = "kind", rename_all = "snake_case")]
#[non_exhaustive]
pub enum Trajectory {
    /// A helix around a vertical axis: `x = cx + r cos(a)`, `y = cy + r sin(a)`,
    /// `z` from `z_start` to `z_end` linearly in the swept angle. `a` is the bearing from the
    /// axis (0 = north, clockwise positive). When `z` changes, the path adds a level turn at
    /// `z_start` before the helix and one at `z_end` after it (ending where the helix began
    /// and ended), so the top and bottom rows are seen all round.
    Helix {
        /// Axis of the helix (z ignored).
        center: Position,
        /// Path radius (net radius + standoff), m.
        radius_m: f64,
        /// Bearing of the start point seen from the axis, rad.
        start_azimuth: f64,
        /// Turns to sweep (sign = direction: positive clockwise seen from above).
        turns: f64,
        /// Depth at the start, m.
        z_start: f64,
        /// Depth at the end, m.
        z_end: f64,
        /// Speed along the path, m/s.
        speed_m_s: f64,
    },
    /// Back-and-forth horizontal rows over an arc of a cylinder (a face or part of one),
    /// stepping `row_spacing_m` in depth between rows. The zig-zag pattern on a round net.
    ArcSweep {
        /// Axis of the cylinder (z ignored).
        center: Position,
        /// Path radius (net radius + standoff), m.
        radius_m: f64,
        /// Bearing where the first row starts, rad.
        azimuth_from: f64,
        /// Bearing where the first row ends, rad (may be less than `azimuth_from`).
        azimuth_to: f64,
        /// Depth of the first row, m.
        z_start: f64,
        /// Depth of the last row, m.
        z_end: f64,
        /// Depth step between rows, m.
        row_spacing_m: f64,
        /// Speed along the path, m/s.
        speed_m_s: f64,
    },
    /// Back-and-forth horizontal rows in front of a flat net panel, looking at it (the
    /// lawnmower pattern of the paper's pool experiment).
    Lawnmower {
        /// Centre of the panel's top edge.
        top_center: Position,
        /// Direction the inspected side faces, rad (the vehicle works on that side).
        facing: f64,
        /// Rows run from this offset along the panel (m, to the right of a vehicle facing it) ...
        lateral_from_m: f64,
        /// ... to this one.
        lateral_to_m: f64,
        /// Depth of the first row, m.
        z_start: f64,
        /// Depth of the last row, m.
        z_end: f64,
        /// Distance in front of the panel, m.
        standoff_m: f64,
        /// Depth step between rows, m.
        row_spacing_m: f64,
        /// Speed along the path, m/s.
        speed_m_s: f64,
    },
}

impl Trajectory {
    /// The depths the path starts and ends at, to move together (into a depth limit, say):
    /// every path runs between these two.
    pub fn depths_mut(&mut self) -> (&mut f64, &mut f64) {
        match self {
            Trajectory::Helix { z_start, z_end, .. }
            | Trajectory::ArcSweep { z_start, z_end, .. }
            | Trajectory::Lawnmower { z_start, z_end, .. } => (z_start, z_end),
        }
    }
}

/// State of the controller's current goal.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize, JsonSchema)]
#[serde(rename_all = "snake_case")]
pub enum GoalState {
    /// Being pursued.
    Active,
    /// Reached (move_to, surface) or path finished (follow, hold).
    Succeeded,
    /// Given up (see `message`).
    Failed,
    /// Stopped, or never started, because a higher voice holds the vehicle (see `message`):
    /// the link failsafe, the operator's order, the autopilot's own failsafe.
    Overridden,
}

/// `control/status`: who may command the vehicle. The controller publishes it as it starts
/// and each time a voice above the mission takes the vehicle or gives it back; it is a
/// latest-value topic, so a host that joins late (a restarted topside) learns it before it
/// sends a plan, and waits instead of sending goals the arbiter would refuse.
#[derive(Debug, Clone, Default, PartialEq, Serialize, Deserialize, JsonSchema)]
pub struct ControlStatus {
    /// Clock time, s.
    pub stamp_s: f64,
    /// The voice above the mission that holds the vehicle; none when the mission may
    /// command it.
    #[serde(default)]
    pub holder: Option<Holder>,
}
crate::message!(ControlStatus, "ControlStatus");

/// A voice above the mission holding the vehicle.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, JsonSchema)]
pub struct Holder {
    /// Who.
    pub source: GoalSource,
    /// Why, as it said ("link to topside lost").
    #[serde(default)]
    pub why: String,
}

impl Holder {
    /// Who holds the vehicle and why, in words.
    pub fn describe(&self) -> String {
        if self.why.is_empty() {
            format!("{} holds the vehicle", self.source.describe())
        } else {
            format!("{} holds the vehicle: {}", self.source.describe(), self.why)
        }
    }
}

/// `control/feedback`: progress of the active goal, at the control rate.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, JsonSchema)]
pub struct ControlFeedback {
    /// Clock time, s.
    pub stamp_s: f64,
    /// The goal this refers to.
    pub goal_id: u64,
    /// The source of that goal.
    #[serde(default)]
    pub source: GoalSource,
    /// Goal state.
    pub state: GoalState,
    /// 0..=1 along the goal.
    pub progress: f64,
    /// Where the controller wants the vehicle now.
    pub reference: Pose,
    /// Distance between the navigation estimate and the reference, m.
    pub error_m: f64,
    /// True while following the inspection path itself (not the transit to it).
    #[serde(default)]
    pub on_path: bool,
    /// Unit direction the reference moves in, world NED (zero while it stands still).
    #[serde(default)]
    pub tangent: [f64; 3],
    /// Why the goal failed, or a note.
    #[serde(default)]
    pub message: Option<String>,
}
crate::message!(ControlFeedback, "ControlFeedback");
