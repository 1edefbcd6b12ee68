//! The flyer: every tank's equivalent mechanical model through every maneuver, in closed form.
//!
//! Per maneuver, at constant thrust F and specific impulse I_sp (c = I_sp g0, g0 = 9.80665 m/s²), from the mass M0
//! at ignition:
//!
//! | quantity | formula |
//! |---|---|
//! | mass flow | ṁ = F / c |
//! | vehicle mass | M(t) = M0 − ṁ t |
//! | velocity increment | ΔV(t) = c ln(M0 / M(t)) (rocket equation) |
//! | acceleration | F / M(t) |
//! | oxidizer / fuel flow | ṁ r/(1+r), ṁ/(1+r) at O/F = r, split among the role's tanks by `draw_fraction` |
//! | tank depth | h = m_tank / (ρ π a²) in the equivalent cylinder (memo Fig. 1) |
//! | model | memo Eqs. (22)–(26) via [`CylinderModes::model_into`] |
//! | Bond number | memo Eq. (1), [`crate::regime`] |
//!
//! These are exact, so nothing is integrated: the output step only chooses where the closed form is sampled, and
//! results at a given time do not depend on it. The end of a burn is solved for, not stepped to:
//! t_end = (M0/ṁ)(1 − e^{−ΔV/c}) for a ΔV, t_end = m_tank/ṁ_tank (first tank dry) for depletion.
//!
//! ## Departures from the memo, and what is not modelled
//! - The memo's program (an IBM 1620 code, §II.E) is not given; this is our reading of what it computed.
//! - Each maneuver starts from the previous one's final mass, less anything jettisoned (memo §II.F: "the spacecraft
//!   mass at retroignition was assumed to be the residual mass at midcourse thrust termination").
//! - A coast (`kind = "coast"`) advances `mission_time_s` by its duration and changes no mass; with no settling
//!   acceleration there is no gravity-dominated model, so its rows (at its start and end only: a cruise of months
//!   sampled at the output step would be millions of rows saying the same thing) are outside the model. Start-up
//!   and shutdown transients, and propellant used by anything but the main engine, are ignored.
//! - Tanks draw at fixed shares; when one tank of a role runs dry, the others do not take over its share. A
//!   `depleted` end stops at the first dry tank.
//!
//! ## Outside the model
//! A row has no model ([`RowStatus::Outside`], with the reason of [`crate::capillary::OutsideModel`]) when the tank
//! is dry, when the thrust acceleration gives a Bond number at or below [`crate::capillary::BOND_REFUSE`] (a
//! low-thrust burn: capillary forces dominate), and throughout a coast. Such rows carry the vehicle's and the
//! tank's state (mass, liquid, depth, Bond number) but no frequency, mass or height of a model, so no consumer can
//! mistake them for a zero-frequency spring. The summary's ω₁ and ζ₁ are over the rows inside the model, and each
//! tank's intervals outside it are listed ([`TankSummary::outside_model`]).

use crate::analytic::{CylinderModes, CylinderState};
use crate::capillary::{OutsideModel, check_gravity_dominated};
use crate::model::{MechanicalModel, Producer};
use crate::regime::{Regime, bond_number};
use crate::units::STANDARD_GRAVITY_M_S2;

use super::MissionError;
use super::config::{Burn, EndCondition, ManeuverKind, Mission, Role};
pub use super::outside::OutsideInterval;

use serde::Serialize;

/// The most rows one maneuver may produce (each holds a whole model, a few hundred bytes): a bound on memory, far
/// above the 0.01-s voyager flight's 100,000 or so.
pub const MAX_ROWS_PER_MANEUVER: usize = 20_000_000;

/// The longest burn flown, s (about three years): beyond it the thrust is far too small for the vehicle.
pub const MAX_BURN_S: f64 = 1e8;

/// How to fly.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct FlyOptions {
    /// Number of lateral slosh modes N in each model.
    pub n_modes: usize,
    /// Output step, s: rows at t = 0, step, 2 step, … and at the exact end of each burn.
    pub step_s: f64,
}

impl Default for FlyOptions {
    fn default() -> Self {
        Self {
            n_modes: 3,
            step_s: 1.0,
        }
    }
}

