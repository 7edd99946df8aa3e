//! The packaged FMU as a file: its entries and its binaries' export tables (ELF and PE, read
//! with the `object` crate).

use object::Object;
use std::io::Read;
use std::path::PathBuf;

/// target/fmu/Parachute.fmu, which `cargo xtask fmu` writes (`cargo xtask test` first).
///
/// - Missing: None, and the test that asked skips with a message on stderr; unless
///   PARACHUTE_REQUIRE_FMU is set (as `cargo xtask test` sets it), then it fails.
/// - Built from other sources than this test binary (its resources/source-hash is not
///   `parachute::SOURCE_HASH`): the test fails, so a stale binary is never tested.
pub fn fmu_path() -> Option<PathBuf> {
    packaged("Parachute")
}

/// target/fmu/<id>.fmu, with the rules of [`fmu_path`].
pub fn packaged(id: &str) -> Option<PathBuf> {
    at(&format!("target/fmu/{id}.fmu"))
}

/// target/fmu/3.0/<id>.fmu, the FMI 3.0 FMU, with the rules of [`fmu_path`].
pub fn packaged3(id: &str) -> Option<PathBuf> {
    at(&format!("target/fmu/3.0/{id}.fmu"))
}

fn at(path: &str) -> Option<PathBuf> {
    let p = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join(path);
    if !p.exists() {
        assert!(
            std::env::var_os("PARACHUTE_REQUIRE_FMU").is_none(),
            "{} is missing: run `cargo xtask fmu`",
            p.display()
        );
        eprintln!(
            "SKIPPED: {} is missing; run `cargo xtask fmu` (or `cargo xtask test`) to test the packaged FMU",
            p.display()
        );
        return None;
    }
    let hash = entry(&p, "resources/source-hash");
    assert_eq!(
        String::from_utf8_lossy(&hash),
        parachute::SOURCE_HASH,
        "{} was built from other sources than these tests: run `cargo xtask fmu`",
        p.display()
    );
    Some(p)
}

/// The bytes of entry `name` of an FMU.
pub fn entry(fmu: &std::path::Path, name: &str) -> Vec<u8> {
    let f = std::fs::File::open(fmu).unwrap();
    let mut z = zip::ZipArchive::new(f).unwrap();
    let mut entry = z
        .by_name(name)
        .unwrap_or_else(|e| panic!("{name} in the FMU: {e}"));
    let mut data = Vec::new();
    entry.read_to_end(&mut data).unwrap();
    data
}

/// The bytes of one entry of the packaged FMU (None: skipped, see [`fmu_path`]).
pub fn fmu_file(name: &str) -> Option<Vec<u8>> {
    Some(entry(&fmu_path()?, name))
}

/// The names a shared library or DLL exports.
pub fn exports(binary: &[u8]) -> Vec<String> {
    let file = object::File::parse(binary).expect("an ELF or PE binary");
    file.exports()
        .expect("export table")
        .iter()
        .map(|e| String::from_utf8_lossy(e.name()).into_owned())
        .collect()
}

/// Asserts that a binary exports the 44 fmi2 and the 75 fmi3 functions and nothing else
/// (one binary serves a model's FMI 2.0 and FMI 3.0 FMUs).
pub fn assert_exports_exactly_fmi2_and_fmi3(binary: &[u8]) {
    let mut got = exports(binary);
    got.sort();
    let mut want: Vec<String> = FMI2_FUNCTIONS
        .iter()
        .chain(&FMI3_FUNCTIONS)
        .map(|s| s.to_string())
        .collect();
    want.sort();
    assert_eq!(got, want);
}

/// The libraries a binary imports from (PE: the DLL names of its import table; ELF: DT_NEEDED
/// is not listed by `object`, so this is for PE).
pub fn imported_libraries(binary: &[u8]) -> Vec<String> {
    let file = object::File::parse(binary).expect("a PE binary");
    let mut libs: Vec<String> = file
        .imports()
        .expect("import table")
        .iter()
        .map(|i| String::from_utf8_lossy(i.library()).into_owned())
        .collect();
    libs.sort();
    libs.dedup();
    libs
}

