//! `ipu process`: the IP-SW algorithms offline on image files (PNG, PGM 8/16-bit, raw 8-bit with
//! `--size`): CLAMB (paper section 4, TM 220,1), centre of brightness with masking (paper section
//! 2, TM 220,2) and KLT feature tracking against a reference image (paper section 2, TM 220,3).
//!
//! One result per image: a JSON object per line with `--json`, a table otherwise ([`output`]).
//! Each request runs through the IP-SW entry point (`clamb_core::Ipsw`) with the settings an IPU
//! would run the same TC 8,1 with ([`settings`]): the service's own mapping of its PUS
//! parameters, with the sun vector as the f32 a TC carries, so `ipu process` and a TC 8,1 on the
//! same image give the same result.
//!
//! Exit status (the tools' rule, [`super::common`]): 0 when every image gave a result (possibly
//! flagged invalid), 1 when at least one image could not be processed (unreadable, blank or
//! saturated for CLAMB, a KLT image of another size than its reference, ...), 2 for bad arguments
//! or configuration, an unreadable reference image, or an output that cannot be written.

mod output;
mod settings;

pub use output::mean_displacement;

use std::fs::File;
use std::io::{BufWriter, Write};
use std::path::{Path, PathBuf};

use anyhow::{Context, Result, bail};
use clamb_core::{
    Algorithm, CancelToken, ClambMode, GrayImage, Ipsw, IpswReport, IpswRequest, IpswSettings,
    Target, Vec3,
};
use ipu_service::calibration::load_calibration_files;
use serde_json::json;

use super::common::{Completion, error_line, parse_direction, parse_position, parse_sun};
use crate::imageio::{RawSize, read_image};
use output::Asked;

/// A named preset the CLAMB settings start from.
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
    /// y down, z along the boresight), to within 0.001 as the IPU checks it. CLAMB without it
    /// estimates the illumination from the image; the centre of brightness without it applies
    /// no phase correction.
    #[arg(long, value_parser = parse_sun, allow_hyphen_values = true)]
    pub sun: Option<[f32; 3]>,
    /// CLAMB: the target's spin pole X,Y,Z in the camera frame (either sign), as the GNC knows
    /// it from its attitude and the ephemeris. For an oblate body the improved chain then fits
    /// the silhouette this pole implies, sized by the cusps, instead of a free ellipse.
    #[arg(long, value_parser = parse_pole, allow_hyphen_values = true)]
    pub pole: Option<Vec3>,
    /// The algorithm.
    #[arg(long, value_enum, default_value_t = Algorithm::Clamb)]
    pub algorithm: Algorithm,
    /// The body sought (CLAMB, centre of brightness): the other one is masked.
    #[arg(long, value_enum)]
    pub target: Option<Target>,
    /// Centre of brightness: the target's predicted position X,Y (px), which picks the body
    /// nearest to it.
    #[arg(long, value_parser = parse_position, allow_hyphen_values = true)]
    pub predicted: Option<(f64, f64)>,
    /// KLT: the reference image every IMAGE is tracked against.
    #[arg(long)]
    pub reference: Option<PathBuf>,
    /// Algorithm settings (TOML): the `[clamb]`, `[cob]` and `[klt]` tables of a service
    /// configuration file (a whole `ipu-service --print-config` file will do; its other tables
    /// are ignored). Missing keys keep their defaults, or the profile's.
    #[arg(long)]
    pub algorithm_config: Option<PathBuf>,
    /// Camera field of view in degrees (CLAMB, centre of brightness): the service's
    /// FIELD_OF_VIEW parameter (an f32); default the configuration's (5.5).
    #[arg(long)]
    pub fov_deg: Option<f64>,
    /// CLAMB: named preset the settings start from.
    #[arg(long, value_enum)]
    pub profile: Option<ProfileArg>,
    /// CLAMB: processing chain (overrides the configuration).
    #[arg(long, value_enum)]
    pub mode: Option<ClambMode>,
    /// Read the images as headerless raw 8-bit of this size (WxH).
    #[arg(long)]
    pub size: Option<RawSize>,
    /// CLAMB: bias matrix, raw little-endian f32, row-major, full image size.
    #[arg(long)]
    pub bias: Option<PathBuf>,
    /// CLAMB: gain (PRNU) matrix, raw little-endian f32, row-major, full image size.
    #[arg(long)]
    pub gain: Option<PathBuf>,
    /// CLAMB: bad-pixel list, one `x,y` per line, `#` comments.
    #[arg(long)]
    pub bad_pixels: Option<PathBuf>,
    /// One JSON object per image, one per line.
    #[arg(long)]
    pub json: bool,
    /// Write the results to this file instead of standard output.
    #[arg(short = 'o', long)]
    pub out: Option<PathBuf>,
    /// No per-image failure messages on standard error (they stay in the results).
    #[arg(short, long)]
    pub quiet: bool,
    /// Image files.
    #[arg(required = true)]
    pub images: Vec<PathBuf>,
}

