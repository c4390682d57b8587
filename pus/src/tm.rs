//! Telemetry the IPU emits (ICD section 3; ECSS-E-ST-70-41C section 7.4.3 for the TM packet):
//! [`TmReport`] is every TM source-data layout, [`TmMessage`] adds the destination ID, and
//! [`TmMessage::write`] / [`TmMessage::to_vec`] build the whole packet into a caller buffer or a
//! `Vec`, stamping it from a thread-safe [`TmCounters`] (14-bit sequence count, one wrapping
//! message-type counter per service type and subtype) and a caller-supplied [`CucTime`].
//! [`parse_tm`] is the matching checked reader for the ground side and the tests.

use std::collections::HashMap;
use std::sync::Mutex;

use crate::events::{Event, EventDecodeError};
use crate::failure::{FailureNotice, NoticeDecodeError};
use crate::hk::{HkDecodeError, IpuStatus};
use crate::ids::{APID_IPU, EventId, FailureCode, MAX_PACKET_LEN, MessageType};
use crate::layout::{CodeTable, Field, FieldKind, PARAMETER_VALUES};
use crate::packet::{
    BuildError, ByteSink, CRC_LEN, MAX_SEQUENCE_COUNT, PRIMARY_HEADER_LEN, PacketType,
    PrimaryHeader, Reader, RequestId, ShortRead, SliceSink, crc16, seal_crc, write_primary_header,
};
use crate::params::{ParamId, ParamType, ParamValue};
use crate::time::{CUC_P_FIELD, CucTime, TM_TIME_LEN};

/// Length of the TM secondary header: 7 fixed octets and the 7-octet time field.
pub const TM_SECONDARY_HEADER_LEN: usize = 7 + TM_TIME_LEN;
/// Shortest TM: headers and CRC, no source data.
pub const MIN_TM_LEN: usize = PRIMARY_HEADER_LEN + TM_SECONDARY_HEADER_LEN + CRC_LEN;
/// Largest TM source data field.
pub const MAX_TM_SOURCE_DATA_LEN: usize = MAX_PACKET_LEN - MIN_TM_LEN;

bitflags::bitflags! {
    /// The validity flags of the ST[220] reports (a u16 on the wire; docs/icd.md section 3.6). The
    /// constant names are the ICD's, and the names every tool prints. Bits not assigned here are 0
    /// from this IPU; a decoder keeps them ([`Validity::from_bits_retain`]), so a newer IPU's bits
    /// reach the ground unchanged.
    #[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Default)]
    pub struct Validity: u16 {
        /// The centre is a measurement (not a fallback).
        const CENTRE_VALID = 0x0001;
        /// The radius (r_best and coarse) is a measurement.
        const RADIUS_VALID = 0x0002;
        /// The apparent range is a measurement.
        const RANGE_VALID = 0x0004;
        /// The centre was corrected for lens distortion.
        const DISTORTION_CORRECTED = 0x0008;
        /// The target touches the image border.
        const TARGET_AT_EDGE = 0x0010;
        /// The peak normalised correlation is below the acceptance level.
        const LOW_CORRELATION = 0x0020;
        /// The other body was masked out (centre of brightness; CLAMB: a separate lit body).
        const OTHER_BODY_MASKED = 0x0040;
        /// Fewer features than requested were tracked (KLT).
        const FEW_FEATURES = 0x0080;
        /// The image was binned before processing.
        const BINNED = 0x0100;
        /// No sun direction was given: the illumination was estimated from the image.
        const SUN_ESTIMATED = 0x0200;
        /// The quadratic radius fit had no maximum inside the scanned radii: the best sampled radius.
        const RADIUS_FIT_FALLBACK = 0x0400;
        /// Bodies touch in the image and were split by segmentation (centre of brightness).
        const BODIES_MERGED = 0x0800;
    }
}

impl Validity {
    /// Every assigned bit with its ICD name, in bit order (the form the field layouts list flags
    /// in), derived from the flag declarations above.
    pub const NAMED_BITS: [(u16, &'static str); <Self as bitflags::Flags>::FLAGS.len()] = {
        let mut out = [(0, ""); <Self as bitflags::Flags>::FLAGS.len()];
        let mut i = 0;
        while i < out.len() {
            out[i] = (
                <Self as bitflags::Flags>::FLAGS[i].value().bits(),
                <Self as bitflags::Flags>::FLAGS[i].name(),
            );
            i += 1;
        }
        out
    };

    /// The ICD names of the flags set, in bit order.
    pub fn names(self) -> impl Iterator<Item = &'static str> {
        self.iter_names().map(|(name, _)| name)
    }
}

