//! The Fossen 6-DoF equations of motion and their RK4 integration.

use nalgebra::{Matrix3, Matrix6, Quaternion, UnitQuaternion, Vector3, Vector6};

use super::params::Params;

/// The vehicle's true state.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct State {
    /// Position of the CG in NED, m.
    pub position: Vector3<f64>,
    /// Body-to-world rotation.
    pub attitude: UnitQuaternion<f64>,
    /// `[u, v, w, p, q, r]`: body velocity over ground (m/s) and body rates (rad/s).
    pub nu: Vector6<f64>,
}

impl State {
    /// At rest at `position` (NED, m) heading `yaw` (rad), level.
    pub fn at_rest(position: Vector3<f64>, yaw: f64) -> Self {
        Self {
            position,
            attitude: UnitQuaternion::from_euler_angles(0.0, 0.0, yaw),
            nu: Vector6::zeros(),
        }
    }

    /// ZYX Euler angles `[roll, pitch, yaw]`, rad; yaw in (-pi, pi].
    pub fn euler(&self) -> [f64; 3] {
        let (roll, pitch, yaw) = self.attitude.euler_angles();
        [roll, pitch, yaw]
    }

    /// Body linear velocity over ground `[u, v, w]`, m/s.
    pub fn body_velocity(&self) -> Vector3<f64> {
        self.nu.fixed_rows::<3>(0).into_owned()
    }

    /// Body angular rates `[p, q, r]`, rad/s.
    pub fn rates(&self) -> Vector3<f64> {
        self.nu.fixed_rows::<3>(3).into_owned()
    }

    /// Velocity over ground in NED, m/s.
    pub fn world_velocity(&self) -> Vector3<f64> {
        self.attitude * self.body_velocity()
    }
}

/// Time derivative of a state. The attitude part is the derivative of the quaternion's four
/// coordinates, so RK4 can add it like any vector before renormalising.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Derivative {
    /// NED velocity, m/s.
    pub position: Vector3<f64>,
    /// `0.5 q ⊗ (0, omega)`.
    pub attitude: Quaternion<f64>,
    /// Body acceleration `nu_dot`.
    pub nu: Vector6<f64>,
}

/// The model's constant matrices, built once from `Params`.
#[derive(Debug, Clone)]
pub struct Model {
    mass_kg: f64,
    added_linear: Vector3<f64>,
    /// Inertia plus rotational added mass, `I + A22`, kg m^2.
    rotational_mass: Vector3<f64>,
    linear_damping: Vector6<f64>,
    quadratic_damping: Vector6<f64>,
    weight_n: f64,
    buoyancy_n: f64,
    buoyancy_centre: Vector3<f64>,
    hull_height_m: f64,
    mass_matrix: Matrix6<f64>,
    /// `M` is diagonal here (see `new`), so its inverse is too: 6 divisions, not a 6x6 product.
    inverse_mass_diagonal: Vector6<f64>,
}

/// The RK4 stage state: the quaternion is not unit between stages.
#[derive(Clone, Copy)]
struct Stage {
    position: Vector3<f64>,
    attitude: Quaternion<f64>,
    nu: Vector6<f64>,
}

impl Stage {
    fn advanced(&self, d: &Derivative, h: f64) -> Self {
        Self {
            position: self.position + d.position * h,
            attitude: self.attitude + d.attitude * h,
            nu: self.nu + d.nu * h,
        }
    }
}

