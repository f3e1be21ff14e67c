//! Geometry for drawing: clipping polylines to an axis box and min–max decimation.
//!
//! Points outside a panel's axis ranges are cut off here, in data coordinates, rather than left
//! to the backend, so that a zoomed panel never draws outside its frame. Long polylines are
//! decimated by keeping, per bucket of consecutive points, the lowest and the highest one: the
//! envelope, and so any chattering, survives.

/// An axis-aligned box in data coordinates.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) struct Bounds {
    pub(crate) x0: f64,
    pub(crate) x1: f64,
    pub(crate) y0: f64,
    pub(crate) y1: f64,
}

/// The parts of the polyline `points` inside `b`, as separate polylines. A non-finite point
/// breaks the line.
pub(crate) fn clip_polyline(points: &[(f64, f64)], b: &Bounds) -> Vec<Vec<(f64, f64)>> {
    let mut pieces = Vec::new();
    let mut current: Vec<(f64, f64)> = Vec::new();
    let finite = |p: &(f64, f64)| p.0.is_finite() && p.1.is_finite();
    let mut flush = |current: &mut Vec<(f64, f64)>| {
        if !current.is_empty() {
            pieces.push(std::mem::take(current));
        }
    };
    let mut previous: Option<(f64, f64)> = None;
    for p in points {
        if !finite(p) {
            flush(&mut current);
            previous = None;
            continue;
        }
        match previous {
            None => {
                if inside(*p, b) {
                    current.push(*p);
                }
            }
            Some(a) => match clip_segment(a, *p, b) {
                Some((c, d)) => {
                    if current.last() != Some(&c) {
                        flush(&mut current);
                        current.push(c);
                    }
                    current.push(d);
                    if d != *p {
                        // The segment leaves the box.
                        flush(&mut current);
                    }
                }
                None => flush(&mut current),
            },
        }
        previous = Some(*p);
    }
    flush(&mut current);
    pieces
}

fn inside(p: (f64, f64), b: &Bounds) -> bool {
    p.0 >= b.x0 && p.0 <= b.x1 && p.1 >= b.y0 && p.1 <= b.y1
}

/// Liang–Barsky: the part of the segment `a → c` inside `b`, if any.
fn clip_segment(a: (f64, f64), c: (f64, f64), b: &Bounds) -> Option<((f64, f64), (f64, f64))> {
    let (dx, dy) = (c.0 - a.0, c.1 - a.1);
    let mut t0 = 0.0_f64;
    let mut t1 = 1.0_f64;
    for (p, q) in [
        (-dx, a.0 - b.x0),
        (dx, b.x1 - a.0),
        (-dy, a.1 - b.y0),
        (dy, b.y1 - a.1),
    ] {
        if p == 0.0 {
            if q < 0.0 {
                return None;
            }
        } else {
            let r = q / p;
            if p < 0.0 {
                t0 = t0.max(r);
            } else {
                t1 = t1.min(r);
            }
            if t0 > t1 {
                return None;
            }
        }
    }
    let at = |t: f64| {
        if t == 0.0 {
            a
        } else if t == 1.0 {
            c
        } else {
            (a.0 + t * dx, a.1 + t * dy)
        }
    };
    Some((at(t0), at(t1)))
}

/// At most about `max_points` points of `points`: per bucket of consecutive points, the lowest
/// and the highest (in index order), plus the first and the last point. Shorter lines are
/// returned unchanged.
pub(crate) fn decimate_min_max(points: Vec<(f64, f64)>, max_points: usize) -> Vec<(f64, f64)> {
    let max_points = max_points.max(4);
    if points.len() <= max_points {
        return points;
    }
    let buckets = max_points / 2 - 1;
    let size = points.len().div_ceil(buckets);
    let mut out = Vec::with_capacity(max_points + 2);
    if let Some(first) = points.first() {
        out.push(*first);
    }
    for chunk in points.chunks(size) {
        let mut lo = 0;
        let mut hi = 0;
        for (i, p) in chunk.iter().enumerate() {
            if chunk.get(lo).is_some_and(|l| p.1 < l.1) {
                lo = i;
            }
            if chunk.get(hi).is_some_and(|h| p.1 > h.1) {
                hi = i;
            }
        }
        let (a, b) = if lo <= hi { (lo, hi) } else { (hi, lo) };
        for p in [a, b].into_iter().filter_map(|i| chunk.get(i)) {
            if out.last() != Some(p) {
                out.push(*p);
            }
        }
    }
    if let Some(last) = points.last()
        && out.last() != Some(last)
    {
        out.push(*last);
    }
    out
}

#[cfg(test)]
mod tests;
