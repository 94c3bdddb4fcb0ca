//! Thruster allocation (wrench to per-thruster thrust) and the thrusters' first-order lag.

use nalgebra::{DMatrix, Vector3, Vector6};

use super::params::Params;

/// Body axes of the normalised wrench `[surge, sway, heave, yaw]` within the 6-DoF tau.
const WRENCH_AXES: [usize; 4] = [0, 1, 2, 5];

/// Maps a demanded body wrench onto the thrusters by pseudo-inverse and scales the whole
/// result down, when a thruster would saturate, so the delivered wrench keeps its direction.
#[derive(Debug, Clone)]
pub struct Allocator {
    /// Wrench of each thruster per newton of thrust: column `i` of the configuration matrix.
    columns: Vec<Vector6<f64>>,
    /// Row `i` of the pseudo-inverse: thrust of thruster `i` per unit of each tau axis.
    /// Uncontrolled axes have zero entries, so their demand is ignored.
    inverse_rows: Vec<Vector6<f64>>,
    forward_max_n: f64,
    reverse_max_n: f64,
    authority: [f64; 4],
}

impl Allocator {
    /// Builds the configuration matrix from the thruster layout and its pseudo-inverse over
    /// the controlled axes.
    pub fn new(params: &Params) -> Self {
        let columns: Vec<Vector6<f64>> = params
            .thrusters
            .iter()
            .map(|t| {
                let position = Vector3::from(t.position_m);
                let direction = Vector3::from(t.direction).normalize();
                let moment = position.cross(&direction);
                Vector6::new(
                    direction.x,
                    direction.y,
                    direction.z,
                    moment.x,
                    moment.y,
                    moment.z,
                )
            })
            .collect();
        let controlled: Vec<usize> = (0..6).filter(|&a| params.controlled_axes[a]).collect();
        let n = columns.len();
        let matrix = DMatrix::from_fn(controlled.len(), n, |row, col| {
            columns[col][controlled[row]]
        });
        // Nothing to invert, or a failed SVD, leaves an all-zero inverse: no thrust rather
        // than a panic.
        let pinv = if matrix.is_empty() {
            DMatrix::zeros(n, controlled.len())
        } else {
            matrix
                .pseudo_inverse(1e-9)
                .unwrap_or_else(|_| DMatrix::zeros(n, controlled.len()))
        };
        let inverse_rows = (0..n)
            .map(|i| {
                let mut row = Vector6::zeros();
                for (k, &axis) in controlled.iter().enumerate() {
                    row[axis] = pinv[(i, k)];
                }
                row
            })
            .collect();
        let mut allocator = Self {
            columns,
            inverse_rows,
            forward_max_n: params.thrust_forward_max_n,
            reverse_max_n: params.thrust_reverse_max_n,
            authority: [0.0; 4],
        };
        allocator.authority = WRENCH_AXES.map(|axis| allocator.axis_authority(axis));
        allocator
    }

    /// Number of thrusters.
    pub fn thruster_count(&self) -> usize {
        self.columns.len()
    }

    /// Largest force (N) or torque (N m) on each of surge, sway, heave and yaw alone that
    /// the allocation delivers in *both* directions without saturating. The T200 pushes
    /// harder forward than in reverse, so the weaker side sets it; that keeps
    /// `normalised * authority` reachable for every sign.
    pub fn authority(&self) -> [f64; 4] {
        self.authority
    }

    fn axis_authority(&self, axis: usize) -> f64 {
        let mut unit = Vector6::zeros();
        unit[axis] = 1.0;
        let positive = self.saturation_scale(&self.unscaled(&unit));
        let negative = self.saturation_scale(&self.unscaled(&-unit));
        let authority = positive.min(negative);
        // No thruster acts on the axis at all: it has none.
        if authority.is_finite() {
            authority
        } else {
            0.0
        }
    }

    /// The body wrench for a normalised `[surge, sway, heave, yaw]` demand: each component
    /// clamped to [-1, 1] (NaN counts as 0) times the authority; roll and pitch demand zero
    /// because the vehicle is passively stable in both.
    pub fn wrench_from_normalised(&self, normalised: [f64; 4]) -> Vector6<f64> {
        let mut tau = Vector6::zeros();
        for ((axis, demand), authority) in WRENCH_AXES.iter().zip(normalised).zip(self.authority) {
            tau[*axis] = sanitise_unit(demand) * authority;
        }
        tau
    }

