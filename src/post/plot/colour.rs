//! The heat map's colour scales (diverging blue–white–red, sequential viridis-like), the
//! colour range of a field and the colour bar's ticks.

/// The colour range (lo, hi) and scale kind of `values`: symmetric about 0 and diverging
/// when the finite values have both signs, else sequential from their min to their max
/// (0–1 when there are none; widened by 0.5, or 5% of the value, when all are equal).
pub(super) fn colour_range(values: &[f64]) -> (f64, f64, bool) {
    let (lo, hi) = values
        .iter()
        .filter(|v| v.is_finite())
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), &v| {
            (a.min(v), b.max(v))
        });
    if lo > hi {
        (0.0, 1.0, false)
    } else if lo < 0.0 && hi > 0.0 {
        let m = lo.abs().max(hi);
        (-m, m, true)
    } else if lo == hi {
        let d = if lo == 0.0 { 0.5 } else { 0.05 * lo.abs() };
        (lo - d, hi + d, false)
    } else {
        (lo, hi, false)
    }
}

/// The colour of `v` on a scale over `lo..=hi`, as (red, green, blue).
///
/// Diverging (`diverging == true`): symmetric about 0 over ±max(|lo|, |hi|), from blue
/// (33, 102, 172) at the negative end through exactly white (255, 255, 255) at 0 to red
/// (178, 24, 43) at the positive end (ColorBrewer RdBu stops). Sequential: a viridis-like
/// scale from dark purple (68, 1, 84) at `lo` to yellow (253, 231, 37) at `hi`. Values
/// outside the range get the end colours (±∞ too); a degenerate range (`hi ≤ lo`, or not
/// finite) gives the middle colour; NaN gives white, the colour of an empty cell.
pub fn colour_scale(v: f64, lo: f64, hi: f64, diverging: bool) -> (u8, u8, u8) {
    const DIVERGING: [(f64, f64, f64); 5] = [
        (33.0, 102.0, 172.0),
        (146.0, 197.0, 222.0),
        (255.0, 255.0, 255.0),
        (244.0, 165.0, 130.0),
        (178.0, 24.0, 43.0),
    ];
    const SEQUENTIAL: [(f64, f64, f64); 5] = [
        (68.0, 1.0, 84.0),
        (59.0, 82.0, 139.0),
        (33.0, 145.0, 140.0),
        (94.0, 201.0, 98.0),
        (253.0, 231.0, 37.0),
    ];
    if v.is_nan() {
        return (255, 255, 255);
    }
    // t in [0, 1] along the stops.
    let t = if diverging {
        let m = lo.abs().max(hi.abs());
        if m > 0.0 && m.is_finite() {
            0.5 + 0.5 * (v / m).clamp(-1.0, 1.0)
        } else {
            0.5
        }
    } else if hi > lo && lo.is_finite() && hi.is_finite() {
        // Halves keep the subtraction from overflowing.
        ((v / 2.0 - lo / 2.0) / (hi / 2.0 - lo / 2.0)).clamp(0.0, 1.0)
    } else {
        0.5
    };
    let t = if t.is_nan() { 0.5 } else { t };
    let stops = if diverging { &DIVERGING } else { &SEQUENTIAL };
    let x = t * (stops.len() - 1) as f64;
    let k = (x.floor() as usize).min(stops.len() - 2);
    let f = x - k as f64;
    let (a, b) = (stops[k], stops[k + 1]);
    let mix = |p: f64, q: f64| (p + f * (q - p)).round().clamp(0.0, 255.0) as u8;
    (mix(a.0, b.0), mix(a.1, b.1), mix(a.2, b.2))
}

/// Evenly spaced "nice" values (1, 2, 2.5 or 5 times a power of ten apart) within
/// `lo..=hi`: 4 to 12 of them if possible, else 3; `lo`, the midpoint and `hi` when none fit.
pub(super) fn colour_ticks(lo: f64, hi: f64) -> Vec<f64> {
    let span = hi - lo;
    if span > 0.0 && span.is_finite() {
        let top = span.log10().floor() as i32;
        for min in [4.0, 3.0] {
            for e in (top - 3..=top).rev() {
                for m in [5.0, 2.5, 2.0, 1.0] {
                    let step = m * 10f64.powi(e);
                    let (first, last) = ((lo / step).ceil(), (hi / step).floor());
                    let n = last - first + 1.0;
                    if n.is_finite() && (min..=12.0).contains(&n) {
                        return (0..n as usize).map(|i| (first + i as f64) * step).collect();
                    }
                }
            }
        }
    }
    vec![lo, lo / 2.0 + hi / 2.0, hi]
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn colour_scale_endpoints_and_midpoints() {
        // Diverging: symmetric about 0, white at 0.
        assert_eq!(colour_scale(0.0, -2.0, 2.0, true), (255, 255, 255));
        assert_eq!(colour_scale(0.0, -1.0, 5.0, true), (255, 255, 255));
        let blue = colour_scale(-2.0, -2.0, 2.0, true);
        let red = colour_scale(2.0, -2.0, 2.0, true);
        assert_eq!(blue, (33, 102, 172));
        assert_eq!(red, (178, 24, 43));
        assert!(blue.2 > blue.0 + 100 && red.0 > red.2 + 100);
        assert_eq!(colour_scale(-1.0, -2.0, 2.0, true), (146, 197, 222));
        // Symmetric: -5 is the blue end when the range is -1..5.
        assert_eq!(colour_scale(-5.0, -1.0, 5.0, true), blue);
        // Out of range and infinite values clamp; NaN is white.
        assert_eq!(colour_scale(f64::INFINITY, -2.0, 2.0, true), red);
        assert_eq!(colour_scale(-9.0, -2.0, 2.0, true), blue);
        assert_eq!(colour_scale(f64::NAN, -2.0, 2.0, true), (255, 255, 255));
        // Sequential: viridis-like, dark at lo, yellow at hi.
        assert_eq!(colour_scale(1.0, 1.0, 3.0, false), (68, 1, 84));
        assert_eq!(colour_scale(3.0, 1.0, 3.0, false), (253, 231, 37));
        assert_eq!(colour_scale(2.0, 1.0, 3.0, false), (33, 145, 140));
        assert_eq!(colour_scale(-7.0, 1.0, 3.0, false), (68, 1, 84));
        // Degenerate ranges give the middle colour, without panicking.
        assert_eq!(colour_scale(4.0, 2.0, 2.0, false), (33, 145, 140));
        assert_eq!(colour_scale(4.0, f64::NAN, 2.0, false), (33, 145, 140));
        assert_eq!(colour_scale(4.0, 0.0, 0.0, true), (255, 255, 255));
        assert_eq!(
            colour_scale(1.0, -f64::MAX, f64::MAX, false),
            (33, 145, 140)
        );
    }
}
