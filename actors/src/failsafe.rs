//! The link failsafe: on the vehicle's computer, it keeps the vehicle safe when topside goes
//! away. When a watched host has been unreachable for `hold_after_s` it takes the vehicle
//! and holds position; `surface_after_s` later it surfaces. Its goals rank above the mission
//! and the operator's orders (the controller's arbiter), so the mission in flight is stopped
//! and no plan can start while it holds. It needs nothing from topside to do so, and when
//! topside comes back it gives the vehicle back and changes nothing else: the operator
//! decides (resume, re-plan, abort). Every transition is a `system/events` safety event and a
//! log line.
//!
//! ```toml
//! [actors]
//! failsafe = { kind = "failsafe", host = "vehicle" }
//!
//! [failsafe]
//! watch = ["topside"]
//! hold_after_s = 0.0      # after the link is declared lost (Zenoh's lease, `lease_ms`)
//! surface_after_s = 30.0  # of holding, before surfacing
//! ```

use std::collections::BTreeMap;
use std::time::Duration;

use aquachat_runtime::msg::{
    ControlGoal, GoalKind, GoalSource, LinkEvent, MissionState, SystemEvent, SystemEventKind,
};
use aquachat_runtime::topics::{CONTROL_GOAL, MISSION_STATUS, SYSTEM_EVENTS, SYSTEM_LINK};
use aquachat_runtime::{Actor, ActorError, ActorInit, ConfigError, Context, Ports, async_trait};
use serde::Deserialize;

/// The registered kind.
pub const KIND: &str = "failsafe";
/// What it does, for `aquachat check`.
pub const ABOUT: &str = "holds, then surfaces, the vehicle when the link to topside is lost";

/// `[failsafe]`.
#[derive(Debug, Clone, PartialEq, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct FailsafeConfig {
    /// Hosts whose loss makes the vehicle safe.
    #[serde(default = "default_watch")]
    pub watch: Vec<String>,
    /// How long a watched host may stay lost before the mission stops, s.
    #[serde(default)]
    pub hold_after_s: f64,
    /// How long to hold before surfacing, s.
    #[serde(default = "default_surface_after")]
    pub surface_after_s: f64,
    /// How often the timers are checked, Hz.
    #[serde(default = "default_check_hz")]
    pub check_hz: f64,
}

fn default_watch() -> Vec<String> {
    vec!["topside".into()]
}

fn default_surface_after() -> f64 {
    30.0
}

fn default_check_hz() -> f64 {
    20.0
}

/// What the failsafe wants done.
#[derive(Debug, Clone, PartialEq)]
pub enum Response {
    /// Take the vehicle (the mission stops) and keep station.
    Hold,
    /// Rise to the surface.
    Surface,
    /// Give the vehicle back: it goes on doing what it was last asked.
    Release,
    /// Tell the operator and the log.
    Notice(String),
}

/// Where the failsafe is.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Phase {
    /// Every watched host is there (or has never been: nothing was asked of the vehicle).
    Linked,
    /// A watched host went away at `since`; waiting `hold_after_s`.
    Lost {
        /// When.
        since: f64,
    },
    /// Mission stopped, holding.
    Holding {
        /// When the link was lost.
        since: f64,
    },
    /// Surfacing (or surfaced).
    Surfacing,
}

/// The failsafe's logic, apart from the actor: link states, mission starts and time in,
/// responses out.
#[derive(Debug, Clone)]
pub struct Failsafe {
    cfg: FailsafeConfig,
    /// Watched hosts not reachable now, and since when.
    lost: BTreeMap<String, f64>,
    phase: Phase,
    /// The failsafe surfaced the vehicle and no mission has started since: a new loss
    /// surfaces at once, so a flapping link cannot keep the vehicle down.
    surfaced: bool,
    /// The last plan seen running.
    plan: Option<u64>,
}

impl Failsafe {
    /// A failsafe that has heard nothing yet (a deployment in one process never speaks of
    /// links, and the failsafe then never acts).
    pub fn new(cfg: FailsafeConfig) -> Self {
        Self {
            cfg,
            lost: BTreeMap::new(),
            phase: Phase::Linked,
            surfaced: false,
            plan: None,
        }
    }

    /// The current phase.
    pub fn phase(&self) -> Phase {
        self.phase
    }

