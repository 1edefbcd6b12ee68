//! The cylinder's liquid pitch inertia I/m at the cost of a polynomial: the evaluation behind every
//! [`super::CylinderModes::model_into`], so that I₀ costs the issue #2 batch almost nothing.
//!
//! The term-by-term series of [`super::pitch`] needs about 13 a/h terms with a `tanh` each (thousands for a thin
//! layer), which made the batch benchmark four times slower. Here F(t) = I/(m a²), t = h/a, comes from one of
//! three forms, each checked against the term-by-term series to 1e-13 relative over its whole range
//! (`matches_the_term_by_term_series_everywhere` below, about 1600 fills from t = 1e-6 to 1e4):
//!
//! - **Shallow, t < 1/8: the second series' asymptotic sum.** The Fourier series in z of [`super::pitch`]
//!   (module docs, "Cross-check") reads F = 1/4 + t²/12 − (32 t²/π⁴) Σ_j R(x_j)/(2j + 1)⁴ with
//!   R(x) = I₂(x)/I₁'(x) = 2I₂/(I₀ + I₂) and x_j = (2j + 1)π/t. Hankel's expansion
//!   I_ν(x) = eˣ(2πx)^{-1/2} Σ_k (−1)^k a_k(ν) x^{-k} + O(e^{-x}) (DLMF 10.40.1, 10.17.1) gives
//!   R(x) = Σ_k r_k x^{-k} + O(e^{-2x}) with r_k from dividing the two power series (r = 1, −1, −1/2, 1/8, 5/8, …),
//!   so F = 1/4 + t²/12 − (32 t²/π⁴) Σ_k r_k (t/π)^k λ(4 + k), λ(s) = Σ_j (2j + 1)^{-s} = (1 − 2^{-s}) ζ(s). No
//!   transcendental function per call. Error: below t = 1/8, x_0 ≥ 8π and e^{-2x_0} < 2e-22; with 16 terms the first
//!   neglected one, |r_16| (t/π)^16 λ(20) < 2e-16, is below 1e-17 of F once multiplied by 32t²/π⁴ < 6e-3. The
//!   k = 0 term alone gives the shallow limit F → 1/4 − t²/4 (λ(4) = π⁴/96).
//! - **Middle, 1/8 ≤ t < 8: piecewise Chebyshev interpolation** of G(t) = 1/4 + t²/12 − F(t) (= 8 Σ_n
//!   (1 − tanh y_n/y_n)/(ξ_n²(ξ_n² − 1)), y_n = ξ_n t/2) on 16 pieces per octave, degree 8, built once from the
//!   term-by-term series at first use (about a millisecond) and evaluated as monomials by Estrin's scheme (a short
//!   dependency chain: Clenshaw's recurrence of degree 11 doubled the batch time). G is analytic in the right
//!   half-plane; its singularities (the poles of tanh y_n, t = iπ(2k + 1)/ξ_n) lie on the imaginary axis, so on a
//!   piece [t₀, t₀(1 + 1/16)] the Bernstein ellipse reaches ρ ≥ 33 + √1088 ≈ 66 and the interpolation error is of
//!   order ρ^{-9} ≈ 4e-17 of G's size there (Trefethen, *Approximation Theory and Approximation Practice*,
//!   Thm 8.2); the test measures it.
//! - **Deep, t ≥ 8: the first series with tanh y_n = 1 past n = 1.** F = t²/12 − 3/4 + (16/t)(w₁ tanh y₁ + Σ_{n≥2} w_n),
//!   w_n = 1/(ξ_n³(ξ_n² − 1)) (module docs of [`super::pitch`]); at t = 8, 1 − tanh y₂ < 5e-19. tanh y₁ =
//!   tanh(ξ₁h/2a) is the mode-1 `tanh(x/2)` that [`super::CylinderModes::model_into`] has already computed for
//!   Eq. (25), passed in so that the deep path costs no exponential either.

use super::pitch_series::{liquid_pitch_inertia_per_mass_series, w_sum_from_second};
use std::sync::OnceLock;

