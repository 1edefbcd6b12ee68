//! Serializable views of a [`crate::MechanicalModel`] ([`ModelRecord`], defined in [`crate::record`]) with every
//! height in all three conventions, named so.
//!
//! Field names carry their unit and their height datum:
//! - `height_m`, `fixed_height_m`: the memo's convention, from the undisturbed free surface, positive up
//!   (TM 33-306 Fig. A-3, Eqs. 25–26);
//! - `*_above_bottom_m`: from the tank bottom (lowest point of the liquid), positive up;
//! - `*_above_cg_m`: from the liquid centre of mass, positive up (SP-106 / Dodge).
//!
//! [`basilisk`] writes a flown mission's models as Basilisk state-effector parameters in the vehicle's body frame.

pub mod basilisk;

pub use crate::record::{ModeRecord, ModelRecord};
