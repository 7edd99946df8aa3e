//! The variable list: each variable checked against the standard's rules, and what is
//! generated from it (VARIABLES, vr::, start::, Params).

use super::lookup::lookup_items;
use super::xml::{Md, ScalarVariable, Typed};
use super::{camel, fail};
use std::collections::{BTreeMap, BTreeSet, HashSet};
use std::fmt::Write as _;

/// A min or max attribute as Rust (`1e-3`; none: the infinity `open`); it must be a finite
/// number.
fn bound(name: &str, what: &str, v: &Option<String>, open: &str) -> String {
    match v {
        None => open.into(),
        Some(s) => match s.parse::<f64>() {
            Ok(x) if x.is_finite() => format!("{x:?}"),
            _ => fail(format!("{name}: {what} = {s:?} is not a finite number")),
        },
    }
}

/// What the variable list gives: the generated table, constants and lookup entries, and
/// the ModelStructure the standard requires of it.
#[derive(Default)]
pub(super) struct Variables {
    table: String,
    pub(super) vrs: String,
    starts: String,
    /// (type, vr) -> index into VARIABLES, for the lookup tables
    pub(super) by_type: BTreeMap<&'static str, Vec<(u32, usize)>>,
    seen: HashSet<(&'static str, u32)>,
    /// 1-based indices of the derivatives, outputs and required initial unknowns
    pub(super) derivatives: BTreeSet<usize>,
    pub(super) outputs: BTreeSet<usize>,
    pub(super) initial_unknowns: BTreeSet<usize>,
    /// The parameters (causality="parameter"), in XML order, for the generated `Params`
    params: Vec<Param>,
}

/// One parameter of the generated `Params` record.
struct Param {
    /// Its Rust name (the field and the vr:: and start:: constants).
    id: String,
    /// Its base type (Real, Integer, an Enumeration too, or Boolean) and the Rust type of
    /// its values (also the name of the state writer's method).
    ty: (&'static str, &'static str),
    description: String,
}

/// The base type, its element and the Rust type of a variable's values.
pub(super) fn base_type(v: &ScalarVariable) -> (&'static str, &Typed, &'static str) {
    match (&v.real, &v.integer, &v.boolean, &v.string, &v.enumeration) {
        (Some(e), None, None, None, None) => ("Real", e, "f64"),
        (None, Some(e), None, None, None) => ("Integer", e, "i32"),
        (None, None, Some(e), None, None) => ("Boolean", e, "bool"),
        (None, None, None, Some(e), None) => ("String", e, "&str"),
        (None, None, None, None, Some(e)) => ("Integer", e, "i32"),
        _ => fail(format!("{}: needs exactly one type element", v.name)),
    }
}

/// The initial attribute, with the standard's default for the causality.
fn initial_of<'a>(v: &'a ScalarVariable, causality: &str, el: &Typed) -> &'a str {
    match (v.initial.as_deref(), causality) {
        (Some(x), _) => x,
        (None, "parameter") => "exact",
        (None, "calculatedParameter") => "calculated",
        (None, "output") | (None, "local") if el.start.is_some() => "exact",
        (None, "output") | (None, "local") => "calculated",
        _ => "none",
    }
}

/// The Rust name of a variable: der(V) -> der_V.
pub(super) fn ident(name: &str) -> String {
    match name.strip_prefix("der(").and_then(|r| r.strip_suffix(')')) {
        Some(state) => format!("der_{state}"),
        None => name.to_string(),
    }
    .replace(['.', '[', ']', ','], "_")
}

/// The start value as a Rust literal of `rust_ty`.
fn start_literal(v: &ScalarVariable, s: &str, rust_ty: &str) -> String {
    let bad = format!("{}: bad start", v.name);
    match rust_ty {
        "f64" => format!("{:?}", s.parse::<f64>().unwrap_or_else(|_| fail(bad))),
        "i32" => s.parse::<i32>().unwrap_or_else(|_| fail(bad)).to_string(),
        "bool" => match s {
            "true" | "1" => "true".into(),
            "false" | "0" => "false".into(),
            _ => fail(bad),
        },
        _ => format!("{s:?}"),
    }
}

impl Variables {
    pub(super) fn collect(md: &Md) -> Variables {
        let mut vars = Variables::default();
        let n = md.model_variables.variables.len();
        for (i, v) in md.model_variables.variables.iter().enumerate() {
            vars.add(i, v, n);
        }
        vars
    }

    /// Checks variable `i` (0-based) and records it.
    fn add(&mut self, i: usize, v: &ScalarVariable, n: usize) {
        let causality = v.causality.as_deref().unwrap_or("local");
        let variability = v.variability.as_deref().unwrap_or("continuous");
        let (ty, el, rust_ty) = base_type(v);
        let initial = initial_of(v, causality, el);
        check_variable(v, ty, el, initial, causality);
        check_position(&v.name, v.value_reference, i + 1);
        if !self.seen.insert((ty, v.value_reference)) {
            fail(format!(
                "{}: value reference {} of type {ty} used twice",
                v.name, v.value_reference
            ));
        }
        self.by_type
            .entry(ty)
            .or_default()
            .push((v.value_reference, i));
        self.record_structure(i + 1, v, el, ty, initial, causality, n);
        self.emit(v, el, ty, rust_ty, causality, variability, initial);
    }

