use nalgebra::Vector3;
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;
use serde::Deserialize;
use serde::de::value::{Error as ValueError, MapDeserializer};

use super::super::{CurrentConfig, GaussMarkov, Params, Pose, SensorConfig, Sensors, Sim, State};
use super::{neutral, relative_error, sim_at_depth};

fn start() -> Pose {
    Pose {
        position: [2.0, -3.0, 6.0],
        yaw: 0.4,
    }
}

fn gusty() -> CurrentConfig {
    CurrentConfig {
        mean: [0.2, -0.1, 0.0],
        sigma: 0.05,
        tau_s: 20.0,
    }
}

/// A reproducible pilot: a fresh random wrench every `hold_s`, from its own seed.
fn fly(sim: &mut Sim, seconds: f64, hold_s: f64, pilot_seed: u64, mut each_step: impl FnMut(&Sim)) {
    let mut pilot = ChaCha8Rng::seed_from_u64(pilot_seed);
    let mut unit = || (pilot.next_u64() >> 11) as f64 / (1u64 << 53) as f64 * 2.0 - 1.0;
    let steps = (seconds / 0.01).round() as usize;
    let hold = (hold_s / 0.01).round() as usize;
    for k in 0..steps {
        if k % hold == 0 {
            sim.set_wrench([unit(), unit(), unit(), unit()]);
        }
        sim.step(0.01);
        each_step(sim);
    }
}

fn bits(sim: &Sim) -> Vec<u64> {
    let t = sim.truth();
    let e = sim.estimate();
    t.position
        .iter()
        .chain(t.attitude.coords.iter())
        .chain(t.nu.iter())
        .chain(e.position.iter())
        .chain(e.attitude.coords.iter())
        .chain(e.velocity.iter())
        .chain(e.rates.iter())
        .chain(sim.thrusts())
        .map(|x| x.to_bits())
        .collect()
}

#[test]
fn thrusters_off_the_vehicle_drifts_with_the_current() {
    let current = CurrentConfig {
        mean: [0.3, 0.1, 0.0],
        sigma: 0.0,
        tau_s: 60.0,
    };
    let mut sim = Sim::new(
        neutral(Params::heavy()),
        SensorConfig::perfect(),
        current,
        1,
        start(),
    )
    .expect("valid");
    sim.step(120.0);
    let drift = sim.truth().world_velocity();
    let water = Vector3::from(current.mean);
    assert!(
        (drift - water).norm() < 0.02 * water.norm(),
        "drift {drift:?} vs current {water:?}"
    );
}

#[test]
fn same_seed_same_trajectory_bit_for_bit() {
    let run = |seed| {
        let mut sim = Sim::new(
            Params::heavy(),
            SensorConfig::default(),
            gusty(),
            seed,
            start(),
        )
        .expect("valid");
        fly(&mut sim, 60.0, 2.0, 99, |_| {});
        bits(&sim)
    };
    assert_eq!(run(42), run(42));
    assert_ne!(run(42), run(43));
}

#[test]
fn different_seeds_give_different_noise_and_current() {
    let mut a = Sim::new(
        Params::heavy(),
        SensorConfig::default(),
        gusty(),
        1,
        start(),
    )
    .expect("valid");
    let mut b = Sim::new(
        Params::heavy(),
        SensorConfig::default(),
        gusty(),
        2,
        start(),
    )
    .expect("valid");
    a.step(5.0);
    b.step(5.0);
    assert_ne!(a.current_ned(), b.current_ned());
    assert_ne!(a.estimate().position, b.estimate().position);
}

/// Sample mean and standard deviation.
fn stats(samples: &[f64]) -> (f64, f64) {
    let n = samples.len() as f64;
    let mean = samples.iter().sum::<f64>() / n;
    let var = samples.iter().map(|x| (x - mean).powi(2)).sum::<f64>() / (n - 1.0);
    (mean, var.sqrt())
}