fn parse_pole(s: &str) -> Result<Vec3, String> {
    parse_direction(s, "pole")
}

/// Refuses options that the chosen algorithm would silently ignore.
fn check_options(args: &ProcessArgs) -> Result<()> {
    let algorithm = args.algorithm;
    let refuse = |given: bool, option: &str, applies_to: &str| -> Result<()> {
        if given {
            bail!("{option} does not apply to --algorithm {algorithm} (only to {applies_to})");
        }
        Ok(())
    };
    let calibration = args.bias.is_some() || args.gain.is_some() || args.bad_pixels.is_some();
    match algorithm {
        Algorithm::Clamb => {
            refuse(args.predicted.is_some(), "--predicted", "cob")?;
            refuse(args.reference.is_some(), "--reference", "klt")?;
        }
        Algorithm::CentreOfBrightness => {
            refuse(args.reference.is_some(), "--reference", "klt")?;
            refuse(args.pole.is_some(), "--pole", "clamb")?;
            refuse(args.profile.is_some(), "--profile", "clamb")?;
            refuse(args.mode.is_some(), "--mode", "clamb")?;
            // clamb-core calibrates inside CLAMB's preprocessing; the centre of brightness and KLT
            // run on the image as stored, as in the IPU service.
            refuse(calibration, "--bias/--gain/--bad-pixels", "clamb")?;
        }
        Algorithm::Klt => {
            if args.reference.is_none() {
                bail!("--algorithm klt needs --reference REF_IMAGE");
            }
            refuse(args.sun.is_some(), "--sun", "clamb and cob")?;
            refuse(args.pole.is_some(), "--pole", "clamb")?;
            refuse(args.predicted.is_some(), "--predicted", "cob")?;
            refuse(args.fov_deg.is_some(), "--fov-deg", "clamb and cob")?;
            refuse(args.target.is_some(), "--target", "clamb and cob")?;
            refuse(args.profile.is_some(), "--profile", "clamb")?;
            refuse(args.mode.is_some(), "--mode", "clamb")?;
            refuse(calibration, "--bias/--gain/--bad-pixels", "clamb")?;
        }
    }
    if let Some(fov) = args.fov_deg
        && !(fov.is_finite() && fov > 0.0 && fov < 180.0)
    {
        bail!("--fov-deg {fov} must be in (0, 180)");
    }
    Ok(())
}

/// Runs `ipu process`, printing to standard output or `--out`.
pub fn run(args: &ProcessArgs) -> Result<Completion> {
    let failed = match &args.out {
        Some(path) => {
            let file =
                File::create(path).with_context(|| format!("creating {}", path.display()))?;
            let mut out = BufWriter::new(file);
            let failed = run_to(args, &mut out)?;
            out.flush()
                .with_context(|| format!("writing {}", path.display()))?;
            failed
        }
        None => run_to(args, &mut std::io::stdout().lock())?,
    };
    Ok(Completion::of(failed, args.images.len()))
}

/// One run: the IP-SW with its plans, the settings every request runs with, and the KLT
/// reference image.
struct Runner<'a> {
    args: &'a ProcessArgs,
    settings: IpswSettings,
    /// Made with the calibration files on the first image, whose size they must have.
    ipsw: Option<Ipsw>,
    reference: Option<GrayImage>,
    target: Target,
}

impl<'a> Runner<'a> {
    fn new(args: &'a ProcessArgs) -> Result<Self> {
        check_options(args)?;
        let reference = match &args.reference {
            Some(path) => Some(
                read_image(path, args.size)
                    .with_context(|| format!("reading reference image {}", path.display()))?,
            ),
            None => None,
        };
        Ok(Self {
            args,
            settings: settings::request_settings_of(args)?,
            ipsw: None,
            reference,
            target: args.target.unwrap_or(Target::Didymos),
        })
    }

