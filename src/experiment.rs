//! What the serialized state of a model with phases (before initialization, Co-Simulation,
//! Model Exchange) holds after its parameters: the experiment (start time, the importer's
//! tolerance) and the phase's code.

use crate::fmi::bytes::{ReadError, Reader, Writer};

/// The phases' codes.
pub const SETUP: u32 = 0;
pub const CS: u32 = 1;
pub const ME: u32 = 2;

/// Writes the experiment: the start time \[s\] and the tolerance.
pub fn save(w: &mut Writer, start_time: f64, tolerance: f64) {
    w.f64(start_time);
    w.f64(tolerance);
}

/// Reads what [`save`] wrote: a finite start time and a finite tolerance > 0.
pub fn load(r: &mut Reader<'_>) -> Result<(f64, f64), ReadError> {
    let start = r.f64()?;
    if !start.is_finite() {
        return Err(ReadError::Value(format!(
            "startTime = {start} must be finite"
        )));
    }
    let tolerance = r.f64()?;
    if !(tolerance.is_finite() && tolerance > 0.0) {
        return Err(ReadError::Value(format!(
            "an invalid tolerance {tolerance}"
        )));
    }
    Ok((start, tolerance))
}
