//! Issue #5 items 4 and 5: missions flown on true tank shapes, and the memo's equivalent cylinder measured against
//! the true capsule tank of the 1973 Voyager mission (preset `voyager-1973-true-capsule`).

use slosh::geometry::Fill;
use slosh::mission::compare::{ComparisonRow, compare, summarize};
use slosh::mission::{FlyOptions, Mission, Timeline, fly, preset};
use slosh::numeric::{AxisymmetricSolver, TankState};

fn flights() -> ((Mission, Timeline), (Mission, Timeline)) {
    let options = FlyOptions::default();
    let (a, b) = (
        preset("voyager-1973").unwrap(),
        preset("voyager-1973-true-capsule").unwrap(),
    );
    let (ta, tb) = (fly(&a, &options).unwrap(), fly(&b, &options).unwrap());
    ((a, ta), (b, tb))
}

/// The preset's capsule: 51 in across, cylinder (64 ft³ − (4/3)π(25.5 in)³)/(π(25.5 in)²) = 20.136912 in long, so
/// the same internal volume as voyager-1973's equivalent cylinder.
#[test]
fn the_true_capsule_preset_has_the_cylinder_presets_volume() {
    let (a, b) = (
        preset("voyager-1973").unwrap(),
        preset("voyager-1973-true-capsule").unwrap(),
    );
    for (x, y) in a.tanks.iter().zip(&b.tanks) {
        assert!((x.shape.volume_m3() / y.shape.volume_m3() - 1.0).abs() < 1e-7);
        assert_eq!(x.load_kg, y.load_kg);
        assert!(x.shape.true_tank().is_none() && y.shape.true_tank().is_some());
    }
}

/// The flight's interpolated models against direct solves of the numerical solver at the rows' fills (none of them
/// a table node), within the table's own bound; and the bound is small.
#[test]
fn true_shape_rows_match_direct_solves_within_the_table_bound() {
    let (_, (mission, timeline)) = flights();
    let bound = timeline.shape_tables[0].expect("a true-shape table");
    assert!(
        bound.omega_relative < 1e-3 && bound.mass_fraction < 1e-4 && bound.height_m < 1e-2,
        "{bound:?}"
    );
    let tank = mission.tanks[2].shape.true_tank().unwrap();
    let solver = AxisymmetricSolver::new(timeline.n_modes).unwrap();
    let rows: Vec<_> = timeline.rows.iter().filter(|r| r.tank == 2).collect();
    for row in rows.iter().step_by(rows.len() / 9) {
        let state = TankState {
            fill: Fill::DepthM(row.depth_m),
            accel_m_s2: row.accel_m_s2,
            density_kg_m3: mission.tanks[2].fluid.density_kg_m3,
        };
        let direct = solver.model(&tank, state).unwrap().model;
        let m = direct.liquid_mass_kg;
        assert!((row.model().unwrap().liquid_mass_kg / m - 1.0).abs() < 1e-9);
        for (p, q) in row.model().unwrap().modes.iter().zip(&direct.modes) {
            assert!((p.omega_rad_s - q.omega_rad_s).abs() <= bound.omega_relative * q.omega_rad_s);
            assert!((p.mass_kg - q.mass_kg).abs() <= bound.mass_fraction * m);
            assert!((p.height_from_surface_m - q.height_from_surface_m).abs() <= bound.height_m);
        }
        // The first mode is far better than the bound (which is set by modes 2 and 3).
        let (p, q) = (&row.model().unwrap().modes[0], &direct.modes[0]);
        assert!(
            (p.omega_rad_s / q.omega_rad_s - 1.0).abs() < 1e-6,
            "{p:?} {q:?}"
        );
    }
}

fn rel(row: &ComparisonRow) -> f64 {
    row.other.omega_1_rad_s / row.base.omega_1_rad_s - 1.0
}

