//! ParachuteDescentModel's own rules, on the model directly.

use super::ParachuteDescentModel;
use crate::fmi::model::{Interface, Model};
use crate::parachute_descent_description::{block_vr, vr};

fn init(m: &mut ParachuteDescentModel) -> Result<(), String> {
    m.exit_initialization_mode(Interface::CoSimulation, &mut |_, _| {})
        .map_err(String::from)
}

/// A canopy's error names the canopy's variable (`main_reef_ratio_2`), not the block's
/// (`reef_ratio_2`): the rules of the physics are renamed with the canopy's prefix.
#[test]
fn a_canopys_errors_name_its_own_variables() {
    let (d, m) = (block_vr::drogue_canopy, block_vr::main_canopy);
    let mut a = ParachuteDescentModel::new();
    a.set_real(m.reef_ratio_2, 0.05).unwrap();
    let e = init(&mut a).unwrap_err();
    assert!(
        e.starts_with("main_reef_ratio_2 = 0.05 must exceed main_reef_ratio_1 = 0.1"),
        "{e}"
    );
    let mut b = ParachuteDescentModel::new();
    b.set_real(vr::drogue_Cx, 1.2).unwrap();
    let e = init(&mut b).unwrap_err();
    assert!(e.starts_with("drogue_t_x = 0, but drogue_Cx = 1.2"), "{e}");
    let mut c = ParachuteDescentModel::new();
    c.set_real(d.CDA_i, 1e3).unwrap();
    let e = init(&mut c).unwrap_err();
    assert!(e.contains("CDA_i"), "{e}");
}

/// What a descent cannot be is refused at initialization with its reason: a release at or
/// below the main's trigger altitude, a release above the atmosphere's top, wind levels out
/// of order.
#[test]
fn impossible_descents_are_refused_at_initialization() {
    let mut a = ParachuteDescentModel::new();
    a.set_real(vr::h0, 1000.0).unwrap();
    let e = init(&mut a).unwrap_err();
    assert!(
        e.starts_with("h0 = 1000 m must be above main_h_trigger"),
        "{e}"
    );
    let mut b = ParachuteDescentModel::new();
    b.set_real(vr::h_ground, 84_000.0).unwrap();
    let e = init(&mut b).unwrap_err();
    assert!(e.contains("above the atmosphere's top"), "{e}");
    let mut c = ParachuteDescentModel::new();
    c.set_real(vr::wind_h_3, 100.0).unwrap();
    let e = init(&mut c).unwrap_err();
    assert!(
        e.starts_with("wind_h_3 = 100 must exceed wind_h_2 = 500"),
        "{e}"
    );
    // the same designs run once the cause is gone: an unused level is not checked
    let mut d = ParachuteDescentModel::new();
    d.set_real(vr::wind_h_6, -1e4).unwrap();
    init(&mut d).unwrap();
}

/// Each parameter and input set reads back (the layer's generic check on this model).
#[test]
fn every_parameter_reads_back() {
    crate::fmi::model::check_read_back::<ParachuteDescentModel>();
}
