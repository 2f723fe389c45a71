//! The number layer: everything else in sadr is built on these few types.
//!
//! - [`rational`]: exact parsing and printing of rationals (`rug::Rational`),
//!   the nearest-f64 approximation that travels beside every exact value.
//! - [`dyadic`]: f64 values as exact integers on a common power-of-two
//!   scale (cheap exact constructions from f64 inputs); [`wide`]: fixed-width
//!   stack integers for the short polynomials over them.
//! - [`filter`]: an f64 value with a proven bound on its distance to the
//!   exact value it approximates; it decides a sign when the bound allows,
//!   and says "undecided" otherwise (then exact arithmetic decides).
//! - [`alloc`]: where big numbers' limbs live (mimalloc for the binary).
//! - [`Sign`]: the result type of every predicate.

pub mod alloc;
pub mod dyadic;
pub mod filter;
pub mod interval;
pub mod oneroot;
pub mod rational;
pub mod wide;

pub use filter::Ef;
pub use interval::Interval;
pub use oneroot::{OneRoot, RootPoint};
pub use rational::{format_rational, parse_rational, simplest_between, to_f64_nearest, ParseError};

/// Sign of an exact quantity. Every predicate returns one; floats never do.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub enum Sign {
    Negative,
    Zero,
    Positive,
}

impl Sign {
    /// The sign of an exact integer or rational (anything comparable to 0).
    #[inline]
    pub fn of_ordering(o: std::cmp::Ordering) -> Sign {
        match o {
            std::cmp::Ordering::Less => Sign::Negative,
            std::cmp::Ordering::Equal => Sign::Zero,
            std::cmp::Ordering::Greater => Sign::Positive,
        }
    }

    /// The sign of an f64 whose sign is known to be exact (for example the
    /// value returned by Shewchuk's adaptive predicates).
    #[inline]
    pub fn of_exact_f64(v: f64) -> Sign {
        if v > 0.0 {
            Sign::Positive
        } else if v < 0.0 {
            Sign::Negative
        } else {
            Sign::Zero
        }
    }

    #[inline]
    pub fn negate(self) -> Sign {
        match self {
            Sign::Negative => Sign::Positive,
            Sign::Zero => Sign::Zero,
            Sign::Positive => Sign::Negative,
        }
    }

    #[inline]
    pub fn as_i32(self) -> i32 {
        match self {
            Sign::Negative => -1,
            Sign::Zero => 0,
            Sign::Positive => 1,
        }
    }
}

/// A hint that `x` will be read soon (a cache prefetch on x86-64, nothing
/// elsewhere): for loops whose next reads are known but far in memory.
#[inline]
pub fn prefetch<T>(x: &T) {
    #[cfg(target_arch = "x86_64")]
    // SAFETY: a prefetch never faults and has no effect on memory.
    unsafe {
        use std::arch::x86_64::{_mm_prefetch, _MM_HINT_T0};
        _mm_prefetch(x as *const T as *const i8, _MM_HINT_T0);
    }
    #[cfg(not(target_arch = "x86_64"))]
    let _ = x;
}
