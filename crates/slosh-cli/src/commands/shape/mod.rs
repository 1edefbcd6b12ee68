//! `slosh shape`: any axisymmetric tank by the numerical solver (issue #5), one fill or a sweep, table, JSON or CSV.

pub mod plots;

use std::io::Write;

use serde::Serialize;
use slosh::fluid::{find_fluid, fluid_names};
use slosh::geometry::Fill;
use slosh::numeric::{AxisymmetricSolver, AxisymmetricTank, End, ModelErrors, TankState};
use slosh::units::{Dimension, parse_quantity};
use slosh::{InputError, MechanicalModel};

use crate::args::ShapeArgs;
use crate::input::damping::{self, WallShape};
use crate::input::{CliError, positive, quantity, ranges};

/// One fill of `slosh shape --json`: the model (SI, heights from the free surface, positive up) and its error
/// estimate (absolute, same units).
#[derive(Debug, Serialize)]
struct FillReport {
    tank: String,
    tank_height_m: f64,
    fill_fraction_by_volume: f64,
    model: MechanicalModel,
    error: ModelErrors,
    degree: usize,
    elements: usize,
}

pub fn run(args: &ShapeArgs) -> Result<(), CliError> {
    ranges::modes(
        args.modes,
        ranges::NUMERIC_MAX_MODES,
        "the numerical solver's limit",
    )?;
    if let Some(n) = args.sweep
        && !(2..=ranges::SHAPE_MAX_SWEEP).contains(&n)
    {
        return Err(CliError::input(
            "--sweep",
            n,
            format!(
                "must be between 2 and {} (each fill is one eigenproblem)",
                ranges::SHAPE_MAX_SWEEP
            ),
        ));
    }
    if let Some(out) = &args.out {
        crate::input::output_dir("--out", out)?;
    }
    let tank = build_tank(args)?;
    let density = resolve_density(args)?;
    let accel = quantity("--accel", &args.accel, Dimension::Acceleration)?;
    if accel <= 0.0 {
        return Err(CliError::input(
            "--accel",
            &args.accel,
            "must be positive: the gravity-dominated model needs a settling acceleration",
        ));
    }
    check_bond(args, density, accel, tank.max_radius_m())?;
    let solver =
        AxisymmetricSolver::new(args.modes).map_err(|e| lib("--modes", &args.modes, &e))?;
    let fills: Vec<(Fill, &str, String)> = if let Some(n) = args.sweep {
        (0..n)
            .map(|k| {
                let h = tank.height_m() * (0.02 + 0.96 * k as f64 / (n - 1) as f64);
                (Fill::DepthM(h), "--sweep", n.to_string())
            })
            .collect()
    } else if let Some(text) = &args.fill_height {
        let h = positive("--fill-height", text, Dimension::Length)?;
        vec![(Fill::DepthM(h), "--fill-height", text.clone())]
    } else if let Some(text) = &args.liquid_mass {
        let m = positive("--liquid-mass", text, Dimension::Mass)?;
        vec![(Fill::MassKg(m), "--liquid-mass", text.clone())]
    } else if let Some(text) = &args.liquid_volume {
        let v = positive("--liquid-volume", text, Dimension::Volume)?;
        vec![(Fill::VolumeM3(v), "--liquid-volume", text.clone())]
    } else {
        return Err(CliError::input(
            "--fill-height",
            "",
            "give --fill-height, --liquid-mass, --liquid-volume or --sweep",
        ));
    };
    let capacity = tank.capacity_m3();
    let wall_shape = match (args.tank.as_str(), args.bottom.as_str(), args.top.as_str()) {
        ("sphere", _, _) => WallShape::Sphere,
        ("cylinder", "flat", _) => WallShape::Cylinder,
        _ => WallShape::Other,
    };
    let radius_m = tank.max_radius_m();
    let (damping, mut warnings) = damping::resolve(&args.damping, wall_shape, radius_m)?;
    let fluid = match &args.fluid {
        Some(name) => find_fluid(name).map(|entry| entry.fluid()),
        None => None,
    }
    .unwrap_or_else(|| {
        slosh::fluid::Fluid::new("custom", density, 1.0, None).expect("density checked positive")
    });
    let mut reports = Vec::with_capacity(fills.len());
    for (fill, arg, text) in fills {
        let state = TankState {
            fill,
            accel_m_s2: accel,
            density_kg_m3: density,
        };
        let mut result = solver
            .model(&tank, state)
            .map_err(|e| lib(arg, &text, &e))?;
        physical(&result.model, &result.error).map_err(|why| CliError::input(arg, &text, why))?;
        if !damping.is_none() {
            let fluid_needed = damping.wall.is_some() && fluid.kinematic_viscosity_m2_s.is_none();
            if fluid_needed {
                return Err(CliError::input(
                    "--damping",
                    &args.damping.damping,
                    "needs the liquid's viscosity: give --fluid NAME",
                ));
            }
            for warning in damping::apply_to(&mut result.model, &damping, radius_m, &fluid)? {
                if !warnings.contains(&warning) {
                    warnings.push(warning);
                }
            }
        }
        reports.push(FillReport {
            tank: args.tank.clone(),
            tank_height_m: tank.height_m(),
            fill_fraction_by_volume: tank.volume_m3(result.model.fill_height_m) / capacity,
            model: result.model,
            error: result.error,
            degree: result.degree,
            elements: result.elements,
        });
    }
    if let Some(dir) = &args.out {
        std::fs::create_dir_all(dir)?;
        let mut file = std::io::BufWriter::new(std::fs::File::create(dir.join("shape.csv"))?);
        write_csv(&mut file, &reports, args.modes)?;
        file.flush()?;
        if reports.len() > 1 {
            let models: Vec<MechanicalModel> = reports.iter().map(|r| r.model.clone()).collect();
            let figures = plots::figures(&models, tank.height_m(), tank.max_radius_m(), &args.tank);
            plots::write(dir, &figures).map_err(CliError::Plot)?;
        }
    }
    let mut out = std::io::stdout().lock();
    if args.json {
        if reports.len() == 1 {
            serde_json::to_writer_pretty(&mut out, &reports[0]).map_err(std::io::Error::from)?;
        } else {
            serde_json::to_writer_pretty(&mut out, &reports).map_err(std::io::Error::from)?;
        }
        writeln!(out)?;
    } else {
        writeln!(
            out,
            "{} tank, height {:.4} m, capacity {:.6} m3; numerical solver (degree {}), heights from the free \
             surface, positive up; '±' is the error estimate",
            args.tank,
            tank.height_m(),
            capacity,
            reports[0].degree
        )?;
        write_csv(&mut out, &reports, args.modes)?;
        if !damping.is_none() {
            writeln!(out, "damping: {}", reports[0].model.damping.describe())?;
        }
    }
    for warning in &warnings {
        eprintln!("warning: {warning}");
    }
    Ok(())
}

