use nalgebra::Vector6;

use super::super::{Allocator, Params, ThrusterBank};

fn load(params: &Params, thrusts: &[f64]) -> f64 {
    thrusts
        .iter()
        .map(|&f| {
            if f >= 0.0 {
                f / params.thrust_forward_max_n
            } else {
                -f / params.thrust_reverse_max_n
            }
        })
        .fold(0.0, f64::max)
}

#[test]
fn heavy_round_trip_reproduces_a_wrench_within_authority() {
    let params = Params::heavy();
    let allocator = Allocator::new(&params);
    assert_eq!(allocator.thruster_count(), 8);
    let wrenches = [
        Vector6::new(30.0, -20.0, 40.0, 1.0, -1.5, 6.0),
        Vector6::new(-30.0, 25.0, -40.0, -1.0, 1.0, -5.0),
        Vector6::new(0.0, 0.0, 0.0, 0.0, 0.0, 1e-3),
    ];
    for tau in wrenches {
        let thrusts = allocator.allocate(&tau);
        assert!(load(&params, &thrusts) < 1.0, "{tau:?} saturates");
        let back = allocator.wrench_of(&thrusts);
        assert!((back - tau).norm() < 1e-9, "{tau:?} came back as {back:?}");
    }
}

#[test]
fn wrench_beyond_authority_keeps_its_direction() {
    let params = Params::heavy();
    let allocator = Allocator::new(&params);
    let tau = Vector6::new(300.0, -150.0, 100.0, 0.0, 0.0, 60.0);
    let thrusts = allocator.allocate(&tau);
    let back = allocator.wrench_of(&thrusts);
    let scale = back.dot(&tau) / tau.norm_squared();
    assert!(scale > 0.0 && scale < 1.0);
    assert!((back - tau * scale).norm() < 1e-9 * tau.norm());
    // The most loaded thruster sits exactly at its (forward or reverse) limit.
    assert!((load(&params, &thrusts) - 1.0).abs() < 1e-12);
}

#[test]
fn authority_is_the_largest_single_axis_wrench_both_ways() {
    for params in [Params::heavy(), Params::standard()] {
        let allocator = Allocator::new(&params);
        let authority = allocator.authority();
        for (i, a) in authority.iter().enumerate() {
            assert!(*a > 0.0, "axis {i} has no authority");
            for sign in [1.0, -1.0] {
                let mut demand = [0.0; 4];
                demand[i] = sign;
                let tau = allocator.wrench_from_normalised(demand);
                let thrusts = allocator.allocate(&tau);
                assert!((allocator.wrench_of(&thrusts) - tau).norm() < 1e-9);
                assert!(load(&params, &thrusts) <= 1.0 + 1e-12);
            }
            // 1 % more cannot be delivered in at least one direction: it gets scaled.
            let mut beyond = Vector6::zeros();
            beyond[[0, 1, 2, 5][i]] = 1.01 * a;
            let shortfall =
                |tau: Vector6<f64>| (allocator.wrench_of(&allocator.allocate(&tau)) - tau).norm();
            assert!(shortfall(beyond).max(shortfall(-beyond)) > 1e-3 * a);
        }
    }
}

#[test]
fn heavy_authority_matches_the_geometry() {
    let authority = Allocator::new(&Params::heavy()).authority();
    // Heave: four verticals, the weaker reverse side sets it: 4 * 40.2 N.
    assert!((authority[2] - 4.0 * 40.2).abs() < 1e-9);
    // Yaw: four horizontals at a 0.1888 m arm, two of them in reverse.
    let arm = (0.156 + 0.111) * std::f64::consts::FRAC_1_SQRT_2;
    assert!((authority[3] - 4.0 * 40.2 * arm).abs() < 1e-9);
    // Surge and sway: four horizontals at 45 degrees, two in reverse for sway and all four
    // forward for surge but the reverse limit binds the other sign. The verticals cancel the
    // pitch (roll) moment of thrust 8.5 cm below the CG without becoming the limit.
    let horizontal = 4.0 * 40.2 * std::f64::consts::FRAC_1_SQRT_2;
    assert!((authority[0] - horizontal).abs() < 1e-9);
    assert!((authority[1] - horizontal).abs() < 1e-9);
}

#[test]
fn standard_allocation_controls_five_axes_and_ignores_pitch() {
    let params = Params::standard();
    let allocator = Allocator::new(&params);
    assert_eq!(allocator.thruster_count(), 6);
    let tau = Vector6::new(30.0, -20.0, 25.0, 1.0, 5.0, -4.0);
    let thrusts = allocator.allocate(&tau);
    let back = allocator.wrench_of(&thrusts);
    for axis in [0, 1, 2, 3, 5] {
        assert!((back[axis] - tau[axis]).abs() < 1e-9, "axis {axis}");
    }
    // Horizontals level with the CG and verticals at mid-length: no pitch at all.
    assert!(back[4].abs() < 1e-9);
}

#[test]
fn normalised_wrench_is_clamped_and_nan_is_zero() {
    let allocator = Allocator::new(&Params::heavy());
    let a = allocator.authority();
    let tau = allocator.wrench_from_normalised([f64::NAN, 2.0, -3.0, f64::INFINITY]);
    let expected = Vector6::new(0.0, a[1], -a[2], 0.0, 0.0, a[3]);
    assert!((tau - expected).norm() < 1e-12);
    let thrusts = allocator.allocate(&Vector6::repeat(f64::NAN));
    assert!(thrusts.iter().all(|f| *f == 0.0));
}

#[test]
fn thruster_lag_is_first_order() {
    let mut bank = ThrusterBank::new(2, 0.05);
    bank.commanded_mut().copy_from_slice(&[10.0, -10.0]);
    for _ in 0..5 {
        bank.step(0.01);
    }
    let expected = 10.0 * (1.0 - (-1.0_f64).exp());
    assert!((bank.actual()[0] - expected).abs() < 1e-12);
    assert!((bank.actual()[1] + expected).abs() < 1e-12);
    // The mean over the last step is the integral of 10 (1 - e^{-t/T}) over it, / dt.
    let integral = |t: f64| 10.0 * (t + 0.05 * (-t / 0.05).exp());
    let mean = (integral(0.05) - integral(0.04)) / 0.01;
    assert!((bank.mean()[0] - mean).abs() < 1e-12);
    let mut instant = ThrusterBank::new(1, 0.0);
    instant.commanded_mut()[0] = 3.0;
    instant.step(0.01);
    assert_eq!(instant.actual()[0], 3.0);
}

#[test]
fn degenerate_layouts_give_no_authority_and_no_panic() {
    let mut params = Params::heavy();
    params.controlled_axes = [false; 6];
    let allocator = Allocator::new(&params);
    assert_eq!(allocator.authority(), [0.0; 4]);
    assert!(
        allocator
            .allocate(&Vector6::repeat(10.0))
            .iter()
            .all(|f| *f == 0.0)
    );
    params.thrusters.clear();
    let allocator = Allocator::new(&params);
    assert_eq!(allocator.thruster_count(), 0);
    assert_eq!(allocator.authority(), [0.0; 4]);
    // The standard vehicle cannot pitch: a pitch-only demand moves nothing.
    let standard = Allocator::new(&Params::standard());
    let pitch = Vector6::new(0.0, 0.0, 0.0, 0.0, 3.0, 0.0);
    assert!(standard.allocate(&pitch).iter().all(|f| f.abs() < 1e-12));
}
