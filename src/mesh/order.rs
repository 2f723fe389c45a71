//! Insertion order: a biased randomized insertion order (BRIO, Amenta,
//! Choi and Rote 2003) whose rounds are each sorted along a Hilbert curve.
//! The order only affects speed, never the result's validity, so it is
//! computed from the f64 approximations.

/// SplitMix64: a tiny, well-mixed deterministic generator.
#[derive(Clone, Debug)]
pub struct SplitMix64(pub u64);

impl SplitMix64 {
    #[inline]
    pub fn next_u64(&mut self) -> u64 {
        self.0 = self.0.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        z ^ (z >> 31)
    }

    /// Uniform in [0, 1), with 53 random bits (an exact dyadic f64).
    #[inline]
    pub fn next_f64(&mut self) -> f64 {
        (self.next_u64() >> 11) as f64 * (1.0 / (1u64 << 53) as f64)
    }
}

/// Hilbert index of (x, y) on a 2^16 x 2^16 grid, branch-free.
///
/// The classic loop (Wikipedia's `xy2d`) reads one bit of x and y per
/// level, emits the quadrant digit (3x) XOR y, and then, when y's bit is 0,
/// swaps the remaining coordinates (and complements them when x's bit is
/// 1). Swapping and complementing commute and are involutions, so the
/// accumulated transform is two flags updated by XOR.
#[inline]
pub fn hilbert16(x: u32, y: u32) -> u32 {
    debug_assert!(x <= 0xFFFF && y <= 0xFFFF);
    let (mut swap, mut flip) = (0u32, 0u32);
    let mut d = 0u32;
    for level in (0..16).rev() {
        let mut xb = ((x >> level) & 1) ^ flip;
        let mut yb = ((y >> level) & 1) ^ flip;
        let t = (xb ^ yb) & swap.wrapping_neg();
        xb ^= t;
        yb ^= t;
        d = (d << 2) | ((3 * xb) ^ yb);
        let turn = 1 ^ yb;
        swap ^= turn;
        flip ^= turn & xb;
    }
    d
}

/// The textbook loop, kept as the reference for `hilbert16`.
pub fn hilbert16_reference(mut x: u32, mut y: u32) -> u32 {
    let mut d: u32 = 0;
    let mut s: u32 = 1 << 15;
    while s > 0 {
        let rx = u32::from(x & s != 0);
        let ry = u32::from(y & s != 0);
        d += s * s * ((3 * rx) ^ ry);
        if ry == 0 {
            if rx == 1 {
                x = 0xFFFF - x;
                y = 0xFFFF - y;
            }
            std::mem::swap(&mut x, &mut y);
        }
        s >>= 1;
    }
    d
}

/// Sorts (key, value) pairs by key: least-significant-digit radix sort,
/// 8-bit digits, skipping digits on which all keys agree. Stable.
pub fn radix_sort(items: &mut Vec<(u64, u32)>) {
    let n = items.len();
    let (mut or, mut and) = (0u64, u64::MAX);
    for it in items.iter() {
        or |= it.0;
        and &= it.0;
    }
    let varying = or ^ and;
    let mut buf: Vec<(u64, u32)> = vec![(0, 0); n];
    for shift in (0..64).step_by(8) {
        if (varying >> shift) & 0xFF == 0 {
            continue;
        }
        let mut count = [0usize; 257];
        for it in items.iter() {
            count[((it.0 >> shift) & 0xFF) as usize + 1] += 1;
        }
        for k in 1..257 {
            count[k] += count[k - 1];
        }
        for it in items.iter() {
            let b = ((it.0 >> shift) & 0xFF) as usize;
            buf[count[b]] = *it;
            count[b] += 1;
        }
        std::mem::swap(items, &mut buf);
    }
}

/// The map of each coordinate onto the 16-bit grid of the points' bounding box.
fn grid_scale<'a>(points: impl Iterator<Item = &'a [f64; 2]>) -> impl Fn(usize, f64) -> u32 {
    let (mut lo, mut hi) = ([f64::INFINITY; 2], [f64::NEG_INFINITY; 2]);
    for p in points {
        for k in 0..2 {
            lo[k] = lo[k].min(p[k]);
            hi[k] = hi[k].max(p[k]);
        }
    }
    move |k: usize, v: f64| -> u32 {
        let w = hi[k] - lo[k];
        if w.is_nan() || w <= 0.0 || !w.is_finite() {
            return 0;
        }
        (((v - lo[k]) / w) * 65535.0).clamp(0.0, 65535.0) as u32
    }
}

