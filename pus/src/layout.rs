//! Machine-readable packet layouts (ICD sections 3.2 to 3.9): the fields of the source data of
//! every TM the IPU emits and of the application data of every TC it accepts, in wire order, with
//! their names, wire types, units and code tables. Each layout is declared next to the creator and
//! reader it describes ([`crate::tm::TmReport::layout`], [`crate::tc::app_data_layout`],
//! [`crate::failure::failure_data_layout`], [`crate::events::auxiliary_data_layout`],
//! [`crate::hk::HK_FIELDS`]); the ground segment's mission database (`ipu xtce`) is generated
//! from them, and the tests of this module check every layout against those creators and readers,
//! field by field.

use crate::events::FramingReason;
use crate::failure::{BusyResource, failure_data_layout};
use crate::hk::{HK_FIELDS, Link, Mode};
use crate::ids::{
    Algorithm, AlgorithmReason, EventId, FailureCode, FunctionId, HK_STRUCTURE_IPU_STATUS,
    PACKET_STORE_ID, Target,
};
use crate::params::{PARAMETER_TABLE, ParamType};
use crate::tm::TransferState;

/// One field of a layout.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Field {
    /// Its name (snake case, unique within its layout).
    pub name: &'static str,
    /// What it holds and how it is encoded.
    pub kind: FieldKind,
    /// Unit, `-` for none.
    pub unit: &'static str,
}

impl Field {
    /// A field without a unit.
    pub const fn new(name: &'static str, kind: FieldKind) -> Self {
        Self {
            name,
            kind,
            unit: "-",
        }
    }

    /// A field with a unit.
    pub const fn with_unit(name: &'static str, kind: FieldKind, unit: &'static str) -> Self {
        Self { name, kind, unit }
    }
}

/// How a field is encoded (all multi-octet values big-endian).
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum FieldKind {
    /// A number of one of the scalar wire types.
    Scalar(ParamType),
    /// A code of one of the ICD's code tables, in the integer wire type given.
    Code(ParamType, CodeTable),
    /// A bit set in the integer wire type given; the named bits (bits not listed are 0).
    Flags(ParamType, &'static [(u16, &'static str)]),
    /// The request ID of ST[1]: the 4 first octets of the TC answered (packet version, type,
    /// secondary header flag, APID (11 bits), sequence flags, sequence count (14 bits)).
    RequestId,
    /// Octets up to the end of the data (at least one).
    Bytes,
    /// `count (u16) | count x fields`.
    List {
        /// The name of the count field.
        count: &'static str,
        /// The fields of one element.
        fields: &'static [Field],
    },
    /// A parameter value, in the type of the parameter the preceding [`CodeTable::Parameter`]
    /// field names.
    ParameterValue,
    /// The fields that follow depend on the value of the preceding field of this code table
    /// ([`CodeTable::variant`]); they take the rest of the data.
    Variant(CodeTable),
}

impl FieldKind {
    /// The wire type name used in `docs/icd.md` (`u8`, `u16`, `u32`, `f32`, `bool`), for the
    /// fields that have one.
    pub const fn type_name(self) -> Option<&'static str> {
        match self {
            Self::Scalar(t) | Self::Code(t, _) | Self::Flags(t, _) => Some(t.name()),
            _ => None,
        }
    }
}

/// The ICD's code tables a field can take its values from.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum CodeTable {
    /// [`FailureCode`]; its variants are the failure data.
    FailureCode,
    /// [`AlgorithmReason`] (failure data of 0x0020).
    AlgorithmReason,
    /// [`EventId`]; its variants are the auxiliary data.
    EventId,
    /// [`FunctionId`]; its variants are the function arguments.
    FunctionId,
    /// Parameter IDs of [`PARAMETER_TABLE`].
    Parameter,
    /// Housekeeping structure IDs; the variant of ID 1 is the IPU status structure.
    HkStructure,
    /// [`Link`].
    Link,
    /// [`Mode`].
    Mode,
    /// [`Algorithm`].
    Algorithm,
    /// [`Target`].
    Target,
    /// [`FramingReason`].
    FramingReason,
    /// [`BusyResource`].
    BusyResource,
    /// Packet store IDs (ST[15]): the one TM store.
    PacketStore,
    /// [`TransferState`] (TM 13,129).
    TransferState,
}

