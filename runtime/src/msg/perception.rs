use schemars::JsonSchema;
use serde::{Deserialize, Serialize};

use super::Position;
use crate::plan::DefectKind;

/// Why a picture is taken.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize, JsonSchema)]
#[serde(rename_all = "snake_case")]
pub enum CaptureReason {
    /// A `capture` action of the plan.
    Requested,
    /// Every `capture_every_m` along an inspection path.
    Interval,
}

/// `camera/capture`: take a picture now.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, JsonSchema)]
pub struct CaptureRequest {
    /// Clock time, s.
    pub stamp_s: f64,
    /// Sequence number, unique per producer.
    pub seq: u64,
    /// Why.
    pub reason: CaptureReason,
    /// Where the vehicle believes it is.
    pub position: Position,
}
crate::message!(CaptureRequest, "CaptureRequest");

/// `perception/detection`: a defect seen on the net.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, JsonSchema)]
pub struct Detection {
    /// Clock time, s.
    pub stamp_s: f64,
    /// What was seen.
    pub defect: DefectKind,
    /// Where on the net, world frame.
    pub position: Position,
    /// Which pen.
    pub pen: String,
    /// 0..=1.
    pub confidence: f64,
    /// Estimated size, m, if known.
    #[serde(default)]
    pub size_m: Option<f64>,
}
crate::message!(Detection, "Detection");

/// `perception/coverage`: how much of a net has been imaged.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, JsonSchema)]
pub struct Coverage {
    /// Clock time, s.
    pub stamp_s: f64,
    /// Which pen.
    pub pen: String,
    /// Fraction of the requested region imaged, 0..=1.
    pub fraction: f64,
}
crate::message!(Coverage, "Coverage");
