//! How much of the net the camera saw: of what the operator asked to inspect, of each pen,
//! and of each face and band of it, from the grids of cells perception keeps
//! ([`CoverageGrid`]); and the unrolled net as a picture (bearing by depth), seen and unseen
//! cells and the defects marked.

use std::collections::BTreeSet;
use std::f64::consts::TAU;
use std::fmt::Write as _;

use aquachat_runtime::msg::{Coverage, CoverageGrid, MissionSummary};
use aquachat_runtime::plan::{Action, Band, DefectKind, Region};
use aquachat_runtime::site::{Pen, Site};
use serde::Serialize;

use super::Finding;

/// The figures.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct CoverageFigures {
    /// The share of the net the plan's inspections asked for that was imaged, 0..1; `None`
    /// when nothing was asked or perception kept no grid of it.
    pub requested: Option<f64>,
    /// Each pen perception reported on.
    pub pens: Vec<PenCoverage>,
}

/// One pen's coverage.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct PenCoverage {
    /// The pen.
    pub pen: String,
    /// The share of its net imaged, 0..1.
    pub fraction: f64,
    /// Per face and band, when there is a grid.
    pub regions: Vec<RegionCoverage>,
}

/// One face and band of a pen.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct RegionCoverage {
    /// `north`, `east`, `south`, `west`; `panel` for a panel.
    pub face: String,
    /// `top`, `middle`, `bottom`.
    pub band: String,
    /// The share imaged, 0..1.
    pub fraction: f64,
}

/// The face of a bearing (rad, 0 north, clockwise), as a farmer names the sides of a pen.
pub fn face_of(bearing: f64) -> &'static str {
    match bearing.to_degrees().rem_euclid(360.0) {
        b if !(45.0..315.0).contains(&b) => "north",
        b if b < 135.0 => "east",
        b if b < 225.0 => "south",
        _ => "west",
    }
}

/// The band (top, middle, bottom third) of a depth on `pen`.
pub fn band_of(pen: &Pen, depth: f64) -> &'static str {
    let (_, top_end) = pen.band_range(Band::Top);
    let (_, middle_end) = pen.band_range(Band::Middle);
    if depth <= top_end {
        "top"
    } else if depth <= middle_end {
        "middle"
    } else {
        "bottom"
    }
}

/// Every cell of `grid` on `pen`: (column, row, along, depth).
fn cells<'a>(
    grid: &'a CoverageGrid,
    pen: &'a Pen,
) -> impl Iterator<Item = (u32, u32, f64, f64)> + 'a {
    (0..grid.columns).flat_map(move |c| {
        (0..grid.rows).map(move |r| {
            let (along, depth) = grid.cell_center(pen, c, r);
            (c, r, along, depth)
        })
    })
}

impl CoverageFigures {
    /// The figures of `summary` in `site`.
    pub fn new(summary: &MissionSummary, site: &Site) -> Self {
        let grids: Vec<(&Coverage, &Pen, &CoverageGrid)> = (summary.coverage.iter())
            .filter_map(|c| Some((c, site.pen(&c.pen)?, c.grid.as_ref()?)))
            .collect();
        let pens = summary
            .coverage
            .iter()
            .map(|c| PenCoverage {
                pen: c.pen.clone(),
                fraction: c.fraction,
                regions: (grids.iter())
                    .find(|(g, _, _)| g.pen == c.pen)
                    .map(|(_, pen, grid)| regions(pen, grid))
                    .unwrap_or_default(),
            })
            .collect();
        Self {
            requested: requested(summary, &grids),
            pens,
        }
    }
}

fn regions(pen: &Pen, grid: &CoverageGrid) -> Vec<RegionCoverage> {
    let faces: &[&str] = match pen {
        Pen::Cylinder { .. } => &["north", "east", "south", "west"],
        Pen::Panel { .. } => &["panel"],
    };
    let mut out = Vec::new();
    for face in faces {
        for band in ["top", "middle", "bottom"] {
            let (mut all, mut seen) = (0usize, 0usize);
            for (c, r, along, depth) in cells(grid, pen) {
                let on_face = match pen {
                    Pen::Cylinder { .. } => face_of(along) == *face,
                    Pen::Panel { .. } => true,
                };
                if on_face && band_of(pen, depth) == band {
                    all += 1;
                    seen += usize::from(grid.is_seen(c, r));
                }
            }
            if all > 0 {
                out.push(RegionCoverage {
                    face: face.to_string(),
                    band: band.to_string(),
                    fraction: seen as f64 / all as f64,
                });
            }
        }
    }
    out
}

