//! Band-limited sensor noise, deterministic per seed.

use super::Sensor;
use crate::error::{ParamError, check};
use crate::scalar::{Real, lit, to_f64};
use crate::state::JointState;
use nalgebra::{SMatrix, SVector};

/// Sinusoids per joint and per signal (q, q̇) in [`SensorNoise`].
pub const NOISE_COMPONENTS: usize = 8;

/// Parameters of [`SensorNoise`]; the sinusoids are drawn from `seed` at construction.
#[derive(Debug, Clone, Copy, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(feature = "serde", serde(deny_unknown_fields))]
pub struct NoiseParams<T> {
    /// The seed: the same seed gives the same noise, bit for bit.
    pub seed: u64,
    /// σ_q ≥ 0: the position noise's standard deviation (rad or m).
    pub position_std: T,
    /// σ_q̇ ≥ 0: the velocity noise's standard deviation (rad/s or m/s).
    pub velocity_std: T,
    /// f_lo > 0 (Hz): the band's lower edge.
    pub band_low: T,
    /// f_hi ≥ f_lo (Hz): the band's upper edge.
    pub band_high: T,
}

/// Additive band-limited measurement noise, a sum of sinusoids with seeded frequencies and
/// phases per joint (Rice, "Mathematical analysis of random noise", Bell Syst. Tech. J. 23,
/// 1944: a sum of many sinusoids of random phase models Gaussian noise; with random
/// frequencies too, the spectral representation of Shinozuka & Deodatis, Appl. Mech. Rev.
/// 44(4), 1991):
///
/// n_q,i(t) = σ_q √(2/M) Σ_{m=1..M} sin(2π f_im t + φ_im), f_im ~ U[f_lo, f_hi],
/// φ_im ~ U[0, 2π), M = [`NOISE_COMPONENTS`],
///
/// and the same with its own draws for q̇; x_m = x + n. Each sinusoid has mean square ½, so
/// the time-averaged variance is M·σ²(2/M)/2 = σ² whatever the draw, and the spectrum lies
/// in [f_lo, f_hi].
///
/// Why not white noise drawn per call: the simulator evaluates the measurement at RK4's
/// stages t, t + h/2, t + h/2, t + h; independent draws there make the right-hand side
/// discontinuous at every stage, so the result depends on the step and the integrator
/// (not on the physics) and does not converge as h → 0. This noise is a smooth,
/// deterministic function of t: RK4's stages see one signal, a run is reproducible and
/// convergent, and refining h changes nothing but the integration error. Keep
/// f_hi below the Nyquist frequency of the step or sample period (1/(2h)).
#[derive(Debug, Clone, Copy, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(
    feature = "serde",
    serde(
        try_from = "NoiseParams<T>",
        into = "NoiseParams<T>",
        bound = "T: Real + serde::Serialize + serde::de::DeserializeOwned"
    )
)]
pub struct SensorNoise<T: Real, const N: usize> {
    p: NoiseParams<T>,
    /// 2π f (rad/s) and φ per joint (row) and component (column), for q then q̇.
    omega: (
        SMatrix<T, N, NOISE_COMPONENTS>,
        SMatrix<T, N, NOISE_COMPONENTS>,
    ),
    phase: (
        SMatrix<T, N, NOISE_COMPONENTS>,
        SMatrix<T, N, NOISE_COMPONENTS>,
    ),
}

/// SplitMix64 (Steele, Lea & Flood, "Fast splittable pseudorandom number generators",
/// OOPSLA 2014): a small, seedable generator with no dependency.
struct SplitMix64(u64);

impl SplitMix64 {
    fn next_u64(&mut self) -> u64 {
        self.0 = self.0.wrapping_add(0x9e37_79b9_7f4a_7c15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xbf58_476d_1ce4_e5b9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94d0_49bb_1331_11eb);
        z ^ (z >> 31)
    }

    /// Uniform in [0, 1), 53 bits.
    fn unit(&mut self) -> f64 {
        (self.next_u64() >> 11) as f64 * (1.0 / (1u64 << 53) as f64)
    }
}

impl<T: Real, const N: usize> SensorNoise<T, N> {
    /// Validates σ_q, σ_q̇ finite and ≥ 0, 0 < f_lo ≤ f_hi finite; draws the sinusoids.
    pub fn new(p: NoiseParams<T>) -> Result<Self, ParamError> {
        check::non_negative("σ_q (position noise std)", p.position_std)?;
        check::non_negative("σ_q̇ (velocity noise std)", p.velocity_std)?;
        check::positive("f_lo (noise band, Hz)", p.band_low)?;
        check::positive("f_hi (noise band, Hz)", p.band_high)?;
        if p.band_high < p.band_low {
            return Err(ParamError {
                name: "f_hi (noise band, Hz)",
                value: to_f64(p.band_high),
                requirement: ">= f_lo",
            });
        }
        let mut rng = SplitMix64(p.seed);
        let (lo, hi) = (to_f64(p.band_low), to_f64(p.band_high));
        let tau = core::f64::consts::TAU;
        let mut draw = |scale: f64, offset: f64| {
            SMatrix::<T, N, NOISE_COMPONENTS>::from_fn(|_, _| lit(offset + scale * rng.unit()))
        };
        let omega_q = draw(tau * (hi - lo), tau * lo);
        let phase_q = draw(tau, 0.0);
        let omega_qd = draw(tau * (hi - lo), tau * lo);
        let phase_qd = draw(tau, 0.0);
        Ok(Self {
            p,
            omega: (omega_q, omega_qd),
            phase: (phase_q, phase_qd),
        })
    }

