//! The canopy catalogue: Table 1 of the seed paper.

/// The two groups of the paper's classification (Table 1, Eq. 3).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum CanopyClass {
    /// Slotted and cross canopies: the drag area grows linearly, beta = 1.
    Slotted,
    /// Solid textile canopies: the drag area grows quadratically, beta = 2.
    SolidTextile,
}

/// One row of Table 1.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Canopy {
    /// Table 1 number, 1..=16 (also the FMU's `canopy` enumeration value).
    pub no: i32,
    /// The paper's name of the canopy type.
    pub name: &'static str,
    /// Slotted (beta = 1) or solid textile (beta = 2).
    pub class: CanopyClass,
    /// Lower end of the drag coefficient range CD0 \[1\].
    pub CD0_min: f64,
    /// Upper end of the drag coefficient range CD0 \[1\].
    pub CD0_max: f64,
    /// Filling parameter n \[1\] of Eq. 1 and Eq. 2.
    pub n: f64,
}

#[allow(non_snake_case)]
impl Canopy {
    /// Default drag coefficient CD0 \[1\]: the middle of Table 1's range.
    pub fn CD0(&self) -> f64 {
        0.5 * (self.CD0_min + self.CD0_max)
    }

    /// Inflation exponent beta \[1\] of Eq. 3: 1 for slotted and cross, 2 for solid textile.
    pub fn beta(&self) -> f64 {
        match self.class {
            CanopyClass::Slotted => 1.0,
            CanopyClass::SolidTextile => 2.0,
        }
    }

    /// Looks a canopy up by its Table 1 number (1..=16).
    pub fn by_no(no: i32) -> Option<&'static Canopy> {
        usize::try_from(no)
            .ok()
            .and_then(|i| i.checked_sub(1))
            .and_then(|i| CANOPIES.get(i))
    }

    /// The value of the `canopy` parameter: a Table 1 number.
    pub fn checked(v: i32) -> Result<i32, String> {
        Canopy::by_no(v)
            .map(|c| c.no)
            .ok_or_else(|| format!("canopy = {v} is not a Table 1 canopy (1..16)"))
    }

    /// The value of the `canopy_no` parameter: 0 (use `canopy`) or a Table 1 number.
    pub fn checked_no(v: i32) -> Result<i32, String> {
        if v == 0 || Canopy::by_no(v).is_some() {
            Ok(v)
        } else {
            Err(format!(
                "canopy_no = {v} is neither 0 (use canopy) nor a Table 1 canopy (1..16)"
            ))
        }
    }
}

const fn row(
    no: i32,
    name: &'static str,
    class: CanopyClass,
    CD0_min: f64,
    CD0_max: f64,
    n: f64,
) -> Canopy {
    Canopy {
        no,
        name,
        class,
        CD0_min,
        CD0_max,
        n,
    }
}

include!(concat!(env!("OUT_DIR"), "/canopies.rs"));

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn numbers_are_positions() {
        for (i, c) in CANOPIES.iter().enumerate() {
            assert_eq!(c.no as usize, i + 1);
            assert_eq!(Canopy::by_no(c.no), Some(c));
            assert!(c.CD0_min < c.CD0_max && c.n > 0.0);
        }
        assert!(Canopy::by_no(0).is_none());
        assert!(Canopy::by_no(17).is_none());
        assert!(Canopy::by_no(-1).is_none());
    }

    #[test]
    fn beta_follows_the_class() {
        assert_eq!(Canopy::by_no(7).unwrap().beta(), 1.0); // cross is in the beta = 1 group
        assert_eq!(Canopy::by_no(8).unwrap().beta(), 2.0);
        assert!((Canopy::by_no(3).unwrap().CD0() - 0.38).abs() < 1e-15);
    }

    /// data/canopies.csv (which CANOPIES is generated from) against the paper's printed
    /// Table 1, cell by cell: number, type, CD0 range and n; the class from the merged class
    /// cells (rows 1-7 slotted, 8-16 solid textile).
    #[test]
    fn transcription_matches_the_paper() {
        let printed = include_str!("../../../data/paper-table1.txt");
        let rows: Vec<Vec<&str>> = printed
            .lines()
            .filter(|l| !l.starts_with('#'))
            .map(|l| l.split('\t').collect::<Vec<_>>())
            .filter(|c| c.len() == 5 && c[1].parse::<i32>().is_ok())
            .collect();
        assert_eq!(rows.len(), CANOPIES.len());
        for (c, row) in CANOPIES.iter().zip(&rows) {
            assert_eq!(row[1].parse::<i32>().unwrap(), c.no);
            assert_eq!(row[2], c.name, "type of row {}", c.no);
            let (lo, hi) = row[3].split_once('-').expect("a range");
            let num = |s: &str| s.trim().parse::<f64>().unwrap();
            assert_eq!(
                (num(lo), num(hi)),
                (c.CD0_min, c.CD0_max),
                "CD0 of {}",
                c.name
            );
            assert_eq!(num(row[4]), c.n, "n of {}", c.name);
            let class = if c.no <= 7 {
                CanopyClass::Slotted
            } else {
                CanopyClass::SolidTextile
            };
            assert_eq!(c.class, class, "class of {}", c.name);
        }
    }
}