    /// The link as it stands: `down` is every other host not reachable now (a bridge says so
    /// as it starts, so a host that never comes counts as lost).
    pub fn on_link(&mut self, down: &[String], now: f64) -> Vec<Response> {
        let down: Vec<&String> = self.cfg.watch.iter().filter(|w| down.contains(w)).collect();
        let mut back_after = None;
        self.lost.retain(|host, since| {
            let still = down.contains(&host);
            if !still {
                back_after = Some((host.clone(), now - *since));
            }
            still
        });
        let mut newly = Vec::new();
        for host in down {
            if !self.lost.contains_key(host) {
                self.lost.insert(host.clone(), now);
                newly.push(host.clone());
            }
        }
        let mut out = Vec::new();
        if self.lost.is_empty() {
            if let (Some((peer, after)), false) = (back_after, self.phase == Phase::Linked) {
                // What the failsafe asked, not what became of it: it does not see the vehicle.
                let state = match self.phase {
                    Phase::Lost { .. } => "the failsafe had not acted",
                    Phase::Holding { .. } => "the failsafe had ordered the vehicle to hold",
                    Phase::Surfacing => "the failsafe had ordered the vehicle to surface",
                    Phase::Linked => "",
                };
                if matches!(self.phase, Phase::Holding { .. } | Phase::Surfacing) {
                    out.push(Response::Release);
                }
                out.push(Response::Notice(format!(
                    "link to {peer} back after {after:.1} s; {state}; resume, re-plan or abort from {peer}"
                )));
            }
            self.phase = Phase::Linked;
            return out;
        }
        if self.phase == Phase::Linked {
            let who = newly.join(", ");
            if self.surfaced {
                self.phase = Phase::Surfacing;
                out.push(Response::Hold);
                out.push(Response::Surface);
                out.push(Response::Notice(format!(
                    "link to {who} lost again before a new mission: the vehicle is ordered to surface at once"
                )));
                return out;
            }
            self.phase = Phase::Lost { since: now };
            out.push(Response::Notice(format!(
                "link to {who} lost; the vehicle will be ordered to hold in {:.1} s unless it returns",
                self.cfg.hold_after_s
            )));
        }
        out.extend(self.on_tick(now));
        out
    }

    /// The mission's state: a new plan that tries to run while the failsafe holds the
    /// vehicle (sent by some other Zenoh client) flies nothing, since the arbiter refuses
    /// its goals, and is reported; one started with the link up means the operator is in
    /// charge again.
    pub fn on_mission(&mut self, plan: u64, running: bool) -> Vec<Response> {
        if !running || self.plan == Some(plan) {
            return Vec::new();
        }
        self.plan = Some(plan);
        match self.phase {
            Phase::Linked => {
                self.surfaced = false;
                Vec::new()
            }
            Phase::Lost { .. } => Vec::new(),
            Phase::Holding { .. } | Phase::Surfacing => vec![Response::Notice(format!(
                "plan {plan} came while the link is lost: the failsafe keeps the vehicle, the plan flies nothing"
            ))],
        }
    }

    /// Why the failsafe holds the vehicle, in words.
    pub fn reason(&self) -> String {
        let hosts: Vec<&str> = self.lost.keys().map(String::as_str).collect();
        if hosts.is_empty() {
            "link lost".to_string()
        } else {
            format!("link to {} lost", hosts.join(", "))
        }
    }

    /// Time passes.
    pub fn on_tick(&mut self, now: f64) -> Vec<Response> {
        let mut out = Vec::new();
        if let Phase::Lost { since } = self.phase
            && now - since >= self.cfg.hold_after_s
        {
            self.phase = Phase::Holding { since };
            out.push(Response::Hold);
            out.push(Response::Notice(format!(
                "link lost for {:.1} s: the vehicle is ordered to hold, which stops any mission; surfacing will be ordered in {:.1} s",
                now - since,
                self.cfg.surface_after_s
            )));
        }
        if let Phase::Holding { since } = self.phase
            && now - since >= self.cfg.hold_after_s + self.cfg.surface_after_s
        {
            self.phase = Phase::Surfacing;
            self.surfaced = true;
            out.push(Response::Surface);
            out.push(Response::Notice(format!(
                "link lost for {:.1} s: the vehicle is ordered to surface",
                now - since
            )));
        }
        out
    }
}

/// The failsafe actor.
pub struct FailsafeActor {
    host: String,
    logic: Failsafe,
}

