//! The FMI 3.0 modelDescription of a model, written from its FMI 2.0 one (the one source):
//! the same variables, units, types, categories and structure under FMI 3.0's names
//! (ScalarVariable -> Float64/Int32/Boolean/Enumeration, SimpleType -> EnumerationType,
//! indices -> value references, the event indicators as ModelStructure/EventIndicator,
//! units through a Float64Type per unit).
//! Strict: an element or attribute it has no rule for stops the build, so a new FMI 2.0
//! attribute cannot silently vanish from the FMI 3.0 file.

use quick_xml::escape::escape;
use quick_xml::events::{BytesStart, Event};
use quick_xml::Reader;

/// What the conversion needs that the FMI 2.0 file gives by index.
pub struct Context<'a> {
    /// The value reference of each ScalarVariable, in XML order (index i + 1).
    pub vrs: &'a [u32],
    /// The value references of the event-indicator variables, in order.
    pub event_indicators: &'a [u32],
    /// The file it is written from, for the header comment.
    pub source: &'a str,
    /// The units of the Real variables: each becomes a Float64Type of that name and unit,
    /// which the variables name as their declaredType. (FMI 3.0 allows the unit on the
    /// variable too, but the `fmi` crate's schema, and so fmi-sim, refuses it there.)
    pub units: &'a [String],
    /// Whether the model has Model Exchange: Co-Simulation's Event Mode runs its event
    /// update, so only then does the CoSimulation element say hasEventMode="true".
    pub model_exchange: bool,
}

/// The name of the Float64Type of `unit`: not the unit itself, which may be a variable's
/// name too (the unit m and the mass m), and FMI 3.0 gives types and variables one namespace
/// (VDMCheck3: "TypeDefinition and Variable names overlap").
pub fn unit_type(unit: &str) -> String {
    format!("Float64 [{unit}]")
}

/// A ModelStructure entry's dependencies and their kinds (None: not given).
type Deps = (Option<Vec<String>>, Option<Vec<String>>);

/// An element's attributes, unescaped, in source order.
fn attributes(e: &BytesStart<'_>) -> Result<Vec<(String, String)>, String> {
    e.attributes()
        .map(|a| {
            let a = a.map_err(|e| e.to_string())?;
            let key = String::from_utf8_lossy(a.key.as_ref()).into_owned();
            let value = a.unescape_value().map_err(|e| e.to_string())?.into_owned();
            Ok((key, value))
        })
        .collect()
}

/// ` key="value"` for each attribute, escaped.
fn attrs_text(attrs: &[(String, String)]) -> String {
    attrs
        .iter()
        .map(|(k, v)| format!(" {k}=\"{}\"", escape(v.as_str())))
        .collect()
}

/// The FMI 3.0 attributes of the root and interface elements: each FMI 2.0 attribute kept,
/// renamed, negated or dropped (with why), unknown ones refused.
fn header_attrs(
    element: &str,
    attrs: Vec<(String, String)>,
    model_exchange: bool,
) -> Result<Vec<(String, String)>, String> {
    let mut out = Vec::new();
    for (k, v) in attrs {
        match k.as_str() {
            "fmiVersion" => out.push((k, "3.0".into())),
            "guid" => out.push(("instantiationToken".into(), v)),
            "canGetAndSetFMUstate" => out.push(("canGetAndSetFMUState".into(), v)),
            "canSerializeFMUstate" => out.push(("canSerializeFMUState".into(), v)),
            "completedIntegratorStepNotNeeded" => {
                let needed = if v == "true" { "false" } else { "true" };
                out.push(("needsCompletedIntegratorStep".into(), needed.into()));
            }
            "providesDirectionalDerivative" => {
                // the adjoint is the transpose of the same analytic Jacobian
                out.push(("providesAdjointDerivatives".into(), v.clone()));
                out.push(("providesDirectionalDerivatives".into(), v));
            }
            // counted from ModelStructure/EventIndicator in FMI 3.0
            "numberOfEventIndicators"
            // no memory callbacks in FMI 3.0
            | "canNotUseMemoryManagementFunctions"
            // no input derivatives in FMI 3.0 Co-Simulation: inputs are held over a step
            | "canInterpolateInputs"
            // no asynchronous doStep in FMI 3.0
            | "canRunAsynchronuously" => {}
            "modelName" | "description" | "author" | "version" | "license"
            | "generationTool" | "variableNamingConvention" | "modelIdentifier"
            | "needsExecutionTool" | "canHandleVariableCommunicationStepSize"
            | "maxOutputDerivativeOrder" | "canBeInstantiatedOnlyOncePerProcess" => {
                out.push((k, v))
            }
            _ => return Err(format!("{element}: no FMI 3.0 rule for attribute {k}")),
        }
    }
    if element == "CoSimulation" {
        // the layer's Event Mode (with the model's event update: Model Exchange's) and early
        // return at the model's events (fmi3/mod.rs)
        out.push(("hasEventMode".into(), model_exchange.to_string()));
        out.push(("mightReturnEarlyFromDoStep".into(), "true".into()));
    }
    Ok(out)
}

