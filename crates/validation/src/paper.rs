//! The seed paper's acceptance data: Tables 2-6 (transcribed in `data/paper-tables.csv`) and
//! the rows where the paper disagrees with itself. Used by the demo, the report and tests.

/// One printed row of Tables 2-6.
#[derive(Clone, Debug, PartialEq)]
pub struct PaperRow {
    /// Table number, 2..=6.
    pub table: u32,
    /// Recovery mass m \[kg\].
    pub m: f64,
    /// Velocity at line stretch V0 \[m/s\].
    pub V0: f64,
    /// Table 1 canopy number.
    pub canopy: i32,
    /// Canopy name as printed.
    pub name: String,
    /// Steady distance \[m\].
    pub x_steady: f64,
    /// Filling time t_f \[s\].
    pub t_f: f64,
    /// Maximum acceleration \[g\].
    pub a_max_g: f64,
    /// Opening-shock instant t_O \[s\].
    pub t_O: f64,
    /// t_O/t_f \[1\].
    pub t_O_over_t_f: f64,
}

/// The transcription, embedded so that nothing reads files at run time.
pub const TABLES_CSV: &str = include_str!("../../../data/paper-tables.csv");

/// All 80 rows in the paper's order.
pub fn rows() -> Vec<PaperRow> {
    TABLES_CSV
        .lines()
        .filter(|l| !l.starts_with('#') && !l.starts_with("table,") && !l.trim().is_empty())
        .map(|l| {
            let f: Vec<&str> = l.split(',').collect();
            let num =
                |i: usize| -> f64 { f[i].trim().parse().expect("number in paper-tables.csv") };
            PaperRow {
                table: num(0) as u32,
                m: num(1),
                V0: num(2),
                canopy: num(3) as i32,
                name: f[4].to_string(),
                x_steady: num(5),
                t_f: num(6),
                a_max_g: num(7),
                t_O: num(8),
                t_O_over_t_f: num(9),
            }
        })
        .collect()
}

/// The quantity a discrepancy concerns.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Column {
    SteadyDistance,
    MaxAcceleration,
}

/// A printed value that an accurate solution of the paper's own model cannot reproduce.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Discrepancy {
    /// Table number.
    pub table: u32,
    /// Table 1 canopy number, or `None` for the whole table.
    pub canopy: Option<i32>,
    pub column: Column,
    /// Why (the evidence).
    pub why: &'static str,
}

/// The known disagreements inside the paper (measured; see docs and the tests).
pub const DISCREPANCIES: [Discrepancy; 4] = [
    Discrepancy {
        table: 2,
        canopy: Some(8),
        column: Column::MaxAcceleration,
        why: "Flat circular 23.48 g breaks Table 2's own ordering by filling time (accurate: about 23.01 g)",
    },
    Discrepancy {
        table: 2,
        canopy: Some(9),
        column: Column::MaxAcceleration,
        why: "Conical 23.34 g breaks Table 2's own ordering by filling time (accurate: about 23.49 g)",
    },
    Discrepancy {
        table: 4,
        canopy: Some(5),
        column: Column::MaxAcceleration,
        why: "Ringsail 5.573 g; its own filling time gives about 5.87 g",
    },
    Discrepancy {
        table: 6,
        canopy: None,
        column: Column::SteadyDistance,
        why: "every Table 6 steady distance is 3-4 % below what its own filling times give",
    },
];

/// The discrepancy, if any, that covers this row and column.
pub fn discrepancy(table: u32, canopy: i32, column: Column) -> Option<&'static Discrepancy> {
    DISCREPANCIES
        .iter()
        .find(|d| d.table == table && d.column == column && d.canopy.is_none_or(|c| c == canopy))
}

/// Acceptance bounds (issue 2/3): filling time and steady distance within 0.5 %, maximum
/// acceleration within 1 %, t_O within 0.01 s (printed with two or three digits).
pub const TOL_T_F: f64 = 5e-3;
pub const TOL_X_STEADY: f64 = 5e-3;
pub const TOL_A_MAX: f64 = 1e-2;
pub const TOL_T_O: f64 = 0.01;

/// How one column of a computed row compares with the printed value.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Finding {
    /// Outside the bound, and a documented discrepancy of the paper covers it.
    PaperOutlier(&'static str),
    /// Outside the bound with no documented reason: a failure.
    Fail(&'static str),
}

/// How a computed row compares with the printed one, under the bounds above: the columns
/// outside their bounds (none: the row agrees).
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Verdict(pub Vec<Finding>);

impl Verdict {
    /// Every column within its bound.
    pub fn ok(&self) -> bool {
        self.0.is_empty()
    }

    /// Some column is outside its bound without a documented discrepancy.
    pub fn failed(&self) -> bool {
        self.0.iter().any(|f| matches!(f, Finding::Fail(_)))
    }
}

/// "ok", or the findings: "paper outlier (x_steady)", "FAIL (t_f)", ...
impl std::fmt::Display for Verdict {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        if self.ok() {
            return f.write_str("ok");
        }
        for (i, finding) in self.0.iter().enumerate() {
            let sep = if i == 0 { "" } else { ", " };
            match finding {
                Finding::PaperOutlier(what) => write!(f, "{sep}paper outlier ({what})")?,
                Finding::Fail(what) => write!(f, "{sep}FAIL ({what})")?,
            }
        }
        Ok(())
    }
}

/// The verdict on a computed row.
#[allow(non_snake_case)]
pub fn verdict(r: &PaperRow, t_f: f64, x_steady: f64, a_max_g: f64, t_O: f64) -> Verdict {
    let mut v = Vec::new();
    let mut judge = |good: bool, col: Option<Column>, what: &'static str| {
        if !good {
            v.push(match col.and_then(|c| discrepancy(r.table, r.canopy, c)) {
                Some(_) => Finding::PaperOutlier(what),
                None => Finding::Fail(what),
            });
        }
    };
    let rel = |a: f64, b: f64| (a / b - 1.0).abs();
    judge(
        rel(x_steady, r.x_steady) <= TOL_X_STEADY,
        Some(Column::SteadyDistance),
        "x_steady",
    );
    judge(rel(t_f, r.t_f) <= TOL_T_F, None, "t_f");
    judge(
        rel(a_max_g, r.a_max_g) <= TOL_A_MAX,
        Some(Column::MaxAcceleration),
        "a_max",
    );
    judge((t_O - r.t_O).abs() <= TOL_T_O, None, "t_O");
    Verdict(v)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn eighty_rows_sixteen_per_table() {
        let r = rows();
        assert_eq!(r.len(), 80);
        for t in 2..=6 {
            assert_eq!(r.iter().filter(|x| x.table == t).count(), 16);
        }
        assert!(discrepancy(6, 3, Column::SteadyDistance).is_some());
        assert!(discrepancy(2, 8, Column::MaxAcceleration).is_some());
        assert!(discrepancy(2, 3, Column::MaxAcceleration).is_none());
    }
}
