//! Seeded Gaussian noise for simulated sensors.

use rand::{RngExt, SeedableRng};
use rand_chacha::ChaCha8Rng;

/// Normal samples from a seeded stream (Box-Muller), so a seed fixes a run bit for bit.
pub struct Gaussian {
    rng: ChaCha8Rng,
    spare: Option<f64>,
}

impl Gaussian {
    /// A stream for `seed`.
    pub fn new(seed: u64) -> Self {
        Self {
            rng: ChaCha8Rng::seed_from_u64(seed),
            spare: None,
        }
    }

    /// One sample of N(0, sigma^2); exactly 0 for `sigma <= 0` (and no draw).
    pub fn sample(&mut self, sigma: f64) -> f64 {
        if sigma <= 0.0 || !sigma.is_finite() {
            return 0.0;
        }
        if let Some(z) = self.spare.take() {
            return z * sigma;
        }
        let u1: f64 = self.rng.random::<f64>().max(f64::MIN_POSITIVE);
        let u2: f64 = self.rng.random::<f64>();
        let r = (-2.0 * u1.ln()).sqrt();
        let (s, c) = (std::f64::consts::TAU * u2).sin_cos();
        self.spare = Some(r * s);
        r * c * sigma
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn seeded_and_roughly_normal() {
        let mut a = Gaussian::new(1);
        let mut b = Gaussian::new(1);
        let xs: Vec<f64> = (0..20_000).map(|_| a.sample(2.0)).collect();
        assert!(
            xs.iter()
                .zip((0..).map(|_| b.sample(2.0)))
                .all(|(x, y)| *x == y)
        );
        let mean = xs.iter().sum::<f64>() / xs.len() as f64;
        let var = xs.iter().map(|x| (x - mean).powi(2)).sum::<f64>() / xs.len() as f64;
        assert!(mean.abs() < 0.05, "mean {mean}");
        assert!((var.sqrt() - 2.0).abs() < 0.05, "sigma {}", var.sqrt());
        assert_eq!(Gaussian::new(3).sample(0.0), 0.0);
    }
}