/// One tank at one output time.
#[derive(Debug, Clone, PartialEq)]
pub struct TimelineRow {
    /// Index into [`Mission::maneuvers`].
    pub maneuver: usize,
    /// Time from this maneuver's ignition, s.
    pub t_s: f64,
    /// Sum of the earlier burns' and coasts' durations plus `t_s`, s.
    pub mission_time_s: f64,
    /// Velocity increment of this maneuver so far, m/s.
    pub dv_m_s: f64,
    pub vehicle_mass_kg: f64,
    /// Thrust acceleration F/M, m/s².
    pub accel_m_s2: f64,
    /// Index into [`Mission::tanks`].
    pub tank: usize,
    pub liquid_mass_kg: f64,
    /// Free-surface height above the tank's lowest point, m: the liquid depth in the equivalent cylinder, or the
    /// fill height in a tank flown on its true shape.
    pub depth_m: f64,
    /// Memo Eq. (1), on the tank radius (0 in a coast).
    pub bond_number: f64,
    /// The tank's model, or why there is none; read it with [`TimelineRow::model`].
    pub status: RowStatus,
}

/// A row's model, or why there is none (see the module notes).
#[derive(Debug, Clone, PartialEq)]
pub enum RowStatus {
    Model(MechanicalModel),
    Outside(OutsideModel),
}

impl TimelineRow {
    /// The equivalent mechanical model, `None` when the row is outside the model.
    pub fn model(&self) -> Option<&MechanicalModel> {
        match &self.status {
            RowStatus::Model(model) => Some(model),
            RowStatus::Outside(_) => None,
        }
    }

    /// Why the row has no model, `None` when it has one.
    pub fn outside(&self) -> Option<OutsideModel> {
        match self.status {
            RowStatus::Model(_) => None,
            RowStatus::Outside(why) => Some(why),
        }
    }
}

/// ω₁ of one tank over one maneuver: start, end, minimum and maximum with their times from ignition.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Omega1Extremes {
    pub start_rad_s: f64,
    pub start_t_s: f64,
    pub end_rad_s: f64,
    pub end_t_s: f64,
    pub min_rad_s: f64,
    pub min_t_s: f64,
    pub max_rad_s: f64,
    pub max_t_s: f64,
}

/// One tank over one maneuver.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct TankSummary {
    pub tank: String,
    pub role: Role,
    pub start_liquid_mass_kg: f64,
    pub end_liquid_mass_kg: f64,
    /// ζ₁ at the first and last rows inside the model (0 without a damping estimate); `None` if no row is.
    pub zeta_1_start: Option<f64>,
    pub zeta_1_end: Option<f64>,
    /// Over the rows inside the model (start and end are the first and last of them); `None` if no row is.
    pub omega_1: Option<Omega1Extremes>,
    /// The intervals, in time from ignition, where the tank is outside the model.
    pub outside_model: Vec<OutsideInterval>,
}

/// One maneuver.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct ManeuverSummary {
    pub name: String,
    /// `"burn"` or `"coast"`.
    pub kind: &'static str,
    /// `None` for a coast.
    pub engine: Option<String>,
    /// 0 for a coast.
    pub thrust_n: f64,
    /// 0 for a coast.
    pub burn_time_s: f64,
    /// The burn time, or the coast's duration, s.
    pub duration_s: f64,
    pub delta_v_m_s: f64,
    pub start_mission_time_s: f64,
    /// Mass at ignition (after any `jettison_before`), kg.
    pub start_mass_kg: f64,
    /// Mass at cut-off (before any `jettison_after`), kg.
    pub end_mass_kg: f64,
    pub propellant_used_kg: f64,
    pub tanks: Vec<TankSummary>,
    pub warnings: Vec<String>,
}

/// Everything a flight produces.
#[derive(Debug, Clone, PartialEq)]
pub struct Timeline {
    /// Ordered by maneuver, then time, then tank.
    pub rows: Vec<TimelineRow>,
    pub maneuvers: Vec<ManeuverSummary>,
    /// Every warning of every maneuver.
    pub warnings: Vec<String>,
    pub n_modes: usize,
    pub step_s: f64,
    /// Per tank: the interpolation error bound of its true-shape fill table, `None` on the analytic path.
    pub shape_tables: Vec<Option<crate::numeric::TableError>>,
}

/// ω₁ = [g λ₁ tanh(λ₁ h)]^{1/2}, memo Eq. (11), for the extreme search.
fn omega_1(xi_1: f64, radius_m: f64, depth_m: f64, accel_m_s2: f64) -> f64 {
    let lambda = xi_1 / radius_m;
    (accel_m_s2 * lambda * (lambda * depth_m).tanh()).sqrt()
}

