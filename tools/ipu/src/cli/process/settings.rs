//! The settings `ipu process` runs with: those an IPU would run the same request with. The
//! algorithm settings come from the profile and `--algorithm-config` (the `[clamb]`, `[cob]` and
//! `[klt]` tables of a service configuration file), the PUS parameters start from them as the
//! service's do, the command line sets the parameters it names (`--fov-deg`), and the service's
//! own mapping (`ipu_service::processing::request_settings`) makes the request's settings.

use std::fs;
use std::path::Path;

use anyhow::{Context, Result};
use clamb_core::{ClambConfig, IpswSettings};
use ipu_service::processing::{initial_parameters, request_settings};

use super::{ProcessArgs, ProfileArg};

/// The tables of a configuration file that hold algorithm settings.
const ALGORITHM_TABLES: [&str; 3] = ["clamb", "cob", "klt"];

/// The settings of every request of this run.
pub fn request_settings_of(args: &ProcessArgs) -> Result<IpswSettings> {
    let mut base = IpswSettings {
        clamb: match args.profile {
            Some(ProfileArg::Flight) => ClambConfig::flight(),
            Some(ProfileArg::Default) | None => ClambConfig::default(),
        },
        ..IpswSettings::default()
    };
    if let Some(path) = &args.algorithm_config {
        base = with_file(&base, path)?;
    }
    if let Some(mode) = args.mode {
        base.clamb.mode = mode;
    }
    base.clamb.validate().context("CLAMB configuration")?;
    let mut parameters = initial_parameters(&base.clamb);
    if let Some(fov) = args.fov_deg {
        // The service's FIELD_OF_VIEW parameter is an f32, as a TC 20,3 sets it.
        parameters.field_of_view_deg = fov as f32;
    }
    Ok(request_settings(&base, &parameters))
}

/// `base` with the algorithm tables of the TOML file at `path` merged over it key by key; the
/// file's other tables (a whole service configuration's `[links]`, ...) are left alone.
fn with_file(base: &IpswSettings, path: &Path) -> Result<IpswSettings> {
    let text = fs::read_to_string(path)
        .with_context(|| format!("reading configuration {}", path.display()))?;
    let file: toml::Table =
        toml::from_str(&text).with_context(|| format!("parsing {}", path.display()))?;
    let mut merged = toml::Table::try_from(base).context("the base settings as TOML")?;
    for (name, value) in file {
        if ALGORITHM_TABLES.contains(&name.as_str()) {
            match (merged.get_mut(&name), value) {
                (Some(toml::Value::Table(b)), toml::Value::Table(o)) => merge(b, o),
                (_, value) => {
                    merged.insert(name, value);
                }
            }
        }
    }
    merged
        .try_into()
        .with_context(|| format!("configuration {}", path.display()))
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
