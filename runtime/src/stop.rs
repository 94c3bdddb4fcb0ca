//! The shutdown signal. Every wait an actor makes through its context (a subscription, a tick,
//! a sleep) also ends at shutdown. Waiting on it must cost next to nothing, because it rides
//! along with every message: a waiter is its own flag beside an `AtomicWaker`, in one small
//! allocation, and a wait is a waker check and an atomic load on that one cache line. No
//! lock on the hot path.

use std::future::Future;
use std::pin::Pin;
use std::sync::atomic::{AtomicBool, Ordering};
use std::sync::{Arc, Mutex, Weak};
use std::task::{Context, Poll};

use futures::task::AtomicWaker;

/// Set once, at shutdown; wakes every waiter.
pub struct Stop {
    set: AtomicBool,
    waiters: Mutex<Vec<Weak<Watch>>>,
    /// Whether waits are told to the sim clock's scheduler. Under the wall clock nobody
    /// reads that record, and writing it costs a cache line on every message.
    sim: bool,
}

/// What one waiter looks at: a copy of the signal, so that a wait reads the line it
/// registers its waker on and nothing else.
#[derive(Default)]
struct Watch {
    stopped: AtomicBool,
    waker: AtomicWaker,
}

impl Stop {
    /// A signal not yet given, for actors running on `clock`.
    pub fn new(clock: &crate::clock::Clock) -> Arc<Self> {
        Arc::new(Self {
            set: AtomicBool::new(false),
            waiters: Mutex::default(),
            sim: clock.is_sim(),
        })
    }

    /// Gives the signal and wakes everyone waiting on it.
    pub fn trigger(&self) {
        self.set.store(true, Ordering::Release);
        let waiters = self.waiters.lock().unwrap_or_else(|p| p.into_inner());
        for w in waiters.iter().filter_map(Weak::upgrade) {
            w.stopped.store(true, Ordering::Release);
            w.waker.wake();
        }
    }

    /// True once given.
    pub fn is_set(&self) -> bool {
        self.set.load(Ordering::Acquire)
    }

    /// A handle to wait on the signal from one place (a subscription, a ticker).
    pub fn waiter(&self) -> Waiter {
        let watch = Arc::new(Watch::default());
        let mut waiters = self.waiters.lock().unwrap_or_else(|p| p.into_inner());
        // Read under the lock `trigger` takes after setting the flag: either it finds this
        // waiter in the list, or this waiter finds the flag set.
        watch
            .stopped
            .store(self.set.load(Ordering::Acquire), Ordering::Release);
        if waiters.len() >= 64 && waiters.len().is_power_of_two() {
            waiters.retain(|w| w.strong_count() > 0);
        }
        waiters.push(Arc::downgrade(&watch));
        Waiter {
            watch,
            sim: self.sim,
        }
    }
}

/// One place that waits on a [`Stop`]. Clones share one registration, and only the waker
/// registered last is woken: wait on a waiter (or its clones) from one task at a time.
#[derive(Clone)]
pub struct Waiter {
    watch: Arc<Watch>,
    sim: bool,
}

impl Waiter {
    /// True when stopped; otherwise arranges for `cx` to be woken when it happens. Register
    /// first, then look: a signal given in between is never missed.
    #[inline]
    pub fn poll_stopped(&self, cx: &mut Context<'_>) -> bool {
        self.watch.waker.register(cx.waker());
        self.is_stopped()
    }

    /// True once stopped.
    #[inline]
    pub fn is_stopped(&self) -> bool {
        self.watch.stopped.load(Ordering::Acquire)
    }