/// Flies every maneuver of `mission` in order.
pub fn fly(mission: &Mission, options: &FlyOptions) -> Result<Timeline, MissionError> {
    let step = options.step_s;
    if !(step.is_finite() && step > 0.0) {
        return Err(MissionError::Option {
            option: "step_s",
            problem: format!("{step} must be a positive time"),
        });
    }
    let modes = CylinderModes::new(options.n_modes).map_err(|e| MissionError::Option {
        option: "n_modes",
        problem: e.problem.to_string(),
    })?;
    let xi_1 = modes.xi()[0];
    let cylinders: Vec<_> = mission
        .tanks
        .iter()
        .map(|t| t.shape.equivalent_cylinder())
        .collect();
    let shapes = super::true_shape::tables(mission, options.n_modes)?;
    let mut liquid_kg: Vec<f64> = mission.tanks.iter().map(|t| t.load_kg).collect();
    let mut attached = vec![true; mission.mass_items.len()];
    let mut mission_time_s = 0.0;
    let mut model = MechanicalModel {
        producer: Producer::AnalyticCylinder,
        liquid_mass_kg: 0.0,
        accel_m_s2: 0.0,
        fill_height_m: 0.0,
        liquid_cg_from_surface_m: 0.0,
        modes: Vec::with_capacity(options.n_modes),
        fixed_mass_kg: 0.0,
        fixed_height_memo_from_surface_m: 0.0,
        damping: Default::default(),
        fixed_inertia_kg_m2: 0.0,
    };
    let mut timeline = Timeline {
        rows: Vec::new(),
        maneuvers: Vec::new(),
        warnings: Vec::new(),
        n_modes: options.n_modes,
        step_s: step,
        shape_tables: super::true_shape::errors(&shapes),
    };

    for (k, maneuver) in mission.maneuvers.iter().enumerate() {
        for &item in &maneuver.jettison_before {
            attached[item] = false;
        }
        let dry_kg: f64 = mission
            .mass_items
            .iter()
            .zip(&attached)
            .filter(|(_, on)| **on)
            .map(|(item, _)| item.mass_kg)
            .sum();
        let start_liquid = liquid_kg.clone();
        let m0 = dry_kg + liquid_kg.iter().sum::<f64>();
        let burn: &Burn = match &maneuver.kind {
            ManeuverKind::Burn(burn) => burn,
            ManeuverKind::Coast(coast) => {
                let coast = super::outside::Coasting {
                    mission,
                    maneuver: k,
                    duration_s: coast.duration_s,
                    mission_time_s,
                    vehicle_mass_kg: m0,
                    liquid_kg: &liquid_kg,
                    cylinders: &cylinders,
                    shapes: &shapes,
                };
                timeline.maneuvers.push(coast.fly(&mut timeline.rows)?);
                mission_time_s += coast.duration_s;
                for &item in &maneuver.jettison_after {
                    attached[item] = false;
                }
                continue;
            }
        };
        let fail = |problem: String| MissionError::At {
            file: mission.source.clone(),
            line: burn.end_location.line,
            column: burn.end_location.column,
            field: format!("maneuver '{}'", maneuver.name),
            problem,
        };
        let engine = &mission.engines[burn.engine];
        let thrust = burn.thrust_n;
        let c = engine.isp_s * STANDARD_GRAVITY_M_S2;
        let mdot = thrust / c;
        let rates: Vec<f64> = mission
            .tanks
            .iter()
            .map(|tank| mdot * tank.role.flow_share(engine.mixture_ratio) * tank.draw_fraction)
            .collect();
        let (dry_tank, t_exhaust) = rates
            .iter()
            .zip(&liquid_kg)
            .enumerate()
            .filter(|(_, (rate, _))| **rate > 0.0)
            .map(|(i, (rate, m))| (i, m / rate))
            .fold((usize::MAX, f64::INFINITY), |best, (i, t)| {
                if t < best.1 { (i, t) } else { best }
            });
        let dv_at = |t: f64| -c * (-mdot * t / m0).ln_1p();
        let t_end = match burn.end {
            EndCondition::DeltaV { delta_v_m_s } => (m0 / mdot) * -(-delta_v_m_s / c).exp_m1(),
            EndCondition::BurnTime { burn_time_s } => burn_time_s,
            EndCondition::Depleted => t_exhaust,
        };
        // A relative allowance of 1e-12 accepts an end condition that uses exactly the whole load.
        if t_end > t_exhaust * (1.0 + 1e-12) || t_exhaust <= 0.0 {
            let left = match burn.end {
                EndCondition::DeltaV { delta_v_m_s } => {
                    format!("{:.1} m/s of delta-v left", delta_v_m_s - dv_at(t_exhaust))
                }
                EndCondition::BurnTime { burn_time_s } => {
                    format!("{:.1} s of burn time left", burn_time_s - t_exhaust)
                }
                EndCondition::Depleted => "nothing to burn".to_string(),
            };
            return Err(fail(format!(
                "propellant exhausted at t = {t_exhaust:.1} s with {left} (tank '{}' ran dry)",
                mission.tanks[dry_tank].name
            )));
        }
        let t_end = t_end.min(t_exhaust);
        if !(t_end.is_finite() && m0 - mdot * t_end > 0.0) {
            return Err(fail(format!("burn time {t_end} s leaves no vehicle mass")));
        }

        // A burn this long is a thrust far too small for the vehicle, not a step too fine: blame the maneuver.
        if t_end > MAX_BURN_S {
            return Err(fail(format!(
                "the burn lasts {t_end:.3e} s at {thrust:.4e} N, more than {MAX_BURN_S:e} s (three years): the \
                 thrust is too small for this vehicle or the end condition too large"
            )));
        }
        let n_tanks = mission.tanks.len();
        let n_times = t_end / step;
        if n_times * n_tanks as f64 > MAX_ROWS_PER_MANEUVER as f64 {
            return Err(MissionError::Option {
                option: "step_s",
                problem: format!(
                    "{step} s gives {n_times:.3e} output times x {n_tanks} tanks for maneuver '{}' \
                     ({t_end:.4e} s); at most {MAX_ROWS_PER_MANEUVER} rows per maneuver: give a longer step",
                    maneuver.name
                ),
            });
        }
        let mut warnings: Vec<String> = Vec::new();
        let mut warned = vec![false; n_tanks];
        let mut warned_outside = vec![false; n_tanks];
        // Per tank, the indices in `timeline.rows` of its first and last rows inside the model.
        let mut first_inside: Vec<Option<usize>> = vec![None; n_tanks];
        let mut last_inside: Vec<Option<usize>> = vec![None; n_tanks];
        let mut damping_warned: Vec<String> = Vec::new();
        // Sampled extremes of ω₁ per tank: (min, t_min, max, t_max).
        let mut extremes = vec![(f64::INFINITY, 0.0, f64::NEG_INFINITY, 0.0); n_tanks];
        let first_row = timeline.rows.len();
        let expected_times = n_times as usize + 2;
        timeline
            .rows
            .reserve(expected_times.saturating_mul(n_tanks));

        let mut emit = |t: f64, rows: &mut Vec<TimelineRow>| -> Result<(), MissionError> {
            let mass = m0 - mdot * t;
            let accel = thrust / mass;
            let dv = dv_at(t);
            for (i, tank) in mission.tanks.iter().enumerate() {
                let cylinder = &cylinders[i];
                let mut m = liquid_kg[i] - rates[i] * t;
                if m <= 1e-12 * tank.load_kg {
                    m = 0.0;
                }
                let rho = tank.fluid.density_kg_m3;
                let mut depth = m / (rho * cylinder.area_m2());
                if let (Some(shape), true) = (&shapes[i], m > 0.0) {
                    depth = shape
                        .height_m(m / rho)
                        .map_err(|e| fail(format!("tank '{}': {}", tank.name, e.problem)))?;
                }
                let bond = bond_number(
                    rho,
                    accel,
                    cylinder.radius_m,
                    tank.fluid.surface_tension_n_m,
                );
                let sigma = tank.fluid.surface_tension_n_m;
                // A flat cylinder filled to its top has no free surface (a true shape is never flown full).
                let full = shapes[i].is_none() && depth >= cylinder.length_m() * (1.0 - 1e-9);
                let outside =
                    check_gravity_dominated(rho, accel, cylinder.radius_m, sigma, m / rho)
                        .and_then(|bo| {
                            if full {
                                Err(OutsideModel::Full)
                            } else {
                                Ok(bo)
                            }
                        });
                if let Err(why) = outside {
                    if !warned_outside[i] {
                        warned_outside[i] = true;
                        warnings.push(match why {
                            OutsideModel::Dry => format!(
                                "maneuver '{}', tank '{}': dry at t = {t:.3} s; outside the model from here",
                                maneuver.name, tank.name
                            ),
                            _ => format!(
                                "maneuver '{}', tank '{}', t = {t:.3} s: outside the model: {}",
                                maneuver.name,
                                tank.name,
                                why.reason()
                            ),
                        });
                    }
                    rows.push(TimelineRow {
                        maneuver: k,
                        t_s: t,
                        mission_time_s: mission_time_s + t,
                        dv_m_s: dv,
                        vehicle_mass_kg: mass,
                        accel_m_s2: accel,
                        tank: i,
                        liquid_mass_kg: m,
                        depth_m: depth,
                        bond_number: bond,
                        status: RowStatus::Outside(why),
                    });
                    continue;
                }
                if let Some(shape) = &shapes[i] {
                    model = shape
                        .model(depth, accel, rho)
                        .map_err(|e| fail(format!("tank '{}': {e}", tank.name)))?;
                } else {
                    let state = CylinderState {
                        radius_m: cylinder.radius_m,
                        depth_m: depth,
                        accel_m_s2: accel,
                        density_kg_m3: rho,
                    };
                    modes
                        .model_into(state, &mut model)
                        .map_err(|e| fail(e.to_string()))?;
                }
                // The baffles' depth below the surface follows the draining liquid: `apply` takes it from this
                // instant's fill height.
                if !tank.damping.is_none() {
                    let damping_warnings = crate::damping::apply(
                        &mut model,
                        &tank.damping,
                        crate::damping::DampingTank {
                            radius_m: cylinder.radius_m,
                            kinematic_viscosity_m2_s: tank
                                .fluid
                                .kinematic_viscosity_m2_s
                                .unwrap_or(f64::NAN),
                        },
                    )
                    .map_err(|e| fail(format!("tank '{}': {e}", tank.name)))?;
                    for warning in damping_warnings {
                        let text = format!("tank '{}': {warning}", tank.name);
                        if !damping_warned.contains(&text) {
                            damping_warned.push(text);
                        }
                    }
                }
                if !warned[i]
                    && let Some(text) = Regime::of_bond_number(bond).warning(bond)
                {
                    warned[i] = true;
                    warnings.push(format!(
                        "maneuver '{}', tank '{}', t = {t:.3} s: {text}",
                        maneuver.name, tank.name
                    ));
                }
                let omega = model.modes[0].omega_rad_s;
                let e = &mut extremes[i];
                if omega < e.0 {
                    (e.0, e.1) = (omega, t);
                }
                if omega > e.2 {
                    (e.2, e.3) = (omega, t);
                }
                first_inside[i].get_or_insert(rows.len());
                last_inside[i] = Some(rows.len());
                rows.push(TimelineRow {
                    maneuver: k,
                    t_s: t,
                    mission_time_s: mission_time_s + t,
                    dv_m_s: dv,
                    vehicle_mass_kg: mass,
                    accel_m_s2: accel,
                    tank: i,
                    liquid_mass_kg: m,
                    depth_m: depth,
                    bond_number: bond,
                    status: RowStatus::Model(model.clone()),
                });
            }
            Ok(())
        };
        let mut j = 0usize;
        loop {
            let t = j as f64 * step;
            // A sample within a billionth of a step of the end is the end itself.
            if t >= t_end - 1e-9 * step {
                break;
            }
            emit(t, &mut timeline.rows)?;
            j += 1;
        }
        emit(t_end, &mut timeline.rows)?;
        warnings.extend(
            damping_warned
                .into_iter()
                .map(|w| format!("maneuver '{}', {w}", maneuver.name)),
        );

        // Refine interior extremes of ω₁ on the closed form, between the sampled extreme's neighbours, so the
        // reported extremes and their times do not depend on the step.
        let omega_at = |i: usize, t: f64| {
            let m = (start_liquid[i] - rates[i] * t).max(0.0);
            let rho = mission.tanks[i].fluid.density_kg_m3;
            let accel = thrust / (m0 - mdot * t);
            let tank = &mission.tanks[i];
            let (radius, sigma) = (cylinders[i].radius_m, tank.fluid.surface_tension_n_m);
            if check_gravity_dominated(rho, accel, radius, sigma, m / rho).is_err() {
                return f64::NAN;
            }
            if let Some(shape) = &shapes[i] {
                // Within the sampled range, so inside the table; NaN never wins a comparison.
                return shape
                    .height_m(m / rho)
                    .ok()
                    .and_then(|h| shape.model(h, accel, rho).ok())
                    .map_or(f64::NAN, |model| model.modes[0].omega_rad_s);
            }
            let depth = m / (rho * cylinders[i].area_m2());
            omega_1(xi_1, cylinders[i].radius_m, depth, accel)
        };
        let rows = &timeline.rows[first_row..];
        let mut tanks = Vec::with_capacity(n_tanks);
        for (i, tank) in mission.tanks.iter().enumerate() {
            let start = &rows[i];
            let end = &rows[rows.len() - n_tanks + i];
            let inside = first_inside[i]
                .zip(last_inside[i])
                .map(|(first, last)| (&timeline.rows[first], &timeline.rows[last]));
            let (omega_1, zeta_1_start, zeta_1_end) = match inside {
                None => (None, None, None),
                Some((first, last)) => {
                    let (t_first, t_last) = (first.t_s, last.t_s);
                    let (first_model, last_model) = (
                        first.model().expect("a row inside the model"),
                        last.model().expect("a row inside the model"),
                    );
                    let (mut min, mut t_min, mut max, mut t_max) = extremes[i];
                    // Keep the sampled value if the search (on a bracket that holds it) finds nothing better.
                    if t_min > t_first && t_min < t_last {
                        let bracket = ((t_min - step).max(t_first), (t_min + step).min(t_last));
                        let (t, value) = golden(|t| omega_at(i, t), bracket.0, bracket.1, false);
                        if value <= min {
                            (t_min, min) = (t, value);
                        }
                    }
                    if t_max > t_first && t_max < t_last {
                        let bracket = ((t_max - step).max(t_first), (t_max + step).min(t_last));
                        let (t, value) = golden(|t| omega_at(i, t), bracket.0, bracket.1, true);
                        if value >= max {
                            (t_max, max) = (t, value);
                        }
                    }
                    (
                        Some(Omega1Extremes {
                            start_rad_s: first_model.modes[0].omega_rad_s,
                            start_t_s: t_first,
                            end_rad_s: last_model.modes[0].omega_rad_s,
                            end_t_s: t_last,
                            min_rad_s: min,
                            min_t_s: t_min,
                            max_rad_s: max,
                            max_t_s: t_max,
                        }),
                        Some(first_model.modes[0].damping_ratio),
                        Some(last_model.modes[0].damping_ratio),
                    )
                }
            };
            tanks.push(TankSummary {
                tank: tank.name.clone(),
                role: tank.role,
                start_liquid_mass_kg: start.liquid_mass_kg,
                end_liquid_mass_kg: end.liquid_mass_kg,
                zeta_1_start,
                zeta_1_end,
                omega_1,
                outside_model: super::outside::intervals(rows.iter().filter(|r| r.tank == i)),
            });
        }
        for (i, m) in liquid_kg.iter_mut().enumerate() {
            *m = (*m - rates[i] * t_end).max(0.0);
            if *m <= 1e-12 * mission.tanks[i].load_kg {
                *m = 0.0;
            }
        }
        let end_mass = m0 - mdot * t_end;
        timeline.warnings.extend(warnings.iter().cloned());
        timeline.maneuvers.push(ManeuverSummary {
            name: maneuver.name.clone(),
            kind: "burn",
            engine: Some(engine.name.clone()),
            thrust_n: thrust,
            burn_time_s: t_end,
            duration_s: t_end,
            delta_v_m_s: dv_at(t_end),
            start_mission_time_s: mission_time_s,
            start_mass_kg: m0,
            end_mass_kg: end_mass,
            propellant_used_kg: mdot * t_end,
            tanks,
            warnings,
        });
        mission_time_s += t_end;
        for &item in &maneuver.jettison_after {
            attached[item] = false;
        }
    }
    Ok(timeline)
}

/// Golden-section search for the minimum (or maximum) of a unimodal `f` on [a, b]; returns (t, f(t)).
fn golden(f: impl Fn(f64) -> f64, mut a: f64, mut b: f64, maximum: bool) -> (f64, f64) {
    let sign = if maximum { -1.0 } else { 1.0 };
    let g = |t: f64| sign * f(t);
    let ratio = 0.5 * (5f64.sqrt() - 1.0);
    let mut c = b - ratio * (b - a);
    let mut d = a + ratio * (b - a);
    let (mut fc, mut fd) = (g(c), g(d));
    // 1e-10 s is far below any output step; 200 iterations bound the loop whatever the interval.
    for _ in 0..200 {
        if b - a <= 1e-10 * (1.0 + b.abs()) {
            break;
        }
        if fc < fd {
            (b, d, fd) = (d, c, fc);
            c = b - ratio * (b - a);
            fc = g(c);
        } else {
            (a, c, fc) = (c, d, fd);
            d = a + ratio * (b - a);
            fd = g(d);
        }
    }
    let t = 0.5 * (a + b);
    (t, f(t))
}
