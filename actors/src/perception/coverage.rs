//! Net coverage: how much of each pen's net the camera has imaged.
//!
//! Each net is a grid of cells (bearing x depth on a cylinder, lateral x depth on a panel); a
//! cell is covered once its centre is in view of a frame (see [`Camera::sees`]) at an
//! incidence of at most `max_incidence_deg`: a net seen at a grazing angle shows no mesh.

use aquachat_runtime::msg::CoverageGrid;
use aquachat_runtime::site::{Pen, World};
use serde::Deserialize;

use super::camera::Camera;
use super::net::NetPoint;
use super::pose::VehiclePose;

/// `[perception.coverage]`.
#[derive(Debug, Clone, PartialEq, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct CoverageConfig {
    /// Cell width on a cylinder, degrees of bearing.
    pub cell_deg: f64,
    /// Cell height, and cell width on a panel, m.
    pub cell_m: f64,
    /// A cell seen more obliquely than this is not covered, degrees from head on.
    pub max_incidence_deg: f64,
    /// Publish a pen's coverage when it has grown by more than this fraction ...
    pub min_change: f64,
    /// ... or, if it grew at all, when this long has passed since the last publication, s.
    pub period_s: f64,
}

impl Default for CoverageConfig {
    fn default() -> Self {
        Self {
            cell_deg: 10.0,
            cell_m: 0.5,
            max_incidence_deg: 45.0,
            min_change: 0.01,
            period_s: 10.0,
        }
    }
}

/// Most cells along one side of a grid, so a huge pen with tiny cells stays affordable.
const MAX_CELLS_PER_SIDE: usize = 2000;

/// The grid of one pen.
#[derive(Debug, Clone)]
struct NetGrid {
    pen: Pen,
    columns: usize,
    rows: usize,
    /// Column by column, each from the top (as [`CoverageGrid`] lays them out).
    cells: Vec<NetPoint>,
    covered: Vec<bool>,
    count: usize,
}

impl NetGrid {
    fn new(pen: &Pen, cfg: &CoverageConfig) -> Self {
        let (top, bottom) = pen.depth_range();
        let (rows, row_h) = split(bottom - top, cfg.cell_m);
        let depth = |row: usize| top + (row as f64 + 0.5) * row_h;
        let mut cells = Vec::new();
        let columns = match pen {
            Pen::Cylinder {
                center, diameter_m, ..
            } => {
                let (cols, col_w) = split(std::f64::consts::TAU, cfg.cell_deg.to_radians());
                for col in 0..cols {
                    let bearing = (col as f64 + 0.5) * col_w;
                    for row in 0..rows {
                        cells.push(NetPoint::on_cylinder(
                            *center,
                            diameter_m / 2.0,
                            bearing,
                            depth(row),
                        ));
                    }
                }
                cols
            }
            Pen::Panel {
                top_center,
                width_m,
                facing_deg,
                ..
            } => {
                let (cols, col_w) = split(*width_m, cfg.cell_m);
                for col in 0..cols {
                    let lateral = -width_m / 2.0 + (col as f64 + 0.5) * col_w;
                    for row in 0..rows {
                        cells.push(NetPoint::on_panel(
                            top_center,
                            facing_deg.to_radians(),
                            lateral,
                            depth(row),
                        ));
                    }
                }
                cols
            }
        };
        Self {
            pen: pen.clone(),
            columns,
            rows,
            covered: vec![false; cells.len()],
            cells,
            count: 0,
        }
    }

    fn fraction(&self) -> f64 {
        if self.cells.is_empty() {
            0.0
        } else {
            self.count as f64 / self.cells.len() as f64
        }
    }
}

/// `length` cut into whole cells of about `cell`: (count, exact cell size).
fn split(length: f64, cell: f64) -> (usize, f64) {
    if !(length > 0.0 && cell > 0.0) {
        return (0, 0.0);
    }
    let n = ((length / cell).ceil() as usize).clamp(1, MAX_CELLS_PER_SIDE);
    (n, length / n as f64)
}

/// The coverage of every pen of the world.
#[derive(Debug, Clone)]
pub struct CoverageMap {
    grids: Vec<NetGrid>,
    min_facing_cos: f64,
}

