//! Clocks: `wall` for hardware (optionally scaled), `sim` for lockstep simulation.
//!
//! Actors never read the system time or call `tokio::time` themselves: they ask their
//! [`Context`](crate::Context) for `now_s`, `sleep` and `interval`, so the same actor code runs
//! against hardware in real time and in simulation as fast as the CPU allows.
//!
//! The sim clock does not use tokio's paused time, which jumps ahead whenever every task waits,
//! including a task that waits on a socket (an LLM request would time out at once). Instead
//! the deployment owns a [`SimScheduler`]: actors take turns, one at a time, and virtual time
//! moves to the next timer only when every actor waits on its clock or its subscriptions.
//! An actor waiting on anything else (HTTP, a serial port) holds time still until it is done.
//! One actor at a time, in a fixed order, is also what makes a run repeat bit for bit.

mod sim;

use std::future::Future;
use std::pin::Pin;
use std::sync::Arc;
use std::task::{Context as TaskContext, Poll};
use std::time::{Duration, Instant, SystemTime, UNIX_EPOCH};

pub use sim::{Gated, SimScheduler};

pub(crate) use sim::mark_context_wait;
pub(crate) use sim::note_context_poll as note_poll;
pub(crate) use sim::note_context_ready as note_ready;
pub(crate) use sim::note_context_wait as note_wait;
#[cfg(test)]
pub(crate) use sim::take_context_wait;

/// The deployment's clock. Cheap to clone; every clone shows the same time.
#[derive(Clone)]
pub enum Clock {
    /// Real time, optionally sped up by `factor` (a simulated vehicle can then run faster than
    /// real time against actors that think in wall time).
    Wall(WallClock),
    /// Lockstep virtual time starting at 0.
    Sim(Arc<SimScheduler>),
}

/// Real time, scaled by a factor.
#[derive(Clone, Debug)]
pub struct WallClock {
    factor: f64,
    origin: Instant,
    origin_unix_s: f64,
}

impl Clock {
    /// Real time at `factor` times its normal speed (1.0 for hardware).
    pub fn wall(factor: f64) -> Self {
        let factor = if factor > 0.0 { factor } else { 1.0 };
        let unix_s = SystemTime::now()
            .duration_since(UNIX_EPOCH)
            .map(|d| d.as_secs_f64())
            .unwrap_or(0.0);
        // Scaled from the Unix epoch, not from this process's start: every host of a split
        // deployment, started whenever, then reads the same time.
        Clock::Wall(WallClock {
            factor,
            origin: Instant::now(),
            origin_unix_s: unix_s * factor,
        })
    }

    /// A fresh lockstep simulation clock at t = 0.
    pub fn sim() -> Self {
        Clock::Sim(SimScheduler::create())
    }

    /// True for the lockstep simulation clock.
    pub fn is_sim(&self) -> bool {
        matches!(self, Clock::Sim(_))
    }

    /// Current time in seconds: Unix time for `wall` (Unix time times `factor` when scaled,
    /// the same on every host), seconds since start for `sim`.
    pub fn now_s(&self) -> f64 {
        match self {
            Clock::Wall(w) => w.origin_unix_s + w.origin.elapsed().as_secs_f64() * w.factor,
            Clock::Sim(s) => s.now_ns() as f64 * 1e-9,
        }
    }

    /// Waits `d` of this clock's time.
    pub fn sleep(&self, d: Duration) -> Sleep {
        match self {
            Clock::Wall(w) => Sleep::Wall(Box::pin(tokio::time::sleep(d.div_f64(w.factor)))),
            Clock::Sim(s) => Sleep::Sim(s.sleep_until(s.now_ns().saturating_add(nanos(d)))),
        }
    }

    /// Waits until this clock shows `t_s` (see [`Clock::now_s`]).
    pub fn sleep_until(&self, t_s: f64) -> Sleep {
        let d = (t_s - self.now_s()).max(0.0);
        match self {
            Clock::Wall(_) => self.sleep(Duration::from_secs_f64(d)),
            Clock::Sim(s) => Sleep::Sim(s.sleep_until((t_s.max(0.0) * 1e9).round() as u64)),
        }
    }