/// Below this t = h/a, the shallow asymptotic sum; a power of two, so that octaves start on it.
const SHALLOW_BELOW: f64 = 0.125;
/// From this t = h/a up, the deep form; a power of two.
const DEEP_FROM: f64 = 8.0;
/// log2 of SHALLOW_BELOW.
const FIRST_OCTAVE: i32 = -3;
const OCTAVES: usize = 6;
const PIECES_PER_OCTAVE: usize = 16;
/// Coefficients per piece (degree + 1). Estrin's scheme below is written out for exactly 9.
const COEFFICIENTS: usize = 9;
/// Terms of the shallow asymptotic sum.
const SHALLOW_TERMS: usize = 16;

/// ξ₁, the first zero of J₁' (A&S Table 9.5), for the deep form's tanh when the caller has none.
const XI_1: f64 = 1.841_183_781_340_659_3;

struct Tables {
    /// G on each piece as a polynomial in u ∈ [−1, 1] (monomial coefficients of its Chebyshev interpolant), piece
    /// after piece.
    middle: Vec<[f64; COEFFICIENTS]>,
    /// q_k = (32/π⁴) r_k λ(4 + k)/π^k: F = 1/4 + t²/12 − t² Σ q_k t^k.
    shallow: [f64; SHALLOW_TERMS],
    /// w₁ and Σ_{n≥2} w_n.
    w1: f64,
    w_rest: f64,
}

fn tables() -> &'static Tables {
    static TABLES: OnceLock<Tables> = OnceLock::new();
    TABLES.get_or_init(|| {
        let (w1, w_rest) = w_sum_from_second();
        Tables {
            middle: middle_table(),
            shallow: shallow_coefficients(),
            w1,
            w_rest,
        }
    })
}

/// r_k of R(x) = 2I₂/(I₀ + I₂) = Σ r_k x^{-k}, from Hankel's coefficients a_k(ν) = Π_{j≤k} (4ν² − (2j − 1)²)/(k! 8^k)
/// (DLMF 10.17.1) by power-series division. Every r_k is a dyadic rational of a few bits, exact in f64.
pub(crate) fn bessel_ratio_coefficients() -> [f64; SHALLOW_TERMS] {
    let hankel = |nu2x4: f64| {
        let mut series = [0.0; SHALLOW_TERMS];
        let mut a = 1.0;
        for (k, slot) in series.iter_mut().enumerate() {
            if k > 0 {
                let odd = (2 * k - 1) as f64;
                a *= -(nu2x4 - odd * odd) / (8.0 * k as f64);
            }
            *slot = a;
        }
        series
    };
    let (p0, p2) = (hankel(0.0), hankel(16.0));
    let mut r = [0.0; SHALLOW_TERMS];
    for k in 0..SHALLOW_TERMS {
        let known: f64 = (0..k).map(|j| r[j] * (p0[k - j] + p2[k - j])).sum();
        r[k] = (2.0 * p2[k] - known) / (p0[0] + p2[0]);
    }
    r
}

/// λ(s) = Σ_{j≥0} (2j + 1)^{-s} for s ≥ 4: 100 terms and the Euler–Maclaurin tail ∫ + f/2 − f'/12 + f'''/720 at
/// j = 100, whose next term (f⁽⁵⁾/30240) is below 1e-21.
fn dirichlet_lambda(s: i32) -> f64 {
    let f = |j: f64| (2.0 * j + 1.0).powi(-s);
    let head: f64 = (0..100).rev().map(|j| f(f64::from(j))).sum();
    let (j, sf): (f64, f64) = (100.0, f64::from(s));
    let u = 2.0 * j + 1.0;
    let integral = u.powi(1 - s) / (2.0 * (sf - 1.0));
    let d1 = -2.0 * sf * u.powi(-s - 1);
    let d3 = -8.0 * sf * (sf + 1.0) * (sf + 2.0) * u.powi(-s - 3);
    head + integral + 0.5 * f(j) - d1 / 12.0 + d3 / 720.0
}

