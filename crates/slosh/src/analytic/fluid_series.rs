//! The fluid's own transfer functions for the cylinder, the infinite series of memo Eqs., (A-118), summed to a
//! stated accuracy: the reference every truncated mechanical model is measured against.
//!
//! Per unit tank acceleration a0 = s² x0, with A_n and B_n of Eqs. (23), (A-137) and p_n² = g λ_n tanh λ_n h:
//!
//! F/a0 = −m [(1 − Σ A_n) + Σ A_n p_n² / (s² + p_n²)],
//! M_0/a0 = −m [(B − Σ B_n) + Σ B_n p_n² / (s² + p_n²)],   B = a²/(4h) − h/2.
//!
//! (Eq. A-117 rearranged with s⁴/(s²+p²) = s² − s² p²/(s²+p²).)
//!
//! ## Summation
//! The series is summed for every s with |s| ≤ ω_max, the highest frequency the caller will evaluate. A term left out
//! changes the sums by −A_n s²/(s² + p_n²) (and likewise B_n): small where p_n ≫ |s|, but near a pole p_n ≈ |s| it is
//! resonant, however small A_n is. So terms are kept
//! 1. at least up to the first n with p_n² ≥ 4 ω_max²: for every later n and |s| ≤ ω_max, |s²/(s² + p_n²)| ≤
//!    (1/4)/(1 − 1/4) = 1/3, so the omitted part is at most a third of Σ_{n>N} |A_n|;
//! 2. and until that static tail, estimated as n·|term_n| (the terms fall at least as n⁻², so the tail of a p-power
//!    series is at most term_n·n/(p−1)), is below `tolerance` times the force and moment scales m and m(|B|+h).
//!
//! Within a relative distance δ of a pole the transfer function is ill-conditioned in s itself: rounding s² + p_n²
//! costs about ε/δ of the value in any double-precision evaluation, so there the error is the larger of the
//! tolerance (times m) and that rounding (times the value, which is then far above m).
//!
//! The series refuses when either needs more than [`MAX_TERMS`] terms (a very shallow tank, h/a ≪ 1e-4, at a tight
//! tolerance; or an ω_max hundreds of times the first mode's). The number of terms and the tail estimate are reported.
//!
//! Evaluating the sum at many s is accelerated without approximation beyond the tolerance: past the first K(s) terms,
//! where p_n² ≥ 4|s|², 1/(1 + s²/p_n²) is expanded in powers of s²/p_n² (ratio ≤ 1/4, 26 powers ⇒ < 1e-15), and the
//! moment sums Σ_{n>K} w_n p_n^{−2j} are precomputed once at every K up to 2048, then at powers of two. So each
//! evaluation costs about K(s)
//! terms plus 52 multiply-adds, however many terms the series needs.

use num_complex::Complex64;
use serde::Serialize;

use super::{CylinderModes, CylinderState, Hyperbolic};
use crate::bessel::JPrimeZeros;
use crate::error::InputError;

/// The most terms a series will sum (shallow liquid, h/a ≪ 1e-4, converges slowly: terms fall as n⁻² until
/// n ≈ a/(πh); a deep tank needs n ≈ 4 (ω_max/ω₁)² ξ₁/π terms to pass ω_max, 23,000 at 100 ω₁).
pub const MAX_TERMS: usize = 200_000;
const POWERS: usize = 26;
/// Suffix sums are stored for every K below this, then at powers of two (memory: 0.4 kB per level).
const DENSE_LEVELS: usize = 2048;

/// The converged fluid series of one cylinder state.
#[derive(Debug, Clone)]
pub struct FluidSeries {
    mass_kg: f64,
    /// The highest |s| at which the sums meet the tolerance.
    max_omega_rad_s: f64,
    /// (A_n, B_n, p_n²) for n = 1..terms.
    terms: Vec<(f64, f64, f64)>,
    /// 1 − Σ A_n and B − Σ B_n over all kept terms: the fluid's "fixed" parts.
    force_direct: f64,
    moment_direct_m: f64,
    /// Level k holds K = `level_start(k)` and Σ_{n>K} (A_n, B_n) p_n^{−2j}, j = 0..POWERS.
    levels: Vec<(usize, [f64; POWERS], [f64; POWERS])>,
    tail_estimate: f64,
}

