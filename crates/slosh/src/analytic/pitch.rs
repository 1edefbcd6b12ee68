//! The liquid's effective pitch inertia in a flat-bottomed upright cylinder, and the fixed-mass inertia I₀ of the
//! equivalent mechanical model.
//!
//! ## Stokes–Zhukovsky potential (derived here)
//! Pitching at rate Ω about the horizontal y axis through the liquid's centre of mass, with the free surface held
//! flat (a rigid lid: the slosh modes are the model's springs, so the frozen liquid is the model with its springs
//! locked), the velocity potential is Ω Ψ with ΔΨ = 0 and ∂Ψ/∂n equal to the normal velocity of the rigid rotation
//! v = ŷ × r = (z, 0, −x) on every boundary. Take z from the centre of mass, so the liquid fills r ≤ a,
//! −h/2 ≤ z ≤ h/2; then ∂Ψ/∂n = z cos θ on the wall, −x on the lid (n = +ẑ) and +x on the bottom (n = −ẑ).
//! The harmonic xz meets the wall condition exactly and gives ∂/∂n = +x on the lid, −x on the bottom, so
//! Ψ = xz + F with ∂F/∂r = 0 on the wall and ∂F/∂z = −2x on both lid and bottom. With the Fourier–Bessel series
//! r = Σ 2a J1(λ_n r)/((ξ_n² − 1) J1(ξ_n)) (ξ_n the zeros of J1', λ_n = ξ_n/a; the same series as in
//! analytic/mod.rs),
//!
//! F = −Σ 4a J1(λ_n r) sinh(λ_n z) cos θ / ((ξ_n² − 1) J1(ξ_n) λ_n cosh(λ_n h/2)).
//!
//! The effective inertia is I = 2T/Ω² = ρ ∫ |∇Ψ|² dV. Expanding ∇Ψ = ∇(xz) + ∇F and applying Green's identity
//! to the cross term and to |∇F|² (both xz and F are harmonic), the lid and bottom integrals cancel and
//! I = I_solid + 2ρ ∮_wall F z cos θ dS, with I_solid = m (a²/4 + h²/12). With
//! ∫_{−c}^{c} z sinh(λz) dz = 2 (c cosh λc/λ − sinh λc/λ²) and m = ρπa²h this gives
//!
//! I / m = a²/4 + h²/12 − 8 a² Σ (1 − tanh(y_n)/y_n) / (ξ_n² (ξ_n² − 1)),   y_n = ξ_n h/(2a),
//!
//! equivalently (with Σ 2/(ξ_n²(ξ_n² − 1)) = 1/4, NOTES.md) I/m = h²/12 − 3a²/4 + (16a³/h) Σ tanh(ξ_n h/2a) /
//! (ξ_n³(ξ_n² − 1)). Abramson (NASA SP-106 ch. 6) and Dodge (2000 ch. 3) give the cylinder's liquid inertia and I₀
//! as series of this kind in the same zeros ξ_n; the derivation above is ours, it has not been compared term by
//! term with their printed equations, and no equation number of theirs is quoted. Its checks are the independent
//! second series below, the solver, and the limits.
//!
//! Cross-check (also derived here, used in the tests): writing instead Ψ = −xz + G, G meets ∂G/∂z = 0 on lid and
//! bottom and ∂G/∂r = 2z cos θ on the wall; with z = Σ (2/c) (−1)^j sin(ν_j z)/ν_j² on [−c, c], c = h/2,
//! ν_j = (2j + 1)π/h, G = Σ (4/c)(−1)^j sin(ν_j z) I1(ν_j r) cos θ/(ν_j³ I1'(ν_j a)) and
//! I = I_solid − (16 m/(c h)) Σ I2(ν_j a)/(ν_j⁴ I1'(ν_j a)). The two series agree to 1e-14 (SciPy, a = 1).
//!
//! The numerical solver computes the same I from the m = 1 Stokes–Zhukovsky potential by finite elements
//! (numeric/solver.rs); on the flat cylinder the two agree to 3e-8 relative for h/a 0.2..3 (tests/suite/pitch.rs).
//!
//! Checks: each term is positive, so I < I_solid (Kelvin's minimum-energy theorem). Shallow, y_n → 0:
//! 1 − tanh y/y → y²/3 and Σ 1/(ξ_n² − 1) = 1/2 give I/m → a²/4 − h²/4 → a²/4: a thin layer between a lid and a
//! bottom that move vertically together moves vertically with them, like a rigid disc. Deep, h/a → ∞:
//! I/m = h²/12 − 3a²/4 + O(a³/h), so I/I_solid → 1.
//!
//! ## Fixed-mass inertia
//! The model with locked springs must have the frozen liquid's inertia about the centre of mass:
//! I₀ = I − Σ m_n l_n² − m₀ l₀², with l_n = d_n − d_cg and l₀ the CG-preserving fixed-mass height (the l₀ of
//! SP-106 §6.2 and Dodge 2000 ch. 3, [`MechanicalModel::fixed_height_cg_preserving_from_surface_m`]), both from
//! the liquid's centre of mass. The N-mode model uses its own N modes; I is the liquid's (the series to
//! convergence). Deep tank: m_n → 0 faster than l_n² grows, so I₀/I_solid → 1 (the liquid pitches as a solid).
//! Shallow tank: I₀ is the small difference of large terms (m₀ l₀² grows as the fixed mass vanishes) and carries
//! the truncation of the model at N modes.
//!
//! ## Arithmetic
//! The reference series is summed term by term in [`super::pitch_series`]; the producer's hot path uses
//! [`liquid_pitch_inertia_per_mass`], which evaluates the same function from a shallow asymptotic sum, a Chebyshev
//! table and the deep closed form ([`super::pitch_fast`], equal to the series to 1e-13 relative over
//! h/a = 1e-6..1e4).

