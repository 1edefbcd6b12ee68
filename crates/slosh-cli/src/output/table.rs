//! The human-readable table of one model, shared by `slosh tank` and `slosh shape`: the same columns, the same
//! number rule ([`super::number`]), and the error estimate on a `±` line under each row when the model has one.

use std::io::{self, Write};

use slosh::schema::ModelRecord;

use super::number::{sig, with_error};

/// The two lines that say what the height columns mean; `bottom` names the datum of "bottom".
pub fn heights_note(out: &mut impl Write, bottom: &str) -> io::Result<()> {
    writeln!(
        out,
        "Heights in metres, positive up: 'surface' from the undisturbed free surface (memo), 'bottom' above {bottom},"
    )?;
    writeln!(
        out,
        "'cg' above the liquid centre of mass (SP-106 / Dodge). Pendulum: length L, hinge L above the slosh mass."
    )
}

const WIDTHS: [usize; 12] = [4, 10, 11, 10, 11, 9, 10, 10, 10, 11, 10, 12];

fn row(out: &mut impl Write, cells: &[String]) -> io::Result<()> {
    let text: Vec<String> = cells
        .iter()
        .zip(WIDTHS)
        .map(|(cell, width)| format!("{cell:>width$}"))
        .collect();
    writeln!(out, "{}", text.join(" "))
}

/// One line per mode; under it, with an error estimate, its `±` line.
pub fn modes(out: &mut impl Write, model: &ModelRecord) -> io::Result<()> {
    let header = [
        "n",
        "xi",
        "omega rad/s",
        "freq Hz",
        "mass kg",
        "mass/m",
        "h surface",
        "h bottom",
        "h cg",
        "k N/m",
        "pend L m",
        "hinge bottom",
    ];
    row(out, &header.map(String::from))?;
    for (k, mode) in model.modes.iter().enumerate() {
        row(
            out,
            &[
                mode.n.to_string(),
                mode.xi.map_or("-".to_string(), |xi| sig(xi, 7)),
                sig(mode.omega_rad_s, 6),
                sig(mode.freq_hz, 5),
                sig(mode.mass_kg, 6),
                sig(mode.mass_fraction, 5),
                sig(mode.height_from_surface_m, 5),
                sig(mode.height_above_bottom_m, 5),
                sig(mode.height_above_cg_m, 5),
                sig(mode.spring_n_m, 6),
                sig(mode.pendulum_length_m, 5),
                sig(mode.hinge_height_above_bottom_m, 5),
            ],
        )?;
        if let Some(e) = model.error.as_ref().map(|e| &e.modes[k]) {
            let pm = |value: f64| format!("±{}", sig(value, 2));
            row(
                out,
                &[
                    String::new(),
                    String::new(),
                    pm(e.omega_rad_s),
                    pm(e.freq_hz),
                    pm(e.mass_kg),
                    pm(e.mass_fraction),
                    pm(e.height_from_surface_m),
                    pm(e.height_above_bottom_m),
                    pm(e.height_above_cg_m),
                    pm(e.spring_n_m),
                    pm(e.pendulum_length_m),
                    pm(e.hinge_height_above_bottom_m),
                ],
            )?;
        }
    }
    Ok(())
}

/// The fixed mass, its two heights in the three conventions and its inertia, with `± error` when estimated.
pub fn fixed_mass(out: &mut impl Write, model: &ModelRecord) -> io::Result<()> {
    let error = model.error.as_ref();
    let value = |v: f64, digits: usize, e: Option<f64>| match e {
        Some(e) => with_error(v, digits, e),
        None => sig(v, digits),
    };
    writeln!(
        out,
        "fixed mass {} kg ({} of m); slosh mass {} kg",
        value(model.fixed_mass_kg, 6, error.map(|e| e.fixed_mass_kg)),
        sig(model.fixed_mass_fraction, 5),
        value(model.slosh_mass_kg, 6, error.map(|e| e.slosh_mass_kg)),
    )?;
    let heights = [
        (
            "fixed height, memo Eq. (26):     ",
            [
                model.fixed_height_memo_from_surface_m,
                model.fixed_height_memo_above_bottom_m,
                model.fixed_height_memo_above_cg_m,
            ],
            error.map(|e| e.fixed_height_memo_from_surface_m),
        ),
        (
            "fixed height, CG-preserving (l0):",
            [
                model.fixed_height_cg_preserving_from_surface_m,
                model.fixed_height_cg_preserving_above_bottom_m,
                model.fixed_height_cg_preserving_above_cg_m,
            ],
            error.map(|e| e.fixed_height_cg_preserving_from_surface_m),
        ),
    ];
    for (label, [surface, bottom, cg], e) in heights {
        let tail = e.map_or(String::new(), |e| format!("  (each ± {})", sig(e, 2)));
        writeln!(
            out,
            "{label} surface {:>10}  bottom {:>10}  cg {:>10}{tail}",
            sig(surface, 5),
            sig(bottom, 5),
            sig(cg, 5)
        )?;
    }
    writeln!(
        out,
        "fixed-mass pitch inertia I0 (about its own point l0): {} kg m^2",
        value(
            model.fixed_inertia_kg_m2,
            6,
            error.map(|e| e.fixed_inertia_kg_m2)
        )
    )
}
