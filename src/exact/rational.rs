//! Exact rationals as text: parsing every way a coordinate can be written,
//! printing in the `"p/q"` contract form, and the nearest-f64 approximation.
//!
//! Accepted forms (optional sign everywhere a number starts):
//! `12`, `-3.25`, `.5`, `1e-300`, `6.02E23`, `3/7`, `-1.5/2.5`.
//! A decimal is read as the decimal it spells: `0.1` is exactly 1/10.
//! `nan`, `inf`, hexadecimal and empty strings are errors.

use rug::float::Round;
use rug::{Float, Integer, Rational};
use std::fmt;

/// Largest decimal exponent accepted (`1e100000`); larger ones are almost
/// certainly typos and would allocate huge integers.
pub const MAX_EXPONENT: i64 = 100_000;

#[derive(Clone, Debug, PartialEq, Eq)]
pub struct ParseError {
    pub text: String,
    pub why: &'static str,
}

impl fmt::Display for ParseError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let shown: String = self.text.chars().take(40).collect();
        write!(f, "not a number: '{}' ({})", shown, self.why)
    }
}

impl std::error::Error for ParseError {}

fn err(text: &str, why: &'static str) -> ParseError {
    ParseError {
        text: text.to_string(),
        why,
    }
}

/// Parses one exact rational.
pub fn parse_rational(text: &str) -> Result<Rational, ParseError> {
    let s = text.trim();
    if s.is_empty() {
        return Err(err(text, "empty"));
    }
    match s.split_once('/') {
        Some((p, q)) => {
            let p = parse_decimal(p.trim()).map_err(|why| err(text, why))?;
            let q = parse_decimal(q.trim()).map_err(|why| err(text, why))?;
            if q == 0 {
                return Err(err(text, "zero denominator"));
            }
            Ok(p / q)
        }
        None => parse_decimal(s).map_err(|why| err(text, why)),
    }
}

/// `[+-] digits [. digits] [(e|E) [+-] digits]`, at least one digit before
/// the exponent. The value is mantissa * 10^(exponent - fraction digits).
fn parse_decimal(s: &str) -> Result<Rational, &'static str> {
    let bytes = s.as_bytes();
    let mut i = 0;
    let negative = match bytes.first() {
        Some(b'-') => {
            i = 1;
            true
        }
        Some(b'+') => {
            i = 1;
            false
        }
        _ => false,
    };
    let mut digits = String::with_capacity(s.len());
    let mut fraction_digits: i64 = 0;
    let mut seen_point = false;
    while i < bytes.len() {
        match bytes[i] {
            b'0'..=b'9' => {
                digits.push(bytes[i] as char);
                if seen_point {
                    fraction_digits += 1;
                }
            }
            b'.' if !seen_point => seen_point = true,
            b'e' | b'E' => break,
            b'_' | b',' => return Err("digit separators are not accepted"),
            _ => {
                return Err(
                    if s.eq_ignore_ascii_case("nan")
                        || s.trim_start_matches(['+', '-'])
                            .to_ascii_lowercase()
                            .starts_with("inf")
                    {
                        "NaN and infinity are not coordinates"
                    } else {
                        "unexpected character"
                    },
                )
            }
        }
        i += 1;
    }
    if digits.is_empty() {
        return Err("no digits");
    }
    let mut exponent: i64 = 0;
    if i < bytes.len() {
        let e = &s[i + 1..];
        let (eneg, edigits) = match e.as_bytes().first() {
            Some(b'-') => (true, &e[1..]),
            Some(b'+') => (false, &e[1..]),
            _ => (false, e),
        };
        if edigits.is_empty() || !edigits.bytes().all(|b| b.is_ascii_digit()) {
            return Err("malformed exponent");
        }
        if edigits.len() > 7 {
            return Err("exponent too large");
        }
        exponent = edigits.parse::<i64>().map_err(|_| "malformed exponent")?;
        if eneg {
            exponent = -exponent;
        }
    }
    let scale = exponent - fraction_digits;
    if scale.abs() > MAX_EXPONENT {
        return Err("exponent too large");
    }
    let mut mantissa = Integer::from_str_radix(&digits, 10).map_err(|_| "malformed digits")?;
    if negative {
        mantissa = -mantissa;
    }
    let ten_pow = Integer::from(Integer::u_pow_u(10, scale.unsigned_abs() as u32));
    Ok(if scale >= 0 {
        Rational::from(mantissa * ten_pow)
    } else {
        Rational::from((mantissa, ten_pow))
    })
}

/// The contract form: `"p/q"` in lowest terms with q > 0, or `"p"` when q = 1.
pub fn format_rational(r: &Rational) -> String {
    if *r.denom() == 1 {
        r.numer().to_string()
    } else {
        format!("{}/{}", r.numer(), r.denom())
    }
}

