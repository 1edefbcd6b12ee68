//! The flat cylinder over NumPy arrays of states: one library call for the whole batch, the GIL released, no
//! per-element Python work.

use numpy::ndarray::Array2;
use numpy::{IntoPyArray, PyReadonlyArray1};
use pyo3::prelude::*;
use pyo3::types::PyDict;
use slosh::InputError;
use slosh::analytic::{BatchError, CylinderBatch, CylinderBatchOut, CylinderModes};

use crate::convert::value_error;

/// The batch's outputs in the library's batch layout: per-mode values mode-major (mode k of state i at
/// `k * states + i`, an (N, states) array in C order), per-state values one per state.
struct BatchOut {
    omega_rad_s: Vec<f64>,
    mass_kg: Vec<f64>,
    height_from_surface_m: Vec<f64>,
    fixed_mass_kg: Vec<f64>,
    fixed_height_memo_from_surface_m: Vec<f64>,
    fixed_inertia_kg_m2: Vec<f64>,
}

impl BatchOut {
    fn new(states: usize, n_modes: usize) -> Self {
        let per_mode = vec![0.0; states * n_modes];
        let per_state = vec![0.0; states];
        Self {
            omega_rad_s: per_mode.clone(),
            mass_kg: per_mode.clone(),
            height_from_surface_m: per_mode,
            fixed_mass_kg: per_state.clone(),
            fixed_height_memo_from_surface_m: per_state.clone(),
            fixed_inertia_kg_m2: per_state,
        }
    }
}

/// The library's batch entry point for the flat cylinder ([`CylinderModes::model_batch`]: SIMD lanes, the same
/// numbers as the one-state path to 1e-13): every state of the four slices into `out`, or the index of the first
/// state the library refuses with its error.
fn cylinder_batch_into(
    modes: &CylinderModes,
    [radius, depth, accel, density]: [&[f64]; 4],
    out: &mut BatchOut,
) -> Result<(), (usize, InputError)> {
    let batch = CylinderBatch {
        radius_m: radius,
        depth_m: depth,
        accel_m_s2: accel,
        density_kg_m3: density,
    };
    let out = CylinderBatchOut {
        omega_rad_s: &mut out.omega_rad_s,
        mass_kg: &mut out.mass_kg,
        height_from_surface_m: &mut out.height_from_surface_m,
        fixed_mass_kg: &mut out.fixed_mass_kg,
        fixed_height_memo_from_surface_m: &mut out.fixed_height_memo_from_surface_m,
        fixed_inertia_kg_m2: &mut out.fixed_inertia_kg_m2,
    };
    modes.model_batch(batch, out).map_err(|error| match error {
        BatchError::Element { index, source } => (index, source),
        // The caller checked the lengths and sized the outputs, so only a length error is left.
        _ => (
            0,
            InputError::new("batch", radius.len() as f64, "slice lengths differ"),
        ),
    })
}

/// The flat cylinder's N-mode model for every state of four equal-length float64 arrays (TM 33-306 Eqs. 22-26):
/// a dict of arrays, per mode of shape (states, N) (`omega_rad_s`, `mass_kg`, `height_m` from the free surface,
/// positive up; views of (N, states) C-order arrays, each mode contiguous) and per state of shape (states,)
/// (`fixed_mass_kg`, `fixed_height_m` memo Eq. 26, `fixed_inertia_kg_m2`).
#[pyfunction]
#[pyo3(signature = (tank_radius_m, depth_m, accel_m_s2, density_kg_m3, n_modes=3))]
pub fn cylinder_batch<'py>(
    py: Python<'py>,
    tank_radius_m: PyReadonlyArray1<'py, f64>,
    depth_m: PyReadonlyArray1<'py, f64>,
    accel_m_s2: PyReadonlyArray1<'py, f64>,
    density_kg_m3: PyReadonlyArray1<'py, f64>,
    n_modes: usize,
) -> PyResult<Bound<'py, PyDict>> {
    let inputs = [
        tank_radius_m.as_slice()?,
        depth_m.as_slice()?,
        accel_m_s2.as_slice()?,
        density_kg_m3.as_slice()?,
    ];
    let states = inputs[0].len();
    if inputs.iter().any(|a| a.len() != states) {
        return Err(value_error(format!(
            "tank_radius_m, depth_m, accel_m_s2, density_kg_m3: lengths {}, {}, {}, {} differ",
            inputs[0].len(),
            inputs[1].len(),
            inputs[2].len(),
            inputs[3].len()
        )));
    }
    let modes = CylinderModes::new(n_modes).map_err(value_error)?;
    let mut out = BatchOut::new(states, n_modes);
    py.detach(|| cylinder_batch_into(&modes, inputs, &mut out))
        .map_err(|(i, e)| value_error(format!("state {i}: {e}")))?;
    let dict = PyDict::new(py);
    for (name, values) in [
        ("omega_rad_s", out.omega_rad_s),
        ("mass_kg", out.mass_kg),
        ("height_m", out.height_from_surface_m),
    ] {
        let array = Array2::from_shape_vec((n_modes, states), values)
            .map_err(value_error)?
            .reversed_axes()
            .into_pyarray(py);
        dict.set_item(name, array)?;
    }
    for (name, values) in [
        ("fixed_mass_kg", out.fixed_mass_kg),
        ("fixed_height_m", out.fixed_height_memo_from_surface_m),
        ("fixed_inertia_kg_m2", out.fixed_inertia_kg_m2),
    ] {
        dict.set_item(name, values.into_pyarray(py))?;
    }
    Ok(dict)
}
