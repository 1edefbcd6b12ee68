//! Parameters for the Basilisk astrodynamics framework (AVS Lab, `bsk` on PyPI): per tank and per output time of a
//! flown mission, the `LinearSpringMassDamper` and `SphericalPendulum` state effectors of every lateral slosh mode,
//! the fixed (non-sloshing) mass for the tank's `FuelTank`, and the vehicle's dry mass items, all in Basilisk's body
//! frame B.
//!
//! ## Frame and units
//! B is the mission file's body frame (`docs/mission-file.md`): z_B along the thrust acceleration (the tanks' "up"),
//! x_B lateral in the pitch plane, y_B = z_B × x_B. Basilisk's `r_PB_B`, `d` and `pHat_*` are in B. Every number is
//! SI: kg, m, N/m, N·s/m, rad/s. A point of a tank's model at height h above the tank bottom lies at
//! `bottom_position_b_m + h ẑ_B` (the tank axis is parallel to z_B).
//!
//! ## Formulas
//! - spring k_n = m_n ω_n² (memo, after Eq. A-128), damper c_n = 2 ζ_n m_n ω_n (the viscous damper of a linear
//!   oscillator of damping ratio ζ_n: m ẍ + c ẋ + k x = 0 with c/m = 2 ζ ω);
//! - pendulum length L_n = g/ω_n² and hinge L_n above the slosh mass (Dodge 2000 ch. 3; memo Eq. A-140), with
//!   Basilisk's damping matrix D = c_n I₃: the bob's viscous force −D l̇ gives m L² θ̈ + c L² θ̇ + m g L θ = 0, the
//!   same ζ_n as the spring;
//! - the fixed mass m_0 sits where it keeps the model's centre of mass at the liquid's (SP-106 §6.2 l_0,
//!   [`MechanicalModel::fixed_height_cg_preserving_from_surface_m`]), so the vehicle's mass properties in Basilisk are
//!   the true ones at rest; the memo's Eq. (26) height, which instead matches the moment transfer function, is given
//!   alongside.
//!
//! ## The lateral-mode pair
//! The memo's model is planar: in an axisymmetric tank each lateral mode n is a degenerate pair (x and y) and a
//! 3-D model needs a mass m_n free in both lateral directions. Basilisk's `LinearSpringMassDamper` moves along one
//! axis `pHat_B` only, so three schemes are written:
//! - `spring_mass_dampers` (planar): one particle per mode along x_B, with the fixed mass m_0. Exact in the pitch
//!   plane; out of it the liquid is rigid (the total mass is right, the y slosh is missing).
//! - `lateral_pair`: particles along x_B and y_B for every mode. Each then counts as rigid mass in the other
//!   direction, so the fixed mass must be m_0 − Σ m_n (then every direction sees m_0 rigid and m_n sloshing and the
//!   total is m). At low fill m_n exceeds half the liquid and m_0 − Σ m_n ≤ 0: the pair is `null` there.
//! - `spherical_pendulums`: one 2-degree-of-freedom pendulum per mode with the fixed mass m_0: right in every
//!   lateral direction at every fill (for small amplitudes), but it oscillates at ω_n only under the settling
//!   acceleration `accel_m_s2` along +z_B, which the simulation must apply (thrust, an external force).
//!
//! Modes of zero mass or frequency are left out. The fixed mass is a point mass: the model carries no moment of
//! inertia of its own yet.
//!
//! ## Outside the model
//! An output time at which some tank has no gravity-dominated model for want of settling acceleration (a coast) or
//! because its Bond number is at or below 10 is not written: there is no spring, pendulum or fixed mass to give, and
//! a Basilisk simulation of such a phase needs a low-gravity model this crate does not have. The file lists those
//! intervals in `skipped`. A dry tank is written, marked with `outside_model` (its reason) and no effectors: its
//! liquid mass is zero, which is a fact, not a model.

use serde::Serialize;

use crate::capillary::OutsideModel;
use crate::mission::{Mission, MissionError, Timeline, TimelineRow};
use crate::model::{MechanicalModel, SloshMode};
use crate::schema::ModelRecord;

/// The format's name and version, written in every file.
pub const FORMAT: &str = "slosh-basilisk";
pub const FORMAT_VERSION: u32 = 1;

