//! The 3-mode cylinder model with I₀ over a batch of 1e6 random (radius, depth, acceleration) states, by the
//! scalar path (`model_into`, one state at a time) and by the SIMD batch path (`model_batch`, slices in and out).
//! Its peer is NumPy with the same formulas, `benches/numpy_cylinder_batch.py`, on the same states; run both back
//! to back:
//!
//! ```sh
//! python3 -m venv /tmp/np && /tmp/np/bin/pip install numpy scipy
//! cargo bench -p slosh --bench cylinder_batch -- --warm-up-time 2 --measurement-time 5 \
//!   && /tmp/np/bin/python crates/slosh/benches/numpy_cylinder_batch.py --repeats 5
//! ```

use std::hint::black_box;

use criterion::{Criterion, Throughput, criterion_group, criterion_main};
use slosh::analytic::{CylinderBatch, CylinderBatchOut, CylinderModes, CylinderState};

const BATCH: usize = 1_000_000;
const MODES: usize = 3;

/// A fixed-seed xorshift generator: the batch is the same on every run without pulling in a RNG crate. The NumPy
/// script draws the same numbers.
fn states() -> Vec<CylinderState> {
    let mut seed: u64 = 0x9E37_79B9_7F4A_7C15;
    let mut uniform = move || {
        seed ^= seed << 13;
        seed ^= seed >> 7;
        seed ^= seed << 17;
        (seed >> 11) as f64 / (1u64 << 53) as f64
    };
    (0..BATCH)
        .map(|_| CylinderState {
            radius_m: 0.1 + 2.0 * uniform(),
            depth_m: 0.01 + 5.0 * uniform(),
            accel_m_s2: 1e-3 + 30.0 * uniform(),
            density_kg_m3: 1000.0,
        })
        .collect()
}

fn batch(c: &mut Criterion) {
    let modes = CylinderModes::new(MODES).unwrap();
    let states = states();
    let mut model = modes.model(states[0]).unwrap();
    let mut group = c.benchmark_group("cylinder_3_modes");
    group.throughput(Throughput::Elements(BATCH as u64));
    group.sample_size(20);
    group.bench_function("scalar_1e6_states", |b| {
        b.iter(|| {
            let mut checksum = 0.0;
            for state in &states {
                modes.model_into(*state, &mut model).unwrap();
                checksum += model.modes[0].omega_rad_s + model.fixed_height_memo_from_surface_m;
            }
            black_box(checksum)
        })
    });

    let column = |f: fn(&CylinderState) -> f64| states.iter().map(f).collect::<Vec<f64>>();
    let (radius, depth) = (column(|s| s.radius_m), column(|s| s.depth_m));
    let (accel, density) = (column(|s| s.accel_m_s2), column(|s| s.density_kg_m3));
    let mut per_mode = [(); 3].map(|_| vec![0.0; MODES * BATCH]);
    let mut fixed = [(); 3].map(|_| vec![0.0; BATCH]);
    group.bench_function("batch_1e6_states", |b| {
        b.iter(|| {
            let [omega, mass, height] = &mut per_mode;
            let [m0, d0, i0] = &mut fixed;
            modes
                .model_batch(
                    CylinderBatch {
                        radius_m: &radius,
                        depth_m: &depth,
                        accel_m_s2: &accel,
                        density_kg_m3: &density,
                    },
                    CylinderBatchOut {
                        omega_rad_s: omega,
                        mass_kg: mass,
                        height_from_surface_m: height,
                        fixed_mass_kg: m0,
                        fixed_height_memo_from_surface_m: d0,
                        fixed_inertia_kg_m2: i0,
                    },
                )
                .unwrap();
            black_box(omega[0] + d0[BATCH - 1])
        })
    });
    group.finish();
}

criterion_group!(benches, batch);
criterion_main!(benches);