/// What the summation achieved.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct SeriesAccuracy {
    pub n_terms: usize,
    pub requested_relative_tolerance: f64,
    pub estimated_relative_tail: f64,
}

impl FluidSeries {
    /// Sums the series for `state` to the relative `tolerance` (e.g. 1e-9), at every s with |s| ≤
    /// `max_omega_rad_s`.
    pub fn new(
        state: CylinderState,
        tolerance: f64,
        max_omega_rad_s: f64,
    ) -> Result<Self, InputError> {
        let state = state.validated()?;
        if !(tolerance.is_finite() && tolerance > 0.0 && tolerance < 1.0) {
            return Err(InputError::new("tolerance", tolerance, "must be in (0, 1)"));
        }
        if !(max_omega_rad_s.is_finite() && max_omega_rad_s >= 0.0) {
            return Err(InputError::new(
                "max_omega_rad_s",
                max_omega_rad_s,
                "must be a finite frequency, 0 or more",
            ));
        }
        let (a, h, g) = (state.radius_m, state.depth_m, state.accel_m_s2);
        let b_static = a * a / (4.0 * h) - 0.5 * h;
        let moment_scale = b_static.abs() + h;
        let four_omega2 = 4.0 * max_omega_rad_s * max_omega_rad_s;
        let mut terms = Vec::new();
        let mut tail_estimate = f64::INFINITY;
        let mut past_omega = false;
        for xi_n in JPrimeZeros::new(1).take(MAX_TERMS) {
            let lambda = xi_n / a;
            let x = lambda * h;
            let t = Hyperbolic::of(x, 1.0 / x);
            let inv = 1.0 / (xi_n * xi_n - 1.0);
            let a_n = 2.0 * t.tanh_over_x * inv;
            let b_n = 2.0 * (2.0 * t.sech - 1.0) * inv / (lambda * lambda * h);
            let p2 = g * lambda * t.tanh;
            terms.push((a_n, b_n, p2));
            let n = terms.len() as f64;
            tail_estimate = (n * a_n).max(n * b_n.abs() / moment_scale);
            past_omega = p2 >= four_omega2;
            if past_omega && tail_estimate < tolerance {
                break;
            }
        }
        if !past_omega {
            return Err(InputError::new(
                "max_omega_rad_s",
                max_omega_rad_s,
                "is beyond the 200000th pole of the fluid series: too high a frequency to sum exactly",
            ));
        }
        if tail_estimate >= tolerance {
            return Err(InputError::new(
                "tolerance",
                tolerance,
                "is not reached within 200000 terms of the series for this depth/radius (a very shallow tank \
                 converges slowly): ask for a looser tolerance",
            ));
        }
        let force_direct = 1.0 - terms.iter().map(|t| t.0).sum::<f64>();
        let moment_direct_m = b_static - terms.iter().map(|t| t.1).sum::<f64>();
        let levels = Self::suffix_moments(&terms);
        Ok(Self {
            mass_kg: state.liquid_mass_kg(),
            max_omega_rad_s,
            terms,
            force_direct,
            moment_direct_m,
            levels,
            tail_estimate,
        })
    }

    /// The highest |s| at which [`FluidSeries::per_acceleration`] meets the tolerance.
    pub fn max_omega_rad_s(&self) -> f64 {
        self.max_omega_rad_s
    }

    /// Suffix sums Σ_{n>K} w_n p_n^{−2j} at K = 0, 1, 2, 4, …, accumulated from the last term back.
    fn suffix_moments(terms: &[(f64, f64, f64)]) -> Vec<(usize, [f64; POWERS], [f64; POWERS])> {
        // Every K up to DENSE_LEVELS (so an evaluation sums no more terms than it must), then powers of two.
        let mut starts: Vec<usize> = (0..terms.len().min(DENSE_LEVELS)).collect();
        let mut k = DENSE_LEVELS.next_power_of_two();
        while k < terms.len() {
            starts.push(k);
            k *= 2;
        }
        let mut levels = Vec::with_capacity(starts.len());
        let (mut force, mut moment) = ([0.0; POWERS], [0.0; POWERS]);
        let mut next_level = starts.len();
        for index in (0..terms.len()).rev() {
            let (a_n, b_n, p2) = terms[index];
            let inv_p2 = 1.0 / p2;
            let mut power = 1.0;
            for j in 0..POWERS {
                force[j] += a_n * power;
                moment[j] += b_n * power;
                power *= inv_p2;
            }
            // After adding term index (n = index + 1), the sums cover n > index.
            while next_level > 0 && starts[next_level - 1] == index {
                next_level -= 1;
                levels.push((index, force, moment));
            }
        }
        levels.reverse();
        // All terms explicit: for |s| beyond every kept p_n.
        levels.push((terms.len(), [0.0; POWERS], [0.0; POWERS]));
        levels
    }

