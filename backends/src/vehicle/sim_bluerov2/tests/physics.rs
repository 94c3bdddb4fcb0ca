use nalgebra::{UnitQuaternion, Vector3, Vector6};

use super::super::{Model, Params, State};
use super::{damping_balance, neutral, no_restoring, relative_error, sim_at_depth};

const DT: f64 = 0.01;

fn still_water() -> Vector3<f64> {
    Vector3::zeros()
}

#[test]
fn heave_free_decay_follows_the_closed_form() {
    let params = no_restoring(Params::heavy());
    let model = Model::new(&params);
    let mass = params.mass_kg + params.added_mass[2];
    let a = params.linear_damping[2] / mass;
    let b = params.quadratic_damping[2] / mass;
    let w0 = 0.5;
    // m w' = -d_l w - d_q w|w| for w > 0 is a Bernoulli equation with this solution.
    let closed_form = |t: f64| a * w0 * (-a * t).exp() / (a + b * w0 * (1.0 - (-a * t).exp()));

    let mut state = State::at_rest(Vector3::new(0.0, 0.0, 5.0), 0.3);
    state.nu[2] = w0;
    for k in 1..=2000 {
        state = model.step_rk4(&state, &Vector6::zeros(), &still_water(), DT);
        if k % 100 == 0 {
            let t = k as f64 * DT;
            let expected = closed_form(t);
            assert!(
                relative_error(state.nu[2], expected) < 1e-7,
                "t = {t}: w = {} expected {expected}",
                state.nu[2]
            );
        }
    }
    let others = state.nu.iter().enumerate().filter(|(i, _)| *i != 2);
    assert!(others.map(|(_, x)| x.abs()).fold(0.0, f64::max) < 1e-12);
}

#[test]
fn steady_surge_matches_the_damping_balance() {
    let params = neutral(Params::heavy());
    let mut sim = sim_at_depth(params.clone());
    // Straight-line motion is directionally unstable with these parameters (Munk moment,
    // Y_vdot > X_udot, no linear sway or yaw damping): rounding-level asymmetry grows with
    // an e-folding time of ~1.5 s into a slow turn. A yaw-rate damper, as any pilot or
    // autopilot provides, keeps the run straight.
    for _ in 0..6000 {
        let r = sim.truth().nu[5];
        sim.set_wrench([0.5, 0.0, 0.0, -0.5 * r]);
        sim.step(0.01);
    }
    assert!(sim.truth().nu[1].abs() < 1e-9 && sim.truth().nu[5].abs() < 1e-9);
    let thrust = 0.5 * sim.allocator().authority()[0];
    let expected = damping_balance(
        thrust,
        params.linear_damping[0],
        params.quadratic_damping[0],
    );
    let u = sim.truth().nu[0];
    assert!(
        relative_error(u, expected) < 0.01,
        "u = {u}, expected {expected}"
    );
    // The allocation cancels the horizontals' pitch moment, so the vehicle stays level.
    assert!(sim.truth().euler()[1].abs() < 1e-6);
}

#[test]
fn heavy_sinks_at_the_heave_terminal_velocity() {
    let params = Params::heavy();
    let net_down = params.weight_n() - params.buoyancy_n();
    // Table A1 makes the Heavy slightly heavy in water, not buoyant.
    assert!((net_down - 0.982).abs() < 1e-3, "W - B = {net_down}");
    let mut sim = sim_at_depth(params.clone());
    sim.step(60.0);
    let expected = damping_balance(
        net_down,
        params.linear_damping[2],
        params.quadratic_damping[2],
    );
    let w = sim.truth().nu[2];
    assert!(
        relative_error(w, expected) < 0.01,
        "w = {w}, expected {expected}"
    );
    // Linear damping alone would predict (W - B) / d_lin, 15 % faster: quadratic matters.
    assert!(net_down / params.linear_damping[2] > 1.1 * expected);
}

#[test]
fn neutral_vehicle_holds_depth_within_a_millimetre() {
    let mut sim = sim_at_depth(neutral(Params::heavy()));
    for _ in 0..60 {
        sim.step(1.0);
        assert!((sim.truth().position.z - 5.0).abs() < 1e-3);
    }
    assert!(sim.truth().position.xy().norm() < 1e-3);
}

