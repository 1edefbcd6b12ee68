//! `slosh compare` and true-shape mission files through the real binary: bad input exits 2 with
//! one line, never 101.

use super::common::*;

#[test]
fn cylinder_against_capsule_writes_csv_summary_and_plots() {
    let dir = tempfile::tempdir().unwrap();
    let out_dir = dir.path().join("cmp");
    let out = slosh(&["compare", "--out", out_dir.to_str().unwrap()]);
    assert_eq!(
        out.status.code(),
        Some(0),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let csv = std::fs::read_to_string(out_dir.join("compare.csv")).unwrap();
    assert!(csv.starts_with(
        "maneuver,t_s,tank,role,liquid_mass_kg,accel_m_s2,fill_height_m_base,fill_height_m_other,\
         omega_1_rad_s_base,omega_1_rad_s_other,mass_1_kg_base,mass_1_kg_other,height_1_from_surface_m_base,"
    ));
    let summary: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(out_dir.join("summary.json")).unwrap())
            .unwrap();
    let trim = &summary["maneuvers"][8];
    assert_eq!(trim["maneuver"], "orbit-trim");
    let d = trim["omega_1_relative_signed"].as_f64().unwrap();
    assert!((0.36..0.39).contains(&d), "{d}");
    assert!(summary["base_shape_tables"][0].is_null());
    assert!(
        summary["other_shape_tables"][0]["omega_relative"]
            .as_f64()
            .unwrap()
            < 1e-3
    );
    for maneuver in ["01-midcourse", "02-retro", "03-orbit-trim"] {
        for quantity in ["omega-1", "mass-1", "height-1"] {
            for ext in ["svg", "png"] {
                let path = out_dir.join(format!("plots/{maneuver}-{quantity}.{ext}"));
                assert!(std::fs::metadata(&path).unwrap().len() > 1000, "{path:?}");
            }
        }
    }
}

#[test]
fn unknown_preset_and_mismatched_missions_exit_2() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("x");
    let out = out.to_str().unwrap();
    one_line_exit_2(
        &slosh(&["compare", "--base", "nope", "--out", out]),
        "--base",
    );
    one_line_exit_2(
        &slosh(&["compare", "--other", "voyager-maximum", "--out", out]),
        "not flown through the same burns",
    );
}

#[test]
fn a_bad_true_shape_field_exits_2_with_its_place() {
    let dir = tempfile::tempdir().unwrap();
    let text = slosh::mission::presets()
        .iter()
        .find(|p| p.name == "voyager-1973-true-capsule")
        .unwrap()
        .toml
        .replacen("model = \"true\"", "model = \"exact\"", 1);
    let path = dir.path().join("m.toml");
    std::fs::write(&path, &text).unwrap();
    let out = slosh(&[
        "fly",
        path.to_str().unwrap(),
        "--out",
        dir.path().join("o").to_str().unwrap(),
    ]);
    let offset = text.find("\"exact\"").unwrap();
    let line = text[..offset].matches('\n').count() + 1;
    one_line_exit_2(&out, &format!("m.toml:{line}:"));
    one_line_exit_2(&out, "tank.shape.model: unknown model 'exact'");
}
