//! The named vehicle plant (`slosh plant`): its transfer functions against the rigid vehicle's written out by hand,
//! its closed-loop steady state against the trim the physics requires, and its names and shapes. Its poles against
//! `slosh stability`'s, through python-control, are in the CLI tests (crates/slosh-cli/tests/cli/plant.rs).

use nalgebra::{DMatrix, DVector};
use num_complex::Complex64;
use slosh::control::*;
use slosh::mission::preset;

fn voyager_plane(maneuver: usize, t_s: f64) -> (PitchPlane, Autopilot, Vec<String>) {
    let mission = preset("voyager-1973").unwrap();
    let autopilot = Autopilot::from_toml_str(slosh::mission::presets()[0].toml, "voyager")
        .unwrap()
        .unwrap();
    let geometry = VehicleGeometry::from_mission(&mission).unwrap();
    let options = slosh::mission::FlyOptions {
        n_modes: 2,
        step_s: t_s.max(1.0),
    };
    let timeline = slosh::mission::fly(&mission, &options).unwrap();
    let rows = timeline
        .rows
        .chunks(mission.tanks.len())
        .find(|rows| rows[0].maneuver == maneuver && rows[0].t_s == t_s)
        .unwrap();
    let point = plant_at(&mission, &geometry, &autopilot, rows).unwrap();
    let tanks = mission.tanks.iter().map(|t| t.name.clone()).collect();
    (point.plane, autopilot, tanks)
}

fn matrix(rows: &[Vec<f64>]) -> DMatrix<f64> {
    DMatrix::from_fn(rows.len(), rows[0].len(), |i, j| rows[i][j])
}

/// y(s)/u(s) = C (sI − A)⁻¹ B + D for one input and one output, by a complex LU solve.
fn response(sys: &NamedStateSpace, input: &str, output: &str, s: Complex64) -> Complex64 {
    let n = sys.states.len();
    let i = sys.inputs.iter().position(|x| x == input).unwrap();
    let o = sys.outputs.iter().position(|x| x == output).unwrap();
    let m = DMatrix::from_fn(n, n, |r, c| {
        let diagonal = if r == c { s } else { Complex64::new(0.0, 0.0) };
        diagonal - sys.a[r][c]
    });
    let b = DVector::from_fn(n, |r, _| Complex64::new(sys.b[r][i], 0.0));
    let x = m.lu().solve(&b).unwrap();
    (0..n).map(|k| x[k] * sys.c[o][k]).sum::<Complex64>() + sys.d[o][i]
}

/// The rigid vehicle (no slosh) with the PD autopilot and filtered rate: with μ = T l_g / I,
/// open loop θ/δ_c = −μ/(s²(τ_a s + 1)); closed loop, with Δ = s²(τ_a s+1)(τ_f s+1) + μ(k_p(τ_f s+1) + k_d s),
/// θ/θ_c = μ k_p (τ_f s+1)/Δ and θ/v = −μ (τ_f s+1)/Δ; the lateral acceleration is a(θ + δ), δ = δ_c/(τ_a s+1).
#[test]
fn rigid_vehicle_transfer_functions_equal_the_hand_derived_ones() {
    let (plane, ap, tanks) = voyager_plane(1, 100.0);
    let rigid = plane.without_slosh();
    let plant = VehiclePlant::new(&rigid, &ap, &tanks).unwrap();
    let mu = rigid.control_effectiveness_1_s2();
    let a = rigid.accel_m_s2();
    for omega in [0.05, 0.7, 3.0, 40.0] {
        let s = Complex64::new(0.0, omega);
        let lag = ap.actuator_lag_s * s + 1.0;
        let filter = ap.rate_filter_s * s + 1.0;
        let open = response(&plant.open_loop, "gimbal_command_rad", "pitch_rad", s);
        let expected = -mu / (s * s * lag);
        assert!(
            (open - expected).norm() < 1e-12 * expected.norm(),
            "{omega}"
        );
        let accel = response(
            &plant.open_loop,
            "gimbal_command_rad",
            "lateral_accel_m_s2",
            s,
        );
        let expected = a * (expected + 1.0 / lag);
        assert!(
            (accel - expected).norm() < 1e-12 * expected.norm(),
            "{omega}"
        );

        let delta = s * s * lag * filter + mu * (ap.kp * filter + ap.kd_s * s);
        let command = response(&plant.closed_loop, "pitch_command_rad", "pitch_rad", s);
        let expected = mu * ap.kp * filter / delta;
        assert!(
            (command - expected).norm() < 1e-12 * expected.norm(),
            "{omega}"
        );
        let disturbance = response(&plant.closed_loop, "gimbal_disturbance_rad", "pitch_rad", s);
        let expected = -mu * filter / delta;
        assert!(
            (disturbance - expected).norm() < 1e-12 * expected.norm(),
            "{omega}"
        );
    }
}

