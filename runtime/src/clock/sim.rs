//! The lockstep scheduler behind the `sim` clock.
//!
//! Every actor task is wrapped in [`Gated`]. At most one gated task runs at a time (the one
//! holding the turn); the others are parked even if tokio polls them. A task gives the turn
//! back when it waits on something the runtime knows about: a clock timer, a subscription, the
//! shutdown signal (those futures call [`note_context_wait`]). The turn then goes to the next
//! ready task in FIFO order; when no task is ready, virtual time jumps to the earliest timer.
//! A task that waits on anything else (a socket, a file) keeps the turn, so time stands still
//! until its I/O is done.
//!
//! Because exactly one task runs at a time and the order is a FIFO fed in a fixed order, a run
//! repeats exactly, on a current-thread or a multi-thread runtime.

use std::cell::Cell;
use std::collections::{BTreeMap, VecDeque};
use std::future::Future;
use std::pin::Pin;
use std::sync::atomic::{AtomicU64, Ordering};
use std::sync::{Arc, Mutex, MutexGuard, Weak};
use std::task::{Context, Poll, Wake, Waker};

thread_local! {
    static CONTEXT_WAIT: Cell<bool> = const { Cell::new(false) };
}

/// Records that the future being polled waits on the runtime (clock, bus, shutdown).
#[inline]
pub(crate) fn note_context_wait() {
    CONTEXT_WAIT.with(|c| c.set(true));
}

/// Records that a runtime future completed: whatever the task waits on next decides. Without
/// this, a `select!` whose other branches were pending would mark the poll as a runtime
/// wait, and an outside wait in the chosen branch's body (an HTTP call, a file write) would
/// let virtual time run on.
#[inline]
pub(crate) fn note_context_ready() {
    CONTEXT_WAIT.with(|c| c.set(false));
}

/// Records the outcome of one poll of a runtime future: pending is a wait on the runtime.
#[inline]
pub(crate) fn note_context_poll<T>(poll: &Poll<T>) {
    if poll.is_pending() {
        note_context_wait();
    } else {
        note_context_ready();
    }
}

/// Reads and clears the record: what [`Gated`] does after each poll.
pub(crate) fn take_context_wait() -> bool {
    CONTEXT_WAIT.with(|c| c.replace(false))
}

/// Wraps a future so that its `Pending` counts as a wait on the runtime.
pub(crate) async fn mark_context_wait<F: Future>(fut: F) -> F::Output {
    let mut fut = std::pin::pin!(fut);
    std::future::poll_fn(move |cx| {
        let poll = fut.as_mut().poll(cx);
        note_context_poll(&poll);
        poll
    })
    .await
}

/// Owner of virtual time and of the turn.
pub struct SimScheduler {
    now_ns: AtomicU64,
    state: Mutex<State>,
    me: Weak<SimScheduler>,
}

#[derive(Default)]
struct State {
    timers: BTreeMap<(u64, u64), Waker>,
    next_seq: u64,
    tasks: Vec<Option<Slot>>,
    ready: VecDeque<usize>,
    running: Option<usize>,
    turns: u64,
}

struct Slot {
    waker: Option<Waker>,
    queued: bool,
    in_poll: bool,
    woken_in_poll: bool,
}

/// What to do once the lock is released.
enum Next {
    Nothing,
    Wake(Waker),
    Timers(Vec<Waker>),
}

impl SimScheduler {
    /// A scheduler at t = 0. (`Arc::new_cyclic` hands out the weak self-reference that gate
    /// wakers and timers hold.)
    pub fn create() -> Arc<Self> {
        Arc::new_cyclic(|me| SimScheduler {
            now_ns: AtomicU64::new(0),
            state: Mutex::new(State::default()),
            me: me.clone(),
        })
    }

    /// Virtual time in nanoseconds.
    pub fn now_ns(&self) -> u64 {
        self.now_ns.load(Ordering::Acquire)
    }

    /// How many times the turn has changed hands (a measure of scheduling work).
    pub fn turns(&self) -> u64 {
        self.lock().turns
    }