impl FailsafeActor {
    /// Registry factory: reads `[failsafe]`.
    pub fn factory(init: &ActorInit<'_>) -> Result<Box<dyn Actor>, ConfigError> {
        let cfg: FailsafeConfig = init.config.extract()?;
        if cfg.hold_after_s < 0.0 || !cfg.hold_after_s.is_finite() {
            return Err(init
                .config
                .error("hold_after_s", "must be zero or more seconds"));
        }
        init.config
            .positive("surface_after_s", cfg.surface_after_s)?;
        if !(1.0..=1000.0).contains(&cfg.check_hz) {
            return Err(init
                .config
                .error("check_hz", "must be between 1 and 1000 Hz"));
        }
        if !(cfg.hold_after_s <= 3600.0 && cfg.surface_after_s <= 3600.0) {
            return Err(init.config.error(
                "surface_after_s",
                "`hold_after_s` and `surface_after_s` are at most an hour: a failsafe must act",
            ));
        }
        if cfg.watch.is_empty() {
            return Err(init
                .config
                .error("watch", "names no host: the failsafe would never act"));
        }
        let hosts = init.deployment.hosts();
        for w in &cfg.watch {
            if !hosts.contains(w) {
                return Err(init.config.error(
                    "watch",
                    format!("no actor runs on host `{w}`; hosts: {}", hosts.join(", ")),
                ));
            }
        }
        let host = init
            .deployment
            .actors
            .iter()
            .find(|a| a.name == init.name)
            .map(|a| a.spec.host.clone())
            .unwrap_or_default();
        Ok(Box::new(FailsafeActor {
            host,
            logic: Failsafe::new(cfg),
        }))
    }
}

#[async_trait]
impl Actor for FailsafeActor {
    fn ports(&self) -> Ports {
        Ports::new()
            .input(&SYSTEM_LINK)
            .optional_input(&MISSION_STATUS)
            .output(&CONTROL_GOAL)
            .output(&SYSTEM_EVENTS)
    }

