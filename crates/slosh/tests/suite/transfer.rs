//! Issue #4: the model's rational form, state space, zeros and gains against its partial fractions and against each
//! other; the converged fluid series against the truncated sum and its limits.

use num_complex::Complex64;
use slosh::analytic::fluid_series::FluidSeries;
use slosh::analytic::{CylinderModes, CylinderState};
use slosh::transfer::rational::RationalTf;
use slosh::transfer::state_space::StateSpace;
use slosh::transfer::{Excitation, ModalDamping, Reaction, model_response};

fn state(h_over_a: f64) -> CylinderState {
    CylinderState {
        radius_m: 0.6477,
        depth_m: 0.6477 * h_over_a,
        accel_m_s2: 0.537,
        density_kg_m3: 1449.35,
    }
}

fn c_rel(a: Complex64, b: Complex64) -> f64 {
    (a - b).norm() / b.norm()
}

fn probes(omega_1: f64) -> Vec<Complex64> {
    [
        (0.0, 0.13),
        (0.0, 0.77),
        (0.0, 1.6),
        (0.0, 4.1),
        (0.05, 1.0),
        (0.3, 2.2),
        (-0.1, 0.9),
        (1.0, 0.0),
    ]
    .iter()
    .map(|&(re, im)| Complex64::new(re, im) * omega_1)
    .collect()
}

#[test]
fn rational_form_state_space_and_partial_fractions_agree() {
    for n_modes in [1usize, 3, 6] {
        let model = CylinderModes::new(n_modes)
            .unwrap()
            .model(state(1.3))
            .unwrap();
        for zeta in [0.0, 0.02] {
            let damping = ModalDamping::uniform(n_modes, zeta).unwrap();
            let ss = StateSpace::new(&model, &damping);
            for reaction in [Reaction::Force, Reaction::Moment] {
                for excitation in [Excitation::Acceleration, Excitation::Displacement] {
                    let tf = RationalTf::new(&model, &damping, reaction, excitation);
                    for s in probes(model.modes[0].omega_rad_s) {
                        let reference = model_response(&model, &damping, reaction, excitation, s);
                        assert!(
                            c_rel(tf.eval(s), reference) < 1e-9,
                            "N={n_modes} zeta={zeta} {reaction:?} {excitation:?} s={s}"
                        );
                    }
                }
                for s in probes(model.modes[0].omega_rad_s) {
                    let reference =
                        model_response(&model, &damping, reaction, Excitation::Acceleration, s);
                    assert!(
                        c_rel(ss.frequency_response(reaction, s), reference) < 1e-11,
                        "state space {reaction:?}"
                    );
                }
            }
        }
    }
}

#[test]
fn zeros_are_zeros_and_interlace_the_poles() {
    let model = CylinderModes::new(4).unwrap().model(state(0.8)).unwrap();
    let damping = ModalDamping::none(4);
    for reaction in [Reaction::Force, Reaction::Moment] {
        let tf = RationalTf::new(&model, &damping, reaction, Excitation::Acceleration);
        assert_eq!(tf.zeros.len(), 8);
        for &(re, im) in &tf.zeros {
            let z = Complex64::new(re, im);
            let value = model_response(&model, &damping, reaction, Excitation::Acceleration, z);
            let nearby = model_response(
                &model,
                &damping,
                reaction,
                Excitation::Acceleration,
                z * 1.01,
            );
            assert!(
                value.norm() < 1e-7 * nearby.norm(),
                "{reaction:?} zero {z}: {value}"
            );
        }
    }
    // Force, undamped: F/a0 = −[m_0 + Σ m_n ω_n²/(s² + ω_n²)] is real on the jω axis and has one anti-resonance
    // between consecutive natural frequencies, and one above the last (the secular equation's roots).
    let tf = RationalTf::new(&model, &damping, Reaction::Force, Excitation::Acceleration);
    let mut anti: Vec<f64> = tf.zeros.iter().filter(|z| z.1 > 0.0).map(|z| z.1).collect();
    anti.sort_by(f64::total_cmp);
    for (n, z) in anti.iter().enumerate() {
        assert!(
            tf.zeros
                .iter()
                .all(|z| z.0.abs() < 1e-9 * z.1.abs().max(1.0))
        );
        assert!(*z > model.modes[n].omega_rad_s);
        if n + 1 < model.modes.len() {
            assert!(*z < model.modes[n + 1].omega_rad_s);
        }
    }
}

