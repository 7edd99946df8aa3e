use super::*;

fn level(h: f64, east: f64, north: f64) -> Level {
    Level { h, east, north }
}

/// The reference descent's profile: linear between levels, constant outside them.
#[test]
fn the_profile_is_linear_between_levels_and_constant_outside() {
    let w = Wind::new(&[
        level(0.0, 3.0, 0.0),
        level(500.0, 8.0, 2.0),
        level(1500.0, 12.0, 4.0),
        level(3000.0, 15.0, 6.0),
    ])
    .unwrap();
    assert_eq!(w.at(-10.0), [3.0, 0.0]);
    assert_eq!(w.at(250.0), [5.5, 1.0]);
    assert_eq!(w.at(1000.0), [10.0, 3.0]);
    assert_eq!(w.at(2250.0), [13.5, 5.0]);
    assert_eq!(w.at(9000.0), [15.0, 6.0]);
    for (k, l) in w.levels().iter().enumerate() {
        assert_eq!(w.at(l.h), [l.east, l.north], "level {k}");
        assert_eq!(w.piece(l.h), k + 1);
    }
    // a piece's line extends beyond it, with its slope
    let (v, slope) = w.at_in(2, 1600.0);
    assert_eq!(slope, [0.004, 0.002]);
    assert!(
        (v[0] - 12.4).abs() < 1e-12 && (v[1] - 4.2).abs() < 1e-12,
        "{v:?}"
    );
    assert_eq!(w.at_in(0, 1e4), ([3.0, 0.0], [0.0; 2]));
    assert_eq!(w.at_in(4, -1e4), ([15.0, 6.0], [0.0; 2]));
}

#[test]
fn no_level_is_still_air_and_one_is_constant() {
    let still = Wind::still();
    assert_eq!((still.at(100.0), still.piece(100.0)), ([0.0; 2], 0));
    assert_eq!(still.kinks().count(), 0);
    let one = Wind::new(&[level(100.0, -4.0, 2.0)]).unwrap();
    assert_eq!(one.at(0.0), [-4.0, 2.0]);
    assert_eq!(one.at(1e4), [-4.0, 2.0]);
}

#[test]
fn bad_levels_are_refused_by_name() {
    let e = Wind::new(&[level(10.0, 0.0, 0.0), level(10.0, 1.0, 0.0)]).unwrap_err();
    assert_eq!(e.to_string(), "wind_h_2 = 10 must exceed wind_h_1 = 10");
    let e = Wind::new(&[level(0.0, f64::NAN, 0.0)]).unwrap_err();
    assert!(e.to_string().starts_with("wind_e_1 = NaN"), "{e}");
    let e = Wind::new(&[level(0.0, 0.0, 301.0)]).unwrap_err();
    assert!(e.to_string().starts_with("wind_n_1 = 301"), "{e}");
    assert!(Wind::new(&[level(0.0, 0.0, 0.0); 9]).is_err());
}
