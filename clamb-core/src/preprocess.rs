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

/// One pass of a 3-tap running min or max, `pick` being `f32::min` or `f32::max` (which skip a
/// NaN operand, so the result is the rank over the non-NaN values whatever the order).
#[inline(always)]
fn pick3(pick: impl Fn(f32, f32) -> f32 + Copy, a: &[f32], b: &[f32], c: &[f32], out: &mut [f32]) {
    for (((o, &a), &b), &c) in out.iter_mut().zip(a).zip(b).zip(c) {
        *o = pick(pick(b, a), c);
    }
}

/// 3 x 3 min or max filter in place, separable (a 3-tap pass along the rows, then one along the
/// columns); the window is clipped at the image border. Branch-free inner loops over whole rows,
/// so they vectorise. `row_a` and `row_b` are scratch rows of at least `width` values.
fn rank3x3(
    img: &mut [f32],
    width: usize,
    height: usize,
    pick: impl Fn(f32, f32) -> f32 + Copy,
    row_a: &mut [f32],
    row_b: &mut [f32],
) {
    let w = width;
    if w == 0 || height == 0 {
        return;
    }
    // Horizontal pass: interior pixels from three shifted views, the two end pixels clipped.
    if w > 1 {
        for row in img.chunks_exact_mut(w) {
            let src = &mut row_a[..w];
            src.copy_from_slice(row);
            let src = &*src;
            pick3(
                pick,
                &src[..w - 2],
                &src[1..w - 1],
                &src[2..],
                &mut row[1..w - 1],
            );
            row[0] = pick(src[0], src[1]);
            row[w - 1] = pick(src[w - 1], src[w - 2]);
        }
    }
    // Vertical pass: `prev` keeps the original previous row, `cur` the original current row.
    let (mut prev, mut cur) = (&mut row_a[..w], &mut row_b[..w]);
    for y in 0..height {
        let (head, tail) = img.split_at_mut((y + 1) * w);
        let out = &mut head[y * w..];
        cur.copy_from_slice(out);
        match (y > 0, y + 1 < height) {
            (true, true) => pick3(pick, prev, cur, &tail[..w], out),
            (true, false) => {
                for ((o, &c), &p) in out.iter_mut().zip(cur.iter()).zip(prev.iter()) {
                    *o = pick(c, p);
                }
            }
            (false, true) => {
                for ((o, &c), &n) in out.iter_mut().zip(cur.iter()).zip(&tail[..w]) {
                    *o = pick(c, n);
                }
            }
            (false, false) => {}
        }
        std::mem::swap(&mut prev, &mut cur);
    }
}

/// 3 x 3 grey opening (erosion, then dilation) in place.
pub fn open3x3(img: &mut [f32], width: usize, height: usize, row_a: &mut [f32], row_b: &mut [f32]) {
    rank3x3(img, width, height, f32::min, row_a, row_b);
    rank3x3(img, width, height, f32::max, row_a, row_b);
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
            match factor {
                2 => add_block_sums::<2>(row, out),
                3 => add_block_sums::<3>(row, out),
                4 => add_block_sums::<4>(row, out),
                5 => add_block_sums::<5>(row, out),
                6 => add_block_sums::<6>(row, out),
                7 => add_block_sums::<7>(row, out),
                8 => add_block_sums::<8>(row, out),
                _ => {
                    for (o, block) in out.iter_mut().zip(row.chunks_exact(factor)) {
                        *o += block.iter().sum::<f32>();
                    }
                }
            }
        }
    }
    let scale = 1.0 / (factor * factor) as f32;
    for v in dst.iter_mut() {
        *v *= scale;
    }
    (bw, bh)
}

/// `out[i] += row[F i] + ... + row[F i + F - 1]`, summed left to right as `Iterator::sum` does
/// (so the result is bit for bit the generic loop's); the fixed block length unrolls the sum, so
/// consecutive blocks overlap instead of waiting on one loop-carried chain.
#[inline(always)]
fn add_block_sums<const F: usize>(row: &[f32], out: &mut [f32]) {
    for (o, block) in out.iter_mut().zip(row.chunks_exact(F)) {
        let block: &[f32; F] = block.try_into().unwrap_or(&[0.0; F]);
        *o += block.iter().sum::<f32>();
    }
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

    /// Naive 3 x 3 rank filter over the clipped window, the reference for the separable one.
    fn naive_rank(img: &[f32], w: usize, h: usize, pick: fn(f32, f32) -> f32) -> Vec<f32> {
        let mut out = vec![0.0; w * h];
        for y in 0..h {
            for x in 0..w {
                let mut v = img[y * w + x];
                for ny in y.saturating_sub(1)..(y + 2).min(h) {
                    for nx in x.saturating_sub(1)..(x + 2).min(w) {
                        v = pick(v, img[ny * w + nx]);
                    }
                }
                out[y * w + x] = v;
            }
        }
        out
    }

    #[test]
    fn separable_opening_equals_the_naive_window_on_random_images() {
        use rand::{Rng, SeedableRng};
        let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(7);
        for &(w, h) in &[
            (1, 1),
            (1, 7),
            (7, 1),
            (2, 2),
            (3, 5),
            (17, 13),
            (64, 33),
            (255, 4),
        ] {
            for integer in [true, false] {
                let img: Vec<f32> = (0..w * h)
                    .map(|_| {
                        if integer {
                            rng.gen_range(0..256u16) as f32
                        } else {
                            rng.gen_range(-1000.0f32..1000.0)
                        }
                    })
                    .collect();
                let expected = naive_rank(&naive_rank(&img, w, h, f32::min), w, h, f32::max);
                let mut fast = img.clone();
                let (mut a, mut b) = (vec![0.0; w], vec![0.0; w]);
                open3x3(&mut fast, w, h, &mut a, &mut b);
                assert_eq!(fast, expected, "{w} x {h}, integer {integer}");
            }
        }
    }

    #[test]
    fn unrolled_binning_equals_the_plain_block_loop_bit_for_bit() {
        use rand::{Rng, SeedableRng};
        let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(8);
        let (w, h) = (103, 61);
        let src: Vec<f32> = (0..w * h).map(|_| rng.gen_range(0.0f32..255.0)).collect();
        for factor in 1..=10 {
            let (bw, bh) = (w / factor, h / factor);
            // Reference: every block row summed left to right from zero, rows added in order.
            let mut expected = vec![0.0f32; bw * bh];
            for by in 0..bh {
                for bx in 0..bw {
                    let mut o = 0.0f32;
                    for y in by * factor..(by + 1) * factor {
                        let mut row_sum = 0.0f32;
                        for x in bx * factor..(bx + 1) * factor {
                            row_sum += src[y * w + x];
                        }
                        o += row_sum;
                    }
                    expected[by * bw + bx] = o * (1.0 / (factor * factor) as f32);
                }
            }
            let mut dst = vec![f32::NAN; bw * bh + 3];
            assert_eq!(bin_into(&src, w, h, factor, &mut dst), (bw, bh));
            assert_eq!(dst[..bw * bh], expected[..], "factor {factor}");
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