/// TM 220,1.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ClambReport {
    /// The processed image.
    pub image_id: u16,
    /// The validity flags.
    pub validity: Validity,
    /// Undistorted centre (x, y) in pixels.
    pub centre: [f32; 2],
    /// The best radius r_best (px).
    pub radius: f32,
    /// The coarse radius from the lit area (px).
    pub coarse_radius: f32,
    /// Apparent range from the radius and the body's diameter (m).
    pub apparent_range_m: f32,
    /// Peak normalised correlation.
    pub peak_correlation: f32,
    /// Run time of the algorithm.
    pub processing_time_us: u32,
    /// Revision 1.1: the centre's 1-sigma uncertainty (x, y) in pixels; NaN when not computed.
    pub centre_sigma: [f32; 2],
    /// Revision 1.1: the apparent range's 1-sigma uncertainty (m); NaN when not computed.
    pub range_sigma_m: f32,
    /// Revision 1.1: RMS residual of the limb fit (px); NaN when not computed.
    pub limb_rms_px: f32,
    /// Revision 1.1: fraction (0..1) of the expected lit limb that the fit used; NaN when not
    /// computed.
    pub limb_coverage: f32,
}

impl ClambReport {
    /// The revision 1.1 fields when a revision 1.0 report (32 bytes, without them) is decoded,
    /// or when nothing computed them: all NaN.
    pub const NO_QUALITY: [f32; 5] = [f32::NAN; 5];
}

/// TM 220,2.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct CobReport {
    /// The processed image.
    pub image_id: u16,
    /// The validity flags.
    pub validity: Validity,
    /// Centre of brightness (x, y) in pixels.
    pub centre: [f32; 2],
    /// Lit pixels of the target.
    pub lit_pixels: u32,
    /// Pixels of the other body masked out.
    pub masked_pixels: u32,
    /// Run time of the algorithm.
    pub processing_time_us: u32,
}

/// One tracked feature of TM 220,3.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct KltFeature {
    /// Position in the reference image, x (px).
    pub x_ref: f32,
    /// Position in the reference image, y (px).
    pub y_ref: f32,
    /// Position in the image, x (px).
    pub x: f32,
    /// Position in the image, y (px).
    pub y: f32,
    /// Tracking quality (the tracker's residual measure).
    pub quality: f32,
}

/// TM 220,3.
#[derive(Debug, Clone, PartialEq)]
pub struct KltReport {
    /// The processed image.
    pub image_id: u16,
    /// The image the features were tracked from.
    pub reference_image_id: u16,
    /// The validity flags.
    pub validity: Validity,
    /// The tracked features, at most [`MAX_KLT_FEATURES`].
    pub features: Vec<KltFeature>,
    /// Run time of the algorithm.
    pub processing_time_us: u32,
}

/// Where an uplink transfer stands (TM 13,129 `state`, u8).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
#[repr(u8)]
pub enum TransferState {
    /// No transfer in progress under this ID, none remembered, and no image stored with it.
    Unknown = 0,
    /// A transfer is in progress: the next part to send follows `last_part`.
    InProgress = 1,
    /// No transfer in progress, and an image with this ID is in the store.
    Stored = 2,
    /// The last transfer under this ID was dropped (13,16 sent) for `reason`.
    Aborted = 3,
}

impl TransferState {
    /// Every state, in wire order.
    pub const ALL: [Self; 4] = [Self::Unknown, Self::InProgress, Self::Stored, Self::Aborted];

    /// The state's name in `docs/icd.md`.
    pub const fn name(self) -> &'static str {
        match self {
            Self::Unknown => "unknown",
            Self::InProgress => "in progress",
            Self::Stored => "stored",
            Self::Aborted => "aborted",
        }
    }

    /// The state of a wire value, if it is one.
    pub fn from_value(value: u8) -> Option<Self> {
        match value {
            0 => Some(Self::Unknown),
            1 => Some(Self::InProgress),
            2 => Some(Self::Stored),
            3 => Some(Self::Aborted),
            _ => None,
        }
    }
}

/// TM 13,129, the answer to 13,128 (project defines).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct UplinkStatusReport {
    /// The transfer asked about.
    pub transaction_id: u16,
    /// Where it stands.
    pub state: TransferState,
    /// The part sequence number of the last part taken (0 unless in progress).
    pub last_part: u16,
    /// Record bytes received so far (0 unless in progress).
    pub received: u32,
    /// Record bytes the first part declared (0 unless in progress).
    pub declared: u32,
    /// Why the transfer was dropped (only when [`TransferState::Aborted`]; 0 on the wire
    /// otherwise).
    pub reason: Option<FailureCode>,
}

