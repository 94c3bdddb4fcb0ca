//! Holes: openings of the mesh far larger than their neighbours.
//!
//! A frame that shows a net has many openings of about one size (the mesh seen from there);
//! a hole is an opening, enclosed by twine, several times the median one (a cut twine joins
//! two meshes, a 10 cm hole in a 6 cm mesh joins four or more), and dark as the water is (a
//! fouled patch is as large but bright and grainy). A frame with too few openings to judge
//! (no net, a net too far or murky to resolve) finds nothing.

use crate::PixelDetection;
use crate::mesh::{MeshReading, Opening};
use aquachat_runtime::plan::DefectKind;

/// How holes are judged.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct HoleConfig {
    /// Fewer whole openings than this: the frame does not show a net well enough to judge.
    pub min_openings: usize,
    /// An opening this many times the median one is a hole.
    pub ratio: f64,
    /// And at least this many pixels.
    pub min_area_px: usize,
    /// And darker than this fraction of the way from the water to the twine.
    pub max_brightness: f32,
    /// And filling at least this share of its box (a hole is roundish; openings joined by a
    /// twine the frame did not resolve make a thin strip).
    pub min_fill: f64,
    /// The twine must stand out from the water by this much of full scale in the frame at
    /// large (its 95th percentile over its 5th): below, murk or a net at the edge of
    /// visibility, the mesh read is more noise than net.
    pub min_frame_contrast: f32,
    /// The median opening must be at least this many pixels: a mesh seen smaller is not
    /// resolved well enough to tell a cut twine from one the frame lost.
    pub min_mesh_area_px: f64,
    /// An opening this close to the frame's edge, px, is not judged (the mesh there is seen
    /// edge-on on a curving net).
    pub margin_px: usize,
    /// The openings of a well seen net are of one size: their spread (interquartile range
    /// over median) above this says the frame does not show the mesh well enough to judge.
    pub max_spread: f64,
}

impl Default for HoleConfig {
    fn default() -> Self {
        Self {
            min_openings: 12,
            ratio: 4.0,
            min_area_px: 20,
            max_brightness: 0.3,
            min_fill: 0.35,
            max_spread: 1.2,
            margin_px: 4,
            min_mesh_area_px: 8.0,
            min_frame_contrast: 0.12,
        }
    }
}

/// The median area of the whole openings, or `None` when there are too few, or too unlike
/// each other, to judge.
pub fn median_opening(reading: &MeshReading, cfg: &HoleConfig) -> Option<f64> {
    if reading.twine - reading.water < cfg.min_frame_contrast {
        return None;
    }
    let mut areas: Vec<usize> = reading
        .openings
        .iter()
        .filter(|o| !o.cut && o.area >= 2)
        .map(|o| o.area)
        .collect();
    if areas.len() < cfg.min_openings {
        return None;
    }
    areas.sort_unstable();
    let q = |f: f64| areas[((areas.len() - 1) as f64 * f).round() as usize] as f64;
    let median = q(0.5);
    ((q(0.75) - q(0.25)) / median <= cfg.max_spread && median >= cfg.min_mesh_area_px)
        .then_some(median)
}

/// The holes in a frame read as a net, once [`median_opening`] has found that it can be
/// judged (the caller asks, as it decides for fouling too).
pub fn find(
    reading: &MeshReading,
    (w, h): (usize, usize),
    cfg: &HoleConfig,
) -> Vec<PixelDetection> {
    let whole = Neighbourhoods::of(reading.openings.iter().filter(|o| !o.cut && o.area >= 2));
    let contrast = (reading.twine - reading.water).max(f32::EPSILON);
    reading
        .openings
        .iter()
        .filter(|o| !o.cut && o.area >= cfg.min_area_px)
        .filter(|o| {
            let [x, y, bw, bh] = o.bbox;
            let m = cfg.margin_px;
            x >= m && y >= m && x + bw + m <= w && y + bh + m <= h
        })
        .filter(|o| (o.mean - reading.water) / contrast <= cfg.max_brightness)
        .filter(|o| {
            let [_, _, w, h] = o.bbox;
            o.area as f64 / (w * h) as f64 >= cfg.min_fill
        })
        .filter_map(|o| {
            // Against the mesh around it: where the net is seen worse (farther, darker) the
            // openings merge, and the mesh there is the measure.
            let ratio = o.area as f64 / whole.median_around(o, cfg)?;
            (ratio >= cfg.ratio).then(|| PixelDetection {
                kind: DefectKind::Hole,
                bbox: o.bbox,
                // Surer the larger it is beside the mesh: 0.5 at the threshold, 0.9 at 3x it.
                confidence: (1.0 - 0.5 * (-(ratio / cfg.ratio - 1.0) * 0.8).exp()).min(0.99),
            })
        })
        .collect()
}

/// The whole openings, bucketed by where their centres fall, so that the openings around
/// one are found without going through all of them (a well seen frame has a thousand).
struct Neighbourhoods<'a> {
    cells: Vec<Vec<&'a Opening>>,
    columns: usize,
    rows: usize,
}

/// The side of a bucket, px: the least reach of [`Neighbourhoods::median_around`].
const CELL_PX: f64 = 24.0;

fn center(b: &[usize; 4]) -> (f64, f64) {
    (
        b[0] as f64 + b[2] as f64 / 2.0,
        b[1] as f64 + b[3] as f64 / 2.0,
    )
}

impl<'a> Neighbourhoods<'a> {
    fn of(openings: impl Iterator<Item = &'a Opening>) -> Self {
        let openings: Vec<&Opening> = openings.collect();
        let cell = |v: f64| (v / CELL_PX) as usize;
        let (columns, rows) = openings.iter().fold((1, 1), |(c, r), o| {
            let (x, y) = center(&o.bbox);
            (c.max(cell(x) + 1), r.max(cell(y) + 1))
        });
        let mut cells = vec![Vec::new(); columns * rows];
        for o in openings {
            let (x, y) = center(&o.bbox);
            cells[cell(y) * columns + cell(x)].push(o);
        }
        Self {
            cells,
            columns,
            rows,
        }
    }

    /// The median area of the whole openings around `o` (within three times its size), or
    /// `None` when too few are there to judge it by.
    fn median_around(&self, o: &Opening, cfg: &HoleConfig) -> Option<f64> {
        let (cx, cy) = center(&o.bbox);
        let reach = (3.0 * o.bbox[2].max(o.bbox[3]) as f64).max(CELL_PX);
        let span = |c: f64, n: usize| {
            let lo = ((c - reach).max(0.0) / CELL_PX) as usize;
            let hi = (((c + reach).max(0.0) / CELL_PX) as usize).min(n - 1);
            lo..=hi
        };
        let mut areas = Vec::new();
        for row in span(cy, self.rows) {
            for column in span(cx, self.columns) {
                areas.extend(
                    self.cells[row * self.columns + column]
                        .iter()
                        .filter(|n| n.bbox != o.bbox)
                        .filter(|n| {
                            let (x, y) = center(&n.bbox);
                            (x - cx).abs() <= reach && (y - cy).abs() <= reach
                        })
                        .map(|n| n.area),
                );
            }
        }
        if areas.len() < cfg.min_openings {
            return None;
        }
        areas.sort_unstable();
        Some(areas[areas.len() / 2] as f64)
    }
}