    fn lock(&self) -> MutexGuard<'_, State> {
        self.state.lock().unwrap_or_else(|p| p.into_inner())
    }

    /// Wraps `fut` so that it runs only while it holds the turn.
    pub fn gate<F: Future>(&self, fut: F) -> Gated<F> {
        let id = {
            let mut st = self.lock();
            let id = st.tasks.len();
            st.tasks.push(Some(Slot {
                waker: None,
                queued: true,
                in_poll: false,
                woken_in_poll: false,
            }));
            st.ready.push_back(id);
            id
        };
        let gate = Waker::from(Arc::new(GateWaker {
            sched: self.me.clone(),
            id,
        }));
        // The first task registered may take the turn at once; it will run when first polled.
        self.kick();
        Gated {
            inner: Box::pin(fut),
            sched: self.me.upgrade(),
            id,
            gate,
            done: false,
        }
    }

    pub(crate) fn sleep_until(&self, deadline_ns: u64) -> SimSleep {
        SimSleep {
            sched: self.me.clone(),
            deadline_ns,
            key: None,
        }
    }

    /// Gives the turn away if nobody holds it.
    fn kick(&self) {
        let next = {
            let mut st = self.lock();
            if st.running.is_some() {
                return;
            }
            st.dispatch(&self.now_ns)
        };
        self.run(next);
    }

    fn run(&self, next: Next) {
        match next {
            Next::Nothing => {}
            Next::Wake(w) => w.wake(),
            Next::Timers(wakers) => {
                for w in wakers {
                    w.wake();
                }
                // A timer owned by a task outside the gate wakes nobody we schedule.
                self.kick();
            }
        }
    }

    fn make_ready(&self, id: usize) {
        let next = {
            let mut st = self.lock();
            let running = st.running;
            let Some(slot) = st.tasks.get_mut(id).and_then(Option::as_mut) else {
                return;
            };
            if running == Some(id) {
                if slot.in_poll {
                    slot.woken_in_poll = true;
                    Next::Nothing
                } else {
                    // It holds the turn and waited on outside I/O, which is now ready.
                    slot.waker.clone().map_or(Next::Nothing, Next::Wake)
                }
            } else if slot.queued {
                Next::Nothing
            } else {
                slot.queued = true;
                st.ready.push_back(id);
                if running.is_none() {
                    st.dispatch(&self.now_ns)
                } else {
                    Next::Nothing
                }
            }
        };
        self.run(next);
    }
}

impl State {
    /// Hands the turn to the next ready task, or advances time to the next timer.
    fn dispatch(&mut self, now: &AtomicU64) -> Next {
        debug_assert!(self.running.is_none());
        while let Some(id) = self.ready.pop_front() {
            if let Some(slot) = self.tasks.get_mut(id).and_then(Option::as_mut) {
                slot.queued = false;
                self.running = Some(id);
                self.turns += 1;
                // A task never polled yet has no waker; tokio polls it soon after spawn.
                return slot.waker.clone().map_or(Next::Nothing, Next::Wake);
            }
        }
        let Some((&(deadline, _), _)) = self.timers.first_key_value() else {
            return Next::Nothing;
        };
        if deadline > now.load(Ordering::Acquire) {
            now.store(deadline, Ordering::Release);
        }
        let mut due = Vec::new();
        while let Some(entry) = self.timers.first_entry() {
            if entry.key().0 > deadline {
                break;
            }
            due.push(entry.remove());
        }
        Next::Timers(due)
    }
}

struct GateWaker {
    sched: Weak<SimScheduler>,
    id: usize,
}

impl Wake for GateWaker {
    fn wake(self: Arc<Self>) {
        self.wake_by_ref();
    }

    fn wake_by_ref(self: &Arc<Self>) {
        if let Some(sched) = self.sched.upgrade() {
            sched.make_ready(self.id);
        }
    }
}

/// A future that runs only while it holds the scheduler's turn. See the module docs.
pub struct Gated<F> {
    inner: Pin<Box<F>>,
    sched: Option<Arc<SimScheduler>>,
    id: usize,
    gate: Waker,
    done: bool,
}