use crate::model::MechanicalModel;

pub use super::pitch_series::liquid_pitch_inertia_per_mass_series;

/// I/m of the liquid in a flat-bottomed cylinder of radius `a`, depth `h`, pitching about a horizontal axis
/// through its centre of mass with the free surface frozen (the Stokes–Zhukovsky inertia), m². See the module docs.
/// A few polynomial operations ([`super::pitch_fast`]); equal to [`liquid_pitch_inertia_per_mass_series`] to
/// 1e-13 relative.
pub fn liquid_pitch_inertia_per_mass(a: f64, h: f64) -> f64 {
    a * a * super::pitch_fast::inertia_per_mass_a2(h / a, None)
}

/// I₀ = I − Σ m_n l_n² − m₀ l₀² (I and the l about the liquid's centre of mass; I₀ is the fixed mass's own
/// inertia about its point l₀), kg m², for a model whose liquid has effective
/// pitch inertia `liquid_inertia_kg_m2` (l₀ the CG-preserving height; see the module docs).
pub fn fixed_inertia_about_cg(model: &MechanicalModel, liquid_inertia_kg_m2: f64) -> f64 {
    let cg = model.liquid_cg_from_surface_m;
    let slosh: f64 = model
        .modes
        .iter()
        .map(|mode| {
            let l = mode.height_from_surface_m - cg;
            mode.mass_kg * l * l
        })
        .sum();
    if model.fixed_mass_kg == 0.0 {
        return liquid_inertia_kg_m2 - slosh;
    }
    let l0 = model.fixed_height_cg_preserving_from_surface_m() - cg;
    liquid_inertia_kg_m2 - slosh - model.fixed_mass_kg * l0 * l0
}

#[cfg(test)]
mod cylinder_tests {
    use super::*;
    use crate::analytic::{CylinderModes, CylinderState};
    use crate::bessel::bessel_j_prime_zeros;

    fn state(h: f64) -> CylinderState {
        CylinderState {
            radius_m: 1.0,
            depth_m: h,
            accel_m_s2: 9.80665,
            density_kg_m3: 1000.0,
        }
    }

    fn solid_per_mass(h: f64) -> f64 {
        0.25 + h * h / 12.0
    }

