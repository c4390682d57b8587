//! The HERA IP-SW image-processing algorithms, re-implemented in Rust.
//!
//! Three algorithms sit behind one entry point, as in the flight IP-SW (paper, section 2):
//! CLAMB (centroiding by normalised correlation with Lambertian spheres, paper section 4),
//! centre of brightness with masking, and KLT feature tracking. The entry point is [`Ipsw`]
//! (module [`ipsw`]): a request in, a report or a typed error out, the plans kept across
//! requests.
//!
//! The crate is synchronous and deterministic, does no I/O and knows nothing of packets.
//! Work buffers and FFT plans are made once per geometry; processing a frame allocates nothing.

#![warn(missing_docs)]

pub mod bodies;
pub mod calibration;
pub mod cancel;
pub mod clamb;
pub mod cob;
pub mod config;
pub mod correlate;
pub mod distortion;
pub mod geometry;
pub mod image;
pub mod ipsw;
pub mod klt;
pub mod limb;
pub mod peak;
pub mod preprocess;
pub mod template;

pub use calibration::Calibration;
pub use cancel::CancelToken;
pub use clamb::{Clamb, ClambError, ClambFlags, ClambQuality, ClambReport};
pub use config::{ClambConfig, ClambMode, ConfigError};
pub use geometry::Vec3;
pub use image::{BitDepth, GrayImage, ImageError};
pub use ipsw::{Ipsw, IpswError, IpswReport, IpswRequest, IpswSettings};

/// The algorithm a process-image request names (ICD: `algorithm` u8 of function 0x0001).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, serde::Serialize, serde::Deserialize)]
#[cfg_attr(feature = "clap", derive(clap::ValueEnum))]
#[serde(rename_all = "snake_case")]
pub enum Algorithm {
    /// Centroiding by normalised correlation with Lambertian spheres (TM 220,1).
    Clamb,
    /// Centre of brightness with masking of the unwanted body (TM 220,2).
    #[serde(rename = "cob", alias = "centre_of_brightness")]
    #[cfg_attr(feature = "clap", value(name = "cob"))]
    CentreOfBrightness,
    /// Kanade-Lucas-Tomasi feature tracking between a reference image and the current one
    /// (TM 220,3).
    Klt,
}

impl Algorithm {
    /// Every algorithm, in ICD code order.
    pub const ALL: [Self; 3] = [Self::Clamb, Self::CentreOfBrightness, Self::Klt];

    /// The algorithm's name on the command line and in JSON (and serde's).
    pub const fn as_str(self) -> &'static str {
        match self {
            Algorithm::Clamb => "clamb",
            Algorithm::CentreOfBrightness => "cob",
            Algorithm::Klt => "klt",
        }
    }
}

impl std::fmt::Display for Algorithm {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(self.as_str())
    }
}

/// The body a request is about (ICD: `target` u8 of function 0x0001).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, serde::Serialize, serde::Deserialize)]
#[cfg_attr(feature = "clap", derive(clap::ValueEnum))]
#[serde(rename_all = "snake_case")]
pub enum Target {
    /// The primary, 765 m across.
    Didymos,
    /// The moon, 151 m across.
    Dimorphos,
}

impl Target {
    /// Both bodies, in ICD code order.
    pub const ALL: [Self; 2] = [Self::Didymos, Self::Dimorphos];

    /// The body's name on the command line, in configuration files and in JSON (and serde's).
    pub const fn as_str(self) -> &'static str {
        match self {
            Target::Didymos => "didymos",
            Target::Dimorphos => "dimorphos",
        }
    }
}

impl std::fmt::Display for Target {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(self.as_str())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The serde string of a unit variant.
    fn serde_name<T: serde::Serialize>(value: T) -> String {
        toml::Value::try_from(value)
            .unwrap()
            .as_str()
            .unwrap()
            .to_owned()
    }

    #[test]
    fn names_are_the_serde_names_and_parse_back() {
        for algorithm in Algorithm::ALL {
            assert_eq!(serde_name(algorithm), algorithm.as_str());
            assert_eq!(algorithm.to_string(), algorithm.as_str());
            let back: Algorithm = toml::Value::String(algorithm.as_str().into())
                .try_into()
                .unwrap();
            assert_eq!(back, algorithm);
        }
        for target in Target::ALL {
            assert_eq!(serde_name(target), target.as_str());
            let back: Target = toml::Value::String(target.as_str().into())
                .try_into()
                .unwrap();
            assert_eq!(back, target);
        }
        for mode in [ClambMode::Paper, ClambMode::Improved] {
            assert_eq!(serde_name(mode), mode.as_str());
        }
        // The name the centre of brightness had before it became "cob" still reads.
        let old: Algorithm = toml::Value::String("centre_of_brightness".into())
            .try_into()
            .unwrap();
        assert_eq!(old, Algorithm::CentreOfBrightness);
        assert_eq!(
            Algorithm::ALL.map(Algorithm::as_str),
            ["clamb", "cob", "klt"]
        );
        assert_eq!(Target::ALL.map(Target::as_str), ["didymos", "dimorphos"]);
    }

    #[cfg(feature = "clap")]
    #[test]
    fn command_line_names_are_the_same() {
        use clap::ValueEnum;
        for algorithm in Algorithm::ALL {
            let value = algorithm.to_possible_value().unwrap();
            assert_eq!(value.get_name(), algorithm.as_str());
            assert_eq!(
                Algorithm::from_str(algorithm.as_str(), false),
                Ok(algorithm)
            );
        }
        for target in Target::ALL {
            assert_eq!(
                target.to_possible_value().unwrap().get_name(),
                target.as_str()
            );
        }
        for mode in ClambMode::value_variants() {
            assert_eq!(mode.to_possible_value().unwrap().get_name(), mode.as_str());
        }
    }
}