impl<F: Future> Future for Gated<F> {
    type Output = F::Output;

    fn poll(self: Pin<&mut Self>, cx: &mut Context<'_>) -> Poll<F::Output> {
        let this = self.get_mut();
        let Some(sched) = this.sched.clone() else {
            return this.inner.as_mut().poll(cx);
        };
        {
            let mut st = sched.lock();
            let running = st.running;
            let Some(slot) = st.tasks.get_mut(this.id).and_then(Option::as_mut) else {
                return Poll::Pending;
            };
            match &slot.waker {
                Some(w) if w.will_wake(cx.waker()) => {}
                _ => slot.waker = Some(cx.waker().clone()),
            }
            if running != Some(this.id) {
                return Poll::Pending;
            }
            slot.in_poll = true;
            slot.woken_in_poll = false;
        }
        note_context_ready();
        let poll = this
            .inner
            .as_mut()
            .poll(&mut Context::from_waker(&this.gate));
        let waited = take_context_wait();
        let next = {
            let mut st = sched.lock();
            match poll {
                Poll::Ready(_) => {
                    this.done = true;
                    st.tasks[this.id] = None;
                    st.running = None;
                    st.dispatch(&sched.now_ns)
                }
                Poll::Pending => {
                    let slot = st.tasks[this.id].as_mut().expect("slot of a live task");
                    slot.in_poll = false;
                    if std::mem::take(&mut slot.woken_in_poll) {
                        slot.queued = true;
                        st.ready.push_back(this.id);
                        st.running = None;
                        st.dispatch(&sched.now_ns)
                    } else if waited {
                        st.running = None;
                        st.dispatch(&sched.now_ns)
                    } else {
                        Next::Nothing
                    }
                }
            }
        };
        sched.run(next);
        poll
    }
}

impl<F> Drop for Gated<F> {
    fn drop(&mut self) {
        if self.done {
            return;
        }
        let Some(sched) = self.sched.take() else {
            return;
        };
        // Aborted or dropped before finishing: free the slot and pass the turn on.
        let next = {
            let mut st = sched.lock();
            if let Some(slot) = st.tasks.get_mut(self.id) {
                *slot = None;
            }
            if st.running == Some(self.id) {
                st.running = None;
                st.dispatch(&sched.now_ns)
            } else {
                Next::Nothing
            }
        };
        sched.run(next);
    }
}

/// A timer on virtual time.
pub struct SimSleep {
    sched: Weak<SimScheduler>,
    deadline_ns: u64,
    key: Option<(u64, u64)>,
}

impl Future for SimSleep {
    type Output = ();

    fn poll(self: Pin<&mut Self>, cx: &mut Context<'_>) -> Poll<()> {
        let this = self.get_mut();
        let Some(sched) = this.sched.upgrade() else {
            return Poll::Ready(());
        };
        let mut st = sched.lock();
        if sched.now_ns() >= this.deadline_ns {
            if let Some(key) = this.key.take() {
                st.timers.remove(&key);
            }
            note_context_ready();
            return Poll::Ready(());
        }
        match this.key.and_then(|k| st.timers.get_mut(&k)) {
            Some(w) => {
                if !w.will_wake(cx.waker()) {
                    *w = cx.waker().clone();
                }
            }
            None => {
                let seq = st.next_seq;
                st.next_seq += 1;
                let key = (this.deadline_ns, seq);
                st.timers.insert(key, cx.waker().clone());
                this.key = Some(key);
            }
        }
        note_context_wait();
        Poll::Pending
    }
}

