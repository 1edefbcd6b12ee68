//! `slosh pitch`: the real binary's JSON against the static-tilt hydrostatics, and bad input (exit 2, never 101).

use super::common::*;

use std::process::Output;

use serde_json::Value;

const TANK: &[&str] = &[
    "pitch",
    "--diameter",
    "2m",
    "--depth",
    "1m",
    "--accel",
    "9.80665m/s2",
    "--fluid",
    "water",
    "--modes",
    "3",
];

fn with(extra: &[&str]) -> Vec<String> {
    TANK.iter().chain(extra).map(|s| s.to_string()).collect()
}

fn run(args: &[String]) -> Output {
    slosh(&args.iter().map(String::as_str).collect::<Vec<_>>())
}

/// The static tilt moment is the weight of the level liquid: m g (a²/(4h) + d_cg − z_p) per radian.
#[test]
fn json_reports_inertia_and_the_hydrostatic_tilt_moment() {
    let out = run(&with(&[
        "--pivot-above-bottom",
        "-2m",
        "--field",
        "space",
        "--json",
        "--points",
        "5",
    ]));
    assert_eq!(
        out.status.code(),
        Some(0),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let json: Value = serde_json::from_slice(&out.stdout).unwrap();
    let m = json["model"]["liquid_mass_kg"].as_f64().unwrap();
    let g = 9.80665;
    assert_eq!(json["pivot_from_surface_m"].as_f64(), Some(-3.0));
    let expected = m * g * (0.25 - 0.5 + 3.0);
    let got = json["static_moment_per_rad_n_m"].as_f64().unwrap();
    assert!(
        (got - expected).abs() < 1e-9 * expected,
        "{got} vs {expected}"
    );
    assert!(json["model"]["fixed_inertia_kg_m2"].as_f64().unwrap() > 0.0);
    assert_eq!(json["bode"].as_array().unwrap().len(), 5);
    assert_eq!(json["state_space"]["inputs"].as_array().unwrap().len(), 3);
}

#[test]
fn bad_input_exits_2_naming_the_field() {
    for (extra, field) in [
        (
            &["--pivot-above-bottom", "3", "--field", "space"][..],
            "--pivot-above-bottom",
        ),
        // Far enough to overflow the inertias about the pivot: refused, not printed as inf.
        (
            &["--pivot-above-bottom", "1e300m", "--field", "space"][..],
            "--pivot-above-bottom",
        ),
        (
            &[
                "--pivot-above-bottom",
                "1m",
                "--field",
                "space",
                "--zeta",
                "2",
            ][..],
            "--zeta",
        ),
        (
            &[
                "--pivot-above-bottom",
                "1m",
                "--field",
                "space",
                "--points",
                "0",
            ][..],
            "--points",
        ),
    ] {
        let out = run(&with(extra));
        assert_eq!(out.status.code(), Some(2), "{extra:?}");
        let stderr = String::from_utf8_lossy(&out.stderr);
        assert!(stderr.contains(field), "{stderr}");
        assert_eq!(stderr.lines().count(), 1, "{stderr}");
    }
    let out = run(&with(&["--field", "space"]));
    assert_ne!(out.status.code(), Some(101));
}
