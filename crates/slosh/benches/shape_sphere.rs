//! Issue #5 performance goals for the numerical producer. Run with `cargo bench -p slosh --bench shape_sphere`.
//!
//! - Half-full sphere, first 3 lateral modes, ω₁ within 1e-6 relative: at most 10 ms on one core.
//! - A 100-fill table of a capsule tank: at most 0.5 s on two cores (rayon, two threads).
//!
//! Both use [`Resolution::fast`] (degree 6 with the degree-8 error estimate, one element per free-surface radius);
//! the setup checks that ω₁ is within 1e-6 of the converged value and that the error estimate says so too.

use std::hint::black_box;

use criterion::{Criterion, criterion_group, criterion_main};
use rayon::prelude::*;
use slosh::geometry::Fill;
use slosh::numeric::{AxisymmetricSolver, AxisymmetricTank, Resolution, TankState};

/// ω₁²R/g of the half-full sphere, converged (tests/suite/numeric.rs).
const HALF_FULL_LAMBDA_1: f64 = 1.5601571738;

fn state(h: f64) -> TankState {
    TankState {
        fill: Fill::DepthM(h),
        accel_m_s2: 1.0,
        density_kg_m3: 1000.0,
    }
}

fn benches(c: &mut Criterion) {
    let solver = AxisymmetricSolver::new(3)
        .and_then(|s| s.with_resolution(Resolution::fast(3)))
        .expect("valid solver");
    let sphere = AxisymmetricTank::sphere(1.0).expect("valid sphere");
    let check = solver.model(&sphere, state(1.0)).expect("half-full sphere");
    let omega = check.model.modes[0].omega_rad_s;
    let exact = HALF_FULL_LAMBDA_1.sqrt();
    assert!(
        (omega - exact).abs() < 1e-6 * exact,
        "ω₁ {omega} vs {exact}"
    );
    assert!(check.error.modes[0].omega_rad_s < 1e-6 * exact);
    c.bench_function("half_full_sphere_3_modes", |b| {
        b.iter(|| {
            black_box(
                solver
                    .model(&sphere, black_box(state(1.0)))
                    .map(|m| m.model),
            )
        })
    });

    // The memo's 51-in tank as a capsule (hemispherical ends), 1 m of straight wall.
    let capsule = AxisymmetricTank::capsule(0.6477, 1.0).expect("valid capsule");
    let height = capsule.height_m();
    let fills: Vec<f64> = (0..100)
        .map(|k| height * (0.01 + 0.98 * k as f64 / 99.0))
        .collect();
    let pool = rayon::ThreadPoolBuilder::new()
        .num_threads(2)
        .build()
        .expect("thread pool");
    let mut group = c.benchmark_group("capsule_table");
    group.sample_size(10);
    group.bench_function("100_fills_2_threads", |b| {
        b.iter(|| {
            pool.install(|| {
                let table: Vec<_> = fills
                    .par_iter()
                    .map(|&h| {
                        solver
                            .model(&capsule, state(h))
                            .map(|m| m.model.modes[0].omega_rad_s)
                    })
                    .collect();
                black_box(table)
            })
        })
    });
    group.finish();
}

criterion_group!(shape, benches);
criterion_main!(shape);