impl Drop for SimSleep {
    fn drop(&mut self) {
        if let (Some(key), Some(sched)) = (self.key, self.sched.upgrade()) {
            sched.lock().timers.remove(&key);
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::clock::Clock;
    use std::sync::Mutex as StdMutex;
    use std::time::Duration;

    fn trace_run(flavor_multi: bool) -> Vec<(u64, &'static str)> {
        let rt = if flavor_multi {
            tokio::runtime::Builder::new_multi_thread()
                .worker_threads(2)
                .enable_all()
                .build()
                .unwrap()
        } else {
            tokio::runtime::Builder::new_current_thread()
                .enable_all()
                .build()
                .unwrap()
        };
        rt.block_on(async {
            let Clock::Sim(sched) = Clock::sim() else {
                unreachable!()
            };
            let log = Arc::new(StdMutex::new(Vec::new()));
            let mut handles = Vec::new();
            for (name, period_ms) in [("a", 30u64), ("b", 20), ("c", 50)] {
                let clock = Clock::Sim(sched.clone());
                let log = log.clone();
                handles.push(tokio::spawn(sched.gate(async move {
                    let mut tick = clock.interval(Duration::from_millis(period_ms));
                    for _ in 0..5 {
                        tick.tick().await;
                        // Burn a little real time: time must not move meanwhile.
                        std::thread::sleep(Duration::from_micros(200));
                        log.lock()
                            .unwrap()
                            .push(((clock.now_s() * 1000.0) as u64, name));
                    }
                })));
            }
            for h in handles {
                h.await.unwrap();
            }
            Arc::try_unwrap(log).unwrap().into_inner().unwrap()
        })
    }

    #[test]
    fn timers_fire_in_virtual_time_order_and_repeat_exactly() {
        let one = trace_run(false);
        assert_eq!(one.len(), 15);
        assert!(one.windows(2).all(|w| w[0].0 <= w[1].0), "{one:?}");
        assert_eq!(one[0], (20, "b"));
        assert_eq!(one.last().copied(), Some((250, "c")));
        // Same order on a multi-thread runtime: one task at a time, fixed FIFO.
        assert_eq!(trace_run(true), one);
        assert_eq!(trace_run(true), one);
    }

    #[test]
    fn outside_io_after_a_select_still_holds_time() {
        let rt = tokio::runtime::Builder::new_current_thread()
            .enable_all()
            .build()
            .unwrap();
        rt.block_on(async {
            let clock = Clock::sim();
            let Clock::Sim(sched) = &clock else {
                unreachable!()
            };
            let ticker_clock = clock.clone();
            let ticker = tokio::spawn(sched.gate(async move {
                loop {
                    ticker_clock.sleep(Duration::from_millis(1)).await;
                }
            }));
            let c = clock.clone();
            let worker = tokio::spawn(sched.gate(async move {
                // One branch stays pending (a runtime wait), the other fires; its body then
                // waits on outside work.
                tokio::select! {
                    _ = c.sleep(Duration::from_secs(100)) => unreachable!(),
                    _ = c.sleep(Duration::from_millis(5)) => {}
                }
                let before = c.now_s();
                tokio::task::spawn_blocking(|| std::thread::sleep(Duration::from_millis(30)))
                    .await
                    .unwrap();
                (before, c.now_s())
            }));
            let (before, after) = worker.await.unwrap();
            ticker.abort();
            assert_eq!(before, after, "time moved during the outside wait");
        });
    }

    #[test]
    fn outside_io_holds_time_still() {
        let rt = tokio::runtime::Builder::new_multi_thread()
            .worker_threads(2)
            .enable_all()
            .build()
            .unwrap();
        rt.block_on(async {
            let clock = Clock::sim();
            let Clock::Sim(sched) = &clock else {
                unreachable!()
            };
            let ticker_clock = clock.clone();
            // A fast ticker that would race ahead if time moved during the "HTTP call".
            let ticker = tokio::spawn(sched.gate(async move {
                let mut tick = ticker_clock.interval(Duration::from_millis(1));
                loop {
                    tick.tick().await;
                }
            }));
            let worker_clock = clock.clone();
            let worker = tokio::spawn(sched.gate(async move {
                worker_clock.sleep(Duration::from_millis(10)).await;
                let before = worker_clock.now_s();
                // Real-time wait on something that is not the runtime.
                tokio::time::sleep(Duration::from_millis(30)).await;
                let after = worker_clock.now_s();
                (before, after)
            }));
            let (before, after) = worker.await.unwrap();
            ticker.abort();
            assert!((before - 0.010).abs() < 1e-9);
            assert_eq!(before, after);
        });
    }
}