/// Options of the export.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct BasiliskOptions {
    /// Damping ratio ζ given to every slosh mode, dimensionless (0: undamped), overriding the model's; `None`
    /// exports each mode's own ζ_n ([`SloshMode::damping_ratio`], from the tank's `damping` and baffles in the
    /// mission file, 0 where it gives none).
    pub damping_ratio: Option<f64>,
}

/// One `LinearSpringMassDamper`.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct SpringMassDamper {
    pub mode: usize,
    pub omega_rad_s: f64,
    pub damping_ratio: f64,
    /// `k`.
    pub k_n_m: f64,
    /// `c`.
    pub c_n_s_m: f64,
    /// `massInit`.
    pub mass_init_kg: f64,
    /// `r_PB_B`: the particle's equilibrium position.
    pub r_pb_b_m: [f64; 3],
    /// `pHat_B`.
    pub p_hat_b: [f64; 3],
    /// m_n over the tank's liquid mass (Basilisk's `FuelTank` computes the same `massToTotalTankMassRatio`).
    pub mass_to_total_tank_mass_ratio: f64,
}

/// The particles of the lateral pair with the fixed mass they need.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct LateralPair {
    /// m_0 − Σ m_n, kg.
    pub fixed_mass_kg: f64,
    /// Keeps the liquid's centre of mass with two particles per mode.
    pub fixed_position_b_m: [f64; 3],
    /// For each mode, the x_B particle then the y_B particle.
    pub spring_mass_dampers: Vec<SpringMassDamper>,
}

/// One `SphericalPendulum`.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct SphericalPendulum {
    pub mode: usize,
    pub omega_rad_s: f64,
    pub damping_ratio: f64,
    /// `pendulumRadius`: L_n = g/ω_n².
    pub pendulum_radius_m: f64,
    /// `massInit`.
    pub mass_init_kg: f64,
    /// `d`: the hinge, L_n above the slosh mass.
    pub d_b_m: [f64; 3],
    /// `D`: c_n I₃.
    pub damping_matrix_n_s_m: [[f64; 3]; 3],
    /// `pHat_01`: from the hinge to the bob at rest (−z_B); `pHat_02` = x_B; `pHat_03` = pHat_01 × pHat_02 = −y_B.
    /// Basilisk's φ then moves the bob along x_B (pitch plane), θ along y_B.
    pub p_hat_01_b: [f64; 3],
    pub p_hat_02_b: [f64; 3],
    pub p_hat_03_b: [f64; 3],
    /// The bob at rest: the slosh mass's position.
    pub bob_position_b_m: [f64; 3],
    pub mass_to_total_tank_mass_ratio: f64,
}

/// One tank at one output time.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct TankRecord {
    pub tank: String,
    pub liquid_mass_kg: f64,
    pub bottom_position_b_m: [f64; 3],
    pub liquid_cg_position_b_m: [f64; 3],
    /// m_0 (memo Eq. 24), for the tank's `FuelTank` with the planar particles or the pendulums.
    pub fixed_mass_kg: f64,
    /// Keeps the model's centre of mass at the liquid's (SP-106 l_0).
    pub fixed_position_b_m: [f64; 3],
    /// The memo's Eq. (26) fixed-mass height (transfer-function matching), for reference.
    pub fixed_position_memo_eq26_b_m: [f64; 3],
    /// I₀, the fixed mass's own pitch inertia (axis ∥ x_B or y_B), kg·m² (`MechanicalModel::
    /// fixed_inertia_kg_m2`, analytic/pitch.rs). The model defines it by I = I₀ + m₀l₀² + Σ m_n l_n² (I the
    /// liquid's frozen-surface inertia about its centre of mass, l from that centre), so it is the inertia of m_0
    /// about its own point `fixed_position_b_m`: a Basilisk `FuelTank` takes it as the transverse components of the
    /// tank's inertia about its mass centre (`ITankPntT_T`).
    pub fixed_inertia_kg_m2: f64,
    pub spring_mass_dampers: Vec<SpringMassDamper>,
    /// `None` where m_0 − Σ m_n ≤ 0.
    pub lateral_pair: Option<LateralPair>,
    pub spherical_pendulums: Vec<SphericalPendulum>,
    /// Why the tank has no model at this time (only a dry tank is written so); `None` inside the model.
    pub outside_model: Option<String>,
    /// The tank's model in the one schema ([`crate::schema`]; heights in the tank, not the body frame); null for a
    /// dry tank.
    pub model: Option<ModelRecord>,
}

