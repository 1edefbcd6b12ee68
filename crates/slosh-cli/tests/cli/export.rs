//! `slosh export basilisk` through the real binary: the file's contents against identities the parameters must
//! hold, located errors (exit 2, never 101), and Basilisk itself running the example script on the file
//! (issue #7 item 3).

use super::common::*;

use std::path::Path;
use std::process::Command;

use serde_json::Value;

const EXAMPLE_MISSION: &str = concat!(
    env!("CARGO_MANIFEST_DIR"),
    "/../../examples/basilisk/voyager-1973-geometry.toml"
);
const EXAMPLE_SCRIPT: &str = concat!(
    env!("CARGO_MANIFEST_DIR"),
    "/../../examples/basilisk/free_slosh.py"
);

fn export(dir: &Path, extra: &[&str]) -> Value {
    let out = dir.join("export.json");
    let mut args = vec![
        "export",
        "basilisk",
        EXAMPLE_MISSION,
        "--out",
        out.to_str().unwrap(),
    ];
    args.extend_from_slice(extra);
    let output = slosh(&args);
    assert_eq!(
        output.status.code(),
        Some(0),
        "{}",
        String::from_utf8_lossy(&output.stderr)
    );
    serde_json::from_str(&std::fs::read_to_string(out).unwrap()).unwrap()
}

fn f(v: &Value) -> f64 {
    v.as_f64().unwrap()
}

fn v3(v: &Value) -> [f64; 3] {
    let a = v.as_array().unwrap();
    [f(&a[0]), f(&a[1]), f(&a[2])]
}

fn close(a: f64, b: f64, tolerance: f64) -> bool {
    (a - b).abs() <= tolerance * b.abs().max(1.0)
}

/// The static identities every record must hold, none of them the formula that made the number: the planar model,
/// the lateral pair and the pendulums each carry the tank's whole liquid mass with its centre of mass (so Basilisk's
/// vehicle has the mission's mass properties at rest); a pendulum of length L under the settling acceleration a
/// swings at ω_n (ω_n² L = a, Dodge 2000 ch. 3) with its hinge L above the bob; the vehicle mass from the flyer equals
/// the sum of the exported parts. Relative tolerance 1e-12 (a few roundings).
#[test]
fn every_record_carries_the_liquid_mass_and_centre_of_mass() {
    let dir = scratch("identities");
    let file = export(&dir, &["--step", "30s", "--damping-ratio", "0.01"]);
    assert_eq!(file["format"], "slosh-basilisk");
    assert_eq!(file["format_version"], 1);
    let records = file["records"].as_array().unwrap();
    let mut pairs = 0;
    for record in records {
        let accel = f(&record["accel_m_s2"]);
        let mut vehicle = 0.0;
        for item in record["mass_items"].as_array().unwrap() {
            vehicle += f(&item["mass_kg"]);
        }
        for tank in record["tanks"].as_array().unwrap() {
            let liquid = f(&tank["liquid_mass_kg"]);
            vehicle += liquid;
            let cg = v3(&tank["liquid_cg_position_b_m"]);
            let bottom = v3(&tank["bottom_position_b_m"]);
            let fixed = (f(&tank["fixed_mass_kg"]), v3(&tank["fixed_position_b_m"]));
            let springs = tank["spring_mass_dampers"].as_array().unwrap();
            let mut parts = vec![fixed];
            for s in springs {
                let r = v3(&s["r_pb_b_m"]);
                assert_eq!([r[0], r[1]], [bottom[0], bottom[1]], "on the tank axis");
                assert_eq!(v3(&s["p_hat_b"]), [1.0, 0.0, 0.0]);
                let (m, w) = (f(&s["mass_init_kg"]), f(&s["omega_rad_s"]));
                assert!(close(f(&s["c_n_s_m"]) / (2.0 * m * w), 0.01, 1e-12));
                assert!(close(
                    f(&s["mass_to_total_tank_mass_ratio"]) * liquid,
                    m,
                    1e-12
                ));
                parts.push((m, r));
            }
            let balance = |parts: &[(f64, [f64; 3])]| {
                let mass: f64 = parts.iter().map(|p| p.0).sum();
                let z = parts.iter().map(|p| p.0 * p.1[2]).sum::<f64>() / mass;
                assert!(close(mass, liquid, 1e-12), "{mass} vs {liquid}");
                assert!(close(z, cg[2], 1e-12), "{z} vs {}", cg[2]);
            };
            if liquid > 0.0 {
                balance(&parts);
            }
            if let Some(pair) = tank["lateral_pair"].as_object() {
                pairs += 1;
                let mut parts = vec![(f(&pair["fixed_mass_kg"]), v3(&pair["fixed_position_b_m"]))];
                let particles = pair["spring_mass_dampers"].as_array().unwrap();
                assert_eq!(particles.len(), 2 * springs.len());
                for s in particles {
                    parts.push((f(&s["mass_init_kg"]), v3(&s["r_pb_b_m"])));
                }
                assert!(parts[0].0 > 0.0);
                balance(&parts);
            }
            let pendulums = tank["spherical_pendulums"].as_array().unwrap();
            assert_eq!(pendulums.len(), springs.len());
            for (p, s) in pendulums.iter().zip(springs) {
                let length = f(&p["pendulum_radius_m"]);
                let w = f(&p["omega_rad_s"]);
                assert!(close(w * w * length, accel, 1e-12));
                let (hinge, bob) = (v3(&p["d_b_m"]), v3(&p["bob_position_b_m"]));
                assert_eq!(bob, v3(&s["r_pb_b_m"]));
                assert!(close(hinge[2] - bob[2], length, 1e-12));
                assert_eq!(f(&p["damping_matrix_n_s_m"][1][1]), f(&s["c_n_s_m"]));
            }
        }
        assert!(close(vehicle, f(&record["vehicle_mass_kg"]), 1e-12));
    }
    assert!(
        pairs > 0 && pairs < records.len() * 4,
        "the pair exists at high fill and not at low fill ({pairs})"
    );
    let _ = std::fs::remove_dir_all(&dir);
}

