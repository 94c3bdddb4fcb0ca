//! # aquachat-actors
//!
//! The built-in actors. Each module is one actor, its algorithm kept apart from the actor
//! that drives it: the controller's PID and guidance are plain code, the task manager's
//! executor is a state machine fed by the actor.

pub mod console;
pub mod controller;
pub mod failsafe;
pub mod inspection;
pub mod monitor;
pub mod perception;
pub mod planner;
pub mod replanner;
pub mod report;
pub mod task_manager;
pub mod vehicle;

use aquachat_runtime::Registry;

/// Registers every built-in actor kind.
pub fn register(registry: &mut Registry) {
    registry
        .add_actor(
            "console",
            "operator console: sends the command given with --command",
            console::Console::factory,
        )
        .add_actor(
            "controller",
            "PID pose control along goals from the task manager",
            controller::Controller::factory,
        )
        .add_actor(
            failsafe::KIND,
            failsafe::ABOUT,
            failsafe::FailsafeActor::factory,
        )
        .add_actor(
            "monitor",
            "sums a mission up on mission/summary (timing, tracking)",
            monitor::Monitor::factory,
        )
        .add_actor(
            perception::KIND,
            perception::ABOUT,
            perception::Perception::factory,
        )
        .add_actor(
            "planner",
            "turns operator commands into validated plans",
            planner::PlannerActor::factory,
        )
        .add_actor(
            "replanner",
            "changes the rest of the plan when an event surprises the mission",
            replanner::Replanner::factory,
        )
        .add_actor(
            "task_manager",
            "executes plans action by action over the symbolic state",
            task_manager::TaskManager::factory,
        )
        .add_actor(
            vehicle::KIND,
            "drives a vehicle backend: commands in, navigation and status out",
            vehicle::Vehicle::factory,
        )
        .set_vehicle_profile(vehicle::profile);
}