/// TM 15,129, sent after the last packet a retrieval replayed (project defines).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct RetrievalReport {
    /// The packet store ([`crate::ids::PACKET_STORE_ID`]).
    pub store_id: u16,
    /// Packets this retrieval replayed.
    pub replayed: u16,
    /// Packets in the store when the retrieval TC arrived.
    pub stored: u16,
    /// Sequence count of the oldest of them (0 if the store was empty).
    pub oldest: u16,
    /// Sequence count of the newest of them (0 if the store was empty).
    pub newest: u16,
    /// Packets the store has dropped since start (oldest first) to stay within its bounds.
    pub dropped: u32,
}

/// Most features one 220,3 can carry: (65 520 - 12) / 20.
pub const MAX_KLT_FEATURES: usize = (MAX_TM_SOURCE_DATA_LEN - 12) / 20;

/// The source data of every TM the IPU emits.
#[derive(Debug, Clone, PartialEq)]
pub enum TmReport {
    /// 1,1 `request ID`.
    AcceptanceSuccess {
        /// The TC accepted.
        request_id: RequestId,
    },
    /// 1,2 `request ID | failure notice`.
    AcceptanceFailure {
        /// The TC refused.
        request_id: RequestId,
        /// Why.
        notice: FailureNotice,
    },
    /// 1,3 `request ID`.
    StartSuccess {
        /// The TC whose execution started.
        request_id: RequestId,
    },
    /// 1,4 `request ID | failure notice`.
    StartFailure {
        /// The TC whose execution could not start.
        request_id: RequestId,
        /// Why.
        notice: FailureNotice,
    },
    /// 1,7 `request ID`.
    CompletionSuccess {
        /// The TC completed.
        request_id: RequestId,
    },
    /// 1,8 `request ID | failure notice`.
    CompletionFailure {
        /// The TC that failed.
        request_id: RequestId,
        /// Why.
        notice: FailureNotice,
    },
    /// 3,25 structure 1.
    Housekeeping(IpuStatus),
    /// 5,1..5,4 by the event's severity.
    Event(Event),
    /// 13,16 `transaction ID (u16) | reason (u16 failure code)`.
    LargeUplinkAbort {
        /// The dropped transfer.
        transaction_id: u16,
        /// Why it was dropped.
        reason: FailureCode,
    },
    /// 13,129.
    UplinkStatus(UplinkStatusReport),
    /// 15,129.
    Retrieval(RetrievalReport),
    /// 17,2, no data.
    AliveReport,
    /// 20,2 `N (u16) | N x (parameter ID (u16) | value)`.
    ParameterReport(Vec<(ParamId, ParamValue)>),
    /// 220,1.
    Clamb(ClambReport),
    /// 220,2.
    CentreOfBrightness(CobReport),
    /// 220,3.
    Klt(KltReport),
}

const U16: FieldKind = FieldKind::Scalar(ParamType::U16);
const U32: FieldKind = FieldKind::Scalar(ParamType::U32);
const F32: FieldKind = FieldKind::Scalar(ParamType::F32);
const VALIDITY: Field = Field::new(
    "validity",
    FieldKind::Flags(ParamType::U16, &Validity::NAMED_BITS),
);
const PROCESSING_TIME: Field = Field::with_unit("processing_time", U32, "us");
const REQUEST_ID: [Field; 1] = [Field::new("request_id", FieldKind::RequestId)];
const FAILURE_REPORT: [Field; 3] = [
    REQUEST_ID[0],
    Field::new(
        "failure_code",
        FieldKind::Code(ParamType::U16, CodeTable::FailureCode),
    ),
    Field::new("failure_data", FieldKind::Variant(CodeTable::FailureCode)),
];
const EVENT_REPORT: [Field; 2] = [
    Field::new(
        "event_id",
        FieldKind::Code(ParamType::U16, CodeTable::EventId),
    ),
    Field::new("auxiliary_data", FieldKind::Variant(CodeTable::EventId)),
];

fn put_f32s(out: &mut impl ByteSink, values: &[f32]) {
    values.iter().for_each(|v| out.put(&v.to_be_bytes()));
}