impl CoverageMap {
    /// Empty grids over every pen of `world`.
    pub fn new(world: &World, cfg: &CoverageConfig) -> Self {
        Self {
            grids: world.pens.iter().map(|p| NetGrid::new(p, cfg)).collect(),
            min_facing_cos: cfg.max_incidence_deg.to_radians().cos(),
        }
    }

    /// Marks what one frame from `pose` images when the water lets the camera see `range_m`.
    pub fn observe(&mut self, camera: &Camera, pose: &VehiclePose, range_m: f64) {
        for grid in &mut self.grids {
            if grid.pen.distance_to_net(&pose.position).abs() > range_m {
                continue;
            }
            for (cell, covered) in grid.cells.iter().zip(grid.covered.iter_mut()) {
                if *covered {
                    continue;
                }
                let good = camera
                    .sees(pose, cell, range_m)
                    .is_some_and(|s| s.facing_cos >= self.min_facing_cos);
                if good {
                    *covered = true;
                    grid.count += 1;
                }
            }
        }
    }

    /// (pen id, fraction of its net covered), in the world's order.
    pub fn fractions(&self) -> impl Iterator<Item = (&str, f64)> {
        self.grids.iter().map(|g| (g.pen.id(), g.fraction()))
    }

    /// The cells of pen `index` (in the world's order) covered so far.
    pub fn grid(&self, index: usize) -> Option<CoverageGrid> {
        let g = self.grids.get(index)?;
        Some(CoverageGrid {
            columns: u32::try_from(g.columns).ok()?,
            rows: u32::try_from(g.rows).ok()?,
            seen: g.covered.clone(),
        })
    }
}

/// Decides when a pen's coverage is worth publishing: the first time, then when it has
/// grown by more than `min_change`, or grown at all and `period_s` has passed.
#[derive(Debug, Clone)]
pub struct CoverageThrottle {
    min_change: f64,
    period_s: f64,
    /// Per pen: the fraction last published and when.
    last: Vec<Option<(f64, f64)>>,
}

impl CoverageThrottle {
    /// A throttle for `pens` pens, nothing published yet.
    pub fn new(cfg: &CoverageConfig, pens: usize) -> Self {
        Self {
            min_change: cfg.min_change,
            period_s: cfg.period_s,
            last: vec![None; pens],
        }
    }

