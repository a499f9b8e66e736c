//! `swirl._swirl`: the native half of the `swirl` Python package. Thin
//! wrappers over `swirl-host` (scenarios, worlds, runs, checkpoints,
//! sweeps) and `swirl-kernel` (the golden scene); the Python half
//! (`swirl/__init__.py`) turns their bytes and CSV text into NumPy arrays,
//! dataclasses and DataFrames.
//!
//! Every error reaches Python as `swirl.SwirlError` (a `ValueError`) with
//! the host's or kernel's message; the kernel steps with the GIL released.
//! No path here panics on bad input: every index and conversion is
//! checked and turned into a `SwirlError`.

mod error;
mod runs;
mod scenario;
mod world;

use pyo3::prelude::*;

/// The native module.
#[pymodule]
fn _swirl(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add("SwirlError", m.py().get_type::<error::SwirlError>())?;
    m.add_class::<scenario::NativeScenario>()?;
    m.add_class::<world::NativeWorld>()?;
    m.add_function(wrap_pyfunction!(scenario::presets, m)?)?;
    m.add_function(wrap_pyfunction!(scenario::keys, m)?)?;
    m.add_function(wrap_pyfunction!(runs::run_timeseries, m)?)?;
    m.add_function(wrap_pyfunction!(runs::sweep_runs, m)?)?;
    m.add_function(wrap_pyfunction!(runs::parse_trajectory, m)?)?;
    Ok(())
}
