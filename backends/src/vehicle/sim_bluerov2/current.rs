//! Water current: a constant mean plus first-order Gauss-Markov variation, NED frame.

use nalgebra::Vector3;
use serde::{Deserialize, Serialize};

use super::CURRENT_STREAM;
use super::{ConfigError, check_at_least, check_finite, check_positive};
use crate::noise::Gaussian;

/// The current a deployment asks for.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct CurrentConfig {
    /// Mean water velocity in NED (north, east, down), m/s (default still water).
    #[serde(default)]
    pub mean: [f64; 3],
    /// Stationary standard deviation of the variation on each NED axis, m/s (0 = steady).
    #[serde(default)]
    pub sigma: f64,
    /// Correlation time of the variation, s.
    #[serde(default = "default_tau_s")]
    pub tau_s: f64,
}

fn default_tau_s() -> f64 {
    60.0
}

impl Default for CurrentConfig {
    /// Still water.
    fn default() -> Self {
        Self {
            mean: [0.0; 3],
            sigma: 0.0,
            tau_s: default_tau_s(),
        }
    }
}

impl CurrentConfig {
    /// Checks that every number is finite and the variation is well defined.
    pub fn validate(&self) -> Result<(), ConfigError> {
        for (i, v) in self.mean.iter().enumerate() {
            check_finite(&format!("current.mean[{i}]"), *v)?;
        }
        check_at_least("current.sigma", self.sigma, 0.0)?;
        check_positive("current.tau_s", self.tau_s)
    }
}

/// A scalar first-order Gauss-Markov process `x' = -x / tau + w`, discretised exactly:
/// `x_{k+1} = e^{-dt/tau} x_k + sigma sqrt(1 - e^{-2 dt/tau}) w_k`, `w_k ~ N(0, 1)`,
/// so its stationary standard deviation is `sigma` for any step.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct GaussMarkov {
    /// Current value.
    pub value: f64,
    sigma: f64,
    tau_s: f64,
    /// `(dt, e^{-dt/tau}, sigma sqrt(1 - e^{-2dt/tau}))` for the last dt.
    cache: (f64, f64, f64),
}

impl GaussMarkov {
    /// Starts at 0 with stationary deviation `sigma` and correlation time `tau_s`.
    pub fn new(sigma: f64, tau_s: f64) -> Self {
        Self {
            value: 0.0,
            sigma,
            tau_s,
            cache: (f64::NAN, 0.0, 0.0),
        }
    }

    /// Advances by `dt` with the unit-normal sample `w`; a non-positive or non-finite `dt`
    /// leaves the value as it is.
    pub fn step(&mut self, dt: f64, w: f64) -> f64 {
        if !(dt.is_finite() && dt > 0.0) {
            return self.value;
        }
        if self.cache.0 != dt {
            let decay = (-dt / self.tau_s).exp();
            self.cache = (dt, decay, self.sigma * (1.0 - decay * decay).sqrt());
        }
        self.value = self.cache.1 * self.value + self.cache.2 * w;
        self.value
    }
}

/// How often the variation is redrawn, s. The discretisation is exact for any interval, and
/// water changes over seconds, so 10 Hz loses nothing and spares a normal draw per axis on
/// every 100 Hz physics step.
const UPDATE_PERIOD_S: f64 = 0.1;

/// The water the vehicle flies in.
#[derive(Debug, Clone)]
pub struct Current {
    mean: Vector3<f64>,
    variation: [GaussMarkov; 3],
    noise: Gaussian,
    varies: bool,
    /// Time since the variation was last advanced, s.
    pending_s: f64,
}

impl Current {
    /// The current of `config`, with its variation drawn from `seed`. The variation starts
    /// at 0 (the mean) rather than at a random stationary draw, so a run starts where the
    /// config says.
    pub fn new(config: &CurrentConfig, seed: u64) -> Self {
        Self {
            mean: Vector3::from(config.mean),
            variation: [GaussMarkov::new(config.sigma, config.tau_s); 3],
            noise: Gaussian::new(seed, CURRENT_STREAM),
            varies: config.sigma > 0.0,
            pending_s: 0.0,
        }
    }

    /// Water velocity in NED, m/s.
    pub fn velocity_ned(&self) -> Vector3<f64> {
        self.mean
            + Vector3::new(
                self.variation[0].value,
                self.variation[1].value,
                self.variation[2].value,
            )
    }

    /// Advances time by `dt`; the variation moves in steps of about `UPDATE_PERIOD_S`
    /// (every call when `dt` is longer) and holds in between.
    pub fn step(&mut self, dt: f64) {
        if !(self.varies && dt.is_finite() && dt > 0.0) {
            return;
        }
        self.pending_s += dt;
        // The tolerance absorbs float sums such as 10 x 0.01 falling short of 0.1.
        if self.pending_s >= UPDATE_PERIOD_S * (1.0 - 1e-9) {
            for axis in &mut self.variation {
                axis.step(self.pending_s, self.noise.sample());
            }
            self.pending_s = 0.0;
        }
    }
}
