//! `slosh plant` through the real binary: the named state space at mission points, its python-control script's
//! poles against `slosh stability`'s at the same points, and bad input exits 2 with one line (never 101).

use super::common::*;

use serde_json::Value;
use std::path::Path;
use std::process::Command;

fn read_json(path: &Path) -> Value {
    serde_json::from_str(&std::fs::read_to_string(path).unwrap()).unwrap()
}

#[test]
fn plant_writes_named_state_spaces_at_the_points_asked() {
    let dir = scratch("plant");
    let out = dir.join("p");
    let output = slosh(&[
        "plant",
        "--preset",
        "voyager-1973",
        "--maneuver",
        "retro",
        "--at",
        "0s,100s,end",
        "--modes",
        "2",
        "--out",
        out.to_str().unwrap(),
    ]);
    assert_eq!(
        output.status.code(),
        Some(0),
        "{}",
        String::from_utf8_lossy(&output.stderr)
    );
    let json = read_json(&out.join("plant.json"));
    let points = json["points"].as_array().unwrap();
    assert_eq!(points.len(), 3);
    let ts: Vec<f64> = points.iter().map(|p| p["t_s"].as_f64().unwrap()).collect();
    assert_eq!(ts[0], 0.0);
    assert_eq!(ts[1], 100.0);
    assert!((ts[2] - 270.6).abs() < 0.01, "{ts:?}");
    for p in points {
        assert_eq!(p["maneuver"], "retro");
        for (lp, inputs) in [
            ("open_loop", vec!["gimbal_command_rad"]),
            (
                "closed_loop",
                vec!["pitch_command_rad", "gimbal_disturbance_rad"],
            ),
        ] {
            let sys = &p[lp];
            let names = |key: &str| -> Vec<String> {
                sys[key]
                    .as_array()
                    .unwrap()
                    .iter()
                    .map(|v| v.as_str().unwrap().to_string())
                    .collect()
            };
            let (states, outputs) = (names("states"), names("outputs"));
            assert_eq!(names("inputs"), inputs);
            // θ̇, 4 tanks × 2 modes × (u, u̇), δ, θ; the rate filter's state closed.
            assert_eq!(states.len(), if lp == "open_loop" { 19 } else { 20 });
            assert!(states.contains(&"slosh_oxidizer-1_2_m".to_string()));
            assert_eq!(
                &outputs[..4],
                [
                    "pitch_rad",
                    "pitch_rate_rad_s",
                    "gimbal_rad",
                    "lateral_accel_m_s2"
                ]
            );
            assert_eq!(outputs.len(), 4 + 8);
            let a = sys["a"].as_array().unwrap();
            assert_eq!(a.len(), states.len());
            assert!(
                a.iter()
                    .all(|r| r.as_array().unwrap().len() == states.len())
            );
            assert_eq!(sys["b"][0].as_array().unwrap().len(), inputs.len());
            assert_eq!(sys["c"].as_array().unwrap().len(), outputs.len());
        }
    }
    let py = std::fs::read_to_string(out.join("plant.py")).unwrap();
    let m = std::fs::read_to_string(out.join("plant.m")).unwrap();
    assert!(py.contains("states=[\"pitch_rate_rad_s\", \"slosh_fuel-1_1_m\""));
    assert!(m.contains("'InputName', {'pitch_command_rad', 'gimbal_disturbance_rad'}"));
    for text in [&py, &m] {
        assert!(!text.contains("-0e0") && !text.contains("NaN") && !text.contains("inf"));
    }
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn plant_over_a_mission_lists_the_coast_it_skips() {
    let dir = scratch("plant-step");
    let out = dir.join("p");
    let output = slosh(&[
        "plant",
        "--preset",
        "voyager-1973-cruise",
        "--step",
        "100s",
        "--json",
        "--out",
        out.to_str().unwrap(),
    ]);
    assert_eq!(
        output.status.code(),
        Some(0),
        "{}",
        String::from_utf8_lossy(&output.stderr)
    );
    let json: Value = serde_json::from_slice(&output.stdout).unwrap();
    assert_eq!(json, read_json(&out.join("plant.json")));
    let points = json["points"].as_array().unwrap();
    assert!(points.len() > 5);
    let skipped = json["skipped"].as_array().unwrap();
    assert!(!skipped.is_empty());
    assert!(
        skipped
            .iter()
            .all(|s| s["reason"].as_str().unwrap().contains("outside the model"))
    );
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn plant_refuses_bad_points_with_one_line() {
    let dir = scratch("plant-bad");
    let out = dir.join("p");
    let o = out.to_str().unwrap();
    let cases: &[(&[&str], &[&str])] = &[
        (&["--maneuver", "retro"], &["--at", "missing"]),
        (&["--at", "10s"], &["--maneuver", "missing", "retro"]),
        (
            &["--maneuver", "nope", "--at", "1s"],
            &["--maneuver 'nope'", "unknown", "midcourse"],
        ),
        (
            &["--maneuver", "retro", "--at", "1000s"],
            &["--at '1000s'", "after the end", "retro"],
        ),
        (
            &["--maneuver", "retro", "--at", "-1s"],
            &["--at '-1s'", "negative"],
        ),
        (&["--maneuver", "retro", "--at", "10"], &["--at '10'"]),
        (&["--step", "0s"], &["--step '0s'"]),
        (
            &["--maneuver", "retro", "--at", "0.000001s"],
            &["--at '0.000001s'", "rows"],
        ),
        (
            &["--maneuver", "retro", "--at", "0s", "--modes", "0"],
            &["--modes"],
        ),
    ];
    for (args, needles) in cases {
        let mut all = vec!["plant", "--preset", "voyager-1973", "--out", o];
        all.extend_from_slice(args);
        refused(&slosh(&all), needles);
        assert!(!out.exists(), "{args:?} wrote output");
    }
    let coast = slosh(&[
        "plant",
        "--preset",
        "voyager-1973-cruise",
        "--maneuver",
        "cruise",
        "--at",
        "0s",
        "--out",
        o,
    ]);
    refused(&coast, &["--maneuver 'cruise'", "coast"]);
    let none = dir.join("no-autopilot.toml");
    let text = slosh::mission::presets()[0].toml;
    let cut = text.find("[autopilot]").unwrap();
    std::fs::write(&none, &text[..cut]).unwrap();
    let missing = slosh(&[
        "plant",
        none.to_str().unwrap(),
        "--maneuver",
        "retro",
        "--at",
        "0s",
        "--out",
        o,
    ]);
    refused(&missing, &["no [autopilot]"]);
    assert!(!out.exists());
    let _ = std::fs::remove_dir_all(&dir);
}

/// (re, im) pairs from `slosh stability`'s JSON.
fn poles(value: &Value) -> Vec<(f64, f64)> {
    value
        .as_array()
        .unwrap()
        .iter()
        .map(|p| (p["re"].as_f64().unwrap(), p["im"].as_f64().unwrap()))
        .collect()
}

/// Every pole of `ours` is within `tol (1 + |λ|)` of a distinct pole of `theirs`; `theirs` may have `extra` more.
fn assert_matched(ours: &[(f64, f64)], theirs: &[(f64, f64)], extra: usize, what: &str) {
    assert_eq!(
        ours.len() + extra,
        theirs.len(),
        "{what}: {ours:?} vs {theirs:?}"
    );
    let mut taken = vec![false; theirs.len()];
    for &(re, im) in ours {
        let tol = 1e-7 * (1.0 + re.hypot(im));
        let best = theirs
            .iter()
            .enumerate()
            .filter(|(j, _)| !taken[*j])
            .map(|(j, &(r, i))| (j, (r - re).hypot(i - im)))
            .min_by(|a, b| a.1.total_cmp(&b.1))
            .unwrap();
        assert!(
            best.1 <= tol,
            "{what}: pole {re}{im:+}j is {} from the nearest",
            best.1
        );
        taken[best.0] = true;
    }
}

/// The python-control script's poles (numpy's eigenvalue routine, on the matrices as written to plant.py) equal
/// `slosh stability`'s at the same points (its own QR iteration, on its own flight), within 1e-7 (1 + |λ|): the
/// closed loop one to one; the open loop with stability's extra pole of the rate filter, −1/τ_f (its open loop is
/// broken at the actuator input with the autopilot's states kept). Needs python-control (`SLOSH_PYTHON`, else
/// `python3`).
#[test]
#[ignore = "external: needs python-control (bash .ci/run installs it)"]
fn python_control_plant_poles_equal_slosh_stability() {
    let python = python_with(
        "SLOSH_PYTHON",
        "control",
        "python3 -m venv /tmp/slosh-ci-venv && /tmp/slosh-ci-venv/bin/pip install control",
    );
    let dir = scratch("plant-py");
    let (plant_dir, stability_dir) = (dir.join("plant"), dir.join("stability"));
    let plant = slosh(&[
        "plant",
        "--preset",
        "voyager-1973",
        "--maneuver",
        "retro",
        "--at",
        "0s,100s,end",
        "--modes",
        "3",
        "--out",
        plant_dir.to_str().unwrap(),
    ]);
    assert_eq!(
        plant.status.code(),
        Some(0),
        "{}",
        String::from_utf8_lossy(&plant.stderr)
    );
    let stability = slosh(&[
        "stability",
        "--preset",
        "voyager-1973",
        "--modes",
        "3",
        "--step",
        "50s",
        "--out",
        stability_dir.to_str().unwrap(),
    ]);
    assert_eq!(stability.status.code(), Some(0));
    let py = Command::new(&python)
        .arg(plant_dir.join("plant.py"))
        .output()
        .unwrap();
    assert!(
        py.status.success(),
        "{}",
        String::from_utf8_lossy(&py.stderr)
    );
    let text = String::from_utf8(py.stdout).unwrap();
    let json = read_json(&stability_dir.join("stability.json"));
    let retro = json["maneuvers"]
        .as_array()
        .unwrap()
        .iter()
        .position(|m| m == "retro")
        .unwrap();
    let filter_pole = -1.0 / json["autopilot"]["rate_filter_s"].as_f64().unwrap();
    let plant_json = read_json(&plant_dir.join("plant.json"));
    let mut compared = 0;
    for p in plant_json["points"].as_array().unwrap() {
        let t = p["t_s"].as_f64().unwrap();
        let point = json["points"]
            .as_array()
            .unwrap()
            .iter()
            .find(|q| q["maneuver"] == retro && (q["t_s"].as_f64().unwrap() - t).abs() < 1e-9)
            .unwrap_or_else(|| panic!("stability has no point at retro t = {t}"));
        let of = |lp: &str| -> Vec<(f64, f64)> {
            text.lines()
                .skip(1)
                .map(|l| l.split(',').collect::<Vec<_>>())
                .filter(|f| f[1].parse::<f64>().unwrap() == t && f[2] == lp)
                .map(|f| (f[3].parse().unwrap(), f[4].parse().unwrap()))
                .collect()
        };
        let closed = of("closed_loop");
        assert_eq!(closed.len(), 28, "t = {t}");
        assert_matched(
            &closed,
            &poles(&point["poles"]),
            0,
            &format!("closed loop, t = {t}"),
        );
        let mut open = of("open_loop");
        open.push((filter_pole, 0.0));
        assert_matched(
            &open,
            &poles(&point["open_loop_poles"]),
            0,
            &format!("open loop, t = {t}"),
        );
        compared += 1;
    }
    assert_eq!(compared, 3);
    let _ = std::fs::remove_dir_all(&dir);
}