impl CodeTable {
    /// Every code of the table with its name in `docs/icd.md`, in declaration order.
    pub fn codes(self) -> Vec<(u32, &'static str)> {
        match self {
            Self::FailureCode => FailureCode::ALL
                .iter()
                .map(|c| (u32::from(c.value()), c.name()))
                .collect(),
            Self::AlgorithmReason => AlgorithmReason::ALL
                .iter()
                .map(|r| (u32::from(r.value()), r.name()))
                .collect(),
            Self::EventId => EventId::ALL
                .iter()
                .map(|e| (u32::from(e.value()), e.name()))
                .collect(),
            Self::FunctionId => FunctionId::ALL
                .iter()
                .map(|f| (u32::from(f.value()), f.name()))
                .collect(),
            Self::Parameter => PARAMETER_TABLE
                .iter()
                .map(|d| (u32::from(d.id.value()), d.name))
                .collect(),
            Self::HkStructure => vec![(u32::from(HK_STRUCTURE_IPU_STATUS), "IPU status")],
            Self::Link => Link::ALL.iter().map(|l| (*l as u32, l.name())).collect(),
            Self::Mode => Mode::ALL.iter().map(|m| (*m as u32, m.name())).collect(),
            Self::Algorithm => Algorithm::ALL
                .iter()
                .map(|a| (*a as u32, a.name()))
                .collect(),
            Self::Target => Target::ALL.iter().map(|t| (*t as u32, t.name())).collect(),
            Self::FramingReason => FramingReason::ALL
                .iter()
                .map(|r| (*r as u32, r.name()))
                .collect(),
            Self::BusyResource => BusyResource::ALL
                .iter()
                .map(|r| (*r as u32, r.name()))
                .collect(),
            Self::PacketStore => vec![(u32::from(PACKET_STORE_ID), "TM store")],
            Self::TransferState => TransferState::ALL
                .iter()
                .map(|t| (*t as u32, t.name()))
                .collect(),
        }
    }

    /// The fields that follow a field of this table holding `value`, for the tables that select
    /// a layout ([`FieldKind::Variant`]); `None` for other tables and for unknown values.
    pub fn variant(self, value: u32) -> Option<&'static [Field]> {
        let value = u16::try_from(value).ok()?;
        match self {
            Self::FailureCode => FailureCode::from_value(value).map(failure_data_layout),
            Self::EventId => EventId::from_value(value).map(crate::events::auxiliary_data_layout),
            Self::FunctionId => {
                FunctionId::from_value(value).map(crate::tc::function_arguments_layout)
            }
            Self::HkStructure => (value == HK_STRUCTURE_IPU_STATUS).then_some(&HK_FIELDS[..]),
            _ => None,
        }
    }
}

/// `N (u16) | N x (parameter ID (u16) | value)`: the data of 20,2 and of 20,3, each value in the
/// type of the parameter before it.
pub const PARAMETER_VALUES: [Field; 1] = [Field::new(
    "parameters",
    FieldKind::List {
        count: "parameter_count",
        fields: &const {
            [
                Field::new(
                    "parameter_id",
                    FieldKind::Code(ParamType::U16, CodeTable::Parameter),
                ),
                Field::new("value", FieldKind::ParameterValue),
            ]
        },
    },
)];

/// Octets of a fixed-size field (`None` for lists, variants and octet strings).
pub fn fixed_len(kind: FieldKind) -> Option<usize> {
    match kind {
        FieldKind::Scalar(t) | FieldKind::Code(t, _) | FieldKind::Flags(t, _) => Some(t.wire_len()),
        FieldKind::RequestId => Some(4),
        _ => None,
    }
}

#[cfg(test)]
mod tests {
    //! Every layout against the creators and readers of this crate. For each layout (and each
    //! variant of a variant field, and lists of 0 and 2 elements), [`write_sample`] writes data
    //! from the layout alone, every field with its own value. The typed reader must read exactly
    //! those bytes and the typed creator must write them back unchanged; then each field in turn
    //! gets another value, and the reader must see a different message, and the creator write
    //! exactly the new value at that field's place. The 220,x, 3,25 and process-image layouts are
    //! also checked by name against the typed fields.

    use super::*;
    use crate::failure::FailureNotice;
    use crate::ids::MessageType;
    use crate::tc::{Telecommand, app_data_layout, parse_app_data};
    use crate::tm::TmReport;