impl Model {
    /// Builds the model; `params` should have passed `Params::validate`.
    pub fn new(params: &Params) -> Self {
        let [ix, iy, iz] = params.inertia_kg_m2;
        let m = params.mass_kg;
        let a = Vector6::from_column_slice(&params.added_mass);
        // CG at the origin and principal axes make M_RB diagonal; the sources give M_A
        // diagonal (port/starboard, fore/aft and top/bottom symmetry).
        let diagonal = Vector6::new(m, m, m, ix, iy, iz) + a;
        Self {
            mass_kg: m,
            added_linear: a.fixed_rows::<3>(0).into_owned(),
            rotational_mass: Vector3::new(ix, iy, iz) + a.fixed_rows::<3>(3),
            linear_damping: Vector6::from_column_slice(&params.linear_damping),
            quadratic_damping: Vector6::from_column_slice(&params.quadratic_damping),
            weight_n: params.weight_n(),
            buoyancy_n: params.buoyancy_n(),
            buoyancy_centre: Vector3::from(params.buoyancy_centre_m),
            hull_height_m: params.hull_height_m,
            mass_matrix: Matrix6::from_diagonal(&diagonal),
            // A zero mass (unvalidated params) freezes that axis rather than dividing by 0.
            inverse_mass_diagonal: diagonal.map(|x| if x > 0.0 { 1.0 / x } else { 0.0 }),
        }
    }

    /// `(eta_dot, nu_dot)` for body wrench `tau` (N, N m) and water velocity
    /// `current_ned` (m/s, irrotational, constant over the step).
    pub fn derivatives(
        &self,
        state: &State,
        tau: &Vector6<f64>,
        current_ned: &Vector3<f64>,
    ) -> Derivative {
        let stage = Stage {
            position: state.position,
            attitude: *state.attitude.quaternion(),
            nu: state.nu,
        };
        self.stage_derivatives(&stage, tau, current_ned)
    }

    fn stage_derivatives(
        &self,
        s: &Stage,
        tau: &Vector6<f64>,
        current_ned: &Vector3<f64>,
    ) -> Derivative {
        let rotation = rotation_matrix(&s.attitude);
        let v = Vector3::new(s.nu[0], s.nu[1], s.nu[2]);
        let w = Vector3::new(s.nu[3], s.nu[4], s.nu[5]);
        let current_body = rotation.tr_mul(current_ned);
        let v_r = v - current_body;

        // Coriolis and centripetal terms, rigid body (velocity-independent parametrisation,
        // CG at origin) and added mass on the relative velocity, grouped to share crosses:
        // C_RB(nu) nu + C_A(nu_r) nu_r =
        //   [w x (m v + A11 v_r);  v_r x (A11 v_r) + w x ((I + A22) w)].
        let added_v = self.added_linear.component_mul(&v_r);
        let coriolis_force = w.cross(&(v * self.mass_kg + added_v));
        let coriolis_moment =
            v_r.cross(&added_v) + w.cross(&self.rotational_mass.component_mul(&w));

        // Forces the vehicle feels (the negative of Fossen's g(eta)). R^T e_z, the world's
        // down in the body, is R's third row.
        let buoyancy = self.buoyancy_n * self.submerged_fraction(s.position.z);
        let down_body = Vector3::new(rotation[(2, 0)], rotation[(2, 1)], rotation[(2, 2)]);
        let restoring_force = down_body * (self.weight_n - buoyancy);
        let restoring_moment = self.buoyancy_centre.cross(&down_body) * -buoyancy;

        // The body sees a constant NED current turn as it rotates: d/dt(R^T v_c) = v_c x w.
        // Only the added mass feels that acceleration (M_RB acts on nu, M_A on nu_r).
        let current_inertia = self.added_linear.component_mul(&current_body.cross(&w));

        let force = tau.fixed_rows::<3>(0) - coriolis_force + restoring_force + current_inertia;
        let moment = tau.fixed_rows::<3>(3) - coriolis_moment + restoring_moment;
        let nu_r = Vector6::new(v_r.x, v_r.y, v_r.z, w.x, w.y, w.z);
        let generalised = Vector6::new(force.x, force.y, force.z, moment.x, moment.y, moment.z);
        let mut nu_dot = Vector6::zeros();
        for i in 0..6 {
            let damping =
                (self.linear_damping[i] + self.quadratic_damping[i] * nu_r[i].abs()) * nu_r[i];
            nu_dot[i] = (generalised[i] - damping) * self.inverse_mass_diagonal[i];
        }

        Derivative {
            position: rotation * v,
            attitude: s.attitude * Quaternion::new(0.0, w.x, w.y, w.z) * 0.5,
            nu: nu_dot,
        }
    }

