//! The canopy block (modelDescription/blocks/Canopy.xml) as the physics reads it: one path
//! for every model that includes it, whatever its prefix and value references; and the
//! over-inflation block (blocks/Overshoot.xml) of the models whose canopies may overshoot.

use crate::blocks::{Canopy, CanopyVrs, Overshoot, OvershootVrs};
use crate::fmi::model::{Error, Reason};
use crate::fmi::vars::{VarInfo, VarType};
use crate::physics::params::CanopyChoice;
use crate::physics::reefing::{Overshoot as Over, Reefing};
use crate::physics::rules::{fraction, non_negative, positive, zero_or_at_least, ParamError};
use crate::physics::Canopy as Table1;

impl Canopy {
    /// The canopy chosen: Table 1's row `canopy_no` (when not 0) or `canopy`, with each
    /// override that is switched on, and the reefed stages.
    pub fn choice(&self) -> CanopyChoice {
        CanopyChoice {
            canopy: if self.canopy_no != 0 {
                self.canopy_no
            } else {
                self.canopy
            },
            D0: self.use_D0.then_some(self.D0_user),
            CD0: self.use_CD0.then_some(self.CD0_user),
            n: self.use_n.then_some(self.n_user),
            beta: self.use_beta.then_some(self.beta_user),
            CDA_i: self.CDA_i,
            reefing: Reefing::from_parameters(
                self.reef_stages,
                [self.reef_ratio_1, self.reef_ratio_2, self.reef_ratio_3],
                [self.reef_time_1, self.reef_time_2, self.reef_time_3],
                [self.reef_n_1, self.reef_n_2, self.reef_n_3],
                [self.reef_beta_1, self.reef_beta_2, self.reef_beta_3],
            ),
        }
    }
}

impl Overshoot {
    /// The canopy chosen with `self`'s over-inflation: the full canopy's (Cx, t_x) and each
    /// reefed stage's (reef_Cx_k, reef_t_x_k).
    pub fn on(&self, c: CanopyChoice) -> CanopyChoice {
        let over = |Cx, t_x| Over { Cx, t_x };
        CanopyChoice {
            reefing: c.reefing.with_overshoot(
                over(self.Cx, self.t_x),
                [
                    over(self.reef_Cx_1, self.reef_t_x_1),
                    over(self.reef_Cx_2, self.reef_t_x_2),
                    over(self.reef_Cx_3, self.reef_t_x_3),
                ],
            ),
            ..c
        }
    }
}

impl CanopyVrs {
    /// The stage peak `r` (F_max_k or t_O_k): the stage (0 for the first) and whether it is
    /// the force (or its instant); None for any other variable.
    #[inline]
    pub fn stage_output(&self, r: u32) -> Option<(usize, bool)> {
        let F = [self.F_max_1, self.F_max_2, self.F_max_3, self.F_max_4];
        let T = [self.t_O_1, self.t_O_2, self.t_O_3, self.t_O_4];
        let at = |list: [u32; 4]| list.iter().position(|&x| x == r);
        at(F)
            .map(|k| (k, true))
            .or_else(|| at(T).map(|k| (k, false)))
    }

    /// The block's rule for its Real `r`, beyond the XML's range, if it has one of its own:
    /// (CDA)_i may be 0; a reefed stage's n or beta is 0 (the canopy's own) or at least the
    /// least n_user or beta_user the XML allows (so that no stage fills in a time that
    /// underflows); a reefed stage's area ratio is below 1.
    fn rule(
        &self,
        r: u32,
        name: &'static str,
        v: f64,
        lookup: Lookup,
    ) -> Option<Result<f64, ParamError>> {
        let least = |of: u32| lookup(VarType::Real, of).map_or(0.0, |x| x.min);
        let n = [self.reef_n_1, self.reef_n_2, self.reef_n_3];
        let beta = [self.reef_beta_1, self.reef_beta_2, self.reef_beta_3];
        let ratio = [self.reef_ratio_1, self.reef_ratio_2, self.reef_ratio_3];
        Some(if r == self.CDA_i {
            non_negative(name, v)
        } else if n.contains(&r) {
            zero_or_at_least(name, v, "the canopy's n", least(self.n_user))
        } else if beta.contains(&r) {
            zero_or_at_least(name, v, "the canopy's beta", least(self.beta_user))
        } else if ratio.contains(&r) {
            fraction(name, v)
        } else {
            return None;
        })
    }
}

