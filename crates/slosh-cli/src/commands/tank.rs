//! `slosh tank`: one cylindrical tank at one instant, as a table or one JSON object.

use std::io::Write;

use serde::Serialize;
use slosh::analytic::{CylinderModes, FamilyMode, family_frequencies};
use slosh::export::ModelRecord;
use slosh::fluid::{Fluid, builtin_fluids};
use slosh::regime::{Regime, bond_number};

use crate::args::TankArgs;
use crate::input::CliError;
use crate::input::tank::{ResolvedTank, apply_damping, resolve};
use slosh::capillary::frequency_ratio;

/// What `slosh tank --json` prints. The schema is documented in README.md ("`slosh tank --json`").
#[derive(Debug, Serialize)]
struct TankReport {
    inputs: Inputs,
    #[serde(flatten)]
    model: ModelRecord,
    depth_over_radius: f64,
    bond_number: f64,
    regime: Regime,
    /// Flat-interface capillary–gravity ω_n = ω_n,g √(1 + ξ_n²/Bo) (crates/slosh/src/capillary.rs), beside the
    /// gravity ω_n of `modes`.
    capillary_gravity_omega_rad_s: Vec<f64>,
    families: Vec<Family>,
    conventions: Conventions,
    warnings: Vec<String>,
}

#[derive(Debug, Serialize)]
struct Inputs {
    tank_radius_m: f64,
    depth_m: f64,
    accel_m_s2: f64,
    n_modes: usize,
    fluid: Fluid,
}

#[derive(Debug, Serialize)]
struct Family {
    m: u32,
    modes: Vec<FamilyMode>,
}

#[derive(Debug, Serialize)]
struct Conventions {
    height_m: &'static str,
    height_above_bottom_m: &'static str,
    height_above_cg_m: &'static str,
    fixed_height_m: &'static str,
    fixed_height_cg_preserving_m: &'static str,
    fixed_inertia_kg_m2: &'static str,
    moment_reference: &'static str,
}

const CONVENTIONS: Conventions = Conventions {
    height_m: "from the undisturbed free surface, positive up towards the free surface (TM 33-306 Fig. A-3); masses sit at negative heights",
    height_above_bottom_m: "from the flat tank bottom, positive up",
    height_above_cg_m: "from the liquid centre of mass, positive up (SP-106 / Dodge convention)",
    fixed_height_m: "memo Eq. (26): makes the N-mode moment transfer function equal the fluid series truncated at N",
    fixed_height_cg_preserving_m: "keeps the model's centre of mass at the liquid's (SP-106 / Dodge l0); equals Eq. (26) as N grows",
    fixed_inertia_kg_m2: "I0 = I - sum m_n l_n^2 - m0 l0^2, the fixed mass's own inertia about its point l0, I the liquid's frozen-surface (Stokes-Zhukovsky) pitch inertia, l0 the CG-preserving height",
    moment_reference: "moments about the centre of the undisturbed free surface (TM 33-306 Fig. A-3)",
};

pub fn run(args: &TankArgs) -> Result<(), CliError> {
    let report = build(args)?;
    let mut out = std::io::stdout().lock();
    if args.json {
        serde_json::to_writer_pretty(&mut out, &report).map_err(std::io::Error::from)?;
        writeln!(out)?;
    } else {
        print_table(&mut out, &report)?;
    }
    Ok(())
}

