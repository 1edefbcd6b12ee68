//! The closed-loop stability sweep of `voyager-1973` at a 1-s step (787 output times) at 3 modes per tank, as
//! `slosh stability` and `slosh fly` run it: a 28-state loop (4 tanks x 3 modes x 2, rigid pitch and its integral,
//! actuator and rate filter), flight, eigenvalues, slosh damping and margins included; and one frozen-time point,
//! beside the same point at 1 mode per tank (12 states) as the peer for ratios. Goal: one point at 3 modes <= 50 µs.
//! Run with `cargo bench -p slosh --bench stability_sweep`.

use std::hint::black_box;

use criterion::{Criterion, criterion_group, criterion_main};
use slosh::control::{Autopilot, StabilityOptions, VehicleGeometry, analyse, sweep};
use slosh::mission::{preset, presets};

fn stability_sweep(c: &mut Criterion) {
    let mission = preset("voyager-1973").unwrap();
    let autopilot = Autopilot::from_toml_str(presets()[0].toml, "voyager-1973")
        .unwrap()
        .unwrap();
    let geometry = VehicleGeometry::from_mission(&mission).unwrap();
    let mut group = c.benchmark_group("stability_voyager_1973_step_1s");
    group.sample_size(10);
    for n_modes in [1, 3] {
        let mut options = StabilityOptions::default();
        options.fly.n_modes = n_modes;
        group.bench_function(format!("modes_{n_modes}/sweep"), |b| {
            b.iter(|| sweep(black_box(&mission), &geometry, &autopilot, &options).unwrap())
        });
        let result = sweep(&mission, &geometry, &autopilot, &options).unwrap();
        let plane = result.points[400].plane.clone();
        group.bench_function(format!("modes_{n_modes}/one_point"), |b| {
            b.iter(|| analyse(black_box(&plane), &autopilot, options.points_per_decade).unwrap())
        });
    }
    group.finish();
}

criterion_group!(benches, stability_sweep);
criterion_main!(benches);