/// Output times not written because a tank is outside the model there (a coast, Bo <= 10).
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct SkippedInterval {
    pub maneuver: String,
    pub tank: String,
    /// From the maneuver's start, s.
    pub from_t_s: f64,
    pub to_t_s: f64,
    pub reason: String,
}

/// A dry mass carried at this time.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct MassItemRecord {
    pub name: String,
    pub mass_kg: f64,
    pub position_b_m: [f64; 3],
    /// About the item's own centre of mass, axis parallel to y_B.
    pub pitch_inertia_kg_m2: f64,
}

/// Everything at one output time.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct TimeRecord {
    pub maneuver: String,
    pub t_s: f64,
    pub mission_time_s: f64,
    /// Settling (thrust) acceleration along +z_B.
    pub accel_m_s2: f64,
    pub vehicle_mass_kg: f64,
    /// Of the dry items and the liquid.
    pub vehicle_cg_position_b_m: [f64; 3],
    pub mass_items: Vec<MassItemRecord>,
    pub tanks: Vec<TankRecord>,
}

/// What a field of the file is, in the file itself.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct FieldDoc {
    pub field: &'static str,
    pub basilisk: &'static str,
    pub meaning: &'static str,
}

/// The whole file.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct BasiliskExport {
    pub format: &'static str,
    pub format_version: u32,
    pub mission: String,
    pub source: String,
    pub n_modes: usize,
    pub step_s: f64,
    pub frame: &'static str,
    pub units: &'static str,
    pub damping: &'static str,
    pub lateral_modes: &'static str,
    pub fields: Vec<FieldDoc>,
    pub records: Vec<TimeRecord>,
    /// Where records are left out, and why.
    pub skipped: Vec<SkippedInterval>,
}

const FRAME: &str = "Basilisk body frame B of the mission file: z_B along the thrust acceleration (tank 'up'), x_B \
                     lateral in the pitch plane, y_B = z_B x x_B; every position is in B, every axis in B components";
const UNITS: &str = "SI: kg, m, s, N/m, N*s/m, rad/s, kg*m^2";
const DAMPING: &str = "c = 2 zeta m omega and D = c I3; zeta is each mode's damping_ratio from the tank's damping and \
     baffles in the mission file (0: none given, undamped), or the --damping-ratio option for every mode when given";
const LATERAL_MODES: &str = "each lateral mode is a degenerate x/y pair. spring_mass_dampers: one particle per mode \
     along x_B with fixed mass m_0 (exact in the pitch plane, no slosh along y_B). lateral_pair: particles along x_B \
     and y_B with fixed mass m_0 - sum m_n (null where that is not positive). spherical_pendulums: 2-DOF, fixed mass \
     m_0, right in 3-D but needs the settling acceleration accel_m_s2 along +z_B applied in the simulation";

fn field(field: &'static str, basilisk: &'static str, meaning: &'static str) -> FieldDoc {
    FieldDoc {
        field,
        basilisk,
        meaning,
    }
}