    pub fn accuracy(&self, tolerance: f64) -> SeriesAccuracy {
        SeriesAccuracy {
            n_terms: self.terms.len(),
            requested_relative_tolerance: tolerance,
            estimated_relative_tail: self.tail_estimate,
        }
    }

    /// (F/a0 in kg, M_0/a0 in kg·m) at s, within the tolerance for |s| ≤ [`FluidSeries::max_omega_rad_s`] (beyond
    /// it, a pole of the omitted terms may lie near s).
    pub fn per_acceleration(&self, s: Complex64) -> (Complex64, Complex64) {
        let s2 = s * s;
        let four_s2 = 4.0 * s2.norm();
        // The smallest stored level K whose first excluded term already satisfies p² ≥ 4|s|² (p² grows with n, so
        // the predicate is monotone in K: binary search). The last level keeps every term explicit and qualifies.
        let index = self
            .levels
            .partition_point(|(k, ..)| self.terms.get(*k).is_some_and(|t| t.2 < four_s2));
        let level = &self.levels[index.min(self.levels.len() - 1)];
        let (k, force_moments, moment_moments) = level;
        let mut force = Complex64::new(self.force_direct, 0.0);
        let mut moment = Complex64::new(self.moment_direct_m, 0.0);
        for &(a_n, b_n, p2) in &self.terms[..*k] {
            let ratio = p2 / (s2 + p2);
            force += a_n * ratio;
            moment += b_n * ratio;
        }
        // Σ_{n>K} w_n / (1 + s²/p_n²) = Σ_j (−s²)^j Σ_{n>K} w_n p_n^{−2j}, evaluated by Horner in −s².
        let minus_s2 = -s2;
        let horner = |moments: &[f64; POWERS]| {
            moments
                .iter()
                .rev()
                .fold(Complex64::new(0.0, 0.0), |acc, &c| acc * minus_s2 + c)
        };
        force += horner(force_moments);
        moment += horner(moment_moments);
        (-self.mass_kg * force, -self.mass_kg * moment)
    }
}

impl CylinderModes {
    /// The fluid's force transfer function F_x(s)/x0(s), N/m, memo Eq., its series truncated at N terms.
    pub fn fluid_force_per_displacement(&self, state: CylinderState, s: Complex64) -> Complex64 {
        self.truncated_fluid(state, s).0
    }

    /// The fluid's moment transfer function M_0(s)/x0(s) about the centre of the undisturbed free surface, N,
    /// memo Eq. (A-118) (with the moment integrals of Eq. A-112), its series truncated at N terms.
    pub fn fluid_moment_per_displacement(&self, state: CylinderState, s: Complex64) -> Complex64 {
        self.truncated_fluid(state, s).1
    }

    fn truncated_fluid(&self, state: CylinderState, s: Complex64) -> (Complex64, Complex64) {
        let (a, h, g) = (state.radius_m, state.depth_m, state.accel_m_s2);
        let s2 = s * s;
        let mut force = Complex64::new(0.0, 0.0);
        let mut moment = Complex64::new(0.0, 0.0);
        for (&xi, &inv) in self.xi.iter().zip(&self.inv_xi2_minus_1) {
            let lambda = xi / a;
            let t = Hyperbolic::of(lambda * h, 1.0 / (lambda * h));
            let p2 = g * lambda * t.tanh;
            force += 2.0 * t.tanh_over_x * inv / (s2 + p2);
            moment += 2.0 * (2.0 * t.sech - 1.0) * inv / (lambda * lambda * h * (s2 + p2));
        }
        let m = state.liquid_mass_kg();
        (
            -m * (s2 - s2 * s2 * force),
            m * ((0.5 * h - a * a / (4.0 * h)) * s2 + s2 * s2 * moment),
        )
    }
}