/// The points `ids` of `points` in Hilbert order (a sweep over them then
/// touches neighbouring stars one after the other).
pub fn hilbert_sorted(points: &[[f64; 2]], ids: &[u32]) -> Vec<u32> {
    let scale = grid_scale(ids.iter().map(|&i| &points[i as usize]));
    let mut keys: Vec<(u64, u32)> = ids
        .iter()
        .map(|&i| {
            let p = points[i as usize];
            (u64::from(hilbert16(scale(0, p[0]), scale(1, p[1]))), i)
        })
        .collect();
    radix_sort(&mut keys);
    keys.into_iter().map(|(_, i)| i).collect()
}

/// A BRIO: point i goes to round r with probability about 2^-(R-r), the
/// last round holding half the points; each round in Hilbert order.
pub fn brio_hilbert(points: &[[f64; 2]], seed: u64) -> Vec<u32> {
    let n = points.len();
    if n == 0 {
        return Vec::new();
    }
    let scale = grid_scale(points.iter());
    let rounds = (usize::BITS - n.leading_zeros()).max(1) as u64;
    let mut rng = SplitMix64(seed ^ 0x5AD2_0000);
    let mut keys: Vec<(u64, u32)> = points
        .iter()
        .enumerate()
        .map(|(i, p)| {
            let tz = u64::from(rng.next_u64().trailing_zeros());
            let round = rounds.saturating_sub(1 + tz);
            let h = u64::from(hilbert16(scale(0, p[0]), scale(1, p[1])));
            ((round << 32) | h, i as u32)
        })
        .collect();
    radix_sort(&mut keys);
    keys.into_iter().map(|(_, i)| i).collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn hilbert_is_a_bijection_on_a_small_grid() {
        // On the 2^16 grid restricted to the first 4x4 cells, the curve
        // visits 16 distinct indices, consecutive ones at adjacent cells.
        let mut cells: Vec<(u32, u32, u32)> = (0..4)
            .flat_map(|x| (0..4).map(move |y| (hilbert16_reference(x, y), x, y)))
            .collect();
        cells.sort();
        let idx: Vec<u32> = cells.iter().map(|c| c.0).collect();
        let mut dedup = idx.clone();
        dedup.dedup();
        assert_eq!(dedup.len(), 16);
        for w in cells.windows(2) {
            let (dx, dy) = (
                (w[0].1 as i32 - w[1].1 as i32).abs(),
                (w[0].2 as i32 - w[1].2 as i32).abs(),
            );
            assert_eq!(
                dx + dy,
                1,
                "cells {:?} and {:?} are not adjacent",
                w[0],
                w[1]
            );
        }
    }

    #[test]
    fn branch_free_hilbert_matches_the_textbook_loop() {
        let mut rng = SplitMix64(3);
        for _ in 0..100_000 {
            let (x, y) = (
                (rng.next_u64() & 0xFFFF) as u32,
                (rng.next_u64() & 0xFFFF) as u32,
            );
            assert_eq!(hilbert16(x, y), hilbert16_reference(x, y), "({x}, {y})");
        }
        for (x, y) in [(0, 0), (0xFFFF, 0), (0, 0xFFFF), (0xFFFF, 0xFFFF)] {
            assert_eq!(hilbert16(x, y), hilbert16_reference(x, y));
        }
    }

    #[test]
    fn radix_sort_sorts_stably() {
        let mut rng = SplitMix64(4);
        let mut v: Vec<(u64, u32)> = (0..10_000)
            .map(|i| ((rng.next_u64() % 5000) << 20, i))
            .collect();
        let mut expected = v.clone();
        expected.sort_by_key(|k| k.0);
        radix_sort(&mut v);
        assert_eq!(v, expected);
    }

    #[test]
    fn brio_is_a_permutation() {
        let mut rng = SplitMix64(7);
        let pts: Vec<[f64; 2]> = (0..1000)
            .map(|_| [rng.next_f64(), rng.next_f64()])
            .collect();
        let mut order = brio_hilbert(&pts, 1);
        order.sort();
        assert_eq!(order, (0..1000).collect::<Vec<u32>>());
    }
}