    /// What ModelStructure must list for variable `index` (1-based).
    #[allow(clippy::too_many_arguments)]
    fn record_structure(
        &mut self,
        index: usize,
        v: &ScalarVariable,
        el: &Typed,
        ty: &str,
        initial: &str,
        causality: &str,
        n: usize,
    ) {
        if let Some(state) = el.derivative {
            self.derivatives.insert(index);
            if state == 0 || state > n {
                fail(format!(
                    "{}: derivative={state} is not a variable index",
                    v.name
                ));
            }
            if ty != "Real" || matches!(initial, "approx" | "calculated") {
                self.initial_unknowns.insert(index);
            }
        }
        if causality == "output" {
            self.outputs.insert(index);
        }
        if (causality == "output" && matches!(initial, "approx" | "calculated"))
            || causality == "calculatedParameter"
        {
            self.initial_unknowns.insert(index);
        }
    }

    /// The variable's VarInfo entry, its vr:: constant and its start:: constant.
    #[allow(clippy::too_many_arguments)]
    fn emit(
        &mut self,
        v: &ScalarVariable,
        el: &Typed,
        ty: &str,
        rust_ty: &str,
        causality: &str,
        variability: &str,
        initial: &str,
    ) {
        let declared = match &el.declared_type {
            Some(t) => format!("Some({t:?})"),
            None => "None".into(),
        };
        writeln!(
            self.table,
            "    VarInfo {{ name: {:?}, vr: {}, ty: VarType::{ty}, causality: Causality::{}, variability: Variability::{}, initial: Initial::{}, declared_type: {declared}, unit: {:?}, start: {:?}, min: {}, max: {}, description: {:?}, settable_fmi2: fmi2_settable(Causality::{2}, Variability::{3}, Initial::{4}), settable_fmi3: fmi3_settable(Causality::{2}, Variability::{3}, Initial::{4}) }},",
            v.name,
            v.value_reference,
            camel(causality),
            camel(variability),
            camel(initial),
            el.unit.clone().unwrap_or_default(),
            el.start.clone().unwrap_or_default(),
            bound(&v.name, "min", &el.min, "f64::NEG_INFINITY"),
            bound(&v.name, "max", &el.max, "f64::INFINITY"),
            v.description.clone().unwrap_or_default()
        )
        .unwrap();
        let id = ident(&v.name);
        let doc = v.description.as_deref().unwrap_or("");
        if causality == "parameter" {
            self.params.push(Param {
                id: id.clone(),
                ty: match rust_ty {
                    "f64" => ("Real", "f64"),
                    "i32" => ("Integer", "i32"),
                    "bool" => ("Boolean", "bool"),
                    _ => fail(format!(
                        "{}: a {ty} parameter has no place in Params",
                        v.name
                    )),
                },
                description: doc.to_string(),
            });
        }
        writeln!(self.vrs, "    /// `{}`: {doc}", v.name).unwrap();
        writeln!(self.vrs, "    pub const {id}: u32 = {};", v.value_reference).unwrap();
        if let Some(s) = &el.start {
            let lit = start_literal(v, s, rust_ty);
            writeln!(self.starts, "    pub const {id}: {rust_ty} = {lit};").unwrap();
        }
    }

    /// VARIABLES, the lookup tables and function, vr:: and start::.
    pub(super) fn items(&self) -> String {
        let n = self.table.lines().count();
        let mut out = format!(
            "/// Every ScalarVariable, in XML order (index i + 1).\npub static VARIABLES: [VarInfo; {n}] = [\n{}];\n",
            self.table
        );
        out.push_str(&lookup_items(&self.by_type));
        writeln!(
            out,
            "/// Value references by variable name.\n#[allow(non_upper_case_globals, dead_code)]\npub mod vr {{\n{}}}",
            self.vrs
        )
        .unwrap();
        writeln!(
            out,
            "/// Start values by variable name.\n#[allow(non_upper_case_globals, dead_code)]\npub mod start {{\n{}}}",
            self.starts
        )
        .unwrap();
        out.push_str(&params_items(&self.params));
        out
    }
}

/// The generated `Params` (see [`params_items`]) around its field list.
const PARAMS: &str = "
/// The parameters of the XML (causality=\"parameter\"), in XML order, as the user set them.
/// What a value may be is the layer's to check (the XML's range) and the model's (its
/// physics): `Params` only holds it.
#[derive(Clone, Copy, Debug, PartialEq)]
#[allow(non_snake_case)]
pub struct Params {
@FIELDS@}

/// A parameter's value, by its base type (an Enumeration is an Integer).
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Value {
    Real(f64),
    Integer(i32),
    Boolean(bool),
}