/// The f64 nearest to `r` (ties to even). Values beyond f64's range give
/// ±infinity; callers that need finite approximations check for it.
pub fn to_f64_nearest(r: &Rational) -> f64 {
    // A 53-bit MPFR float has f64's precision but a far wider exponent
    // range, so this rounds once, correctly, except in f64's subnormal range
    // where a second rounding may occur (the filter accounts for it with an
    // absolute error term).
    Float::with_val_round(53, r, Round::Nearest).0.to_f64()
}

/// Whether `r` is exactly representable as an f64 (a dyadic rational with a
/// short enough numerator and exponent in range).
pub fn is_exact_f64(r: &Rational, approx: f64) -> bool {
    approx.is_finite() && Rational::from_f64(approx).is_some_and(|a| a == *r)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn q(s: &str) -> String {
        format_rational(&parse_rational(s).unwrap())
    }

    #[test]
    fn decimals_are_exact() {
        assert_eq!(q("0.1"), "1/10");
        assert_eq!(q("-3.25"), "-13/4");
        assert_eq!(q(".5"), "1/2");
        assert_eq!(q("5."), "5");
        assert_eq!(q("+7"), "7");
        assert_eq!(q("1e3"), "1000");
        assert_eq!(q("2.5E-2"), "1/40");
        assert_eq!(q("1e-300"), format!("1/1{}", "0".repeat(300)));
    }

    #[test]
    fn fractions_reduce() {
        assert_eq!(q("6/4"), "3/2");
        assert_eq!(q("-2/6"), "-1/3");
        assert_eq!(q("1.5/0.5"), "3");
        assert_eq!(q(" 4 / -8 "), "-1/2");
    }

    #[test]
    fn rejects_garbage() {
        for bad in [
            "",
            "nan",
            "NaN",
            "inf",
            "-inf",
            "Infinity",
            "1/0",
            "0x10",
            "1e",
            "1e+",
            "--1",
            "1.2.3",
            "1,5",
            "e5",
            "1e99999999",
            "abc",
        ] {
            assert!(parse_rational(bad).is_err(), "accepted {bad:?}");
        }
    }

    #[test]
    fn nearest_f64() {
        assert_eq!(to_f64_nearest(&parse_rational("0.1").unwrap()), 0.1);
        assert_eq!(to_f64_nearest(&parse_rational("1/3").unwrap()), 1.0 / 3.0);
        // 2^53 + 1 is a tie between 2^53 and 2^53 + 2: ties go to even (2^53).
        let tie = Rational::from(Integer::from(1u64 << 53) + 1);
        assert_eq!(to_f64_nearest(&tie), 9007199254740992.0);
        let above = Rational::from(Integer::from(1u64 << 53) + 3);
        assert_eq!(to_f64_nearest(&above), 9007199254740996.0);
        assert!(is_exact_f64(&parse_rational("0.5").unwrap(), 0.5));
        assert!(!is_exact_f64(&parse_rational("0.1").unwrap(), 0.1));
    }
}

/// The simplest rational in the closed interval [lo, hi] (smallest
/// denominator, then smallest numerator in absolute value): the
/// Stern–Brocot descent written with continued fractions. With
/// a = ⌊lo⌋: a itself if lo = a; a + 1 if it is at most hi; otherwise
/// both ends lie in (a, a + 1) and the answer is a + 1/x with x the
/// simplest rational in [1/(hi - a), 1/(lo - a)].
pub fn simplest_between(lo: &Rational, hi: &Rational) -> Rational {
    debug_assert!(lo <= hi);
    if *hi < 0 {
        return -simplest_between(&Rational::from(-hi), &Rational::from(-lo));
    }
    if *lo <= 0 {
        return Rational::new();
    }
    let a = Rational::from(lo.floor_ref());
    if a == *lo {
        return a;
    }
    let a1 = Rational::from(&a + 1u32);
    if a1 <= *hi {
        return a1;
    }
    let x = simplest_between(
        &(1 / Rational::from(hi - &a)),
        &(1 / Rational::from(lo - &a)),
    );
    a + (1 / x)
}

#[cfg(test)]
mod simplest_tests {
    use super::*;

    fn q(n: i64, d: u64) -> Rational {
        Rational::from((n, d))
    }

    #[test]
    fn simplest_rationals() {
        assert_eq!(simplest_between(&q(1, 3), &q(1, 2)), q(1, 2));
        assert_eq!(simplest_between(&q(3, 10), &q(34, 100)), q(1, 3));
        assert_eq!(simplest_between(&q(-34, 100), &q(-3, 10)), q(-1, 3));
        assert_eq!(simplest_between(&q(-1, 7), &q(5, 7)), q(0, 1));
        // 355/113 = 3.14159292... lies in [3.14159, 3.14160].
        assert_eq!(
            simplest_between(&q(314159, 100000), &q(314160, 100000)),
            q(355, 113)
        );
        assert_eq!(simplest_between(&q(7, 2), &q(7, 2)), q(7, 2));
    }
}
