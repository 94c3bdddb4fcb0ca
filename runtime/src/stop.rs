//! The shutdown signal. Every wait an actor makes through its context (a subscription, a tick,
//! a sleep) also ends at shutdown. Waiting on it must cost next to nothing, because it rides
//! along with every message: a waiter is an `AtomicWaker` registered once, and a wait is an
//! atomic load and, when the task changes, a waker swap. No lock on the hot path.

use std::future::Future;
use std::pin::Pin;
use std::sync::atomic::{AtomicBool, Ordering};
use std::sync::{Arc, Mutex, Weak};
use std::task::{Context, Poll};

use futures::task::AtomicWaker;

/// Set once, at shutdown; wakes every waiter.
#[derive(Default)]
pub struct Stop {
    set: AtomicBool,
    waiters: Mutex<Vec<Weak<AtomicWaker>>>,
}

impl Stop {
    /// A signal not yet given.
    pub fn new() -> Arc<Self> {
        Arc::new(Self::default())
    }

    /// Gives the signal and wakes everyone waiting on it.
    pub fn trigger(&self) {
        self.set.store(true, Ordering::Release);
        let waiters = self.waiters.lock().unwrap_or_else(|p| p.into_inner());
        for w in waiters.iter().filter_map(Weak::upgrade) {
            w.wake();
        }
    }

    /// True once given.
    pub fn is_set(&self) -> bool {
        self.set.load(Ordering::Acquire)
    }

    /// A handle to wait on the signal from one place (a subscription, a ticker).
    pub fn waiter(self: &Arc<Self>) -> Waiter {
        let waker = Arc::new(AtomicWaker::new());
        let mut waiters = self.waiters.lock().unwrap_or_else(|p| p.into_inner());
        if waiters.len() >= 64 && waiters.len().is_power_of_two() {
            waiters.retain(|w| w.strong_count() > 0);
        }
        waiters.push(Arc::downgrade(&waker));
        Waiter {
            stop: self.clone(),
            waker,
        }
    }
}

/// One place that waits on a [`Stop`].
#[derive(Clone)]
pub struct Waiter {
    stop: Arc<Stop>,
    waker: Arc<AtomicWaker>,
}

impl Waiter {
    /// True when stopped; otherwise arranges for `cx` to be woken when it happens. Register
    /// first, then look: a signal given in between is never missed.
    #[inline]
    pub fn poll_stopped(&self, cx: &mut Context<'_>) -> bool {
        self.waker.register(cx.waker());
        self.stop.is_set()
    }

    /// True once stopped.
    pub fn is_stopped(&self) -> bool {
        self.stop.is_set()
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
        std::future::poll_fn(|cx| match fut.as_mut().poll(cx) {
            Poll::Ready(v) => {
                crate::clock::note_ready();
                Poll::Ready(Some(v))
            }
            Poll::Pending => {
                if self.poll_stopped(cx) {
                    crate::clock::note_ready();
                    return Poll::Ready(None);
                }
                crate::clock::note_wait();
                Poll::Pending
            }
        })
        .await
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
            crate::clock::note_ready();
            Poll::Ready(())
        } else {
            crate::clock::note_wait();
            Poll::Pending
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::time::Duration;

    #[tokio::test]
    async fn waiters_wake_when_the_signal_is_given() {
        let stop = Stop::new();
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