    /// Ticks every `period`, starting one period from now. Late ticks are skipped, not bunched.
    pub fn interval(&self, period: Duration) -> Interval {
        let period_s = period.as_secs_f64().max(1e-9);
        let inner = match self {
            Clock::Wall(w) => {
                // One tokio interval, reset in place each tick: no timer is made per tick.
                let real = Duration::from_secs_f64(period_s / w.factor);
                let mut i = tokio::time::interval_at(tokio::time::Instant::now() + real, real);
                i.set_missed_tick_behavior(tokio::time::MissedTickBehavior::Skip);
                Ticks::Wall(i)
            }
            Clock::Sim(_) => Ticks::Sim {
                start_s: self.now_s(),
                k: 1,
                sleep: None,
            },
        };
        Interval {
            clock: self.clone(),
            period_s,
            inner,
        }
    }

    /// How much faster than real time this clock runs, if it is tied to real time at all.
    pub fn factor(&self) -> Option<f64> {
        match self {
            Clock::Wall(w) => Some(w.factor),
            Clock::Sim(_) => None,
        }
    }
}

fn nanos(d: Duration) -> u64 {
    u64::try_from(d.as_nanos()).unwrap_or(u64::MAX)
}

/// A wait on a [`Clock`].
pub enum Sleep {
    #[doc(hidden)]
    Wall(Pin<Box<tokio::time::Sleep>>),
    #[doc(hidden)]
    Sim(sim::SimSleep),
}

impl Future for Sleep {
    type Output = ();

    fn poll(self: Pin<&mut Self>, cx: &mut TaskContext<'_>) -> Poll<()> {
        let poll = match self.get_mut() {
            Sleep::Wall(s) => s.as_mut().poll(cx),
            Sleep::Sim(s) => Pin::new(s).poll(cx),
        };
        sim::note_context_poll(&poll);
        poll
    }
}

/// Periodic ticks on a [`Clock`], without drift: tick `k` is due at `start + k * period`
/// (computed, not accumulated, so rounding never builds up). Late ticks are skipped.
pub struct Interval {
    clock: Clock,
    period_s: f64,
    inner: Ticks,
}

enum Ticks {
    Wall(tokio::time::Interval),
    Sim {
        start_s: f64,
        k: u64,
        /// The wait for tick `k`, kept across polls.
        sleep: Option<Sleep>,
    },
}

impl Interval {
    /// Waits for the next tick and returns the clock time it fired at.
    pub async fn tick(&mut self) -> f64 {
        std::future::poll_fn(|cx| self.poll_tick(cx)).await
    }

    /// Polls for the next tick: ready with the clock time it fired at. For hand-written
    /// futures, such as a [`Ticker`](crate::context::Ticker) that also watches for shutdown
    /// without a layer of future between.
    pub fn poll_tick(&mut self, cx: &mut TaskContext<'_>) -> Poll<f64> {
        match &mut self.inner {
            // No scheduler to tell under the wall clock: a bare tokio tick.
            Ticks::Wall(i) => {
                std::task::ready!(i.poll_tick(cx));
            }
            Ticks::Sim { start_s, k, sleep } => {
                let due = *start_s + *k as f64 * self.period_s;
                let wait = sleep.get_or_insert_with(|| self.clock.sleep_until(due));
                std::task::ready!(Pin::new(wait).poll(cx));
                *sleep = None;
                let now = self.clock.now_s();
                *k += 1;
                if *start_s + *k as f64 * self.period_s <= now {
                    // Behind (an actor held time still): skip the missed ticks.
                    *k = ((now - *start_s) / self.period_s).floor() as u64 + 1;
                }
            }
        }
        Poll::Ready(self.clock.now_s())
    }

    /// The tick period in seconds.
    pub fn period_s(&self) -> f64 {
        self.period_s
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[tokio::test]
    async fn scaled_wall_clock_runs_faster() {
        let clock = Clock::wall(100.0);
        let t0 = clock.now_s();
        let started = Instant::now();
        clock.sleep(Duration::from_secs(1)).await;
        assert!(clock.now_s() - t0 >= 1.0);
        assert!(started.elapsed() < Duration::from_millis(900));
    }
}
