//! The supervisor: runs each actor in its own task, catches failures and panics, restarts by
//! policy, reports on `system/events`, and shuts down in order against a deadline.

use std::panic::AssertUnwindSafe;
use std::sync::Arc;
use std::sync::atomic::{AtomicUsize, Ordering};
use std::time::Duration;

use futures::FutureExt;
use tokio::sync::Notify;
use tokio::task::JoinHandle;

use crate::bus::{Bus, Publisher};
use crate::clock::{Clock, mark_context_wait};
use crate::context::{Context, ContextParts};
use crate::deployment::RestartPolicy;
use crate::launch::{Prepared, PreparedActor};
use crate::msg::{SystemEvent, SystemEventKind};
use crate::registry::ActorInit;
use crate::stop::Stop;
use crate::topics::SYSTEM_EVENTS;

/// Running actors.
pub struct Supervisor {
    tasks: Vec<(String, JoinHandle<()>)>,
    shutdown: Arc<Stop>,
    events: Publisher<SystemEvent>,
    clock: Clock,
}

/// What a shutdown left behind.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct ShutdownReport {
    /// Actors that did not stop by the deadline and were aborted.
    pub aborted: Vec<String>,
}

impl Supervisor {
    /// Starts every actor of `prepared` on the current tokio runtime, on its clock.
    pub fn start(prepared: Prepared, bus: &Bus) -> Self {
        Self::start_with(prepared, bus, None)
    }

    /// The same, running `before_run` after every actor has started (made its
    /// subscriptions) and before any runs: what a bridge needs to announce its host at the
    /// one moment when nothing sent to this host is missed and nothing was sent from it yet.
    pub fn start_with(
        prepared: Prepared,
        bus: &Bus,
        before_run: Option<std::pin::Pin<Box<dyn Future<Output = ()> + Send>>>,
    ) -> Self {
        let clock = &prepared.clock.clone();
        let shutdown = Stop::new(clock);
        let events = match bus.publisher(&SYSTEM_EVENTS) {
            Ok(p) => p,
            Err(e) => unreachable!("system/events is the runtime's own topic: {e}"),
        };
        let shared = Arc::new(Shared {
            registry: prepared.registry,
            deployment: prepared.deployment,
            started: StartGate::new(prepared.actors.len() + usize::from(before_run.is_some())),
        });
        if let Some(hook) = before_run {
            let shared = shared.clone();
            tokio::spawn(async move {
                shared.started.all_but_one_in().await;
                hook.await;
                shared.started.arrive();
            });
        }
        let mut tasks = Vec::new();
        for actor in prepared.actors {
            let name = actor.name.clone();
            let job = supervise(
                actor,
                shared.clone(),
                bus.clone(),
                clock.clone(),
                shutdown.clone(),
                events.clone(),
            );
            let job =
                tracing::Instrument::instrument(job, tracing::info_span!("actor", actor = %name));
            let handle = match clock {
                Clock::Sim(sched) => tokio::spawn(sched.gate(job)),
                Clock::Wall(_) => tokio::spawn(job),
            };
            tasks.push((name, handle));
        }
        Self {
            tasks,
            shutdown,
            events,
            clock: clock.clone(),
        }
    }

    /// Given when shutdown begins; hand it to whatever must stop with the actors.
    pub fn stop_signal(&self) -> Arc<Stop> {
        self.shutdown.clone()
    }

    /// True when every actor has ended.
    pub fn all_finished(&self) -> bool {
        self.tasks.iter().all(|(_, h)| h.is_finished())
    }

    /// Asks every actor to stop, waits up to `deadline` of real time, aborts the rest.
    pub async fn shutdown(mut self, reason: &str, deadline: Duration) -> ShutdownReport {
        tracing::info!(reason, "shutting down");
        self.events.publish(SystemEvent {
            stamp_s: self.clock.now_s(),
            kind: SystemEventKind::ShutdownRequested {
                reason: reason.to_string(),
            },
        });
        self.shutdown.trigger();
        let until = tokio::time::Instant::now() + deadline;
        let mut aborted = Vec::new();
        for (name, handle) in &mut self.tasks {
            if tokio::time::timeout_at(until, &mut *handle).await.is_err() {
                handle.abort();
                aborted.push(name.clone());
            }
        }
        if !aborted.is_empty() {
            tracing::warn!(
                ?aborted,
                "actors did not stop by the deadline and were aborted"
            );
            self.events.publish(SystemEvent {
                stamp_s: self.clock.now_s(),
                kind: SystemEventKind::ActorsAborted {
                    actors: aborted.clone(),
                },
            });
        }
        ShutdownReport { aborted }
    }
}

struct Shared {
    registry: crate::registry::Registry,
    deployment: crate::deployment::Deployment,
    started: StartGate,
}

/// Every actor's first `start` runs before any actor's `run`: subscriptions made in `start`
/// exist before anyone publishes, so no early message is lost.
struct StartGate {
    remaining: AtomicUsize,
    open: Notify,
    /// Told when one arrival is left (the `before_run` hook's).
    last_one: Notify,
}

impl StartGate {
    fn new(actors: usize) -> Self {
        Self {
            remaining: AtomicUsize::new(actors),
            open: Notify::new(),
            last_one: Notify::new(),
        }
    }