/// Memo §II.F: ω₁ "about 1.22 rad/sec at the end of the midcourse maneuver" (the oxidizer tanks), read from the
/// export's LinearSpringMassDamper: k/m at the last midcourse record. Tolerance 0.01 rad/s (the memo's digits).
#[test]
fn the_memos_midcourse_frequency_is_in_the_spring() {
    let dir = scratch("memo");
    let file = export(&dir, &[]);
    let end = file["records"]
        .as_array()
        .unwrap()
        .iter()
        .rfind(|r| r["maneuver"] == "midcourse")
        .unwrap();
    let ox = end["tanks"]
        .as_array()
        .unwrap()
        .iter()
        .find(|t| t["tank"] == "oxidizer-1")
        .unwrap();
    let spring = &ox["spring_mass_dampers"][0];
    let omega = (f(&spring["k_n_m"]) / f(&spring["mass_init_kg"])).sqrt();
    assert!((omega - 1.22).abs() < 0.01, "{omega}");
    let _ = std::fs::remove_dir_all(&dir);
}

/// A mission without positions, or a bad option, is one line and exit 2 (never 101), and no file appears.
#[test]
fn missing_positions_and_bad_options_are_input_errors() {
    let dir = scratch("errors");
    let out = dir.join("export.json");
    let out = out.to_str().unwrap();
    // voyager-1973 carries assumed positions since issue #7's stability work; without its tanks' positions it fails.
    let text: String = slosh::mission::presets()[0]
        .toml
        .lines()
        .filter(|line| !(line.starts_with("position = { x = \"") && line.contains("z = \"30in\"")))
        .map(|line| format!("{line}\n"))
        .collect();
    let unplaced = dir.join("no-positions.toml");
    std::fs::write(&unplaced, text).unwrap();
    let unplaced = unplaced.to_str().unwrap();
    let cases: [&[&str]; 6] = [
        &[unplaced],
        &[EXAMPLE_MISSION, "--damping-ratio", "-0.1"],
        &[EXAMPLE_MISSION, "--damping-ratio", "1e308"],
        &[EXAMPLE_MISSION, "--damping-ratio", "0.1s"],
        &[EXAMPLE_MISSION, "--step", "10"],
        &[EXAMPLE_MISSION, "--modes", "0"],
    ];
    for case in cases {
        let mut args = vec!["export", "basilisk", "--out", out];
        args.extend_from_slice(case);
        let output = slosh(&args);
        let stderr = String::from_utf8_lossy(&output.stderr);
        assert_eq!(output.status.code(), Some(2), "{case:?}: {stderr}");
        assert_eq!(stderr.trim().lines().count(), 1, "{stderr}");
        assert!(!Path::new(out).exists(), "{case:?}");
    }
    let output = slosh(&["export", "basilisk", unplaced, "--out", out]);
    let stderr = String::from_utf8_lossy(&output.stderr);
    assert!(
        stderr.contains("no-positions.toml:") && stderr.contains("tank.position"),
        "{stderr}"
    );
    let _ = std::fs::remove_dir_all(&dir);
}

