//! `ipu process`: CLAMB offline on image files (PNG, PGM 8/16-bit, raw 8-bit with `--size`).
//!
//! One result per image: a JSON object per line with `--json`, a table otherwise. Exit status 0
//! when every image gave a result (possibly flagged invalid), 1 when at least one image could not
//! be processed (unreadable, wrong size, blank, saturated, ...), 2 for bad arguments or
//! configuration.

use std::collections::HashMap;
use std::fs;
use std::io::Write;
use std::path::{Path, PathBuf};
use std::process::ExitCode;

use anyhow::{Context, Result, bail};
use clamb_core::calibration::{parse_bad_pixels, parse_matrix_f32_le};
use clamb_core::{
    Algorithm, Calibration, CancelToken, Clamb, ClambConfig, ClambMode, ClambReport, GrayImage,
    Vec3,
};
use serde_json::json;

use crate::imageio::{RawSize, read_image};

#[derive(Debug, Clone, Copy, PartialEq, Eq, clap::ValueEnum)]
pub enum AlgorithmArg {
    /// Centroiding by normalised correlation with Lambertian spheres.
    Clamb,
}

#[derive(Debug, Clone, Copy, PartialEq, Eq, clap::ValueEnum)]
pub enum ModeArg {
    /// The paper's chain.
    Paper,
    /// Radius scan on a reduced image plus a sub-pixel lit-limb fit (default).
    Improved,
}

#[derive(Debug, Clone, Copy, PartialEq, Eq, clap::ValueEnum)]
pub enum ProfileArg {
    /// Full resolution (the documented defaults).
    Default,
    /// The flight preset: binned by 2 (1020 x 1020 -> 510 x 510).
    Flight,
}

/// Arguments of `ipu process`.
#[derive(Debug, clap::Args)]
pub struct ProcessArgs {
    /// Sun direction X,Y,Z: unit vector from the target towards the Sun, camera frame (x right,
    /// y down, z along the boresight). Without it the illumination is estimated from the image.
    #[arg(long, value_parser = parse_sun, allow_hyphen_values = true)]
    pub sun: Option<Vec3>,
    #[arg(long, value_enum, default_value = "clamb")]
    pub algorithm: AlgorithmArg,
    /// CLAMB configuration (TOML); missing keys take their defaults (or the profile's).
    #[arg(long)]
    pub config: Option<PathBuf>,
    /// Named preset the configuration starts from.
    #[arg(long, value_enum)]
    pub profile: Option<ProfileArg>,
    /// Processing chain (overrides the configuration).
    #[arg(long, value_enum)]
    pub mode: Option<ModeArg>,
    /// Read the images as headerless raw 8-bit of this size (WxH).
    #[arg(long)]
    pub size: Option<RawSize>,
    /// Bias matrix: raw little-endian f32, row-major, full image size.
    #[arg(long)]
    pub bias: Option<PathBuf>,
    /// Gain (PRNU) matrix: raw little-endian f32, row-major, full image size.
    #[arg(long)]
    pub gain: Option<PathBuf>,
    /// Bad-pixel list: one `x,y` per line, `#` comments.
    #[arg(long)]
    pub bad_pixels: Option<PathBuf>,
    /// One JSON object per image, one per line.
    #[arg(long)]
    pub json: bool,
    /// Image files.
    #[arg(required = true)]
    pub images: Vec<PathBuf>,
}

fn parse_sun(s: &str) -> Result<Vec3, String> {
    let parts: Vec<&str> = s.split(',').collect();
    if parts.len() != 3 {
        return Err(format!("sun '{s}' is not X,Y,Z"));
    }
    let mut v = [0.0; 3];
    for (slot, p) in v.iter_mut().zip(&parts) {
        *slot = p
            .trim()
            .parse::<f64>()
            .map_err(|_| format!("sun component '{p}' is not a number"))?;
    }
    let sun = Vec3::new(v[0], v[1], v[2]);
    sun.normalized()
        .ok_or_else(|| format!("sun '{s}' must be finite and non-zero"))
}