#[test]
fn gains_and_poles() {
    let model = CylinderModes::new(3).unwrap().model(state(1.0)).unwrap();
    let damping = ModalDamping::uniform(3, 0.01).unwrap();
    for reaction in [Reaction::Force, Reaction::Moment] {
        let tf = RationalTf::new(&model, &damping, reaction, Excitation::Acceleration);
        let low = model_response(
            &model,
            &damping,
            reaction,
            Excitation::Acceleration,
            Complex64::new(0.0, 1e-7),
        );
        let high = model_response(
            &model,
            &damping,
            reaction,
            Excitation::Acceleration,
            Complex64::new(0.0, 1e7),
        );
        assert!(
            (low.re - tf.low_frequency_gain_per_accel).abs()
                < 1e-9 * tf.low_frequency_gain_per_accel.abs()
        );
        assert!(
            (high.re - tf.high_frequency_gain_per_accel).abs()
                < 1e-9 * tf.high_frequency_gain_per_accel.abs()
        );
        let denominator = |s: Complex64| {
            tf.denominator_descending
                .iter()
                .fold(Complex64::new(0.0, 0.0), |acc, &c| acc * s + c)
        };
        for &(re, im) in &tf.poles {
            let p = Complex64::new(re, im);
            assert!(denominator(p).norm() < 1e-9 * denominator(p * 1.1).norm());
        }
    }
    // Force low-frequency gain is the whole liquid; high-frequency gain the fixed mass (issue #4 limits).
    let tf = RationalTf::new(&model, &damping, Reaction::Force, Excitation::Acceleration);
    assert_eq!(tf.low_frequency_gain_per_accel, -model.liquid_mass_kg);
    assert_eq!(tf.high_frequency_gain_per_accel, -model.fixed_mass_kg);
}

#[test]
fn fluid_series_converges_to_the_long_direct_sum() {
    for h_over_a in [0.05, 0.5, 1.3, 4.0] {
        let s0 = state(h_over_a);
        let m = s0.liquid_mass_kg();
        let omega_1 = (s0.accel_m_s2 * 1.8411837813406593 / s0.radius_m).sqrt();
        let series = FluidSeries::new(s0, 1e-10, 60.0 * omega_1).unwrap();
        let accuracy = series.accuracy(1e-10);
        assert!(accuracy.n_terms >= 1 && accuracy.estimated_relative_tail < 1e-10);
        let direct = CylinderModes::new(20_000).unwrap();
        for s in probes(omega_1)
            .into_iter()
            .chain([Complex64::new(0.0, 60.0 * omega_1)])
        {
            let (force, moment) = series.per_acceleration(s);
            let long_force = direct.fluid_force_per_displacement(s0, s) / (s * s);
            let long_moment = direct.fluid_moment_per_displacement(s0, s) / (s * s);
            // The 20,000-term sum has its own tail (terms ~ n⁻³): compare on the scales m and m a.
            assert!(
                (force - long_force).norm() < 1e-9 * m,
                "h/a={h_over_a} s={s}: {force} vs {long_force}"
            );
            assert!(
                (moment - long_moment).norm() < 1e-9 * m * s0.radius_m,
                "h/a={h_over_a} s={s}"
            );
        }
        // s → 0: the whole liquid moves rigidly, F/a0 = −m.
        let (f0, _) = series.per_acceleration(Complex64::new(0.0, 1e-9));
        assert!((f0.re + m).abs() < 1e-9 * m);
    }
}

#[test]
fn truncated_models_approach_the_fluid() {
    let s0 = state(0.9);
    let s = Complex64::new(0.0, 2.7);
    let series = FluidSeries::new(s0, 1e-11, s.norm()).unwrap();
    let (fluid, _) = series.per_acceleration(s);
    let mut previous = f64::INFINITY;
    for n_modes in [1usize, 2, 4, 8, 16] {
        let model = CylinderModes::new(n_modes).unwrap().model(s0).unwrap();
        let ours = model_response(
            &model,
            &ModalDamping::none(n_modes),
            Reaction::Force,
            Excitation::Acceleration,
            s,
        );
        let error = c_rel(ours, fluid);
        assert!(error < previous, "N={n_modes}: {error}");
        previous = error;
    }
    assert!(previous < 1e-4);
}

#[test]
fn regression_issue_4_zeros_terminate_for_undamped_retro_state() {
    // The voyager-1973 oxidizer tank 175 s into the retro: nalgebra's unbounded Schur iteration span forever on
    // A − B D⁻¹ C here. Zeros must come back (capped QR, else the Aberth fallback) and be zeros.
    let s0 = CylinderState {
        radius_m: 0.6477,
        depth_m: 0.40119358301146124,
        accel_m_s2: 7.874183263705472,
        density_kg_m3: 1449.35,
    };
    let model = CylinderModes::new(3).unwrap().model(s0).unwrap();
    let damping = ModalDamping::none(3);
    for reaction in [Reaction::Force, Reaction::Moment] {
        let tf = RationalTf::new(&model, &damping, reaction, Excitation::Acceleration);
        assert_eq!(tf.zeros.len(), 6, "{reaction:?}");
        for &(re, im) in &tf.zeros {
            let z = Complex64::new(re, im);
            let value = model_response(&model, &damping, reaction, Excitation::Acceleration, z);
            let nearby = model_response(
                &model,
                &damping,
                reaction,
                Excitation::Acceleration,
                z * 1.01,
            );
            assert!(value.norm() < 1e-7 * nearby.norm(), "{reaction:?} zero {z}");
        }
    }
}
