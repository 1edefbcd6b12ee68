//! Errors and JSON: the library's errors become `ValueError` with the library's one-line message; serde records
//! become Python objects through `json.loads` of the library's own JSON text (floats round-trip exactly).

use pyo3::exceptions::PyValueError;
use pyo3::prelude::*;
use serde::Serialize;

/// A library error as `ValueError(str(error))`.
pub fn value_error(error: impl std::fmt::Display) -> PyErr {
    PyValueError::new_err(error.to_string())
}

/// The JSON text of a library record, as `serde_json` writes it for the CLI.
pub fn json_text(value: &impl Serialize) -> PyResult<String> {
    serde_json::to_string(value).map_err(value_error)
}

/// A library record as Python dicts, lists, floats and strings.
pub fn to_py<'py>(py: Python<'py>, value: &impl Serialize) -> PyResult<Bound<'py, PyAny>> {
    let text = json_text(value)?;
    py.import("json")?.call_method1("loads", (text,))
}