    /// One leaf written by [`write_sample`]: where it is and how to give it another value.
    #[derive(Debug, Clone)]
    struct Leaf {
        name: &'static str,
        at: usize,
        len: usize,
        /// Another valid encoding of the field, if it has one.
        other: Option<Vec<u8>>,
    }

    fn scalar(t: ParamType, n: u64) -> Vec<u8> {
        match t {
            ParamType::Bool => vec![(n % 2) as u8],
            ParamType::U8 => vec![n as u8],
            ParamType::U16 => (n as u16).to_be_bytes().to_vec(),
            ParamType::U32 => (n as u32).to_be_bytes().to_vec(),
            ParamType::F32 => (n as f32 * 0.25 + 0.5).to_be_bytes().to_vec(),
        }
    }

    /// The data of `fields`, each field its own value (seeded by its position), the variant of
    /// each variant field taken from `choices` (one code per variant field, in order), and lists
    /// of `list_len` elements.
    fn write_sample(
        fields: &[Field],
        choices: &mut std::slice::Iter<'_, u32>,
        list_len: u16,
        out: &mut Vec<u8>,
        leaves: &mut Vec<Leaf>,
    ) {
        let mut last_code: Option<(CodeTable, u32)> = None;
        for field in fields {
            let seed = out.len() as u64 + 3;
            let at = out.len();
            let mut push = |bytes: Vec<u8>, other: Option<Vec<u8>>, leaves: &mut Vec<Leaf>| {
                leaves.push(Leaf {
                    name: field.name,
                    at,
                    len: bytes.len(),
                    other,
                });
                out.extend(bytes);
            };
            match field.kind {
                FieldKind::Scalar(ParamType::Bool) => push(vec![1], Some(vec![0]), leaves),
                FieldKind::Scalar(t) => push(scalar(t, seed), Some(scalar(t, seed + 1)), leaves),
                FieldKind::Flags(t, _) => push(scalar(t, seed), Some(scalar(t, seed ^ 1)), leaves),
                FieldKind::RequestId => push(vec![0x18, 0x65, 0xC0, seed as u8], None, leaves),
                FieldKind::Bytes => push(vec![7, 8, 9], Some(vec![7, 9, 9]), leaves),
                FieldKind::Code(t, table) => {
                    let codes = table.codes();
                    let value = if table.variant(codes[0].0).is_some() {
                        *choices.next().expect("a choice per variant field")
                    } else {
                        codes[seed as usize % codes.len()].0
                    };
                    // Another code of the table; for a parameter ID, one of the same type, so
                    // that a value following it still reads.
                    let same_type = |code: u32| match table {
                        CodeTable::Parameter => {
                            let ty = |c: u32| {
                                PARAMETER_TABLE
                                    .iter()
                                    .find(|d| u32::from(d.id.value()) == c)
                                    .map(|d| d.param_type)
                            };
                            ty(code) == ty(value)
                        }
                        _ => true,
                    };
                    let other = codes
                        .iter()
                        .map(|c| c.0)
                        .find(|&c| c != value && same_type(c))
                        .filter(|_| table.variant(value).is_none())
                        .map(|c| scalar(t, u64::from(c)));
                    last_code = Some((table, value));
                    push(scalar(t, u64::from(value)), other, leaves);
                }
                FieldKind::ParameterValue => {
                    let Some((CodeTable::Parameter, id)) = last_code else {
                        panic!("{}: a parameter value follows a parameter ID", field.name);
                    };
                    let def = PARAMETER_TABLE
                        .iter()
                        .find(|d| u32::from(d.id.value()) == id)
                        .unwrap();
                    let encode = |v: f64| match def.param_type {
                        ParamType::F32 => (v as f32).to_be_bytes().to_vec(),
                        t => scalar(t, v as u64),
                    };
                    push(encode(def.min), Some(encode(def.max)), leaves);
                }
                FieldKind::List { fields, .. } => {
                    out.extend(list_len.to_be_bytes());
                    for _ in 0..list_len {
                        write_sample(fields, choices, list_len, out, leaves);
                    }
                }
                FieldKind::Variant(table) => {
                    let (t, value) = last_code.expect("a variant follows its code field");
                    assert_eq!(t, table, "{}", field.name);
                    let variant = table.variant(value).unwrap();
                    write_sample(variant, choices, list_len, out, leaves);
                }
            }
        }
    }

