//! Columns that several sections' tables share, defined once so that a
//! quantity has the same name, unit and meaning in every table.

use crate::report::col;
use swirl_host::units::Column;

/// `name` and beside it `name_ci`, its 95 % interval half-width.
pub fn with_ci(name: &str, unit: &'static str, meaning: &str) -> [Column; 2] {
    [
        col(name, unit, meaning),
        col(
            format!("{name}_ci"),
            unit,
            format!("95 % interval half-width of {name}"),
        ),
    ]
}

/// The drive amplitude `A` (cm).
pub fn amplitude() -> Column {
    col("A", "cm", "drive amplitude")
}

/// The number of background beads `N`.
pub fn beads() -> Column {
    col("N", "1", "number of background beads")
}

/// The runs of an ensemble.
pub fn runs() -> Column {
    col("runs", "1", "runs in the ensemble")
}

/// The cluster spin `w_s` (1/s) and its interval.
pub fn spin() -> [Column; 2] {
    with_ci("w_s", "1/s", "mean cluster spin about the centre of mass")
}

/// The RMS radial velocity of the CM (cm/s) and its interval.
pub fn cm_radial() -> [Column; 2] {
    with_ci(
        "v_cm_r_rms",
        "cm/s",
        "RMS radial velocity of the centre of mass",
    )
}

/// `E_CM` (erg) and its interval.
pub fn cm_energy() -> [Column; 2] {
    with_ci("e_cm", "erg", "kinetic energy of the centre-of-mass motion")
}

/// The paper's `E_CM` of a rigid disk at the rim (erg).
pub fn disk_energy() -> Column {
    col(
        "e_disk",
        "erg",
        "1/2 N m (R - rho)^2 w^2: a rigid disk circling at the rim",
    )
}

/// The resultant length of the phase lag.
pub fn resultant() -> Column {
    col(
        "theta_resultant",
        "1",
        "resultant length of e^(i theta), 1 = phase-locked",
    )
}