fn load_config(args: &ProcessArgs) -> Result<ClambConfig> {
    let mut config = match args.profile {
        Some(ProfileArg::Flight) => ClambConfig::flight(),
        Some(ProfileArg::Default) | None => ClambConfig::default(),
    };
    if let Some(path) = &args.config {
        let text = fs::read_to_string(path)
            .with_context(|| format!("reading configuration {}", path.display()))?;
        // The file overrides the profile key by key.
        let mut base = toml::Table::try_from(&config).context("profile as TOML")?;
        let file: toml::Table =
            toml::from_str(&text).with_context(|| format!("parsing {}", path.display()))?;
        merge(&mut base, file);
        config = ClambConfig::from_toml_str(&toml::to_string(&base)?)
            .with_context(|| format!("configuration {}", path.display()))?;
    }
    if let Some(mode) = args.mode {
        config.mode = match mode {
            ModeArg::Paper => ClambMode::Paper,
            ModeArg::Improved => ClambMode::Improved,
        };
    }
    config.validate().context("configuration")?;
    Ok(config)
}

fn merge(base: &mut toml::Table, over: toml::Table) {
    for (key, value) in over {
        match (base.get_mut(&key), value) {
            (Some(toml::Value::Table(b)), toml::Value::Table(o)) => merge(b, o),
            (_, v) => {
                base.insert(key, v);
            }
        }
    }
}

fn load_calibration(args: &ProcessArgs, width: usize, height: usize) -> Result<Calibration> {
    load_calibration_files(
        args.bias.as_deref(),
        args.gain.as_deref(),
        args.bad_pixels.as_deref(),
        width,
        height,
    )
}

/// Reads calibration files in the formats of `clamb_core::calibration` (raw little-endian f32
/// matrices of `width x height`, an `x,y` bad-pixel list); each one absent is the identity.
pub fn load_calibration_files(
    bias: Option<&Path>,
    gain: Option<&Path>,
    bad_pixels: Option<&Path>,
    width: usize,
    height: usize,
) -> Result<Calibration> {
    let matrix = |what: &'static str, path: Option<&Path>| -> Result<Option<Vec<f32>>> {
        path.map(|p| {
            let bytes = fs::read(p).with_context(|| format!("reading {what} {}", p.display()))?;
            parse_matrix_f32_le(what, &bytes, width, height)
                .with_context(|| format!("{what} {}", p.display()))
        })
        .transpose()
    };
    let bad_pixels = match bad_pixels {
        Some(p) => {
            let text = fs::read_to_string(p)
                .with_context(|| format!("reading bad-pixel list {}", p.display()))?;
            parse_bad_pixels(&text).with_context(|| format!("bad-pixel list {}", p.display()))?
        }
        None => Vec::new(),
    };
    Ok(Calibration {
        bias: matrix("bias", bias)?,
        gain: matrix("gain", gain)?,
        bad_pixels,
    })
}

/// Runs `ipu process`, printing to stdout.
pub fn run(args: &ProcessArgs) -> Result<ExitCode> {
    let stdout = std::io::stdout();
    let failures = run_to(args, &mut stdout.lock())?;
    Ok(if failures == 0 {
        ExitCode::SUCCESS
    } else {
        ExitCode::from(1)
    })
}

/// Runs `ipu process`, writing results to `out`; returns how many images gave no result.
pub fn run_to(args: &ProcessArgs, out: &mut dyn Write) -> Result<usize> {
    let config = load_config(args)?;
    let algorithm = match args.algorithm {
        AlgorithmArg::Clamb => Algorithm::Clamb,
    };
    let mut planned: HashMap<(usize, usize), Clamb> = HashMap::new();
    let cancel = CancelToken::new();
    let mut failures = 0;
    if !args.json {
        writeln!(
            out,
            "{:<32} {:>5} {:>10} {:>10} {:>9} {:>9} {:>10} {:>7} {:>4} {:>9}  flags",
            "image",
            "valid",
            "centre_x",
            "centre_y",
            "radius",
            "coarse",
            "range_m",
            "peak",
            "sun",
            "ms"
        )?;
    }
    for path in &args.images {
        match process_one(path, args, &config, &mut planned, &cancel) {
            Ok(report) => {
                if args.json {
                    writeln!(out, "{}", report_json(path, algorithm, &report))?;
                } else {
                    writeln!(out, "{}", report_row(path, &report))?;
                }
            }
            Err(e) => {
                failures += 1;
                if args.json {
                    let line = json!({
                        "image": path.display().to_string(),
                        "algorithm": algorithm,
                        "error": format!("{e:#}"),
                    });
                    writeln!(out, "{line}")?;
                }
                eprintln!("ipu process: {}: {e:#}", path.display());
            }
        }
    }
    Ok(failures)
}