impl TmReport {
    /// The message type that carries this report.
    pub fn message_type(&self) -> MessageType {
        match self {
            Self::AcceptanceSuccess { .. } => MessageType::ACCEPTANCE_SUCCESS,
            Self::AcceptanceFailure { .. } => MessageType::ACCEPTANCE_FAILURE,
            Self::StartSuccess { .. } => MessageType::START_SUCCESS,
            Self::StartFailure { .. } => MessageType::START_FAILURE,
            Self::CompletionSuccess { .. } => MessageType::COMPLETION_SUCCESS,
            Self::CompletionFailure { .. } => MessageType::COMPLETION_FAILURE,
            Self::Housekeeping(_) => MessageType::HK_REPORT,
            Self::Event(e) => e.id().severity().message_type(),
            Self::LargeUplinkAbort { .. } => MessageType::LARGE_UPLINK_ABORT,
            Self::UplinkStatus(_) => MessageType::LARGE_UPLINK_STATUS_REPORT,
            Self::Retrieval(_) => MessageType::RETRIEVAL_REPORT,
            Self::AliveReport => MessageType::ARE_YOU_ALIVE_REPORT,
            Self::ParameterReport(_) => MessageType::PARAMETER_REPORT,
            Self::Clamb(_) => MessageType::CLAMB_REPORT,
            Self::CentreOfBrightness(_) => MessageType::COB_REPORT,
            Self::Klt(_) => MessageType::KLT_REPORT,
        }
    }

