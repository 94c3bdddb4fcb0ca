//! `aquachat chat <deployment>`: the operator console. Type a command, read the plan and what
//! each word meant, confirm, watch it fly; `status`, `abort`, `surface now`, `resume`, `history`,
//! `help`, `quit`.
//!
//! A simulated deployment flies on the wall clock at `--speed` times real time, so a mission
//! unfolds at a pace a person can follow; `--lockstep` keeps the deployment's own clock (as
//! fast as the CPU allows: what scripted sessions and tests want).

use std::io::{BufRead, Write};
use std::path::Path;

use aquachat_actors::planner::backend::{PlanFailure, PlanState};
use aquachat_actors::planner::{Answer, Planner, confirmed};
use aquachat_runtime::deployment::ClockMode;
use aquachat_runtime::launch::prepare;
use aquachat_runtime::msg::{
    ActionState, ControlOrder, MissionControl, MissionStatus, NavState, SummaryStatus,
};
use aquachat_runtime::plan::Plan;
use aquachat_runtime::supervisor::shutdown_signal;
use aquachat_runtime::topics::{
    MISSION_CONTROL, MISSION_PLAN, MISSION_REPORT, MISSION_STATUS, MISSION_SUMMARY, NAV_STATE,
};
use aquachat_runtime::{Bus, Deployment, Registry, Supervisor};
use aquachat_zenoh::{Bridge, BridgePlan};

use super::plan::print_plan;
use super::{EXIT_CONFIG, report_error};

/// Options of `chat`.
pub struct Options {
    /// Wall-clock speed for simulated deployments.
    pub speed: f64,
    /// Keep the deployment's clock.
    pub lockstep: bool,
    /// Run only this host's actors, bridged over Zenoh to the others.
    pub host: Option<String>,
}

