//! Where the filling-time law (Eq. 2) is validated: line-stretch velocities from 46 to
//! 152 m/s (Knacke, as the paper's section IV quotes him, regardless of compressibility) and
//! mass ratios R_m = rho·(CDA)0^1.5/m up to 10 (section II: beyond, descents too slow for
//! most applications). Outside, the model computes as inside; the FMUs say so.

/// The lowest and highest line-stretch velocity Eq. 2 is validated for \[m/s\].
pub const V_MIN: f64 = 46.0;
pub const V_MAX: f64 = 152.0;

/// The largest mass ratio Eq. 2 is stated for \[1\].
pub const R_M_MAX: f64 = 10.0;

/// Whether a line-stretch velocity `V` \[m/s\] lies in Eq. 2's validated range.
pub fn speed_in_range(V: f64) -> bool {
    (V_MIN..=V_MAX).contains(&V)
}

/// Whether a mass ratio `R_m` \[1\] lies in Eq. 2's validated range.
pub fn mass_ratio_in_range(R_m: f64) -> bool {
    R_m <= R_M_MAX
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_ranges_are_closed_at_the_papers_bounds() {
        for (V, inside) in [
            (45.99, false),
            (46.0, true),
            (100.0, true),
            (152.0, true),
            (152.01, false),
        ] {
            assert_eq!(speed_in_range(V), inside, "V = {V}");
        }
        assert!(!speed_in_range(f64::NAN));
        for (R_m, inside) in [(0.0, true), (10.0, true), (10.01, false)] {
            assert_eq!(mass_ratio_in_range(R_m), inside, "R_m = {R_m}");
        }
    }
}