fn shallow_coefficients() -> [f64; SHALLOW_TERMS] {
    let pi = std::f64::consts::PI;
    let r = bessel_ratio_coefficients();
    let mut q = [0.0; SHALLOW_TERMS];
    for (k, slot) in q.iter_mut().enumerate() {
        *slot = 32.0 / pi.powi(4) * r[k] * dirichlet_lambda(4 + k as i32) / pi.powi(k as i32);
    }
    q
}

/// The Chebyshev interpolant of G on each piece, at the Chebyshev points of the first kind, converted to monomials
/// in u (well conditioned here: |c_k| falls as ρ^{-k} with ρ ≥ 60 while T_k's coefficients grow as (1 + √2)^k).
fn middle_table() -> Vec<[f64; COEFFICIENTS]> {
    let n = COEFFICIENTS;
    let mut pieces = Vec::with_capacity(OCTAVES * PIECES_PER_OCTAVE);
    for octave in 0..OCTAVES {
        let base = 2f64.powi(FIRST_OCTAVE + octave as i32);
        for piece in 0..PIECES_PER_OCTAVE {
            let width = base / PIECES_PER_OCTAVE as f64;
            let lo = base + piece as f64 * width;
            let angle = |i: usize| std::f64::consts::PI * (i as f64 + 0.5) / n as f64;
            let values: Vec<f64> = (0..n)
                .map(|i| {
                    let t = lo + 0.5 * width * (1.0 + angle(i).cos());
                    0.25 + t * t / 12.0 - liquid_pitch_inertia_per_mass_series(1.0, t)
                })
                .collect();
            let mut monomial = [0.0; COEFFICIENTS];
            // T_{k−1} and T_k as monomial coefficient arrays, advanced by T_{k+1} = 2u T_k − T_{k−1}.
            let (mut previous, mut current) = ([0.0; COEFFICIENTS], [0.0; COEFFICIENTS]);
            current[0] = 1.0;
            for k in 0..n {
                let sum: f64 = (0..n)
                    .map(|i| values[i] * (k as f64 * angle(i)).cos())
                    .sum();
                let c = sum * if k == 0 { 1.0 } else { 2.0 } / n as f64;
                for (m, t) in monomial.iter_mut().zip(&current) {
                    *m += c * t;
                }
                let mut next = [0.0; COEFFICIENTS];
                for j in 0..n {
                    let shifted = if j > 0 { current[j - 1] } else { 0.0 };
                    next[j] = if k == 0 {
                        shifted
                    } else {
                        2.0 * shifted - previous[j]
                    };
                }
                previous = current;
                current = next;
            }
            pieces.push(monomial);
        }
    }
    pieces
}

