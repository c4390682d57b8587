//! Image preprocessing of paper section 4: bias and gain correction (equation 1,
//! `I_c = (I - B) o G`), defective-pixel correction by the median of the good 8-neighbours,
//! 3 x 3 grey morphological opening (removes bright objects narrower than 3 px, such as impact
//! ejecta and unlisted hot pixels, while leaving monotone edges where they are) and block binning.
//! Zero padding to the FFT size is done by the correlation engine. All functions work in caller
//! buffers and allocate nothing.

use crate::calibration::Calibration;
use crate::image::GrayImage;

/// The calibrated value `(I - B) o G` of pixel `index` (row-major).
#[inline]
fn calibrated(pixels: &[u16], calibration: &Calibration, index: usize) -> f32 {
    let b = calibration.bias.as_ref().map_or(0.0, |b| b[index]);
    let g = calibration.gain.as_ref().map_or(1.0, |g| g[index]);
    (pixels[index] as f32 - b) * g
}

/// For each listed pixel (row-major indices `y * width + x`, sorted ascending), the median of the
/// calibrated values of its 8-neighbours that are inside the image and not listed themselves
/// (its own calibrated value when it has no good neighbour). Writes `out[i]` for `sorted_bad[i]`.
pub fn bad_pixel_replacements(
    image: &GrayImage,
    calibration: &Calibration,
    sorted_bad: &[usize],
    out: &mut [f32],
) {
    let (w, h) = (image.width(), image.height());
    let pixels = image.pixels();
    for (slot, &index) in out.iter_mut().zip(sorted_bad) {
        let (x, y) = (index % w, index / w);
        let mut values = [0f32; 8];
        let mut n = 0;
        for ny in y.saturating_sub(1)..=(y + 1).min(h - 1) {
            for nx in x.saturating_sub(1)..=(x + 1).min(w - 1) {
                let ni = ny * w + nx;
                if ni != index && sorted_bad.binary_search(&ni).is_err() {
                    values[n] = calibrated(pixels, calibration, ni);
                    n += 1;
                }
            }
        }
        *slot = if n == 0 {
            calibrated(pixels, calibration, index)
        } else {
            let v = &mut values[..n];
            v.sort_unstable_by(f32::total_cmp);
            if n % 2 == 1 {
                v[n / 2]
            } else {
                0.5 * (v[n / 2 - 1] + v[n / 2])
            }
        };
    }
}

/// Equation (1) with the listed pixels replaced by `replacements`, block-averaged by `binning`
/// into `out` (`(width / binning) x (height / binning)`; trailing rows and columns that do not
/// fill a block are dropped). No full-resolution copy is made. Panics if `out` has the wrong
/// length or a calibration matrix is not full-size (checked by `Clamb::new`; a caller contract).
pub fn calibrate_bin_into(
    image: &GrayImage,
    calibration: &Calibration,
    sorted_bad: &[usize],
    replacements: &[f32],
    binning: usize,
    out: &mut [f32],
) {
    let (w, h) = (image.width(), image.height());
    let (ow, oh) = (w / binning, h / binning);
    assert_eq!(out.len(), ow * oh, "output buffer size");
    let pixels = image.pixels();
    out.fill(0.0);
    let identity = calibration.bias.is_none() && calibration.gain.is_none();
    for y in 0..oh * binning {
        let row = &mut out[(y / binning) * ow..(y / binning + 1) * ow];
        let start = y * w;
        let src = &pixels[start..start + ow * binning];
        if identity && binning == 1 {
            for (o, &p) in row.iter_mut().zip(src) {
                *o = p as f32;
            }
        } else if identity {
            for (o, block) in row.iter_mut().zip(src.chunks_exact(binning)) {
                *o += block.iter().map(|&p| p as f32).sum::<f32>();
            }
        } else {
            for x in 0..ow * binning {
                row[x / binning] += calibrated(pixels, calibration, start + x);
            }
        }
    }
    // Bad pixels: swap their contribution for the replacement.
    let scale = 1.0 / (binning * binning) as f32;
    for (&index, &value) in sorted_bad.iter().zip(replacements) {
        let (x, y) = (index % w, index / w);
        if x < ow * binning && y < oh * binning {
            let o = &mut out[(y / binning) * ow + x / binning];
            *o += value - calibrated(pixels, calibration, index);
        }
    }
    if binning > 1 {
        out.iter_mut().for_each(|v| *v *= scale);
    }
}

#[derive(Clone, Copy)]
enum Rank {
    Min,
    Max,
}

impl Rank {
    fn pick(self, a: f32, b: f32) -> f32 {
        match self {
            Rank::Min => a.min(b),
            Rank::Max => a.max(b),
        }
    }
}

/// 3 x 3 min or max filter in place, separable; the window is clipped at the image border.
/// `row_a` and `row_b` are scratch rows of at least `width` values.
fn rank3x3(
    img: &mut [f32],
    width: usize,
    height: usize,
    rank: Rank,
    row_a: &mut [f32],
    row_b: &mut [f32],
) {
    // Horizontal pass.
    for row in img.chunks_exact_mut(width) {
        row_a[..width].copy_from_slice(row);
        let src = &row_a[..width];
        for x in 0..width {
            let mut v = src[x];
            if x > 0 {
                v = rank.pick(v, src[x - 1]);
            }
            if x + 1 < width {
                v = rank.pick(v, src[x + 1]);
            }
            row[x] = v;
        }
    }
    // Vertical pass: `prev` keeps the original previous row, `cur` the original current row.
    let (mut prev, mut cur) = (row_a, row_b);
    for y in 0..height {
        cur[..width].copy_from_slice(&img[y * width..(y + 1) * width]);
        for x in 0..width {
            let mut v = cur[x];
            if y > 0 {
                v = rank.pick(v, prev[x]);
            }
            if y + 1 < height {
                v = rank.pick(v, img[(y + 1) * width + x]);
            }
            img[y * width + x] = v;
        }
        std::mem::swap(&mut prev, &mut cur);
    }
}

