//! Input checks shared by the pictures, so that bad data gives a typed error, never a panic.

use crate::error::{Result, VizError};
use crate::scalar::Scalar;

/// Fails unless `found == expected`.
pub(crate) fn length(what: &'static str, expected: usize, found: usize) -> Result<()> {
    if expected == found {
        Ok(())
    } else {
        Err(VizError::LengthMismatch {
            what,
            expected,
            found,
        })
    }
}

/// Fails when `len == 0`.
pub(crate) fn non_empty(what: &'static str, len: usize) -> Result<()> {
    if len == 0 {
        Err(VizError::EmptyData { what })
    } else {
        Ok(())
    }
}

/// Fails on the first non-finite value.
pub(crate) fn finite(what: &'static str, values: impl IntoIterator<Item = f64>) -> Result<()> {
    match values.into_iter().position(|v| !v.is_finite()) {
        Some(index) => Err(VizError::NonFinite { what, index }),
        None => Ok(()),
    }
}

/// Fails unless every unit is below `units`.
pub(crate) fn units(
    what: &'static str,
    list: impl IntoIterator<Item = usize>,
    units: usize,
) -> Result<()> {
    match list.into_iter().find(|&u| u >= units) {
        Some(unit) => Err(VizError::UnitOutOfRange { what, unit, units }),
        None => Ok(()),
    }
}

/// The values of a slice as `f64`.
pub(crate) fn to_f64<T: Scalar>(values: &[T]) -> Vec<f64> {
    values.iter().map(|v| v.to_f64()).collect()
}

/// RGB triples in [0, 1] (clamped) as bytes; fails on a non-finite component, naming the unit.
pub(crate) fn colours<T: Scalar>(what: &'static str, colours: &[[T; 3]]) -> Result<Vec<[u8; 3]>> {
    colours
        .iter()
        .enumerate()
        .map(|(unit, c)| {
            let mut out = [0u8; 3];
            for (o, v) in out.iter_mut().zip(c) {
                let v = v.to_f64();
                if !v.is_finite() {
                    return Err(VizError::NonFinite { what, index: unit });
                }
                *o = (v.clamp(0.0, 1.0) * 255.0).round() as u8;
            }
            Ok(out)
        })
        .collect()
}
