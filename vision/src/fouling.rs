//! Fouling: where the mesh's openings are gone but the net is still seen.
//!
//! The frame is cut into cells. In a cell of clean net a good part of the pixels show the
//! water through the mesh; a fouled cell has few such pixels, yet high contrast (the growth is
//! grainy or bladed, unlike a net too far to resolve, which fades to an even grey). A cell is
//! fouled when its open share falls below a fraction of the median of the cells around it. Blades of
//! vegetation hang down, so they vary across the image more than along it; a crust of
//! biofouling is grainy both ways.

use crate::PixelDetection;
use crate::gray::GrayImage;
use crate::mesh::MeshReading;

use aquachat_runtime::plan::DefectKind;

/// How fouling is judged.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct FoulingConfig {
    /// Cell side, px.
    pub cell_px: usize,
    /// A pixel within this fraction of the way from the water to the twine shows water.
    pub water_band: f32,
    /// A cell is fouled when its open share is below this fraction of the median cell's.
    pub open_ratio: f64,
    /// Cells needed to judge: fewer and the frame does not show enough net.
    pub min_cells: usize,
    /// Horizontal over vertical gradient energy above which it is vegetation.
    pub blade_ratio: f64,
    /// The net around a cell: this many cells each way.
    pub neighbourhood_cells: usize,
    /// A patch closer than this many cells to the frame's edge is not judged.
    pub margin_cells: usize,
    /// A patch needs this many fouled cells: one alone is as likely the mesh seen at a slant.
    pub min_patch_cells: usize,
    /// Biofouling must be this many cells across and high: a strip one cell wide is the
    /// mesh aliased into a band (a moiré) where a curving net turns away from the camera.
    pub min_patch_side_cells: usize,
    /// A cell is seen well when the spread of its pixels (tenth to ninetieth percentile) is
    /// at least this share of the frame's twine-to-water contrast.
    pub min_spread: f32,
}

impl Default for FoulingConfig {
    fn default() -> Self {
        Self {
            cell_px: 12,
            water_band: 0.2,
            open_ratio: 0.35,
            min_cells: 8,
            blade_ratio: 2.0,
            min_spread: 0.5,
            neighbourhood_cells: 4,
            margin_cells: 2,
            min_patch_cells: 3,
            min_patch_side_cells: 2,
        }
    }
}

struct Cell {
    x: usize,
    y: usize,
    open: f64,
    seen: bool,
    blades: f64,
}

/// The fouled patches of a frame.
pub fn find(img: &GrayImage, reading: &MeshReading, cfg: &FoulingConfig) -> Vec<PixelDetection> {
    let (w, h, c) = (img.width(), img.height(), cfg.cell_px.max(2));
    let contrast = (reading.twine - reading.water).max(f32::EPSILON);
    let (cols, rows) = (w / c, h / c);
    // Row by row: the cell at (x, y) is `cells[y * cols + x]`.
    let mut cells = Vec::with_capacity(cols * rows);
    let mut values = Vec::with_capacity(c * c);
    for cy in 0..rows {
        for cx in 0..cols {
            let (mut open, mut gx, mut gy) = (0usize, 0.0f64, 0.0f64);
            values.clear();
            for y in cy * c..(cy + 1) * c {
                for x in cx * c..(cx + 1) * c {
                    let v = img.get(x, y);
                    values.push(v);
                    if (v - reading.water) / contrast <= cfg.water_band {
                        open += 1;
                    }
                    if x + 1 < w {
                        gx += f64::from(img.get(x + 1, y) - v).powi(2);
                    }
                    if y + 1 < h {
                        gy += f64::from(img.get(x, y + 1) - v).powi(2);
                    }
                }
            }
            let n = (c * c) as f64;
            let (n90, n10) = (values.len() * 9 / 10, values.len() / 10);
            let high = *values.select_nth_unstable_by(n90, f32::total_cmp).1;
            // The tenth percentile lies among those below the ninetieth.
            let low = *values[..n90].select_nth_unstable_by(n10, f32::total_cmp).1;
            let spread = high - low;
            cells.push(Cell {
                x: cx,
                y: cy,
                open: open as f64 / n,
                // Seen well: as much contrast inside the cell as between twine and water in
                // the frame at large (a net too far to resolve fades to an even grey).
                seen: spread / contrast >= cfg.min_spread,
                blades: gx / gy.max(1e-12),
            });
        }
    }
    let seen = cells.iter().filter(|c| c.seen).count();
    if seen < cfg.min_cells {
        return Vec::new();
    }
    // Each cell against the net around it: the mesh looks finer, and less water shows, where
    // the net is farther (the frame's edges, a pen's curve), and that changes slowly; fouling
    // is a sudden lack.
    let r = cfg.neighbourhood_cells;
    let near = |cell: &Cell, r: usize| {
        let (x0, x1) = (cell.x.saturating_sub(r), (cell.x + r).min(cols - 1));
        let (y0, y1) = (cell.y.saturating_sub(r), (cell.y + r).min(rows - 1));
        let cells = &cells;
        (y0..=y1).flat_map(move |y| cells[y * cols + x0..=y * cols + x1].iter())
    };
    let reference = |cell: &Cell| -> Option<f64> {
        let mut around: Vec<f64> = near(cell, r).filter(|o| o.seen).map(|o| o.open).collect();
        if around.len() < cfg.min_cells {
            return None;
        }
        let middle = around.len() / 2;
        Some(*around.select_nth_unstable_by(middle, f64::total_cmp).1)
    };
    // Inside the net as the frame shows it: next to open water (past a pen's silhouette,
    // above its rim) the net is seen edge-on, its mesh squeezed shut.
    let inside = |cell: &Cell| {
        (cell.x > 0 && cell.y > 0 && cell.x + 1 < cols && cell.y + 1 < rows)
            && near(cell, 1).all(|o| o.seen)
    };
    // Each fouled cell with the open share of the net around it.
    let fouled: Vec<(&Cell, f64)> = cells
        .iter()
        .filter(|c| c.seen && inside(c))
        .filter_map(|c| {
            // Hardly any water shows around: a net too far to resolve, or all of it fouled;
            // this frame cannot tell them apart.
            let m = reference(c)?;
            (m > 0.05 && c.open < cfg.open_ratio * m).then_some((c, m))
        })
        .collect();
    group(&fouled, (c, cols, rows), cfg)
}

