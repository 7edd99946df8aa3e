//! Loads the packaged target/fmu/Parachute.fmu through the `fmi` crate's importer (a real
//! importer, not our own code) and drives it. Run `cargo xtask fmu` first (`cargo xtask test`
//! does).

use fmi::fmi2::import::Fmi2Import;
use fmi::fmi2::instance::{CoSimulation, Common, InstanceCS};
use fmi::traits::FmiStatus;
use parachute::parachute_description::vr;

use crate::common::artifact::fmu_path;

fn import() -> Option<Fmi2Import> {
    Some(fmi::import::from_path(fmu_path()?).expect("import the packaged FMU"))
}

fn initialized(imp: &Fmi2Import, name: &str, canopy: i32, m: f64) -> InstanceCS {
    let mut i = imp.instantiate_cs(name, false, false).expect("instantiate");
    Common::set_integer(&mut i, &[vr::canopy], &[canopy]).unwrap();
    Common::set_real(&mut i, &[vr::m], &[m]).unwrap();
    Common::setup_experiment(&mut i, None, 0.0, Some(20.0)).unwrap();
    Common::enter_initialization_mode(&mut i).unwrap();
    Common::exit_initialization_mode(&mut i).unwrap();
    i
}

const OUT: [u32; 3] = [vr::V, vr::x, vr::F_D];

fn get3(i: &mut InstanceCS) -> [f64; 3] {
    let mut v = [0.0; 3];
    Common::get_real(i, &OUT, &mut v).unwrap();
    v
}

/// Steps from the current time `t` to `t_end` with step `h`; returns the new time.
fn advance(i: &mut InstanceCS, mut t: f64, t_end: f64, h: f64) -> f64 {
    let n = ((t_end - t) / h).round() as usize;
    let t0 = t;
    for k in 0..n {
        CoSimulation::do_step(i, t, h, true).unwrap();
        t = t0 + (k + 1) as f64 * h;
    }
    t
}

#[test]
fn runs_to_the_steady_instant_and_matches_table_2_row_1() {
    let Some(imp) = import() else { return };
    let mut i = initialized(&imp, "a", 3, 100.0);
    advance(&mut i, 0.0, 8.0, 0.01);
    let mut s = [0];
    Common::get_boolean(&mut i, &[vr::steady], &mut s).unwrap();
    assert_eq!(s[0], 1);
    let mut v = [0.0; 2];
    Common::get_real(&mut i, &[vr::x_steady, vr::t_f], &mut v).unwrap();
    // Table 2, Ribbon: 79.76 m and 1.039 s; bounds 0.5 % (issue 2).
    assert!((v[0] / 79.76 - 1.0).abs() < 5e-3, "x_steady {}", v[0]);
    assert!((v[1] / 1.039 - 1.0).abs() < 5e-3, "t_f {}", v[1]);
}

#[test]
fn outputs_do_not_depend_on_the_communication_step() {
    let Some(imp) = import() else { return };
    let mut fine = initialized(&imp, "fine", 8, 100.0);
    let mut coarse = initialized(&imp, "coarse", 8, 100.0);
    let (mut tf, mut tc) = (0.0, 0.0);
    for k in 1..=8 {
        let t = 0.25 * k as f64;
        tf = advance(&mut fine, tf, t, 1e-3);
        tc = advance(&mut coarse, tc, t, 0.25);
        let (a, b) = (get3(&mut fine), get3(&mut coarse));
        for j in 0..3 {
            // Both are the same exact function of time; only the communication points'
            // rounding (t = t0 + k·h) differs, so 1e-12 is generous.
            assert!(
                (a[j] - b[j]).abs() <= 1e-12 * b[j].abs().max(1.0),
                "t={t} {a:?} {b:?}"
            );
        }
    }
}

#[test]
fn parameters_reach_the_calculated_parameters() {
    let Some(imp) = import() else { return };
    let a = initialized(&imp, "a", 3, 100.0);
    let b = initialized(&imp, "b", 3, 1500.0);
    let tf = |mut i: InstanceCS| {
        let mut v = [0.0];
        Common::get_real(&mut i, &[vr::t_f], &mut v).unwrap();
        v[0]
    };
    // Eq. 8: t_f2/t_f1 = sqrt(m2/m1)
    assert!((tf(b) / tf(a) - 15f64.sqrt()).abs() < 1e-13);
}

#[test]
fn state_rollback_and_serialized_restart_are_bit_identical() {
    let Some(imp) = import() else { return };
    let mut i = initialized(&imp, "a", 13, 100.0);
    let t = advance(&mut i, 0.0, 0.2, 0.01);
    let st = i.get_fmu_state().unwrap();
    let bytes = i.serialize_fmu_state(&st).unwrap();
    advance(&mut i, t, 1.0, 0.01);
    let first = get3(&mut i);
    // roll back
    i.set_fmu_state(&st).ok().unwrap();
    advance(&mut i, t, 1.0, 0.01);
    assert_eq!(first, get3(&mut i));
    // restart another instance from the bytes
    let mut j = imp.instantiate_cs("b", false, false).unwrap();
    let st2 = j.deserialize_fmu_state(&bytes).unwrap();
    j.set_fmu_state(&st2).ok().unwrap();
    advance(&mut j, t, 1.0, 0.01);
    assert_eq!(first, get3(&mut j));
}