fn build(args: &TankArgs) -> Result<TankReport, CliError> {
    let ResolvedTank {
        state,
        fluid,
        n_modes,
        fill_arg,
        fill_text,
        ..
    } = resolve(&args.tank)?;
    let (radius_m, depth_m, accel_m_s2) = (state.radius_m, state.depth_m, state.accel_m_s2);
    let modes = CylinderModes::new(n_modes)
        .map_err(|e| CliError::from_library("--modes", &n_modes.to_string(), &e))?;
    let mut model = modes
        .model(state)
        .map_err(|e| CliError::input(fill_arg, &fill_text, e))?;
    let resolved = ResolvedTank {
        state,
        true_shape: false,
        fluid,
        n_modes,
        fill_arg,
        fill_text,
    };
    let damping_warnings = apply_damping(&args.tank.damping, &resolved, &mut model)?;
    let fluid = resolved.fluid;
    let families = args
        .families
        .iter()
        .map(|&m| {
            family_frequencies(m, n_modes, state)
                .map(|modes| Family { m, modes })
                .map_err(|e| CliError::from_library("--families", &m.to_string(), &e))
        })
        .collect::<Result<Vec<_>, _>>()?;

    let bond = bond_number(
        fluid.density_kg_m3,
        accel_m_s2,
        radius_m,
        fluid.surface_tension_n_m,
    );
    let regime = Regime::of_bond_number(bond);
    let record = ModelRecord::new(&model);
    let capillary_gravity_omega_rad_s = model
        .modes
        .iter()
        .map(|mode| mode.omega_rad_s * frequency_ratio(mode.xi.unwrap_or(f64::NAN), bond))
        .collect();
    let mut warnings: Vec<String> = regime.warning(bond).into_iter().collect();
    warnings.extend(damping_warnings);
    for (name, height) in [
        (
            "fixed_height_m (Eq. 26)",
            record.fixed_height_above_bottom_m,
        ),
        (
            "fixed_height_cg_preserving_m",
            record.fixed_height_cg_preserving_above_bottom_m,
        ),
    ] {
        if !(0.0..=depth_m).contains(&height) {
            warnings.push(format!(
                "{name} lies {height:.4} m above the bottom, outside the liquid (depth {depth_m:.4} m): with N = {} \
                 modes the small fixed mass carries the residual moment; more modes move it inside",
                n_modes
            ));
        }
    }
    Ok(TankReport {
        inputs: Inputs {
            tank_radius_m: radius_m,
            depth_m,
            accel_m_s2,
            n_modes,
            fluid,
        },
        model: record,
        depth_over_radius: depth_m / radius_m,
        bond_number: bond,
        regime,
        capillary_gravity_omega_rad_s,
        families,
        conventions: CONVENTIONS,
        warnings,
    })
}

