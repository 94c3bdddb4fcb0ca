//! Seeded noise for the simulated sensors: one ChaCha8 stream per user, so a seed fixes a
//! run bit for bit.

use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;

/// Uniform and standard-normal samples from a seeded ChaCha8 stream.
#[derive(Debug, Clone)]
pub struct Noise {
    rng: ChaCha8Rng,
    /// Box-Muller yields pairs; the second waits here.
    spare: Option<f64>,
}

impl Noise {
    /// The stream `stream` of seed `seed`.
    pub fn new(seed: u64, stream: u64) -> Self {
        let mut rng = ChaCha8Rng::seed_from_u64(seed);
        rng.set_stream(stream);
        Self { rng, spare: None }
    }

    /// Uniform in [0, 1): 53 random bits fill an f64 mantissa exactly.
    pub fn unit(&mut self) -> f64 {
        (self.rng.next_u64() >> 11) as f64 * (1.0 / (1u64 << 53) as f64)
    }

    /// True with probability `p`.
    pub fn chance(&mut self, p: f64) -> bool {
        self.unit() < p
    }

    /// A sample of N(0, sigma^2), by the polar form of Box-Muller. Draws nothing when sigma
    /// is 0, so a noiseless sensor leaves the stream where it was.
    pub fn gaussian(&mut self, sigma: f64) -> f64 {
        if sigma == 0.0 {
            return 0.0;
        }
        if let Some(z) = self.spare.take() {
            return sigma * z;
        }
        loop {
            let x = 2.0 * self.unit() - 1.0;
            let y = 2.0 * self.unit() - 1.0;
            let r2 = x * x + y * y;
            if r2 > 0.0 && r2 < 1.0 {
                let scale = (-2.0 * r2.ln() / r2).sqrt();
                self.spare = Some(y * scale);
                return sigma * x * scale;
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_seed_repeats_and_seeds_differ() {
        let draw = |seed| {
            let mut n = Noise::new(seed, 0);
            (0..8).map(|_| n.gaussian(1.0)).collect::<Vec<_>>()
        };
        assert_eq!(draw(3), draw(3));
        assert_ne!(draw(3), draw(4));
    }

    #[test]
    fn uniform_stays_in_the_unit_interval() {
        let mut n = Noise::new(1, 0);
        assert!(
            (0..10_000)
                .map(|_| n.unit())
                .all(|u| (0.0..1.0).contains(&u))
        );
    }
}
