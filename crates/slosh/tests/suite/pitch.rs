//! The fixed-mass pitch inertia I₀: the closed-form cylinder series (analytic/pitch.rs) against the numerical
//! solver's Stokes–Zhukovsky potential (numeric/solver.rs), and the sphere's exact zero.

use slosh::analytic::pitch::liquid_pitch_inertia_per_mass;
use slosh::analytic::{CylinderModes, CylinderState};
use slosh::geometry::Fill;
use slosh::numeric::{AxisymmetricSolver, AxisymmetricTank, End, TankState};

const G: f64 = 9.80665;
const RHO: f64 = 1000.0;

#[test]
fn cylinder_closed_form_equals_the_solver_over_fills() {
    let a = 1.0;
    let tank = AxisymmetricTank::cylinder(a, 4.0, End::Flat, End::Flat).unwrap();
    let n = 3;
    let solver = AxisymmetricSolver::new(n).unwrap();
    let modes = CylinderModes::new(n).unwrap();
    let mut worst: (f64, f64) = (0.0, 0.0);
    for h in [0.2, 0.5, 1.0, 2.0, 3.0] {
        let state = TankState {
            fill: Fill::DepthM(h),
            accel_m_s2: G,
            density_kg_m3: RHO,
        };
        let numeric_liquid = solver
            .liquid_pitch_inertia_about_cg_kg_m2(&tank, state)
            .unwrap();
        let m = RHO * std::f64::consts::PI * a * a * h;
        let analytic_liquid = m * liquid_pitch_inertia_per_mass(a, h);
        let rel = (numeric_liquid - analytic_liquid).abs() / analytic_liquid;
        assert!(
            rel < 1e-5,
            "h={h}: I {numeric_liquid} vs {analytic_liquid} ({rel:e})"
        );

        let numeric = solver.model(&tank, state).unwrap().model;
        let analytic = modes
            .model(CylinderState {
                radius_m: a,
                depth_m: h,
                accel_m_s2: G,
                density_kg_m3: RHO,
            })
            .unwrap();
        let (i0n, i0a) = (numeric.fixed_inertia_kg_m2, analytic.fixed_inertia_kg_m2);
        let rel0 = (i0n - i0a).abs() / i0a;
        assert!(rel0 < 1e-5, "h={h}: I0 {i0n} vs {i0a} ({rel0:e})");
        worst = (worst.0.max(rel), worst.1.max(rel0));
    }
    println!(
        "worst relative difference: I {:e}, I0 {:e}",
        worst.0, worst.1
    );
}

/// An ideal liquid in a sphere pitched about its centre stays at rest: the wall's normal velocity is zero and every
/// wall pressure passes through the centre, so Φ = 0 and the liquid exerts no moment. In the modal split
/// Φ = Ω Ψ + Σ (slosh modes), the frozen-lid Ψ ≠ 0 is cancelled by the full modal series, so the model's
/// I_liquid = I₀ + Σ m_n l_n² + m₀ l₀² holds with I₀ = 0 as N → ∞ (about any point, the model's centre of mass
/// being the liquid's). The solver must show I₀/I → 0 with N, at every fill.
#[test]
fn sphere_fixed_inertia_vanishes_as_modes_are_added() {
    let tank = AxisymmetricTank::sphere(1.0).unwrap();
    for h in [0.3, 1.0, 1.6] {
        let state = TankState {
            fill: Fill::DepthM(h),
            accel_m_s2: G,
            density_kg_m3: RHO,
        };
        let mut previous = f64::INFINITY;
        for n in [1, 3, 10, 20] {
            let solver = AxisymmetricSolver::new(n).unwrap();
            let model = solver.model(&tank, state).unwrap().model;
            let liquid = solver
                .liquid_pitch_inertia_about_cg_kg_m2(&tank, state)
                .unwrap();
            let ratio = model.fixed_inertia_kg_m2 / liquid;
            assert!(liquid > 0.0);
            if n < 20 {
                assert!(ratio > 0.0 && ratio < previous, "h={h} N={n}: {ratio:e}");
            } else {
                // The modes beyond the 20th: 1.5e-6 of I at h = 1.6, where the wall meets the surface at an angle
                // other than 90° and the tail falls off slowly (a mesh too coarse for 20 modes hid it).
                assert!(ratio.abs() < 3e-6, "h={h} N={n}: {ratio:e}");
            }
            previous = ratio;
        }
    }
}

/// The fill table interpolates I₀ like the other outputs: at fills between its nodes it matches a direct solve
/// (relative to the liquid's inertia I).
#[test]
fn fill_table_interpolates_the_fixed_inertia() {
    use slosh::numeric::FillTable;
    let tank = AxisymmetricTank::capsule(1.0, 1.0).unwrap();
    let solver = AxisymmetricSolver::new(2).unwrap();
    let table = FillTable::build(&solver, &tank, 0.3, 2.7, 41).unwrap();
    let mut worst: f64 = 0.0;
    for h in [0.52, 1.13, 1.87, 2.41] {
        let state = TankState {
            fill: Fill::DepthM(h),
            accel_m_s2: G,
            density_kg_m3: RHO,
        };
        let direct = solver.model(&tank, state).unwrap().model;
        // I₀ is nearly zero in the hemispherical bottom (the sphere's I₀ vanishes), so the scale is the liquid's I.
        let scale = solver
            .liquid_pitch_inertia_about_cg_kg_m2(&tank, state)
            .unwrap();
        let interpolated = table.model_at(h, G, RHO).unwrap();
        let difference = interpolated.fixed_inertia_kg_m2 - direct.fixed_inertia_kg_m2;
        println!("h={h}: {:e}", difference.abs() / scale);
        worst = worst.max(difference.abs() / scale);
    }
    println!("fill table I0: worst relative {worst:e}");
    assert!(worst < 1e-5, "{worst:e}");
}
