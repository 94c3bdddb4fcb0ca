//! Seeded standard-normal noise (ChaCha8 + polar Box-Muller), one independent stream per user,
//! so a seed fixes a simulated run bit for bit.

use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;

/// Standard-normal samples from a seeded ChaCha8 stream.
#[derive(Debug, Clone)]
pub struct Gaussian {
    rng: ChaCha8Rng,
    /// Box-Muller yields pairs; the second waits here.
    spare: Option<f64>,
}

impl Gaussian {
    /// The stream `stream` of seed `seed`.
    pub fn new(seed: u64, stream: u64) -> Self {
        let mut rng = ChaCha8Rng::seed_from_u64(seed);
        rng.set_stream(stream);
        Self { rng, spare: None }
    }

    /// A sample of N(0, 1), by the polar form of Box-Muller (Marsaglia): same
    /// distribution, no sine or cosine, one pair per accepted point (~79 % accepted).
    pub fn sample(&mut self) -> f64 {
        if let Some(z) = self.spare.take() {
            return z;
        }
        loop {
            let x = 2.0 * self.unit() - 1.0;
            let y = 2.0 * self.unit() - 1.0;
            let r2 = x * x + y * y;
            if r2 > 0.0 && r2 < 1.0 {
                let scale = (-2.0 * r2.ln() / r2).sqrt();
                self.spare = Some(y * scale);
                return x * scale;
            }
        }
    }

    /// Uniform in [0, 1): 53 random bits fill an f64 mantissa exactly.
    fn unit(&mut self) -> f64 {
        (self.rng.next_u64() >> 11) as f64 * (1.0 / (1u64 << 53) as f64)
    }

    /// A sample of N(0, sigma^2); draws nothing when sigma is 0 (perfect sensors cost
    /// nothing).
    pub fn scaled(&mut self, sigma: f64) -> f64 {
        if sigma == 0.0 {
            0.0
        } else {
            sigma * self.sample()
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn seeded_and_roughly_normal() {
        let mut a = Gaussian::new(1, 0);
        let mut b = Gaussian::new(1, 0);
        let xs: Vec<f64> = (0..20_000).map(|_| a.scaled(2.0)).collect();
        assert!(
            xs.iter()
                .zip((0..).map(|_| b.scaled(2.0)))
                .all(|(x, y)| *x == y)
        );
        let mean = xs.iter().sum::<f64>() / xs.len() as f64;
        let var = xs.iter().map(|x| (x - mean).powi(2)).sum::<f64>() / xs.len() as f64;
        assert!(mean.abs() < 0.05, "mean {mean}");
        assert!((var.sqrt() - 2.0).abs() < 0.05, "sigma {}", var.sqrt());
        assert_eq!(Gaussian::new(3, 0).scaled(0.0), 0.0);
    }
}