    /// The layout of the source data of TM `message_type` (ICD section 3), as
    /// [`TmReport::write_source_data`] writes it and [`TmReport::decode`] reads it; empty for a
    /// message type the IPU does not emit.
    pub const fn layout(message_type: MessageType) -> &'static [Field] {
        match message_type {
            MessageType::ACCEPTANCE_SUCCESS
            | MessageType::START_SUCCESS
            | MessageType::COMPLETION_SUCCESS => &REQUEST_ID,
            MessageType::ACCEPTANCE_FAILURE
            | MessageType::START_FAILURE
            | MessageType::COMPLETION_FAILURE => &FAILURE_REPORT,
            MessageType::HK_REPORT => {
                &const {
                    [
                        Field::new(
                            "structure_id",
                            FieldKind::Code(ParamType::U16, CodeTable::HkStructure),
                        ),
                        Field::new("structure", FieldKind::Variant(CodeTable::HkStructure)),
                    ]
                }
            }
            MessageType::EVENT_INFO
            | MessageType::EVENT_LOW
            | MessageType::EVENT_MEDIUM
            | MessageType::EVENT_HIGH => &EVENT_REPORT,
            MessageType::LARGE_UPLINK_ABORT => {
                &const {
                    [
                        Field::new("transaction_id", U16),
                        Field::new(
                            "reason",
                            FieldKind::Code(ParamType::U16, CodeTable::FailureCode),
                        ),
                    ]
                }
            }
            MessageType::LARGE_UPLINK_STATUS_REPORT => {
                &const {
                    [
                        Field::new("transaction_id", U16),
                        Field::new(
                            "state",
                            FieldKind::Code(ParamType::U8, CodeTable::TransferState),
                        ),
                        Field::new("last_part", U16),
                        Field::with_unit("received", U32, "octets"),
                        Field::with_unit("declared", U32, "octets"),
                        Field::new(
                            "reason",
                            FieldKind::Code(ParamType::U16, CodeTable::FailureCode),
                        ),
                    ]
                }
            }
            MessageType::RETRIEVAL_REPORT => {
                &const {
                    [
                        Field::new(
                            "store_id",
                            FieldKind::Code(ParamType::U16, CodeTable::PacketStore),
                        ),
                        Field::new("replayed", U16),
                        Field::new("stored", U16),
                        Field::new("oldest", U16),
                        Field::new("newest", U16),
                        Field::new("dropped", U32),
                    ]
                }
            }
            MessageType::PARAMETER_REPORT => &PARAMETER_VALUES,
            MessageType::CLAMB_REPORT => {
                &const {
                    [
                        Field::new("image_id", U16),
                        VALIDITY,
                        Field::with_unit("centre_x", F32, "px"),
                        Field::with_unit("centre_y", F32, "px"),
                        Field::with_unit("radius", F32, "px"),
                        Field::with_unit("coarse_radius", F32, "px"),
                        Field::with_unit("apparent_range", F32, "m"),
                        Field::new("peak_correlation", F32),
                        PROCESSING_TIME,
                        Field::with_unit("centre_sigma_x", F32, "px"),
                        Field::with_unit("centre_sigma_y", F32, "px"),
                        Field::with_unit("range_sigma", F32, "m"),
                        Field::with_unit("limb_rms", F32, "px"),
                        Field::new("limb_coverage", F32),
                    ]
                }
            }
            MessageType::COB_REPORT => {
                &const {
                    [
                        Field::new("image_id", U16),
                        VALIDITY,
                        Field::with_unit("centre_x", F32, "px"),
                        Field::with_unit("centre_y", F32, "px"),
                        Field::with_unit("lit_pixel_count", U32, "px"),
                        Field::with_unit("masked_pixel_count", U32, "px"),
                        PROCESSING_TIME,
                    ]
                }
            }
            MessageType::KLT_REPORT => {
                &const {
                    [
                        Field::new("image_id", U16),
                        Field::new("reference_image_id", U16),
                        VALIDITY,
                        Field::new(
                            "features",
                            FieldKind::List {
                                count: "feature_count",
                                fields: &const {
                                    [
                                        Field::with_unit("x_ref", F32, "px"),
                                        Field::with_unit("y_ref", F32, "px"),
                                        Field::with_unit("x", F32, "px"),
                                        Field::with_unit("y", F32, "px"),
                                        Field::new("quality", F32),
                                    ]
                                },
                            },
                        ),
                        PROCESSING_TIME,
                    ]
                }
            }
            // 17,2 carries no data; so does any type the IPU does not emit.
            _ => &[],
        }
    }

    /// Appends the source data field.
    pub fn write_source_data(&self, out: &mut impl ByteSink) {
        match self {
            Self::AcceptanceSuccess { request_id }
            | Self::StartSuccess { request_id }
            | Self::CompletionSuccess { request_id } => out.put(&request_id.0),
            Self::AcceptanceFailure { request_id, notice }
            | Self::StartFailure { request_id, notice }
            | Self::CompletionFailure { request_id, notice } => {
                out.put(&request_id.0);
                notice.write(out);
            }
            Self::Housekeeping(status) => status.write(out),
            Self::Event(event) => event.write(out),
            Self::LargeUplinkAbort {
                transaction_id,
                reason,
            } => out.put_u16s(&[*transaction_id, reason.value()]),
            Self::UplinkStatus(u) => {
                out.put_u16s(&[u.transaction_id]);
                out.put(&[u.state as u8]);
                out.put_u16s(&[u.last_part]);
                out.put(&u.received.to_be_bytes());
                out.put(&u.declared.to_be_bytes());
                out.put_u16s(&[u.reason.map_or(0, FailureCode::value)]);
            }
            Self::Retrieval(r) => {
                out.put_u16s(&[r.store_id, r.replayed, r.stored, r.oldest, r.newest]);
                out.put(&r.dropped.to_be_bytes());
            }
            Self::AliveReport => {}
            Self::ParameterReport(values) => {
                out.put_u16s(&[values.len() as u16]);
                for (id, value) in values {
                    out.put_u16s(&[id.value()]);
                    value.write(out);
                }
            }
            Self::Clamb(c) => {
                out.put_u16s(&[c.image_id, c.validity.bits()]);
                put_f32s(
                    out,
                    &[
                        c.centre[0],
                        c.centre[1],
                        c.radius,
                        c.coarse_radius,
                        c.apparent_range_m,
                        c.peak_correlation,
                    ],
                );
                out.put(&c.processing_time_us.to_be_bytes());
                put_f32s(
                    out,
                    &[
                        c.centre_sigma[0],
                        c.centre_sigma[1],
                        c.range_sigma_m,
                        c.limb_rms_px,
                        c.limb_coverage,
                    ],
                );
            }
            Self::CentreOfBrightness(c) => {
                out.put_u16s(&[c.image_id, c.validity.bits()]);
                put_f32s(out, &c.centre);
                for v in [c.lit_pixels, c.masked_pixels, c.processing_time_us] {
                    out.put(&v.to_be_bytes());
                }
            }
            Self::Klt(k) => {
                out.put_u16s(&[
                    k.image_id,
                    k.reference_image_id,
                    k.validity.bits(),
                    k.features.len() as u16,
                ]);
                for f in &k.features {
                    put_f32s(out, &[f.x_ref, f.y_ref, f.x, f.y, f.quality]);
                }
                out.put(&k.processing_time_us.to_be_bytes());
            }
        }
    }

    /// Decodes the source data of a TM of type `message_type`, which must occupy all of `data`.
    pub fn decode(message_type: MessageType, data: &[u8]) -> Result<Self, TmDecodeError> {
        let mut r = Reader::new(data);
        let r = &mut r;
        let request_id =
            |r: &mut Reader<'_>| -> Result<RequestId, ShortRead> { Ok(RequestId(r.array()?)) };
        let report = match message_type {
            MessageType::ACCEPTANCE_SUCCESS => Self::AcceptanceSuccess {
                request_id: request_id(r)?,
            },
            MessageType::START_SUCCESS => Self::StartSuccess {
                request_id: request_id(r)?,
            },
            MessageType::COMPLETION_SUCCESS => Self::CompletionSuccess {
                request_id: request_id(r)?,
            },
            MessageType::ACCEPTANCE_FAILURE
            | MessageType::START_FAILURE
            | MessageType::COMPLETION_FAILURE => {
                let request_id = request_id(r)?;
                let notice = FailureNotice::decode(r.rest())?;
                match message_type.subtype {
                    2 => Self::AcceptanceFailure { request_id, notice },
                    4 => Self::StartFailure { request_id, notice },
                    _ => Self::CompletionFailure { request_id, notice },
                }
            }
            MessageType::HK_REPORT => Self::Housekeeping(IpuStatus::decode(r.rest())?),
            MessageType::EVENT_INFO
            | MessageType::EVENT_LOW
            | MessageType::EVENT_MEDIUM
            | MessageType::EVENT_HIGH => {
                let event = Event::decode(r.rest())?;
                if event.id().severity().message_type() != message_type {
                    return Err(TmDecodeError::WrongSeverity(event.id()));
                }
                Self::Event(event)
            }
            MessageType::LARGE_UPLINK_ABORT => {
                let transaction_id = r.u16()?;
                let raw = r.u16()?;
                Self::LargeUplinkAbort {
                    transaction_id,
                    reason: FailureCode::from_value(raw).ok_or(TmDecodeError::UnknownCode(raw))?,
                }
            }
            MessageType::LARGE_UPLINK_STATUS_REPORT => {
                let transaction_id = r.u16()?;
                let raw_state = r.u8()?;
                let state = TransferState::from_value(raw_state)
                    .ok_or(TmDecodeError::InvalidState(raw_state))?;
                let last_part = r.u16()?;
                let received = r.u32()?;
                let declared = r.u32()?;
                let raw = r.u16()?;
                let reason = match raw {
                    0 => None,
                    raw => {
                        Some(FailureCode::from_value(raw).ok_or(TmDecodeError::UnknownCode(raw))?)
                    }
                };
                Self::UplinkStatus(UplinkStatusReport {
                    transaction_id,
                    state,
                    last_part,
                    received,
                    declared,
                    reason,
                })
            }
            MessageType::RETRIEVAL_REPORT => Self::Retrieval(RetrievalReport {
                store_id: r.u16()?,
                replayed: r.u16()?,
                stored: r.u16()?,
                oldest: r.u16()?,
                newest: r.u16()?,
                dropped: r.u32()?,
            }),
            MessageType::ARE_YOU_ALIVE_REPORT => Self::AliveReport,
            MessageType::PARAMETER_REPORT => {
                let n = r.u16()?;
                let mut values = Vec::with_capacity(usize::from(n).min(r.remaining() / 3));
                for _ in 0..n {
                    let raw = r.u16()?;
                    let id =
                        ParamId::from_value(raw).ok_or(TmDecodeError::UnknownParameter(raw))?;
                    let value = ParamValue::read(id.definition().param_type, r)?
                        .ok_or(TmDecodeError::InvalidBool)?;
                    values.push((id, value));
                }
                Self::ParameterReport(values)
            }
            MessageType::CLAMB_REPORT => {
                let (image_id, validity) = (r.u16()?, Validity::from_bits_retain(r.u16()?));
                let centre = [r.f32()?, r.f32()?];
                let [radius, coarse_radius, apparent_range_m, peak_correlation] =
                    [r.f32()?, r.f32()?, r.f32()?, r.f32()?];
                let processing_time_us = r.u32()?;
                // Revision 1.0 ends here (32 bytes); revision 1.1 adds the quality fields.
                let quality = if r.remaining() == 0 {
                    ClambReport::NO_QUALITY
                } else {
                    [r.f32()?, r.f32()?, r.f32()?, r.f32()?, r.f32()?]
                };
                Self::Clamb(ClambReport {
                    image_id,
                    validity,
                    centre,
                    radius,
                    coarse_radius,
                    apparent_range_m,
                    peak_correlation,
                    processing_time_us,
                    centre_sigma: [quality[0], quality[1]],
                    range_sigma_m: quality[2],
                    limb_rms_px: quality[3],
                    limb_coverage: quality[4],
                })
            }
            MessageType::COB_REPORT => Self::CentreOfBrightness(CobReport {
                image_id: r.u16()?,
                validity: Validity::from_bits_retain(r.u16()?),
                centre: [r.f32()?, r.f32()?],
                lit_pixels: r.u32()?,
                masked_pixels: r.u32()?,
                processing_time_us: r.u32()?,
            }),
            MessageType::KLT_REPORT => {
                let image_id = r.u16()?;
                let reference_image_id = r.u16()?;
                let validity = Validity::from_bits_retain(r.u16()?);
                let n = r.u16()?;
                let mut features = Vec::with_capacity(usize::from(n).min(r.remaining() / 20));
                for _ in 0..n {
                    features.push(KltFeature {
                        x_ref: r.f32()?,
                        y_ref: r.f32()?,
                        x: r.f32()?,
                        y: r.f32()?,
                        quality: r.f32()?,
                    });
                }
                Self::Klt(KltReport {
                    image_id,
                    reference_image_id,
                    validity,
                    features,
                    processing_time_us: r.u32()?,
                })
            }
            other => return Err(TmDecodeError::UnknownMessageType(other)),
        };
        match r.remaining() {
            0 => Ok(report),
            n => Err(TmDecodeError::Trailing(n)),
        }
    }
}