/// 3 x 3 grey opening (erosion, then dilation) in place.
pub fn open3x3(img: &mut [f32], width: usize, height: usize, row_a: &mut [f32], row_b: &mut [f32]) {
    rank3x3(img, width, height, Rank::Min, row_a, row_b);
    rank3x3(img, width, height, Rank::Max, row_a, row_b);
}

/// Block mean over `factor x factor` pixels of `src` (`width x height`) into `dst`; trailing rows
/// and columns that do not fill a block are dropped. Returns the binned size.
/// Panics if `dst` is too small (a caller contract).
pub fn bin_into(
    src: &[f32],
    width: usize,
    height: usize,
    factor: usize,
    dst: &mut [f32],
) -> (usize, usize) {
    let (bw, bh) = (width / factor, height / factor);
    assert!(dst.len() >= bw * bh, "binning output buffer too small");
    let dst = &mut dst[..bw * bh];
    dst.fill(0.0);
    for by in 0..bh {
        let out = &mut dst[by * bw..(by + 1) * bw];
        for y in by * factor..(by + 1) * factor {
            let row = &src[y * width..y * width + bw * factor];
            for (o, block) in out.iter_mut().zip(row.chunks_exact(factor)) {
                *o += block.iter().sum::<f32>();
            }
        }
    }
    let scale = 1.0 / (factor * factor) as f32;
    for v in dst.iter_mut() {
        *v *= scale;
    }
    (bw, bh)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::image::BitDepth;

    #[test]
    fn equation_one_with_bias_gain_and_binning() {
        let img = GrayImage::new(4, 2, BitDepth::Eight, vec![10, 200, 4, 4, 6, 8, 4, 4]).unwrap();
        let cal = Calibration {
            bias: Some(vec![2.0, 0.0, 0.0, 0.0, 2.0, 0.0, 0.0, 0.0]),
            gain: Some(vec![1.0, 0.5, 1.0, 1.0, 1.0, 1.0, 1.0, 1.0]),
            bad_pixels: vec![],
        };
        let mut out = [0.0; 8];
        calibrate_bin_into(&img, &cal, &[], &[], 1, &mut out);
        assert_eq!(out, [8.0, 100.0, 4.0, 4.0, 4.0, 8.0, 4.0, 4.0]);
        let mut binned = [0.0; 2];
        calibrate_bin_into(&img, &cal, &[], &[], 2, &mut binned);
        assert_eq!(binned, [(8.0 + 100.0 + 4.0 + 8.0) / 4.0, 4.0]);
    }

    #[test]
    fn bad_pixel_takes_the_median_of_good_neighbours() {
        // 3 x 3: centre bad, its right neighbour bad too.
        let img = GrayImage::new(3, 3, BitDepth::Eight, vec![1, 2, 3, 4, 255, 0, 7, 8, 9]).unwrap();
        let cal = Calibration::identity();
        let bad = [4, 5];
        let mut values = [0.0; 2];
        bad_pixel_replacements(&img, &cal, &bad, &mut values);
        // Good neighbours of the centre: 1 2 3 4 7 8 9 -> median 4.
        // Good neighbours of (2,1): 2 3 8 9 (the centre is listed) -> median (3 + 8) / 2.
        assert_eq!(values, [4.0, 5.5]);
        let mut out = [0.0; 9];
        calibrate_bin_into(&img, &cal, &bad, &values, 1, &mut out);
        assert_eq!(out, [1.0, 2.0, 3.0, 4.0, 4.0, 5.5, 7.0, 8.0, 9.0]);
    }

    #[test]
    fn opening_removes_small_bright_spots_and_keeps_a_step() {
        let (w, h) = (8, 6);
        let mut img = vec![0.0f32; w * h];
        for y in 0..h {
            for x in 0..3 {
                img[y * w + x] = 100.0;
            }
        }
        img[2 * w + 6] = 250.0; // an isolated hot pixel
        let before = img.clone();
        let (mut a, mut b) = (vec![0.0; w], vec![0.0; w]);
        open3x3(&mut img, w, h, &mut a, &mut b);
        assert_eq!(img[2 * w + 6], 0.0);
        for y in 0..h {
            for x in 0..5 {
                assert_eq!(img[y * w + x], before[y * w + x], "({x},{y})");
            }
        }
    }

    #[test]
    fn binning_averages_blocks_and_drops_the_remainder() {
        let src: Vec<f32> = (0..15).map(|v| v as f32).collect(); // 5 x 3
        let mut dst = [0.0; 2];
        assert_eq!(bin_into(&src, 5, 3, 2, &mut dst), (2, 1));
        assert_eq!(
            dst,
            [(0.0 + 1.0 + 5.0 + 6.0) / 4.0, (2.0 + 3.0 + 7.0 + 8.0) / 4.0]
        );
    }
}