impl OvershootVrs {
    /// The rule for the value `v` of the Real parameter `r` (named `name`) if it is one of
    /// this block's: a factor finite and >= 1, a time finite and >= 0 (that a factor > 1
    /// has a time > 0 is checked when the stages are built).
    pub fn rule(&self, r: u32, name: &'static str, v: f64) -> Option<Result<f64, ParamError>> {
        let factors = [self.Cx, self.reef_Cx_1, self.reef_Cx_2, self.reef_Cx_3];
        let times = [self.t_x, self.reef_t_x_1, self.reef_t_x_2, self.reef_t_x_3];
        Some(if factors.contains(&r) {
            if v.is_finite() && v >= 1.0 {
                Ok(v)
            } else {
                Err(ParamError::Overshoot { name, Cx: v })
            }
        } else if times.contains(&r) {
            non_negative(name, v)
        } else {
            return None;
        })
    }
}

/// The value-reference lookup of a model's description (`Description::lookup`).
pub type Lookup = fn(VarType, u32) -> Option<&'static VarInfo>;

/// The rule for the value `v` of a Real parameter `r` of a model with the canopy blocks
/// `canopies` (`lookup` its description's), beyond its XML range: a canopy's own rule
/// where it has one (see [`CanopyVrs`]), > 0 for every other (the models' own Reals with a
/// rule of their own match them first). Messages name the variable.
pub fn checked_real(
    canopies: &[CanopyVrs],
    lookup: Lookup,
    r: u32,
    v: f64,
) -> Result<f64, ParamError> {
    let name = lookup(VarType::Real, r).map_or("?", |x| x.name);
    canopies
        .iter()
        .find_map(|c| c.rule(r, name, v, lookup))
        .unwrap_or_else(|| positive(name, v))
}

/// The rule for the value `v` of an Integer parameter `r` of a model with the canopy blocks
/// `canopies`: a canopy is a Table 1 number, `canopy_no` one too or 0 (use `canopy`);
/// reef_stages is checked with the other reefing parameters when the descent is built.
pub fn checked_integer(canopies: &[CanopyVrs], r: u32, v: i32) -> Result<i32, Error> {
    if canopies.iter().any(|c| c.canopy == r) {
        Table1::checked(v).map_err(|e| Error::invalid(Reason::text(e)))
    } else if canopies.iter().any(|c| c.canopy_no == r) {
        Table1::checked_no(v).map_err(|e| Error::invalid(Reason::text(e)))
    } else {
        Ok(v)
    }
}

#[cfg(test)]
mod tests {
    use crate::fmi::model::{CoSimulation, Interface, Model};
    use crate::parachute::ParachuteModel;
    use crate::parachute_force::ParachuteForceModel;

    /// Sets the same canopy on any model through its canopy block's value references.
    fn reefed<M: Model>(m: &mut M, c: &crate::blocks::CanopyVrs, reef_n_1: f64) {
        m.set_integer(c.canopy, 5).unwrap();
        m.set_integer(c.reef_stages, 1).unwrap();
        m.set_real(c.reef_n_1, reef_n_1).unwrap();
    }