/// A TM report with its destination ID (the source ID of the TC answered, 0 if unsolicited).
#[derive(Debug, Clone, PartialEq)]
pub struct TmMessage {
    /// The destination ID of the TM secondary header.
    pub destination_id: u16,
    /// The source data.
    pub report: TmReport,
}

impl TmMessage {
    /// Unsolicited TM (HK, events): destination 0.
    pub fn unsolicited(report: TmReport) -> Self {
        Self {
            destination_id: 0,
            report,
        }
    }

    /// Builds the packet into `buf` and returns its length. The counters advance only on success.
    pub fn write(
        &self,
        counters: &TmCounters,
        time: CucTime,
        buf: &mut [u8],
    ) -> Result<usize, BuildError> {
        let header_len = PRIMARY_HEADER_LEN + TM_SECONDARY_HEADER_LEN;
        let available = buf.len();
        let data_len = {
            let mut sink = SliceSink::new(buf.get_mut(header_len..).unwrap_or(&mut []));
            self.report.write_source_data(&mut sink);
            sink.len()
        };
        let len = MIN_TM_LEN + data_len;
        if len > MAX_PACKET_LEN {
            return Err(BuildError::Oversize { len });
        }
        if len > available {
            return Err(BuildError::BufferTooSmall { len, available });
        }
        let message_type = self.report.message_type();
        let (sequence_count, counter) = counters.next(message_type);
        write_primary_header(buf, PacketType::Telemetry, APID_IPU, sequence_count, len);
        buf[6] = 0x20; // PUS version 2, time reference status 0
        buf[7] = message_type.service;
        buf[8] = message_type.subtype;
        buf[9..11].copy_from_slice(&counter.to_be_bytes());
        buf[11..13].copy_from_slice(&self.destination_id.to_be_bytes());
        buf[13..20].copy_from_slice(&time.with_p_field());
        seal_crc(&mut buf[..len]);
        Ok(len)
    }

