//! `[vehicle.blueye]`: where the drone is and how to fly it.

use aquachat_runtime::site::BasePose;
use serde::Deserialize;

/// `[vehicle.blueye]`.
#[derive(Debug, Clone, PartialEq, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct BlueyeConfig {
    /// The drone's address on its Wi-Fi or tether (its ports are fixed: HTTP 80, ZeroMQ
    /// 5555 telemetry, 5556 requests, 5557 control).
    pub address: String,
    /// Take control at connect, from whichever client holds it (the Blueye app, say), as the
    /// SDK's `disconnect_other_clients` does. Off: fly only if the drone gives us control.
    pub take_control: bool,
    /// Depth and attitude asked of the drone at this rate, Hz; 0 leaves its rates as they are.
    pub telemetry_hz: f64,
    /// No attitude or depth from the drone for this long is a lost link, s (at most 60):
    /// reported within this and one update of the vehicle actor.
    pub link_timeout_s: f64,
    /// A request unanswered for this long fails (the SDK allows 50 ms on a tether), s (at
    /// most 10).
    pub request_timeout_s: f64,
    /// Where the drone's position comes from: `none` (depth and heading only) or `dvl` (its
    /// position estimate, with a DVL fitted).
    pub position: BlueyePosition,
    /// Where the position estimate's reset point lies in the site's frame.
    pub local_origin: Option<BasePose>,
    /// Depth rating, m (Pro X and X3: 305 m; Pioneer: 150 m).
    pub depth_rating_m: f64,
    /// Main lights at connect, 0..1 (left as they are when absent).
    pub lights: Option<f64>,
    /// This client's name, as the drone lists it.
    pub client_name: String,
}

/// Where a Blueye's position comes from.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum BlueyePosition {
    /// None: depth and heading only.
    #[default]
    None,
    /// The drone's own estimate (PositionEstimateTel), valid with a DVL.
    Dvl,
}

impl Default for BlueyeConfig {
    fn default() -> Self {
        Self {
            address: "192.168.1.101".into(),
            take_control: true,
            telemetry_hz: 20.0,
            link_timeout_s: 1.5,
            request_timeout_s: 0.5,
            position: BlueyePosition::None,
            local_origin: None,
            depth_rating_m: 305.0,
            lights: None,
            client_name: "AquaChat".into(),
        }
    }
}