#[test]
fn sensor_noise_matches_the_configured_sigmas_and_rates() {
    let config = SensorConfig::default();
    let mut sensors = Sensors::new(&config, 5);
    let mut truth = State::at_rest(Vector3::new(10.0, -4.0, 7.0), 0.5);
    truth.nu = nalgebra::Vector6::new(0.3, -0.1, 0.05, 0.01, -0.02, 0.1);
    let (mut depth, mut yaw, mut roll, mut dvl, mut usbl, mut gyro) =
        (vec![], vec![], vec![], vec![], vec![], vec![]);
    let seconds = 1000.0;
    for k in 1..=(seconds / 0.01) as usize {
        let r = sensors.sample(k as f64 * 0.01, 0.01, &truth);
        if let Some(d) = r.depth_m {
            depth.push(d - truth.position.z);
        }
        if let Some(q) = r.attitude {
            let (measured_roll, _, measured_yaw) = q.euler_angles();
            roll.push(measured_roll);
            yaw.push(measured_yaw - 0.5);
        }
        if let Some(rates) = r.rates {
            gyro.push(rates.z - truth.nu[5]);
        }
        if let Some(v) = r.velocity {
            dvl.push(v.x - truth.nu[0]);
        }
        if let Some(fix) = r.position_fix {
            usbl.push(fix.y - truth.position.y);
        }
    }
    let checks = [
        ("depth", &depth, config.depth_sigma_m, config.depth_rate_hz),
        (
            "roll",
            &roll,
            config.roll_pitch_sigma_rad,
            config.ahrs_rate_hz,
        ),
        ("yaw", &yaw, config.yaw_sigma_rad, config.ahrs_rate_hz),
        ("gyro", &gyro, config.gyro_sigma_rad_s, config.ahrs_rate_hz),
        ("dvl", &dvl, config.dvl_sigma_m_s, config.dvl_rate_hz),
        ("usbl", &usbl, config.usbl_sigma_m, config.usbl_rate_hz),
    ];
    for (name, samples, sigma, rate) in checks {
        assert_eq!(
            samples.len(),
            (rate * seconds).round() as usize,
            "{name} rate"
        );
        let (mean, sd) = stats(samples);
        // 1000 samples (USBL) bound the sd within ~5 % at 2 sigma; allow 10 %.
        assert!(
            relative_error(sd, sigma) < 0.1,
            "{name}: sd {sd} vs {sigma}"
        );
        assert!(
            mean.abs() < 4.0 * sigma / (samples.len() as f64).sqrt(),
            "{name} mean {mean}"
        );
    }
}

#[test]
fn gauss_markov_has_its_stationary_sigma_and_correlation() {
    let (sigma, tau, dt) = (0.1, 5.0, 0.1);
    let mut process = GaussMarkov::new(sigma, tau);
    let mut noise = crate::noise::Gaussian::new(3, 0);
    let samples: Vec<f64> = (0..200_000)
        .map(|_| process.step(dt, noise.sample()))
        .collect();
    let (_, sd) = stats(&samples);
    assert!(relative_error(sd, sigma) < 0.05, "sd {sd}");
    let lag = (dt * 10.0 / dt) as usize;
    let correlation = samples.windows(lag + 1).map(|w| w[0] * w[lag]).sum::<f64>()
        / (samples.len() - lag) as f64
        / (sd * sd);
    let expected = (-(lag as f64) * dt / tau).exp();
    assert!(
        (correlation - expected).abs() < 0.05,
        "{correlation} vs {expected}"
    );
}

#[test]
fn random_wrenches_for_600_s_never_blow_up() {
    for params in [Params::heavy(), Params::standard()] {
        let mut sim =
            Sim::new(params, SensorConfig::default(), gusty(), 11, start()).expect("valid");
        let mut worst_speed: f64 = 0.0;
        let mut worst_rate: f64 = 0.0;
        fly(&mut sim, 600.0, 3.0, 5, |sim| {
            let t = sim.truth();
            worst_speed = worst_speed.max(t.body_velocity().norm());
            worst_rate = worst_rate.max(t.rates().norm());
        });
        let t = sim.truth();
        assert!(t.nu.iter().chain(t.position.iter()).all(|x| x.is_finite()));
        assert!((t.attitude.coords.norm() - 1.0).abs() < 1e-12);
        assert!(worst_speed < 3.0, "speed {worst_speed}");
        assert!(worst_rate < 10.0, "rate {worst_rate}");
        assert!((sim.time_s() - 600.0).abs() < 1e-6);
    }
}

#[test]
fn estimate_tracks_the_truth_with_default_sensors() {
    let mut sim = Sim::new(
        Params::heavy(),
        SensorConfig::default(),
        gusty(),
        21,
        start(),
    )
    .expect("valid");
    let (mut worst_horizontal, mut worst_depth, mut worst_yaw) = (0.0_f64, 0.0_f64, 0.0_f64);
    fly(&mut sim, 300.0, 5.0, 8, |sim| {
        let (t, e) = (sim.truth(), sim.estimate());
        worst_horizontal = worst_horizontal.max((t.position.xy() - e.position.xy()).norm());
        worst_depth = worst_depth.max((t.position.z - e.position.z).abs());
        let yaw_error = t.attitude.angle_to(&e.attitude);
        worst_yaw = worst_yaw.max(yaw_error);
    });
    assert!(worst_horizontal < 1.0, "horizontal {worst_horizontal}");
    assert!(worst_depth < 0.1, "depth {worst_depth}");
    assert!(worst_yaw < 5.0_f64.to_radians(), "attitude {worst_yaw}");
}