/// The share of the cells the plan's inspections asked for that were imaged. A region that
/// names no pen means the one flown to, which only the flight knew: here, any pen it may
/// mean that the camera saw some of (or, none seen, the first).
fn requested(summary: &MissionSummary, grids: &[(&Coverage, &Pen, &CoverageGrid)]) -> Option<f64> {
    let asked: Vec<&Region> = (summary.plan.iter())
        .flat_map(|p| p.actions.iter())
        .filter_map(|a| match a {
            Action::Inspect { region, .. } => Some(region),
            _ => None,
        })
        .collect();
    let mut cells_asked: BTreeSet<(usize, u32, u32)> = BTreeSet::new();
    for region in &asked {
        let candidates: Vec<usize> = (grids.iter().enumerate())
            .filter(|(_, (c, _, _))| region.cage.as_deref().is_none_or(|id| c.pen == id))
            .map(|(i, _)| i)
            .collect();
        let seen_some: Vec<usize> = (candidates.iter().copied())
            .filter(|&i| grids[i].2.seen.iter().any(|s| *s))
            .collect();
        let meant = if region.cage.is_some() {
            candidates
        } else if seen_some.is_empty() {
            candidates.into_iter().take(1).collect()
        } else {
            seen_some
        };
        for i in meant {
            let (_, pen, grid) = grids[i];
            for (c, r, _, _) in cells(grid, pen) {
                if grid.in_region(pen, region, c, r) {
                    cells_asked.insert((i, c, r));
                }
            }
        }
    }
    if cells_asked.is_empty() {
        return None;
    }
    let seen = (cells_asked.iter())
        .filter(|&&(i, c, r)| grids[i].2.is_seen(c, r))
        .count();
    Some(seen as f64 / cells_asked.len() as f64)
}

/// The unrolled net of `pen` as an SVG: a cell per rectangle, seen ones green, the defects
/// of `findings` on it marked (red a hole, orange fouling), each with its number in the
/// report (its index, from 0).
pub fn net_map(pen: &Pen, grid: &CoverageGrid, findings: &[(usize, &Finding)]) -> String {
    let (cols, rows) = (grid.columns.max(1), grid.rows.max(1));
    let cell = (640.0 / f64::from(cols)).clamp(4.0, 16.0);
    let (left, top) = (40.0, 20.0);
    let (w, h) = (f64::from(cols) * cell, f64::from(rows) * cell);
    let mut s = String::new();
    // Writing to a String cannot fail; the results are ignored for that reason only.
    let _ = write!(
        s,
        "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"{width:.0}\" height=\"{height:.0}\" viewBox=\"0 0 {width:.0} {height:.0}\" font-family=\"sans-serif\" font-size=\"11\">",
        width = left + w + 10.0,
        height = top + h + 30.0
    );
    for (c, r, _, _) in cells(grid, pen) {
        let fill = if grid.is_seen(c, r) { "#4a9" } else { "#ccc" };
        let _ = write!(
            s,
            "<rect x=\"{:.1}\" y=\"{:.1}\" width=\"{cell:.1}\" height=\"{cell:.1}\" fill=\"{fill}\" stroke=\"#fff\" stroke-width=\"0.5\"/>",
            left + f64::from(c) * cell,
            top + f64::from(r) * cell
        );
    }
    let (z_top, z_bottom) = pen.depth_range();
    let y_of = |depth: f64| top + (depth - z_top) / (z_bottom - z_top).max(1e-9) * h;
    let x_of = |along: f64| match pen {
        Pen::Cylinder { .. } => left + along.rem_euclid(TAU) / TAU * w,
        Pen::Panel { width_m, .. } => left + (along / width_m.max(1e-9) + 0.5) * w,
    };
    if let Pen::Cylinder { .. } = pen {
        for (deg, name) in [(0.0, "N"), (90.0, "E"), (180.0, "S"), (270.0, "W")] {
            let x = x_of(f64::to_radians(deg));
            let _ = write!(
                s,
                "<text x=\"{x:.1}\" y=\"{:.1}\" text-anchor=\"middle\">{name}</text>",
                top + h + 14.0
            );
        }
    }
    for depth in [z_top, (z_top + z_bottom) / 2.0, z_bottom] {
        let _ = write!(
            s,
            "<text x=\"{:.1}\" y=\"{:.1}\" text-anchor=\"end\">{depth:.1} m</text>",
            left - 4.0,
            y_of(depth) + 4.0
        );
    }
    for &(i, f) in findings {
        // Placed by bearing: round pens only (a panel's findings are listed, not drawn).
        let (Pen::Cylinder { .. }, Some(bearing)) = (pen, f.bearing_deg) else {
            continue;
        };
        let along = bearing.to_radians();
        let colour = if f.kind == DefectKind::Hole {
            "#d22"
        } else {
            "#e90"
        };
        let (x, y) = (x_of(along), y_of(f.depth_m));
        let _ = write!(
            s,
            "<circle cx=\"{x:.1}\" cy=\"{y:.1}\" r=\"6\" fill=\"{colour}\" stroke=\"#000\"/><text x=\"{:.1}\" y=\"{:.1}\" font-weight=\"bold\">{}</text>",
            x + 8.0,
            y + 4.0,
            i + 1
        );
    }
    let _ = write!(s, "</svg>");
    s
}

/// The unrolled net of `grid` as text, a character a cell (`#` seen, `.` not), a row a line.
pub fn net_text(grid: &CoverageGrid) -> String {
    let mut t = String::new();
    for r in 0..grid.rows {
        for c in 0..grid.columns {
            t.push(if grid.is_seen(c, r) { '#' } else { '.' });
        }
        t.push('\n');
    }
    t
}
