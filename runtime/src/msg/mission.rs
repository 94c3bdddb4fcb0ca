use schemars::JsonSchema;
use serde::{Deserialize, Serialize};

use super::{Detection, Position};
use crate::plan::Plan;

/// `mission/command`: what the operator typed.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, JsonSchema)]
pub struct OperatorCommand {
    /// Clock time, s. Out-of-process clients may leave it out.
    #[serde(default)]
    pub stamp_s: f64,
    /// Unique per command from one console; plans and rejections refer to it.
    #[serde(default)]
    pub id: u64,
    /// The command in plain language.
    pub text: String,
}
crate::message!(OperatorCommand, "OperatorCommand");

/// `mission/control`: the operator steers the running mission.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, JsonSchema)]
pub struct MissionControl {
    /// Clock time, s.
    #[serde(default)]
    pub stamp_s: f64,
    /// What to do.
    pub order: ControlOrder,
}
crate::message!(MissionControl, "MissionControl");

/// Operator orders to the task manager.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, JsonSchema)]
#[serde(tag = "order", rename_all = "snake_case")]
#[non_exhaustive]
pub enum ControlOrder {
    /// Stop the mission now and hold station.
    Abort {
        /// Why, for the record.
        reason: String,
    },
    /// Stop the mission now and rise to the surface.
    Surface {
        /// Why, for the record.
        reason: String,
    },
    /// Go on with the last mission that was stopped before its end (aborted, by the link
    /// failsafe say, or failed): its actions from the first one not done, as a new plan.
    Resume,
}

/// `mission/rejected`: the planner refused a command.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, JsonSchema)]
pub struct Rejection {
    /// Clock time, s.
    pub stamp_s: f64,
    /// The command refused.
    pub command_id: u64,
    /// Its text.
    pub command: String,
    /// Why, in words an operator understands.
    pub reason: String,
    /// When the planner was unsure rather than refusing: the question it asks back ("Did you
    /// mean: hold for 30 s?"). A "yes" as the next command flies that reading.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub question: Option<String>,
}
crate::message!(Rejection, "Rejection");

/// Where a mission stands.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize, JsonSchema)]
#[serde(rename_all = "snake_case")]
pub enum MissionState {
    /// No plan yet.
    Idle,
    /// Executing a plan.
    Running,
    /// Every action done.
    Completed,
    /// Stopped on purpose (operator, failsafe) before the end.
    Aborted,
    /// An action failed and could not be recovered.
    Failed,
}

impl MissionState {
    /// Completed, aborted or failed.
    pub fn is_terminal(self) -> bool {
        matches!(
            self,
            MissionState::Completed | MissionState::Aborted | MissionState::Failed
        )
    }
}

/// Where one action of the plan stands.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize, JsonSchema)]
#[serde(rename_all = "snake_case")]
pub enum ActionState {
    /// Not started.
    Pending,
    /// Being executed.
    Running,
    /// Finished.
    Done,
    /// Could not be finished.
    Failed,
    /// Not executed (the mission ended before, or a replan removed it).
    Skipped,
}

/// Progress of one action.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, JsonSchema)]
pub struct ActionStatus {
    /// Index in the plan.
    pub index: usize,
    /// The action's name (`move_to`, `inspect`, ...).
    pub action: String,
    /// Its state.
    pub state: ActionState,
    /// When it started, s.
    #[serde(default)]
    pub started_s: Option<f64>,
    /// When it ended, s.
    #[serde(default)]
    pub finished_s: Option<f64>,
    /// Why it failed or was skipped.
    #[serde(default)]
    pub note: Option<String>,
}

/// `mission/status`: the task manager's view of the mission, sent on every change.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, JsonSchema)]
pub struct MissionStatus {
    /// Clock time, s.
    pub stamp_s: f64,
    /// The plan being executed (0 before any).
    pub plan_id: u64,
    /// Mission state.
    pub state: MissionState,
    /// Index of the running action.
    #[serde(default)]
    pub current: Option<usize>,
    /// Every action of the plan.
    pub actions: Vec<ActionStatus>,
    /// Why the mission failed or aborted.
    #[serde(default)]
    pub reason: Option<String>,
}
crate::message!(MissionStatus, "MissionStatus");

/// How urgent an event is.
#[derive(
    Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord, Serialize, Deserialize, JsonSchema,
)]
#[serde(rename_all = "snake_case")]
pub enum Severity {
    /// Worth knowing.
    Info,
    /// The plan may need to change.
    Warning,
    /// The vehicle must be made safe.
    Critical,
}

