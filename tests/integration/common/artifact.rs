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
    let p = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join(format!("target/fmu/{id}.fmu"));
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

fn entry(fmu: &std::path::Path, name: &str) -> Vec<u8> {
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

/// Asserts that a binary exports the 44 fmi2 functions and nothing else.
pub fn assert_exports_exactly_fmi2(binary: &[u8]) {
    let mut got = exports(binary);
    got.sort();
    let mut want: Vec<String> = FMI2_FUNCTIONS.iter().map(|s| s.to_string()).collect();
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