/// Basilisk 2.12.1 (`bsk`, installed by `.ci/run`; `SLOSH_BSK_PYTHON`) runs examples/basilisk/free_slosh.py on the
/// export and its free slosh agrees with our model: the frequency of the LinearSpringMassDamper with the hub held,
/// the slosh mass measured from the recoil of the free vehicle, the SphericalPendulum's frequency under the
/// settling acceleration, and the vehicle's mass and centre of mass as Basilisk sums them.
///
/// Tolerances, from the simulation's step h = T/200 (ωh = 2π/200): RK4's phase error gives a relative frequency
/// error (ωh)⁴/120 ≈ 1e-8; the linearly interpolated zero crossings err by at most (ωh)³/12 rad in phase each, over
/// 12π rad measured, ≈ 1e-7; the held hub (mass × 1e6) shifts ω by m/(2·1e6·M_dry) ≤ 1e-6; the pendulum's 1e-3 rad
/// amplitude by θ₀²/16 = 6e-8. The frequency tolerance is 1e-5, ten times the sum. The recoil mass
/// m = M (1 − ω²/ω_c²) amplifies the two frequency errors by 2M/m each: tolerance 4 (M/m) · 1e-5. Masses read back
/// and the centre of mass are sums: 1e-9 (relative; metres for positions).
#[test]
#[ignore = "external: needs Basilisk (bash .ci/run installs it)"]
fn basilisk_free_slosh_has_our_frequency_and_mass() {
    let python = python_with(
        "SLOSH_BSK_PYTHON",
        "Basilisk.simulation.linearSpringMassDamper",
        "python3 -m venv /tmp/slosh-ci-bsk-venv && /tmp/slosh-ci-bsk-venv/bin/pip install bsk==2.12.1",
    );
    let dir = scratch("bsk");
    export(&dir, &["--step", "60s"]);
    let result_path = dir.join("result.json");
    let run = Command::new(&python)
        .arg(EXAMPLE_SCRIPT)
        .arg(dir.join("export.json"))
        .args(["--record", "0", "--tank", "oxidizer-1", "--mode", "1"])
        .arg("--out")
        .arg(&result_path)
        .output()
        .unwrap();
    assert!(
        run.status.success(),
        "{}",
        String::from_utf8_lossy(&run.stderr)
    );
    let result: Value =
        serde_json::from_str(&std::fs::read_to_string(&result_path).unwrap()).unwrap();
    let model = &result["model"];
    let (omega, mass) = (f(&model["omega_rad_s"]), f(&model["mass_kg"]));
    let rel = |a: f64, b: f64| (a - b).abs() / b.abs();
    let held = &result["spring_held"];
    assert!(rel(f(&held["omega_rad_s"]), omega) < 1e-5, "{result}");
    assert!(rel(f(&held["mass_kg"]), mass) < 1e-9, "{result}");
    assert!(
        rel(
            f(&held["mass_to_total_tank_mass_ratio"]),
            f(&model["mass_to_total_tank_mass_ratio"])
        ) < 1e-9,
        "{result}"
    );
    let coupled = &result["spring_coupled"];
    let vehicle_kg = f(&coupled["vehicle_mass_kg"]);
    assert!(rel(vehicle_kg, f(&model["vehicle_mass_kg"])) < 1e-9);
    assert!(
        f(&coupled["omega_rad_s"]) > omega * (1.0 + 0.1 * mass / vehicle_kg),
        "the free vehicle's recoil raises the frequency: {result}"
    );
    let tolerance = 4.0 * vehicle_kg / mass * 1e-5;
    assert!(
        rel(f(&coupled["slosh_mass_from_recoil_kg"]), mass) < tolerance,
        "{result}"
    );
    let pendulum = &result["pendulum_thrust"];
    assert!(rel(f(&pendulum["omega_rad_s"]), omega) < 1e-5, "{result}");
    assert!(f(&pendulum["max_out_of_plane_rad"]) < 1e-9, "{result}");
    let vehicle = &result["vehicle"];
    assert!(rel(f(&vehicle["mass_kg"]), f(&model["vehicle_mass_kg"])) < 1e-9);
    let (ours, theirs) = (
        v3(&model["vehicle_cg_position_b_m"]),
        v3(&vehicle["cg_position_b_m"]),
    );
    for (a, b) in ours.iter().zip(theirs) {
        assert!((a - b).abs() < 1e-9, "{ours:?} vs {theirs:?}");
    }
    let _ = std::fs::remove_dir_all(&dir);
}

