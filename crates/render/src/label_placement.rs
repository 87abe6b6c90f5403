//! Placing point labels so that they neither overlap each other nor cover the markers and the
//! thick strokes of the drawing: each label tries positions round its point, nearest first, and
//! takes the first that is free (or the least covered, if none is).

/// `[x0, y0, x1, y1]`, pixels.
type Rect = [f64; 4];

/// The labels placed so far and what they must not cover.
#[derive(Debug, Default)]
pub(crate) struct Placer {
    /// The boxes of placed labels.
    boxes: Vec<Rect>,
    /// Discs to keep clear: centre and radius, pixels.
    obstacles: Vec<(f64, f64, f64)>,
    /// Where labels may go.
    bounds: Option<Rect>,
}

/// The overlap area of two boxes.
fn overlap(a: &Rect, b: &Rect) -> f64 {
    let w = a[2].min(b[2]) - a[0].max(b[0]);
    let h = a[3].min(b[3]) - a[1].max(b[1]);
    if w > 0.0 && h > 0.0 { w * h } else { 0.0 }
}

/// Whether the disc `(x, y, r)` meets the box.
fn disc_meets(d: (f64, f64, f64), b: &Rect) -> bool {
    let nx = d.0.clamp(b[0], b[2]);
    let ny = d.1.clamp(b[1], b[3]);
    (d.0 - nx).hypot(d.1 - ny) < d.2
}

impl Placer {
    /// A placer keeping labels inside `bounds`.
    pub(crate) fn within(bounds: Rect) -> Placer {
        Placer {
            bounds: Some(bounds),
            ..Placer::default()
        }
    }

    /// Keeps the disc about `at` of `radius` pixels clear.
    pub(crate) fn obstacle(&mut self, at: (f64, f64), radius: f64) {
        if at.0.is_finite() && at.1.is_finite() && radius.is_finite() {
            self.obstacles.push((at.0, at.1, radius));
        }
    }

    /// Keeps the box `area` clear, as if a label were there (an inset drawn over the plot).
    pub(crate) fn reserve(&mut self, area: Rect) {
        if area.iter().all(|v| v.is_finite()) {
            self.boxes.push(area);
        }
    }

    /// Keeps a stroke from `a` to `b`, `radius` pixels either side, clear.
    pub(crate) fn segment(&mut self, a: (f64, f64), b: (f64, f64), radius: f64) {
        let len = (b.0 - a.0).hypot(b.1 - a.1);
        if !(len.is_finite() && radius > 0.0) {
            return;
        }
        let steps = (len / radius).ceil().clamp(1.0, 400.0) as usize;
        for k in 0..=steps {
            let t = k as f64 / steps as f64;
            self.obstacle((a.0 + t * (b.0 - a.0), a.1 + t * (b.1 - a.1)), radius);
        }
    }

    /// Places a label of `chars` characters at `font` pixels next to `at`, outside the disc of
    /// `clear` pixels about it, preferably in screen direction `dir`; returns the label's
    /// centre.
    pub(crate) fn place(
        &mut self,
        at: (f64, f64),
        dir: (f64, f64),
        clear: f64,
        chars: usize,
        font: f64,
    ) -> (f64, f64) {
        let w = 0.68 * font * chars as f64 + 5.0;
        let h = font + 3.0;
        let norm = dir.0.hypot(dir.1);
        let base = if norm.is_finite() && norm > 0.0 {
            dir.1.atan2(dir.0)
        } else {
            -std::f64::consts::FRAC_PI_2
        };
        let mut best: Option<(f64, (f64, f64), Rect)> = None;
        let mut rank = 0.0;
        for extra in [0.0, 6.0, 13.0, 22.0] {
            for turn in [0.0, 1.0, -1.0, 2.0, -2.0, 3.0, -3.0, 4.0] {
                let a = base + turn * std::f64::consts::FRAC_PI_4;
                let (ux, uy) = (a.cos(), a.sin());
                let r = clear + extra;
                let c = (at.0 + ux * (r + w / 2.0), at.1 + uy * (r + h / 2.0));
                let rect = [c.0 - w / 2.0, c.1 - h / 2.0, c.0 + w / 2.0, c.1 + h / 2.0];
                let mut cost = 0.01 * rank;
                rank += 1.0;
                cost += 10.0 * self.boxes.iter().map(|b| overlap(b, &rect)).sum::<f64>();
                cost += 40.0
                    * self
                        .obstacles
                        .iter()
                        .filter(|&&d| disc_meets(d, &rect))
                        .count() as f64;
                if let Some(b) = self.bounds {
                    let inside = overlap(&b, &rect);
                    cost += 10.0 * (w * h - inside);
                }
                if best.as_ref().is_none_or(|(bc, _, _)| cost < *bc) {
                    best = Some((cost, c, rect));
                }
            }
        }
        match best {
            Some((_, c, rect)) => {
                self.boxes.push(rect);
                c
            }
            None => at,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn labels_avoid_each_other_and_obstacles() {
        let mut p = Placer::within([0.0, 0.0, 200.0, 200.0]);
        p.obstacle((100.0, 100.0), 5.0);
        let a = p.place((100.0, 100.0), (1.0, 0.0), 6.0, 2, 13.0);
        assert!(a.0 > 100.0 && (a.1 - 100.0).abs() < 1.0, "{a:?}");
        // The same point and direction again: goes elsewhere.
        let b = p.place((100.0, 100.0), (1.0, 0.0), 6.0, 2, 13.0);
        assert!((b.0 - a.0).abs() > 5.0 || (b.1 - a.1).abs() > 5.0, "{b:?}");
        // Near the edge: stays inside.
        let c = p.place((199.0, 50.0), (1.0, 0.0), 6.0, 2, 13.0);
        assert!(c.0 < 200.0 - 8.0, "{c:?}");
    }
}