/// What happened.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, JsonSchema)]
#[serde(tag = "kind", rename_all = "snake_case")]
#[non_exhaustive]
pub enum EventKind {
    /// Something on the path.
    Obstacle {
        /// Where.
        position: Position,
        /// Size, m.
        radius_m: f64,
    },
    /// Water too murky for the planned standoff.
    LowVisibility {
        /// Visibility now, m.
        visibility_m: f64,
    },
    /// Perception found a defect.
    DefectFound {
        /// The detection.
        detection: Detection,
    },
    /// Battery below a threshold.
    LowBattery {
        /// Remaining, %.
        percent: f64,
    },
    /// Water inside a housing.
    Leak,
    /// A vehicle or sensor fault.
    Fault {
        /// What.
        message: String,
    },
    /// The link to another host changed.
    Comms {
        /// What.
        message: String,
    },
    /// A time budget ran out.
    Timeout {
        /// What.
        message: String,
    },
    /// An action of the running plan failed; the task manager holds station and waits for a
    /// replan.
    ActionFailed {
        /// The plan.
        plan_id: u64,
        /// Index of the failed action.
        action: usize,
        /// Why.
        reason: String,
    },
}

/// `mission/event`: something the replanner may react to.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, JsonSchema)]
pub struct MissionEvent {
    /// Clock time, s.
    pub stamp_s: f64,
    /// Who saw it (actor name).
    pub source: String,
    /// How urgent.
    pub severity: Severity,
    /// What.
    pub kind: EventKind,
}
crate::message!(MissionEvent, "MissionEvent");

/// Tracking quality, judged against the true state where the backend has one.
#[derive(Debug, Clone, Copy, Default, PartialEq, Serialize, Deserialize, JsonSchema)]
pub struct Tracking {
    /// RMS cross-track error on the inspection paths: the vehicle's distance from the path,
    /// across the direction of travel, m.
    pub rms_m: f64,
    /// Largest cross-track error, m.
    pub max_m: f64,
    /// RMS distance to the moving reference itself (cross- and along-track), m.
    #[serde(default)]
    pub reference_rms_m: f64,
    /// Distance to the target at the end of the last `move_to`, m.
    #[serde(default)]
    pub move_to_error_m: Option<f64>,
    /// How far the last `move_to` went past its target along its approach, m.
    #[serde(default)]
    pub move_to_overshoot_m: Option<f64>,
    /// Samples behind the path figures.
    pub samples: u64,
}

/// `mission/summary`: the end of a mission, in one message.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, JsonSchema)]
pub struct MissionSummary {
    /// Clock time, s.
    pub stamp_s: f64,
    /// `completed`, `aborted`, `failed` or `rejected`.
    pub status: SummaryStatus,
    /// The plan flown, if any.
    pub plan: Option<Plan>,
    /// Why it was rejected, failed or aborted.
    #[serde(default)]
    pub reason: Option<String>,
    /// Every action with its timing.
    pub actions: Vec<ActionStatus>,
    /// Clock time from command to the end, s.
    pub sim_time_s: f64,
    /// Tracking quality.
    pub tracking: Tracking,
    /// Pictures taken.
    pub captures: u64,
    /// Defects found.
    pub detections: Vec<Detection>,
    /// How close the vehicle came to the site's limits.
    #[serde(default)]
    pub safety: Safety,
    /// How much of each net was imaged, the last figure of each pen.
    #[serde(default)]
    pub coverage: Vec<super::Coverage>,
    /// The replans the task manager took over, in order.
    #[serde(default)]
    pub replans: Vec<Replanned>,
}
crate::message!(MissionSummary, "MissionSummary");

/// A replan the mission took: when, which plan, and why (the replanner's words).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, JsonSchema)]
pub struct Replanned {
    /// Clock time the task manager took it, s.
    pub stamp_s: f64,
    /// The new plan.
    pub plan_id: u64,
    /// Why, as the replanner said.
    pub reason: String,
}

/// How close a mission came to the site's limits, judged on the true state where there is
/// one.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize, JsonSchema)]
pub struct Safety {
    /// Closest distance to any net while level with it, m (`None`: never level with one).
    pub closest_net_m: Option<f64>,
    /// Deepest point, m.
    pub max_depth_m: f64,
    /// True if the vehicle ever left the site boundary.
    pub left_geofence: bool,
    /// True if any of the above broke a limit (closer than the minimum standoff, deeper than
    /// the maximum depth, outside the boundary).
    pub limit_crossed: bool,
    /// True if the vehicle went deeper than the operator allowed for the plan
    /// (`limits.max_depth_m`, beyond its slack).
    #[serde(default)]
    pub operator_limit_crossed: bool,
}

impl Default for Safety {
    fn default() -> Self {
        Self {
            closest_net_m: None,
            max_depth_m: 0.0,
            left_geofence: false,
            limit_crossed: false,
            operator_limit_crossed: false,
        }
    }
}

/// Final status of a mission.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize, JsonSchema)]
#[serde(rename_all = "snake_case")]
pub enum SummaryStatus {
    /// Every action done.
    Completed,
    /// Stopped before the end on purpose.
    Aborted,
    /// An action failed.
    Failed,
    /// The planner refused the command.
    Rejected,
}

/// `mission/report`: the inspection report.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, JsonSchema)]
pub struct MissionReport {
    /// Clock time, s.
    pub stamp_s: f64,
    /// The plan this reports on.
    pub plan_id: u64,
    /// Human-readable summary.
    pub text: String,
    /// Pictures taken.
    pub captures: u64,
    /// Defects found.
    pub detections: Vec<Detection>,
}
crate::message!(MissionReport, "MissionReport");