/// Bo ≤ 10 is refused as by `slosh tank`: capillary forces dominate and the gravity-dominated model does not apply.
/// The surface tension is --surface-tension's, else the fluid's.
fn check_bond(args: &ShapeArgs, density: f64, accel: f64, radius_m: f64) -> Result<(), CliError> {
    let sigma = match (&args.surface_tension, &args.fluid) {
        (Some(text), _) => positive("--surface-tension", text, Dimension::SurfaceTension)?,
        (None, Some(name)) => find_fluid(name)
            .map(|entry| entry.fluid().surface_tension_n_m)
            .ok_or_else(|| {
                CliError::input(
                    "--fluid",
                    name,
                    format!("unknown fluid (known: {})", fluid_names()),
                )
            })?,
        (None, None) => {
            return Err(CliError::input(
                "--surface-tension",
                "",
                "missing: give --fluid NAME or --surface-tension (e.g. 0.072N/m); the Bond number needs it",
            ));
        }
    };
    let bond = slosh::regime::bond_number(density, accel, radius_m, sigma);
    // A NaN Bond number (an overflowed input) is refused with the rest.
    if bond.is_nan() || bond <= slosh::capillary::BOND_REFUSE {
        return Err(CliError::input(
            "--accel",
            &args.accel,
            slosh::capillary::OutsideModel::LowBond(bond).reason(),
        ));
    }
    Ok(())
}