fn process_one(
    path: &Path,
    args: &ProcessArgs,
    config: &ClambConfig,
    planned: &mut HashMap<(usize, usize), Clamb>,
    cancel: &CancelToken,
) -> Result<ClambReport> {
    let image: GrayImage = read_image(path, args.size)?;
    let key = (image.width(), image.height());
    let clamb = match planned.entry(key) {
        std::collections::hash_map::Entry::Occupied(e) => e.into_mut(),
        std::collections::hash_map::Entry::Vacant(e) => {
            let calibration = load_calibration(args, key.0, key.1)?;
            let clamb = Clamb::with_calibration(config, key.0, key.1, calibration)
                .with_context(|| format!("planning CLAMB for {} x {}", key.0, key.1))?;
            e.insert(clamb)
        }
    };
    let report = clamb.process(&image, args.sun, cancel)?;
    if !report.centre_x.is_finite() || !report.centre_y.is_finite() {
        bail!("non-finite centre");
    }
    Ok(report)
}

fn mode_name(mode: ClambMode) -> &'static str {
    match mode {
        ClambMode::Paper => "paper",
        ClambMode::Improved => "improved",
    }
}

/// The JSON line of one report.
pub fn report_json(path: &Path, algorithm: Algorithm, r: &ClambReport) -> serde_json::Value {
    json!({
        "image": path.display().to_string(),
        "algorithm": algorithm,
        "mode": mode_name(r.mode),
        "valid": r.valid(),
        "flags": r.flags,
        "flag_names": r.flag_names().collect::<Vec<_>>(),
        "centre_x": r.centre_x,
        "centre_y": r.centre_y,
        "radius_px": r.radius_px,
        "coarse_radius_px": r.coarse_radius_px,
        "range_m": r.range_m,
        "peak_correlation": r.peak_correlation,
        "sun_estimated": r.sun_estimated,
        "sun": [r.sun.x, r.sun.y, r.sun.z],
        "phase_deg": r.phase_deg,
        "lit_pixels": r.lit_pixels,
        "scan_binning": r.scan_binning,
        "elapsed_ms": r.elapsed.as_secs_f64() * 1e3,
    })
}

