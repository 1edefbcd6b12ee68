//! The figures of `slosh shape --sweep N --out DIR`: against the fill height h/H, the
//! dimensionless frequencies ω_n²R/g (R the tank's largest radius, g the settling acceleration; the form of
//! Abramson, NASA SP-106, 1966, Fig. 2.6, and of the memo's Eq. 11 for the cylinder), the mass fractions m_n/m and
//! m_0/m, and the heights d_n and d_0 (memo convention, TM 33-306 Fig. A-3: from the undisturbed free surface,
//! positive up; d_0 in the sense of Eq. 26).

use std::path::Path;

use slosh::MechanicalModel;

use crate::plot::{Figure, PlotError, Series, Style, write_svg_and_png};

const FILL_LABEL: &str = "fill height h/H";

/// The three figures as (file stem, figure).
pub fn figures(
    models: &[MechanicalModel],
    tank_height_m: f64,
    radius_m: f64,
    tank: &str,
) -> Vec<(&'static str, Figure)> {
    let n_modes = models.first().map_or(0, |m| m.modes.len());
    let x = |m: &MechanicalModel| m.fill_height_m / tank_height_m;
    let curve = |f: &dyn Fn(&MechanicalModel) -> f64| -> Vec<(f64, f64)> {
        models.iter().map(|m| (x(m), f(m))).collect()
    };
    let mut omega = Figure::new(
        format!("{tank}: natural frequencies"),
        FILL_LABEL,
        "ω²R/g (R: largest radius)",
    );
    let mut masses = Figure::new(format!("{tank}: masses"), FILL_LABEL, "m_n/m, m₀/m");
    let mut heights = Figure::new(
        format!("{tank}: heights"),
        FILL_LABEL,
        "height from the free surface, positive up (m)",
    );
    for n in 0..n_modes {
        let label = format!("mode {}", n + 1);
        omega = omega.with_series(Series::new(
            label.clone(),
            curve(&|m| {
                let w = m.modes[n].omega_rad_s;
                w * w * radius_m / m.accel_m_s2
            }),
            Style::Line,
        ));
        masses = masses.with_series(Series::new(
            format!("m{}/m", n + 1),
            curve(&|m| m.modes[n].mass_kg / m.liquid_mass_kg),
            Style::Line,
        ));
        heights = heights.with_series(Series::new(
            format!("d{}", n + 1),
            curve(&|m| m.modes[n].height_from_surface_m),
            Style::Line,
        ));
    }
    masses = masses.with_series(Series::new(
        "m₀/m (fixed)",
        curve(&|m| m.fixed_mass_kg / m.liquid_mass_kg),
        Style::Dashed,
    ));
    heights = heights
        .with_series(Series::new(
            "d₀ (fixed, Eq. 26)",
            curve(&|m| m.fixed_height_memo_from_surface_m),
            Style::Dashed,
        ))
        .with_series(Series::new(
            "liquid centre of mass",
            curve(&|m| m.liquid_cg_from_surface_m),
            Style::Markers,
        ));
    vec![("omega", omega), ("masses", masses), ("heights", heights)]
}

/// Writes `plots/{stem}.svg` and `.png` under `dir`.
pub fn write(dir: &Path, figures: &[(&str, Figure)]) -> Result<(), PlotError> {
    let plots = dir.join("plots");
    std::fs::create_dir_all(&plots).map_err(|source| PlotError::Io {
        path: plots.clone(),
        source,
    })?;
    for (stem, figure) in figures {
        write_svg_and_png(figure, &plots.join(format!("{stem}.svg")))?;
    }
    Ok(())
}
