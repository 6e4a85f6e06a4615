//! The axes of line plots: the range an axis covers, the logarithmic axis with its ticks, and
//! the tick labels (also used by the heat map's colour bar).

use plotters::coord::ranged1d::{
    KeyPointHint, KeyPointWeight, NoDefaultFormatting, Ranged, ValueFormatter,
};

/// The axis range of `values` with a 5% margin (a factor on log axes); a unit range (1–10 on
/// log axes) when there are none, and a widened one when all values are equal.
pub(super) fn axis_range(values: impl Iterator<Item = f64>, log: bool) -> std::ops::Range<f64> {
    let (lo, hi) = values.fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), v| {
        (a.min(v), b.max(v))
    });
    if log {
        if lo > hi {
            return 1.0..10.0;
        }
        let (l, u) = (lo.log10(), hi.log10());
        let pad = if u - l < 1e-12 { 0.5 } else { 0.05 * (u - l) };
        10f64.powf(l - pad)..10f64.powf(u + pad)
    } else {
        if lo > hi {
            return 0.0..1.0;
        }
        let span = hi - lo;
        let pad = if span <= 1e-12 * lo.abs().max(hi.abs()) || span == 0.0 {
            if lo == 0.0 {
                1.0
            } else {
                0.05 * lo.abs()
            }
        } else {
            0.05 * span
        };
        lo - pad..hi + pad
    }
}

/// A logarithmic axis over a positive range, with ticks at 1, 2, 5 or 1…9 times powers of
/// ten (or every few decades on wide ranges), labelled as plain numbers or `2e-5`.
#[derive(Debug, Clone)]
pub(super) struct LogAxis(pub(super) std::ops::Range<f64>);

/// Powers of ten times the mantissas in `set`, every `step` decades, within `lo..=hi`.
fn log_ticks(lo: f64, hi: f64, set: &[f64], step: i32) -> Vec<f64> {
    let (a, b) = (lo.log10().floor() as i32, hi.log10().ceil() as i32);
    let mut out = Vec::new();
    let mut e = a - a.rem_euclid(step);
    while e <= b {
        let p = 10f64.powi(e);
        out.extend(set.iter().map(|m| m * p).filter(|v| (lo..=hi).contains(v)));
        e += step;
    }
    out
}

impl Ranged for LogAxis {
    type FormatOption = NoDefaultFormatting;
    type ValueType = f64;

    fn map(&self, v: &f64, limit: (i32, i32)) -> i32 {
        let (a, b) = (self.0.start.log10(), self.0.end.log10());
        let t = (v.log10() - a) / (b - a);
        let px = f64::from(limit.0) + t * f64::from(limit.1 - limit.0);
        px.clamp(-1e6, 1e6).round() as i32
    }

    fn key_points<H: KeyPointHint>(&self, hint: H) -> Vec<f64> {
        let max = hint.max_num_points();
        let (lo, hi) = (self.0.start, self.0.end);
        const ALL: [f64; 9] = [1.0, 2.0, 3.0, 4.0, 5.0, 6.0, 7.0, 8.0, 9.0];
        let fine = log_ticks(lo, hi, &ALL, 1);
        if matches!(hint.weight(), KeyPointWeight::Any) && fine.len() <= max {
            return fine;
        }
        let decades = (hi / lo).log10();
        let sets: &[&[f64]] = if decades >= 2.5 {
            &[&[1.0]]
        } else {
            &[&[1.0, 2.0, 5.0], &ALL]
        };
        for set in sets {
            let t = log_ticks(lo, hi, set, 1);
            if t.len() >= 3.min(max) && t.len() <= max {
                return t;
            }
        }
        if fine.len() < 3 {
            return fine;
        }
        let mut step = 1;
        loop {
            let t = log_ticks(lo, hi, &[1.0], step);
            if t.len() <= max.max(1) || step > 1000 {
                return t;
            }
            step += 1;
        }
    }

    fn range(&self) -> std::ops::Range<f64> {
        self.0.clone()
    }
}

impl ValueFormatter<f64> for LogAxis {
    fn format(v: &f64) -> String {
        number(*v)
    }
}

/// A tick label: plain for 10⁻⁴ ≤ |v| < 10⁵ (up to six decimals, trailing zeros dropped),
/// otherwise `2.5e-7`.
pub(super) fn number(v: f64) -> String {
    let trim = |s: &str| {
        if s.contains('.') {
            s.trim_end_matches('0').trim_end_matches('.').to_string()
        } else {
            s.to_string()
        }
    };
    if v == 0.0 {
        "0".into()
    } else if (1e-4..1e5).contains(&v.abs()) {
        trim(&format!("{v:.6}"))
    } else {
        let s = format!("{v:.3e}");
        match s.split_once('e') {
            Some((m, e)) => format!("{}e{e}", trim(m)),
            None => s,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn log_ticks_and_labels() {
        use plotters::coord::ranged1d::BoldPoints;
        let ticks = |lo: f64, hi: f64, n: usize| LogAxis(lo..hi).key_points(BoldPoints(n));
        let labels = |t: Vec<f64>| t.into_iter().map(number).collect::<Vec<_>>();
        assert_eq!(
            labels(ticks(0.0025, 0.12, 10)),
            ["0.005", "0.01", "0.02", "0.05", "0.1"]
        );
        assert_eq!(labels(ticks(2.0, 9000.0, 10)), ["10", "100", "1000"]);
        assert_eq!(labels(ticks(2.0, 4.5, 10)), ["2", "3", "4"]);
        let wide = ticks(1e-12, 1e12, 10);
        assert!(wide.len() <= 10 && wide.len() >= 4, "{wide:?}");
        assert_eq!(number(2.5e-7), "2.5e-7");
        assert_eq!(number(1e6), "1e6");
        assert_eq!(number(-0.125), "-0.125");
        assert_eq!(number(0.0), "0");
    }
}