#[test]
fn two_instances_are_independent() {
    let Some(imp) = import() else { return };
    let mut a = initialized(&imp, "a", 1, 100.0);
    let mut b = initialized(&imp, "b", 16, 1500.0);
    let mut a_alone = initialized(&imp, "c", 1, 100.0);
    let (mut ta, mut tb) = (0.0, 0.0);
    for k in 1..=5 {
        ta = advance(&mut a, ta, 0.3 * k as f64, 0.05);
        tb = advance(&mut b, tb, 0.3 * k as f64, 0.1);
    }
    advance(&mut a_alone, 0.0, 1.5, 0.05);
    assert_eq!(get3(&mut a), get3(&mut a_alone));
    assert_ne!(get3(&mut a), get3(&mut b));
}

#[test]
fn bad_input_is_an_error_and_reset_recovers() {
    let Some(imp) = import() else { return };
    let mut i = imp.instantiate_cs("bad", false, false).unwrap();
    assert!(Common::set_real(&mut i, &[vr::m], &[-1.0]).is_err());
    assert!(Common::reset(&mut i).is_ok());
    assert!(Common::set_real(&mut i, &[vr::V0], &[f64::NAN]).is_err());
    assert!(Common::reset(&mut i).is_ok());
    assert!(Common::set_integer(&mut i, &[vr::canopy], &[17]).is_err());
    assert!(Common::reset(&mut i).is_ok());
    assert!(
        Common::set_real(&mut i, &[9999], &[1.0]).is_err(),
        "unknown value reference"
    );
    assert!(Common::reset(&mut i).is_ok());
    assert!(
        Common::set_real(&mut i, &[vr::t_f], &[1.0]).is_err(),
        "calculated parameter"
    );
    assert!(Common::reset(&mut i).is_ok());
    // wrong state: a step before initialization
    assert!(CoSimulation::do_step(&i, 0.0, 0.1, true).is_err());
    assert!(Common::reset(&mut i).is_ok());
    // wrong state: setting a fixed parameter after initialization
    Common::setup_experiment(&mut i, None, 0.0, Some(1.0)).unwrap();
    Common::enter_initialization_mode(&mut i).unwrap();
    Common::exit_initialization_mode(&mut i).unwrap();
    assert!(Common::set_real(&mut i, &[vr::m], &[50.0]).is_err());
    assert!(Common::reset(&mut i).is_ok());
    // a step that does not start at the FMU's time, and one past the stop time
    Common::setup_experiment(&mut i, None, 0.0, Some(1.0)).unwrap();
    Common::enter_initialization_mode(&mut i).unwrap();
    Common::exit_initialization_mode(&mut i).unwrap();
    assert!(CoSimulation::do_step(&i, 0.5, 0.1, true).is_err());
    assert!(Common::reset(&mut i).is_ok());
    Common::setup_experiment(&mut i, None, 0.0, Some(1.0)).unwrap();
    Common::enter_initialization_mode(&mut i).unwrap();
    Common::exit_initialization_mode(&mut i).unwrap();
    assert!(CoSimulation::do_step(&i, 0.0, 1.5, true).is_err());
    assert!(Common::reset(&mut i).is_ok());
    // corrupt serialized state
    assert!(i.deserialize_fmu_state(&[1, 2, 3, 4]).is_err());
    assert!(Common::reset(&mut i).is_ok());
    // usable again after all of that
    Common::setup_experiment(&mut i, None, 0.0, Some(1.0)).unwrap();
    Common::enter_initialization_mode(&mut i).unwrap();
    Common::exit_initialization_mode(&mut i).unwrap();
    advance(&mut i, 0.0, 1.0, 0.1);
    assert!(get3(&mut i).iter().all(|v| v.is_finite()));
}