/// Issue #5 item 5, the memo's question: how good is the equivalent cylinder? While the free surface is in the
/// capsule's straight section the two agree closely (ω₁ to 0.04 %, m₁ to 0.03 % of the liquid, d₁ to 1 cm); once
/// it falls into the bottom hemisphere, late in the retro burn and in the whole orbit trim, the true tank's ω₁ is
/// 26–38 % higher, m₁ 1–2 % of the liquid larger, and d₁ 8 cm further below the surface.
#[test]
fn voyager_equivalent_cylinder_against_true_capsule() {
    let ((a, ta), (b, tb)) = flights();
    let rows = compare((&a, &ta), (&b, &tb)).unwrap();
    let summary = summarize(&a, &rows);
    let radius = 0.5 * 51.0 * 0.0254;
    let s = |maneuver: &str, tank: &str| {
        summary
            .iter()
            .find(|s| s.maneuver == maneuver && s.tank == tank)
            .unwrap()
    };
    for tank in ["fuel-1", "oxidizer-1"] {
        let mid = s("midcourse", tank);
        assert!(
            mid.omega_1_relative_signed > 0.0 && mid.omega_1_relative < 4e-4,
            "{mid:?}"
        );
        assert!(mid.mass_1_fraction < 3e-4, "{mid:?}");
        assert!(
            mid.height_1_from_surface_signed_m < 0.0 && mid.height_1_from_surface_m < 0.011,
            "{mid:?}"
        );
        let retro = s("retro", tank);
        assert!(
            (0.24..0.28).contains(&retro.omega_1_relative_signed),
            "{retro:?}"
        );
        assert!(
            (0.008..0.011).contains(&retro.mass_1_fraction_signed),
            "{retro:?}"
        );
        assert!(
            (-0.08..-0.07).contains(&retro.height_1_from_surface_signed_m),
            "{retro:?}"
        );
        let trim = s("orbit-trim", tank);
        assert!(
            (0.36..0.39).contains(&trim.omega_1_relative_signed),
            "{trim:?}"
        );
        assert!(
            (0.017..0.020).contains(&trim.mass_1_fraction_signed),
            "{trim:?}"
        );
        assert!(
            (-0.085..-0.075).contains(&trim.height_1_from_surface_signed_m),
            "{trim:?}"
        );
    }
    // Where they part: with the capsule's surface in the straight section (h > R) ω₁ agrees to 0.33 %, half a
    // radius or more into it to 0.055 %; ω₁ differs by 1 % or more only once the surface is below 0.92 R, in the
    // bottom hemisphere.
    for row in rows.iter().filter(|r| r.liquid_mass_kg > 0.0) {
        if row.other.fill_height_m > radius {
            assert!(rel(row).abs() < 3.5e-3, "{row:?}");
        }
        if row.other.fill_height_m > 1.5 * radius {
            assert!(rel(row).abs() < 6e-4, "{row:?}");
        }
        if rel(row).abs() > 0.01 {
            assert!(row.other.fill_height_m < 0.92 * radius, "{row:?}");
        }
    }
    // The trends part too: in the retro burn the cylinder's ω₁ peaks (4.27 rad/s at 165 s) and falls to 3.55 rad/s
    // at cut-off as the liquid grows shallow, while the capsule's rises all the way to 4.48; in the orbit trim the
    // cylinder's falls (1.350 to 1.260) while the capsule's rises (1.703 to 1.737).
    let (retro_a, retro_b) = (
        &ta.maneuvers[1].tanks[0].omega_1.as_ref().unwrap(),
        &tb.maneuvers[1].tanks[0].omega_1.as_ref().unwrap(),
    );
    assert!((retro_a.max_t_s - 165.0).abs() < 2.0 && (retro_a.max_rad_s - 4.269).abs() < 2e-3);
    assert!((retro_a.end_rad_s - 3.552).abs() < 2e-3 && (retro_b.end_rad_s - 4.481).abs() < 2e-3);
    assert_eq!(retro_b.max_t_s, retro_b.end_t_s);
    let (trim_a, trim_b) = (
        &ta.maneuvers[2].tanks[0].omega_1.as_ref().unwrap(),
        &tb.maneuvers[2].tanks[0].omega_1.as_ref().unwrap(),
    );
    assert!(trim_a.end_rad_s < trim_a.start_rad_s && trim_b.end_rad_s > trim_b.start_rad_s);
    // The same liquid at the same fill sits higher in the cylinder's flat-bottomed box: the capsule's free surface
    // is 0.216 m higher (the volume the hemisphere lacks, 2/3 π r³ less than π r³, over π r²: r/3).
    let first = &rows[0];
    assert!((first.other.fill_height_m - first.base.fill_height_m - radius / 3.0).abs() < 1e-9);
}

/// The fill table's resolution follows the modes: a true-shape tank takes the solver's most modes (before, more
/// than about 6 failed with "too few free-surface unknowns").
#[test]
fn true_shape_solver_gives_the_most_modes() {
    use slosh::numeric::{AxisymmetricTank, MAX_MODES, Resolution};
    let capsule = AxisymmetricTank::capsule(0.6477, 0.5).unwrap();
    let solver = AxisymmetricSolver::new(MAX_MODES)
        .and_then(|s| s.with_resolution(Resolution::fast(MAX_MODES)))
        .unwrap();
    let state = TankState {
        fill: Fill::DepthM(0.3),
        accel_m_s2: 1.0,
        density_kg_m3: 1.0,
    };
    let result = solver.model(&capsule, state).unwrap();
    assert_eq!(result.model.modes.len(), MAX_MODES);
    let last = result.model.modes.last().unwrap();
    assert!(result.error.modes.last().unwrap().omega_rad_s < 1e-4 * last.omega_rad_s);
}

/// The true-capsule preset's tables at the most modes.
#[test]
#[ignore = "slow: a 41-node table at 50 modes, one to several minutes; run with --ignored (CI does)"]
fn true_shape_tables_build_at_the_most_modes() {
    let mission = preset("voyager-1973-true-capsule").unwrap();
    let tables = slosh::mission::true_shape::tables(&mission, slosh::numeric::MAX_MODES).unwrap();
    assert!(tables.iter().any(Option::is_some));
}
