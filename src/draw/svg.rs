//! SVG as text: number formatting, the world-to-picture transform of a panel, a colour
//! map, scale bars and text escaping. No rendering dependency.

use std::fmt::Write as _;

/// A picture coordinate with at most 2 decimals, trailing zeros removed (`-0` is `0`).
pub(crate) fn num(v: f64) -> String {
    let s = format!("{v:.2}");
    let s = s.trim_end_matches('0').trim_end_matches('.');
    if s == "-0" || s.is_empty() {
        "0".to_string()
    } else {
        s.to_string()
    }
}

/// Escapes `&`, `<`, `>` and `"` for text and attribute values.
pub(crate) fn escape(s: &str) -> String {
    let mut out = String::with_capacity(s.len());
    for c in s.chars() {
        match c {
            '&' => out.push_str("&amp;"),
            '<' => out.push_str("&lt;"),
            '>' => out.push_str("&gt;"),
            '"' => out.push_str("&quot;"),
            c => out.push(c),
        }
    }
    out
}

/// The transform of one panel from world (or projected) coordinates `(u, v)` to picture
/// pixels: `px = x0 + scale · u`, `py = y0 − scale · v` (SVG's y axis points down). Each
/// panel states it in its attributes `data-scale`, `data-x0`, `data-y0`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Frame {
    /// Pixels per world unit.
    pub scale: f64,
    /// The pixel column of `u = 0`.
    pub x0: f64,
    /// The pixel row of `v = 0`.
    pub y0: f64,
}

impl Frame {
    /// The frame that fits `points` (at least one) into the box `(left, top, width,
    /// height)` with `margin` pixels on each side, centred, the same scale on both axes.
    pub(crate) fn fit(points: &[(f64, f64)], rect: (f64, f64, f64, f64), margin: f64) -> Frame {
        let (mut lo_u, mut hi_u, mut lo_v, mut hi_v) = (f64::MAX, f64::MIN, f64::MAX, f64::MIN);
        for &(u, v) in points {
            lo_u = lo_u.min(u);
            hi_u = hi_u.max(u);
            lo_v = lo_v.min(v);
            hi_v = hi_v.max(v);
        }
        let (left, top, w, h) = rect;
        let span_u = (hi_u - lo_u).max(f64::MIN_POSITIVE);
        let span_v = (hi_v - lo_v).max(f64::MIN_POSITIVE);
        let scale = ((w - 2.0 * margin) / span_u).min((h - 2.0 * margin) / span_v);
        let scale = if scale.is_finite() && scale > 0.0 {
            scale
        } else {
            1.0
        };
        let cu = (lo_u + hi_u) / 2.0;
        let cv = (lo_v + hi_v) / 2.0;
        Frame {
            scale,
            x0: left + w / 2.0 - scale * cu,
            y0: top + h / 2.0 + scale * cv,
        }
    }

    /// The pixel of `(u, v)`.
    pub fn map(&self, u: f64, v: f64) -> (f64, f64) {
        (self.x0 + self.scale * u, self.y0 - self.scale * v)
    }

    /// The attributes that state this transform.
    pub(crate) fn attributes(&self) -> String {
        format!(
            "data-scale=\"{}\" data-x0=\"{}\" data-y0=\"{}\"",
            self.scale, self.x0, self.y0
        )
    }
}

/// `points="x,y x,y …"` of a polygon or polyline, in pixels.
pub(crate) fn points_attr(frame: &Frame, pts: &[(f64, f64)]) -> String {
    let mut s = String::new();
    for (k, &(u, v)) in pts.iter().enumerate() {
        let (x, y) = frame.map(u, v);
        if k > 0 {
            s.push(' ');
        }
        let _ = write!(s, "{},{}", num(x), num(y));
    }
    s
}

/// A sequential colour map from light yellow (0) through green and teal to dark violet
/// (1), linear between five stops; `t` is clamped to `[0, 1]`. Larger values are darker.
pub(crate) fn colour(t: f64) -> String {
    const STOPS: [(u8, u8, u8); 5] = [
        (0xfd, 0xe7, 0x25),
        (0x5e, 0xc9, 0x62),
        (0x21, 0x91, 0x8c),
        (0x3b, 0x52, 0x8b),
        (0x44, 0x01, 0x54),
    ];
    let t = if t.is_nan() { 0.0 } else { t.clamp(0.0, 1.0) };
    let s = t * 4.0;
    let k = (s.floor() as usize).min(3);
    let f = s - k as f64;
    let mix = |a: u8, b: u8| (f64::from(a) + (f64::from(b) - f64::from(a)) * f).round() as u8;
    let (a, b) = (STOPS[k], STOPS[k + 1]);
    format!(
        "#{:02x}{:02x}{:02x}",
        mix(a.0, b.0),
        mix(a.1, b.1),
        mix(a.2, b.2)
    )
}

/// The largest "round" length `1, 2 or 5 × 10^k` not above `max` (positive, finite).
pub(crate) fn round_length(max: f64) -> f64 {
    if !(max.is_finite() && max > 0.0) {
        return 1.0;
    }
    let p = 10f64.powf(max.log10().floor());
    for m in [5.0, 2.0, 1.0] {
        if m * p <= max {
            return m * p;
        }
    }
    p
}

/// A round number as text: `0.05`, `2`, `5e-7`.
pub(crate) fn round_text(v: f64) -> String {
    if (1e-4..1e6).contains(&v) {
        let s = format!("{v:.6}");
        s.trim_end_matches('0').trim_end_matches('.').to_string()
    } else {
        format!("{v:e}")
    }
}

/// A scale bar of a round length near a quarter of `width_px`, left end at pixel
/// `(x, y)`, labelled with its length in world units.
pub(crate) fn scale_bar(out: &mut String, frame: &Frame, x: f64, y: f64, width_px: f64) {
    let len = round_length(width_px / 4.0 / frame.scale);
    let px = len * frame.scale;
    let _ = writeln!(
        out,
        "<g class=\"scale-bar\" data-length=\"{len}\"><path d=\"M{} {} v-4 v4 h{} v-4\" fill=\"none\" stroke=\"black\" stroke-width=\"1.5\"/><text x=\"{}\" y=\"{}\" font-size=\"11\">{}</text></g>",
        num(x),
        num(y),
        num(px),
        num(x + px + 6.0),
        num(y + 1.0),
        escape(&round_text(len))
    );
}

/// Text at pixel `(x, y)`, anchored in the middle.
pub(crate) fn label(out: &mut String, x: f64, y: f64, size: f64, class: &str, text: &str) {
    let _ = writeln!(
        out,
        "<text class=\"{class}\" x=\"{}\" y=\"{}\" font-size=\"{}\" text-anchor=\"middle\" dominant-baseline=\"central\">{}</text>",
        num(x),
        num(y),
        num(size),
        escape(text)
    );
}
