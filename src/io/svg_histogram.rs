//! Histograms as SVG: several series over the same bins, drawn as step
//! outlines in distinct colours, with a legend and labelled axes.

use super::svg::escape;
use std::fmt::Write as _;

/// One series: its name and its values (values outside the range are
/// counted in the end bins).
pub struct Series<'a> {
    pub name: &'a str,
    pub values: &'a [f64],
}

const COLOURS: [&str; 8] = [
    "#1f77b4", "#d62728", "#2ca02c", "#9467bd", "#ff7f0e", "#8c564b", "#e377c2", "#17becf",
];

/// The share of each series' values per bin of [lo, hi) in `bins` bins,
/// as step outlines; `x_label` names the axis.
pub fn histogram_svg(
    title: &str,
    x_label: &str,
    series: &[Series],
    lo: f64,
    hi: f64,
    bins: usize,
) -> String {
    let (w, h, ml, mr, mt, mb) = (780.0, 380.0, 60.0, 250.0, 36.0, 48.0);
    let (pw, ph) = (w - ml - mr, h - mt - mb);
    let width = (hi - lo) / bins as f64;
    let shares: Vec<Vec<f64>> = series
        .iter()
        .map(|s| {
            let mut c = vec![0usize; bins];
            for &v in s.values {
                let k = ((v - lo) / width).floor();
                let k = if k.is_nan() {
                    0.0
                } else {
                    k.clamp(0.0, (bins - 1) as f64)
                };
                c[k as usize] += 1;
            }
            let n = s.values.len().max(1) as f64;
            c.into_iter().map(|x| x as f64 / n).collect()
        })
        .collect();
    let top = shares
        .iter()
        .flatten()
        .copied()
        .fold(0.0f64, f64::max)
        .max(1e-9);
    let x = |v: f64| ml + (v - lo) / (hi - lo) * pw;
    let y = |s: f64| mt + ph - s / top * ph;
    let mut body = String::new();
    let _ = writeln!(
        body,
        "<text x=\"{:.1}\" y=\"22\" font-size=\"15\">{}</text>",
        ml,
        escape(title)
    );
    let _ = writeln!(
        body,
        "<rect x=\"{ml}\" y=\"{mt}\" width=\"{pw}\" height=\"{ph}\" fill=\"none\" stroke=\"#888\"/>"
    );
    // x ticks at integers (log scales), y ticks at quarters of the top.
    let mut t = lo.ceil();
    while t <= hi + 1e-9 {
        let _ = writeln!(
            body,
            "<line x1=\"{0:.1}\" y1=\"{1:.1}\" x2=\"{0:.1}\" y2=\"{2:.1}\" stroke=\"#ddd\"/><text x=\"{0:.1}\" y=\"{3:.1}\" font-size=\"11\" text-anchor=\"middle\">{4}</text>",
            x(t), mt, mt + ph, mt + ph + 15.0, t
        );
        t += 1.0;
    }
    for q in 1..=4 {
        let s = top * q as f64 / 4.0;
        let _ = writeln!(
            body,
            "<text x=\"{:.1}\" y=\"{:.1}\" font-size=\"11\" text-anchor=\"end\">{:.0} %</text>",
            ml - 5.0,
            y(s) + 4.0,
            100.0 * s
        );
    }
    let _ = writeln!(
        body,
        "<text x=\"{:.1}\" y=\"{:.1}\" font-size=\"12\" text-anchor=\"middle\">{}</text>",
        ml + pw / 2.0,
        h - 10.0,
        escape(x_label)
    );
    for (i, (s, sh)) in series.iter().zip(&shares).enumerate() {
        let colour = COLOURS[i % COLOURS.len()];
        let mut d = format!("M{:.1},{:.1}", x(lo), y(0.0));
        for (k, &v) in sh.iter().enumerate() {
            let (a, b) = (lo + k as f64 * width, lo + (k + 1) as f64 * width);
            let _ = write!(d, " L{:.1},{:.1} L{:.1},{:.1}", x(a), y(v), x(b), y(v));
        }
        let _ = write!(d, " L{:.1},{:.1}", x(hi), y(0.0));
        let _ = writeln!(
            body,
            "<path d=\"{d}\" fill=\"none\" stroke=\"{colour}\" stroke-width=\"1.8\"/>"
        );
        let ly = mt + 14.0 + 18.0 * i as f64;
        let _ = writeln!(
            body,
            "<line x1=\"{0:.1}\" y1=\"{1:.1}\" x2=\"{2:.1}\" y2=\"{1:.1}\" stroke=\"{colour}\" stroke-width=\"3\"/><text x=\"{3:.1}\" y=\"{4:.1}\" font-size=\"12\">{5} ({6})</text>",
            ml + pw + 12.0,
            ly,
            ml + pw + 32.0,
            ml + pw + 38.0,
            ly + 4.0,
            escape(s.name),
            s.values.len()
        );
    }
    format!(
        "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"{w}\" height=\"{h}\" font-family=\"sans-serif\">\n<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n{body}</svg>\n"
    )
}
