//! Limits and degenerate ranges of the cylinder model, against independent closed forms of the limit.

use slosh::analytic::{CylinderModes, CylinderState};
use slosh::export::ModelRecord;

use super::common::rel;

fn state(h_over_a: f64, accel_m_s2: f64) -> CylinderState {
    CylinderState {
        radius_m: 0.6477,
        depth_m: 0.6477 * h_over_a,
        accel_m_s2,
        density_kg_m3: 1000.0,
    }
}

#[test]
fn deep_tank_limit() {
    // For h/a → ∞: tanh → 1, so ω_n² → g ξ_n / a, m_n/m → 2a/(ξ_n h (ξ_n² − 1)), d_n → −2a/ξ_n, m_0 → m
    // (Dodge 2000 ch. 3, deep-liquid asymptotes; memo Eqs. 11, 23, 25 with tanh x = 1).
    let modes = CylinderModes::new(5).unwrap();
    let s = state(30.0, 9.80665);
    let model = modes.model(s).unwrap();
    for (mode, xi) in model.modes.iter().zip(modes.xi()) {
        let a = s.radius_m;
        assert!(rel(mode.omega_rad_s.powi(2), s.accel_m_s2 * xi / a, 0.0) < 1e-15);
        let fraction = mode.mass_kg / model.liquid_mass_kg;
        assert!(rel(fraction, 2.0 * a / (xi * s.depth_m * (xi * xi - 1.0)), 0.0) < 1e-13);
        assert!(rel(mode.height_from_surface_m, -2.0 * a / xi, 0.0) < 1e-15);
    }
    assert!(model.fixed_mass_kg / model.liquid_mass_kg > 0.98);
    // The fixed mass of a deep tank sits at the liquid's centre of mass, half-way down, as h → ∞.
    let deeper = modes.model(state(1000.0, 9.80665)).unwrap();
    assert!(
        rel(
            deeper.fixed_height_memo_from_surface_m,
            -0.5 * deeper.fill_height_m,
            0.0
        ) < 1e-3
    );
}

#[test]
fn shallow_tank_limit() {
    // For h/a → 0: tanh x / x → 1, so m_n/m → 2/(ξ_n² − 1) and Σ over all n → 1: the fixed mass vanishes
    // (NOTES.md identity). With N modes m_0/m → 1 − Σ_{n≤N} 2/(ξ_n² − 1) ≈ 2/(π²(N + 3/4)). d_n → −h (the slosh
    // masses sit on the bottom) and ω_n² → g λ_n² h (shallow-water waves, speed √(g h)).
    for n_modes in [3usize, 30, 300] {
        let modes = CylinderModes::new(n_modes).unwrap();
        let s = state(1e-6, 9.80665);
        let model = modes.model(s).unwrap();
        let residual: f64 = 1.0 - modes.xi().iter().map(|x| 2.0 / (x * x - 1.0)).sum::<f64>();
        assert!(rel(model.fixed_mass_kg / model.liquid_mass_kg, residual, 0.0) < 1e-6);
        for (mode, xi) in model.modes.iter().zip(modes.xi()) {
            // The next terms are −x²/12 and −x²/3 relative, x = λ_n h: bound the difference by x².
            let lambda = xi / s.radius_m;
            let x2 = (lambda * s.depth_m).powi(2) + 1e-13;
            assert!(rel(mode.height_from_surface_m, -s.depth_m, 0.0) < x2);
            assert!(
                rel(
                    mode.omega_rad_s.powi(2),
                    s.accel_m_s2 * lambda * lambda * s.depth_m,
                    0.0
                ) < x2
            );
        }
        // Both fixed-mass heights are far outside the liquid here, but finite, and m_0 d_0 stays bounded.
        let record = ModelRecord::new(&model);
        assert!(
            record.fixed_height_memo_from_surface_m.is_finite()
                && record.fixed_height_cg_preserving_from_surface_m.is_finite()
        );
    }
    let m0_3 = CylinderModes::new(3)
        .unwrap()
        .model(state(1e-6, 1.0))
        .unwrap();
    let m0_300 = CylinderModes::new(300)
        .unwrap()
        .model(state(1e-6, 1.0))
        .unwrap();
    assert!(
        m0_300.fixed_mass_kg < 0.05 * m0_3.fixed_mass_kg,
        "fixed mass -> 0 as N grows"
    );
}