    /// Completes when stopped.
    pub fn stopped(&self) -> Stopped<'_> {
        Stopped { waiter: self }
    }

    /// `fut`, unless shutdown comes first (`None`). A `Pending` counts as a wait on the
    /// runtime for the sim clock.
    ///
    /// `fut` is polled first: what is ready (a waiting message, a due tick) is delivered
    /// without touching the signal, which keeps the common path short. The signal is looked
    /// at only before going to sleep, so a wait never outlasts the shutdown, and an actor
    /// sees `None` as soon as there is nothing left to hand it.
    #[inline]
    pub async fn or_stop<F: Future>(&self, fut: F) -> Option<F::Output> {
        let mut fut = std::pin::pin!(fut);
        std::future::poll_fn(|cx| self.poll_unless_stopped(cx, |cx| fut.as_mut().poll(cx))).await
    }

    /// The poll behind [`or_stop`](Self::or_stop), for hand-written futures: `poll` is one
    /// poll of what the caller waits on. Every message and tick passes through here, so it
    /// is kept to the few instructions it needs, with no future of its own around it.
    #[inline]
    pub(crate) fn poll_unless_stopped<R>(
        &self,
        cx: &mut Context<'_>,
        poll: impl FnOnce(&mut Context<'_>) -> Poll<R>,
    ) -> Poll<Option<R>> {
        match poll(cx) {
            Poll::Ready(v) => {
                self.note_ready();
                Poll::Ready(Some(v))
            }
            Poll::Pending => {
                if self.poll_stopped(cx) {
                    self.note_ready();
                    return Poll::Ready(None);
                }
                if self.sim {
                    crate::clock::note_wait();
                }
                Poll::Pending
            }
        }
    }

    #[inline]
    fn note_ready(&self) {
        if self.sim {
            crate::clock::note_ready();
        }
    }
}

/// Records, for the sim clock, that a wait ended without a poll (a message already there).
#[inline]
pub(crate) fn note_ready(stop: Option<&Waiter>) {
    match stop {
        Some(stop) => stop.note_ready(),
        None => crate::clock::note_ready(),
    }
}

/// One poll of a wait an actor makes through the runtime: with a shutdown signal, as
/// [`Waiter::poll_unless_stopped`]; without one (a subscription outside any actor), the
/// wait still counts as a wait on the runtime for the sim clock.
#[inline]
pub(crate) fn poll_wait<R>(
    stop: Option<&Waiter>,
    cx: &mut Context<'_>,
    poll: impl FnOnce(&mut Context<'_>) -> Poll<R>,
) -> Poll<Option<R>> {
    match stop {
        Some(stop) => stop.poll_unless_stopped(cx, poll),
        None => {
            let polled = poll(cx);
            crate::clock::note_poll(&polled);
            polled.map(Some)
        }
    }
}

/// The future of [`Waiter::stopped`].
pub struct Stopped<'a> {
    waiter: &'a Waiter,
}

impl Future for Stopped<'_> {
    type Output = ();

    fn poll(self: Pin<&mut Self>, cx: &mut Context<'_>) -> Poll<()> {
        if self.waiter.poll_stopped(cx) {
            self.waiter.note_ready();
            Poll::Ready(())
        } else {
            if self.waiter.sim {
                crate::clock::note_wait();
            }
            Poll::Pending
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::time::Duration;

    use crate::clock::Clock;

    #[tokio::test]
    async fn waiters_wake_when_the_signal_is_given() {
        for clock in [Clock::sim(), Clock::wall(1.0)] {
            waiters_wake_on(&clock).await;
        }
    }

    #[tokio::test]
    async fn only_sim_waits_are_recorded_for_the_scheduler() {
        for (clock, recorded) in [(Clock::sim(), true), (Clock::wall(1.0), false)] {
            let waiter = Stop::new(&clock).waiter();
            crate::clock::note_ready();
            let mut pending = std::pin::pin!(waiter.or_stop(std::future::pending::<()>()));
            let polled = futures::poll!(pending.as_mut());
            assert!(polled.is_pending());
            assert_eq!(crate::clock::take_context_wait(), recorded);
        }
    }

    async fn waiters_wake_on(clock: &Clock) {
        let stop = Stop::new(clock);
        let a = stop.waiter();
        let b = stop.waiter();
        let ta = tokio::spawn(async move { a.or_stop(std::future::pending::<()>()).await });
        let tb = tokio::spawn(async move { b.stopped().await });
        tokio::time::sleep(Duration::from_millis(20)).await;
        stop.trigger();
        assert_eq!(ta.await.unwrap(), None);
        tb.await.unwrap();
        let late = stop.waiter();
        assert_eq!(
            late.or_stop(async { 1 }).await,
            Some(1),
            "what is ready is delivered"
        );
        assert_eq!(
            late.or_stop(std::future::pending::<()>()).await,
            None,
            "then it ends"
        );
    }
}