#[test]
fn the_packaged_model_description_is_the_assembled_xml() {
    let Some(path) = fmu_path() else { return };
    let f = std::fs::File::open(path).unwrap();
    let mut z = zip::ZipArchive::new(f).unwrap();
    let mut xml = String::new();
    std::io::Read::read_to_string(&mut z.by_name("modelDescription.xml").unwrap(), &mut xml)
        .unwrap();
    // the generator's assembly of modelDescription/Parachute.xml and its canopy block
    let src = parachute::parachute_description::XML;
    // the build adds one attribute, generationDateAndTime (xs:dateTime, UTC, from the commit)
    let line = xml
        .lines()
        .find(|l| l.trim_start().starts_with("generationDateAndTime="))
        .expect("generationDateAndTime");
    let date = line
        .trim()
        .trim_start_matches("generationDateAndTime=")
        .trim_matches('"');
    let b = date.as_bytes();
    assert!(
        b.len() == 20 && b[4] == b'-' && b[10] == b'T' && b[19] == b'Z',
        "{date}"
    );
    assert_eq!(xml.replacen(&format!("{line}\n"), "", 1), src);
    assert!(xml.contains(parachute::parachute_description::GUID));
    for name in [
        "binaries/linux64/Parachute.so",
        "binaries/win64/Parachute.dll",
        "documentation/index.html",
    ] {
        assert!(z.by_name(name).is_ok(), "{name} missing");
    }
    // The fmi crate's schema parses it (a second, independent parser).
    let Some(imp) = import() else { return };
    use fmi::traits::FmiImport;
    let md = imp.model_description();
    assert_eq!(md.guid, parachute::parachute_description::GUID);
    assert_eq!(
        md.co_simulation.as_ref().unwrap().model_identifier,
        "Parachute"
    );
}

#[test]
fn the_binary_exports_exactly_the_fmi2_and_fmi3_functions() {
    let Some(so) = crate::common::artifact::fmu_file("binaries/linux64/Parachute.so") else {
        return;
    };
    crate::common::artifact::assert_exports_exactly_fmi2_and_fmi3(&so);
}

#[test]
fn reset_restores_the_start_values() {
    let Some(imp) = import() else { return };
    let mut i = initialized(&imp, "a", 5, 50.0);
    advance(&mut i, 0.0, 1.0, 0.1);
    Common::reset(&mut i).unwrap();
    Common::setup_experiment(&mut i, None, 0.0, None).unwrap();
    Common::enter_initialization_mode(&mut i).unwrap();
    let mut c = [0];
    Common::get_integer(&mut i, &[vr::canopy], &mut c).unwrap();
    let mut v = [0.0; 3];
    Common::get_real(&mut i, &[vr::m, vr::V, vr::x], &mut v).unwrap();
    assert_eq!((c[0], v), (3, [100.0, 100.0, 0.0]));
}

/// An importer's tolerance is for its own solver: Co-Simulation gives the same values, to
/// the last bit, whatever fmi2SetupExperiment passes (OMSimulator passes 1e-4).
#[test]
fn an_importers_tolerance_changes_no_co_simulation_output() {
    let Some(imp) = import() else { return };
    let run = |tol: Option<f64>| {
        let mut i = imp.instantiate_cs("tol", false, false).unwrap();
        Common::setup_experiment(&mut i, tol, 0.0, None).unwrap();
        Common::enter_initialization_mode(&mut i).unwrap();
        Common::exit_initialization_mode(&mut i).unwrap();
        let (mut at, mut t) = (Vec::new(), 0.0);
        for t_end in [0.1, 0.5, 3.0] {
            t = advance(&mut i, t, t_end, 0.1);
            at.push(get3(&mut i));
        }
        at
    };
    let own = run(None);
    for tol in [1e-2, 1e-4, 1e-8, 1e-12, 1e-15] {
        assert_eq!(run(Some(tol)), own, "tolerance {tol}");
    }
}

/// `canopy_no` (the Integer view for importers without Enumerations, issue 6): 0 follows
/// `canopy`, any other value overrides it, and the run is bit-identical to setting `canopy`.
#[test]
fn canopy_no_overrides_canopy_and_zero_follows_it() {
    let Some(imp) = import() else { return };
    let run = |canopy: i32, canopy_no: Option<i32>| {
        let mut i = imp.instantiate_cs("c", false, false).expect("instantiate");
        Common::set_integer(&mut i, &[vr::canopy], &[canopy]).unwrap();
        if let Some(n) = canopy_no {
            Common::set_integer(&mut i, &[vr::canopy_no], &[n]).unwrap();
        }
        Common::setup_experiment(&mut i, None, 0.0, None).unwrap();
        Common::enter_initialization_mode(&mut i).unwrap();
        Common::exit_initialization_mode(&mut i).unwrap();
        advance(&mut i, 0.0, 3.0, 0.05);
        let mut v = [0.0; 4];
        Common::get_real(&mut i, &[vr::t_f, vr::F_max, vr::V, vr::x], &mut v).unwrap();
        let mut c = [0; 2];
        Common::get_integer(&mut i, &[vr::canopy, vr::canopy_no], &mut c).unwrap();
        (v.map(f64::to_bits), c)
    };
    let (by_enum, _) = run(8, None);
    let (by_no, c) = run(3, Some(8));
    assert_eq!(
        by_enum, by_no,
        "canopy_no = 8 must run exactly as canopy = 8"
    );
    assert_eq!(c, [3, 8], "both parameters read back as set");
    let (zero, _) = run(8, Some(0));
    assert_eq!(by_enum, zero, "canopy_no = 0 follows canopy");
    assert_ne!(
        run(3, None).0,
        by_enum,
        "a different canopy must change the run"
    );
}