    /// True when pen `index` should be published now with `fraction`; records it if so.
    pub fn due(&mut self, index: usize, fraction: f64, now_s: f64) -> bool {
        let Some(slot) = self.last.get_mut(index) else {
            return false;
        };
        // The first figure goes out even when nothing is seen: that is news too (a mission
        // that saw none of a net can say so).
        let due = match *slot {
            None => true,
            Some((last_fraction, last_s)) => {
                let grown = fraction - last_fraction;
                grown > self.min_change || (grown > 0.0 && now_s - last_s >= self.period_s)
            }
        };
        if due {
            *slot = Some((fraction, now_s));
        }
        due
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use aquachat_runtime::msg::{Position, wrap_angle};
    use std::f64::consts::{FRAC_PI_4, PI, TAU};

    use super::super::fixtures::{cage, panel};
    use aquachat_runtime::site::CameraSpec;

    fn world(pen: Pen) -> World {
        super::super::fixtures::world(vec![pen], Vec::new())
    }

    /// A pose `radius` m from the cage's axis at `bearing`, depth `z`, facing the axis.
    fn facing_axis(radius: f64, bearing: f64, z: f64) -> VehiclePose {
        let p = Position::new(radius * bearing.cos(), radius * bearing.sin(), z);
        VehiclePose::level(p, wrap_angle(bearing + PI))
    }

    fn coverage_of(poses: impl Iterator<Item = VehiclePose>) -> f64 {
        let cfg = CoverageConfig::default();
        let mut map = CoverageMap::new(&world(cage()), &cfg);
        let camera = Camera::new(&CameraSpec::default());
        for pose in poses {
            map.observe(&camera, &pose, 8.0);
        }
        map.fractions().next().map_or(0.0, |(_, f)| f)
    }

    /// A helix of `turns` around the cage at r + 2 m, facing its axis, from `z0` to `z1`, a
    /// frame every 0.5 m of path.
    fn helix(turns: f64, z0: f64, z1: f64) -> impl Iterator<Item = VehiclePose> {
        let radius = 4.5;
        let steps = (turns * TAU * radius / 0.5) as usize;
        (0..=steps).map(move |k| {
            let s = k as f64 / steps as f64;
            facing_axis(radius, s * turns * TAU, z0 + (z1 - z0) * s)
        })
    }

    #[test]
    fn a_helix_around_the_cage_covers_nearly_all_of_it() {
        // 1 m to 4 m in 4 turns: all but wedges of the top and bottom rows, which the camera
        // sees only near where the helix starts and ends.
        let f = coverage_of(helix(4.0, 1.0, 4.0));
        assert!(f > 0.9 && f < 1.0, "helix covered {f}");
        assert!(coverage_of(helix(2.0, 1.0, 4.0)) < f, "fewer turns, less");
        // Half a metre from the rim and the bottom, every cell.
        assert_eq!(coverage_of(helix(4.0, 0.5, 4.5)), 1.0);
    }

    #[test]
    fn the_grid_says_which_cells_were_seen_where_they_are() {
        let cfg = CoverageConfig::default();
        let pen = cage();
        let mut map = CoverageMap::new(&world(pen.clone()), &cfg);
        let camera = Camera::new(&CameraSpec::default());
        // Facing the east face at 2.5 m deep.
        map.observe(&camera, &facing_axis(4.5, PI / 2.0, 2.5), 8.0);
        let grid = map.grid(0).expect("a grid");
        assert_eq!((grid.columns, grid.rows), (36, 10));
        assert_eq!(grid.seen.len(), 360);
        let seen: Vec<(f64, f64)> = (0..grid.columns)
            .flat_map(|c| (0..grid.rows).map(move |r| (c, r)))
            .filter(|&(c, r)| grid.is_seen(c, r))
            .map(|(c, r)| grid.cell_center(&pen, c, r))
            .collect();
        assert!(!seen.is_empty());
        for (bearing, depth) in seen {
            assert!((bearing - PI / 2.0).abs() < 0.8, "bearing {bearing}");
            assert!((depth - 2.5).abs() < 1.6, "depth {depth}");
        }
        assert!(map.grid(1).is_none());
    }

    #[test]
    fn one_face_covers_about_a_quarter() {
        // Rows over the north face (bearings -45..45 deg), 1 m to 4 m deep. The camera at the
        // face's edges also sees a strip of the neighbouring faces, so a little more.
        let mut poses = Vec::new();
        for row in 0..4 {
            for k in 0..=18 {
                let bearing = -FRAC_PI_4 + f64::from(k) / 18.0 * 2.0 * FRAC_PI_4;
                poses.push(facing_axis(4.5, bearing, 1.0 + f64::from(row)));
            }
        }
        let f = coverage_of(poses.into_iter());
        assert!((0.25..0.45).contains(&f), "one face covered {f}");
    }

    #[test]
    fn a_panel_swept_in_front_is_covered() {
        let cfg = CoverageConfig::default();
        let mut map = CoverageMap::new(&world(panel()), &cfg);
        let camera = Camera::new(&CameraSpec::default());
        for y in [-1.0, 0.0, 1.0] {
            map.observe(
                &camera,
                &VehiclePose::level(Position::new(-2.0, y, 1.2), 0.0),
                8.0,
            );
        }
        let f = map_fraction(&map);
        assert!(f > 0.9, "panel covered {f}");
        // From behind it sees nothing.
        let mut behind = CoverageMap::new(&world(panel()), &cfg);
        behind.observe(
            &camera,
            &VehiclePose::level(Position::new(2.0, 0.0, 1.2), PI),
            8.0,
        );
        assert_eq!(map_fraction(&behind), 0.0);
    }

    fn map_fraction(map: &CoverageMap) -> f64 {
        map.fractions().next().map_or(0.0, |(_, f)| f)
    }

    #[test]
    fn coverage_is_published_on_growth_or_after_a_while() {
        let mut t = CoverageThrottle::new(&CoverageConfig::default(), 1);
        assert!(t.due(0, 0.0, 0.0), "the first figure, nothing imaged yet");
        assert!(!t.due(0, 0.0, 0.5), "nothing new");
        assert!(t.due(0, 0.02, 1.0));
        assert!(!t.due(0, 0.025, 2.0), "small growth waits");
        assert!(t.due(0, 0.025, 11.0), "... until the period is over");
        assert!(!t.due(0, 0.025, 30.0), "no growth, no message");
        assert!(!t.due(5, 0.5, 30.0), "unknown pen");
    }
}
