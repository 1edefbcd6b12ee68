//! The fluid series at the highest frequencies `slosh tf` accepts, against a long direct sum of memo Eqs.,
//! in their original form, F/a0 = −m [1 − s² Σ A_n/(s² + p_n²)], summed with compensated (Neumaier)
//! summation over 200,000 terms: an independent evaluation that shares only the Bessel zeros.

use num_complex::Complex64;
use slosh::analytic::CylinderState;
use slosh::analytic::fluid_series::FluidSeries;
use slosh::bessel::bessel_j_prime_zeros;

/// Neumaier's compensated sum of one real sequence.
#[derive(Default)]
struct Compensated {
    sum: f64,
    carry: f64,
}

impl Compensated {
    fn add(&mut self, x: f64) {
        let t = self.sum + x;
        if self.sum.abs() >= x.abs() {
            self.carry += (self.sum - t) + x;
        } else {
            self.carry += (x - t) + self.sum;
        }
        self.sum = t;
    }

    fn value(&self) -> f64 {
        self.sum + self.carry
    }
}

/// (A_n, B_n, p_n²) from the memo's definitions, Eqs. (23), (A-137), with plain `tanh` and `cosh`.
fn memo_terms(state: CylinderState, xi: &[f64]) -> Vec<(f64, f64, f64)> {
    let (a, h, g) = (state.radius_m, state.depth_m, state.accel_m_s2);
    xi.iter()
        .map(|&xi_n| {
            let lambda = xi_n / a;
            let x = lambda * h;
            let inv = 1.0 / (xi_n * xi_n - 1.0);
            let a_n = 2.0 * x.tanh() / x * inv;
            let b_n = 2.0 * (2.0 / x.cosh() - 1.0) * inv / (lambda * lambda * h);
            (a_n, b_n, g * lambda * x.tanh())
        })
        .collect()
}

/// (F/a0, M_0/a0) by the direct sum.
fn direct(state: CylinderState, terms: &[(f64, f64, f64)], s: Complex64) -> (Complex64, Complex64) {
    let s2 = s * s;
    let [mut f_re, mut f_im, mut m_re, mut m_im] = [(); 4].map(|()| Compensated::default());
    for &(a_n, b_n, p2) in terms {
        let ratio = s2 / (s2 + p2);
        f_re.add(a_n * ratio.re);
        f_im.add(a_n * ratio.im);
        m_re.add(b_n * ratio.re);
        m_im.add(b_n * ratio.im);
    }
    let (a, h) = (state.radius_m, state.depth_m);
    let m = state.liquid_mass_kg();
    let force = -m * (1.0 - Complex64::new(f_re.value(), f_im.value()));
    let moment = m * ((0.5 * h - a * a / (4.0 * h)) + Complex64::new(m_re.value(), m_im.value()));
    (force, moment)
}

#[test]
fn fluid_series_meets_its_tolerance_next_to_high_order_poles() {
    let xi = bessel_j_prime_zeros(1, 200_000);
    for h_over_a in [0.05, 1.0, 3.0] {
        let state = CylinderState {
            radius_m: 0.6477,
            depth_m: 0.6477 * h_over_a,
            accel_m_s2: 0.537,
            density_kg_m3: 1449.35,
        };
        let terms = memo_terms(state, &xi);
        let omega_1 = terms[0].2.sqrt();
        // The highest frequency `slosh tf` accepts.
        let omega_max = 100.0 * omega_1;
        let series = FluidSeries::new(state, 1e-9, omega_max).unwrap();
        let m = state.liquid_mass_kg();
        let (a, h) = (state.radius_m, state.depth_m);
        let moment_scale = m * ((a * a / (4.0 * h) - 0.5 * h).abs() + h);
        // Poles of high order below omega_max: where a term the old truncation left out resonated.
        let last = terms
            .iter()
            .rposition(|t| t.2 < omega_max * omega_max)
            .unwrap();
        for n in [last / 10, last / 2, last] {
            let p = terms[n].2.sqrt();
            for offset in [-1e-4, -1e-7, 1e-7, 1e-4] {
                let s = Complex64::new(0.0, p * (1.0 + offset));
                let (force, moment) = series.per_acceleration(s);
                let (force_ref, moment_ref) = direct(state, &terms, s);
                // Within a relative distance δ of a pole the value itself is ill-conditioned: rounding s² + p_n²
                // costs about ε/δ of it, in any double-precision evaluation. That is allowed on top of the
                // tolerance (an omitted resonant term, the failure this guards against, is far larger).
                let conditioning = 8.0 * f64::EPSILON / offset.abs();
                let allowed_f = 1e-9 * m + conditioning * force.norm().min(force_ref.norm());
                let allowed_m =
                    1e-9 * moment_scale + conditioning * moment.norm().min(moment_ref.norm());
                assert!(
                    (force - force_ref).norm() < allowed_f,
                    "h/a={h_over_a} pole {} offset {offset}: F {force} vs {force_ref}",
                    n + 1
                );
                assert!(
                    (moment - moment_ref).norm() < allowed_m,
                    "h/a={h_over_a} pole {} offset {offset}: M {moment} vs {moment_ref}",
                    n + 1
                );
            }
        }
        // And at the top of the band itself.
        let s = Complex64::new(0.0, omega_max);
        let ((force, _), (force_ref, _)) = (series.per_acceleration(s), direct(state, &terms, s));
        assert!(
            (force - force_ref).norm() < 1e-9 * m,
            "h/a={h_over_a} at omega_max"
        );
    }
}

#[test]
fn fluid_series_refuses_what_it_cannot_sum() {
    let state = CylinderState {
        radius_m: 0.6477,
        depth_m: 0.6477,
        accel_m_s2: 0.537,
        density_kg_m3: 1449.35,
    };
    let omega_1 = (0.537 * 1.8411837813406593 / 0.6477f64).sqrt();
    let error = FluidSeries::new(state, 1e-9, 1e4 * omega_1).unwrap_err();
    assert_eq!(error.field, "max_omega_rad_s");
    let shallow = CylinderState {
        depth_m: 0.6477e-6,
        ..state
    };
    let error = FluidSeries::new(shallow, 1e-12, omega_1).unwrap_err();
    assert_eq!(error.field, "tolerance");
}
