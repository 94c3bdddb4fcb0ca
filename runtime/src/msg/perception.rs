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
    /// What the camera saw of it, when perception works on images: a crop of the frame it
    /// was confirmed in.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub picture: Option<Picture>,
}
crate::message!(Detection, "Detection");

/// `camera/image`: a frame of the camera, as its detectors saw it.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, JsonSchema)]
pub struct CameraImage {
    /// Clock time, s.
    pub stamp_s: f64,
    /// A picture asked for (`camera/capture`), or a frame of the inspection video.
    pub capture: bool,
    /// The frame.
    pub picture: Picture,
}
crate::message!(CameraImage, "CameraImage");

/// How a picture's bytes are encoded.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize, JsonSchema)]
#[serde(rename_all = "snake_case")]
pub enum ImageFormat {
    /// PNG.
    Png,
    /// JPEG.
    Jpeg,
}

impl ImageFormat {
    /// The file name extension.
    pub fn extension(self) -> &'static str {
        match self {
            ImageFormat::Png => "png",
            ImageFormat::Jpeg => "jpg",
        }
    }
}

/// A picture as an image file holds it; in JSON its bytes are base64, as in Foxglove's
/// `CompressedImage`.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, JsonSchema)]
pub struct Picture {
    /// How `data` is encoded.
    pub format: ImageFormat,
    /// Width, px.
    pub width_px: u32,
    /// Height, px.
    pub height_px: u32,
    /// The encoded image.
    #[serde(with = "base64_bytes")]
    #[schemars(with = "String")]
    pub data: Vec<u8>,
}

mod base64_bytes {
    use base64::Engine;
    use base64::engine::general_purpose::STANDARD;
    use serde::{Deserialize, Deserializer, Serializer};

    pub fn serialize<S: Serializer>(bytes: &[u8], s: S) -> Result<S::Ok, S::Error> {
        s.serialize_str(&STANDARD.encode(bytes))
    }

    pub fn deserialize<'de, D: Deserializer<'de>>(d: D) -> Result<Vec<u8>, D::Error> {
        let text = String::deserialize(d)?;
        STANDARD.decode(text).map_err(serde::de::Error::custom)
    }
}

/// `perception/coverage`: how much of a net has been imaged.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, JsonSchema)]
pub struct Coverage {
    /// Clock time, s.
    pub stamp_s: f64,
    /// Which pen.
    pub pen: String,
    /// Fraction of the pen's net imaged, 0..=1.
    pub fraction: f64,
    /// Which parts of it, when perception keeps a grid of cells.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub grid: Option<CoverageGrid>,
}
crate::message!(Coverage, "Coverage");

/// A net unrolled into cells of equal size: `columns` along it (round a cylinder by bearing
/// from north, clockwise seen from above; across a panel from left to right as a vehicle
/// facing it sees it) and `rows` down it from its top edge.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, JsonSchema)]
pub struct CoverageGrid {
    /// Cells along the net.
    pub columns: u32,
    /// Cells down the net.
    pub rows: u32,
    /// Each cell imaged or not, column by column, each column from the top.
    pub seen: Vec<bool>,
}

impl CoverageGrid {
    /// Whether the cell at (`column`, `row`) was imaged; `false` outside the grid.
    pub fn is_seen(&self, column: u32, row: u32) -> bool {
        column < self.columns
            && row < self.rows
            && self
                .seen
                .get((column * self.rows + row) as usize)
                .copied()
                .unwrap_or(false)
    }

    /// Whether cell (`column`, `row`) of `pen` lies in `region` (its centre does): in the
    /// region's band, and on a cylinder in its arc of bearings (a part of no named face is
    /// taken from the north, as [`crate::site::Pen::region_arc`] does with no vehicle).
    /// Faces meet at 45, 135, 225 and 315 degrees; a cell centred there is the face's that
    /// starts there.
    pub fn in_region(
        &self,
        pen: &crate::site::Pen,
        region: &crate::plan::Region,
        column: u32,
        row: u32,
    ) -> bool {
        let (along, depth) = self.cell_center(pen, column, row);
        let (z0, z1) = pen.band_range(region.band);
        if !(z0..=z1).contains(&depth) {
            return false;
        }
        match pen {
            crate::site::Pen::Cylinder { .. } => {
                // From the arc's start up to, not including, its end: a cell on the line
                // between two faces is in the one that starts there, and in one only.
                let (from, to) = pen.region_arc(region, None);
                (along - from + 1e-9).rem_euclid(std::f64::consts::TAU) < to - from
            }
            crate::site::Pen::Panel { .. } => true,
        }
    }

    /// The share of the cells of `region` on `pen` that were imaged; `None` when the region
    /// has no cell.
    pub fn region_fraction(
        &self,
        pen: &crate::site::Pen,
        region: &crate::plan::Region,
    ) -> Option<f64> {
        let (mut all, mut seen) = (0usize, 0usize);
        for column in 0..self.columns {
            for row in 0..self.rows {
                if self.in_region(pen, region, column, row) {
                    all += 1;
                    seen += usize::from(self.is_seen(column, row));
                }
            }
        }
        (all > 0).then(|| seen as f64 / all as f64)
    }

    /// The centre of cell (`column`, `row`) on `pen`: (along, depth), `along` a bearing
    /// (rad, 0 north, clockwise) on a cylinder and metres right of the centre on a panel.
    pub fn cell_center(&self, pen: &crate::site::Pen, column: u32, row: u32) -> (f64, f64) {
        let (top, bottom) = pen.depth_range();
        let depth = top + (f64::from(row) + 0.5) * (bottom - top) / f64::from(self.rows.max(1));
        let share = (f64::from(column) + 0.5) / f64::from(self.columns.max(1));
        let along = match pen {
            crate::site::Pen::Cylinder { .. } => share * std::f64::consts::TAU,
            crate::site::Pen::Panel { width_m, .. } => (share - 0.5) * width_m,
        };
        (along, depth)
    }
}
