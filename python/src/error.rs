//! `swirl.SwirlError`: every bad input, with the host's or kernel's
//! message.

use pyo3::exceptions::PyValueError;
use pyo3::prelude::*;

pyo3::create_exception!(
    swirl,
    SwirlError,
    PyValueError,
    "Bad input to swirl (a scenario key, a value, a file, a checkpoint) or a failed run; the message is the kernel's or the host's, as the CLI prints it."
);

/// A `SwirlError` with `e`'s message.
pub fn fail(e: impl std::fmt::Display) -> PyErr {
    SwirlError::new_err(e.to_string())
}