    /// Processes one image; `emit` gets the report (borrowed from the IP-SW until the next image).
    fn process<T>(
        &mut self,
        path: &Path,
        cancel: &CancelToken,
        emit: impl FnOnce(&Asked<'_>, &IpswReport<'_>, &IpswSettings) -> T,
    ) -> Result<T> {
        let args = self.args;
        let image = read_image(path, args.size)?;
        if let Some(reference) = &self.reference
            && (reference.width(), reference.height()) != (image.width(), image.height())
        {
            bail!(
                "image is {} x {}, reference image {} is {} x {}: KLT tracks images of one size",
                image.width(),
                image.height(),
                args.reference.as_deref().unwrap_or(Path::new("")).display(),
                reference.width(),
                reference.height()
            );
        }
        if self.ipsw.is_none() {
            let calibration = load_calibration_files(
                args.bias.as_deref(),
                args.gain.as_deref(),
                args.bad_pixels.as_deref(),
                image.width(),
                image.height(),
            )?;
            self.ipsw = Some(Ipsw::with_calibration(calibration));
        }
        let ipsw = self.ipsw.as_mut().expect("made above");
        // The vectors as the TC carries them: f32.
        let sun = args
            .sun
            .map(|[x, y, z]| Vec3::new(f64::from(x), f64::from(y), f64::from(z)));
        let mut request = IpswRequest::new(args.algorithm, self.target, &image, &self.settings);
        request.sun = sun;
        request.pole = args.pole;
        request.predicted = args.predicted;
        request.reference = self.reference.as_ref();
        let report = ipsw.process(&request, cancel)?;
        if let IpswReport::Clamb(r) = &report
            && !(r.centre_x.is_finite() && r.centre_y.is_finite())
        {
            bail!("non-finite centre");
        }
        let asked = Asked {
            image: path,
            target: self.target,
            sun,
            predicted: args.predicted,
            reference: args.reference.as_deref(),
        };
        Ok(emit(&asked, &report, &self.settings))
    }
}