/// Fouled cells at most a cell apart make one patch (blades leave clean gaps between them).
fn group(
    fouled: &[(&Cell, f64)],
    (c, cols, rows): (usize, usize, usize),
    cfg: &FoulingConfig,
) -> Vec<PixelDetection> {
    let mut taken = vec![false; fouled.len()];
    let mut out = Vec::new();
    for start in 0..fouled.len() {
        if taken[start] {
            continue;
        }
        taken[start] = true;
        let mut members = vec![start];
        let mut k = 0;
        while k < members.len() {
            let a = fouled[members[k]].0;
            for (j, (b, _)) in fouled.iter().enumerate() {
                if !taken[j] && a.x.abs_diff(b.x) <= 2 && a.y.abs_diff(b.y) <= 2 {
                    taken[j] = true;
                    members.push(j);
                }
            }
            k += 1;
        }
        let cells: Vec<&Cell> = members.iter().map(|&i| fouled[i].0).collect();
        let median = members.iter().map(|&i| fouled[i].1).sum::<f64>() / members.len() as f64;
        let x0 = cells.iter().map(|c| c.x).min().unwrap_or(0);
        let y0 = cells.iter().map(|c| c.y).min().unwrap_or(0);
        let x1 = cells.iter().map(|c| c.x).max().unwrap_or(0);
        let y1 = cells.iter().map(|c| c.y).max().unwrap_or(0);
        // Judged only with net all round it in the frame: at the frame's edges a curving net
        // is seen edge-on, its mesh squeezed shut, and looks fouled.
        let m = cfg.margin_cells;
        if cells.len() < cfg.min_patch_cells || x0 < m || y0 < m || x1 + m >= cols || y1 + m >= rows
        {
            continue;
        }
        let blades = cells.iter().map(|c| c.blades).sum::<f64>() / cells.len() as f64;
        let open = cells.iter().map(|c| c.open).sum::<f64>() / cells.len() as f64;
        let kind = if blades >= cfg.blade_ratio {
            DefectKind::Vegetation
        } else {
            DefectKind::Biofouling
        };
        // A crust is a patch; a strip of it one cell wide is the mesh's moiré. Blades hang
        // in strips of their own, and are told apart by their grain.
        let side = cfg.min_patch_side_cells;
        if kind == DefectKind::Biofouling && (x1 + 1 - x0 < side || y1 + 1 - y0 < side) {
            continue;
        }
        // Surer the more cells and the less water shows through them.
        let confidence = (0.4 + 0.1 * cells.len() as f64 + 0.4 * (1.0 - open / median)).min(0.95);
        out.push(PixelDetection {
            kind,
            bbox: [x0 * c, y0 * c, (x1 - x0 + 1) * c, (y1 - y0 + 1) * c],
            confidence,
        });
    }
    out
}
