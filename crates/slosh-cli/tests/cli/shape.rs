//! `slosh shape` (issue #5): the real binary on built-in and contour tanks; bad input exits 2, never 101.

use super::common::*;

use serde_json::Value;

#[test]
fn half_full_sphere_json_has_the_model_and_its_errors() {
    let out = slosh(&[
        "shape",
        "--tank",
        "sphere",
        "--diameter",
        "2m",
        "--fill-height",
        "1m",
        "--accel",
        "1m/s2",
        "--density",
        "1000kg/m3",
        "--surface-tension",
        "0.072N/m",
        "--json",
    ]);
    assert_eq!(
        out.status.code(),
        Some(0),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let json: Value = serde_json::from_slice(&out.stdout).unwrap();
    let omega = json["model"]["modes"][0]["omega_rad_s"].as_f64().unwrap();
    assert!((omega * omega - 1.5601571738).abs() < 1e-7);
    assert_eq!(json["model"]["producer"], "numeric_axisymmetric");
    assert!(json["error"]["modes"][0]["omega_rad_s"].as_f64().unwrap() < 1e-8);
}

#[test]
fn capsule_sweep_writes_csv_and_plots() {
    let dir = std::env::temp_dir().join(format!("slosh-shape-test-{}", std::process::id()));
    let out = slosh(&[
        "shape",
        "--tank",
        "capsule",
        "--diameter",
        "51in",
        "--length",
        "1m",
        "--sweep",
        "6",
        "--accel",
        "0.0548g",
        "--fluid",
        "n2o4",
        "--modes",
        "2",
        "--out",
        dir.to_str().unwrap(),
    ]);
    assert_eq!(
        out.status.code(),
        Some(0),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let csv = std::fs::read_to_string(dir.join("shape.csv")).unwrap();
    assert_eq!(csv.lines().count(), 7);
    assert!(csv.starts_with("fill_height_m,fill_fraction,"));
    // Issue #5 item 3: ω²R/g, m_n/m and the heights against the fill, SVG and PNG.
    for (stem, label) in [("omega", "mode 1"), ("masses", "m1/m"), ("heights", "d1")] {
        let svg = std::fs::read_to_string(dir.join(format!("plots/{stem}.svg"))).unwrap();
        assert!(svg.contains("<svg") && svg.contains(label), "{stem}.svg");
        let png = std::fs::read(dir.join(format!("plots/{stem}.png"))).unwrap();
        assert!(png.starts_with(b"\x89PNG"), "{stem}.png");
    }
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn bad_shape_input_exits_2_with_one_line() {
    let contour =
        std::env::temp_dir().join(format!("slosh-bad-contour-{}.csv", std::process::id()));
    std::fs::write(&contour, "z_m,r_m\n0,0.5\nx,1\n").unwrap();
    let contour = contour.to_str().unwrap().to_string();
    let cases: Vec<Vec<&str>> = vec![
        vec![
            "--tank",
            "blob",
            "--diameter",
            "1m",
            "--fill-height",
            "0.5m",
        ],
        vec![
            "--tank",
            "sphere",
            "--diameter",
            "1m",
            "--fill-height",
            "3m",
        ],
        vec![
            "--tank",
            "sphere",
            "--diameter",
            "-1m",
            "--fill-height",
            "0.2m",
        ],
        vec![
            "--tank",
            "sphere",
            "--diameter",
            "1",
            "--fill-height",
            "0.2m",
        ],
        vec![
            "--tank",
            "cylinder",
            "--diameter",
            "1m",
            "--bottom",
            "ellipsoidal",
            "--fill-height",
            "0.1m",
        ],
        vec![
            "--tank",
            "contour",
            "--contour",
            &contour,
            "--fill-height",
            "0.1m",
        ],
        vec![
            "--tank",
            "sphere",
            "--diameter",
            "1m",
            "--liquid-volume",
            "9m3",
        ],
        vec!["--tank", "sphere", "--diameter", "1m", "--sweep", "1"],
    ];
    for case in cases {
        let mut args = vec!["shape"];
        args.extend(&case);
        args.extend(["--accel", "1g", "--fluid", "water"]);
        let out = slosh(&args);
        let stderr = String::from_utf8_lossy(&out.stderr);
        assert_eq!(out.status.code(), Some(2), "{case:?}: {stderr}");
        assert!(
            stderr.starts_with("error: ") && stderr.lines().count() == 1,
            "{case:?}: {stderr}"
        );
    }
}