#[test]
fn constant_yaw_torque_reaches_the_damping_balance() {
    let params = neutral(Params::heavy());
    let mut sim = sim_at_depth(params.clone());
    sim.set_wrench([0.0, 0.0, 0.0, 0.2]);
    sim.step(30.0);
    let torque = 0.2 * sim.allocator().authority()[3];
    let expected = damping_balance(
        torque,
        params.linear_damping[5],
        params.quadratic_damping[5],
    );
    let r = sim.truth().nu[5];
    assert!(
        relative_error(r, expected) < 0.01,
        "r = {r}, expected {expected}"
    );
}

#[test]
fn energy_is_conserved_without_damping_and_falls_with_it() {
    let mut params = neutral(Params::heavy());
    let damped = Model::new(&params);
    params.linear_damping = [0.0; 6];
    params.quadratic_damping = [0.0; 6];
    let undamped = Model::new(&params);

    let mut start = State::at_rest(Vector3::new(0.0, 0.0, 5.0), 0.0);
    start.attitude = UnitQuaternion::from_euler_angles(0.3, -0.2, 1.0);
    start.nu = Vector6::new(0.2, 0.1, -0.1, 0.3, -0.2, 0.5);

    let e0 = undamped.energy(&start);
    let mut state = start;
    for _ in 0..6000 {
        state = undamped.step_rk4(&state, &Vector6::zeros(), &still_water(), DT);
    }
    let drift = relative_error(undamped.energy(&state), e0);
    assert!(drift < 1e-6, "energy drift {drift}");

    let mut state = start;
    let mut previous = damped.energy(&state);
    for _ in 0..6000 {
        state = damped.step_rk4(&state, &Vector6::zeros(), &still_water(), DT);
        let energy = damped.energy(&state);
        assert!(energy <= previous + 1e-12);
        previous = energy;
    }
    assert!(previous < 0.05 * e0);
}

#[test]
fn restoring_moment_rights_a_rolled_or_pitched_vehicle() {
    let params = neutral(Params::heavy());
    let model = Model::new(&params);
    let mut state = State::at_rest(Vector3::new(0.0, 0.0, 5.0), 0.0);
    state.attitude = UnitQuaternion::from_euler_angles(0.2, 0.0, 0.0);
    let d = model.derivatives(&state, &Vector6::zeros(), &still_water());
    // 0.01 m * B * sin(0.2) over (Ix + K_pdot).
    let expected = -0.01 * params.buoyancy_n() * 0.2_f64.sin() / (0.26 + 0.189);
    assert!(relative_error(d.nu[3], expected) < 1e-12);
    state.attitude = UnitQuaternion::from_euler_angles(0.0, 0.2, 0.0);
    let d = model.derivatives(&state, &Vector6::zeros(), &still_water());
    assert!(d.nu[4] < 0.0);
}

#[test]
fn frames_are_ned_and_frd() {
    // Heading east: forward body motion moves the vehicle east.
    let mut state = State::at_rest(Vector3::zeros(), std::f64::consts::FRAC_PI_2);
    state.nu[0] = 1.0;
    let v = state.world_velocity();
    assert!((v - Vector3::new(0.0, 1.0, 0.0)).norm() < 1e-12);
    // Nose up (positive pitch): forward motion climbs, so z (down) falls.
    state.attitude = UnitQuaternion::from_euler_angles(0.0, 0.1, 0.0);
    assert!(state.world_velocity().z < 0.0);
    let [roll, pitch, yaw] = state.euler();
    assert!(roll.abs() < 1e-12 && (pitch - 0.1).abs() < 1e-12 && yaw.abs() < 1e-12);
}

