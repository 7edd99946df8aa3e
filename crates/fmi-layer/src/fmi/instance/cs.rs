//! What an instance does in Co-Simulation: the step (its start, size and end checked),
//! input and output derivatives.

use super::types::{Instance, Version};
use crate::fmi::call::{CallError, CallResult, Done};
use crate::fmi::model::CoSimulation;
use crate::fmi::vars::{Causality, VarType};

impl<M: CoSimulation, V: Version> Instance<M, V> {
    /// fmi2DoStep: the step must start at the FMU's time (to rounding), have h > 0, end at a
    /// finite time after its start and at or before a defined stop time.
    #[inline]
    pub fn do_step(&mut self, t: f64, h: f64) -> CallResult {
        let t_end = self.check_step(t, h)?;
        self.step_to(t_end)
    }

    /// The model's step to `t_end` \[s\], an end [`Self::check_step`] accepted or an event
    /// within that step, exactly.
    #[inline]
    pub(crate) fn step_to(&mut self, t_end: f64) -> CallResult {
        self.with_events(|model, sink| model.do_step(t_end, sink))?;
        Ok(Done::Ok)
    }

    /// The end of the step (t, h) the master passed, if the step is one this instance can
    /// take (see [`Self::do_step`]).
    #[inline]
    pub(crate) fn check_step(&self, t: f64, h: f64) -> Result<f64, CallError> {
        let t_end = t + h;
        if !(t_end.is_finite() && h > 0.0) {
            return Err(CallError::Step(format!(
                "currentCommunicationPoint = {t} and communicationStepSize = {h} must be finite, h > 0, and end at a finite time"
            )));
        }
        if t_end == t {
            return Err(CallError::Step(format!(
                "communicationStepSize = {h:?} does not advance the time: {t} + h rounds to {t}"
            )));
        }
        let now = self.model.time();
        // a master that adds h as the FMU does passes the FMU's time exactly
        if t != now && (t - now).abs() > time_slack(t, now) {
            return Err(CallError::Step(format!(
                "currentCommunicationPoint = {t} is not the FMU's current time {now}"
            )));
        }
        if let Some(stop) = self.stop_time {
            if t_end > stop + time_slack(t_end, stop) {
                return Err(CallError::Step(format!(
                    "the step to {t_end} passes the defined stopTime = {stop}"
                )));
            }
        }
        Ok(t_end)
    }

    /// fmi2GetRealOutputDerivatives.
    pub fn output_derivatives(
        &mut self,
        vrs: &[u32],
        orders: &[i32],
        values: &mut [f64],
    ) -> CallResult {
        for ((vr, order), out) in vrs.iter().zip(orders).zip(values.iter_mut()) {
            let v = self.var(VarType::Real, *vr)?;
            if v.causality != Causality::Output {
                return Err(CallError::Variable(format!("{} is not an output", v.name)));
            }
            *out = self.model.output_derivative(*vr, *order)?;
        }
        Self::all_finite(vrs, values)
    }

    /// fmi2SetRealInputDerivatives.
    pub fn set_input_derivatives(
        &mut self,
        vrs: &[u32],
        orders: &[i32],
        values: &[f64],
    ) -> CallResult {
        for ((vr, order), value) in vrs.iter().zip(orders).zip(values) {
            let v = self.var(VarType::Real, *vr)?;
            if v.causality != Causality::Input {
                return Err(CallError::Step(format!("{} is not an input", v.name)));
            }
            if !value.is_finite() {
                return Err(CallError::Step(format!(
                    "the derivative of {} must be finite, not {value}",
                    v.name
                )));
            }
            self.model.set_input_derivative(*vr, *order, *value)?;
        }
        Ok(Done::Ok)
    }
}

/// Time comparisons accept this many ulps of the larger magnitude (a master's t + h).
fn time_slack(a: f64, b: f64) -> f64 {
    1e3 * f64::EPSILON * a.abs().max(b.abs()).max(1.0)
}
