//! The rows of a coast, all outside the model.
//!
//! A coast has no settling acceleration, so no tank has a gravity-dominated model
//! ([`OutsideModel::NoAcceleration`], TM 33-306 §II.B: the model assumes the liquid is held at the bottom by the
//! thrust). Its rows state where the coast begins and ends, with the vehicle's and tanks' unchanged masses; they are
//! not sampled at the output step, because a cruise of months would otherwise be millions of rows of nothing.

use crate::capillary::{OutsideModel, check_gravity_dominated};
use crate::regime::bond_number;

use super::MissionError;
use super::config::{EquivalentCylinder, Mission};
use super::timeline::{ManeuverSummary, RowStatus, TankSummary, TimelineRow, intervals};
use super::true_shape::TrueShape;

/// A coast to be flown: the vehicle's state at its start.
pub(super) struct Coasting<'a> {
    pub mission: &'a Mission,
    pub maneuver: usize,
    pub duration_s: f64,
    pub mission_time_s: f64,
    pub vehicle_mass_kg: f64,
    pub liquid_kg: &'a [f64],
    pub cylinders: &'a [EquivalentCylinder],
    pub shapes: &'a [Option<TrueShape>],
}

impl Coasting<'_> {
    /// Pushes the coast's rows (every tank at its start and end) and returns its summary.
    pub fn fly(&self, rows: &mut Vec<TimelineRow>) -> Result<ManeuverSummary, MissionError> {
        let mission = self.mission;
        let name = &mission.maneuvers[self.maneuver].name;
        let first = rows.len();
        for t in [0.0, self.duration_s] {
            for (i, tank) in mission.tanks.iter().enumerate() {
                let m = self.liquid_kg[i];
                let rho = tank.fluid.density_kg_m3;
                let depth = match (&self.shapes[i], m > 0.0) {
                    (Some(shape), true) => {
                        shape.height_m(m / rho).map_err(|e| MissionError::Shape {
                            tank: tank.name.clone(),
                            problem: e.problem.to_string(),
                        })?
                    }
                    _ => m / (rho * self.cylinders[i].area_m2()),
                };
                let radius = self.cylinders[i].radius_m;
                let sigma = tank.fluid.surface_tension_n_m;
                let why = check_gravity_dominated(rho, 0.0, radius, sigma, m / rho)
                    .err()
                    .unwrap_or(OutsideModel::NoAcceleration);
                rows.push(TimelineRow {
                    maneuver: self.maneuver,
                    t_s: t,
                    mission_time_s: self.mission_time_s + t,
                    dv_m_s: 0.0,
                    vehicle_mass_kg: self.vehicle_mass_kg,
                    accel_m_s2: 0.0,
                    tank: i,
                    liquid_mass_kg: m,
                    depth_m: depth,
                    bond_number: bond_number(rho, 0.0, radius, sigma),
                    status: RowStatus::Outside(why),
                });
            }
        }
        let coast_rows = &rows[first..];
        let tanks = mission
            .tanks
            .iter()
            .enumerate()
            .map(|(i, tank)| TankSummary {
                tank: tank.name.clone(),
                role: tank.role,
                start_liquid_mass_kg: self.liquid_kg[i],
                end_liquid_mass_kg: self.liquid_kg[i],
                zeta_1_start: None,
                zeta_1_end: None,
                omega_1: None,
                outside_model: intervals(coast_rows.iter().filter(|r| r.tank == i)),
            })
            .collect();
        Ok(ManeuverSummary {
            name: name.clone(),
            kind: "coast",
            engine: None,
            thrust_n: 0.0,
            burn_time_s: 0.0,
            duration_s: self.duration_s,
            delta_v_m_s: 0.0,
            start_mission_time_s: self.mission_time_s,
            start_mass_kg: self.vehicle_mass_kg,
            end_mass_kg: self.vehicle_mass_kg,
            propellant_used_kg: 0.0,
            tanks,
            warnings: Vec::new(),
        })
    }
}