#[test]
fn nothing_is_nan_or_infinite_over_the_whole_range() {
    // h/a from 1e-6 to 1e3, accelerations from 1e-7 g to 100 g, N up to 200 (issue #2).
    for n_modes in [1usize, 3, 200] {
        let modes = CylinderModes::new(n_modes).unwrap();
        for k in 0..=36 {
            let h_over_a = 10f64.powf(-6.0 + 9.0 * f64::from(k) / 36.0);
            for g in [1e-7, 1e-4, 1e-2, 1.0, 100.0] {
                let model = modes.model(state(h_over_a, g * 9.80665)).unwrap();
                let record = ModelRecord::new(&model);
                let json_like = format!("{record:?}");
                assert!(
                    !json_like.contains("NaN") && !json_like.contains("inf"),
                    "h/a={h_over_a} g={g}: {json_like}"
                );
                assert!(model.fixed_mass_kg > 0.0);
                assert!(
                    model
                        .modes
                        .iter()
                        .all(|m| m.omega_rad_s > 0.0 && m.mass_kg > 0.0)
                );
            }
        }
    }
}

#[test]
fn memo_and_cg_preserving_fixed_heights_converge() {
    // NOTES.md: the memo's d_0 (Eq. 26) and the centre-of-mass-preserving l_0 (SP-106 / Dodge) differ for finite N
    // and agree as N → ∞. Their difference shrinks like the tail of Σ 2/(ξ_n²(ξ_n² − 1)), i.e. like N⁻³ for h/a ≥ 1
    // where the deep-liquid terms dominate.
    for h_over_a in [0.3, 1.0, 3.0] {
        let mut previous = f64::INFINITY;
        for n_modes in [1usize, 3, 10, 30, 100] {
            let model = CylinderModes::new(n_modes)
                .unwrap()
                .model(state(h_over_a, 1.0))
                .unwrap();
            let gap = (model.fixed_height_memo_from_surface_m
                - model.fixed_height_cg_preserving_from_surface_m())
            .abs();
            assert!(
                gap < previous,
                "h/a={h_over_a} N={n_modes}: gap {gap} did not shrink"
            );
            previous = gap;
        }
        assert!(
            previous < 1e-6 * 0.6477,
            "h/a={h_over_a}: gap at N=100 is {previous}"
        );
        // Exactly: (d_0,memo − d_0,cg) m_0/m = (a²/h) [1/4 − Σ 2/(ξ_n²(ξ_n² − 1))], from Eqs. (25), (26), (A-137),
        // and g/p_n² = 1/(λ_n tanh λ_n h); the tanh terms cancel, so the gap is the tail of the 1/4 series.
        let modes = CylinderModes::new(10).unwrap();
        let s = state(h_over_a, 1.0);
        let model = modes.model(s).unwrap();
        let tail: f64 = 0.25
            - modes
                .xi()
                .iter()
                .map(|x| 2.0 / (x * x * (x * x - 1.0)))
                .sum::<f64>();
        let gap = (model.fixed_height_memo_from_surface_m
            - model.fixed_height_cg_preserving_from_surface_m())
            * model.fixed_mass_kg
            / model.liquid_mass_kg;
        assert!(
            rel(gap, s.radius_m * s.radius_m / s.depth_m * tail, 0.0) < 1e-7,
            "{gap}"
        );
    }
}

#[test]
fn mass_is_conserved() {
    // m_0 + Σ m_n = m (memo Eq. A-131), whatever N.
    for n_modes in [1usize, 3, 50] {
        let model = CylinderModes::new(n_modes)
            .unwrap()
            .model(state(0.7, 3.0))
            .unwrap();
        let total = model.fixed_mass_kg + model.slosh_mass_kg();
        assert!(rel(total, model.liquid_mass_kg, 0.0) < 1e-14);
    }
}
