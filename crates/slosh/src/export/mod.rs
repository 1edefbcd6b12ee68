//! Writers of a flown mission's models for other tools.
//!
//! The model's own serialised form (JSON keys, CSV columns) is defined once in [`crate::schema`] and re-exported
//! here; [`basilisk`] writes a flown mission's models as Basilisk state-effector parameters in the vehicle's body
//! frame.

pub mod basilisk;

pub use crate::schema::{ErrorRecord, ModeErrorRecord, ModeRecord, ModelRecord};
