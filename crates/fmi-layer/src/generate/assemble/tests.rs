//! The assembler and the block items on a stub model with two canopies (a drogue and a
//! main, one small block included twice with prefixes), through the whole generator.

use super::super::xml::Md;
use super::super::{describe, parse, roster};
use super::*;
use std::path::PathBuf;

/// A small canopy block: two parameters (one naming the other with `$`), an output, and a
/// type of its own.
const BLOCK: &str = r#"<?xml version="1.0" encoding="UTF-8"?>
<Block name="Chute">
  <TypeDefinitions>
    <SimpleType name="Kind">
      <Enumeration>
        <Item name="Round" value="1"/>
        <Item name="Ribbon" value="2"/>
      </Enumeration>
    </SimpleType>
  </TypeDefinitions>
  <ModelVariables>
    <ScalarVariable name="kind" causality="parameter" variability="fixed" description="Canopy kind">
      <Enumeration declaredType="Kind" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="CDA0" causality="parameter" variability="fixed" description="Full drag area; used when $used is true">
      <Real unit="m2" start="2" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="used" causality="parameter" variability="fixed" description="Whether the canopy opens">
      <Boolean start="true"/>
    </ScalarVariable>
    <ScalarVariable name="F_peak" causality="output" variability="continuous" initial="calculated" description="Peak of this canopy's force while $used">
      <Real unit="N"/>
    </ScalarVariable>
  </ModelVariables>
</Block>
"#;

/// A model with a state, the two includes, and a ModelStructure by names (its Outputs in
/// no particular order).
const MODEL: &str = r#"<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="TwoChutes" guid="{00000000-0000-0000-0000-000000000002}" generationTool="test" variableNamingConvention="flat" numberOfEventIndicators="0">
  <ModelExchange modelIdentifier="TwoChutes"/>
  <CoSimulation modelIdentifier="TwoChutes"/>
  <UnitDefinitions>
    <Unit name="m2"><BaseUnit m="2"/></Unit>
    <Unit name="m/s"><BaseUnit m="1" s="-1"/></Unit>
    <Unit name="N"><BaseUnit kg="1" m="1" s="-2"/></Unit>
  </UnitDefinitions>
  <ModelVariables>
    <ScalarVariable name="time" causality="independent" variability="continuous" description="Time">
      <Real/>
    </ScalarVariable>
    <Include block="Chute" prefix="drogue_"/>
    <ScalarVariable name="v" causality="output" variability="continuous" initial="calculated" description="Speed, a state">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="der(v)" causality="local" variability="continuous" initial="calculated" description="Its derivative">
      <Real derivative="v"/>
    </ScalarVariable>
    <Include block="Chute" prefix="main_"/>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown name="v" dependencies="" dependenciesKind=""/>
      <Unknown name="main_F_peak" dependencies="v" dependenciesKind="dependent"/>
      <Unknown name="drogue_F_peak" dependencies="v" dependenciesKind="dependent"/>
    </Outputs>
    <Derivatives>
      <Unknown name="der(v)" dependencies="v" dependenciesKind="dependent"/>
    </Derivatives>
    <InitialUnknowns>
      <Unknown name="drogue_F_peak"/>
      <Unknown name="v"/>
      <Unknown name="der(v)"/>
      <Unknown name="main_F_peak"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
"#;