/// Without `--damping-ratio` each mode carries the model's own ζ_n: a tank given `damping = "smooth_wall"` exports
/// the Mikishev–Dorozhkin ζ₁ (> 0) with c₁ = 2ζ₁m₁ω₁ (1e-12), modes n ≥ 2 and the undamped tanks ζ = 0.
#[test]
fn the_models_damping_ratio_is_exported_unless_overridden() {
    let dir = scratch("model-zeta");
    let text = std::fs::read_to_string(EXAMPLE_MISSION).unwrap();
    let needle = "name = \"oxidizer-1\"\n";
    assert!(text.contains(needle));
    let damped = text.replacen(needle, &format!("{needle}damping = \"smooth_wall\"\n"), 1);
    let mission = dir.join("damped.toml");
    std::fs::write(&mission, damped).unwrap();
    let out = dir.join("export.json");
    let run = slosh(&[
        "export",
        "basilisk",
        mission.to_str().unwrap(),
        "--out",
        out.to_str().unwrap(),
        "--step",
        "100s",
    ]);
    assert_eq!(
        run.status.code(),
        Some(0),
        "{}",
        String::from_utf8_lossy(&run.stderr)
    );
    let file: Value = serde_json::from_str(&std::fs::read_to_string(out).unwrap()).unwrap();
    let mut damped_seen = 0;
    for record in file["records"].as_array().unwrap() {
        for tank in record["tanks"].as_array().unwrap() {
            for spring in tank["spring_mass_dampers"].as_array().unwrap() {
                let zeta = f(&spring["damping_ratio"]);
                if tank["tank"] == "oxidizer-1" && spring["mode"] == 1 {
                    assert!(zeta > 1e-5 && zeta < 1e-2, "{zeta}");
                    let c = 2.0 * zeta * f(&spring["mass_init_kg"]) * f(&spring["omega_rad_s"]);
                    assert!(close(f(&spring["c_n_s_m"]), c, 1e-12));
                    damped_seen += 1;
                } else {
                    assert_eq!(zeta, 0.0, "{}", tank["tank"]);
                }
            }
        }
    }
    assert!(damped_seen > 3, "{damped_seen}");
    let _ = std::fs::remove_dir_all(&dir);
}
