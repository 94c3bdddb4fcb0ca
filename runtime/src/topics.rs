//! The standard topics. An actor names these in its [`Ports`](crate::Ports); a plugin may add
//! topics of its own the same way.
//!
//! Capacities: a stream subscriber may fall this many messages behind before it loses the
//! oldest. High-rate state streams keep a short queue (old navigation data is worthless);
//! mission traffic keeps a long one (a plan must not be lost to a busy console).

use crate::msg::*;
use crate::plan::Plan;
use crate::topic::Topic;

/// Operator text commands: console -> planner.
pub const MISSION_COMMAND: Topic<OperatorCommand> = Topic::stream("mission/command", 64);
/// Plans: planner, replanner -> task manager.
pub const MISSION_PLAN: Topic<Plan> = Topic::stream("mission/plan", 64);
/// Operator orders (abort): console -> task manager.
pub const MISSION_CONTROL: Topic<MissionControl> = Topic::stream("mission/control", 16);
/// Refused commands: planner -> console.
pub const MISSION_REJECTED: Topic<Rejection> = Topic::stream("mission/rejected", 64);
/// Mission progress: task manager -> console, replanner.
pub const MISSION_STATUS: Topic<MissionStatus> = Topic::stream("mission/status", 256).snapshots();
/// Events the replanner reacts to: anyone -> replanner.
pub const MISSION_EVENT: Topic<MissionEvent> = Topic::stream("mission/event", 256);
/// Inspection reports: task manager / report actor -> console.
pub const MISSION_REPORT: Topic<MissionReport> = Topic::stream("mission/report", 64);
/// End-of-mission summary: monitor -> console.
pub const MISSION_SUMMARY: Topic<MissionSummary> = Topic::latest("mission/summary");
/// Controller goals: task manager -> controller.
pub const CONTROL_GOAL: Topic<ControlGoal> = Topic::stream("control/goal", 64);
/// Goal progress: controller -> task manager.
pub const CONTROL_FEEDBACK: Topic<ControlFeedback> = Topic::stream("control/feedback", 64);
/// Who may command the vehicle: controller -> task manager.
pub const CONTROL_STATUS: Topic<ControlStatus> = Topic::latest("control/status");
/// Normalised wrench, arm, mode: controller -> vehicle.
pub const VEHICLE_COMMAND: Topic<VehicleCommand> = Topic::stream("vehicle/command", 32);
/// Navigation estimate: vehicle -> all.
pub const NAV_STATE: Topic<NavState> = Topic::stream("nav/state", 32).snapshots();
/// True state (simulated vehicles only): vehicle -> monitor, plots.
pub const SIM_TRUTH: Topic<NavState> = Topic::stream("sim/truth", 256);
/// Vehicle health: vehicle -> all.
pub const VEHICLE_STATUS: Topic<VehicleStatus> = Topic::latest("vehicle/status");
/// Camera triggers: task manager, controller -> perception.
pub const CAMERA_CAPTURE: Topic<CaptureRequest> = Topic::stream("camera/capture", 256);
/// The frames the camera's detectors judged, and the pictures taken on request: perception
/// -> monitor (the report's pictures), recordings, viewers. A short queue: a frame is large
/// and the next one comes.
pub const CAMERA_IMAGE: Topic<CameraImage> = Topic::stream("camera/image", 16);
/// Defects seen: perception -> replanner, report.
pub const PERCEPTION_DETECTION: Topic<Detection> = Topic::stream("perception/detection", 256);
/// Net coverage: perception -> monitor, report. A stream, not a latest value: each message is
/// one pen's figure, and a reader of a latest value would lose the other pens'.
pub const PERCEPTION_COVERAGE: Topic<Coverage> = Topic::stream("perception/coverage", 64);
/// The runtime's own events: supervisor -> anyone.
pub const SYSTEM_EVENTS: Topic<SystemEvent> = Topic::stream("system/events", 256);
/// Other hosts joining and leaving: the Zenoh bridge -> failsafe, consoles. Never bridged:
/// each host has its own view of the link.
pub const SYSTEM_LINK: Topic<LinkEvent> = Topic::stream("system/link", 64).snapshots();

/// Every standard topic: what a recording's topics are typed by when they are replayed.
pub fn standard() -> Vec<crate::TopicSpec> {
    vec![
        MISSION_COMMAND.spec(),
        MISSION_PLAN.spec(),
        MISSION_CONTROL.spec(),
        MISSION_REJECTED.spec(),
        MISSION_STATUS.spec(),
        MISSION_EVENT.spec(),
        MISSION_REPORT.spec(),
        MISSION_SUMMARY.spec(),
        CONTROL_GOAL.spec(),
        CONTROL_FEEDBACK.spec(),
        CONTROL_STATUS.spec(),
        VEHICLE_COMMAND.spec(),
        NAV_STATE.spec(),
        SIM_TRUTH.spec(),
        VEHICLE_STATUS.spec(),
        CAMERA_CAPTURE.spec(),
        CAMERA_IMAGE.spec(),
        PERCEPTION_DETECTION.spec(),
        PERCEPTION_COVERAGE.spec(),
        SYSTEM_EVENTS.spec(),
        SYSTEM_LINK.spec(),
    ]
}

#[cfg(test)]
mod tests {
    #[test]
    fn each_standard_topic_is_listed_once() {
        let names: Vec<String> = super::standard().into_iter().map(|t| t.name).collect();
        let mut unique = names.clone();
        unique.sort();
        unique.dedup();
        assert_eq!(unique.len(), names.len(), "{names:?}");
    }
}