/// I/(m a²) of the liquid in a flat cylinder with t = h/a (finite, positive), pitching about its centre of mass with
/// the free surface frozen (see [`super::pitch`]). `tanh_half_1` is tanh(ξ₁ t/2) if the caller has it.
#[inline]
pub(crate) fn inertia_per_mass_a2(t: f64, tanh_half_1: Option<f64>) -> f64 {
    let tables = tables();
    if t < SHALLOW_BELOW {
        let t2 = t * t;
        let sum = tables.shallow.iter().rev().fold(0.0, |acc, &q| acc * t + q);
        0.25 + t2 / 12.0 - t2 * sum
    } else if t < DEEP_FROM {
        // t = 2^e (1 + f), f in [0, 1): the octave from the exponent bits, the piece from f's leading bits.
        let bits = t.to_bits();
        let exponent = ((bits >> 52) & 0x7ff) as i32 - 1023;
        let mantissa = f64::from_bits((bits & ((1u64 << 52) - 1)) | (1023u64 << 52)); // 1 + f
        let scaled = (mantissa - 1.0) * PIECES_PER_OCTAVE as f64;
        let piece = (scaled as usize).min(PIECES_PER_OCTAVE - 1);
        let u = 2.0 * (scaled - piece as f64) - 1.0;
        let index = (exponent - FIRST_OCTAVE) as usize * PIECES_PER_OCTAVE + piece;
        let c = &tables.middle[index];
        // Estrin's scheme: a dependency chain of four multiply-adds instead of Horner's eight.
        let (u2, u4) = (u * u, u * u * u * u);
        let low = (c[0] + c[1] * u) + (c[2] + c[3] * u) * u2;
        let high = (c[4] + c[5] * u) + (c[6] + c[7] * u) * u2;
        let g = low + high * u4 + c[8] * (u4 * u4);
        0.25 + t * t / 12.0 - g
    } else {
        let tanh = tanh_half_1.unwrap_or_else(|| (0.5 * XI_1 * t).tanh());
        t * t / 12.0 - 0.75 + 16.0 / t * (tables.w1 * tanh + tables.w_rest)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The issue-#6 requirement on this evaluation: the term-by-term series to 1e-12 relative everywhere (it holds
    /// to 1e-13), on a log sweep that lands on piece boundaries, octave boundaries and both switch points.
    #[test]
    fn matches_the_term_by_term_series_everywhere() {
        let mut worst: (f64, f64) = (0.0, 0.0);
        // A log sweep of 1400 fills over h/a = 1e-3..1e4 (the reference costs 16 a/h terms below,
        // so the thinnest layers get single points).
        let mut fills: Vec<f64> = (0..=1400)
            .map(|k| 10f64.powf(-3.0 + 7.0 * f64::from(k) / 1400.0))
            .collect();
        fills.extend([1e-6, 3e-6, 1e-5, 3e-5, 1e-4, 3e-4]);
        for octave in -4..=4 {
            for piece in 0..=PIECES_PER_OCTAVE {
                let t = 2f64.powi(octave) * (1.0 + piece as f64 / PIECES_PER_OCTAVE as f64);
                fills.extend([t, t * (1.0 - 1e-15), t * (1.0 + 1e-15)]);
            }
        }
        for t in fills {
            let fast = inertia_per_mass_a2(t, None);
            let series = liquid_pitch_inertia_per_mass_series(1.0, t);
            let rel = (fast - series).abs() / series;
            if rel > worst.0 {
                worst = (rel, t);
            }
        }
        println!(
            "worst relative difference {:e} at h/a = {}",
            worst.0, worst.1
        );
        assert!(worst.0 < 1e-13, "{worst:?}");
    }

    /// The r_k against the exact rationals of the same division done in rational arithmetic (Python
    /// `fractions.Fraction`, run once for this test): r = 1, −1, −1/2, 1/8, 5/8, 121/128, 41/32, 2321/1024, 47/8.
    #[test]
    fn bessel_ratio_coefficients_are_the_exact_rationals() {
        let r = bessel_ratio_coefficients();
        let exact = [
            1.0,
            -1.0,
            -0.5,
            0.125,
            0.625,
            121.0 / 128.0,
            41.0 / 32.0,
            2321.0 / 1024.0,
            47.0 / 8.0,
        ];
        for (k, (&ours, &want)) in r.iter().zip(&exact).enumerate() {
            assert_eq!(ours, want, "r_{k}");
        }
    }

    #[test]
    fn dirichlet_lambda_closed_forms() {
        let pi = std::f64::consts::PI;
        assert!((dirichlet_lambda(4) - pi.powi(4) / 96.0).abs() < 4.5e-16); // two ulp
        assert!((dirichlet_lambda(6) - pi.powi(6) / 960.0).abs() < 4.5e-16); // two ulp
        assert!((dirichlet_lambda(8) - 17.0 * pi.powi(8) / 161_280.0).abs() < 4.5e-16); // two ulp
    }

    /// The deep form with the caller's tanh equals the one computing its own.
    #[test]
    fn deep_form_uses_the_given_tanh() {
        for t in [8.0, 20.0, 1e3] {
            let own = inertia_per_mass_a2(t, None);
            let given = inertia_per_mass_a2(t, Some((0.5 * XI_1 * t).tanh()));
            assert_eq!(own, given);
        }
    }
}