/// The solver's answer as printed must be a model: every number finite, masses zero or more and adding up to the
/// liquid. Where the discretisation cannot resolve a fill (a film far thinner than the tank is wide) it is refused
/// rather than printed.
fn physical(model: &MechanicalModel, error: &ModelErrors) -> Result<(), String> {
    let m = model.liquid_mass_kg;
    let slack = 1e-9 * m;
    let mut numbers = vec![
        m,
        model.fill_height_m,
        model.liquid_cg_from_surface_m,
        model.fixed_mass_kg,
        model.fixed_height_memo_from_surface_m,
        model.fixed_inertia_kg_m2,
        error.fixed_mass_kg,
        error.fixed_height_memo_from_surface_m,
        error.fixed_inertia_kg_m2,
    ];
    for (mode, e) in model.modes.iter().zip(&error.modes) {
        numbers.extend([
            mode.omega_rad_s,
            mode.mass_kg,
            mode.height_from_surface_m,
            mode.wall_wave_per_displacement,
            e.omega_rad_s,
            e.mass_kg,
            e.height_from_surface_m,
            e.wall_wave_per_displacement,
        ]);
    }
    let masses_ok =
        model.fixed_mass_kg >= -slack && model.modes.iter().all(|mode| mode.mass_kg >= -slack);
    let total = model.fixed_mass_kg + model.slosh_mass_kg();
    if numbers.iter().all(|x| x.is_finite()) && masses_ok && (total - m).abs() <= 1e-6 * m {
        return Ok(());
    }
    Err(format!(
        "the numerical solver gives no physical model at this fill (fill height {:e} m: non-finite numbers or \
         negative masses); the fill is too thin for the tank's discretisation",
        model.fill_height_m
    ))
}

fn lib(arg: &str, value: &dyn std::fmt::Display, error: &InputError) -> CliError {
    CliError::input(arg, value, format!("{}: {}", error.field, error.problem))
}

/// One row per fill: the model and, after each quantity, its error estimate.
fn write_csv(out: &mut dyn Write, reports: &[FillReport], n: usize) -> std::io::Result<()> {
    let mut header = vec![
        "fill_height_m".to_string(),
        "fill_fraction".into(),
        "liquid_mass_kg".into(),
        "liquid_cg_from_surface_m".into(),
    ];
    for k in 1..=n {
        for name in ["omega_rad_s", "mass_kg", "height_m", "wall_wave"] {
            header.push(format!("{name}_{k}"));
            header.push(format!("{name}_{k}_error"));
        }
    }
    header.extend(
        [
            "fixed_mass_kg",
            "fixed_mass_kg_error",
            "fixed_height_m",
            "fixed_height_m_error",
            "fixed_inertia_kg_m2",
            "fixed_inertia_kg_m2_error",
        ]
        .map(String::from),
    );
    for k in 1..=n {
        header.push(format!("zeta_{k}"));
        header.push(format!("log_decrement_{k}"));
        header.push(format!("damper_{k}_n_s_m"));
    }
    writeln!(out, "{}", header.join(","))?;
    for r in reports {
        let m = &r.model;
        let mut row = vec![
            m.fill_height_m,
            r.fill_fraction_by_volume,
            m.liquid_mass_kg,
            m.liquid_cg_from_surface_m,
        ];
        for (mode, e) in m.modes.iter().zip(&r.error.modes) {
            row.extend([
                mode.omega_rad_s,
                e.omega_rad_s,
                mode.mass_kg,
                e.mass_kg,
                mode.height_from_surface_m,
                e.height_from_surface_m,
                mode.wall_wave_per_displacement,
                e.wall_wave_per_displacement,
            ]);
        }
        row.extend([
            m.fixed_mass_kg,
            r.error.fixed_mass_kg,
            m.fixed_height_memo_from_surface_m,
            r.error.fixed_height_memo_from_surface_m,
            m.fixed_inertia_kg_m2,
            r.error.fixed_inertia_kg_m2,
        ]);
        for mode in &m.modes {
            row.extend([
                mode.damping_ratio,
                mode.log_decrement(),
                mode.damper_n_s_m(),
            ]);
        }
        let cells: Vec<String> = row.iter().map(|v| format!("{v:.9e}")).collect();
        writeln!(out, "{}", cells.join(","))?;
    }
    Ok(())
}