fn report_row(path: &Path, r: &ClambReport) -> String {
    let name = path.display().to_string();
    let flags: Vec<&str> = r.flag_names().collect();
    format!(
        "{:<32} {:>5} {:>10.3} {:>10.3} {:>9.3} {:>9.3} {:>10.1} {:>7.4} {:>4} {:>9.2}  {:#06x} {}",
        name,
        if r.valid() { "yes" } else { "NO" },
        r.centre_x,
        r.centre_y,
        r.radius_px,
        r.coarse_radius_px,
        r.range_m,
        r.peak_correlation,
        if r.sun_estimated { "est" } else { "given" },
        r.elapsed.as_secs_f64() * 1e3,
        r.flags,
        flags.join(",")
    )
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::imageio::write_pgm;

    fn args(images: Vec<PathBuf>) -> ProcessArgs {
        ProcessArgs {
            sun: Some(Vec3::new(0.0, 1.0, 0.0)),
            algorithm: AlgorithmArg::Clamb,
            config: None,
            profile: None,
            mode: None,
            size: None,
            bias: None,
            gain: None,
            bad_pixels: None,
            json: true,
            images,
        }
    }

    /// A flat disc lit from +y (90 deg phase): brightness 200 * max(0, y - cy) / r.
    fn half_lit_disc(size: usize, cx: f64, cy: f64, r: f64) -> GrayImage {
        let mut px = vec![0u16; size * size];
        for y in 0..size {
            for x in 0..size {
                let (dx, dy) = (x as f64 - cx, y as f64 - cy);
                if dx * dx + dy * dy <= r * r && dy > 0.0 {
                    px[y * size + x] = (200.0 * dy / r).round() as u16;
                }
            }
        }
        GrayImage::new(size, size, clamb_core::BitDepth::Eight, px).unwrap()
    }

    #[test]
    fn json_lines_for_good_and_bad_files() {
        let dir = tempfile::tempdir().unwrap();
        let good = dir.path().join("good.pgm");
        write_pgm(&good, &half_lit_disc(256, 120.0, 130.0, 50.0)).unwrap();
        let blank = dir.path().join("blank.pgm");
        write_pgm(
            &blank,
            &GrayImage::from_u8(256, 256, &vec![0; 256 * 256]).unwrap(),
        )
        .unwrap();
        let missing = dir.path().join("missing.png");
        let mut out = Vec::new();
        let failures = run_to(&args(vec![good, blank, missing]), &mut out).unwrap();
        assert_eq!(failures, 2);
        let lines: Vec<serde_json::Value> = String::from_utf8(out)
            .unwrap()
            .lines()
            .map(|l| serde_json::from_str(l).unwrap())
            .collect();
        assert_eq!(lines.len(), 3);
        let first = &lines[0];
        for key in [
            "image",
            "algorithm",
            "valid",
            "flags",
            "centre_x",
            "centre_y",
            "radius_px",
            "coarse_radius_px",
            "range_m",
            "peak_correlation",
            "sun_estimated",
            "elapsed_ms",
        ] {
            assert!(first.get(key).is_some(), "missing {key}");
        }
        assert_eq!(first["algorithm"], "clamb");
        assert_eq!(first["sun_estimated"], false);
        let (x, y) = (
            first["centre_x"].as_f64().unwrap(),
            first["centre_y"].as_f64().unwrap(),
        );
        assert!(
            (x - 120.0).abs() < 1.0 && (y - 130.0).abs() < 1.0,
            "({x}, {y})"
        );
        assert!(lines[1]["error"].as_str().unwrap().contains("blank"));
        assert!(lines[2]["error"].is_string());
    }

    #[test]
    fn raw_size_mismatch_is_an_error_and_profiles_load() {
        let dir = tempfile::tempdir().unwrap();
        let raw = dir.path().join("frame.raw");
        fs::write(&raw, vec![0u8; 100]).unwrap();
        let mut a = args(vec![raw]);
        a.size = Some("20x20".parse().unwrap());
        let mut out = Vec::new();
        assert_eq!(run_to(&a, &mut out).unwrap(), 1);
        let toml = dir.path().join("clamb.toml");
        fs::write(&toml, "radius_count = 5\n[camera]\nfov_deg = 5.47\n").unwrap();
        a.config = Some(toml);
        a.profile = Some(ProfileArg::Flight);
        a.mode = Some(ModeArg::Paper);
        let c = load_config(&a).unwrap();
        assert_eq!(
            (c.binning, c.radius_count, c.mode),
            (2, 5, ClambMode::Paper)
        );
        assert_eq!(c.camera.fov_deg, 5.47);
        fs::write(a.config.as_ref().unwrap(), "radius_count = 1\n").unwrap();
        assert!(load_config(&a).is_err());
    }

    #[test]
    fn sun_argument_is_checked() {
        let s = parse_sun("0.6,-0.8,0").unwrap();
        assert!((s.x - 0.6).abs() < 1e-12 && (s.y + 0.8).abs() < 1e-12);
        assert!(parse_sun("0,0,0").is_err());
        assert!(parse_sun("nan,0,1").is_err());
        assert!(parse_sun("1,2").is_err());
        assert!(parse_sun("a,b,c").is_err());
    }
}
