//! ParachuteDescentModel's own rules, on the model directly.

use super::{ParachuteDescentModel, Phase};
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

/// A Model Exchange instance of the start values, initialized.
fn me() -> ParachuteDescentModel {
    let mut m = ParachuteDescentModel::new();
    m.exit_initialization_mode(Interface::ModelExchange, &mut |_, _| {})
        .unwrap();
    m
}

/// The Model Exchange state at release with the states `y` set at `t` \[s\].
fn me_at(t: f64, y: [f64; 6]) -> ParachuteDescentModel {
    use crate::fmi::model::ModelExchange;
    let mut m = me();
    m.set_time(t).unwrap();
    m.set_continuous_states(&y).unwrap();
    m
}

/// A host that stepped past several kinks at once (the wind levels at 1500 m and 500 m, and
/// the trigger altitude) has them all passed in one event update: no kink is left below (the
/// lowest level is the ground's, at 0 m), and the main is triggered.
#[test]
fn an_event_update_passes_every_kink_the_host_stepped_over() {
    use crate::fmi::model::ModelExchange;
    let mut m = me_at(40.0, [0.0, 0.0, 400.0, 10.0, 0.0, -20.0]);
    assert!(
        m.completed_integrator_step(&mut |_, _| {}).unwrap(),
        "an event is due"
    );
    m.event_update(&mut |_, _| {}).unwrap();
    let z_below = m.get_real(vr::z_below).unwrap();
    // 1: none left below (one passed only would leave 400 - 500)
    assert_eq!(z_below.abs(), 1.0);
    let Phase::Me(me) = &m.phase else {
        unreachable!()
    };
    assert_eq!(me.course.t_trigger, Some(40.0));
}

/// After the touchdown the event update keeps asking to terminate and gives no next time
/// event; a restored state must not hold a touchdown after its own time.
#[test]
fn the_touchdown_ends_model_exchange_and_a_state_cannot_move_it_later() {
    use crate::fmi::bytes::{Reader, Writer};
    use crate::fmi::model::ModelExchange;
    // before the drogue's line stretch (1 s): a time event is still ahead of the touchdown
    let mut m = me_at(0.5, [0.0, 0.0, -0.5, 10.0, 0.0, -20.0]);
    for _ in 0..2 {
        let info = m.event_update(&mut |_, _| {}).unwrap();
        assert!(info.terminate_simulation && info.next_event_time.is_none());
    }
    assert!(m.get_boolean(vr::touchdown).unwrap());
    let mut w = Writer::default();
    m.save(&mut w);
    let bytes = w.buf;
    assert!(
        ParachuteDescentModel::load(&mut Reader::new(&bytes), Interface::ModelExchange).is_ok()
    );
    let Phase::Me(me) = &mut m.phase else {
        unreachable!()
    };
    me.touchdown = me.touchdown.map(|(t, y)| (t + 1.0, y));
    let mut w = Writer::default();
    m.save(&mut w);
    let bytes = w.buf;
    let e = ParachuteDescentModel::load(&mut Reader::new(&bytes), Interface::ModelExchange);
    assert!(e
        .unwrap_err()
        .to_string()
        .contains("a touchdown after the current time"));
    // nor an indicator's sign other than 1 or -1
    let Phase::Me(me) = &mut m.phase else {
        unreachable!()
    };
    me.touchdown = me.touchdown.map(|(t, y)| (t - 1.0, y));
    for (k, sign) in [(0, 0.5), (7, -2.0)] {
        let mut c = m.clone();
        let Phase::Me(me) = &mut c.phase else {
            unreachable!()
        };
        me.sign[k] = sign;
        let mut w = Writer::default();
        c.save(&mut w);
        let e = ParachuteDescentModel::load(&mut Reader::new(&w.buf), Interface::ModelExchange);
        assert!(
            e.unwrap_err().to_string().contains("an indicator's sign"),
            "{sign}"
        );
    }
    // and -1, which an event leaves where the host saw an indicator fall, is read back
    let Phase::Me(me) = &mut m.phase else {
        unreachable!()
    };
    me.sign[3] = -1.0;
    let mut w = Writer::default();
    m.save(&mut w);
    let back = ParachuteDescentModel::load(&mut Reader::new(&w.buf), Interface::ModelExchange);
    let Phase::Me(read) = &back.unwrap().phase else {
        unreachable!()
    };
    assert_eq!(read.sign[3], -1.0);
}