fn print_table(out: &mut impl Write, report: &TankReport) -> std::io::Result<()> {
    let inputs = &report.inputs;
    let model = &report.model;
    writeln!(
        out,
        "Flat-bottomed cylinder, TM 33-306 Eqs. (22)-(26), {} lateral modes",
        inputs.n_modes
    )?;
    writeln!(
        out,
        "  radius {:.4} m   depth {:.4} m (h/a {:.4})   accel {:.5} m/s2 ({:.5} g)",
        inputs.tank_radius_m,
        inputs.depth_m,
        report.depth_over_radius,
        inputs.accel_m_s2,
        inputs.accel_m_s2 / slosh::units::STANDARD_GRAVITY_M_S2
    )?;
    writeln!(
        out,
        "  fluid {} ({:.2} kg/m3, {:.4} N/m)   liquid mass {:.3} kg   Bond number {:.3e} ({})",
        inputs.fluid.name,
        inputs.fluid.density_kg_m3,
        inputs.fluid.surface_tension_n_m,
        model.total_mass_kg,
        report.bond_number,
        report.regime.label()
    )?;
    writeln!(out)?;
    writeln!(
        out,
        "Heights in metres, positive up: 'surface' from the undisturbed free surface (memo), 'bottom' above"
    )?;
    writeln!(
        out,
        "the tank bottom, 'cg' above the liquid centre of mass (SP-106 / Dodge)."
    )?;
    writeln!(out)?;
    writeln!(
        out,
        "{:>4} {:>10} {:>11} {:>9} {:>12} {:>9} {:>10} {:>10} {:>10} {:>12} {:>10} {:>12}",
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
        "hinge bottom"
    )?;
    for mode in &model.modes {
        writeln!(
            out,
            "{:>4} {:>10.6} {:>11.5} {:>9.5} {:>12.4} {:>9.5} {:>10.5} {:>10.5} {:>10.5} {:>12.4} {:>10.5} {:>12.5}",
            mode.n,
            mode.xi.unwrap_or(f64::NAN),
            mode.omega_rad_s,
            mode.freq_hz,
            mode.mass_kg,
            mode.mass_fraction,
            mode.height_m,
            mode.height_above_bottom_m,
            mode.height_above_cg_m,
            mode.spring_n_m,
            mode.pendulum_length_m,
            mode.hinge_height_above_bottom_m
        )?;
    }
    writeln!(out)?;
    writeln!(
        out,
        "{:>4} {:>14} {:>17} {:>12} {:>12} {:>12}",
        "n", "omega g rad/s", "omega cap-g rad/s", "zeta", "log decr", "c N s/m"
    )?;
    for (mode, cap) in model
        .modes
        .iter()
        .zip(&report.capillary_gravity_omega_rad_s)
    {
        writeln!(
            out,
            "{:>4} {:>14.5} {:>17.5} {:>12.4e} {:>12.4e} {:>12.4e}",
            mode.n,
            mode.omega_rad_s,
            cap,
            mode.damping_ratio,
            mode.log_decrement,
            mode.damper_n_s_m
        )?;
    }
    writeln!(out, "damping: {}", describe_damping(&model.damping))?;
    writeln!(out)?;
    writeln!(
        out,
        "fixed mass {:.4} kg ({:.5} of m); slosh mass {:.4} kg",
        model.fixed_mass_kg, model.fixed_mass_fraction, model.slosh_mass_kg
    )?;
    writeln!(
        out,
        "fixed height, memo Eq. (26):        surface {:>10.5}  bottom {:>10.5}  cg {:>10.5}",
        model.fixed_height_m, model.fixed_height_above_bottom_m, model.fixed_height_above_cg_m
    )?;
    writeln!(
        out,
        "fixed height, CG-preserving (l0):   surface {:>10.5}  bottom {:>10.5}  cg {:>10.5}",
        model.fixed_height_cg_preserving_m,
        model.fixed_height_cg_preserving_above_bottom_m,
        model.fixed_height_cg_preserving_above_cg_m
    )?;
    writeln!(
        out,
        "fixed-mass pitch inertia I0 (about its own point l0): {:.6e} kg m^2",
        model.fixed_inertia_kg_m2
    )?;
    for family in &report.families {
        writeln!(out)?;
        writeln!(
            out,
            "family m = {} (Eq. 11, zeros of J{}'):",
            family.m, family.m
        )?;
        for mode in &family.modes {
            writeln!(
                out,
                "{:>4} xi {:>12.6}  omega {:>10.5} rad/s  {:>9.5} Hz",
                mode.n, mode.xi, mode.omega_rad_s, mode.freq_hz
            )?;
        }
    }
    for warning in &report.warnings {
        writeln!(out, "warning: {warning}")?;
    }
    Ok(())
}

fn describe_damping(source: &slosh::model::DampingSource) -> String {
    source.describe()
}

/// `slosh fluids`: the built-in table.
pub fn list_fluids() -> Result<(), CliError> {
    let mut out = std::io::stdout().lock();
    writeln!(
        out,
        "{:<16} {:>8} {:>12} {:>10} {:>14}  description; source",
        "name", "T K", "rho kg/m3", "sigma N/m", "nu m2/s"
    )?;
    for entry in builtin_fluids() {
        writeln!(
            out,
            "{:<16} {:>8.2} {:>12.3} {:>10.5} {:>14.4e}  {}; {}",
            entry.name,
            entry.temperature_k,
            entry.density_kg_m3,
            entry.surface_tension_n_m,
            entry.kinematic_viscosity_m2_s,
            entry.description,
            entry.source
        )?;
    }
    Ok(())
}
