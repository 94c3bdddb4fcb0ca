//! The two pieces of a hardware link (see the [vehicle backend docs](super::VehicleBackend)):
//! a [`Latest`] that the receive task writes and `update` reads, and a [`LinkWatch`] that
//! turns silence into an error within a bounded time.
//!
//! ```
//! use aquachat_runtime::backend::{Latest, LinkWatch};
//!
//! #[derive(Clone, Default)]
//! struct Heard { depth_m: f64 }
//!
//! let latest = Latest::new(Heard::default());
//! let watch = LinkWatch::new(2.0);
//! assert!(watch.check(latest.read().1, 100.0, "the vehicle").is_err(), "not heard yet");
//! // The receive task, as each frame arrives:
//! latest.heard(100.5, |h| h.depth_m = 3.2);
//! // `update`, at once, whatever the link does:
//! let (heard, at_s) = latest.read();
//! assert_eq!(heard.depth_m, 3.2);
//! assert!(watch.check(at_s, 102.0, "the vehicle").is_ok());
//! assert!(watch.check(at_s, 103.0, "the vehicle").is_err(), "silent for 2.5 s");
//! ```

use std::sync::{Arc, Mutex, MutexGuard};

use super::VehicleError;

/// The newest state a link has heard, shared between the task that receives it and the
/// backend's `update`. No queue: a reader always sees the latest frame, and a slow reader
/// never holds the receiver back. Cheap to clone (every clone is the same state).
#[derive(Debug, Default)]
pub struct Latest<T> {
    inner: Arc<Mutex<Slot<T>>>,
}

impl<T> Clone for Latest<T> {
    fn clone(&self) -> Self {
        Self {
            inner: self.inner.clone(),
        }
    }
}

#[derive(Debug, Default)]
struct Slot<T> {
    value: T,
    heard_s: Option<f64>,
}

impl<T: Clone> Latest<T> {
    /// A state nothing has been heard into yet.
    pub fn new(initial: T) -> Self {
        Self {
            inner: Arc::new(Mutex::new(Slot {
                value: initial,
                heard_s: None,
            })),
        }
    }

    fn lock(&self) -> MutexGuard<'_, Slot<T>> {
        // A panic elsewhere never leaves the plain data half-written in a way we rely on.
        self.inner.lock().unwrap_or_else(|p| p.into_inner())
    }

    /// The receive task heard the vehicle at clock time `now_s`: changes the state with `f`.
    pub fn heard(&self, now_s: f64, f: impl FnOnce(&mut T)) {
        let mut slot = self.lock();
        f(&mut slot.value);
        slot.heard_s = Some(now_s);
    }

    /// Changes the state without counting as hearing the vehicle (what the backend itself
    /// asked for, say).
    pub fn edit<R>(&self, f: impl FnOnce(&mut T) -> R) -> R {
        f(&mut self.lock().value)
    }

    /// A copy of the state and when the vehicle was last heard (`None`: never).
    pub fn read(&self) -> (T, Option<f64>) {
        let slot = self.lock();
        (slot.value.clone(), slot.heard_s)
    }
}

/// The longest `link_timeout_s` a hardware backend's config may ask for: longer leaves a
/// vehicle that stopped answering unseen too long, s.
pub const MAX_LINK_TIMEOUT_S: f64 = 60.0;

/// What every hardware link's config shares, checked: `link_timeout_s` in (0, 60] s, and, when
/// `real_time` (a vehicle in the water), a wall clock: a scaled or lockstep clock would
/// misjudge every timeout of the link.
pub fn check_link_config(
    init: &crate::registry::BackendInit<'_>,
    backend: &str,
    link_timeout_s: f64,
    real_time: bool,
) -> Result<(), crate::ConfigError> {
    if real_time && init.clock.is_sim() {
        return Err(init.config.error(
            "",
            format!(
                "the {backend} backend flies a vehicle in real time: the deployment's [clock] \
                 mode must be \"wall\""
            ),
        ));
    }
    init.config
        .positive_up_to("link_timeout_s", link_timeout_s, MAX_LINK_TIMEOUT_S)
}

/// Says when a link has been silent too long, and when it has not spoken yet.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct LinkWatch {
    timeout_s: f64,
}

impl LinkWatch {
    /// Silence longer than `timeout_s` is a lost link.
    pub fn new(timeout_s: f64) -> Self {
        Self { timeout_s }
    }

    /// The timeout, s.
    pub fn timeout_s(&self) -> f64 {
        self.timeout_s
    }

    /// `Ok` while `who` was heard within the timeout; a [`VehicleError::Link`] once heard
    /// and then silent too long; a [`VehicleError::Connecting`] while never heard, however
    /// long that lasts: a vehicle that never spoke was never lost, and nothing is known of
    /// it to report.
    pub fn check(&self, heard_s: Option<f64>, now_s: f64, who: &str) -> Result<(), VehicleError> {
        match heard_s {
            Some(at) if now_s - at > self.timeout_s => Err(VehicleError::Link(format!(
                "nothing heard from {who} for {:.1} s",
                now_s - at
            ))),
            Some(_) => Ok(()),
            None => Err(VehicleError::Connecting(format!(
                "nothing heard from {who} yet"
            ))),
        }
    }
}

/// One reading a backend needs (attitude, depth), heard at `heard_s`: `Ok` while no older than
/// `max_age_s`; a [`VehicleError::Connecting`] before it first came; a
/// [`VehicleError::Link`] once it stopped coming, whatever else still does.
pub fn check_reading(
    what: &str,
    heard_s: Option<f64>,
    now_s: f64,
    max_age_s: f64,
    who: &str,
) -> Result<(), VehicleError> {
    match heard_s {
        None => Err(VehicleError::Connecting(format!(
            "no {what} from {who} yet"
        ))),
        Some(at) if now_s - at > max_age_s => Err(VehicleError::Link(format!(
            "no {what} from {who} for {:.1} s",
            now_s - at
        ))),
        Some(_) => Ok(()),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_link_never_heard_is_connecting_and_one_gone_silent_is_lost() {
        let watch = LinkWatch::new(2.0);
        for now in [0.0, 1.9, 500.0] {
            let e = watch.check(None, now, "the ROV").unwrap_err();
            assert!(
                matches!(&e, VehicleError::Connecting(w) if w == "nothing heard from the ROV yet"),
                "{e}"
            );
            assert!(e.is_link());
        }
        let lost = watch.check(Some(20.0), 22.2, "the ROV").unwrap_err();
        assert!(matches!(lost, VehicleError::Link(_)), "{lost}");
        assert!(lost.to_string().contains("the ROV for 2.2 s"), "{lost}");
        assert!(
            watch.check(Some(22.1), 22.2, "the ROV").is_ok(),
            "heard again"
        );
    }

    #[test]
    fn a_reading_is_awaited_then_fresh_then_stopped() {
        let check = |at| check_reading("depth", at, 10.0, 1.5, "the ROV");
        assert!(
            matches!(check(None), Err(VehicleError::Connecting(w)) if w == "no depth from the ROV yet")
        );
        assert!(check(Some(8.5)).is_ok());
        assert!(
            matches!(check(Some(8.0)), Err(VehicleError::Link(w)) if w == "no depth from the ROV for 2.0 s")
        );
    }

    #[test]
    fn clones_share_one_state_and_edits_are_not_hearing() {
        let a = Latest::new(0u32);
        let b = a.clone();
        b.edit(|v| *v = 7);
        assert_eq!(a.read(), (7, None));
        a.heard(3.0, |v| *v += 1);
        assert_eq!(b.read(), (8, Some(3.0)));
    }
}
