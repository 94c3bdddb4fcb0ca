//! Reading a net out of a frame: which pixels are twine, and the openings between them.
//!
//! After the classical mesh-opening method (Zhao et al. 2020, "Net hole detection ..."): the
//! water seen through the mesh is the darkest thing in the frame (its level `O`, a low
//! quantile); a pixel is twine when it is brighter than part of the way from `O` to the brightest
//! pixel near it. Where the brightest pixel near is hardly above `O` there is no twine to see
//! (inside a hole, past the net, a net too far or too murky): those pixels are open too.
//! The openings are the 4-connected regions that are not twine; those that touch the frame's
//! edge are cut off by it and are not measured.

use crate::gray::GrayImage;

/// How a frame is read.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct MeshConfig {
    /// The neighbourhood the brightest pixel is sought in, px (odd).
    pub window_px: usize,
    /// The least difference between twine and water that counts as seeing the net, of full
    /// scale (about 15 grey levels of 255: well above a sensor's noise).
    pub min_contrast: f32,
    /// A pixel is twine above this fraction of the way from the water to the brightest pixel
    /// near it. Below a half: a twine thinner than a pixel, falling between two, lights each
    /// of them by half.
    pub twine_level: f32,
}

impl Default for MeshConfig {
    fn default() -> Self {
        Self {
            window_px: 9,
            min_contrast: 0.06,
            twine_level: 0.3,
        }
    }
}

/// One opening.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Opening {
    /// Pixels in it.
    pub area: usize,
    /// Its box: x, y, width, height.
    pub bbox: [usize; 4],
    /// It touches the frame's edge.
    pub cut: bool,
    /// Mean of its pixels.
    pub mean: f32,
}

/// A frame read as a net.
#[derive(Debug, Clone)]
pub struct MeshReading {
    /// The water's level, `O`.
    pub water: f32,
    /// The twine's level: a high quantile.
    pub twine: f32,
    /// Per pixel: twine or not.
    pub is_twine: Vec<bool>,
    /// Per pixel: the brightest pixel near it stands out from the water.
    pub seen: Vec<bool>,
    /// The openings.
    pub openings: Vec<Opening>,
}

/// Reads `img` as a net.
pub fn read(img: &GrayImage, cfg: &MeshConfig) -> MeshReading {
    let (w, h) = (img.width(), img.height());
    let water = img.quantile(0.05);
    let twine = img.quantile(0.95);
    let near_max = max_filter(img, cfg.window_px.max(1) / 2);
    let px = img.pixels();
    let seen: Vec<bool> = near_max
        .iter()
        .map(|m| m - water >= cfg.min_contrast)
        .collect();
    let is_twine: Vec<bool> = (0..w * h)
        .map(|i| seen[i] && px[i] > water + cfg.twine_level * (near_max[i] - water))
        .collect();
    let openings = label(w, h, &is_twine, px);
    MeshReading {
        water,
        twine,
        is_twine,
        seen,
        openings,
    }
}

/// The largest pixel within `r` of each pixel (a square window), edges clipped.
fn max_filter(img: &GrayImage, r: usize) -> Vec<f32> {
    let (w, h) = (img.width(), img.height());
    let px = img.pixels();
    let mut rows = vec![0.0f32; w * h];
    for y in 0..h {
        for x in 0..w {
            let (a, b) = (x.saturating_sub(r), (x + r).min(w - 1));
            rows[y * w + x] = px[y * w + a..=y * w + b]
                .iter()
                .copied()
                .fold(f32::MIN, f32::max);
        }
    }
    let mut out = vec![0.0f32; w * h];
    for y in 0..h {
        let (a, b) = (y.saturating_sub(r), (y + r).min(h - 1));
        for x in 0..w {
            out[y * w + x] = (a..=b).map(|yy| rows[yy * w + x]).fold(f32::MIN, f32::max);
        }
    }
    out
}

/// The 4-connected regions of pixels that are not twine.
fn label(w: usize, h: usize, is_twine: &[bool], px: &[f32]) -> Vec<Opening> {
    let mut done = vec![false; w * h];
    let mut openings = Vec::new();
    let mut stack = Vec::new();
    for start in 0..w * h {
        if is_twine[start] || done[start] {
            continue;
        }
        done[start] = true;
        stack.push(start);
        let (mut x0, mut y0, mut x1, mut y1) = (w, h, 0, 0);
        let (mut area, mut sum, mut cut) = (0usize, 0.0f64, false);
        while let Some(i) = stack.pop() {
            let (x, y) = (i % w, i / w);
            area += 1;
            sum += f64::from(px[i]);
            (x0, y0, x1, y1) = (x0.min(x), y0.min(y), x1.max(x), y1.max(y));
            cut |= x == 0 || y == 0 || x == w - 1 || y == h - 1;
            let mut visit = |j: usize| {
                if !is_twine[j] && !done[j] {
                    done[j] = true;
                    stack.push(j);
                }
            };
            if x > 0 {
                visit(i - 1);
            }
            if x + 1 < w {
                visit(i + 1);
            }
            if y > 0 {
                visit(i - w);
            }
            if y + 1 < h {
                visit(i + w);
            }
        }
        openings.push(Opening {
            area,
            bbox: [x0, y0, x1 - x0 + 1, y1 - y0 + 1],
            cut,
            mean: (sum / area as f64) as f32,
        });
    }
    openings
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A grid of bright lines every 6 px on a dark ground, 60 x 60.
    fn grid() -> GrayImage {
        let mut img = GrayImage::new(60, 60);
        for y in 0..60 {
            for x in 0..60 {
                let line = x % 6 == 0 || y % 6 == 0;
                img.set(x, y, if line { 0.8 } else { 0.2 });
            }
        }
        img
    }

    #[test]
    fn the_openings_of_a_grid_are_its_cells() {
        let r = read(&grid(), &MeshConfig::default());
        let inner: Vec<&Opening> = r.openings.iter().filter(|o| !o.cut).collect();
        assert!(inner.len() >= 81, "{}", inner.len());
        assert!(inner.iter().all(|o| o.area == 25), "5 x 5 px cells");
    }

    #[test]
    fn a_flat_frame_shows_no_twine() {
        let flat = GrayImage::from_pixels(10, 10, vec![0.3; 100]).expect("100 px");
        let r = read(&flat, &MeshConfig::default());
        assert!(r.is_twine.iter().all(|t| !t));
        assert_eq!(r.openings.len(), 1);
        assert!(r.openings[0].cut);
    }
}
