//! The filling law's pieces (Eq. 3): r^beta by its case, the drag area while filling, and
//! which side of a kink a quantity takes.

/// r^e for the filling law (Eq. 3), r = t/t_f in \[0, 1\]. The exponents of Table 1 (beta = 1
/// or 2, and beta - 1) are done as products: `powf` is the costliest part of Eq. 6.
#[inline]
pub fn ratio_pow(r: f64, e: f64) -> f64 {
    Power::of(e).apply(r)
}

/// The exponent e of r^e by its case (see [`ratio_pow`]): a caller that evaluates the
/// filling law many times picks the case once.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Power {
    /// e = 0: r^e = 1.
    Zero,
    /// e = 1: r.
    One,
    /// e = 2: r·r.
    Two,
    /// Any other e: `powf`.
    Real(f64),
}

impl Power {
    #[inline]
    pub fn of(e: f64) -> Power {
        if e == 0.0 {
            Power::Zero
        } else if e == 1.0 {
            Power::One
        } else if e == 2.0 {
            Power::Two
        } else {
            Power::Real(e)
        }
    }

    /// r^e.
    #[inline(always)]
    pub fn apply(self, r: f64) -> f64 {
        match self {
            Power::Zero => 1.0,
            Power::One => r,
            Power::Two => r * r,
            Power::Real(e) => r.powf(e),
        }
    }
}

/// Drag area while filling, Eq. 3 with (CDA)_i: (CDA)_i + ((CDA)0 - (CDA)_i)·r^beta \[m2\] at
/// the fraction `r` = t/t_f of the filling time.
#[allow(non_snake_case)]
#[inline(always)]
pub fn filling_CDA(CDA_i: f64, CDA0: f64, r: f64, beta: Power) -> f64 {
    CDA_i + (CDA0 - CDA_i) * beta.apply(r)
}

/// Which one-sided limit a quantity that jumps at t_f takes there.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Side {
    /// From before t_f: the filling law.
    Left,
    /// From after t_f: the full canopy (what a master extrapolating over the next step needs).
    Right,
}