    /// Builds the packet into a new `Vec`.
    pub fn to_vec(&self, counters: &TmCounters, time: CucTime) -> Result<Vec<u8>, BuildError> {
        let mut data = Vec::new();
        self.report.write_source_data(&mut data);
        let mut buf = vec![0u8; (MIN_TM_LEN + data.len()).min(MAX_PACKET_LEN)];
        let len = self.write(counters, time, &mut buf)?;
        buf.truncate(len);
        Ok(buf)
    }
}

/// The TM sequence count (14 bits, wrapping) and the message type counters (u16 per service
/// type and subtype, wrapping), shared by every TM source of the IPU. Thread-safe.
#[derive(Debug, Default)]
pub struct TmCounters {
    inner: Mutex<CounterState>,
}

#[derive(Debug, Default)]
struct CounterState {
    sequence_count: u16,
    per_type: HashMap<MessageType, u16>,
}

impl TmCounters {
    /// Both counts at 0.
    pub fn new() -> Self {
        Self::default()
    }

    /// Starts the sequence count at `first` (masked to 14 bits); for tests and restarts.
    pub fn starting_at(first: u16) -> Self {
        let c = Self::default();
        c.lock().sequence_count = first & MAX_SEQUENCE_COUNT;
        c
    }

    fn lock(&self) -> std::sync::MutexGuard<'_, CounterState> {
        // The state is two integers updated together; a panic elsewhere cannot leave it torn.
        self.inner.lock().unwrap_or_else(|e| e.into_inner())
    }

    /// Takes the next (sequence count, message type counter) for one TM of `message_type`.
    pub fn next(&self, message_type: MessageType) -> (u16, u16) {
        let mut s = self.lock();
        let seq = s.sequence_count;
        s.sequence_count = (seq + 1) & MAX_SEQUENCE_COUNT;
        let c = s.per_type.entry(message_type).or_insert(0);
        let counter = *c;
        *c = c.wrapping_add(1);
        (seq, counter)
    }
}

/// The header facts of a TM.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct TmHeader {
    /// The APID (the IPU's, for TM the IPU sent).
    pub apid: u16,
    /// The 14-bit packet sequence count.
    pub sequence_count: u16,
    /// Service type and subtype.
    pub message_type: MessageType,
    /// The message type counter.
    pub message_counter: u16,
    /// The destination ID (the source ID of the TC answered, 0 if unsolicited).
    pub destination_id: u16,
    /// The time stamp.
    pub time: CucTime,
}

