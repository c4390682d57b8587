//! The IPU's PUS-C profile (ECSS-E-ST-70-41C): the ICD in code. Pure: no sockets, no tokio.
//!
//! - [`ids`]: APID, message types, failure codes, event IDs, function and algorithm codes;
//! - [`tc`]: checked TC reader ([`tc::parse_tc`]) into a typed [`tc::Telecommand`], and a builder;
//! - [`tm`]: every TM report, packet creation with [`tm::TmCounters`], and a checked TM reader;
//! - [`verification`]: failure notices and type-state acceptance/start/completion tokens;
//! - [`reassembly`]: the ST[13] large-packet uplink state machine;
//! - [`image_record`]: the uplinked image record; [`params`]: the ST[20] table;
//!   [`hk`]: the IPU status structure; [`events`]: ST[5] events; [`time`]: CUC 4+2;
//!   [`packet`]: CCSDS primary header, CRC, request ID.

pub mod events;
pub mod hk;
pub mod ids;
pub mod image_record;
pub mod packet;
pub mod params;
pub mod reassembly;
pub mod tc;
pub mod time;
pub mod tm;
pub mod verification;