#[allow(dead_code, clippy::match_single_binding)]
impl Params {
    /// The start values of the XML.
    pub const START: Params = Params {
@START@    };
@ACCESS@
    /// Writes every parameter, in XML order: its part of the serialized state.
    pub fn save(&self, w: &mut Writer) {
@SAVE@    }

    /// Reads every parameter in the order [`Params::save`] writes them and hands each to
    /// `set`, which checks and keeps it.
    pub fn load(
        r: &mut Reader<'_>,
        mut set: impl FnMut(u32, Value) -> Result<(), ReadError>,
    ) -> Result<(), ReadError> {
@LOAD@        Ok(())
    }

    /// [`Params::load`] into the model `m`: each parameter set as a host would set it (a
    /// Real within its XML range first), so the model's own rules check it.
    pub fn load_into<M: Model>(r: &mut Reader<'_>, m: &mut M) -> Result<(), ReadError> {
        Self::load(r, |vr, v| match v {
            Value::Real(x) => load_real(m, vr, x),
            Value::Integer(i) => Ok(m.set_integer(vr, i)?),
            Value::Boolean(b) => Ok(m.set_boolean(vr, b)?),
        })
    }
}
";

/// The value of a parameter of one base type by value reference, to read and to set.
const ACCESS: &str = "
    /// The @TY@ parameter with value reference `r`; None if `r` is not one.
    #[inline]
    pub fn @GET@(&self, r: u32) -> Option<@RUST@> {
        Some(match r {
@ARMS@            _ => return None,
        })
    }

    /// Where the @TY@ parameter with value reference `r` is kept; None if `r` is not one.
    #[inline]
    pub fn @GET@_mut(&mut self, r: u32) -> Option<&mut @RUST@> {
        Some(match r {
@MUT_ARMS@            _ => return None,
        })
    }
";

/// `Params`, the parameters of the XML as one record (the [`PARAMS`] template): the
/// struct with its start values, the value of each by value reference, and its part of the
/// serialized state.
fn params_items(params: &[Param]) -> String {
    let each = |f: &dyn Fn(&Param) -> String| params.iter().map(f).collect::<String>();
    let mut access = String::new();
    for (ty, rust_ty, get) in [
        ("Real", "f64", "real"),
        ("Integer", "i32", "integer"),
        ("Boolean", "bool", "boolean"),
    ] {
        let mine: Vec<&Param> = params.iter().filter(|p| p.ty.0 == ty).collect();
        let arms = |value: &str| -> String {
            let arm = |p: &&Param| format!("            vr::{0} => {value}self.{0},\n", p.id);
            mine.iter().map(arm).collect()
        };
        access += &ACCESS
            .replace("@MUT_ARMS@", &arms("&mut "))
            .replace("@ARMS@", &arms(""))
            .replace("@TY@", ty)
            .replace("@GET@", get)
            .replace("@RUST@", rust_ty);
    }
    PARAMS
        .replace(
            "@FIELDS@",
            &each(&|p| format!("    /// {}\n    pub {}: {},\n", p.description, p.id, p.ty.1)),
        )
        .replace(
            "@START@",
            &each(&|p| format!("        {0}: start::{0},\n", p.id)),
        )
        .replace("@ACCESS@", &access)
        .replace(
            "@SAVE@",
            &each(&|p| format!("        w.{}(self.{});\n", p.ty.1, p.id)),
        )
        .replace(
            "@LOAD@",
            &each(&|p| {
                format!(
                    "        set(vr::{}, Value::{}(r.{}()?))?;\n",
                    p.id, p.ty.0, p.ty.1
                )
            }),
        )
}

/// The rules of the standard (and of fmpy's validator) for one variable.
/// Every variable's value reference is its 1-based `position` in ModelVariables, and an
/// FMI 3.0 array's follows the scalars in the order declared. FMI 3.0 lists ModelStructure
/// dependencies by value reference; OMSimulator reads them as positions and refuses an FMU
/// where the two differ (or links the wrong variables where they happen to be in range).
/// With the two equal, both readings agree; FMI 2.0 allows any value references, so the
/// same numbers serve both versions.
pub(super) fn check_position(name: &str, vr: u32, position: usize) {
    if vr as usize != position {
        fail(format!(
            "{name}: value reference {vr} must be its 1-based position {position} \
             (FMI 3.0 dependencies, read as positions by OMSimulator)"
        ));
    }
}

fn check_variable(v: &ScalarVariable, ty: &str, el: &Typed, initial: &str, causality: &str) {
    if ty != "Real" && v.variability.is_none() {
        fail(format!(
            "{}: non-Real variables must state their variability",
            v.name
        ));
    }
    if v.description.as_deref().unwrap_or("").is_empty() {
        fail(format!("{}: every variable needs a description", v.name));
    }
    let needs_start = matches!(initial, "exact" | "approx") || causality == "input";
    if needs_start != el.start.is_some() {
        fail(format!(
            "{}: start value present iff initial is exact/approx or input",
            v.name
        ));
    }
}