    /// Every combination of variant choices `fields` can take (one code per variant field).
    fn choice_sets(fields: &[Field], list_len: u16) -> Vec<Vec<u32>> {
        let mut sets: Vec<Vec<u32>> = vec![Vec::new()];
        for field in fields {
            let nested: Vec<Vec<u32>> = match field.kind {
                FieldKind::Code(_, table) if table.variant(table.codes()[0].0).is_some() => table
                    .codes()
                    .iter()
                    .flat_map(|&(value, _)| {
                        let variant = table.variant(value).unwrap();
                        choice_sets(variant, list_len)
                            .into_iter()
                            .map(move |mut rest| {
                                rest.insert(0, value);
                                rest
                            })
                    })
                    .collect(),
                FieldKind::List { fields, .. } => {
                    let one = choice_sets(fields, list_len);
                    // Lists of parameters: every element the same parameter.
                    one.into_iter()
                        .map(|c| c.repeat(usize::from(list_len)))
                        .collect()
                }
                _ => continue,
            };
            sets = sets
                .into_iter()
                .flat_map(|s| {
                    nested.iter().map(move |n: &Vec<u32>| {
                        let mut s = s.clone();
                        s.extend(n);
                        s
                    })
                })
                .collect();
        }
        sets
    }

    /// Every sample of `fields` (each variant, lists of 0 and 2 elements) with its leaves.
    fn samples(fields: &[Field]) -> Vec<(Vec<u8>, Vec<Leaf>)> {
        let mut out = Vec::new();
        for list_len in [0, 2] {
            for choices in choice_sets(fields, list_len) {
                let (mut bytes, mut leaves) = (Vec::new(), Vec::new());
                write_sample(
                    fields,
                    &mut choices.iter(),
                    list_len,
                    &mut bytes,
                    &mut leaves,
                );
                out.push((bytes, leaves));
            }
        }
        out.dedup_by(|a, b| a.0 == b.0);
        out
    }

    /// Checks `layout` against a reader and a creator, as the module documentation says. The
    /// fields named in `fixed` get the value given (the reader checks more than the layout says:
    /// a unit sun vector, a reference image for KLT only) and keep it; only the samples `keep`
    /// selects are checked (an event of the type's severity, a non-empty list where the ICD
    /// asks for one).
    fn check<T: PartialEq + std::fmt::Debug>(
        what: &str,
        layout: &[Field],
        fixed: &[(&str, &[u8])],
        keep: impl Fn(&[u8]) -> bool,
        read: impl Fn(&[u8]) -> Option<T>,
        write: impl Fn(&T) -> Vec<u8>,
    ) {
        for (mut bytes, leaves) in samples(layout) {
            if !keep(&bytes) {
                continue;
            }
            for leaf in &leaves {
                if let Some((_, value)) = fixed.iter().find(|(name, _)| *name == leaf.name) {
                    bytes[leaf.at..leaf.at + leaf.len].copy_from_slice(value);
                }
            }
            let decoded = read(&bytes)
                .unwrap_or_else(|| panic!("{what}: the reader refuses the layout's {bytes:02X?}"));
            assert_eq!(write(&decoded), bytes, "{what}: the creator writes it back");
            for leaf in &leaves {
                let Some(other) = &leaf.other else { continue };
                if fixed.iter().any(|(name, _)| *name == leaf.name) {
                    continue;
                }
                let mut changed = bytes.clone();
                changed[leaf.at..leaf.at + leaf.len].copy_from_slice(other);
                let again = read(&changed).unwrap_or_else(|| {
                    panic!("{what}: reader refuses another value of {}", leaf.name)
                });
                assert_ne!(again, decoded, "{what}: the reader ignores {}", leaf.name);
                assert_eq!(write(&again), changed, "{what}: {} moved", leaf.name);
            }
        }
    }

    #[test]
    fn every_tm_layout_matches_its_creator_and_reader() {
        for mt in MessageType::TELEMETRY {
            let layout = TmReport::layout(mt);
            check(
                &mt.to_string(),
                layout,
                &[],
                |b| match b {
                    [hi, lo, ..] if mt.service == 5 => {
                        EventId::from_value(u16::from_be_bytes([*hi, *lo]))
                            .is_some_and(|id| id.severity().message_type() == mt)
                    }
                    _ => true,
                },
                |b| TmReport::decode(mt, b).ok(),
                |r| {
                    let mut out = Vec::new();
                    r.write_source_data(&mut out);
                    out
                },
            );
        }
    }

