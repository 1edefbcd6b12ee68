//! A tank exactly full has no free surface and so no slosh: its rows say so instead of giving it slosh masses, and
//! every row of every preset that has a model is physical (finite, masses >= 0 adding up to the liquid).

use slosh::mission::{FlyOptions, OutsideModel, fly, preset, presets};

#[test]
fn a_full_equivalent_cylinder_is_outside_the_model_with_the_reason() {
    // voyager-maximum: both oxidizer tanks are loaded to their whole volume at ignition.
    let mission = preset("voyager-maximum").unwrap();
    let timeline = fly(&mission, &FlyOptions::default()).unwrap();
    for (i, tank) in mission.tanks.iter().enumerate() {
        let first = timeline.rows.iter().find(|r| r.tank == i).unwrap();
        let full = tank.load_kg / tank.fluid.density_kg_m3 >= tank.shape.volume_m3() * (1.0 - 1e-9);
        assert_eq!(
            first.outside() == Some(OutsideModel::Full),
            full,
            "{}",
            tank.name
        );
        if full {
            assert!(OutsideModel::Full.reason().contains("no free surface"));
            // Once it drains, the free surface is back and so is the model.
            let next = timeline.rows.iter().filter(|r| r.tank == i).nth(1).unwrap();
            assert!(next.model().is_some(), "{}", tank.name);
        }
    }
}

#[test]
fn every_preset_row_with_a_model_is_physical() {
    for p in presets() {
        let mission = p.mission().unwrap();
        let timeline = fly(
            &mission,
            &FlyOptions {
                n_modes: 3,
                step_s: 5.0,
            },
        )
        .unwrap();
        for row in &timeline.rows {
            let Some(model) = row.model() else { continue };
            let m = model.liquid_mass_kg;
            let masses = model
                .modes
                .iter()
                .map(|mode| mode.mass_kg)
                .chain([model.fixed_mass_kg]);
            assert!(
                masses.clone().all(|x| x.is_finite() && x >= 0.0),
                "{} {row:?}",
                p.name
            );
            let total: f64 = masses.sum();
            assert!((total - m).abs() <= 1e-9 * m, "{}: {total} vs {m}", p.name);
            let numbers = [
                row.bond_number,
                row.accel_m_s2,
                row.depth_m,
                model.fixed_inertia_kg_m2,
            ];
            assert!(numbers.iter().all(|x| x.is_finite()), "{} {row:?}", p.name);
            assert!(
                model
                    .modes
                    .iter()
                    .all(|mode| mode.omega_rad_s.is_finite() && mode.omega_rad_s > 0.0)
            );
        }
    }
}