    /// The second series of the module docs (Fourier in z, modified Bessel functions in r), summed with SciPy
    /// (`ive`, 200 000 terms) for a = 1: an independent evaluation of the same I/m.
    #[test]
    fn matches_the_fourier_bessel_i_series() {
        for (h, reference) in [
            (0.01, 0.249_975_105_208_011_42),
            (0.2, 0.240_866_425_317_546_35),
            (1.0, 0.116_515_106_850_917_6),
            (3.0, 0.356_130_910_024_189_5),
        ] {
            let ours = liquid_pitch_inertia_per_mass(1.0, h);
            assert!(
                (ours - reference).abs() <= 1e-12 * reference,
                "h={h}: {ours} vs {reference}"
            );
        }
    }

    #[test]
    fn scales_as_a_squared() {
        for h_over_a in [0.01, 0.7, 5.0] {
            let unit = liquid_pitch_inertia_per_mass(1.0, h_over_a);
            let scaled = liquid_pitch_inertia_per_mass(2.5, 2.5 * h_over_a);
            assert!((scaled - 6.25 * unit).abs() <= 1e-13 * scaled);
        }
    }

    /// Kelvin's minimum-energy theorem: the ideal liquid's kinetic energy is below the rigid body's.
    #[test]
    fn below_the_solid_and_positive() {
        for h in [1e-4, 0.05, 0.2, 0.5, 1.0, 2.0, 3.0, 10.0, 100.0] {
            let i = liquid_pitch_inertia_per_mass(1.0, h);
            assert!(i > 0.0 && i < solid_per_mass(h), "h={h}");
        }
    }

    /// Shallow: I/m = a²/4 − h²/4 + O(h³/a) (module docs): the thin layer moves vertically with lid and bottom.
    #[test]
    fn shallow_limit_is_the_vertical_motion_of_a_disc() {
        for h in [1e-6, 1e-4, 1e-3, 1e-2] {
            let i = liquid_pitch_inertia_per_mass(1.0, h);
            // O(h³) plus one ulp of 0.25 (the rounding of the result itself).
            assert!(
                (i - (0.25 - 0.25 * h * h)).abs() <= h * h * h + 5.6e-17,
                "h={h}: {i}"
            );
        }
    }

    /// Deep: once tanh(ξ_1 h/2a) = 1 the series is exactly h²/12 − 3a²/4 + (16a³/h) Σ 1/(ξ_n³(ξ_n² − 1)), and
    /// I/I_solid → 1.
    #[test]
    fn deep_limit_is_the_solid_less_three_quarters_a_squared() {
        let xi = bessel_j_prime_zeros(1, 400);
        let s3: f64 = xi
            .iter()
            .rev()
            .map(|x| 1.0 / (x * x * x * (x * x - 1.0)))
            .sum();
        for h in [50.0, 1000.0, 1e5] {
            let i = liquid_pitch_inertia_per_mass(1.0, h);
            let expected = h * h / 12.0 - 0.75 + 16.0 / h * s3;
            assert!((i - expected).abs() <= 1e-12 * expected, "h={h}");
        }
        let ratio = liquid_pitch_inertia_per_mass(1.0, 1e5) / solid_per_mass(1e5);
        // 1 − I/I_solid → (a²/4 + 3a²/4)/(h²/12) = 12 a²/h².
        assert!((1.0 - ratio - 12.0 / (1e5 * 1e5)).abs() < 1e-12, "{ratio}");
    }

