//! The rules a parameter's value must follow, and why a set of inputs describes no
//! descent: what every module that takes parameters shares.

use std::fmt;

/// Why a set of inputs describes no descent.
#[derive(Clone, Debug, PartialEq)]
pub enum ParamError {
    /// The canopy number is not in Table 1.
    UnknownCanopy(i32),
    /// A value that must be finite and > 0 is not.
    NotPositive(&'static str, f64),
    /// A value that must be finite and >= 0 is not.
    Negative(&'static str, f64),
    /// SF must be finite and > 1.
    SteadyFactor(f64),
    /// The drag area at line stretch exceeds the full drag area.
    InitialDragArea { CDA_i: f64, CDA0: f64 },
    /// reef_stages is not 0..=3.
    ReefStages(i32),
    /// A value that must lie in (0, 1) does not.
    NotAFraction(&'static str, f64),
    /// A value that must be 0 (the default it stands for) or at least `min` is not.
    ZeroOrAtLeast {
        name: &'static str,
        v: f64,
        default: &'static str,
        min: f64,
    },
    /// A stage's value does not exceed the one of the stage before.
    NotIncreasing {
        name: &'static str,
        v: f64,
        before: &'static str,
        prev: f64,
    },
    /// The drag area at line stretch exceeds the first reefed stage's.
    FirstStageArea { CDA_i: f64, CDA_1: f64 },
    /// An over-inflation factor that is not finite and >= 1.
    Overshoot { name: &'static str, Cx: f64 },
    /// An over-inflation factor > 1 with no time to return to the target.
    NoReturn {
        name: &'static str,
        Cx_name: &'static str,
        Cx: f64,
    },
    /// A value that must be finite and within \[min, max\] is not (`what`: the range's
    /// meaning, for the message).
    OutOfRange {
        name: &'static str,
        v: f64,
        min: f64,
        max: f64,
        what: &'static str,
    },
}

/// A number as a message shows it: the shortest text that reads back as the same double,
/// with an exponent where the plain decimal would run long (1e-300, not 300 digits), and no
/// ".0" on whole numbers (2, 0.3, 1e-300, inf, NaN).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Shortest(pub f64);

impl fmt::Display for Shortest {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let s = format!("{:?}", self.0);
        f.write_str(s.strip_suffix(".0").unwrap_or(&s))
    }
}

impl fmt::Display for ParamError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let n = |x: &f64| Shortest(*x);
        match self {
            ParamError::UnknownCanopy(no) => {
                write!(f, "canopy = {no} is not a Table 1 canopy (1..16)")
            }
            ParamError::NotPositive(name, v) => {
                write!(f, "{name} = {} must be finite and > 0", n(v))
            }
            ParamError::Negative(name, v) => {
                write!(f, "{name} = {} must be finite and >= 0", n(v))
            }
            ParamError::SteadyFactor(v) => write!(f, "SF = {} must be finite and > 1", n(v)),
            ParamError::InitialDragArea { CDA_i, CDA0 } => write!(
                f,
                "CDA_i = {} m2 exceeds the full drag area (CDA)0 = {} m2",
                n(CDA_i),
                n(CDA0)
            ),
            ParamError::ReefStages(k) => {
                write!(f, "reef_stages = {k} must be 0, 1, 2 or 3")
            }
            ParamError::ZeroOrAtLeast {
                name,
                v,
                default,
                min,
            } => write!(
                f,
                "{name} = {} must be 0 ({default}) or at least {}",
                n(v),
                n(min)
            ),
            ParamError::NotAFraction(name, v) => {
                write!(f, "{name} = {} must lie strictly between 0 and 1", n(v))
            }
            ParamError::NotIncreasing {
                name,
                v,
                before,
                prev,
            } => write!(f, "{name} = {} must exceed {before} = {}", n(v), n(prev)),
            ParamError::FirstStageArea { CDA_i, CDA_1 } => write!(
                f,
                "CDA_i = {} m2 exceeds the first reefed stage's drag area \
                 reef_ratio_1*(CDA)0 = {} m2",
                n(CDA_i),
                n(CDA_1)
            ),
            ParamError::Overshoot { name, Cx } => write!(
                f,
                "{name} = {} must be finite and >= 1 (1: no over-inflation)",
                n(Cx)
            ),
            ParamError::NoReturn { name, Cx_name, Cx } => write!(
                f,
                "{name} = 0, but {Cx_name} = {} > 1 needs a time > 0 to return to the \
                 stage's drag area",
                n(Cx)
            ),
            ParamError::OutOfRange {
                name,
                v,
                min,
                max,
                what,
            } => write!(
                f,
                "{name} = {} must lie in [{}, {}] ({what})",
                n(v),
                n(min),
                n(max)
            ),
        }
    }
}

impl std::error::Error for ParamError {}

impl ParamError {
    /// The same error with every parameter name it holds passed through `f` (a model with
    /// two canopies names the drogue's `drogue_n` where the canopy's rule says `n`).
    pub fn renamed(self, f: impl Fn(&'static str) -> &'static str) -> ParamError {
        use ParamError as E;
        match self {
            E::NotPositive(name, v) => E::NotPositive(f(name), v),
            E::Negative(name, v) => E::Negative(f(name), v),
            E::NotAFraction(name, v) => E::NotAFraction(f(name), v),
            E::ZeroOrAtLeast {
                name,
                v,
                default,
                min,
            } => E::ZeroOrAtLeast {
                name: f(name),
                v,
                default,
                min,
            },
            E::NotIncreasing {
                name,
                v,
                before,
                prev,
            } => E::NotIncreasing {
                name: f(name),
                v,
                before: f(before),
                prev,
            },
            E::Overshoot { name, Cx } => E::Overshoot { name: f(name), Cx },
            E::NoReturn { name, Cx_name, Cx } => E::NoReturn {
                name: f(name),
                Cx_name: f(Cx_name),
                Cx,
            },
            E::OutOfRange {
                name,
                v,
                min,
                max,
                what,
            } => E::OutOfRange {
                name: f(name),
                v,
                min,
                max,
                what,
            },
            other => other,
        }
    }
}

/// Checks that `v` is finite and > 0.
pub fn positive(name: &'static str, v: f64) -> Result<f64, ParamError> {
    if v.is_finite() && v > 0.0 {
        Ok(v)
    } else {
        Err(ParamError::NotPositive(name, v))
    }
}

/// Checks that `v` is finite and >= 0.
pub fn non_negative(name: &'static str, v: f64) -> Result<f64, ParamError> {
    if v.is_finite() && v >= 0.0 {
        Ok(v)
    } else {
        Err(ParamError::Negative(name, v))
    }
}

/// Checks that `v` is 0 (standing for `default`) or finite and at least `min`.
pub fn zero_or_at_least(
    name: &'static str,
    v: f64,
    default: &'static str,
    min: f64,
) -> Result<f64, ParamError> {
    if v == 0.0 || (v.is_finite() && v >= min) {
        Ok(v)
    } else {
        Err(ParamError::ZeroOrAtLeast {
            name,
            v,
            default,
            min,
        })
    }
}

/// Checks that `v` is finite and within \[`min`, `max`\] (`what`: why, for the message).
pub fn within(
    name: &'static str,
    v: f64,
    min: f64,
    max: f64,
    what: &'static str,
) -> Result<f64, ParamError> {
    if v >= min && v <= max {
        Ok(v)
    } else {
        Err(ParamError::OutOfRange {
            name,
            v,
            min,
            max,
            what,
        })
    }
}

/// Checks that `v` lies strictly between 0 and 1.
pub fn fraction(name: &'static str, v: f64) -> Result<f64, ParamError> {
    if v > 0.0 && v < 1.0 {
        Ok(v)
    } else {
        Err(ParamError::NotAFraction(name, v))
    }
}

/// Checks that the steady factor is finite and > 1.
pub fn steady_factor(v: f64) -> Result<f64, ParamError> {
    if v.is_finite() && v > 1.0 {
        Ok(v)
    } else {
        Err(ParamError::SteadyFactor(v))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Every name an error holds is renamed, and nothing else changes.
    #[test]
    fn renamed_prefixes_every_name_an_error_holds() {
        let main = |n: &'static str| -> &'static str {
            match n {
                "n" => "main_n",
                "reef_ratio_1" => "main_reef_ratio_1",
                "reef_ratio_2" => "main_reef_ratio_2",
                "Cx" => "main_Cx",
                "t_x" => "main_t_x",
                other => other,
            }
        };
        let says = |e: ParamError| e.renamed(main).to_string();
        assert_eq!(
            says(ParamError::NotPositive("n", -1.0)),
            "main_n = -1 must be finite and > 0"
        );
        let not_increasing = ParamError::NotIncreasing {
            name: "reef_ratio_2",
            v: 0.1,
            before: "reef_ratio_1",
            prev: 0.2,
        };
        assert_eq!(
            says(not_increasing),
            "main_reef_ratio_2 = 0.1 must exceed main_reef_ratio_1 = 0.2"
        );
        let no_return = ParamError::NoReturn {
            name: "t_x",
            Cx_name: "Cx",
            Cx: 1.5,
        };
        assert!(says(no_return).starts_with("main_t_x = 0, but main_Cx = 1.5"));
        for e in [
            ParamError::Negative("n", -1.0),
            ParamError::NotAFraction("n", 2.0),
            ParamError::Overshoot { name: "n", Cx: 0.5 },
            ParamError::ZeroOrAtLeast {
                name: "n",
                v: 1e-9,
                default: "the canopy's n",
                min: 0.01,
            },
            ParamError::OutOfRange {
                name: "n",
                v: 9.0,
                min: 0.0,
                max: 1.0,
                what: "x",
            },
        ] {
            assert!(says(e.clone()).starts_with("main_n = "), "{e:?}");
        }
        assert_eq!(
            ParamError::SteadyFactor(0.5).renamed(main),
            ParamError::SteadyFactor(0.5)
        );
    }

    /// Each rule at and beside its bounds, and its error naming the value.
    #[test]
    fn each_rule_holds_at_its_bounds() {
        let tiny = f64::from_bits(1);
        assert_eq!(positive("x", tiny), Ok(tiny));
        for v in [0.0, -0.0, -1.0, f64::NAN, f64::INFINITY] {
            assert!(positive("x", v).is_err(), "{v}");
        }
        assert_eq!(non_negative("x", 0.0), Ok(0.0));
        assert!(non_negative("x", -tiny).is_err() && non_negative("x", f64::NAN).is_err());
        assert!(non_negative("x", f64::INFINITY).is_err());
        assert_eq!(steady_factor(1.0 + f64::EPSILON), Ok(1.0 + f64::EPSILON));
        assert!(steady_factor(1.0).is_err() && steady_factor(f64::INFINITY).is_err());
        for v in [tiny, 0.5, 1.0 - f64::EPSILON / 2.0] {
            assert_eq!(fraction("r", v), Ok(v));
        }
        for v in [0.0, 1.0, -0.5, 2.0, f64::NAN] {
            assert!(fraction("r", v).is_err(), "{v}");
        }
        assert_eq!(zero_or_at_least("n", 0.0, "the canopy's n", 0.01), Ok(0.0));
        assert_eq!(
            zero_or_at_least("n", 0.01, "the canopy's n", 0.01),
            Ok(0.01)
        );
        for v in [5e-324, 0.009, -1.0, f64::INFINITY, f64::NAN] {
            let e = zero_or_at_least("n", v, "the canopy's n", 0.01).unwrap_err();
            assert!(
                matches!(e, ParamError::ZeroOrAtLeast { min, .. } if min == 0.01),
                "{v}"
            );
        }
        let shown = zero_or_at_least("reef_n_1", 5e-324, "the canopy's n", 0.01).unwrap_err();
        assert_eq!(
            shown.to_string(),
            "reef_n_1 = 5e-324 must be 0 (the canopy's n) or at least 0.01"
        );
        for v in [-1.0, 0.0, 2.0] {
            assert_eq!(within("dT", v, -1.0, 2.0, "the day"), Ok(v));
        }
        for v in [-1.0 - f64::EPSILON, 2.0 + 2.0 * f64::EPSILON, f64::NAN] {
            assert!(within("dT", v, -1.0, 2.0, "the day").is_err(), "{v}");
        }
        assert_eq!(
            within("dT", 3.0, -1.0, 2.0, "the day")
                .unwrap_err()
                .to_string(),
            "dT = 3 must lie in [-1, 2] (the day)"
        );
    }
}
