//! `slosh fly` of `voyager-1973` as a whole process with its default outputs (timeline.csv, timeline.json,
//! summary.json, report.html with its closed-loop section, the plots), at a 10 ms output step (goal <= 2 s on one
//! core) and, as the peer for ratios, at the default 1 s step. Output goes to a scratch directory under the system's
//! temporary directory. Run with `cargo bench -p slosh-cli --bench fly_process`.

use std::process::Command;

use criterion::{Criterion, criterion_group, criterion_main};

fn fly_process(c: &mut Criterion) {
    let scratch = tempfile::tempdir().unwrap();
    let mut group = c.benchmark_group("slosh_fly_voyager_1973_process");
    group.sample_size(10);
    for (name, step) in [("step_1s", "1s"), ("step_10ms", "10ms")] {
        let out = scratch.path().join(name);
        group.bench_function(name, |b| {
            b.iter(|| {
                let status = Command::new(env!("CARGO_BIN_EXE_slosh"))
                    .args(["fly", "--preset", "voyager-1973", "--step", step, "--out"])
                    .arg(&out)
                    .output()
                    .unwrap()
                    .status;
                assert!(status.success());
            })
        });
    }
    group.finish();
}

criterion_group!(benches, fly_process);
criterion_main!(benches);