    /// Arrives; true if that opened the gate.
    fn arrive(&self) -> bool {
        let before = self.remaining.fetch_sub(1, Ordering::AcqRel);
        if before <= 1 {
            self.open.notify_waiters();
            return true;
        }
        if before == 2 {
            // A stored permit if nobody waits yet: the hook cannot miss it.
            self.last_one.notify_one();
        }
        false
    }

    /// Waits until only one arrival is left.
    async fn all_but_one_in(&self) {
        while self.remaining.load(Ordering::Acquire) > 1 {
            self.last_one.notified().await;
        }
    }

    async fn arrive_and_wait(&self) {
        let opened = self.open.notified();
        tokio::pin!(opened);
        opened.as_mut().enable();
        if self.arrive() {
            return;
        }
        mark_context_wait(opened).await;
    }
}

async fn supervise(
    prepared: PreparedActor,
    shared: Arc<Shared>,
    bus: Bus,
    clock: Clock,
    shutdown: Arc<Stop>,
    events: Publisher<SystemEvent>,
) {
    let PreparedActor {
        name,
        host,
        policy,
        ports,
        actor,
        factory,
        config,
        seed,
        ..
    } = prepared;
    let publish = |kind: SystemEventKind| {
        events.publish(SystemEvent {
            stamp_s: clock.now_s(),
            kind,
        })
    };
    let ctx = Context::new(ContextParts {
        name: name.clone(),
        host,
        bus,
        clock: clock.clone(),
        stop: shutdown,
        ports,
        site: shared.deployment.site.clone(),
        seed,
    });
    let mut actor = actor;
    let mut failures: u32 = 0;
    let mut first = true;
    loop {
        publish(SystemEventKind::ActorStarted {
            actor: name.clone(),
            attempt: failures,
        });
        let started = AssertUnwindSafe(actor.start(&ctx)).catch_unwind().await;
        if std::mem::take(&mut first) {
            // Arrive even after a failed start, or the others would wait forever.
            shared.started.arrive_and_wait().await;
        }
        let outcome = match started {
            Ok(Ok(())) => AssertUnwindSafe(actor.run(&ctx)).catch_unwind().await,
            other => other,
        };
        match AssertUnwindSafe(actor.stop(&ctx)).catch_unwind().await {
            Ok(Ok(())) => {}
            Ok(Err(e)) => tracing::error!(error = %e, "stop hook failed"),
            Err(p) => tracing::error!(panic = %panic_message(&*p), "stop hook panicked"),
        }
        let (error, panicked) = match outcome {
            Ok(Ok(())) => {
                tracing::debug!("finished");
                publish(SystemEventKind::ActorFinished {
                    actor: name.clone(),
                });
                return;
            }
            Ok(Err(e)) => (e.to_string(), false),
            Err(p) => (panic_message(&*p), true),
        };
        failures += 1;
        let delay = match policy {
            _ if ctx.is_shutting_down() => None,
            RestartPolicy::Never => None,
            RestartPolicy::OnFailure {
                max_restarts,
                backoff_s,
                max_backoff_s,
            } => (failures <= max_restarts).then(|| {
                (backoff_s * 2f64.powi(failures.saturating_sub(1) as i32)).min(max_backoff_s)
            }),
        };
        tracing::error!(%error, panicked, restart_in_s = ?delay, "actor failed");
        publish(SystemEventKind::ActorFailed {
            actor: name.clone(),
            error,
            panicked,
            restart_in_s: delay,
        });
        let Some(delay) = delay else {
            if matches!(policy, RestartPolicy::OnFailure { .. }) && !ctx.is_shutting_down() {
                publish(SystemEventKind::ActorGaveUp {
                    actor: name.clone(),
                    failures,
                });
            }
            return;
        };
        if !ctx.sleep(Duration::from_secs_f64(delay.max(0.0))).await {
            return;
        }
        let init = ActorInit {
            name: &name,
            config: config.clone(),
            site: &shared.deployment.site,
            registry: &shared.registry,
            deployment: &shared.deployment,
            clock: &clock,
        };
        actor = match factory(&init) {
            Ok(a) => a,
            Err(e) => {
                tracing::error!(error = %e, "cannot rebuild actor");
                publish(SystemEventKind::ActorGaveUp {
                    actor: name.clone(),
                    failures,
                });
                return;
            }
        };
    }
}

fn panic_message(p: &(dyn std::any::Any + Send)) -> String {
    if let Some(s) = p.downcast_ref::<&str>() {
        (*s).to_string()
    } else if let Some(s) = p.downcast_ref::<String>() {
        s.clone()
    } else {
        "panic with a non-string payload".into()
    }
}

/// Completes on SIGINT (Ctrl-C) or SIGTERM.
pub async fn shutdown_signal() {
    #[cfg(unix)]
    {
        use tokio::signal::unix::{SignalKind, signal};
        match signal(SignalKind::terminate()) {
            Ok(mut term) => {
                tokio::select! {
                    _ = tokio::signal::ctrl_c() => {}
                    _ = term.recv() => {}
                }
            }
            Err(_) => {
                let _ = tokio::signal::ctrl_c().await;
            }
        }
    }
    #[cfg(not(unix))]
    {
        let _ = tokio::signal::ctrl_c().await;
    }
}