    /// KLT, with a unit sun vector: the reference image ID may then be any other image's.
    const PROCESS_IMAGE_FIXED: [(&str, &[u8]); 4] = [
        ("algorithm", &[Algorithm::Klt as u8]),
        ("sun_x", &0.6f32.to_be_bytes()),
        ("sun_y", &0.8f32.to_be_bytes()),
        ("sun_z", &[0; 4]),
    ];

    #[test]
    fn every_tc_layout_matches_its_creator_and_reader() {
        let fixed = PROCESS_IMAGE_FIXED;
        for mt in MessageType::TELECOMMANDS {
            let layout = app_data_layout(mt);
            check(
                &mt.to_string(),
                layout,
                &fixed,
                // 3,5 / 3,6 / 3,27 and 20,3 name at least one structure or parameter; an
                // empty 20,1 reads as the list of every parameter (not written back as empty).
                |b| layout.is_empty() || b[..2] != [0, 0],
                |b| parse_app_data(mt, b).ok(),
                |c| {
                    let mut out = Vec::new();
                    c.write_app_data(&mut out);
                    out
                },
            );
        }
    }

    /// The names of a sample's leaves, with the values the layout gave them.
    fn named(layout: &[Field]) -> (Vec<u8>, Vec<(&'static str, Vec<u8>)>) {
        let (bytes, leaves) = samples(layout).swap_remove(0);
        let named = leaves
            .iter()
            .map(|l| (l.name, bytes[l.at..l.at + l.len].to_vec()))
            .collect();
        (bytes, named)
    }

    fn f32_of(named: &[(&str, Vec<u8>)], name: &str) -> f32 {
        let (_, b) = named.iter().find(|(n, _)| *n == name).unwrap();
        f32::from_be_bytes(b[..].try_into().unwrap())
    }

    fn uint_of(named: &[(&str, Vec<u8>)], name: &str) -> u32 {
        let (_, b) = named
            .iter()
            .find(|(n, _)| *n == name)
            .unwrap_or_else(|| panic!("no field {name}"));
        b.iter().fold(0, |v, &o| v << 8 | u32::from(o))
    }

    #[test]
    fn clamb_and_cob_fields_are_named_as_the_report_fields() {
        let (bytes, n) = named(TmReport::layout(MessageType::CLAMB_REPORT));
        let TmReport::Clamb(c) = TmReport::decode(MessageType::CLAMB_REPORT, &bytes).unwrap()
        else {
            panic!("not a CLAMB report")
        };
        assert_eq!(u32::from(c.image_id), uint_of(&n, "image_id"));
        assert_eq!(u32::from(c.validity.bits()), uint_of(&n, "validity"));
        assert_eq!(c.centre, [f32_of(&n, "centre_x"), f32_of(&n, "centre_y")]);
        assert_eq!(c.radius, f32_of(&n, "radius"));
        assert_eq!(c.coarse_radius, f32_of(&n, "coarse_radius"));
        assert_eq!(c.apparent_range_m, f32_of(&n, "apparent_range"));
        assert_eq!(c.peak_correlation, f32_of(&n, "peak_correlation"));
        assert_eq!(c.processing_time_us, uint_of(&n, "processing_time"));
        assert_eq!(
            c.centre_sigma,
            [f32_of(&n, "centre_sigma_x"), f32_of(&n, "centre_sigma_y")]
        );
        assert_eq!(c.range_sigma_m, f32_of(&n, "range_sigma"));
        assert_eq!(c.limb_rms_px, f32_of(&n, "limb_rms"));
        assert_eq!(c.limb_coverage, f32_of(&n, "limb_coverage"));

        let (bytes, n) = named(TmReport::layout(MessageType::COB_REPORT));
        let TmReport::CentreOfBrightness(c) =
            TmReport::decode(MessageType::COB_REPORT, &bytes).unwrap()
        else {
            panic!("not a centre-of-brightness report")
        };
        assert_eq!(u32::from(c.image_id), uint_of(&n, "image_id"));
        assert_eq!(c.centre, [f32_of(&n, "centre_x"), f32_of(&n, "centre_y")]);
        assert_eq!(c.lit_pixels, uint_of(&n, "lit_pixel_count"));
        assert_eq!(c.masked_pixels, uint_of(&n, "masked_pixel_count"));
        assert_eq!(c.processing_time_us, uint_of(&n, "processing_time"));
    }

    #[test]
    fn klt_and_hk_fields_are_named_as_the_report_fields() {
        let layout = TmReport::layout(MessageType::KLT_REPORT);
        let (bytes, leaves) = samples(layout)
            .into_iter()
            .find(|(_, l)| l.iter().any(|l| l.name == "quality"))
            .unwrap();
        let TmReport::Klt(k) = TmReport::decode(MessageType::KLT_REPORT, &bytes).unwrap() else {
            panic!("not a KLT report")
        };
        let n: Vec<_> = leaves
            .iter()
            .map(|l| (l.name, bytes[l.at..l.at + l.len].to_vec()))
            .collect();
        assert_eq!(
            u32::from(k.reference_image_id),
            uint_of(&n, "reference_image_id")
        );
        assert_eq!(k.features.len(), 2);
        assert_eq!(k.features[0].x_ref, f32_of(&n, "x_ref"));
        assert_eq!(k.features[0].y_ref, f32_of(&n, "y_ref"));
        assert_eq!(k.features[0].x, f32_of(&n, "x"));
        assert_eq!(k.features[0].y, f32_of(&n, "y"));
        assert_eq!(k.features[0].quality, f32_of(&n, "quality"));
        assert_eq!(k.processing_time_us, uint_of(&n, "processing_time"));

        let (bytes, n) = named(TmReport::layout(MessageType::HK_REPORT));
        let TmReport::Housekeeping(s) = TmReport::decode(MessageType::HK_REPORT, &bytes).unwrap()
        else {
            panic!("not a HK report")
        };
        assert_eq!(s.mode as u32, uint_of(&n, "mode"));
        assert_eq!(s.active_link as u32, uint_of(&n, "active_link"));
        assert_eq!(u32::from(s.images_stored), uint_of(&n, "images_stored"));
        assert_eq!(s.tcs_rejected, uint_of(&n, "tcs_rejected"));
        assert_eq!(s.packets_discarded, uint_of(&n, "packets_discarded"));
        assert_eq!(s.uptime_s, uint_of(&n, "uptime_s"));
    }

    #[test]
    fn process_image_and_failure_data_fields_are_named_as_the_typed_fields() {
        let layout = app_data_layout(MessageType::PERFORM_FUNCTION);
        let (mut bytes, leaves) = samples(layout)
            .into_iter()
            .find(|(_, l)| l.iter().any(|l| l.name == "sun_z"))
            .unwrap();
        for leaf in &leaves {
            if let Some((_, v)) = PROCESS_IMAGE_FIXED.iter().find(|(n, _)| *n == leaf.name) {
                bytes[leaf.at..leaf.at + leaf.len].copy_from_slice(v);
            }
        }
        let n: Vec<_> = leaves
            .iter()
            .map(|l| (l.name, bytes[l.at..l.at + l.len].to_vec()))
            .collect();
        let Telecommand::ProcessImage {
            image_id,
            algorithm,
            target,
            sun,
            reference_image_id,
        } = parse_app_data(MessageType::PERFORM_FUNCTION, &bytes).unwrap()
        else {
            panic!("not a process-image request")
        };
        assert_eq!(u32::from(image_id), uint_of(&n, "image_id"));
        assert_eq!(algorithm as u32, uint_of(&n, "algorithm"));
        assert_eq!(target as u32, uint_of(&n, "target"));
        let sun_named = ["sun_x", "sun_y", "sun_z"].map(|s| f32_of(&n, s));
        assert_eq!(sun, sun_named);
        assert_eq!(
            u32::from(reference_image_id),
            uint_of(&n, "reference_image_id")
        );

        let data = failure_data_layout(FailureCode::PartOutOfSequence);
        let names: Vec<_> = data.iter().map(|f| f.name).collect();
        assert_eq!(names, ["transaction_id", "expected_part", "received_part"]);
        let notice = FailureNotice::PartOutOfSequence {
            transaction_id: 1,
            expected: 2,
            received: 3,
        };
        let mut out = Vec::new();
        notice.write(&mut out);
        assert_eq!(out[2..], [0, 1, 0, 2, 0, 3]);
    }
}