    /// Per-thruster thrust (N) for `tau`, scaled down as a whole if any thruster would
    /// exceed its forward or reverse limit. Writes into `thrusts` (length `thruster_count`).
    pub fn allocate_into(&self, tau: &Vector6<f64>, thrusts: &mut [f64]) {
        let tau = tau.map(|x| if x.is_finite() { x } else { 0.0 });
        for (out, row) in thrusts.iter_mut().zip(&self.inverse_rows) {
            *out = row.dot(&tau);
        }
        let scale = self.saturation_scale(thrusts);
        if scale < 1.0 {
            for out in thrusts.iter_mut() {
                *out *= scale;
            }
        }
    }

    /// As `allocate_into`, returning a new vector.
    pub fn allocate(&self, tau: &Vector6<f64>) -> Vec<f64> {
        let mut thrusts = vec![0.0; self.columns.len()];
        self.allocate_into(tau, &mut thrusts);
        thrusts
    }

    /// The body wrench that `thrusts` (N, one per thruster) exert about the CG.
    pub fn wrench_of(&self, thrusts: &[f64]) -> Vector6<f64> {
        self.columns
            .iter()
            .zip(thrusts)
            .fold(Vector6::zeros(), |sum, (column, f)| sum + column * *f)
    }

    fn unscaled(&self, tau: &Vector6<f64>) -> Vec<f64> {
        self.inverse_rows.iter().map(|row| row.dot(tau)).collect()
    }

    /// The largest factor `s` such that `s * thrusts` respects every limit (infinite when
    /// all thrusts are zero).
    fn saturation_scale(&self, thrusts: &[f64]) -> f64 {
        thrusts.iter().fold(f64::INFINITY, |scale, &f| {
            let limit = if f > 0.0 {
                self.forward_max_n / f
            } else if f < 0.0 {
                self.reverse_max_n / -f
            } else {
                f64::INFINITY
            };
            scale.min(limit)
        })
    }
}

/// Clamps to [-1, 1]; NaN becomes 0 (a lost or corrupt command must not move the vehicle).
pub(super) fn sanitise_unit(x: f64) -> f64 {
    if x.is_nan() { 0.0 } else { x.clamp(-1.0, 1.0) }
}

/// The thrusters' delivered thrust, following commands through a first-order lag.
#[derive(Debug, Clone)]
pub struct ThrusterBank {
    commanded: Vec<f64>,
    actual: Vec<f64>,
    mean: Vec<f64>,
    time_constant_s: f64,
    /// `(dt, 1 - e^{-dt/T}, 1 - (T/dt)(1 - e^{-dt/T}))` of the last step: the share of the
    /// gap to the command closed by the step's end and, on average, over the step. dt
    /// rarely changes and exp is not free.
    cache: (f64, f64, f64),
}

impl ThrusterBank {
    /// `count` thrusters at rest with lag `time_constant_s` (0 = none).
    pub fn new(count: usize, time_constant_s: f64) -> Self {
        Self {
            commanded: vec![0.0; count],
            actual: vec![0.0; count],
            mean: vec![0.0; count],
            time_constant_s,
            cache: (f64::NAN, 0.0, 0.0),
        }
    }

    /// Commanded thrust per thruster, N, for writing by the allocator.
    pub fn commanded_mut(&mut self) -> &mut [f64] {
        &mut self.commanded
    }

    /// Commanded thrust per thruster, N.
    pub fn commanded(&self) -> &[f64] {
        &self.commanded
    }

    /// Delivered thrust per thruster at the end of the last step, N.
    pub fn actual(&self) -> &[f64] {
        &self.actual
    }

    /// Delivered thrust per thruster averaged over the last step, N: holding this over
    /// the step gives the vehicle the exact impulse of the lagging thrust, so the answer
    /// does not depend on the step size at first order.
    pub fn mean(&self) -> &[f64] {
        &self.mean
    }

    /// Advances the lag by `dt` with the exact solution of `T f' = f_cmd - f`; a
    /// non-positive or non-finite `dt` does nothing.
    pub fn step(&mut self, dt: f64) {
        if !(dt.is_finite() && dt > 0.0) {
            return;
        }
        if self.cache.0 != dt {
            self.cache = if self.time_constant_s > 0.0 {
                let blend = 1.0 - (-dt / self.time_constant_s).exp();
                (dt, blend, 1.0 - blend * self.time_constant_s / dt)
            } else {
                (dt, 1.0, 1.0)
            };
        }
        let (_, blend, mean_blend) = self.cache;
        let lanes = self
            .actual
            .iter_mut()
            .zip(&mut self.mean)
            .zip(&self.commanded);
        for ((actual, mean), commanded) in lanes {
            let gap = commanded - *actual;
            *mean = *actual + gap * mean_blend;
            *actual += gap * blend;
        }
    }
}
