//! The FMUs under test, for the tests that every model goes through from one machinery
//! (the state tables, misuse, fuzzing, the reentrant logger): each model's in-process exports,
//! its generated description, and the few facts those tests need that a description does not
//! say (which output moves after a step, which invariants its outputs keep).

#![allow(non_snake_case)]

use crate::common::host::{api, Api, Fmu};
use crate::common::host3::{api3, Api3, Fmu3};
use parachute::fmi::vars::{Causality, Description, VarInfo, VarType};
use parachute::physics::force::RISE;
use parachute::{parachute_description, parachute_force_description};

/// The invariants of one model's [`Subject::outputs`] (values in that order): `tau` is the
/// time since the start, `before` the values after the previous step of an unbroken run
/// (None after anything else), `stepped` whether the values follow a successful doStep.
pub type Invariants =
    fn(now: &[f64], before: Option<&[f64]>, tau: f64, stepped: bool) -> Result<(), String>;

/// One model's FMI 2.0 and FMI 3.0 exports with what the generic tests need to drive it.
pub struct Subject {
    pub name: &'static str,
    pub api: Api,
    pub api3: Api3,
    pub description: &'static Description,
    /// An output that is positive and finite after 0.5 s of Co-Simulation from the start
    /// values (how a test sees that an instance runs again after fmi2Reset).
    pub progress: u32,
    /// A Real parameter and a valid value of it other than its start.
    pub parameter: (u32, f64),
    /// (unknown, known) of a declared partial derivative, if the XML declares
    /// providesDirectionalDerivative.
    pub partial: Option<(u32, u32)>,
    /// The XML's maxOutputDerivativeOrder (Co-Simulation).
    pub max_output_derivative_order: i32,
    /// The Real inputs, each with a range of plausible values (lo, hi).
    pub inputs: &'static [(u32, f64, f64)],
    /// The outputs whose [`Subject::invariants`] the fuzz test checks.
    pub outputs: &'static [u32],
    pub invariants: Invariants,
}

impl Subject {
    /// Parachute.fmu: the payload and its canopy.
    pub fn parachute() -> Subject {
        use parachute_description::vr;
        Subject {
            name: "Parachute",
            api: api("Parachute"),
            api3: api3("Parachute"),
            description: &parachute_description::DESCRIPTION,
            progress: vr::x,
            parameter: (vr::m, 250.0),
            partial: Some((vr::F_D, vr::V)),
            max_output_derivative_order: 2,
            inputs: &[],
            outputs: &[vr::V, vr::x, vr::F_D, vr::F_max, vr::t_O],
            invariants: descent,
        }
    }

    /// ParachuteForce.fmu: the canopy as a force element.
    pub fn force() -> Subject {
        use parachute_force_description::vr;
        Subject {
            name: "ParachuteForce",
            api: api("ParachuteForce"),
            api3: api3("ParachuteForce"),
            description: &parachute_force_description::DESCRIPTION,
            progress: vr::F_D,
            parameter: (vr::m, 250.0),
            partial: Some((vr::F_D, vr::v_z)),
            max_output_derivative_order: 1,
            inputs: &[
                (vr::v_x, -150.0, 150.0),
                (vr::v_y, -150.0, 150.0),
                (vr::v_z, -150.0, 150.0),
                (vr::rho, 0.05, 1.5),
            ],
            outputs: &[vr::F_x, vr::F_y, vr::F_z, vr::F_D, vr::F_max, vr::t_O],
            invariants: drag,
        }
    }

    /// ParachuteDescent.fmu: the whole descent under a drogue and a main.
    pub fn descent() -> Subject {
        use parachute::parachute_descent_description::vr;
        Subject {
            name: "ParachuteDescent",
            api: api("ParachuteDescent"),
            api3: api3("ParachuteDescent"),
            description: &parachute::parachute_descent_description::DESCRIPTION,
            progress: vr::x,
            parameter: (vr::m, 250.0),
            partial: None,
            max_output_derivative_order: 0,
            inputs: &[],
            outputs: &[
                vr::h,
                vr::v_z,
                vr::drogue_F_max,
                vr::main_F_max,
                vr::main_t_O,
            ],
            invariants: landing,
        }
    }

