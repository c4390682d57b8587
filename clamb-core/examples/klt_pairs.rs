//! Writes the KLT reference pairs (algorithm notes, section 5) as 8-bit PGM files with their true
//! shifts, and tracks them with `clamb_core::klt` for the side-by-side with OpenCV
//! (`tools/scripts/klt_opencv.py` reads the same files).
//!
//! Usage: `cargo run --release -p clamb-core --example klt_pairs -- <out-dir>`
//!
//! Pair setup: a 1024^2 periodic field of Gaussian-filtered (sigma 2 px) white noise with a
//! standard deviation of 30 DN around 128, shifted by an exact Fourier phase ramp, cropped to
//! 960^2, read noise (0 or 2 DN) added, rounded to 8 bits.

use std::io::Write;
use std::time::Instant;

use clamb_core::klt::{KltConfig, KltTracker};
use clamb_core::{BitDepth, CancelToken, GrayImage};
use rand::SeedableRng;
use rand_chacha::ChaCha8Rng;
use rand_distr::{Distribution, Normal};
use rustfft::FftPlanner;
use rustfft::num_complex::Complex;

const FIELD: usize = 1024;
const CROP: usize = 960;
const SHIFTS: [(f64, f64); 4] = [(0.3, -0.7), (2.45, 1.15), (7.6, -4.2), (15.3, 9.8)];

fn fft2(data: &mut [Complex<f64>], inverse: bool) {
    let mut planner = FftPlanner::new();
    let fft = if inverse {
        planner.plan_fft_inverse(FIELD)
    } else {
        planner.plan_fft_forward(FIELD)
    };
    fft.process(data);
    let mut column = vec![Complex::new(0.0, 0.0); FIELD];
    for x in 0..FIELD {
        for y in 0..FIELD {
            column[y] = data[y * FIELD + x];
        }
        fft.process(&mut column);
        for y in 0..FIELD {
            data[y * FIELD + x] = column[y];
        }
    }
}

fn frequency(k: usize) -> f64 {
    let k = if k > FIELD / 2 {
        k as f64 - FIELD as f64
    } else {
        k as f64
    };
    k / FIELD as f64
}

fn spectrum(seed: u64) -> Vec<Complex<f64>> {
    let mut rng = ChaCha8Rng::seed_from_u64(seed);
    let normal = Normal::new(0.0, 1.0).expect("valid normal");
    let mut data: Vec<Complex<f64>> = (0..FIELD * FIELD)
        .map(|_| Complex::new(normal.sample(&mut rng), 0.0))
        .collect();
    fft2(&mut data, false);
    let sigma = 2.0;
    let pi = std::f64::consts::PI;
    for ky in 0..FIELD {
        for kx in 0..FIELD {
            let (fx, fy) = (frequency(kx), frequency(ky));
            let gain = (-2.0 * pi * pi * sigma * sigma * (fx * fx + fy * fy)).exp();
            data[ky * FIELD + kx] *= gain * 30.0 * 2.0 * pi.sqrt() * sigma;
        }
    }
    data
}

fn shifted(spectrum: &[Complex<f64>], sx: f64, sy: f64, noise: f64, seed: u64) -> GrayImage {
    let mut data = spectrum.to_vec();
    for ky in 0..FIELD {
        for kx in 0..FIELD {
            let phase = -2.0 * std::f64::consts::PI * (frequency(kx) * sx + frequency(ky) * sy);
            data[ky * FIELD + kx] *= Complex::from_polar(1.0, phase);
        }
    }
    fft2(&mut data, true);
    let mut rng = ChaCha8Rng::seed_from_u64(seed);
    let normal = Normal::new(0.0, noise.max(1e-12)).expect("valid normal");
    let offset = (FIELD - CROP) / 2;
    let pixels = (0..CROP * CROP)
        .map(|i| {
            let (x, y) = (i % CROP + offset, i / CROP + offset);
            let v = data[y * FIELD + x].re / (FIELD * FIELD) as f64 + 128.0;
            let n = if noise > 0.0 {
                normal.sample(&mut rng)
            } else {
                0.0
            };
            (v + n).round().clamp(0.0, 255.0) as u16
        })
        .collect();
    GrayImage::new(CROP, CROP, BitDepth::Eight, pixels).expect("valid image")
}

fn write_pgm(path: &std::path::Path, image: &GrayImage) -> std::io::Result<()> {
    let mut file = std::io::BufWriter::new(std::fs::File::create(path)?);
    write!(file, "P5\n{} {}\n255\n", image.width(), image.height())?;
    let bytes: Vec<u8> = image.pixels().iter().map(|&v| v as u8).collect();
    file.write_all(&bytes)
}

fn main() -> std::io::Result<()> {
    let out = std::path::PathBuf::from(
        std::env::args()
            .nth(1)
            .unwrap_or_else(|| "klt_pairs".into()),
    );
    std::fs::create_dir_all(&out)?;
    let spectrum = spectrum(1);
    let mut truth = std::fs::File::create(out.join("truth.csv"))?;
    writeln!(truth, "reference,current,shift_x,shift_y,noise")?;
    let mut tracker = KltTracker::new(CROP, CROP, KltConfig::default()).expect("default config");
    let cancel = CancelToken::new();
    println!(
        "clamb-core KLT (300 corners, q 0.01, min distance 10, window 21, 3 levels, 30 it / eps 0.01, FB 0.5 px)"
    );
    for (k, &(sx, sy)) in SHIFTS.iter().enumerate() {
        for noise in [0.0, 2.0] {
            let seed = 10 + 2 * k as u64;
            let reference = shifted(&spectrum, 0.0, 0.0, noise, seed);
            let current = shifted(&spectrum, sx, sy, noise, seed + 1);
            let (a, b) = (
                format!("ref_{k}_n{noise}.pgm"),
                format!("cur_{k}_n{noise}.pgm"),
            );
            write_pgm(&out.join(&a), &reference)?;
            write_pgm(&out.join(&b), &current)?;
            writeln!(truth, "{a},{b},{sx},{sy},{noise}")?;
            let mut best = f64::INFINITY;
            for _ in 0..5 {
                let start = Instant::now();
                let report = tracker
                    .process(&reference, &current, &cancel)
                    .expect("same size");
                std::hint::black_box(report.features.len());
                best = best.min(start.elapsed().as_secs_f64() * 1e3);
            }
            let report = tracker
                .process(&reference, &current, &cancel)
                .expect("same size");
            let mut errors: Vec<f64> = report
                .features
                .iter()
                .map(|f| ((f.x - f.x_ref) as f64 - sx).hypot((f.y - f.y_ref) as f64 - sy))
                .collect();
            errors.sort_by(f64::total_cmp);
            let at = |p: f64| errors[((errors.len() - 1) as f64 * p).round() as usize];
            let mean = errors.iter().sum::<f64>() / errors.len() as f64;
            println!(
                "shift ({sx:5.2}, {sy:5.2}) noise {noise}: {:3} of {:3} kept, mean {mean:.4} \
                 median {:.4} p95 {:.4} px, best of 5 {best:.1} ms",
                report.features.len(),
                report.detected,
                at(0.5),
                at(0.95)
            );
        }
    }
    Ok(())
}