    async fn run(&mut self, ctx: &Context) -> Result<(), ActorError> {
        let mut links = ctx.subscribe(&SYSTEM_LINK)?;
        let mut statuses = ctx.subscribe(&MISSION_STATUS)?;
        let goals = ctx.publisher(&CONTROL_GOAL)?;
        let events = ctx.publisher(&SYSTEM_EVENTS)?;
        let mut tick = ctx.interval(Duration::from_secs_f64(1.0 / self.logic.cfg.check_hz));
        let mut next_goal = 1;
        loop {
            let responses = tokio::select! {
                biased;
                link = links.recv() => {
                    let Some(LinkEvent { down, .. }) = link else { break };
                    self.logic.on_link(&down, ctx.now_s())
                }
                st = statuses.recv() => {
                    let Some(st) = st else { break };
                    self.logic.on_mission(st.plan_id, st.state == MissionState::Running)
                }
                t = tick.tick() => {
                    let Some(now) = t else { break };
                    self.logic.on_tick(now)
                }
            };
            let now = ctx.now_s();
            for r in responses {
                let kind = match r {
                    Response::Hold => GoalKind::Hold { duration_s: None },
                    Response::Surface => GoalKind::Surface,
                    Response::Release => GoalKind::Release,
                    Response::Notice(message) => {
                        tracing::warn!(host = %self.host, "{message}");
                        events.publish(SystemEvent {
                            stamp_s: now,
                            kind: SystemEventKind::Safety {
                                host: self.host.clone(),
                                message,
                            },
                        });
                        continue;
                    }
                };
                goals.publish(ControlGoal {
                    stamp_s: now,
                    id: next_goal,
                    source: GoalSource::LinkFailsafe,
                    kind,
                    reason: Some(self.logic.reason()),
                });
                next_goal += 1;
            }
        }
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn cfg() -> FailsafeConfig {
        FailsafeConfig {
            watch: vec!["topside".into()],
            hold_after_s: 0.5,
            surface_after_s: 10.0,
            check_hz: 20.0,
        }
    }

    fn acts(r: &[Response]) -> Vec<&Response> {
        r.iter()
            .filter(|r| !matches!(r, Response::Notice(_)))
            .collect()
    }

    fn down(hosts: &[&str]) -> Vec<String> {
        hosts.iter().map(|h| h.to_string()).collect()
    }

    #[test]
    fn holds_after_the_delay_then_surfaces_after_the_grace() {
        let mut f = Failsafe::new(cfg());
        assert!(acts(&f.on_link(&down(&[]), 0.0)).is_empty(), "linked");
        assert!(acts(&f.on_link(&down(&["topside"]), 100.0)).is_empty());
        assert!(acts(&f.on_tick(100.4)).is_empty());
        assert_eq!(acts(&f.on_tick(100.5)), vec![&Response::Hold]);
        assert!(acts(&f.on_tick(110.0)).is_empty());
        assert_eq!(acts(&f.on_tick(110.5)), vec![&Response::Surface]);
        assert!(f.on_tick(200.0).is_empty(), "surfacing is said once");
        let back = f.on_link(&down(&[]), 300.0);
        assert!(
            matches!(&back[..], [Response::Release, Response::Notice(m)] if m.contains("ordered the vehicle to surface")),
            "{back:?}"
        );
        assert_eq!(f.phase(), Phase::Linked);
    }

    #[test]
    fn a_host_that_never_comes_counts_as_lost() {
        let mut f = Failsafe::new(cfg());
        // What a bridge says as it starts: nobody reachable yet.
        f.on_link(&down(&["topside"]), 0.0);
        assert_eq!(acts(&f.on_tick(0.5)), vec![&Response::Hold]);
        assert_eq!(acts(&f.on_tick(10.5)), vec![&Response::Surface]);
    }

    #[test]
    fn a_short_drop_changes_nothing() {
        let mut f = Failsafe::new(cfg());
        f.on_link(&down(&["topside"]), 0.0);
        let back = f.on_link(&down(&[]), 0.2);
        assert!(matches!(&back[..], [Response::Notice(m)] if m.contains("had not acted")));
        assert!(f.on_tick(5.0).is_empty());
    }

    #[test]
    fn zero_delay_holds_at_once_and_other_hosts_do_not_count() {
        let mut f = Failsafe::new(FailsafeConfig {
            hold_after_s: 0.0,
            ..cfg()
        });
        assert!(f.on_link(&down(&["logger"]), 1.0).is_empty());
        assert_eq!(
            acts(&f.on_link(&down(&["logger", "topside"]), 1.0)),
            vec![&Response::Hold]
        );
        assert!(
            f.on_link(&down(&["topside"]), 1.5).is_empty(),
            "a repeated loss is one loss"
        );
    }

    #[test]
    fn a_host_that_comes_back_and_goes_again_restarts_the_timers() {
        let mut f = Failsafe::new(cfg());
        f.on_link(&down(&["topside"]), 0.0);
        f.on_tick(1.0);
        f.on_link(&down(&[]), 2.0);
        f.on_link(&down(&["topside"]), 20.0);
        assert!(acts(&f.on_tick(20.4)).is_empty());
        assert_eq!(acts(&f.on_tick(20.6)), vec![&Response::Hold]);
    }

    #[test]
    fn a_flapping_link_cannot_keep_a_surfaced_vehicle_down() {
        let mut f = Failsafe::new(cfg());
        f.on_link(&down(&["topside"]), 0.0);
        f.on_tick(0.5);
        f.on_tick(10.5);
        f.on_link(&down(&[]), 11.0);
        // Lost again before any new mission: up it goes, no hold first.
        assert_eq!(
            acts(&f.on_link(&down(&["topside"]), 12.0)),
            vec![&Response::Hold, &Response::Surface]
        );
        // A mission the operator starts with the link up puts the normal timers back.
        f.on_link(&down(&[]), 13.0);
        assert!(f.on_mission(5, true).is_empty());
        assert!(acts(&f.on_link(&down(&["topside"]), 14.0)).is_empty());
        assert_eq!(acts(&f.on_tick(14.5)), vec![&Response::Hold]);
    }

    #[test]
    fn a_plan_that_comes_while_the_failsafe_holds_is_reported_and_changes_nothing() {
        let mut f = Failsafe::new(cfg());
        assert!(
            f.on_mission(1, true).is_empty(),
            "with the link up, a plan is the operator's"
        );
        f.on_link(&down(&["topside"]), 0.0);
        assert_eq!(acts(&f.on_tick(0.5)), vec![&Response::Hold]);
        assert_eq!(f.reason(), "link to topside lost");
        assert!(
            f.on_mission(1, true).is_empty(),
            "the same plan: stopped already"
        );
        // The arbiter refuses its goals; the failsafe keeps what it holds.
        let said = f.on_mission(2, true);
        assert!(acts(&said).is_empty(), "{said:?}");
        assert!(
            matches!(&said[..], [Response::Notice(m)] if m.contains("plan 2")),
            "{said:?}"
        );
        assert_eq!(acts(&f.on_tick(10.5)), vec![&Response::Surface]);
    }

    #[test]
    fn the_vehicle_is_given_back_only_after_the_failsafe_took_it() {
        let mut f = Failsafe::new(cfg());
        f.on_link(&down(&["topside"]), 0.0);
        assert!(
            acts(&f.on_link(&down(&[]), 0.2)).is_empty(),
            "back before the hold: nothing was taken"
        );
        f.on_link(&down(&["topside"]), 1.0);
        f.on_tick(1.5);
        assert_eq!(acts(&f.on_link(&down(&[]), 2.0)), vec![&Response::Release]);
    }
}
