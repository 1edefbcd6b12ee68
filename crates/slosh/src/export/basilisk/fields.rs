//! The file's description of itself: its frame, units, damping and lateral-mode schemes, and what every field is in
//! Basilisk.

use super::FieldDoc;

pub(super) const FRAME: &str = "Basilisk body frame B of the mission file: z_B along the thrust acceleration (tank 'up'), x_B \
                     lateral in the pitch plane, y_B = z_B x x_B; every position is in B, every axis in B components";
pub(super) const UNITS: &str = "SI: kg, m, s, N/m, N*s/m, rad/s, kg*m^2";
pub(super) const DAMPING: &str = "c = 2 zeta m omega and D = c I3; zeta is each mode's damping_ratio from the tank's damping and \
     baffles in the mission file (0: none given, undamped), or the --damping-ratio option for every mode when given";
pub(super) const LATERAL_MODES: &str = "each lateral mode is a degenerate x/y pair. spring_mass_dampers: one particle per mode \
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

pub(super) fn fields() -> Vec<FieldDoc> {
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