fn resolve_density(args: &ShapeArgs) -> Result<f64, CliError> {
    if let Some(text) = &args.density {
        return positive("--density", text, Dimension::Density);
    }
    match &args.fluid {
        Some(name) => find_fluid(name)
            .map(|entry| entry.fluid().density_kg_m3)
            .ok_or_else(|| {
                CliError::input(
                    "--fluid",
                    name,
                    format!("unknown fluid (known: {})", fluid_names()),
                )
            }),
        None => Err(CliError::input(
            "--density",
            "",
            "missing: give --fluid NAME or --density",
        )),
    }
}

fn length(arg: &str, text: &Option<String>, default: Option<f64>) -> Result<f64, CliError> {
    match (text, default) {
        (Some(text), _) => {
            let value = quantity(arg, text, Dimension::Length)?;
            if value < 0.0 {
                return Err(CliError::input(arg, text, "must not be negative"));
            }
            Ok(value)
        }
        (None, Some(value)) => Ok(value),
        (None, None) => Err(CliError::input(arg, "", "missing for this --tank")),
    }
}

fn end(arg: &str, text: &str) -> Result<End, CliError> {
    let mut parts = text.split(':');
    let kind = parts.next().unwrap_or_default();
    let mut next_length = |what: &str| -> Result<f64, CliError> {
        let part = parts
            .next()
            .ok_or_else(|| CliError::input(arg, text, format!("needs {what}")))?;
        parse_quantity(part, Dimension::Length).map_err(|e| CliError::input(arg, text, e))
    };
    match kind {
        "flat" => Ok(End::Flat),
        "hemispherical" => Ok(End::Hemispherical),
        "ellipsoidal" => Ok(End::Ellipsoidal {
            depth_m: next_length("a depth, e.g. ellipsoidal:0.3m")?,
        }),
        "torispherical" => Ok(End::Torispherical {
            crown_radius_m: next_length("crown and knuckle radii, e.g. torispherical:1m:0.1m")?,
            knuckle_radius_m: next_length("a knuckle radius, e.g. torispherical:1m:0.1m")?,
        }),
        _ => Err(CliError::input(
            arg,
            text,
            "unknown end (flat, hemispherical, ellipsoidal:DEPTH, torispherical:CROWN:KNUCKLE)",
        )),
    }
}

fn build_tank(args: &ShapeArgs) -> Result<AxisymmetricTank, CliError> {
    let diameter = || length("--diameter", &args.diameter, None);
    let shape = match args.tank.as_str() {
        "sphere" => AxisymmetricTank::sphere(0.5 * diameter()?),
        "capsule" => AxisymmetricTank::capsule(
            0.5 * diameter()?,
            length("--length", &args.length, Some(0.0))?,
        ),
        "cylinder" => AxisymmetricTank::cylinder(
            0.5 * diameter()?,
            length("--length", &args.length, Some(0.0))?,
            end("--bottom", &args.bottom)?,
            end("--top", &args.top)?,
        ),
        "frustum" | "cone" => AxisymmetricTank::frustum(
            0.5 * diameter()?,
            0.5 * length("--top-diameter", &args.top_diameter, None)?,
            length("--length", &args.length, None)?,
        ),
        "contour" => {
            let path = args
                .contour
                .as_ref()
                .ok_or_else(|| CliError::input("--contour", "", "missing for --tank contour"))?;
            let shown = path.display().to_string();
            let text = slosh::numeric::contour::read(path)
                .map_err(|e| CliError::input("--contour", &shown, e))?;
            return slosh::numeric::contour::parse_tank(&text)
                .map_err(|e| CliError::input("--contour", &shown, e));
        }
        _ => {
            return Err(CliError::input(
                "--tank",
                &args.tank,
                "unknown tank (sphere, capsule, cylinder, frustum, cone, contour)",
            ));
        }
    };
    shape.map_err(|e| lib("--tank", &args.tank, &e))
}