/// Runs `ipu process`, writing results to `out`; returns how many images gave no result.
pub fn run_to(args: &ProcessArgs, out: &mut dyn Write) -> Result<usize> {
    let mut runner = Runner::new(args)?;
    let cancel = CancelToken::new();
    let mut failures = 0;
    if !args.json {
        writeln!(out, "{}", output::header(args.algorithm))?;
    }
    for path in &args.images {
        let line = runner.process(path, &cancel, |asked, report, settings| {
            if args.json {
                output::report_json(asked, report, settings).to_string()
            } else {
                output::report_row(asked, report, settings)
            }
        });
        match line {
            Ok(line) => writeln!(out, "{line}")?,
            Err(e) => {
                failures += 1;
                let message = error_line(&e);
                let name = path.display().to_string();
                // Read errors name their file already.
                let message = if message.contains(&name) {
                    message
                } else {
                    format!("{name}: {message}")
                };
                if args.json {
                    let line = json!({
                        "image": path.display().to_string(),
                        "algorithm": args.algorithm.as_str(),
                        "error": message,
                    });
                    writeln!(out, "{line}")?;
                }
                if !args.quiet {
                    eprintln!("ipu process: {message}");
                }
            }
        }
    }
    Ok(failures)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::imageio::write_pgm;
    use std::fs;

    fn args(images: Vec<PathBuf>) -> ProcessArgs {
        ProcessArgs {
            sun: Some([0.0, 1.0, 0.0]),
            pole: None,
            algorithm: Algorithm::Clamb,
            target: None,
            predicted: None,
            reference: None,
            algorithm_config: None,
            fov_deg: None,
            profile: None,
            mode: None,
            size: None,
            bias: None,
            gain: None,
            bad_pixels: None,
            json: true,
            out: None,
            quiet: true,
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
        let failures = run_to(&args(vec![good, blank, missing.clone()]), &mut out).unwrap();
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
            "validity",
            "validity_names",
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
        // The ICD's names of the ICD's bits.
        let names: Vec<&str> = first["validity_names"]
            .as_array()
            .unwrap()
            .iter()
            .map(|v| v.as_str().unwrap())
            .collect();
        assert!(names.contains(&"CENTRE_VALID"), "{names:?}");
        assert_eq!(first["validity"].as_u64().unwrap() & 1, 1);
        let (x, y) = (
            first["centre_x"].as_f64().unwrap(),
            first["centre_y"].as_f64().unwrap(),
        );
        assert!(
            (x - 120.0).abs() < 1.0 && (y - 130.0).abs() < 1.0,
            "({x}, {y})"
        );
        assert!(lines[1]["error"].as_str().unwrap().contains("blank"));
        // One clean message: the file named once, the OS error once.
        let error = lines[2]["error"].as_str().unwrap();
        let name = missing.display().to_string();
        assert_eq!(error.matches(&name).count(), 1, "{error}");
        assert_eq!(error.matches("os error").count(), 1, "{error}");
        assert!(first["pole"].is_null());
    }

    #[test]
    fn a_pole_along_the_line_of_sight_fits_a_round_silhouette_and_is_reported() {
        // Didymos (the default body) seen pole-on outlines a circle.
        let dir = tempfile::tempdir().unwrap();
        let good = dir.path().join("good.pgm");
        write_pgm(&good, &half_lit_disc(256, 120.0, 130.0, 50.0)).unwrap();
        let mut a = args(vec![good]);
        a.pole = Some(Vec3::new(0.0, 0.0, -1.0));
        let mut out = Vec::new();
        assert_eq!(run_to(&a, &mut out).unwrap(), 0);
        let line: serde_json::Value = serde_json::from_slice(&out).unwrap();
        assert_eq!(line["pole"], serde_json::json!([0.0, 0.0, -1.0]));
        let (x, y) = (
            line["centre_x"].as_f64().unwrap(),
            line["centre_y"].as_f64().unwrap(),
        );
        assert!(
            (x - 120.0).abs() < 1.0 && (y - 130.0).abs() < 1.0,
            "({x}, {y})"
        );
    }

    #[test]
    fn raw_size_mismatch_is_an_error_and_settings_load_like_the_services() {
        let dir = tempfile::tempdir().unwrap();
        let raw = dir.path().join("frame.raw");
        fs::write(&raw, vec![0u8; 100]).unwrap();
        let mut a = args(vec![raw]);
        a.size = Some("20x20".parse().unwrap());
        let mut out = Vec::new();
        assert_eq!(run_to(&a, &mut out).unwrap(), 1);
        // A service configuration file: its algorithm tables apply, the others are ignored.
        let toml = dir.path().join("ipu.toml");
        fs::write(
            &toml,
            "[links]\nnominal = \"127.0.0.1:5600\"\n[clamb]\nradius_count = 5\n[clamb.camera]\n\
             fov_deg = 5.47\n[klt]\nmax_features = 50\n",
        )
        .unwrap();
        a.algorithm_config = Some(toml.clone());
        a.profile = Some(ProfileArg::Flight);
        a.mode = Some(ClambMode::Paper);
        let s = settings::request_settings_of(&a).unwrap();
        assert_eq!(
            (s.clamb.binning, s.clamb.radius_count, s.clamb.mode),
            (2, 5, ClambMode::Paper)
        );
        // The field of view as the service's f32 parameter carries it.
        assert_eq!(s.clamb.camera.fov_deg, f64::from(5.47f32));
        assert_eq!(s.klt.max_features, 50);
        a.fov_deg = Some(5.5);
        let s = settings::request_settings_of(&a).unwrap();
        assert_eq!(s.clamb.camera.fov_deg, 5.5);
        fs::write(&toml, "[clamb]\nradius_count = 1\n").unwrap();
        assert!(settings::request_settings_of(&a).is_err());
        fs::write(&toml, "[clamb]\nno_such_key = 1\n").unwrap();
        assert!(settings::request_settings_of(&a).is_err());
    }

    #[test]
    fn mean_displacement_of_features() {
        use clamb_core::klt::TrackedFeature;
        let f = |x_ref: f32, y_ref: f32, x: f32, y: f32| TrackedFeature {
            x_ref,
            y_ref,
            x,
            y,
            ..TrackedFeature::default()
        };
        // Displacements (1, -2) and (3, 0): mean (2, -1).
        let features = [f(10.0, 10.0, 11.0, 8.0), f(20.0, 5.0, 23.0, 5.0)];
        assert_eq!(mean_displacement(&features), Some((2.0, -1.0)));
        assert_eq!(mean_displacement(&[]), None);
    }

    #[test]
    fn options_of_another_algorithm_are_refused() {
        let mut a = args(vec![PathBuf::from("x.png")]);
        a.predicted = Some((1.0, 2.0));
        assert!(check_options(&a).is_err());
        a.algorithm = Algorithm::CentreOfBrightness;
        assert!(check_options(&a).is_ok());
        a.bias = Some(PathBuf::from("bias.f32"));
        assert!(check_options(&a).is_err());
        a.bias = None;
        a.algorithm = Algorithm::Klt;
        a.predicted = None;
        a.sun = None;
        assert!(check_options(&a).is_err(), "no reference");
        a.reference = Some(PathBuf::from("ref.png"));
        assert!(check_options(&a).is_ok());
        a.target = Some(Target::Dimorphos);
        assert!(check_options(&a).is_err());
        a.algorithm = Algorithm::CentreOfBrightness;
        a.target = None;
        a.reference = None;
        a.fov_deg = Some(0.0);
        assert!(check_options(&a).is_err());
    }
}
