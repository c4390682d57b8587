//! Peak location: sub-pixel refinement of a correlation peak by separable parabolas through the
//! maximum and its 4-neighbours, and the radius optimisation of paper section 4, equations (4) and
//! (5): the vertex `r_best = -b / 2a` of the quadratic through the three best correlations.

/// Integer argmax of `values` (row-major `width` wide), ignoring non-finite values.
/// Returns `(x, y, value)`, or `None` when nothing is finite.
pub fn argmax(values: &[f32], width: usize) -> Option<(usize, usize, f32)> {
    let mut best: Option<(usize, f32)> = None;
    for (i, &v) in values.iter().enumerate() {
        if v.is_finite() && best.is_none_or(|(_, b)| v > b) {
            best = Some((i, v));
        }
    }
    best.map(|(i, v)| (i % width, i / width, v))
}

/// Offset in (-0.5, 0.5) of the vertex of the parabola through (-1, a), (0, b), (1, c), where b is
/// the largest; 0 when the three are flat.
fn parabola_offset(a: f64, b: f64, c: f64) -> f64 {
    let curvature = a - 2.0 * b + c;
    if curvature < 0.0 {
        (0.5 * (a - c) / curvature).clamp(-0.5, 0.5)
    } else {
        0.0
    }
}

/// Sub-pixel position of the maximum at integer (x, y) of a `width x height` map, by a parabola
/// along each axis. At the map border the coordinate along that axis is kept as it is.
pub fn subpixel_peak(
    values: &[f32],
    width: usize,
    height: usize,
    x: usize,
    y: usize,
) -> (f64, f64) {
    let at = |x: usize, y: usize| values[y * width + x] as f64;
    let b = at(x, y);
    let dx = if x > 0 && x + 1 < width {
        parabola_offset(at(x - 1, y), b, at(x + 1, y))
    } else {
        0.0
    };
    let dy = if y > 0 && y + 1 < height {
        parabola_offset(at(x, y - 1), b, at(x, y + 1))
    } else {
        0.0
    };
    (x as f64 + dx, y as f64 + dy)
}

/// Why the quadratic radius fit was not used.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum RadiusFitFallback {
    /// The best correlation is the first or last radius scanned: no maximum inside the range.
    BestAtScanEdge,
    /// The three points do not form a maximum (a >= 0).
    NotAMaximum,
    /// The vertex lies outside the bracket of the three radii.
    VertexOutside,
}

/// Equations (4)-(5): fits `C = a r^2 + b r + c` through the best score and its two neighbours in
/// the scan and returns `-b / 2a`. On failure returns the best sampled radius and the reason.
/// `radii` must be increasing and of the same length as `scores` (at least one).
pub fn best_radius(radii: &[f64], scores: &[f64]) -> (f64, Option<RadiusFitFallback>) {
    assert!(
        !radii.is_empty() && radii.len() == scores.len(),
        "scan shape"
    );
    let j = scores
        .iter()
        .enumerate()
        .fold(0, |best, (i, &s)| if s > scores[best] { i } else { best });
    if j == 0 || j + 1 == radii.len() {
        return (radii[j], Some(RadiusFitFallback::BestAtScanEdge));
    }
    let (r0, r1, r2) = (radii[j - 1], radii[j], radii[j + 1]);
    let (c0, c1, c2) = (scores[j - 1], scores[j], scores[j + 1]);
    // Divided differences give a and b of the interpolating quadratic.
    let d01 = (c1 - c0) / (r1 - r0);
    let d12 = (c2 - c1) / (r2 - r1);
    let a = (d12 - d01) / (r2 - r0);
    let b = d01 - a * (r0 + r1);
    if a.is_nan() || a >= 0.0 {
        return (r1, Some(RadiusFitFallback::NotAMaximum));
    }
    let vertex = -b / (2.0 * a);
    if !(r0..=r2).contains(&vertex) {
        return (r1, Some(RadiusFitFallback::VertexOutside));
    }
    (vertex, None)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn quadratic_vertex_is_exact_for_a_parabola() {
        let radii = [80.0, 90.0, 100.0, 110.0, 120.0];
        let scores: Vec<f64> = radii
            .iter()
            .map(|r| 0.9 - 1e-4 * (r - 97.3f64).powi(2))
            .collect();
        let (r, fallback) = best_radius(&radii, &scores);
        assert!(fallback.is_none());
        assert!((r - 97.3).abs() < 1e-9, "{r}");
    }

    #[test]
    fn quadratic_fit_falls_back_when_guarded() {
        let radii = [1.0, 2.0, 3.0];
        assert_eq!(
            best_radius(&radii, &[0.1, 0.2, 0.3]),
            (3.0, Some(RadiusFitFallback::BestAtScanEdge))
        );
        assert_eq!(
            best_radius(&radii, &[0.2, 0.2, 0.2]),
            (1.0, Some(RadiusFitFallback::BestAtScanEdge))
        );
        // A flat top: a == 0.
        assert_eq!(
            best_radius(&[1.0, 2.0, 3.0, 4.0], &[0.1, 0.5, 0.5, 0.1]).1,
            None
        );
        assert_eq!(
            best_radius(&[1.0, 2.0, 3.0, 4.0], &[0.1, 0.5, 0.5 - 1e-18, 0.1]).1,
            None
        );
    }

    #[test]
    fn subpixel_peak_of_a_sampled_parabola() {
        let (w, h) = (5, 5);
        let (px, py) = (2.3, 1.8);
        let map: Vec<f32> = (0..w * h)
            .map(|i| {
                let (x, y) = ((i % w) as f64, (i / w) as f64);
                (10.0 - (x - px).powi(2) - 2.0 * (y - py).powi(2)) as f32
            })
            .collect();
        let (x, y, _) = argmax(&map, w).unwrap();
        assert_eq!((x, y), (2, 2));
        let (sx, sy) = subpixel_peak(&map, w, h, x, y);
        assert!(
            (sx - px).abs() < 1e-5 && (sy - py).abs() < 1e-5,
            "{sx} {sy}"
        );
    }
}