    /// Every model of modelDescription/ (`parachute::with_models!`): each with its facts
    /// below, or (a model not named there) with those [`Subject::read_off`] its description.
    pub fn all() -> Vec<Subject> {
        macro_rules! all {
            ($(($id:ident, $binding:ident, $description:ident)),* $(,)?) => {
                vec![$(match stringify!($id) {
                    "Parachute" => Subject::parachute(),
                    "ParachuteForce" => Subject::force(),
                    "ParachuteDescent" => Subject::descent(),
                    id => Subject::read_off(id, &parachute::$description::DESCRIPTION),
                }),*]
            };
        }
        let all = parachute::with_models!(all);
        // Under Miri (the C-ABI tests, stage 3), ParachuteDescent is left out: each of its
        // initializations integrates a whole 200 s descent, minutes under Miri, and it has
        // no unsafe code of its own; the layer's, which is generic, runs under Miri with
        // the other two models, and the descent's C ABI runs natively and under ASan
        #[cfg(miri)]
        let all = all
            .into_iter()
            .filter(|s| s.name != "ParachuteDescent")
            .collect();
        all
    }

    /// A model's facts as its description gives them: its first Real output as progress,
    /// its first Real parameter with a start value (half again, inside its range) as the
    /// parameter to set, its Real inputs over their start value ± 1, its Real outputs
    /// checked for finite values; no partial derivative and no output derivative (where its
    /// XML declares them, `each_subject_states_its_xmls_capabilities` fails until the model
    /// is named in [`Subject::all`] with its facts).
    fn read_off(id: &'static str, description: &'static Description) -> Subject {
        let vars = description.variables;
        let real = |c: Causality| {
            vars.iter()
                .filter(move |v| v.ty == VarType::Real && v.causality == c)
        };
        let p = real(Causality::Parameter)
            .find(|v| v.start.parse::<f64>().is_ok())
            .expect("a Real parameter");
        let start: f64 = p.start.parse().unwrap();
        let inputs = real(Causality::Input)
            .map(|v| {
                let x: f64 = v.start.parse().unwrap_or(0.0);
                (v.vr, (x - 1.0).max(v.min), (x + 1.0).min(v.max))
            })
            .collect::<Vec<_>>();
        let outputs: Vec<u32> = real(Causality::Output).map(|v| v.vr).collect();
        Subject {
            name: id,
            api: api(id),
            api3: api3(id),
            description,
            progress: outputs[0],
            parameter: (p.vr, (1.5 * start).clamp(p.min, p.max)),
            partial: None,
            max_output_derivative_order: 0,
            inputs: Vec::leak(inputs),
            outputs: Vec::leak(outputs),
            invariants: finite,
        }
    }

    /// The value references of the variables of base type `ty`.
    pub fn vrs(&self, ty: VarType) -> Vec<u32> {
        self.of(|v| v.ty == ty)
    }

    /// The value reference of the variable called `name`, or else of the canopy's (in a
    /// model with two, the main's: `main_<name>`).
    pub fn vr(&self, name: &str) -> u32 {
        let main = format!("main_{name}");
        let found = self.of(|v| v.name == name);
        let canopy = self.of(|v| v.name == main);
        *found
            .first()
            .or(canopy.first())
            .unwrap_or_else(|| panic!("{}: no {name}", self.name))
    }

    /// The Real parameters, with their names.
    pub fn real_parameters(&self) -> Vec<(&'static str, u32)> {
        let d = self.description;
        d.variables
            .iter()
            .filter(|v| v.ty == VarType::Real && v.causality == Causality::Parameter)
            .map(|v| (v.name, v.vr))
            .collect()
    }

    /// The value references of the variables of base type `ty` and causality `c`.
    pub fn of_causality(&self, ty: VarType, c: Causality) -> Vec<u32> {
        self.of(|v| v.ty == ty && v.causality == c)
    }

    /// A variable of base type `ty` and causality `c` (the first in XML order).
    pub fn first(&self, ty: VarType, c: Causality) -> u32 {
        let found = self.of_causality(ty, c);
        *found
            .first()
            .unwrap_or_else(|| panic!("{}: no {ty:?} {c:?}", self.name))
    }

    fn of(&self, keep: impl Fn(&VarInfo) -> bool) -> Vec<u32> {
        let vars = self.description.variables.iter();
        vars.filter(|v| keep(v)).map(|v| v.vr).collect()
    }

