//! # Perception (simulated)
//!
//! Watches the net through a simulated camera and a forward-looking sonar, and reports what a
//! real perception stack would: defects on the net (`perception/detection`, and a
//! `DefectFound` event on `mission/event`), how much of each net has been imaged
//! (`perception/coverage`), water too murky to see the net (`LowVisibility`) and obstacles
//! ahead (`Obstacle`).
//!
//! The camera looks from where the vehicle truly is (`sim/truth`) when a simulator publishes
//! it, else from the navigation estimate (`nav/state`), at `frame_hz` while the vehicle is
//! near a net (inspection video) and on every `camera/capture` request. The world's defects,
//! obstacles and visibility come from the site (`[world]`).
//!
//! The algorithms are plain code, each in its own module; [`Perceiver`] puts them together
//! and [`Perception`] is the actor around it:
//!
//! - [`pose`]: the vehicle's pose, body-frame directions and fields of view;
//! - [`net`]: points on a net and the side they are seen from;
//! - [`camera`]: the pinhole camera (what is in view);
//! - [`detect`]: which defects a frame finds, by a probability model of the world's defects
//!   (`detector = "model"`, the default);
//! - [`pixels`]: what a rendered frame shows, read by pixel detectors (`detector = "image"`);
//! - [`coverage`]: the imaged fraction of each net;
//! - [`sonar`]: obstacles ahead;
//! - [`visibility`]: the visibility schedule and the low-visibility watch;
//! - [`tracker`]: which pose to look from;
//! - [`config`]: `[perception]` and its checks.
//!
//! ```toml
//! [actors]
//! perception = { kind = "perception" }
//!
//! [perception]
//! frame_hz = 2.0
//! visibility_changes = [{ from_s = 120.0, visibility_m = 1.5 }]
//!
//! [vehicle.camera]          # the camera, for every actor that reasons about pictures
//! hfov_deg = 80.0
//! vfov_deg = 60.0
//! ```

pub mod actor;
pub mod camera;
pub mod config;
pub mod coverage;
pub mod detect;
pub mod net;
mod noise;
pub mod perceiver;
pub mod pixels;
pub mod pose;
pub mod sonar;
pub mod tracker;
pub mod visibility;

#[cfg(test)]
pub(crate) mod fixtures;
#[cfg(test)]
mod tests;

pub use actor::Perception;
pub use config::PerceptionConfig;
pub use perceiver::Perceiver;

/// The kind name deployment files use.
pub const KIND: &str = "perception";

/// What the kind does, for `aquachat` listings.
pub const ABOUT: &str =
    "simulated camera and sonar: defects, net coverage, low visibility, obstacles";