/// A variable being read: its ScalarVariable attributes, then its type element's.
#[derive(Default)]
struct Var {
    attrs: Vec<(String, String)>,
    ty: Option<(&'static str, Vec<(String, String)>)>,
}

/// The conversion's state between events.
struct Writer<'a> {
    cx: &'a Context<'a>,
    out: String,
    /// Inside TypeDefinitions: the SimpleType's attributes.
    simple_type: Option<Vec<(String, String)>>,
    var: Option<Var>,
    /// The ModelStructure list being read (the FMI 3.0 element name of its entries).
    list: Option<&'static str>,
}

impl Writer<'_> {
    fn vr_of(&self, index: &str) -> Result<u32, String> {
        let i: usize = index.parse().map_err(|_| format!("bad index {index}"))?;
        self.cx
            .vrs
            .get(i.wrapping_sub(1))
            .copied()
            .ok_or_else(|| format!("index {i} is not a variable"))
    }

    fn line(&mut self, indent: usize, text: &str) {
        self.out.push_str(&" ".repeat(indent));
        self.out.push_str(text);
        self.out.push('\n');
    }

    fn start(&mut self, e: &BytesStart<'_>, empty: bool) -> Result<(), String> {
        let name = String::from_utf8_lossy(e.name().as_ref()).into_owned();
        let attrs = attributes(e)?;
        let close = if empty { "/>" } else { ">" };
        match name.as_str() {
            "fmiModelDescription" => {
                let a = header_attrs(&name, attrs, self.cx.model_exchange)?;
                let a: String = a
                    .iter()
                    .map(|(k, v)| format!("\n  {k}=\"{}\"", escape(v.as_str())))
                    .collect();
                self.line(0, &format!("<fmiModelDescription{a}>"));
            }
            "ModelExchange" | "CoSimulation" => {
                let a = attrs_text(&header_attrs(&name, attrs, self.cx.model_exchange)?);
                self.line(2, &format!("<{name}{a}/>"));
            }
            "UnitDefinitions" | "LogCategories" | "ModelVariables" | "ModelStructure" => {
                self.line(2, &format!("<{name}{close}"))
            }
            "Unit" => self.line(4, &format!("<Unit{}{close}", attrs_text(&attrs))),
            "BaseUnit" => self.line(6, &format!("<BaseUnit{}/>", attrs_text(&attrs))),
            "Category" => self.line(4, &format!("<Category{}/>", attrs_text(&attrs))),
            "DefaultExperiment" => {
                self.line(2, &format!("<DefaultExperiment{}/>", attrs_text(&attrs)))
            }
            "SimpleType" => self.simple_type = Some(attrs),
            "TypeDefinitions" => {
                self.line(2, "<TypeDefinitions>");
                for unit in self.cx.units {
                    let (name, u) = (escape(unit_type(unit)).into_owned(), escape(unit));
                    self.line(4, &format!("<Float64Type name=\"{name}\" unit=\"{u}\"/>"));
                }
            }
            "Enumeration" if self.var.is_none() => {
                let a = self
                    .simple_type
                    .take()
                    .ok_or("Enumeration outside SimpleType")?;
                self.line(4, &format!("<EnumerationType{}>", attrs_text(&a)));
            }
            "Item" => self.line(6, &format!("<Item{}/>", attrs_text(&attrs))),
            "ScalarVariable" => self.var = Some(Var { attrs, ty: None }),
            "Real" | "Integer" | "Boolean" | "Enumeration" | "String" => {
                let ty = match name.as_str() {
                    "Real" => "Float64",
                    "Integer" => "Int32",
                    "Boolean" => "Boolean",
                    "Enumeration" => "Enumeration",
                    _ => "String",
                };
                let var = self
                    .var
                    .as_mut()
                    .ok_or("a type element outside ScalarVariable")?;
                var.ty = Some((ty, attrs));
            }
            "Outputs" => self.list = Some("Output"),
            "Derivatives" => self.list = Some("ContinuousStateDerivative"),
            "InitialUnknowns" => self.list = Some("InitialUnknown"),
            "Unknown" => self.unknown(attrs)?,
            _ => return Err(format!("no FMI 3.0 rule for element {name}")),
        }
        Ok(())
    }

    /// A ModelStructure entry: indices become value references; an Output that depends on
    /// an element of an input array depends on the array too.
    fn unknown(&mut self, attrs: Vec<(String, String)>) -> Result<(), String> {
        let el = self.list.ok_or("Unknown outside a ModelStructure list")?;
        let (mut vr, mut deps, mut kinds) = (None, None, None);
        for (k, v) in attrs {
            match k.as_str() {
                "index" => vr = Some(self.vr_of(&v)?),
                "dependencies" => {
                    let vrs = v
                        .split_whitespace()
                        .map(|i| self.vr_of(i).map(|r| r.to_string()));
                    deps = Some(vrs.collect::<Result<Vec<_>, _>>()?);
                }
                "dependenciesKind" => {
                    kinds = Some(v.split_whitespace().map(String::from).collect())
                }
                _ => return Err(format!("Unknown: no FMI 3.0 rule for attribute {k}")),
            }
        }
        let vr = vr.ok_or("Unknown without index")?;
        self.entry(el, vr, &(deps, kinds));
        Ok(())
    }

    /// One ModelStructure entry.
    fn entry(&mut self, el: &str, vr: u32, (deps, kinds): &Deps) {
        let mut a = vec![("valueReference".to_string(), vr.to_string())];
        if let Some(d) = deps {
            a.push(("dependencies".into(), d.join(" ")));
        }
        if let Some(k) = kinds {
            a.push(("dependenciesKind".into(), k.join(" ")));
        }
        self.line(4, &format!("<{el}{}/>", attrs_text(&a)));
    }

    /// A whole variable, at the end of its ScalarVariable.
    fn variable(&mut self, var: Var) -> Result<(), String> {
        let (ty, type_attrs) = var.ty.ok_or("a ScalarVariable without a type element")?;
        let mut a = Vec::new();
        for (k, v) in var.attrs {
            match k.as_str() {
                "name" | "valueReference" | "causality" | "variability" | "initial"
                | "description" => a.push((k, v)),
                _ => return Err(format!("ScalarVariable: no FMI 3.0 rule for attribute {k}")),
            }
        }
        for (k, v) in type_attrs {
            match k.as_str() {
                // the unit through a type of its own (see `unit_types`)
                "unit" if ty == "Float64" => a.push(("declaredType".into(), unit_type(&v))),
                "declaredType" | "unit" | "start" | "min" | "max" => a.push((k, v)),
                "derivative" => a.push((k, self.vr_of(&v)?.to_string())),
                _ => return Err(format!("{ty}: no FMI 3.0 rule for attribute {k}")),
            }
        }
        self.line(4, &format!("<{ty}{}/>", attrs_text(&a)));
        Ok(())
    }

    fn end(&mut self, name: &str) -> Result<(), String> {
        match name {
            "ScalarVariable" => {
                let var = self.var.take().ok_or("unbalanced ScalarVariable")?;
                self.variable(var)?;
            }
            "ModelStructure" => {
                for vr in self.cx.event_indicators {
                    self.line(4, &format!("<EventIndicator valueReference=\"{vr}\"/>"));
                }
                self.line(2, "</ModelStructure>");
            }
            "Enumeration" if self.var.is_none() => self.line(4, "</EnumerationType>"),
            "fmiModelDescription" => self.line(0, "</fmiModelDescription>"),
            "ModelVariables" => self.line(2, "</ModelVariables>"),
            "UnitDefinitions" | "TypeDefinitions" | "LogCategories" => {
                self.line(2, &format!("</{name}>"))
            }
            "Unit" => self.line(4, "</Unit>"),
            "Outputs" | "Derivatives" | "InitialUnknowns" => self.list = None,
            _ => {}
        }
        Ok(())
    }
}

/// The FMI 3.0 modelDescription.xml written from the FMI 2.0 one `src`.
pub fn convert(src: &str, cx: &Context<'_>) -> Result<String, String> {
    let mut w = Writer {
        cx,
        out: String::new(),
        simple_type: None,
        var: None,
        list: None,
    };
    w.line(0, r#"<?xml version="1.0" encoding="UTF-8"?>"#);
    w.line(
        0,
        &format!(
            "<!-- Generated by fmi-layer's generator from {}, the one source of the model's \
             variables. Do not edit. -->",
            cx.source
        ),
    );
    let mut reader = Reader::from_str(src);
    loop {
        match reader.read_event().map_err(|e| e.to_string())? {
            Event::Start(e) => w.start(&e, false)?,
            Event::Empty(e) => w.start(&e, true)?,
            Event::End(e) => w.end(&String::from_utf8_lossy(e.name().as_ref()))?,
            Event::Eof => break,
            // the declaration is written above; comments and layout are the source's own
            _ => {}
        }
    }
    Ok(w.out)
}