/// A fresh directory with the block in blocks/ and the model as TwoChutes.xml.
fn stub_dir(tag: &str, model: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("fmi-layer-assemble-{tag}-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(dir.join("blocks")).unwrap();
    std::fs::write(dir.join("blocks/Chute.xml"), BLOCK).unwrap();
    std::fs::write(dir.join("TwoChutes.xml"), model).unwrap();
    dir
}

fn names_and_vrs(md: &Md) -> Vec<(String, u32)> {
    let vars = &md.model_variables.variables;
    vars.iter()
        .map(|v| (v.name.clone(), v.value_reference))
        .collect()
}

#[test]
fn two_includes_are_prefixed_and_numbered_by_position() {
    let dir = stub_dir("names", MODEL);
    let a = assemble(MODEL, &dir);
    let md = parse(&a.xml);
    let want = [
        "time",
        "drogue_kind",
        "drogue_CDA0",
        "drogue_used",
        "drogue_F_peak",
        "v",
        "der(v)",
        "main_kind",
        "main_CDA0",
        "main_used",
        "main_F_peak",
    ];
    let got = names_and_vrs(&md);
    assert_eq!(got.iter().map(|g| g.0.as_str()).collect::<Vec<_>>(), want);
    assert!(got.iter().enumerate().all(|(i, g)| g.1 as usize == i + 1));
    let inc = |prefix: &str, first| Included {
        block: "Chute".into(),
        prefix: prefix.into(),
        first,
        len: 4,
    };
    assert_eq!(a.includes, [inc("drogue_", 1), inc("main_", 7)]);
    // each $name is the prefixed name, in each include
    assert!(a.xml.contains("used when drogue_used is true"));
    assert!(a.xml.contains("used when main_used is true"));
    assert!(a.xml.contains("force while main_used\""));
    assert!(!a.xml.contains('$'));
    // the block's type once, though included twice
    assert_eq!(a.xml.matches("<SimpleType name=\"Kind\">").count(), 1);
    assert!(a.xml.find("<TypeDefinitions>") < a.xml.find("<ModelVariables>"));
}

#[test]
fn structure_and_derivatives_name_variables_by_index_in_order() {
    let dir = stub_dir("structure", MODEL);
    let md = parse(&assemble(MODEL, &dir).xml);
    let ms = &md.model_structure;
    let outputs: Vec<(usize, Option<&str>)> = ms
        .outputs
        .unknowns
        .iter()
        .map(|u| (u.index, u.dependencies.as_deref()))
        .collect();
    assert_eq!(outputs, [(5, Some("6")), (6, Some("")), (11, Some("6"))]);
    assert_eq!(ms.derivatives.unknowns[0].index, 7);
    let der = md.model_variables.variables[6].real.as_ref().unwrap();
    assert_eq!(der.derivative, Some(6));
    let initial: Vec<usize> = ms
        .initial_unknowns
        .unknowns
        .iter()
        .map(|u| u.index)
        .collect();
    assert_eq!(initial, [5, 6, 7, 11]);
}

#[test]
fn the_generator_writes_each_includes_record_and_the_blocks_once() {
    let dir = stub_dir("generate", MODEL);
    let out = dir.join("out");
    std::fs::create_dir_all(&out).unwrap();
    let model = describe(dir.join("TwoChutes.xml"), &dir, &out);
    let rust = std::fs::read_to_string(out.join("TwoChutes.rs")).unwrap();
    for want in [
        "pub fn drogue_chute_block(&self) -> super::blocks::Chute",
        "            CDA0: self.drogue_CDA0,",
        "pub fn main_chute_block(&self) -> super::blocks::Chute",
        "            used: self.main_used,",
        "pub const main_chute: super::super::blocks::ChuteVrs",
        "        F_peak: 11,",
    ] {
        assert!(rust.contains(want), "{want}");
    }
    // the parameters' record has no output; the value references' has every variable
    let roster = roster(&[model], "fmi_layer");
    let record = &roster[roster.find("pub struct Chute {").unwrap()..];
    let record = &record[..record.find('}').unwrap()];
    assert!(record.contains("pub kind: i32,") && record.contains("pub used: bool,"));
    assert!(!record.contains("F_peak"));
    assert_eq!(roster.matches("pub struct ChuteVrs {").count(), 1);
    let complete = std::fs::read_to_string(out.join("TwoChutes.xml")).unwrap();
    assert_eq!(complete, assemble(MODEL, &dir).xml);
}

#[test]
#[should_panic(expected = "a source gives no valueReference")]
fn a_source_that_numbers_its_variables_is_refused() {
    let model = MODEL.replace(
        r#"name="v" causality"#,
        r#"name="v" valueReference="6" causality"#,
    );
    assemble(&model, &stub_dir("vr", &model));
}

#[test]
#[should_panic(expected = "names \"w\", which is no variable")]
fn a_dependency_on_no_variable_is_refused() {
    let model = MODEL.replace(
        r#"dependencies="v" dependenciesKind="dependent"/>
    </Derivatives>"#,
        r#"dependencies="w" dependenciesKind="dependent"/>
    </Derivatives>"#,
    );
    assemble(&model, &stub_dir("dep", &model));
}

#[test]
#[should_panic(expected = "block Chute needs the unit \"N\" declared")]
fn a_block_unit_the_model_lacks_is_refused() {
    let model = MODEL.replace(
        "    <Unit name=\"N\"><BaseUnit kg=\"1\" m=\"1\" s=\"-2\"/></Unit>\n",
        "",
    );
    assemble(&model, &stub_dir("unit", &model));
}

#[test]
#[should_panic(expected = "two variables are named drogue_kind")]
fn a_prefix_used_twice_is_refused() {
    let model = MODEL.replace("prefix=\"main_\"", "prefix=\"drogue_\"");
    assemble(&model, &stub_dir("twice", &model));
}

/// An include's own start values replace the block's for that include only; a start for a
/// variable the block lacks is refused.
#[test]
fn an_include_may_give_its_own_start_values() {
    let model = MODEL.replace(
        "prefix=\"main_\"/>",
        "prefix=\"main_\" start=\"kind=2 CDA0=7.5\"/>",
    );
    let a = assemble(&model, &stub_dir("start", &model));
    let md = parse(&a.xml);
    let start = |name: &str| {
        let v = md.model_variables.variables.iter().find(|v| v.name == name);
        let el = &a.xml[a.xml.find(&format!("name=\"{name}\"")).unwrap()..];
        assert!(v.is_some(), "{name}");
        el[el.find("start=\"").unwrap() + 7..]
            .split('"')
            .next()
            .unwrap()
            .to_string()
    };
    assert_eq!(start("main_kind"), "2");
    assert_eq!(start("main_CDA0"), "7.5");
    assert_eq!(start("drogue_kind"), "1");
    assert_eq!(start("drogue_CDA0"), "2");
}

#[test]
#[should_panic(expected = "block Chute: start for main_mass, which it lacks")]
fn a_start_for_no_variable_of_the_block_is_refused() {
    let model = MODEL.replace("prefix=\"main_\"/>", "prefix=\"main_\" start=\"mass=1\"/>");
    assemble(&model, &stub_dir("nostart", &model));
}
