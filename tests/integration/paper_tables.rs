//! Tables 2-6 of the paper through the FMU's C ABI (in-process): every one of the 80 rows.
//! Bounds, from the printed digits: filling time and steady distance within 0.5 %, maximum
//! acceleration within 1 %, t_O within 0.01 s. The paper's own outliers are asserted as
//! outliers at their measured deviation, so the test fails if the model changes.
#![allow(non_snake_case)] // the paper's nomenclature (V0, t_O, ...)

use crate::common::host::{api, Api, Fmu};
use parachute::parachute_description::vr;
use parachute_validation::paper::{self, Column, PaperRow};

struct Got {
    t_f: f64,
    x_steady: f64,
    a_max_g: f64,
    t_O: f64,
}

fn run(api: &Api, r: &PaperRow) -> Got {
    let mut fmu = Fmu::new(api);
    fmu.set_integer(vr::canopy, r.canopy);
    fmu.set_real(vr::m, r.m);
    fmu.set_real(vr::V0, r.V0);
    fmu.initialize(None);
    let h = 0.01;
    let mut k = 0;
    while !fmu.get_boolean(vr::steady) {
        assert_eq!(fmu.do_step(k as f64 * h, h), 0);
        k += 1;
        assert!(k < 10_000, "no steady descent");
    }
    Got {
        t_f: fmu.get_real(vr::t_f),
        x_steady: fmu.get_real(vr::x_steady),
        a_max_g: fmu.get_real(vr::a_max_g),
        t_O: fmu.get_real(vr::t_O),
    }
}

fn pct(a: f64, b: f64) -> f64 {
    100.0 * (a / b - 1.0)
}

/// A printed outlier: (table, canopy, column, measured deviation of the FMU from the print
/// in %). The band is ±0.05 percentage points: the FMU is deterministic, and the print's last
/// digit is worth less than that.
const OUTLIERS: [(u32, i32, Column, f64); 2] = [
    (2, 8, Column::MaxAcceleration, -2.00),
    (4, 5, Column::MaxAcceleration, 5.37),
];

/// Table 6's steady distances: documented as 3-4 % below what the filling times give;
/// measured (FMU above print) from +3.00 % to +4.09 %, asserted as that band ±0.05.
const TABLE_6_BAND: (f64, f64) = (2.95, 4.14);

#[test]
fn tables_2_to_6_match_the_paper_or_its_documented_outliers() {
    let api = api("Parachute");
    let rows = paper::rows();
    assert_eq!(rows.len(), 80);
    let mut failures = Vec::new();
    for r in &rows {
        let g = run(&api, r);
        let id = format!("Table {} {}", r.table, r.name);
        let (dt, dx, da) = (
            pct(g.t_f, r.t_f),
            pct(g.x_steady, r.x_steady),
            pct(g.a_max_g, r.a_max_g),
        );
        if dt.abs() > 100.0 * paper::TOL_T_F {
            failures.push(format!("{id}: t_f {dt:+.2} %"));
        }
        if (g.t_O - r.t_O).abs() > paper::TOL_T_O {
            failures.push(format!("{id}: t_O {} vs {}", g.t_O, r.t_O));
        }
        if r.table == 6 {
            if !(TABLE_6_BAND.0..=TABLE_6_BAND.1).contains(&dx) {
                failures.push(format!(
                    "{id}: x_steady {dx:+.2} % outside the documented band"
                ));
            }
        } else if dx.abs() > 100.0 * paper::TOL_X_STEADY {
            failures.push(format!("{id}: x_steady {dx:+.2} %"));
        }
        match OUTLIERS
            .iter()
            .find(|o| o.0 == r.table && o.1 == r.canopy && o.2 == Column::MaxAcceleration)
        {
            Some(o) => {
                assert!(paper::discrepancy(r.table, r.canopy, o.2).is_some());
                if (da - o.3).abs() > 0.05 {
                    failures.push(format!(
                        "{id}: outlier a_max {da:+.2} %, measured {:+.2} %",
                        o.3
                    ));
                }
            }
            None if da.abs() > 100.0 * paper::TOL_A_MAX => {
                failures.push(format!("{id}: a_max {da:+.2} %"))
            }
            None => {}
        }
    }
    assert!(failures.is_empty(), "{}", failures.join("\n"));
}

#[test]
fn conical_in_table_2_is_listed_but_within_the_bound() {
    // Listed in ../shared as an outlier of the table's ordering; the accurate value differs
    // from the print by +0.65 %, inside the 1 % bound, so it passes as an ordinary row.
    let api = api("Parachute");
    let r = paper::rows()
        .into_iter()
        .find(|r| r.table == 2 && r.canopy == 9)
        .unwrap();
    let da = pct(run(&api, &r).a_max_g, r.a_max_g);
    assert!((da - 0.65).abs() < 0.05, "{da}");
}
