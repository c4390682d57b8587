//! The camera calibration CLAMB's preprocessing applies (paper section 4, equation (1)): the bias
//! and gain matrices and the defective-pixel list, read from files in the formats of
//! `clamb_core::calibration`. The service reads the files its configuration names (`[calibration]`)
//! at start; `ipu process` and `ipu campaign` read theirs with the same function, so a file means
//! the same to the IPU and to the ground tools.

use std::path::{Path, PathBuf};

use clamb_core::Calibration;
use clamb_core::calibration::{CalibrationError, parse_bad_pixels, parse_matrix_f32_le};
use serde::{Deserialize, Serialize};

/// `[calibration]` of the service configuration: every file optional (absent is the identity:
/// no bias, unit gain, no defective pixel). The matrices are at the detector's full size, which
/// `width` and `height` give; CLAMB requests on images of another size then fail with
/// "invalid configuration" (the calibration is the camera's).
#[derive(Debug, Clone, PartialEq, Default, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct CalibrationSettings {
    /// Bias matrix: raw little-endian f32, row-major, `width` x `height` values, DN.
    pub bias: Option<PathBuf>,
    /// Gain (PRNU) matrix: raw little-endian f32, row-major, `width` x `height` values.
    pub gain: Option<PathBuf>,
    /// Defective pixels: text, one `x,y` per line, `#` comments.
    pub bad_pixels: Option<PathBuf>,
    /// Detector width, pixels (needed with a matrix).
    pub width: usize,
    /// Detector height, pixels (needed with a matrix).
    pub height: usize,
}

impl CalibrationSettings {
    /// Reads the files named (see [`load_calibration_files`]).
    pub fn load(&self) -> Result<Calibration, CalibrationFileError> {
        load_calibration_files(
            self.bias.as_deref(),
            self.gain.as_deref(),
            self.bad_pixels.as_deref(),
            self.width,
            self.height,
        )
    }
}

/// Why a calibration file could not be used.
#[derive(Debug, thiserror::Error)]
pub enum CalibrationFileError {
    /// The file could not be read.
    #[error("reading {what} {path}: {source}")]
    Read {
        /// What the file holds (`bias`, `gain`, `bad-pixel list`).
        what: &'static str,
        /// The file.
        path: String,
        /// The I/O error.
        source: std::io::Error,
    },
    /// The file's content is not what its format says.
    #[error("{what} {path}: {source}")]
    Parse {
        /// What the file holds.
        what: &'static str,
        /// The file.
        path: String,
        /// What is wrong with it.
        source: CalibrationError,
    },
}

/// Reads calibration files in the formats of `clamb_core::calibration` (raw little-endian f32
/// matrices of `width x height`, an `x,y` bad-pixel list); each one absent is the identity.
pub fn load_calibration_files(
    bias: Option<&Path>,
    gain: Option<&Path>,
    bad_pixels: Option<&Path>,
    width: usize,
    height: usize,
) -> Result<Calibration, CalibrationFileError> {
    let read = |what: &'static str, path: &Path| {
        std::fs::read(path).map_err(|source| CalibrationFileError::Read {
            what,
            path: path.display().to_string(),
            source,
        })
    };
    let parsed = |what: &'static str, path: &Path, source| CalibrationFileError::Parse {
        what,
        path: path.display().to_string(),
        source,
    };
    let matrix = |what: &'static str, path: Option<&Path>| {
        path.map(|p| {
            parse_matrix_f32_le(what, &read(what, p)?, width, height)
                .map_err(|e| parsed(what, p, e))
        })
        .transpose()
    };
    let bad_pixels = match bad_pixels {
        Some(p) => {
            let what = "bad-pixel list";
            let text = String::from_utf8_lossy(&read(what, p)?).into_owned();
            parse_bad_pixels(&text).map_err(|e| parsed(what, p, e))?
        }
        None => Vec::new(),
    };
    Ok(Calibration {
        bias: matrix("bias", bias)?,
        gain: matrix("gain", gain)?,
        bad_pixels,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn files_are_read_in_their_formats_and_errors_name_the_file() {
        let dir = std::env::temp_dir().join(format!("ipu-calibration-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        let bias = dir.join("bias.f32");
        let values = [1.5f32, -2.0, 0.25, 8.0, 3.0, 4.0];
        let bytes: Vec<u8> = values.iter().flat_map(|v| v.to_le_bytes()).collect();
        std::fs::write(&bias, &bytes).unwrap();
        let list = dir.join("bad.csv");
        std::fs::write(&list, "# hot\n2,1\n").unwrap();
        let settings = CalibrationSettings {
            bias: Some(bias.clone()),
            bad_pixels: Some(list.clone()),
            width: 3,
            height: 2,
            ..CalibrationSettings::default()
        };
        let calibration = settings.load().unwrap();
        assert_eq!(calibration.bias.as_deref(), Some(&values[..]));
        assert_eq!(calibration.gain, None);
        assert_eq!(calibration.bad_pixels, vec![(2, 1)]);
        assert_eq!(
            CalibrationSettings::default().load().unwrap(),
            Calibration::identity()
        );

        let wrong_size = CalibrationSettings {
            width: 2,
            ..settings.clone()
        };
        let message = wrong_size.load().unwrap_err().to_string();
        assert!(
            message.contains("bias") && message.contains("bias.f32"),
            "{message}"
        );
        let missing = CalibrationSettings {
            gain: Some(dir.join("missing.f32")),
            ..settings
        };
        let message = missing.load().unwrap_err().to_string();
        assert!(
            message.starts_with("reading gain") && message.contains("missing.f32"),
            "{message}"
        );
        std::fs::remove_dir_all(&dir).unwrap();
    }
}