    /// NASA SP-106 Table 6.1 (Abramson 1966), the cylinder's one-mode spring–mass model, as transcribed in the
    /// public repository file "Liquid fuel slosh modelling tools" (D. Gibbons 2021, citing SP-106 Table 6.1; the
    /// table itself was not available here): the liquid part of I₀ is
    /// I_rigid + m(h/2)² − (m d²/8)(1.995 − (d/h) 1.07 (cosh A − 1)/sinh A), A = 3.68 h/d, I_rigid = m(h²/12 + d²/16),
    /// about a point h/2 from the centre of mass. Moved to the centre of mass it is
    /// m[h²/12 − 0.7475 a² + 1.07 (a³/h) tanh(ξ₁h/2a)]: the first term of our series
    /// m[h²/12 − 3a²/4 + (16a³/h) Σ tanh(ξ_n h/2a)/(ξ_n³(ξ_n² − 1))] with 16/(ξ₁³(ξ₁² − 1)) = 1.0726 printed as 1.07
    /// and −3/4 as −1.995/2 + 1/4. Two derivations agree in form; the printed constants' rounding bounds the
    /// difference: |0.0025 a²| + 0.0026 a³/h. Against the full series the printed formula is within 1.1 % for
    /// h/d ≥ 1 and 5 % for h/d ≥ 0.1 (it drops the modes n ≥ 2, worth 8a² Σ_{n≥2} 1/(ξ_n²(ξ_n²−1)) = 0.0126 a²
    /// shallow). docs/published-values.md.
    #[test]
    fn sp106_table_6_1_is_the_first_term_of_the_series() {
        let xi1 = bessel_j_prime_zeros(1, 1)[0];
        let a: f64 = 1.0;
        for h_over_d in [0.1_f64, 0.25, 0.5, 1.0, 2.0, 3.0] {
            let (d, h) = (2.0 * a, 2.0 * a * h_over_d);
            let big_a = 3.68 * h / d;
            let rigid = h * h / 12.0 + d * d / 16.0;
            let printed = rigid + (h / 2.0).powi(2)
                - d * d / 8.0 * (1.995 - d / h * 1.07 * (big_a.cosh() - 1.0) / big_a.sinh())
                - (h / 2.0).powi(2);
            let first_term = h * h / 12.0 - 0.75 * a * a
                + 16.0 * a.powi(3) / h * (xi1 * h / (2.0 * a)).tanh()
                    / (xi1.powi(3) * (xi1 * xi1 - 1.0));
            let bound = 0.0025 * a * a + 0.0026 * a.powi(3) / h + 1e-12;
            assert!(
                (printed - first_term).abs() <= bound,
                "h/d={h_over_d}: {printed} vs {first_term}"
            );
            let full = liquid_pitch_inertia_per_mass(a, h);
            let tol = if h_over_d >= 1.0 { 0.011 } else { 0.05 };
            assert!(((printed - full) / full).abs() < tol, "h/d={h_over_d}");
        }
    }

    /// The producer's one-pass I₀ (m₀ l₀² as (Σ m_n l_n)²/m₀) equals the definition evaluated from the finished
    /// model with the CG-preserving height.
    #[test]
    fn producer_one_pass_equals_the_definition() {
        for n in [1, 3, 20] {
            let modes = CylinderModes::new(n).unwrap();
            for h in [1e-3, 0.05, 0.3, 1.0, 4.0, 30.0] {
                let model = modes.model(state(h)).unwrap();
                let i = model.liquid_mass_kg * liquid_pitch_inertia_per_mass(1.0, h);
                let definition = fixed_inertia_about_cg(&model, i);
                let ours = model.fixed_inertia_kg_m2;
                assert!(
                    (ours - definition).abs() <= 1e-11 * i,
                    "N={n} h={h}: {ours} vs {definition}"
                );
            }
        }
    }

    /// I₀ lies between 0 and I; it tends to the solid's inertia deep (the slosh masses vanish, ~a/h) and to the
    /// liquid's, m a²/4, shallow (the slosh masses sit within h of the centre of mass).
    #[test]
    fn fixed_inertia_limits() {
        for n in [1, 3, 100] {
            let modes = CylinderModes::new(n).unwrap();
            for h in [1e-3, 0.05, 0.2, 0.5, 1.0, 2.0, 3.0, 10.0, 100.0] {
                let model = modes.model(state(h)).unwrap();
                let i = model.liquid_mass_kg * liquid_pitch_inertia_per_mass(1.0, h);
                let i0 = model.fixed_inertia_kg_m2;
                assert!(i0 > 0.0 && i0 < i, "N={n} h={h}");
            }
            for h in [100.0, 1000.0] {
                let model = modes.model(state(h)).unwrap();
                let ratio = model.fixed_inertia_kg_m2 / (model.liquid_mass_kg * solid_per_mass(h));
                assert!(1.0 - ratio < 2.0 / h, "N={n} h={h}: {ratio}");
            }
            for (h, tol) in [(1e-3, 1e-3), (1e-6, 1e-6)] {
                let model = modes.model(state(h)).unwrap();
                let ratio = model.fixed_inertia_kg_m2 / (0.25 * model.liquid_mass_kg);
                assert!((1.0 - ratio).abs() < tol, "N={n} h={h}: {ratio}");
            }
        }
    }
}
