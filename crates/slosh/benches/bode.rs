//! Issue #4 performance goal: Bode data of the fluid series (to 1e-9 relative) and of the 3-mode model at 10,000
//! frequencies in at most 5 ms. The series is built (zeros, terms, suffix sums) inside the timed loop.
//! Run with `cargo bench -p slosh --bench bode`.

use std::hint::black_box;

use criterion::{Criterion, criterion_group, criterion_main};
use num_complex::Complex64;
use slosh::analytic::fluid_series::FluidSeries;
use slosh::analytic::{CylinderModes, CylinderState};
use slosh::transfer::{
    BodePoint, Excitation, ModalDamping, Reaction, log_frequencies, model_response,
};

fn bode(c: &mut Criterion) {
    // The memo's oxidizer tank at the end of the midcourse burn (README worked example).
    let state = CylinderState {
        radius_m: 0.6477,
        depth_m: 0.8443,
        accel_m_s2: 0.5374,
        density_kg_m3: 1449.35,
    };
    let model = CylinderModes::new(3).unwrap().model(state).unwrap();
    let damping = ModalDamping::none(3);
    let omegas = log_frequencies(
        0.05 * model.modes[0].omega_rad_s,
        5.0 * model.modes[2].omega_rad_s,
        10_000,
    );
    c.bench_function("bode_fluid_1e-9_and_3_mode_model_10000_freqs", |b| {
        b.iter(|| {
            let series = FluidSeries::new(state, 1e-9, omegas[omegas.len() - 1]).unwrap();
            let mut checksum = 0.0;
            for &omega in &omegas {
                let s = Complex64::new(0.0, omega);
                let (force, moment) = series.per_acceleration(s);
                let model_force = model_response(
                    &model,
                    &damping,
                    Reaction::Force,
                    Excitation::Acceleration,
                    s,
                );
                let model_moment = model_response(
                    &model,
                    &damping,
                    Reaction::Moment,
                    Excitation::Acceleration,
                    s,
                );
                checksum += BodePoint::new(omega, force).magnitude_db
                    + BodePoint::new(omega, moment).phase_deg
                    + BodePoint::new(omega, model_force).magnitude_db
                    + BodePoint::new(omega, model_moment).phase_deg;
            }
            black_box(checksum)
        })
    });
}

criterion_group!(benches, bode);
criterion_main!(benches);