#[test]
fn perfect_sensors_give_the_truth() {
    let mut sim = Sim::new(
        Params::heavy(),
        SensorConfig::perfect(),
        gusty(),
        3,
        start(),
    )
    .expect("valid");
    fly(&mut sim, 30.0, 1.0, 4, |sim| {
        let (t, e) = (sim.truth(), sim.estimate());
        assert!((t.position - e.position).norm() < 1e-12);
        assert!(t.attitude.angle_to(&e.attitude) < 1e-12);
        assert!((t.body_velocity() - e.velocity).norm() < 1e-12);
        assert!((t.rates() - e.rates).norm() < 1e-12);
    });
}

#[test]
fn a_simple_yaw_loop_on_the_estimate_settles() {
    let mut sim = Sim::new(
        Params::heavy(),
        SensorConfig::default(),
        gusty(),
        9,
        start(),
    )
    .expect("valid");
    let target: f64 = -1.2;
    for _ in 0..3000 {
        let e = sim.estimate();
        let error = (target - e.euler()[2] + std::f64::consts::PI)
            .rem_euclid(std::f64::consts::TAU)
            - std::f64::consts::PI;
        sim.set_wrench([0.0, 0.0, 0.0, 0.8 * error - 0.4 * e.rates.z]);
        sim.step(0.01);
    }
    let yaw = sim.truth().euler()[2];
    assert!((yaw - target).abs() < 3.0_f64.to_radians(), "yaw {yaw}");
    assert!(sim.truth().nu[5].abs() < 0.05);
}

#[test]
fn step_ignores_bad_dt_and_splits_long_ones() {
    let mut sim = sim_at_depth(Params::heavy());
    for bad in [f64::NAN, -1.0, 0.0, f64::NEG_INFINITY] {
        sim.step(bad);
    }
    assert_eq!(sim.time_s(), 0.0);
    let mut coarse = sim.clone();
    coarse.step(0.05);
    for _ in 0..5 {
        sim.step(0.01);
    }
    assert!((coarse.time_s() - 0.05).abs() < 1e-15);
    assert!((coarse.truth().position - sim.truth().position).norm() < 1e-12);
    // A finer step changes the answer only at second order: the thrust lag is applied as
    // its exact mean over each sub-step (held as the step's end value it would be first
    // order, about 2 mm here).
    let mut fine = sim.clone();
    fine.set_max_step(0.001);
    sim.set_wrench([0.8, -0.5, 0.3, 0.6]);
    fine.set_wrench([0.8, -0.5, 0.3, 0.6]);
    sim.step(5.0);
    fine.step(5.0);
    let gap = (fine.truth().position - sim.truth().position).norm();
    assert!(gap < 1e-4, "gap {gap}");
}

#[test]
fn invalid_configuration_is_a_named_error() {
    let mut params = Params::heavy();
    params.mass_kg = f64::NAN;
    let err = Sim::new(
        params,
        SensorConfig::default(),
        CurrentConfig::default(),
        0,
        start(),
    )
    .expect_err("NaN mass");
    assert_eq!(err.field, "params.mass_kg");
    let bad_current = CurrentConfig {
        tau_s: 0.0,
        ..CurrentConfig::default()
    };
    let err = Sim::new(
        Params::heavy(),
        SensorConfig::default(),
        bad_current,
        0,
        start(),
    )
    .expect_err("zero tau");
    assert_eq!(
        err.to_string(),
        "current.tau_s: must be a finite number > 0 (got 0)"
    );

    // Config-facing structs refuse unknown keys and default the missing ones.
    let parsed = CurrentConfig::deserialize(fields([("sigma", 0.02), ("tau_s", 30.0)]))
        .expect("known fields");
    assert_eq!(
        (parsed.mean, parsed.sigma, parsed.tau_s),
        ([0.0; 3], 0.02, 30.0)
    );
    let typo = CurrentConfig::deserialize(fields([("sigmaa", 1.0)])).expect_err("typo");
    assert!(
        typo.to_string().contains("unknown field `sigmaa`"),
        "{typo}"
    );
    let sensors = SensorConfig::deserialize(fields([("usbl_sigma_m", 0.3)])).expect("partial");
    assert_eq!(sensors.usbl_sigma_m, 0.3);
    assert_eq!(sensors.depth_rate_hz, SensorConfig::default().depth_rate_hz);
    assert!(SensorConfig::deserialize(fields([("dvl_hz", 5.0)])).is_err());
}

/// A deserializer over `key = number` pairs, as a config file section would give.
fn fields<const N: usize>(
    pairs: [(&'static str, f64); N],
) -> MapDeserializer<'static, std::array::IntoIter<(&'static str, f64), N>, ValueError> {
    MapDeserializer::new(pairs.into_iter())
}