#[test]
fn standard_preset_is_slightly_buoyant_and_rises() {
    let params = Params::standard();
    let rise = params.buoyancy_n() - params.weight_n();
    assert!((rise - 1.96).abs() < 0.01, "B - W = {rise}");
    let mut sim = sim_at_depth(params.clone());
    sim.step(20.0);
    let expected = -damping_balance(rise, params.linear_damping[2], params.quadratic_damping[2]);
    assert!(relative_error(sim.truth().nu[2], expected) < 0.01);
    // At the surface it floats with the hull nearly all under water: B f = W.
    sim.step(120.0);
    let floating = (params.weight_n() / params.buoyancy_n() - 0.5) * params.hull_height_m;
    assert!((sim.truth().position.z - floating).abs() < 1e-3);
    assert!(sim.truth().nu.norm() < 1e-3);
}

#[test]
fn derivatives_rotate_body_velocity_into_ned() {
    let model = Model::new(&Params::heavy());
    let mut state = State::at_rest(Vector3::new(1.0, 2.0, 5.0), 0.0);
    state.attitude = UnitQuaternion::from_euler_angles(0.4, -0.3, 2.5);
    state.nu = Vector6::new(0.3, -0.2, 0.1, 0.05, 0.02, -0.1);
    let d = model.derivatives(&state, &Vector6::zeros(), &still_water());
    assert!((d.position - state.world_velocity()).norm() < 1e-15);
    let w = state.rates();
    let expected = state.attitude.quaternion() * nalgebra::Quaternion::new(0.0, w.x, w.y, w.z);
    assert!((d.attitude.coords - expected.coords * 0.5).norm() < 1e-15);
}

#[test]
fn a_vehicle_spinning_with_the_water_stays_with_it() {
    // Drifting at the current's velocity and turning: the relative velocity is zero, so no
    // hydrodynamic force acts and the vehicle keeps moving with the water in NED. This is
    // what the added-mass term for the rotating body-frame current is for.
    let model = Model::new(&neutral(Params::heavy()));
    let water = Vector3::new(0.3, -0.2, 0.05);
    let mut state = State::at_rest(Vector3::new(0.0, 0.0, 5.0), 0.0);
    state.attitude = UnitQuaternion::from_euler_angles(0.0, 0.0, 0.7);
    let body_water = state.attitude.inverse_transform_vector(&water);
    state.nu = Vector6::new(body_water.x, body_water.y, body_water.z, 0.0, 0.0, 0.8);
    for _ in 0..2000 {
        state = model.step_rk4(&state, &Vector6::zeros(), &water, DT);
    }
    assert!((state.world_velocity() - water).norm() < 1e-9);
    assert!(state.rates().z > 0.0 && state.rates().z < 0.8);
}

#[test]
fn straight_surge_without_heading_control_turns_away() {
    // The instability the surge test damps out, shown: a micro-radian-per-second yaw rate
    // grows, with no yaw control, into a steady turn with sideslip.
    let params = neutral(Params::heavy());
    let model = Model::new(&params);
    let tau = Vector6::new(56.85, 0.0, 0.0, 0.0, 0.0, 0.0);
    let mut state = State::at_rest(Vector3::new(0.0, 0.0, 5.0), 0.0);
    state.nu[0] = 0.588;
    state.nu[5] = 1e-6;
    let mut r_at_5_s = 0.0;
    for k in 1..=12_000 {
        state = model.step_rk4(&state, &tau, &still_water(), DT);
        if k == 500 {
            r_at_5_s = state.nu[5];
        }
    }
    // Linearised sway-yaw about u0: (m + Y_vdot) v' = -(m + X_udot) u0 r and
    // (Iz + N_rdot) r' = -(Y_vdot - X_udot) u0 v, so r(t) = r0 cosh(lambda t) with
    // lambda = u0 sqrt((m + X_udot)(Y_vdot - X_udot) / ((m + Y_vdot)(Iz + N_rdot))).
    let (m, a) = (params.mass_kg, params.added_mass);
    let lambda = 0.588
        * ((m + a[0]) * (a[1] - a[0]) / ((m + a[1]) * (params.inertia_kg_m2[2] + a[5]))).sqrt();
    let expected = 1e-6 * (lambda * 5.0).cosh();
    assert!(
        relative_error(r_at_5_s, expected) < 0.02,
        "r(5 s) = {r_at_5_s} vs {expected}"
    );
    assert!(
        state.nu[5] > 0.05 && state.nu[1].abs() > 0.01,
        "{:?}",
        state.nu
    );
}