/// A held attitude command with every tank's modes: the vehicle settles turned by θ_c with the gimbal back at 0 and
/// every slosh mass at rest in its tank (the thrust turns with the vehicle, so nothing pushes the liquid sideways),
/// and O accelerates sideways at a θ_c (the thrust's lateral component). With an integral term too.
#[test]
fn closed_loop_steady_state_is_the_turned_vehicle() {
    let (plane, ap, tanks) = voyager_plane(1, 100.0);
    assert_eq!(plane.slosh.len(), 8);
    for autopilot in [
        ap,
        Autopilot {
            ki_per_s: 0.05,
            ..ap
        },
    ] {
        let plant = VehiclePlant::new(&plane, &autopilot, &tanks).unwrap();
        let sys = &plant.closed_loop;
        let a = matrix(&sys.a);
        let b = matrix(&sys.b);
        let x = a.lu().solve(&(-b.column(0))).unwrap();
        let y = matrix(&sys.c) * x;
        for (name, value) in sys.outputs.iter().zip(y.iter()) {
            let expected = match name.as_str() {
                "pitch_rad" => 1.0,
                "lateral_accel_m_s2" => plane.accel_m_s2(),
                _ => 0.0,
            };
            assert!(
                (value - expected).abs() < 1e-9 * (1.0 + expected.abs()),
                "{name}: {value} vs {expected}"
            );
        }
    }
}

#[test]
fn names_and_shapes_agree() {
    let (plane, ap, tanks) = voyager_plane(0, 0.0);
    let plant = VehiclePlant::new(&plane, &ap, &tanks).unwrap();
    for sys in [&plant.open_loop, &plant.closed_loop] {
        let (n, m, p) = (sys.states.len(), sys.inputs.len(), sys.outputs.len());
        assert!(sys.a.len() == n && sys.a.iter().all(|r| r.len() == n));
        assert!(sys.b.len() == n && sys.b.iter().all(|r| r.len() == m));
        assert!(sys.c.len() == p && sys.c.iter().all(|r| r.len() == n));
        assert!(sys.d.len() == p && sys.d.iter().all(|r| r.len() == m));
        let mut unique = sys.states.clone();
        unique.sort();
        unique.dedup();
        assert_eq!(unique.len(), n, "{:?}", sys.states);
        assert!(sys.states.contains(&"slosh_fuel-1_2_rate_m_s".to_string()));
        assert!(sys.outputs.contains(&"slosh_oxidizer-2_1_m".to_string()));
        for row in sys.a.iter().chain(&sys.b).chain(&sys.c) {
            assert!(
                row.iter()
                    .all(|v| v.is_finite() && !(*v == 0.0 && v.is_sign_negative()))
            );
        }
    }
    // 1 + 2 × 8 slosh + gimbal + pitch open loop; the rate filter added closed.
    assert_eq!(plant.open_loop.states.len(), 19);
    assert_eq!(plant.closed_loop.states.len(), 20);
    assert_eq!(plant.open_loop.inputs, ["gimbal_command_rad"]);
    assert_eq!(
        plant.closed_loop.inputs,
        ["pitch_command_rad", "gimbal_disturbance_rad"]
    );
    let script = python_script("test", &[]);
    assert!(script.contains("import control"));
}