    /// t_f is the first stage's fill time in both models: Eq. 2 with reef_n_1 when a reefed
    /// design gives one, and with the canopy's n otherwise; the same design (100 kg sized at
    /// 1.2 kg/m3 for 10 m/s, line stretch at 100 m/s) gives the same t_f in each.
    #[test]
    fn t_f_is_the_first_stages_fill_time_in_both_models() {
        use crate::parachute_description::{block_vr as p_vr, vr as p};
        use crate::parachute_force_description::{block_vr as f_vr, vr as f};
        for reef_n_1 in [0.0, 3.0] {
            let mut a = ParachuteModel::new();
            reefed(&mut a, &p_vr::canopy, reef_n_1);
            a.exit_initialization_mode(Interface::CoSimulation, &mut |_, _| {})
                .unwrap();
            let mut b = ParachuteForceModel::new();
            reefed(&mut b, &f_vr::canopy, reef_n_1);
            b.set_real(f::v_z, 100.0).unwrap();
            b.exit_initialization_mode(Interface::CoSimulation, &mut |_, _| {})
                .unwrap();
            b.do_step(1e-3, &mut |_, _| {}).unwrap();
            let (D0, n) = (a.get_real(p::D0).unwrap(), a.get_real(p::n).unwrap());
            let n_1 = if reef_n_1 > 0.0 { reef_n_1 } else { n };
            let t_f = a.get_real(p::t_f).unwrap();
            assert_eq!(t_f, n_1 * D0 / 100.0, "reef_n_1 = {reef_n_1}");
            assert_eq!(b.get_real(f::t_f).unwrap(), t_f, "reef_n_1 = {reef_n_1}");
        }
    }

    /// The extremes the layer and the models once treated two ways are refused where they
    /// are set, the same in both models, naming the parameter: a cut or an area ratio below
    /// the declared minimum, an area ratio of 1, a reefed stage's n or beta between 0 and
    /// the least n_user or beta_user; 0 for n and beta (the canopy's) and the least values
    /// are accepted and run.
    #[test]
    fn a_stages_extremes_are_refused_where_they_are_set_in_both_models() {
        fn check<M: CoSimulation>(c: &crate::blocks::CanopyVrs, g: u32) {
            use crate::fmi2::instance::Instance;
            let fresh =
                || Instance::<M>::new(Interface::CoSimulation, Box::new(|_, _, _| {}), false);
            let named = |r: u32| {
                (M::DESCRIPTION.lookup)(crate::fmi::vars::VarType::Real, r)
                    .unwrap()
                    .name
            };
            for (r, v) in [
                (c.reef_time_1, 5e-324),
                (c.reef_ratio_1, 1e-308),
                (c.reef_ratio_2, 1.0),
                (c.reef_n_1, 5e-324),
                (c.reef_n_3, 1e-3),
                (c.reef_beta_1, 1e-3),
            ] {
                let e = fresh().set_real(&[r], &[v]).unwrap_err().to_string();
                assert!(e.contains(named(r)), "{}: {e}", named(r));
            }
            let mut i = fresh();
            i.set_integer(&[c.reef_stages], &[2]).unwrap();
            let least = |of: u32| {
                (M::DESCRIPTION.lookup)(crate::fmi::vars::VarType::Real, of)
                    .unwrap()
                    .min
            };
            let lows = [
                (c.reef_time_1, least(c.reef_time_1)),
                (c.reef_ratio_1, least(c.reef_ratio_1)),
                (c.reef_n_1, least(c.n_user)),
                (c.reef_beta_1, least(c.beta_user)),
                (c.reef_n_2, 0.0),
            ];
            for (r, v) in lows {
                i.set_real(&[r], &[v]).unwrap();
            }
            i.setup_experiment(None, 0.0, None).unwrap();
            i.enter_initialization_mode().unwrap();
            i.exit_initialization_mode().unwrap();
            i.do_step(0.0, 0.5).unwrap();
            let mut out = [0.0];
            i.get_real(&[g], &mut out).unwrap();
            assert!(out[0].is_finite());
        }
        use crate::parachute_description::{block_vr as p_vr, vr as p};
        use crate::parachute_force_description::{block_vr as f_vr, vr as f};
        check::<ParachuteModel>(&p_vr::canopy, p::F_max_1);
        check::<ParachuteForceModel>(&f_vr::canopy, f::F_max_1);
    }
}