    /// Share of the hull under water at CG depth `z`: a box-shaped hull crossing the
    /// surface (waves, and the surface's effect on added mass and damping, ignored).
    fn submerged_fraction(&self, z: f64) -> f64 {
        if self.hull_height_m > 0.0 {
            (z / self.hull_height_m + 0.5).clamp(0.0, 1.0)
        } else {
            1.0
        }
    }

    /// One classical RK4 step of `dt` seconds with `tau` and the current held constant,
    /// then the quaternion is renormalised.
    pub fn step_rk4(
        &self,
        state: &State,
        tau: &Vector6<f64>,
        current_ned: &Vector3<f64>,
        dt: f64,
    ) -> State {
        let s0 = Stage {
            position: state.position,
            attitude: *state.attitude.quaternion(),
            nu: state.nu,
        };
        let k1 = self.stage_derivatives(&s0, tau, current_ned);
        let k2 = self.stage_derivatives(&s0.advanced(&k1, dt / 2.0), tau, current_ned);
        let k3 = self.stage_derivatives(&s0.advanced(&k2, dt / 2.0), tau, current_ned);
        let k4 = self.stage_derivatives(&s0.advanced(&k3, dt), tau, current_ned);
        let sixth = dt / 6.0;
        let position =
            s0.position + (k1.position + (k2.position + k3.position) * 2.0 + k4.position) * sixth;
        let attitude =
            s0.attitude + (k1.attitude + (k2.attitude + k3.attitude) * 2.0 + k4.attitude) * sixth;
        let nu = s0.nu + (k1.nu + (k2.nu + k3.nu) * 2.0 + k4.nu) * sixth;
        State {
            position,
            attitude: UnitQuaternion::new_normalize(attitude),
            nu,
        }
    }

    /// `M = M_RB + M_A`, kg and kg m^2.
    pub fn mass_matrix(&self) -> &Matrix6<f64> {
        &self.mass_matrix
    }

    /// Kinetic energy `0.5 nu_r^T M nu_r` plus the potential of weight and buoyancy, J,
    /// relative to a level vehicle at z = 0, for a fully submerged vehicle. Conserved
    /// without damping, thrust and current, falling with damping: a check on the Coriolis
    /// terms.
    pub fn energy(&self, state: &State) -> f64 {
        let kinetic = 0.5 * state.nu.dot(&(self.mass_matrix * state.nu));
        // Height of the CB above the CG in NED is the z of R r_B (negative = above).
        let cb_ned = state.attitude * self.buoyancy_centre;
        let potential = -(self.weight_n - self.buoyancy_n) * state.position.z
            + self.buoyancy_n * (cb_ned.z - self.buoyancy_centre.z);
        kinetic + potential
    }
}

/// The rotation of the unit quaternion along `q`, without normalising `q` first: each term
/// is quadratic in `q`, so dividing by `|q|^2` once replaces a square root and a division.
fn rotation_matrix(q: &Quaternion<f64>) -> Matrix3<f64> {
    let (w, x, y, z) = (q.w, q.i, q.j, q.k);
    let s = 2.0 / (w * w + x * x + y * y + z * z);
    let (xx, yy, zz) = (x * x * s, y * y * s, z * z * s);
    let (xy, xz, yz) = (x * y * s, x * z * s, y * z * s);
    let (wx, wy, wz) = (w * x * s, w * y * s, w * z * s);
    Matrix3::new(
        1.0 - yy - zz,
        xy - wz,
        xz + wy,
        xy + wz,
        1.0 - xx - zz,
        yz - wx,
        xz - wy,
        yz + wx,
        1.0 - xx - yy,
    )
}
