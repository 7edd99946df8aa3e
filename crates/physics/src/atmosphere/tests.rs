use super::*;

/// The standard's published densities \[kg/m3\] (its Table I, five significant digits), at
/// the layer bases (geopotential km) and at geometric altitudes (m).
const AT_BASES: [(f64, f64); 8] = [
    (0.0, 1.2250),
    (11.0, 0.36392),
    (20.0, 0.088035),
    (32.0, 0.013225),
    (47.0, 1.4275e-3),
    (51.0, 8.6160e-4),
    (71.0, 6.4211e-5),
    (84.852, 6.958e-6),
];
const AT_Z: [(f64, f64); 5] = [
    (1000.0, 1.1117),
    (2000.0, 1.0066),
    (3000.0, 0.90925),
    (5000.0, 0.73643),
    (10_000.0, 0.41351),
];

/// Within half a unit of the last printed digit of `want` (`digits` significant).
fn printed(got: f64, want: f64, digits: i32) {
    let unit = 10f64.powi(want.abs().log10().floor() as i32 - (digits - 1));
    assert!(
        (got - want).abs() <= 0.5 * unit,
        "{got} is not {want} to {digits} digits"
    );
}

#[test]
fn densities_are_the_standards_table() {
    let a = Atmosphere::us76(0.0, 0.0).unwrap();
    for (H_km, want) in AT_BASES {
        let digits = if H_km == 84.852 { 4 } else { 5 };
        printed(a.rho(geometric(H_km * 1e3)), want, digits);
    }
    for (z, want) in AT_Z {
        printed(a.rho(z), want, 5);
    }
}

/// The pressures at the bases (Table 4 of the standard: 2.2632e4 ... 3.7338e-1 Pa).
#[test]
fn base_pressures_are_the_standards() {
    let want = [101_325.0, 22_632.0, 5_474.9, 868.02, 110.91, 66.939, 3.9564];
    for (l, p) in layers().iter().zip(want) {
        printed(l.p_b, p, 5);
    }
    printed(layers()[6].T_p(84_852.0).1, 0.37338, 5);
}

/// A ground above sea level shifts the profile; the offset scales ρ by T/(T + dT) at the
/// standard's pressure.
#[test]
fn ground_and_offset_move_the_profile() {
    let sea = Atmosphere::us76(0.0, 0.0).unwrap();
    let high = Atmosphere::us76(1500.0, 0.0).unwrap();
    assert_eq!(high.rho(500.0), sea.rho(2000.0));
    let hot = Atmosphere::us76(0.0, 15.0).unwrap();
    let T = 288.15 - 0.0065 * geopotential(1000.0);
    let ratio = hot.rho(1000.0) / sea.rho(1000.0);
    assert!(
        (ratio - T / (T + 15.0)).abs() < 4.0 * f64::EPSILON,
        "{ratio}"
    );
    assert_eq!(high.h_max(), 86_000.0 - 1500.0);
}

/// Each base is a kink: both layers' formulas meet there, the upper one holds it.
#[test]
fn the_layers_meet_at_their_bases() {
    let a = Atmosphere::us76(-400.0, 5.0).unwrap();
    let kinks: Vec<f64> = a.kinks().collect();
    assert_eq!(kinks.len(), MAX_LAYERS - 1);
    for (b, &h) in kinks.iter().enumerate().map(|(i, h)| (i + 1, h)) {
        let (below, above) = (a.rho_in(b - 1, h), a.rho_in(b, h));
        assert!(
            (below / above - 1.0).abs() < 1e-14,
            "base {b}: {below} {above}"
        );
        assert_eq!(a.layer(h), b);
        assert_eq!(a.layer(h - 1e-3), b - 1);
    }
    assert!(kinks.windows(2).all(|w| w[0] < w[1]));
    let c = Atmosphere::constant("rho", 1.2).unwrap();
    assert_eq!(c.kinks().count(), 0);
    assert_eq!((c.layer(5e4), c.rho(-3.0)), (0, 1.2));
    assert_eq!(c.rho_slope_in(0, 7.0), (1.2, 0.0));
}

/// dρ/dh against central differences (second order: with a 0.5 m step the error is
/// about 1e-11 relative, far below the 1e-8 asked).
#[test]
fn the_slope_is_the_densitys_derivative() {
    let a = Atmosphere::us76(200.0, -20.0).unwrap();
    for h in [0.0, 900.0, 10_500.0, 15_000.0, 25_000.0, 40_000.0, 60_000.0] {
        let b = a.layer(h);
        let d = 0.5;
        let fd = (a.rho_in(b, h + d) - a.rho_in(b, h - d)) / (2.0 * d);
        let (_, slope) = a.rho_slope_in(b, h);
        assert!((slope / fd - 1.0).abs() < 1e-8, "h = {h}: {slope} vs {fd}");
    }
}

#[test]
fn out_of_range_days_and_grounds_are_refused() {
    for (h_ground, dT) in [
        (-5001.0, 0.0),
        (86_001.0, 0.0),
        (0.0, -151.0),
        (f64::NAN, 0.0),
    ] {
        let e = Atmosphere::us76(h_ground, dT).unwrap_err();
        assert!(matches!(e, ParamError::OutOfRange { .. }), "{e}");
    }
    assert!(Atmosphere::constant("rho_const", 0.0).is_err());
}