/// The 44 functions of FMI 2.0 (25 common, 9 Co-Simulation, 10 Model Exchange).
pub const FMI2_FUNCTIONS: [&str; 44] = [
    "fmi2GetTypesPlatform",
    "fmi2GetVersion",
    "fmi2SetDebugLogging",
    "fmi2Instantiate",
    "fmi2FreeInstance",
    "fmi2SetupExperiment",
    "fmi2EnterInitializationMode",
    "fmi2ExitInitializationMode",
    "fmi2Terminate",
    "fmi2Reset",
    "fmi2GetReal",
    "fmi2GetInteger",
    "fmi2GetBoolean",
    "fmi2GetString",
    "fmi2SetReal",
    "fmi2SetInteger",
    "fmi2SetBoolean",
    "fmi2SetString",
    "fmi2GetFMUstate",
    "fmi2SetFMUstate",
    "fmi2FreeFMUstate",
    "fmi2SerializedFMUstateSize",
    "fmi2SerializeFMUstate",
    "fmi2DeSerializeFMUstate",
    "fmi2GetDirectionalDerivative",
    "fmi2SetRealInputDerivatives",
    "fmi2GetRealOutputDerivatives",
    "fmi2DoStep",
    "fmi2CancelStep",
    "fmi2GetStatus",
    "fmi2GetRealStatus",
    "fmi2GetIntegerStatus",
    "fmi2GetBooleanStatus",
    "fmi2GetStringStatus",
    "fmi2EnterEventMode",
    "fmi2NewDiscreteStates",
    "fmi2EnterContinuousTimeMode",
    "fmi2CompletedIntegratorStep",
    "fmi2SetTime",
    "fmi2SetContinuousStates",
    "fmi2GetDerivatives",
    "fmi2GetEventIndicators",
    "fmi2GetContinuousStates",
    "fmi2GetNominalsOfContinuousStates",
];

/// The 75 functions of FMI 3.0, in fmi3FunctionTypes.h's order.
pub const FMI3_FUNCTIONS: [&str; 75] = [
    "fmi3GetVersion",
    "fmi3SetDebugLogging",
    "fmi3InstantiateModelExchange",
    "fmi3InstantiateCoSimulation",
    "fmi3InstantiateScheduledExecution",
    "fmi3FreeInstance",
    "fmi3EnterInitializationMode",
    "fmi3ExitInitializationMode",
    "fmi3EnterEventMode",
    "fmi3Terminate",
    "fmi3Reset",
    "fmi3GetFloat32",
    "fmi3GetFloat64",
    "fmi3GetInt8",
    "fmi3GetUInt8",
    "fmi3GetInt16",
    "fmi3GetUInt16",
    "fmi3GetInt32",
    "fmi3GetUInt32",
    "fmi3GetInt64",
    "fmi3GetUInt64",
    "fmi3GetBoolean",
    "fmi3GetString",
    "fmi3GetBinary",
    "fmi3GetClock",
    "fmi3SetFloat32",
    "fmi3SetFloat64",
    "fmi3SetInt8",
    "fmi3SetUInt8",
    "fmi3SetInt16",
    "fmi3SetUInt16",
    "fmi3SetInt32",
    "fmi3SetUInt32",
    "fmi3SetInt64",
    "fmi3SetUInt64",
    "fmi3SetBoolean",
    "fmi3SetString",
    "fmi3SetBinary",
    "fmi3SetClock",
    "fmi3GetNumberOfVariableDependencies",
    "fmi3GetVariableDependencies",
    "fmi3GetFMUState",
    "fmi3SetFMUState",
    "fmi3FreeFMUState",
    "fmi3SerializedFMUStateSize",
    "fmi3SerializeFMUState",
    "fmi3DeserializeFMUState",
    "fmi3GetDirectionalDerivative",
    "fmi3GetAdjointDerivative",
    "fmi3EnterConfigurationMode",
    "fmi3ExitConfigurationMode",
    "fmi3GetIntervalDecimal",
    "fmi3GetIntervalFraction",
    "fmi3GetShiftDecimal",
    "fmi3GetShiftFraction",
    "fmi3SetIntervalDecimal",
    "fmi3SetIntervalFraction",
    "fmi3SetShiftDecimal",
    "fmi3SetShiftFraction",
    "fmi3EvaluateDiscreteStates",
    "fmi3UpdateDiscreteStates",
    "fmi3EnterContinuousTimeMode",
    "fmi3CompletedIntegratorStep",
    "fmi3SetTime",
    "fmi3SetContinuousStates",
    "fmi3GetContinuousStateDerivatives",
    "fmi3GetEventIndicators",
    "fmi3GetContinuousStates",
    "fmi3GetNominalsOfContinuousStates",
    "fmi3GetNumberOfEventIndicators",
    "fmi3GetNumberOfContinuousStates",
    "fmi3EnterStepMode",
    "fmi3GetOutputDerivatives",
    "fmi3DoStep",
    "fmi3ActivateModelPartition",
];