/// A checked, decoded TM.
#[derive(Debug, Clone, PartialEq)]
pub struct ParsedTm {
    /// The header facts.
    pub header: TmHeader,
    /// The decoded source data.
    pub report: TmReport,
}

/// Why TM bytes were refused.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[non_exhaustive]
pub enum TmDecodeError {
    /// Shorter than the headers and CRC, or longer than the maximum packet.
    #[error("packet of {len} bytes is not between {MIN_TM_LEN} and {MAX_PACKET_LEN} bytes")]
    BadLength {
        /// The length received.
        len: usize,
    },
    /// Version, type, secondary header flag, PUS version or time P-field is wrong.
    #[error("not a PUS-C TM header: {0}")]
    InvalidHeader(&'static str),
    /// The length field disagrees with the bytes.
    #[error("length field declares {declared} bytes, {actual} received")]
    LengthMismatch {
        /// The length the length field declares.
        declared: usize,
        /// The length received.
        actual: usize,
    },
    /// The packet error control does not check.
    #[error("CRC 0x{received:04X} received, 0x{computed:04X} computed")]
    Crc {
        /// The packet's CRC field.
        received: u16,
        /// The CRC of what arrived.
        computed: u16,
    },
    /// The message type is not one the IPU emits.
    #[error("message type {0} is not emitted by the IPU")]
    UnknownMessageType(MessageType),
    /// The source data is shorter than its layout.
    #[error("source data: {0}")]
    Short(#[from] ShortRead),
    /// The failure notice of a 1,2 / 1,4 / 1,8 is malformed.
    #[error("failure notice: {0}")]
    Notice(#[from] NoticeDecodeError),
    /// The HK structure is malformed.
    #[error("housekeeping: {0}")]
    Housekeeping(#[from] HkDecodeError),
    /// The event report is malformed.
    #[error("event: {0}")]
    Event(#[from] EventDecodeError),
    /// The event came in the subtype of another severity than its own.
    #[error("event {0:?} sent with the wrong severity subtype")]
    WrongSeverity(EventId),
    /// The 13,16 or 13,129 reason is not a failure code.
    #[error("unknown failure code 0x{0:04X}")]
    UnknownCode(u16),
    /// The 13,129 state is not one the ICD defines.
    #[error("unknown transfer state {0}")]
    InvalidState(u8),
    /// The 20,2 names a parameter not in the table.
    #[error("unknown parameter 0x{0:04X}")]
    UnknownParameter(u16),
    /// A 20,2 `bool` value is neither 0 nor 1.
    #[error("boolean octet is neither 0 nor 1")]
    InvalidBool,
    /// Bytes follow the source data.
    #[error("{0} trailing byte(s)")]
    Trailing(usize),
}

/// Checks and decodes one complete TM packet (exactly `bytes`).
pub fn parse_tm(bytes: &[u8]) -> Result<ParsedTm, TmDecodeError> {
    if bytes.len() < MIN_TM_LEN || bytes.len() > MAX_PACKET_LEN {
        return Err(TmDecodeError::BadLength { len: bytes.len() });
    }
    let mut r = Reader::new(bytes);
    let ph = PrimaryHeader::parse(r.array()?);
    if ph.version != 0 || ph.packet_type != PacketType::Telemetry || !ph.secondary_header {
        return Err(TmDecodeError::InvalidHeader(
            "not a version-0 TM with secondary header",
        ));
    }
    if ph.packet_len() != bytes.len() {
        return Err(TmDecodeError::LengthMismatch {
            declared: ph.packet_len(),
            actual: bytes.len(),
        });
    }
    let crc_at = bytes.len() - CRC_LEN;
    let received = u16::from_be_bytes([bytes[crc_at], bytes[crc_at + 1]]);
    let computed = crc16(&bytes[..crc_at]);
    if received != computed {
        return Err(TmDecodeError::Crc { received, computed });
    }
    if r.u8()? >> 4 != 2 {
        return Err(TmDecodeError::InvalidHeader("PUS version is not 2"));
    }
    let message_type = MessageType::new(r.u8()?, r.u8()?);
    let message_counter = r.u16()?;
    let destination_id = r.u16()?;
    if r.u8()? != CUC_P_FIELD {
        return Err(TmDecodeError::InvalidHeader("time P-field is not 0x1E"));
    }
    let time = CucTime::from_t_field(r.array()?);
    let report = TmReport::decode(message_type, &bytes[r.offset()..crc_at])?;
    Ok(ParsedTm {
        header: TmHeader {
            apid: ph.apid,
            sequence_count: ph.sequence_count,
            message_type,
            message_counter,
            destination_id,
            time,
        },
        report,
    })
}
