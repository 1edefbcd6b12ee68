//! One CLI: the same rule everywhere (a true-shape tank by share of volume or height, JSON where asked, help for
//! users, a typo in a mission key answered with the key meant).

use super::common::*;

use serde_json::Value;

fn ok(args: &[&str]) -> String {
    let out = slosh(args);
    assert_eq!(
        out.status.code(),
        Some(0),
        "{args:?}: {}",
        String::from_utf8_lossy(&out.stderr)
    );
    String::from_utf8(out.stdout).unwrap()
}

const SPHERE: &[&str] = &[
    "shape",
    "--kind",
    "sphere",
    "--diameter",
    "1.2m",
    "--fluid",
    "mmh",
    "--accel",
    "0.1g",
];

fn sphere(fill: &[&str], extra: &[&str]) -> String {
    let mut args = SPHERE.to_vec();
    args.extend_from_slice(fill);
    args.extend_from_slice(extra);
    ok(&args)
}

/// "1.2 m sphere, 40 % full of MMH at 0.1 g": the fill height solves V(h) = πh²(3R − h)/3 = 0.4 · 4πR³/3, a closed
/// form independent of the tool's own volume integrals; the table has what an engineer asks for.
#[test]
fn a_sphere_forty_percent_full_by_volume_or_by_height() {
    let v: Value = serde_json::from_str(&sphere(&["--fill", "40%"], &["--json"])).unwrap();
    let h = v["model"]["fill_height_m"].as_f64().unwrap();
    let r = 0.6f64;
    let volume = std::f64::consts::PI * h * h * (3.0 * r - h) / 3.0;
    assert!((volume / (4.0 / 3.0 * std::f64::consts::PI * r.powi(3)) - 0.4).abs() < 1e-10);
    assert!((v["fill_fraction_by_volume"].as_f64().unwrap() - 0.4).abs() < 1e-10);
    assert_eq!(v["regime"], "gravity_dominated");
    // 0.4 and 40% are one share; --fill-height 40% is 40 % of the height.
    let same: Value = serde_json::from_str(&sphere(&["--fill", "0.4"], &["--json"])).unwrap();
    assert_eq!(same["model"]["fill_height_m"], v["model"]["fill_height_m"]);
    let by_height: Value =
        serde_json::from_str(&sphere(&["--fill-height", "40%"], &["--json"])).unwrap();
    assert!((by_height["model"]["fill_height_m"].as_f64().unwrap() - 0.48).abs() < 1e-12);

    let table = sphere(&["--fill", "40%"], &[]);
    for needle in [
        "40.00 % of the volume",
        "Bond number",
        "gravity_dominated",
        "k N/m",
        "pend L m",
        "h bottom",
        "h cg",
        "±",
        "fixed height, CG-preserving (l0)",
    ] {
        assert!(table.contains(needle), "{needle}\n{table}");
    }
    // The table says "±" and never "_error"; the CSV says "_error" and never "±".
    assert!(!table.contains("_error"));
    let csv = sphere(&["--fill", "40%"], &["--csv"]);
    assert!(csv.contains("omega_1_rad_s_error") && !csv.contains('±'));
    // No scientific notation for numbers of ordinary size in the table.
    assert!(!table.contains("e0") && !table.contains("e1 "), "{table}");
}

#[test]
fn a_share_outside_empty_and_full_is_refused() {
    for (fill, text) in [
        ("--fill", "140%"),
        ("--fill", "0"),
        ("--fill", "forty"),
        ("--fill-height", "100%"),
    ] {
        let mut args = SPHERE.to_vec();
        args.extend([fill, text]);
        one_line_exit_2(&slosh(&args), fill);
    }
    // --tank names a mission's tank; a shape's kind is --kind.
    let mut args = SPHERE.to_vec();
    args.extend(["--tank", "sphere", "--fill", "40%"]);
    assert_eq!(slosh(&args).status.code(), Some(2));
}

#[test]
fn listings_print_json_when_asked() {
    let fluids: Value = serde_json::from_str(&ok(&["fluids", "--json"])).unwrap();
    let mmh = fluids
        .as_array()
        .unwrap()
        .iter()
        .find(|f| f["name"] == "mmh")
        .unwrap();
    assert!(mmh["density_kg_m3"].as_f64().unwrap() > 800.0);
    let presets: Value = serde_json::from_str(&ok(&["presets", "--json"])).unwrap();
    assert!(
        presets
            .as_array()
            .unwrap()
            .iter()
            .any(|p| p["name"] == "voyager-1973")
    );
    // The fluids' sources say what each value is, not that a source was not seen.
    let text = ok(&["fluids"]);
    assert!(!text.contains("not seen"), "{text}");
}

#[test]
fn help_is_written_for_users() {
    for command in [
        "tank",
        "shape",
        "fly",
        "tf",
        "pitch",
        "response",
        "stability",
        "compare",
        "fluids",
        "presets",
    ] {
        let help = ok(&[command, "--help"]);
        assert!(!help.contains("issue #"), "{command}: {help}");
    }
    let help = ok(&["tf", "--help"]);
    let after = help.split("--freq-max").nth(1).unwrap();
    let line = after.lines().next().unwrap().trim();
    let next = after.lines().nth(1).unwrap_or("").trim();
    assert!(
        !line.is_empty() || !next.is_empty() && !next.starts_with("--"),
        "{help}"
    );
    let presets = ok(&["presets"]);
    assert!(!presets.contains("issue"), "{presets}");
}

#[test]
fn a_mistyped_mission_key_names_the_key_meant() {
    let dir = scratch("typo");
    let mission = r#"[mission]
name = "typo"

[[vehicle.mass_item]]
name = "bus"
mass = "1000kg"

[[tank]]
name = "fuel"
role = "fuel"
fluid = "a50"
shape = { kind = "equivalent_cylinder", diameter = "1m", volume = "1m3" }
load_mass = "500kg"

[[engine]]
name = "main"
thrusst = "4000N"
isp = "300s"
mixture_ratio = 1.6
"#;
    std::fs::write(dir.join("m.toml"), mission).unwrap();
    let out = slosh_in(&dir, &["fly", "m.toml", "--out", "o"]);
    refused(&out, &["thrusst", "did you mean `thrust`?"]);
}

#[test]
fn one_maneuver_is_one_maneuver() {
    let dir = scratch("plural");
    let mission = concat!(
        mission_header!("one"),
        fuel_tank!(),
        ox_tank!(cylinder, "900kg"),
        main_engine!(),
        r#"
[[maneuver]]
name = "burn"
engine = "main"
end = { burn_time = "20s" }
"#,
    );
    std::fs::write(dir.join("m.toml"), mission).unwrap();
    let out = slosh_in(&dir, &["fly", "m.toml", "--out", "o", "--step", "5s"]);
    let text = String::from_utf8_lossy(&out.stdout);
    assert_eq!(
        out.status.code(),
        Some(0),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    assert!(
        text.contains("one: 1 maneuver, 2 tanks, 3 lateral modes"),
        "{text}"
    );
    // --json: the summary on stdout, parseable, with the maneuver.
    let out = slosh_in(
        &dir,
        &["fly", "m.toml", "--out", "o", "--step", "5s", "--json"],
    );
    let v: Value = serde_json::from_slice(&out.stdout).unwrap();
    assert_eq!(v["maneuvers"][0]["name"], "burn");
}
