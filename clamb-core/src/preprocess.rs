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

/// Rows of scratch [`open3x3`] needs, each `width` long.
pub const OPENING_SCRATCH_ROWS: usize = 7;

/// The smaller of two values by a plain comparison: one `minps` lane, where `f32::min`'s NaN
/// handling costs three more instructions. The opening's input holds no NaN (the calibration
/// is checked finite when CLAMB is planned).
#[inline(always)]
fn lesser(a: f32, b: f32) -> f32 {
    if a < b { a } else { b }
}

/// The larger of two values by a plain comparison (see [`lesser`]).
#[inline(always)]
fn greater(a: f32, b: f32) -> f32 {
    if a > b { a } else { b }
}

/// 3-tap min or max along a row, the window clipped at both ends; `pick` is [`lesser`] or
/// [`greater`]. Branch-free over the interior, so it vectorises.
#[inline(always)]
fn pick_along_row(pick: impl Fn(f32, f32) -> f32 + Copy, src: &[f32], out: &mut [f32]) {
    let w = src.len();
    if w == 1 {
        out[0] = src[0];
        return;
    }
    for (((o, &a), &b), &c) in out[1..w - 1]
        .iter_mut()
        .zip(&src[..w - 2])
        .zip(&src[1..w - 1])
        .zip(&src[2..])
    {
        *o = pick(pick(b, a), c);
    }
    out[0] = pick(src[0], src[1]);
    out[w - 1] = pick(src[w - 1], src[w - 2]);
}

/// `out = pick` over one to three rows, element by element.
#[inline(always)]
fn pick_across_rows(pick: impl Fn(f32, f32) -> f32 + Copy, rows: &[&[f32]], out: &mut [f32]) {
    match *rows {
        [a] => out.copy_from_slice(a),
        [a, b] => {
            for ((o, &a), &b) in out.iter_mut().zip(a).zip(b) {
                *o = pick(a, b);
            }
        }
        [a, b, c] => {
            for (((o, &a), &b), &c) in out.iter_mut().zip(a).zip(b).zip(c) {
                *o = pick(pick(b, a), c);
            }
        }
        _ => unreachable!("a clipped 3-row window has one to three rows"),
    }
}

/// The rows `y - 1 ..= y + 1` of a 3-row ring (row `r` in slot `r % 3`), clipped to `0..height`,
/// and how many there are.
fn ring_window(ring: &[f32], width: usize, height: usize, y: usize) -> ([&[f32]; 3], usize) {
    let row = |r: usize| &ring[(r % 3) * width..(r % 3 + 1) * width];
    let first = y.saturating_sub(1);
    let last = (y + 1).min(height - 1);
    let mut rows = [row(first); 3];
    for (slot, r) in rows.iter_mut().zip(first..=last) {
        *slot = row(r);
    }
    (rows, last - first + 1)
}

/// 3 x 3 grey opening (erosion, then dilation, each window clipped at the image border) in
/// place (`img` must hold no NaN), in one streaming pass: each input row is read once, its
/// separable erosion and then dilation go through 3-row rings in `scratch` (at least
/// [`OPENING_SCRATCH_ROWS`] `* width` values), and opened row `y` is written back once input row
/// `y + 2` has been read. The frame
/// crosses the memory hierarchy twice instead of eight times (four separable passes in place).
/// Panics if `scratch` is too short (a caller contract).
pub fn open3x3(img: &mut [f32], width: usize, height: usize, scratch: &mut [f32]) {
    let w = width;
    if w == 0 || height == 0 {
        return;
    }
    let (along_min, rest) = scratch[..OPENING_SCRATCH_ROWS * w].split_at_mut(3 * w);
    let (along_max, eroded) = rest.split_at_mut(3 * w);
    for y in 0..height + 2 {
        if y < height {
            let slot = (y % 3) * w;
            pick_along_row(
                lesser,
                &img[y * w..(y + 1) * w],
                &mut along_min[slot..slot + w],
            );
        }
        // Eroded row y - 1 is complete once row y (or the bottom border) is in.
        if let Some(e) = y.checked_sub(1).filter(|&e| e < height) {
            let (rows, n) = ring_window(along_min, w, height, e);
            pick_across_rows(lesser, &rows[..n], eroded);
            let slot = (e % 3) * w;
            pick_along_row(greater, eroded, &mut along_max[slot..slot + w]);
        }
        // Opened row y - 2 likewise; its input row was consumed two steps ago.
        if let Some(o) = y.checked_sub(2).filter(|&o| o < height) {
            let (rows, n) = ring_window(along_max, w, height, o);
            pick_across_rows(greater, &rows[..n], &mut img[o * w..(o + 1) * w]);
        }
    }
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
        let mut scratch = vec![0.0; OPENING_SCRATCH_ROWS * w];
        open3x3(&mut img, w, h, &mut scratch);
        assert_eq!(img[2 * w + 6], 0.0);
        for y in 0..h {
            for x in 0..5 {
                assert_eq!(img[y * w + x], before[y * w + x], "({x},{y})");
            }
        }
    }

    /// Naive 3 x 3 rank filter over the clipped window, the reference for the streaming one.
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
    fn streaming_opening_equals_the_naive_window_on_random_images() {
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
                let mut scratch = vec![f32::NAN; OPENING_SCRATCH_ROWS * w];
                open3x3(&mut fast, w, h, &mut scratch);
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
