//! `slosh fly` of the `voyager-1973` preset as the command does it, in the library: the flight at a 10 ms output
//! step (about 78,000 output times x 4 tanks x 3 modes) with timeline.csv into memory, and its closed loop at the
//! command's default `--stability-step` of 1 s (every 100th output time and each burn's end, 28 states at 3 modes).
//! The peer timed in the same run is the same work at the default 1 s step; report ratios against it.
//! Run with `cargo bench -p slosh --bench fly_voyager`.

use std::hint::black_box;

use criterion::{Criterion, criterion_group, criterion_main};
use slosh::control::{Autopilot, Sampling, VehicleGeometry, sweep_flown_sampled};
use slosh::mission::output::write_timeline_csv;
use slosh::mission::{FlyOptions, fly, preset, presets};

fn fly_voyager(c: &mut Criterion) {
    let mission = preset("voyager-1973").unwrap();
    let autopilot = Autopilot::from_toml_str(presets()[0].toml, "voyager-1973")
        .unwrap()
        .unwrap();
    let geometry = VehicleGeometry::from_mission(&mission).unwrap();
    let mut group = c.benchmark_group("fly_voyager_1973");
    group.sample_size(10);
    let mut csv: Vec<u8> = Vec::new();
    for (name, step_s, stride) in [("step_1s", 1.0, 1), ("step_10ms", 0.01, 100)] {
        let options = FlyOptions { n_modes: 3, step_s };
        group.bench_function(format!("{name}/fly_and_csv"), |b| {
            b.iter(|| {
                csv.clear();
                let timeline = fly(black_box(&mission), &options).unwrap();
                write_timeline_csv(&mission, &timeline, &mut csv).unwrap();
                black_box(csv.len())
            })
        });
        group.bench_function(format!("{name}/fly_csv_and_closed_loop"), |b| {
            b.iter(|| {
                csv.clear();
                let timeline = fly(black_box(&mission), &options).unwrap();
                write_timeline_csv(&mission, &timeline, &mut csv).unwrap();
                let sampling = Sampling {
                    stride,
                    progress: None,
                };
                let sweep =
                    sweep_flown_sampled(&mission, &geometry, &autopilot, timeline, 20, &sampling)
                        .unwrap();
                black_box(sweep.points.len())
            })
        });
    }
    group.finish();
}

criterion_group!(benches, fly_voyager);
criterion_main!(benches);
