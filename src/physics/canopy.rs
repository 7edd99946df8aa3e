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
    /// Lower end of the drag coefficient range CD0 [1].
    pub CD0_min: f64,
    /// Upper end of the drag coefficient range CD0 [1].
    pub CD0_max: f64,
    /// Filling parameter n [1] of Eq. 1 and Eq. 2.
    pub n: f64,
}

#[allow(non_snake_case)]
impl Canopy {
    /// Default drag coefficient CD0 [1]: the middle of Table 1's range.
    pub fn CD0(&self) -> f64 {
        0.5 * (self.CD0_min + self.CD0_max)
    }

    /// Inflation exponent beta [1] of Eq. 3: 1 for slotted and cross, 2 for solid textile.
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

use CanopyClass::{Slotted, SolidTextile};

/// Table 1 of the paper, in the paper's order (index = number - 1).
pub const CANOPIES: [Canopy; 16] = [
    row(1, "Flat ribbon", Slotted, 0.45, 0.50, 14.0),
    row(2, "Conical ribbon", Slotted, 0.50, 0.55, 14.0),
    row(3, "Ribbon", Slotted, 0.30, 0.46, 14.0),
    row(4, "Ringslot", Slotted, 0.56, 0.65, 14.0),
    row(5, "Ringsail", Slotted, 0.75, 0.85, 7.0),
    row(6, "Disc-gap-band", Slotted, 0.52, 0.58, 10.0),
    row(7, "Cross", Slotted, 0.60, 0.85, 11.7),
    row(8, "Flat circular", SolidTextile, 0.75, 0.80, 8.0),
    row(9, "Conical", SolidTextile, 0.75, 0.90, 8.0),
    row(10, "Biconical", SolidTextile, 0.75, 0.92, 8.0),
    row(11, "Triconical", SolidTextile, 0.80, 0.96, 8.0),
    row(12, "Extended skirt 10%", SolidTextile, 0.78, 0.87, 10.0),
    row(13, "Extended skirt 14.3%", SolidTextile, 0.75, 0.90, 12.0),
    row(14, "Hemispherical", SolidTextile, 0.62, 0.77, 8.0),
    row(15, "Guide surface", SolidTextile, 0.28, 0.42, 5.0),
    row(16, "Annular", SolidTextile, 0.85, 0.95, 9.0),
];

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
}