    /// The parameters.
    pub fn params(&self) -> &NoiseParams<T> {
        &self.p
    }

    /// The noise n(t) = (n_q(t), n_q̇(t)) added to the state.
    pub fn sample(&self, t: T) -> JointState<T, N> {
        let amplitude = (lit::<T>(2.0) / lit(NOISE_COMPONENTS as f64)).sqrt();
        let sum = |omega: &SMatrix<T, N, NOISE_COMPONENTS>,
                   phase: &SMatrix<T, N, NOISE_COMPONENTS>,
                   std: T| {
            SVector::<T, N>::from_fn(|i, _| {
                let mut s = T::zero();
                for m in 0..NOISE_COMPONENTS {
                    s += (omega[(i, m)] * t + phase[(i, m)]).sin();
                }
                s * std * amplitude
            })
        };
        JointState::new(
            sum(&self.omega.0, &self.phase.0, self.p.position_std),
            sum(&self.omega.1, &self.phase.1, self.p.velocity_std),
        )
    }
}

impl<T: Real, const N: usize> TryFrom<NoiseParams<T>> for SensorNoise<T, N> {
    type Error = ParamError;
    fn try_from(p: NoiseParams<T>) -> Result<Self, ParamError> {
        Self::new(p)
    }
}

impl<T: Real, const N: usize> From<SensorNoise<T, N>> for NoiseParams<T> {
    fn from(n: SensorNoise<T, N>) -> Self {
        n.p
    }
}

impl<T: Real, const N: usize> Sensor<T, N> for SensorNoise<T, N> {
    type State = ();
    fn initial_state(&self, _: T, _: &JointState<T, N>) {}
    #[inline]
    fn measure(&self, t: T, x: &JointState<T, N>, _: &()) -> JointState<T, N> {
        let n = self.sample(t);
        JointState::new(x.q + n.q, x.qd + n.qd)
    }
    fn state_rate(&self, _: T, _: &JointState<T, N>, _: &()) {}
}

#[cfg(test)]
mod tests {
    use super::*;

    /// n(t) = σ √(2/K) Σₘ sin(ωₘ t + φₘ) by hand, with every component set to ω = 2,
    /// φ = 0.5 (position) and ω = 3, φ = −1 (velocity): K sin(ω t + φ) σ √(2/K).
    #[test]
    fn the_sum_of_sinusoids_by_hand() {
        let mut n = SensorNoise::<f64, 2>::new(NoiseParams {
            seed: 7,
            position_std: 0.01,
            velocity_std: 0.2,
            band_low: 1.0,
            band_high: 50.0,
        })
        .unwrap();
        n.omega = (SMatrix::repeat(2.0), SMatrix::repeat(3.0));
        n.phase = (SMatrix::repeat(0.5), SMatrix::repeat(-1.0));
        let t = 0.7;
        let k = NOISE_COMPONENTS as f64;
        let x = n.sample(t);
        let (q, qd) = (
            0.01 * (2.0 / k).sqrt() * k * (2.0 * t + 0.5).sin(),
            0.2 * (2.0 / k).sqrt() * k * (3.0 * t - 1.0).sin(),
        );
        for i in 0..2 {
            assert!(
                (x.q[i] - q).abs() < 1e-15 && (x.qd[i] - qd).abs() < 1e-14,
                "{x:?}"
            );
        }
    }

    /// The reference SplitMix64 stream from seed 0 (Vigna's `splitmix64.c`).
    #[test]
    fn splitmix64_matches_the_reference_stream() {
        let mut g = SplitMix64(0);
        assert_eq!(
            [g.next_u64(), g.next_u64(), g.next_u64()],
            [
                0xe220_a839_7b1d_cdaf,
                0x6e78_9e6a_a1b9_65f4,
                0x06c4_5d18_8009_454f
            ]
        );
    }

    /// `unit` is the top 53 bits of the next output over 2⁵³: x / 2⁶⁴ to within 2⁻⁵³.
    #[test]
    fn unit_is_the_next_output_scaled_to_the_unit_interval() {
        let mut g = SplitMix64(0);
        let u = g.unit();
        let x = 0xe220_a839_7b1d_cdaf_u64 as f64 / 2f64.powi(64);
        assert!(
            (0.0..1.0).contains(&u) && (u - x).abs() <= 2f64.powi(-53),
            "{u} vs {x}"
        );
    }
}
