//! The serializable view of one [`MechanicalModel`], with every height in all three conventions, named so: the
//! record that the mission tables ([`crate::mission::output`]) and the exports ([`crate::export`]) both write.
//!
//! Field names carry their unit and their height datum:
//! - `height_m`, `fixed_height_m`: the memo's convention, from the undisturbed free surface, positive up
//!   (TM 33-306 Fig. A-3, Eqs. 25–26);
//! - `*_above_bottom_m`: from the tank bottom (lowest point of the liquid), positive up;
//! - `*_above_cg_m`: from the liquid centre of mass, positive up (SP-106 / Dodge).

use serde::Serialize;

use crate::model::MechanicalModel;

/// One slosh mode with its spring and pendulum equivalents.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct ModeRecord {
    pub n: usize,
    pub xi: Option<f64>,
    pub omega_rad_s: f64,
    pub freq_hz: f64,
    pub mass_kg: f64,
    pub mass_fraction: f64,
    pub height_m: f64,
    pub height_above_bottom_m: f64,
    pub height_above_cg_m: f64,
    pub spring_n_m: f64,
    pub pendulum_length_m: f64,
    pub hinge_height_m: f64,
    pub hinge_height_above_bottom_m: f64,
    pub hinge_height_above_cg_m: f64,
    /// ζ_n (0 = no estimate), its log decrement δ_n and the dashpot c_n = 2 ζ_n m_n ω_n.
    pub damping_ratio: f64,
    pub log_decrement: f64,
    pub damper_n_s_m: f64,
}

/// The whole model, flattened for JSON.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct ModelRecord {
    pub total_mass_kg: f64,
    pub accel_m_s2: f64,
    pub fill_height_m: f64,
    pub liquid_cg_height_m: f64,
    pub modes: Vec<ModeRecord>,
    pub slosh_mass_kg: f64,
    pub fixed_mass_kg: f64,
    pub fixed_mass_fraction: f64,
    /// Memo Eq. (26).
    pub fixed_height_m: f64,
    pub fixed_height_above_bottom_m: f64,
    pub fixed_height_above_cg_m: f64,
    /// Keeps the model's centre of mass at the liquid's (SP-106 / Dodge l_0).
    pub fixed_height_cg_preserving_m: f64,
    pub fixed_height_cg_preserving_above_bottom_m: f64,
    pub fixed_height_cg_preserving_above_cg_m: f64,
    /// Where the damping ratios came from.
    pub damping: crate::model::DampingSource,
    /// The fixed mass's own pitch moment of inertia I₀ about its point l₀ (analytic/pitch.rs).
    pub fixed_inertia_kg_m2: f64,
}

impl ModelRecord {
    pub fn new(model: &MechanicalModel) -> Self {
        let modes = model
            .modes
            .iter()
            .map(|mode| {
                let hinge = model.hinge_height_from_surface_m(mode);
                ModeRecord {
                    n: mode.n,
                    xi: mode.xi,
                    omega_rad_s: mode.omega_rad_s,
                    freq_hz: mode.freq_hz(),
                    mass_kg: mode.mass_kg,
                    mass_fraction: mode.mass_kg / model.liquid_mass_kg,
                    height_m: mode.height_from_surface_m,
                    height_above_bottom_m: model.above_bottom_m(mode.height_from_surface_m),
                    height_above_cg_m: model.above_cg_m(mode.height_from_surface_m),
                    spring_n_m: mode.spring_n_m(),
                    pendulum_length_m: model.pendulum_length_m(mode),
                    hinge_height_m: hinge,
                    hinge_height_above_bottom_m: model.above_bottom_m(hinge),
                    hinge_height_above_cg_m: model.above_cg_m(hinge),
                    damping_ratio: mode.damping_ratio,
                    log_decrement: mode.log_decrement(),
                    damper_n_s_m: mode.damper_n_s_m(),
                }
            })
            .collect();
        let memo = model.fixed_height_memo_from_surface_m;
        let preserving = model.fixed_height_cg_preserving_from_surface_m();
        Self {
            total_mass_kg: model.liquid_mass_kg,
            accel_m_s2: model.accel_m_s2,
            fill_height_m: model.fill_height_m,
            liquid_cg_height_m: model.liquid_cg_from_surface_m,
            modes,
            slosh_mass_kg: model.slosh_mass_kg(),
            fixed_mass_kg: model.fixed_mass_kg,
            fixed_mass_fraction: model.fixed_mass_kg / model.liquid_mass_kg,
            fixed_height_m: memo,
            fixed_height_above_bottom_m: model.above_bottom_m(memo),
            fixed_height_above_cg_m: model.above_cg_m(memo),
            fixed_height_cg_preserving_m: preserving,
            fixed_height_cg_preserving_above_bottom_m: model.above_bottom_m(preserving),
            fixed_height_cg_preserving_above_cg_m: model.above_cg_m(preserving),
            damping: model.damping,
            fixed_inertia_kg_m2: model.fixed_inertia_kg_m2,
        }
    }
}