const HELP: &str = "Type a command in plain language (\"inspect the east side for holes\"), then y to fly the plan.
  status    where the vehicle and the mission are
  abort     stop the mission and hold station
  surface now  stop the mission and surface at once (the operator's order outranks the
            mission's until the next plan)
  resume    go on with a stopped mission from its first action not done
  history   the commands so far
  help      this text
  quit      leave (the vehicle holds station, then everything stops)";

pub fn run(registry: &Registry, path: &Path, opts: Options) -> u8 {
    let mut deployment = match Deployment::load(path) {
        Ok(d) => d,
        Err(e) => return report_error(&e),
    };
    if deployment.clock.mode == ClockMode::Sim && !opts.lockstep {
        deployment = match deployment
            .with_override("clock.mode", "wall")
            .and_then(|d| d.with_override("clock.factor", opts.speed))
        {
            Ok(d) => d,
            Err(e) => return report_error(&e),
        };
    }
    let Some(entry) = deployment.actors_of_kind("planner").next() else {
        eprintln!("error: the deployment has no actor of kind `planner`");
        return EXIT_CONFIG;
    };
    let prepared = match prepare(registry, &deployment, opts.host.as_deref()) {
        Ok(p) => p,
        Err(e) => return report_error(&e),
    };
    // The site as prepared knows what the vehicle can do; the console's planner checks
    // against the same.
    let deployment = prepared.deployment.clone();
    let clock = prepared.clock.clone();
    let planner = match Planner::from_config(
        &deployment.actor_section(entry),
        deployment.site.clone(),
        registry,
        &deployment,
        &clock,
    ) {
        Ok(p) => p,
        Err(e) => return report_error(&e),
    };
    let record =
        match crate::mission::recording_plan(&deployment, &prepared, None, opts.host.as_deref()) {
            Ok(r) => r,
            Err(e) => return report_error(&e),
        };
    let bridge_plan = match &opts.host {
        Some(h) => match BridgePlan::for_host(&deployment, &prepared.graph, h) {
            Ok(p) => p,
            Err(e) => return report_error(&e),
        },
        None => None,
    };
    // Zenoh needs a multi-thread runtime.
    let runtime = match deployment.build_tokio_for(bridge_plan.is_some()) {
        Ok(rt) => rt,
        Err(e) => return report_error(&e),
    };
    let deadline = std::time::Duration::from_secs_f64(deployment.runtime.shutdown_deadline_s);
    runtime.block_on(async move {
        let bus = Bus::new();
        let taps = (
            bus.subscribe(&MISSION_STATUS),
            bus.subscribe(&MISSION_SUMMARY),
            bus.subscribe(&MISSION_REPORT),
            bus.subscribe(&NAV_STATE),
            bus.publisher(&MISSION_PLAN),
            bus.publisher(&MISSION_CONTROL),
        );
        let (Ok(mut statuses), Ok(mut summaries), Ok(mut reports), Ok(nav), Ok(plans), Ok(orders)) = taps
        else {
            eprintln!("error: cannot attach the console to the bus");
            return EXIT_CONFIG;
        };
        let mut nav = nav.sampling();
        // `[record]`: the whole session, from before the actors start.
        let recorder = match record.map(|r| r.start(&bus, &clock, &deployment.site)).transpose() {
            Ok(r) => r,
            Err(e) => return report_error(&e),
        };
        if let Some(r) = &recorder {
            println!("recording to {}", r.path().display());
        }
        let bridge = match bridge_plan {
            Some(plan) => {
                println!("waiting for the other hosts ...");
                match Bridge::start(plan, &bus, &clock, true).await {
                    Ok(b) => Some(b),
                    Err(e) => return report_error(&e),
                }
            }
            None => None,
        };
        let announce = bridge.as_ref().map(|b| Box::pin(b.announcer().announce()) as _);
        let supervisor = Supervisor::start_with(prepared, &bus, announce);
        let (tx, mut lines) = tokio::sync::mpsc::unbounded_channel::<String>();
        std::thread::spawn(move || {
            for line in std::io::stdin().lock().lines() {
                let Ok(line) = line else { break };
                if tx.send(line).is_err() {
                    break;
                }
            }
        });
        println!("AquaChat console: deployment `{}`. `help` for help.", deployment.info.name);
        prompt();
        let mut history: Vec<String> = Vec::new();
        let mut proposed: Option<Plan> = None;
        let mut status: Option<MissionStatus> = None;
        let mut vehicle: Option<NavState> = None;
        let mut next_id = 1u64;
        // Progress times are shown from the start of the session.
        let t0 = clock.now_s();
        let signal = shutdown_signal();
        tokio::pin!(signal);
        loop {
            tokio::select! {
                biased;
                _ = &mut signal => break,
                line = lines.recv() => {
                    let Some(line) = line else { break };
                    let line = line.trim().to_string();
                    if let Some(n) = nav.try_latest() {
                        vehicle = Some(n);
                    }
                    if let Some(plan) = proposed.take() {
                        let answer = Answer::of(&line);
                        match answer {
                            Answer::Yes => {
                                println!("flying plan {}.", plan.id);
                                plans.publish(plan);
                            }
                            Answer::No => println!("plan dropped."),
                            // Anything else drops it too; a command is planned afresh below.
                            Answer::Other => println!("plan dropped."),
                        }
                        if answer != Answer::Other {
                            prompt();
                            continue;
                        }
                    }
                    match line.as_str() {
                        "" => {}
                        "quit" | "exit" => break,
                        "help" => println!("{HELP}"),
                        "history" => {
                            for (i, h) in history.iter().enumerate() {
                                println!("{:3}  {h}", i + 1);
                            }
                        }
                        "status" => print_status(status.as_ref(), vehicle.as_ref()),
                        "abort" | "stop" => {
                            orders.publish(MissionControl {
                                stamp_s: clock.now_s(),
                                order: ControlOrder::Abort { reason: "from the console".into() },
                            });
                            println!("abort sent.");
                        }
                        "surface now" => {
                            orders.publish(MissionControl {
                                stamp_s: clock.now_s(),
                                order: ControlOrder::Surface { reason: "from the console".into() },
                            });
                            println!("surface sent: the vehicle goes up now.");
                        }
                        "resume" => {
                            orders.publish(MissionControl {
                                stamp_s: clock.now_s(),
                                order: ControlOrder::Resume,
                            });
                            println!("resume sent: the stopped mission goes on from its first action not done.");
                        }
                        command => {
                            history.push(command.to_string());
                            // After the vehicle's last plan: a console restarted on topside
                            // must not reuse an id the vehicle already knows.
                            if let Some(s) = &status {
                                next_id = next_id.max(s.plan_id + 1);
                            }
                            let state = PlanState { vehicle, mission: None };
                            match planner.plan(command, next_id, state).await {
                                Ok(plan) => {
                                    next_id += 1;
                                    print_plan(&plan, true);
                                    print!("fly this plan? [y/N] ");
                                    let _ = std::io::stdout().flush();
                                    proposed = Some(plan);
                                    continue;
                                }
                                Err(PlanFailure::Unsure(unsure)) => {
                                    println!("{}.", unsure.reason);
                                    print!("{} ", unsure.question);
                                    let _ = std::io::stdout().flush();
                                    proposed = Some(confirmed(unsure.reading, next_id));
                                    next_id += 1;
                                    continue;
                                }
                                Err(e) => println!("rejected: {e}"),
                            }
                        }
                    }
                    prompt();
                }
                s = statuses.recv() => {
                    let Some(s) = s else { break };
                    print_progress(status.as_ref(), &s, t0);
                    status = Some(s);
                }
                r = reports.recv() => {
                    let Some(r) = r else { break };
                    println!("\nreport: {}", r.text);
                }
                s = summaries.recv() => {
                    let Some(s) = s else { break };
                    if s.status != SummaryStatus::Rejected {
                        println!(
                            "\nmission {:?} after {:.1} s{}",
                            s.status,
                            s.sim_time_s,
                            s.reason.map(|r| format!(": {r}")).unwrap_or_default()
                        );
                        prompt();
                    }
                }
            }
        }
        let report = supervisor.shutdown("operator left", deadline).await;
        if let Some(b) = bridge {
            b.close().await;
        }
        match recorder.map(aquachat_record::Recorder::close) {
            Some(Ok(r)) => println!(
                "recorded {} messages to {} ({:.1} MB)",
                r.messages,
                r.path.display(),
                r.bytes as f64 / 1e6
            ),
            Some(Err(e)) => eprintln!("error: {e}"),
            None => {}
        }
        if !report.aborted.is_empty() {
            eprintln!("aborted at the deadline: {}", report.aborted.join(", "));
        }
        0
    })
}

fn prompt() {
    print!("> ");
    let _ = std::io::stdout().flush();
}

fn print_progress(old: Option<&MissionStatus>, new: &MissionStatus, t0: f64) {
    for a in &new.actions {
        let was = old
            .filter(|o| o.plan_id == new.plan_id)
            .and_then(|o| o.actions.get(a.index))
            .map(|o| o.state);
        if was == Some(a.state) || a.state == ActionState::Pending {
            continue;
        }
        let t = a.finished_s.or(a.started_s).unwrap_or(new.stamp_s) - t0;
        println!("\n[{t:8.1} s] {}. {} {:?}", a.index + 1, a.action, a.state);
    }
}

fn print_status(status: Option<&MissionStatus>, vehicle: Option<&NavState>) {
    match vehicle {
        Some(n) => println!(
            "vehicle at ({:.1}, {:.1}) depth {:.1} m, heading {:.0} deg",
            n.position.x,
            n.position.y,
            n.position.z,
            n.attitude.yaw.to_degrees().rem_euclid(360.0)
        ),
        None => println!("no navigation yet"),
    }
    match status {
        None => println!("no mission yet"),
        Some(s) => {
            println!("plan {}: {:?}", s.plan_id, s.state);
            for a in &s.actions {
                println!("  {}. {:<8} {:?}", a.index + 1, a.action, a.state);
            }
        }
    }
}