    /// An FMI 3.0 Co-Simulation (`me` false) or Model Exchange instance.
    pub fn instance3(&self, me: bool) -> Fmu3<'_> {
        Fmu3::new(&self.api3, me)
    }

    /// Instantiates a Co-Simulation (`me` false) or Model Exchange instance.
    pub fn instance(&self, me: bool) -> Fmu<'_> {
        if me {
            Fmu::new_me(&self.api)
        } else {
            Fmu::new(&self.api)
        }
    }
}

/// Any model: every output finite.
fn finite(now: &[f64], _before: Option<&[f64]>, _tau: f64, _stepped: bool) -> Result<(), String> {
    match now.iter().all(|v| v.is_finite()) {
        true => Ok(()),
        false => Err(format!("{now:?}")),
    }
}

/// Parachute: V and x finite, x non-decreasing while V > 0, 0 <= F_D <= F_max, t_O <= t.
fn descent(now: &[f64], before: Option<&[f64]>, tau: f64, _stepped: bool) -> Result<(), String> {
    let &[V, x, F_D, F_max, t_O] = now else {
        return Err(format!("{now:?}"));
    };
    let fine = V.is_finite() && x.is_finite() && F_D >= 0.0 && F_max >= F_D;
    if !fine || t_O > tau * (1.0 + 1e-12) + 1e-12 {
        return Err(format!(
            "V {V} x {x} F_D {F_D} F_max {F_max} t_O {t_O} at {tau}"
        ));
    }
    match before {
        Some(&[V0, x0, ..]) if V0 > 0.0 && V > 0.0 && x < x0 => {
            Err(format!("x fell from {x0} to {x}"))
        }
        _ => Ok(()),
    }
}

/// ParachuteForce: F finite with |F| = F_D >= 0 (to 1e-12 relative: one square root and
/// three squares); after a step F_D <= F_max·(1 + RISE) (F_max is the running maximum to
/// the documented share RISE) and F_max never falls; t_O <= t. In Model Exchange F_max is
/// the largest F_D over accepted points, so F_D may exceed it between them.
fn drag(now: &[f64], before: Option<&[f64]>, tau: f64, stepped: bool) -> Result<(), String> {
    let &[F_x, F_y, F_z, F_D, F_max, t_O] = now else {
        return Err(format!("{now:?}"));
    };
    let norm = (F_x * F_x + F_y * F_y + F_z * F_z).sqrt();
    let fine = now.iter().all(|v| v.is_finite()) && F_D >= 0.0;
    let peak = !stepped || F_max * (1.0 + RISE) >= F_D;
    if !fine || !peak || (norm - F_D).abs() > 1e-12 * F_D || t_O > tau * (1.0 + 1e-12) + 1e-12 {
        return Err(format!(
            "F ({F_x}, {F_y}, {F_z}) F_D {F_D} F_max {F_max} t_O {t_O} at {tau}"
        ));
    }
    match before {
        Some(&[.., F_max0, _]) if F_max < F_max0 => {
            Err(format!("F_max fell from {F_max0} to {F_max}"))
        }
        _ => Ok(()),
    }
}

/// The capability facts a Subject repeats from its XML (the model's one source) agree with it.
#[test]
fn each_subject_states_its_xmls_capabilities() {
    let root = std::path::Path::new(env!("CARGO_MANIFEST_DIR"));
    for s in Subject::all() {
        let xml =
            std::fs::read_to_string(root.join(format!("modelDescription/{}.xml", s.name))).unwrap();
        let partials = xml.contains(r#"providesDirectionalDerivative="true""#);
        assert_eq!(s.partial.is_some(), partials, "{}", s.name);
        let order = format!(
            r#"maxOutputDerivativeOrder="{}""#,
            s.max_output_derivative_order
        );
        assert!(xml.contains(&order), "{}: {order}", s.name);
        assert!(
            xml.contains(&format!(r#"modelIdentifier="{}""#, s.name)),
            "{}",
            s.name
        );
    }
}

/// ParachuteDescent: [h, v_z, drogue_F_max, main_F_max, main_t_O], finite; h never below the
/// ground (to rounding: the touchdown is located to the last double); the peaks never fall
/// within an unbroken run.
fn landing(now: &[f64], before: Option<&[f64]>, _tau: f64, _stepped: bool) -> Result<(), String> {
    finite(now, before, 0.0, false)?;
    if now[0] < -1e-9 {
        return Err(format!("h = {} below the ground", now[0]));
    }
    if let Some(b) = before {
        if now[2] < b[2] || now[3] < b[3] {
            return Err(format!("a peak fell: {b:?} -> {now:?}"));
        }
    }
    Ok(())
}