fn fields() -> Vec<FieldDoc> {
    vec![
        field(
            "k_n_m",
            "LinearSpringMassDamper.k",
            "spring constant m_n omega_n^2, N/m",
        ),
        field(
            "c_n_s_m",
            "LinearSpringMassDamper.c",
            "damper 2 zeta m_n omega_n, N*s/m",
        ),
        field(
            "mass_init_kg",
            "LinearSpringMassDamper.massInit / SphericalPendulum.massInit",
            "slosh mass m_n, kg",
        ),
        field(
            "r_pb_b_m",
            "LinearSpringMassDamper.r_PB_B",
            "equilibrium position of the slosh mass in B, m",
        ),
        field(
            "p_hat_b",
            "LinearSpringMassDamper.pHat_B",
            "direction of the particle's motion in B",
        ),
        field(
            "mass_to_total_tank_mass_ratio",
            "FuelSlosh.massToTotalTankMassRatio (computed by FuelTank)",
            "m_n / liquid_mass_kg",
        ),
        field(
            "pendulum_radius_m",
            "SphericalPendulum.pendulumRadius",
            "L_n = accel_m_s2 / omega_n^2, m",
        ),
        field(
            "d_b_m",
            "SphericalPendulum.d",
            "hinge position in B, L_n above the slosh mass along z_B, m",
        ),
        field(
            "damping_matrix_n_s_m",
            "SphericalPendulum.D",
            "c_n I3, N*s/m",
        ),
        field(
            "p_hat_01_b, p_hat_02_b, p_hat_03_b",
            "SphericalPendulum.pHat_01, pHat_02, pHat_03",
            "pendulum frame P0 in B: 01 hinge-to-bob at rest (-z_B), 02 = x_B, 03 = -y_B",
        ),
        field(
            "fixed_mass_kg, fixed_position_b_m",
            "FuelTank (tank model propMassInit, FuelTank.r_TB_B)",
            "non-sloshing liquid as a point mass at the centre-of-mass-preserving height, kg, m",
        ),
        field(
            "mass_items",
            "Spacecraft.hub (mHub, r_BcB_B, IHubPntBc_B)",
            "dry masses carried at this time, with positions in B and pitch inertias about their own centre",
        ),
    ]
}

/// A position the export needs and the mission file does not give.
fn missing(mission: &Mission, field: &str, name: &str, line: usize, column: usize) -> MissionError {
    MissionError::At {
        file: mission.source.clone(),
        line,
        column,
        field: field.to_string(),
        problem: format!("required by `slosh export basilisk` ('{name}' has no position)"),
    }
}

/// Per maneuver, which mass items are aboard during the burn.
fn aboard(mission: &Mission) -> Vec<Vec<bool>> {
    let mut attached = vec![true; mission.mass_items.len()];
    mission
        .maneuvers
        .iter()
        .map(|maneuver| {
            for &i in &maneuver.jettison_before {
                attached[i] = false;
            }
            let during = attached.clone();
            for &i in &maneuver.jettison_after {
                attached[i] = false;
            }
            during
        })
        .collect()
}

/// The export of every output time of a flown mission. Every tank and every mass item must have a position.
pub fn export(
    mission: &Mission,
    timeline: &Timeline,
    options: &BasiliskOptions,
) -> Result<BasiliskExport, MissionError> {
    let zeta = options.damping_ratio;
    if let Some(zeta) = zeta
        && !(zeta.is_finite() && (0.0..1.0).contains(&zeta))
    {
        return Err(MissionError::Option {
            option: "damping_ratio",
            problem: format!("{zeta} must be in [0, 1) (a damped oscillation)"),
        });
    }
    let bottoms = mission
        .tanks
        .iter()
        .map(|tank| {
            tank.bottom_position_b_m.ok_or_else(|| {
                missing(
                    mission,
                    "tank.position",
                    &tank.name,
                    tank.location.line,
                    tank.location.column,
                )
            })
        })
        .collect::<Result<Vec<_>, _>>()?;
    let item_positions = mission
        .mass_items
        .iter()
        .map(|item| {
            item.position_b_m.ok_or_else(|| {
                missing(
                    mission,
                    "vehicle.mass_item.position",
                    &item.name,
                    item.location.line,
                    item.location.column,
                )
            })
        })
        .collect::<Result<Vec<_>, _>>()?;
    let aboard = aboard(mission);
    // Only a dry tank is written outside the model (see the module notes).
    let unwritable = |row: &TimelineRow| row.outside().is_some_and(|why| why != OutsideModel::Dry);
    let records = timeline
        .rows
        .chunk_by(|a, b| a.maneuver == b.maneuver && a.t_s == b.t_s)
        .filter(|rows| !rows.iter().any(unwritable))
        .map(|rows| {
            let first = &rows[0];
            let mass_items: Vec<MassItemRecord> = mission
                .mass_items
                .iter()
                .zip(&item_positions)
                .zip(&aboard[first.maneuver])
                .filter(|(_, on)| **on)
                .map(|((item, position), _)| MassItemRecord {
                    name: item.name.clone(),
                    mass_kg: item.mass_kg,
                    position_b_m: *position,
                    pitch_inertia_kg_m2: item.pitch_inertia_kg_m2,
                })
                .collect();
            let tanks: Vec<TankRecord> = rows
                .iter()
                .map(|row| tank_record(mission, row, bottoms[row.tank], zeta))
                .collect();
            TimeRecord {
                maneuver: mission.maneuvers[first.maneuver].name.clone(),
                t_s: first.t_s,
                mission_time_s: first.mission_time_s,
                accel_m_s2: first.accel_m_s2,
                vehicle_mass_kg: first.vehicle_mass_kg,
                vehicle_cg_position_b_m: vehicle_cg(&mass_items, &tanks),
                mass_items,
                tanks,
            }
        })
        .collect();
    Ok(BasiliskExport {
        format: FORMAT,
        format_version: FORMAT_VERSION,
        mission: mission.name.clone(),
        source: mission.source.clone(),
        n_modes: timeline.n_modes,
        step_s: timeline.step_s,
        frame: FRAME,
        units: UNITS,
        damping: DAMPING,
        lateral_modes: LATERAL_MODES,
        fields: fields(),
        records,
        skipped: skipped(mission, timeline),
    })
}

fn skipped(mission: &Mission, timeline: &Timeline) -> Vec<SkippedInterval> {
    let mut out = Vec::new();
    for (k, summary) in timeline.maneuvers.iter().enumerate() {
        for tank in &summary.tanks {
            for interval in tank
                .outside_model
                .iter()
                .filter(|i| i.tag != OutsideModel::Dry.tag())
            {
                out.push(SkippedInterval {
                    maneuver: mission.maneuvers[k].name.clone(),
                    tank: tank.tank.clone(),
                    from_t_s: interval.from_t_s,
                    to_t_s: interval.to_t_s,
                    reason: interval.reason.clone(),
                });
            }
        }
    }
    out
}

fn vehicle_cg(items: &[MassItemRecord], tanks: &[TankRecord]) -> [f64; 3] {
    let mut moment = [0.0; 3];
    let mut mass = 0.0;
    let parts = items
        .iter()
        .map(|item| (item.mass_kg, item.position_b_m))
        .chain(
            tanks
                .iter()
                .map(|tank| (tank.liquid_mass_kg, tank.liquid_cg_position_b_m)),
        );
    for (m, r) in parts {
        mass += m;
        for (sum, x) in moment.iter_mut().zip(r) {
            *sum += m * x;
        }
    }
    if mass > 0.0 {
        moment.map(|sum| sum / mass)
    } else {
        [0.0; 3]
    }
}

/// Modes that carry liquid: a dry tank's zero-frequency modes have no spring and no pendulum.
fn live_modes(model: &MechanicalModel) -> impl Iterator<Item = &SloshMode> {
    model
        .modes
        .iter()
        .filter(|mode| mode.mass_kg > 0.0 && mode.omega_rad_s > 0.0)
}

/// The damping ratio ζ_n of one mode, dimensionless.
fn damping_ratio(mode: &SloshMode, zeta_option: Option<f64>) -> f64 {
    zeta_option.unwrap_or(mode.damping_ratio)
}

/// The viscous damper c_n = 2 ζ_n m_n ω_n of one mode, N·s/m.
fn damper_n_s_m(mode: &SloshMode, zeta_option: Option<f64>) -> f64 {
    2.0 * damping_ratio(mode, zeta_option) * mode.mass_kg * mode.omega_rad_s
}

fn tank_record(
    mission: &Mission,
    row: &TimelineRow,
    bottom: [f64; 3],
    zeta: Option<f64>,
) -> TankRecord {
    let Some(model) = row.model() else {
        // A dry tank: no liquid, nothing to attach.
        return TankRecord {
            tank: mission.tanks[row.tank].name.clone(),
            liquid_mass_kg: row.liquid_mass_kg,
            bottom_position_b_m: bottom,
            liquid_cg_position_b_m: bottom,
            fixed_mass_kg: 0.0,
            fixed_inertia_kg_m2: 0.0,
            fixed_position_b_m: bottom,
            fixed_position_memo_eq26_b_m: bottom,
            spring_mass_dampers: Vec::new(),
            lateral_pair: None,
            spherical_pendulums: Vec::new(),
            outside_model: row.outside().map(|why| why.reason()),
            model: None,
        };
    };
    let at = |height_from_surface_m: f64| {
        [
            bottom[0],
            bottom[1],
            bottom[2] + model.above_bottom_m(height_from_surface_m),
        ]
    };
    let mass = model.liquid_mass_kg;
    let ratio = |m: f64| if mass > 0.0 { m / mass } else { 0.0 };
    let spring = |mode: &SloshMode, p_hat_b: [f64; 3]| SpringMassDamper {
        mode: mode.n,
        omega_rad_s: mode.omega_rad_s,
        damping_ratio: damping_ratio(mode, zeta),
        k_n_m: mode.spring_n_m(),
        c_n_s_m: damper_n_s_m(mode, zeta),
        mass_init_kg: mode.mass_kg,
        r_pb_b_m: at(mode.height_from_surface_m),
        p_hat_b,
        mass_to_total_tank_mass_ratio: ratio(mode.mass_kg),
    };
    const X: [f64; 3] = [1.0, 0.0, 0.0];
    const Y: [f64; 3] = [0.0, 1.0, 0.0];
    let cg = at(model.liquid_cg_from_surface_m);
    let (fixed_position_b_m, fixed_position_memo_eq26_b_m) = if model.fixed_mass_kg > 0.0 {
        (
            at(model.fixed_height_cg_preserving_from_surface_m()),
            at(model.fixed_height_memo_from_surface_m),
        )
    } else {
        (bottom, bottom)
    };
    let pair_fixed_kg = model.fixed_mass_kg - live_modes(model).map(|m| m.mass_kg).sum::<f64>();
    let lateral_pair = (pair_fixed_kg > 0.0 && mass > 0.0).then(|| {
        // 2 Σ m_n z_n + (m_0 − Σ m_n) z_f = m z_cg: the two particles of a mode sit at the same height.
        let slosh_moment: f64 = live_modes(model)
            .map(|mode| 2.0 * mode.mass_kg * mode.height_from_surface_m)
            .sum();
        let height = (mass * model.liquid_cg_from_surface_m - slosh_moment) / pair_fixed_kg;
        LateralPair {
            fixed_mass_kg: pair_fixed_kg,
            fixed_position_b_m: at(height),
            spring_mass_dampers: live_modes(model)
                .flat_map(|mode| [spring(mode, X), spring(mode, Y)])
                .collect(),
        }
    });
    let spherical_pendulums = live_modes(model)
        .map(|mode| {
            let c = damper_n_s_m(mode, zeta);
            SphericalPendulum {
                mode: mode.n,
                omega_rad_s: mode.omega_rad_s,
                damping_ratio: damping_ratio(mode, zeta),
                pendulum_radius_m: model.pendulum_length_m(mode),
                mass_init_kg: mode.mass_kg,
                d_b_m: at(model.hinge_height_from_surface_m(mode)),
                damping_matrix_n_s_m: [[c, 0.0, 0.0], [0.0, c, 0.0], [0.0, 0.0, c]],
                p_hat_01_b: [0.0, 0.0, -1.0],
                p_hat_02_b: X,
                p_hat_03_b: [0.0, -1.0, 0.0],
                bob_position_b_m: at(mode.height_from_surface_m),
                mass_to_total_tank_mass_ratio: ratio(mode.mass_kg),
            }
        })
        .collect();
    TankRecord {
        tank: mission.tanks[row.tank].name.clone(),
        liquid_mass_kg: mass,
        bottom_position_b_m: bottom,
        liquid_cg_position_b_m: if mass > 0.0 { cg } else { bottom },
        fixed_mass_kg: model.fixed_mass_kg,
        fixed_inertia_kg_m2: model.fixed_inertia_kg_m2,
        fixed_position_b_m,
        fixed_position_memo_eq26_b_m,
        spring_mass_dampers: live_modes(model).map(|mode| spring(mode, X)).collect(),
        lateral_pair,
        spherical_pendulums,
        outside_model: None,
        model: Some(ModelRecord::new(model)),
    }
}
