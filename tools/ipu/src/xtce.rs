//! The IPU's mission database for Yamcs, generated from the `pus` crate's own definitions (XTCE
//! 1.2, OMG namespace `http://www.omg.org/spec/XTCE/20180204`, as Yamcs 5 loads it).
//!
//! Nothing here restates a field list: the packet headers come from the ICD constants of `pus`
//! (APID, PUS version, CUC P-field), and every TM container and TC meta-command is built by walking
//! the layouts of [`pus::layout`] over [`MessageType::TELEMETRY`] and
//! [`MessageType::TELECOMMANDS`]. A new message type, field, code or parameter in `pus` appears in
//! the database without editing this module. The rules:
//!
//! - TM: the root container `ccsds_packet` (primary header), `pus_tm` (the TM secondary header,
//!   restricted to the IPU's APID and TM), then one sub-space-system per message type named after
//!   its ICD name (`clamb_report`, `housekeeping_report`, ...) holding a container restricted to
//!   its service and subtype. A variant field (failure data, event auxiliary data, the HK
//!   structure) becomes one child container per code, in a sub-space-system of that code's name;
//!   events only under the subtype of their severity. A list becomes an array of aggregates sized
//!   by its count; a list of parameter values (20,2) becomes one slot per table row, each value
//!   extracted into the parameter of its ID (`/IPU/parameter_value_report/bright_pixel_threshold`).
//!   The request ID of ST[1] is decoded into `/IPU/request_apid` and `/IPU/request_sequence_count`,
//!   shared by every report, for Yamcs' PUS verifiers.
//! - TC: an abstract `pus_tc` (primary and secondary header; Yamcs' PUS command postprocessor
//!   fills the sequence count, the length and the CRC) and one meta-command per message type;
//!   a variant (8,1 functions) gives one meta-command per code (`process_image`), a list one
//!   element (20,1 also with an empty list: every parameter), a list of parameter values one
//!   meta-command per parameter (`set_parameter_bright_pixel_threshold`), its value checked
//!   against the parameter's range, and a code of a one-value table (the HK structure, the packet
//!   store) a fixed value. Verifiers: acceptance (1,1/1,2) and completion (1,7/1,8) on every
//!   command, start (1,3/1,4) on process image, the one request with an execution start.

use std::fmt::Write as _;

use pus::ids::{APID_IPU, FunctionId, MessageType};
use pus::layout::{CodeTable, Field, FieldKind};
use pus::params::{PARAMETER_TABLE, ParamDef, ParamType};
use pus::time::CUC_P_FIELD;

/// Name of the root space system.
pub const SPACE_SYSTEM: &str = "IPU";
/// Qualified name of the root container (Yamcs' `rootContainer`).
pub const ROOT_CONTAINER: &str = "/IPU/ccsds_packet";

/// The XTCE 1.2 namespace.
const XTCE_NS: &str = "http://www.omg.org/spec/XTCE/20180204";

/// Generates the mission database as an XTCE 1.2 document.
pub fn mission_database() -> String {
    let mut root = SpaceSystem::new(SPACE_SYSTEM);
    root.description = format!(
        "HERA IPU, APID 0x{APID_IPU:03X}: PUS-C TM and TC generated from the pus crate's layouts"
    );
    headers(&mut root);
    for mt in MessageType::TELEMETRY {
        telemetry(&mut root, mt);
    }
    for mt in MessageType::TELECOMMANDS {
        telecommands(&mut root, mt);
    }
    let mut xml = Xml::default();
    xml.raw("<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n");
    root.write(&mut xml, true);
    xml.out
}

/// A snake-case name of an ICD name ("CLAMB report" -> "clamb_report", "EEP received" ->
/// "eep_received").
pub fn snake(name: &str) -> String {
    let mut out = String::new();
    for c in name.chars() {
        if c.is_ascii_alphanumeric() {
            out.push(c.to_ascii_lowercase());
        } else if !out.ends_with('_') && !out.is_empty() {
            out.push('_');
        }
    }
    out.trim_end_matches('_').to_string()
}

/// The sub-space-system name of a message type.
pub fn message_name(mt: MessageType) -> String {
    snake(
        mt.name()
            .unwrap_or(&format!("type {} {}", mt.service, mt.subtype)),
    )
}

// ---------------------------------------------------------------------------------------------
// The document model: space systems with types, parameters, containers and commands, written as
// XML in the element order of the XTCE 1.2 schema.

#[derive(Default)]
struct SpaceSystem {
    name: String,
    description: String,
    parameter_types: Vec<String>,
    parameters: Vec<String>,
    containers: Vec<String>,
    argument_types: Vec<String>,
    commands: Vec<String>,
    children: Vec<SpaceSystem>,
}

impl SpaceSystem {
    fn new(name: &str) -> Self {
        Self {
            name: name.to_string(),
            ..Self::default()
        }
    }

    fn child(&mut self, name: &str) -> &mut SpaceSystem {
        let at = match self.children.iter().position(|c| c.name == name) {
            Some(at) => at,
            None => {
                self.children.push(SpaceSystem::new(name));
                self.children.len() - 1
            }
        };
        &mut self.children[at]
    }

    fn write(&self, xml: &mut Xml, top: bool) {
        let mut attrs = vec![("name", self.name.clone())];
        if top {
            attrs.push(("xmlns", XTCE_NS.to_string()));
        }
        if !self.description.is_empty() {
            attrs.push(("shortDescription", self.description.clone()));
        }
        xml.open("SpaceSystem", &attrs);
        if top {
            xml.empty(
                "Header",
                &[
                    ("version", env!("CARGO_PKG_VERSION").to_string()),
                    ("validationStatus", "Working".to_string()),
                ],
            );
        }
        let telemetry = !self.parameter_types.is_empty()
            || !self.parameters.is_empty()
            || !self.containers.is_empty();
        if telemetry {
            xml.open("TelemetryMetaData", &[]);
            section(xml, "ParameterTypeSet", &self.parameter_types);
            section(xml, "ParameterSet", &self.parameters);
            section(xml, "ContainerSet", &self.containers);
            xml.close("TelemetryMetaData");
        }
        if !self.argument_types.is_empty() || !self.commands.is_empty() {
            xml.open("CommandMetaData", &[]);
            section(xml, "ArgumentTypeSet", &self.argument_types);
            section(xml, "MetaCommandSet", &self.commands);
            xml.close("CommandMetaData");
        }
        for child in &self.children {
            child.write(xml, false);
        }
        xml.close("SpaceSystem");
    }
}

fn section(xml: &mut Xml, tag: &str, items: &[String]) {
    if items.is_empty() {
        return;
    }
    xml.open(tag, &[]);
    for item in items {
        xml.raw_indented(item);
    }
    xml.close(tag);
}

/// A small indenting XML writer; attribute values and text are escaped.
#[derive(Default)]
struct Xml {
    out: String,
    depth: usize,
}

fn escape(s: &str) -> String {
    s.replace('&', "&amp;")
        .replace('<', "&lt;")
        .replace('>', "&gt;")
        .replace('"', "&quot;")
}

fn tag_with(tag: &str, attrs: &[(&str, String)]) -> String {
    let mut s = format!("<{tag}");
    for (k, v) in attrs {
        let _ = write!(s, " {k}=\"{}\"", escape(v));
    }
    s
}

impl Xml {
    fn raw(&mut self, s: &str) {
        self.out.push_str(s);
    }

    fn line(&mut self, s: &str) {
        for _ in 0..self.depth {
            self.out.push_str("  ");
        }
        self.out.push_str(s);
        self.out.push('\n');
    }

    fn raw_indented(&mut self, block: &str) {
        for l in block.lines() {
            self.line(l);
        }
    }

    fn open(&mut self, tag: &str, attrs: &[(&str, String)]) {
        let s = tag_with(tag, attrs) + ">";
        self.line(&s);
        self.depth += 1;
    }

    fn close(&mut self, tag: &str) {
        self.depth -= 1;
        self.line(&format!("</{tag}>"));
    }

    fn empty(&mut self, tag: &str, attrs: &[(&str, String)]) {
        let s = tag_with(tag, attrs) + "/>";
        self.line(&s);
    }

    fn text(&mut self, tag: &str, attrs: &[(&str, String)], text: &str) {
        let s = format!("{}>{}</{tag}>", tag_with(tag, attrs), escape(text));
        self.line(&s);
    }

    /// A fragment: the writer's output, from a fresh writer.
    fn fragment(build: impl FnOnce(&mut Xml)) -> String {
        let mut x = Xml::default();
        build(&mut x);
        x.out
    }
}

fn s(v: impl ToString) -> String {
    v.to_string()
}

// ---------------------------------------------------------------------------------------------
// Types.

/// The XTCE data type of a field: `Parameter` or `Argument` flavour.
#[derive(Clone, Copy, PartialEq, Eq)]
enum Flavour {
    Parameter,
    Argument,
}

impl Flavour {
    fn tag(self, base: &str) -> String {
        match self {
            Self::Parameter => format!("{base}ParameterType"),
            Self::Argument => format!("{base}ArgumentType"),
        }
    }
}

fn unit_set(x: &mut Xml, unit: &str) {
    if unit != "-" && !unit.is_empty() {
        x.open("UnitSet", &[]);
        x.text("Unit", &[], unit);
        x.close("UnitSet");
    } else {
        x.empty("UnitSet", &[]);
    }
}

fn integer_encoding(x: &mut Xml, bits: usize) {
    x.empty(
        "IntegerDataEncoding",
        &[("sizeInBits", s(bits)), ("encoding", s("unsigned"))],
    );
}

/// An unsigned integer type of `bits` bits.
fn integer_type(
    flavour: Flavour,
    name: &str,
    bits: usize,
    unit: &str,
    range: Option<(f64, f64)>,
) -> String {
    Xml::fragment(|x| {
        let tag = flavour.tag("Integer");
        x.open(
            &tag,
            &[
                ("name", s(name)),
                ("signed", s("false")),
                ("sizeInBits", s(bits.max(8))),
            ],
        );
        unit_set(x, unit);
        integer_encoding(x, bits);
        valid_range(x, flavour, range);
        x.close(&tag);
    })
}

fn valid_range(x: &mut Xml, flavour: Flavour, range: Option<(f64, f64)>) {
    if let (Flavour::Argument, Some((min, max))) = (flavour, range) {
        x.open("ValidRangeSet", &[]);
        x.empty(
            "ValidRange",
            &[("minInclusive", s(min)), ("maxInclusive", s(max))],
        );
        x.close("ValidRangeSet");
    }
}

/// The type of a field of kind `kind`, named `name`.
fn field_type(
    flavour: Flavour,
    name: &str,
    kind: FieldKind,
    unit: &str,
    range: Option<(f64, f64)>,
) -> String {
    match kind {
        FieldKind::Scalar(ParamType::F32) => Xml::fragment(|x| {
            let tag = flavour.tag("Float");
            x.open(&tag, &[("name", s(name)), ("sizeInBits", s(32))]);
            unit_set(x, unit);
            x.empty(
                "FloatDataEncoding",
                &[("sizeInBits", s(32)), ("encoding", s("IEEE754_1985"))],
            );
            valid_range(x, flavour, range);
            x.close(&tag);
        }),
        FieldKind::Scalar(ParamType::Bool) => Xml::fragment(|x| {
            let tag = flavour.tag("Boolean");
            x.open(
                &tag,
                &[
                    ("name", s(name)),
                    ("zeroStringValue", s("false")),
                    ("oneStringValue", s("true")),
                ],
            );
            unit_set(x, unit);
            integer_encoding(x, 8);
            x.close(&tag);
        }),
        FieldKind::Scalar(t) | FieldKind::Flags(t, _) => {
            integer_type(flavour, name, t.wire_len() * 8, unit, range)
        }
        FieldKind::Code(t, table) => Xml::fragment(|x| {
            let tag = flavour.tag("Enumerated");
            x.open(&tag, &[("name", s(name))]);
            unit_set(x, unit);
            integer_encoding(x, t.wire_len() * 8);
            x.open("EnumerationList", &[]);
            for (value, label) in table.codes() {
                x.empty("Enumeration", &[("value", s(value)), ("label", s(label))]);
            }
            x.close("EnumerationList");
            x.close(&tag);
        }),
        FieldKind::Bytes => Xml::fragment(|x| {
            let tag = flavour.tag("Binary");
            x.open(&tag, &[("name", s(name))]);
            unit_set(x, unit);
            x.open("BinaryDataEncoding", &[]);
            x.open("SizeInBits", &[]);
            // Yamcs: -1 takes every octet of the value (a TC argument) or of the rest (TM).
            x.text("FixedValue", &[], "-1");
            x.close("SizeInBits");
            x.close("BinaryDataEncoding");
            x.close(&tag);
        }),
        FieldKind::RequestId
        | FieldKind::List { .. }
        | FieldKind::ParameterValue
        | FieldKind::Variant(_) => unreachable!("{name}: not a single-typed field"),
    }
}

/// The type of the value of parameter `def`.
fn parameter_value_kind(def: &ParamDef) -> FieldKind {
    FieldKind::Scalar(def.param_type)
}

// ---------------------------------------------------------------------------------------------
// Telemetry.

/// A `Parameter` element: `name` of the type `type_ref`.
fn parameter_element(name: &str, type_ref: String) -> String {
    Xml::fragment(|x| {
        x.empty(
            "Parameter",
            &[("name", s(name)), ("parameterTypeRef", type_ref)],
        );
    })
}

fn parameter(system: &mut SpaceSystem, name: &str, kind: FieldKind, unit: &str) {
    let type_name = format!("{name}_type");
    system
        .parameter_types
        .push(field_type(Flavour::Parameter, &type_name, kind, unit, None));
    system.parameters.push(parameter_element(name, type_name));
}

/// An unsigned header field of `bits` and its parameter, `name` of the type `name_type`.
fn header_parameter(root: &mut SpaceSystem, name: &str, bits: usize) {
    let type_name = format!("{name}_type");
    root.parameter_types.push(integer_type(
        Flavour::Parameter,
        &type_name,
        bits,
        "-",
        None,
    ));
    root.parameters.push(parameter_element(name, type_name));
}

/// One comparison `parameter == value` on the raw value.
fn comparison(x: &mut Xml, parameter: &str, value: impl ToString, operator: &str) {
    x.empty(
        "Comparison",
        &[
            ("parameterRef", s(parameter)),
            ("value", s(value)),
            ("comparisonOperator", s(operator)),
            ("useCalibratedValue", s("false")),
        ],
    );
}

/// A container in XML: its entries (already written) and its base with the restriction.
fn container(name: &str, entries: &[String], base: &str, restriction: &[(String, u32)]) -> String {
    Xml::fragment(|x| {
        x.open("SequenceContainer", &[("name", s(name))]);
        if entries.is_empty() {
            x.empty("EntryList", &[]);
        } else {
            x.open("EntryList", &[]);
            for e in entries {
                x.raw_indented(e);
            }
            x.close("EntryList");
        }
        x.open("BaseContainer", &[("containerRef", s(base))]);
        x.open("RestrictionCriteria", &[]);
        x.open("ComparisonList", &[]);
        for (p, v) in restriction {
            comparison(x, p, v, "==");
        }
        x.close("ComparisonList");
        x.close("RestrictionCriteria");
        x.close("BaseContainer");
        x.close("SequenceContainer");
    })
}

fn entry(parameter: &str) -> String {
    Xml::fragment(|x| x.empty("ParameterRefEntry", &[("parameterRef", s(parameter))]))
}

/// An entry at a bit offset from the previous entry's end (negative: overlapping it).
fn entry_at(parameter: &str, bits_after_previous: i64) -> String {
    Xml::fragment(|x| {
        x.open("ParameterRefEntry", &[("parameterRef", s(parameter))]);
        x.open(
            "LocationInContainerInBits",
            &[("referenceLocation", s("previousEntry"))],
        );
        x.text("FixedValue", &[], &bits_after_previous.to_string());
        x.close("LocationInContainerInBits");
        x.close("ParameterRefEntry");
    })
}

fn headers(root: &mut SpaceSystem) {
    let primary: [(&str, usize); 7] = [
        ("ccsds_version", 3),
        ("ccsds_type", 1),
        ("ccsds_secondary_header", 1),
        ("ccsds_apid", 11),
        ("ccsds_sequence_flags", 2),
        ("ccsds_sequence_count", 14),
        ("ccsds_length", 16),
    ];
    let secondary: [(&str, usize); 7] = [
        ("pus_version", 4),
        ("time_reference_status", 4),
        ("pus_service", 8),
        ("pus_subtype", 8),
        ("message_type_counter", 16),
        ("destination_id", 16),
        ("time_p_field", 8),
    ];
    for (name, bits) in primary.iter().chain(&secondary) {
        header_parameter(root, name, *bits);
    }
    // The TM time: CUC 4+2 after its P-field, seconds since 1958-01-01 TAI.
    root.parameter_types.push(Xml::fragment(|x| {
        x.open("AbsoluteTimeParameterType", &[("name", s("tm_time_type"))]);
        x.open(
            "Encoding",
            &[("scale", s(1.0 / 65_536.0)), ("offset", s(0))],
        );
        integer_encoding(x, 48);
        x.close("Encoding");
        x.open("ReferenceTime", &[]);
        x.text("Epoch", &[], "TAI");
        x.close("ReferenceTime");
        x.close("AbsoluteTimeParameterType");
    }));
    root.parameters
        .push(parameter_element("tm_time", s("tm_time_type")));
    // The request ID of ST[1], shared by every verification report.
    for (name, bits) in [("request_apid", 11), ("request_sequence_count", 14)] {
        header_parameter(root, name, bits);
    }
    root.containers.push(Xml::fragment(|x| {
        x.open("SequenceContainer", &[("name", s("ccsds_packet"))]);
        x.open("EntryList", &[]);
        for (name, _) in primary {
            x.empty("ParameterRefEntry", &[("parameterRef", s(name))]);
        }
        x.close("EntryList");
        x.close("SequenceContainer");
    }));
    let mut entries: Vec<String> = secondary.iter().map(|(n, _)| entry(n)).collect();
    entries.push(entry("tm_time"));
    root.containers.push(container(
        "pus_tm",
        &entries,
        "ccsds_packet",
        &[(s("ccsds_apid"), u32::from(APID_IPU)), (s("ccsds_type"), 0)],
    ));
}

/// A TM container being built: where its parameters go and its entries.
struct TmBuild<'a> {
    /// Absolute path of the space system the parameters are declared in.
    path: String,
    system: &'a mut SpaceSystem,
}

/// Adds the entries of `fields` to `entries`, declaring their parameters in `build`, and their
/// variants as child containers of `container` (qualified name).
fn tm_fields(
    mt: MessageType,
    build: &mut TmBuild<'_>,
    container_path: &str,
    fields: &[Field],
    entries: &mut Vec<String>,
) {
    let mut last_code: Option<(String, CodeTable)> = None;
    for field in fields {
        match field.kind {
            FieldKind::RequestId => {
                // Version, type and secondary header flag (5 bits) before the APID; the sequence
                // flags (2 bits) before the count.
                entries.push(entry_at("/IPU/request_apid", 5));
                entries.push(entry_at("/IPU/request_sequence_count", 2));
            }
            FieldKind::Scalar(_) | FieldKind::Flags(..) | FieldKind::Bytes => {
                parameter(build.system, field.name, field.kind, field.unit);
                entries.push(entry(field.name));
            }
            FieldKind::Code(_, table) => {
                parameter(build.system, field.name, field.kind, field.unit);
                entries.push(entry(field.name));
                last_code = Some((format!("{}/{}", build.path, field.name), table));
            }
            FieldKind::Variant(table) => {
                let (code_param, code_table) =
                    last_code.clone().expect("a variant follows its code field");
                assert_eq!(code_table, table, "{}", field.name);
                for (value, label) in table.codes() {
                    if !variant_applies(mt, table, value) {
                        continue;
                    }
                    let Some(variant) = table.variant(value) else {
                        continue;
                    };
                    let child_name = snake(label);
                    let child_path = format!("{}/{child_name}", build.path);
                    let child = build.system.child(&child_name);
                    let mut child_build = TmBuild {
                        path: child_path.clone(),
                        system: child,
                    };
                    let mut child_entries = Vec::new();
                    let child_container = format!("{child_path}/{child_name}");
                    tm_fields(
                        mt,
                        &mut child_build,
                        &child_container,
                        variant,
                        &mut child_entries,
                    );
                    child_build.system.containers.push(container(
                        &child_name,
                        &child_entries,
                        container_path,
                        &[(code_param.clone(), value)],
                    ));
                }
            }
            FieldKind::List { count, fields } => {
                let count_kind = FieldKind::Scalar(ParamType::U16);
                parameter(build.system, count, count_kind, "-");
                entries.push(entry(count));
                if fields.iter().any(|f| f.kind == FieldKind::ParameterValue) {
                    parameter_slots(build, count, fields, entries);
                } else {
                    array(build, field.name, count, fields);
                    entries.push(entry(field.name));
                }
            }
            FieldKind::ParameterValue => unreachable!("parameter values come in lists"),
        }
    }
}

/// Whether the child container of `value` belongs under TM `mt`: an event only under the
/// subtype of its severity.
fn variant_applies(mt: MessageType, table: CodeTable, value: u32) -> bool {
    match table {
        CodeTable::EventId => u16::try_from(value)
            .ok()
            .and_then(pus::ids::EventId::from_value)
            .is_some_and(|id| id.severity().message_type() == mt),
        _ => true,
    }
}

/// An array of aggregates of `fields`, as many as the count parameter says.
fn array(build: &mut TmBuild<'_>, name: &str, count: &str, fields: &[Field]) {
    let element = format!("{name}_element_type");
    let mut member_types = Vec::new();
    for f in fields {
        let type_name = format!("{name}_{}_type", f.name);
        member_types.push((f.name, type_name.clone()));
        build.system.parameter_types.push(field_type(
            Flavour::Parameter,
            &type_name,
            f.kind,
            f.unit,
            None,
        ));
    }
    build.system.parameter_types.push(Xml::fragment(|x| {
        x.open("AggregateParameterType", &[("name", element.clone())]);
        x.open("MemberList", &[]);
        for (member, type_name) in &member_types {
            x.empty("Member", &[("name", s(member)), ("typeRef", s(type_name))]);
        }
        x.close("MemberList");
        x.close("AggregateParameterType");
    }));
    let array_type = format!("{name}_type");
    build.system.parameter_types.push(Xml::fragment(|x| {
        x.open(
            "ArrayParameterType",
            &[
                ("name", array_type.clone()),
                ("arrayTypeRef", element.clone()),
            ],
        );
        x.open("DimensionList", &[]);
        x.open("Dimension", &[]);
        x.open("StartingIndex", &[]);
        x.text("FixedValue", &[], "0");
        x.close("StartingIndex");
        x.open("EndingIndex", &[]);
        x.open("DynamicValue", &[]);
        x.empty("ParameterInstanceRef", &[("parameterRef", s(count))]);
        x.empty("LinearAdjustment", &[("intercept", s(-1))]);
        x.close("DynamicValue");
        x.close("EndingIndex");
        x.close("Dimension");
        x.close("DimensionList");
        x.close("ArrayParameterType");
    }));
    build
        .system
        .parameters
        .push(parameter_element(name, array_type));
}

/// `count x (parameter ID | value)`: one slot per row of the parameter table; in slot k the ID
/// (if count > k) and then the value of that ID into the parameter named after it.
fn parameter_slots(
    build: &mut TmBuild<'_>,
    count: &str,
    fields: &[Field],
    entries: &mut Vec<String>,
) {
    let id_field = fields
        .iter()
        .find(|f| matches!(f.kind, FieldKind::Code(_, CodeTable::Parameter)))
        .expect("a parameter value follows a parameter ID");
    for def in &PARAMETER_TABLE {
        parameter(build.system, def.name, parameter_value_kind(def), def.unit);
    }
    let included = |x: &mut Xml, slot: usize, id: Option<(&str, u16)>| {
        x.open("IncludeCondition", &[]);
        x.open("ComparisonList", &[]);
        comparison(x, count, slot, ">");
        if let Some((id_param, id)) = id {
            comparison(x, id_param, id, "==");
        }
        x.close("ComparisonList");
        x.close("IncludeCondition");
    };
    for slot in 0..PARAMETER_TABLE.len() {
        let id_param = format!("{}_{slot}", id_field.name);
        parameter(build.system, &id_param, id_field.kind, "-");
        entries.push(Xml::fragment(|x| {
            x.open("ParameterRefEntry", &[("parameterRef", id_param.clone())]);
            included(x, slot, None);
            x.close("ParameterRefEntry");
        }));
        for def in &PARAMETER_TABLE {
            entries.push(Xml::fragment(|x| {
                x.open("ParameterRefEntry", &[("parameterRef", s(def.name))]);
                included(x, slot, Some((&id_param, def.id.value())));
                x.close("ParameterRefEntry");
            }));
        }
    }
}

fn telemetry(root: &mut SpaceSystem, mt: MessageType) {
    let name = message_name(mt);
    let path = format!("/{SPACE_SYSTEM}/{name}");
    let container_path = format!("{path}/{name}");
    let system = root.child(&name);
    system.description = format!(
        "TM {},{} {}",
        mt.service,
        mt.subtype,
        mt.name().unwrap_or("")
    );
    let mut build = TmBuild { path, system };
    let mut entries = Vec::new();
    tm_fields(
        mt,
        &mut build,
        &container_path,
        pus::tm::TmReport::layout(mt),
        &mut entries,
    );
    build.system.containers.push(container(
        &name,
        &entries,
        "/IPU/pus_tm",
        &[
            (s("/IPU/pus_service"), u32::from(mt.service)),
            (s("/IPU/pus_subtype"), u32::from(mt.subtype)),
            // CUC 4+2 with the CCSDS epoch: a TM with another time code is not the IPU's.
            (s("/IPU/time_p_field"), u32::from(CUC_P_FIELD)),
        ],
    ));
}

// ---------------------------------------------------------------------------------------------
// Telecommands.

/// The abstract PUS TC every command derives from, and its verifiers' shared inputs.
fn tc_base(root: &mut SpaceSystem) {
    for (name, bits) in [
        ("apid", 11),
        ("ack_flags", 4),
        ("service", 8),
        ("subtype", 8),
        ("source_id", 16),
    ] {
        root.argument_types.push(integer_type(
            Flavour::Argument,
            &format!("tc_{name}_type"),
            bits,
            "-",
            None,
        ));
    }
    root.commands.push(Xml::fragment(|x| {
        x.open(
            "MetaCommand",
            &[
                ("name", s("pus_tc")),
                ("abstract", s("true")),
                ("shortDescription", s("PUS-C TC header (ECSS-E-ST-70-41C)")),
            ],
        );
        x.open("ArgumentList", &[]);
        for (name, initial) in [
            ("apid", Some(u32::from(APID_IPU))),
            ("ack_flags", Some(0b1111)),
            ("service", None),
            ("subtype", None),
            ("source_id", Some(0)),
        ] {
            let mut attrs = vec![
                ("name", s(name)),
                ("argumentTypeRef", format!("tc_{name}_type")),
            ];
            if let Some(v) = initial {
                attrs.push(("initialValue", s(v)));
            }
            x.empty("Argument", &attrs);
        }
        x.close("ArgumentList");
        x.open("CommandContainer", &[("name", s("pus_tc"))]);
        x.open("EntryList", &[]);
        let fixed = |x: &mut Xml, name: &str, value: u32, bits: usize| {
            let hex = format!("{value:0width$X}", width = bits.div_ceil(8) * 2);
            x.empty(
                "FixedValueEntry",
                &[
                    ("name", s(name)),
                    ("binaryValue", hex),
                    ("sizeInBits", s(bits)),
                ],
            );
        };
        let arg =
            |x: &mut Xml, name: &str| x.empty("ArgumentRefEntry", &[("argumentRef", s(name))]);
        fixed(x, "ccsds_version", 0, 3);
        fixed(x, "ccsds_type", 1, 1);
        fixed(x, "ccsds_secondary_header", 1, 1);
        arg(x, "apid");
        fixed(x, "ccsds_sequence_flags", 0b11, 2);
        // Sequence count and length: filled in by Yamcs' PUS command postprocessor.
        fixed(x, "ccsds_sequence_count", 0, 14);
        fixed(x, "ccsds_length", 0, 16);
        fixed(x, "pus_version", 2, 4);
        arg(x, "ack_flags");
        arg(x, "service");
        arg(x, "subtype");
        arg(x, "source_id");
        x.close("EntryList");
        x.close("CommandContainer");
        x.close("MetaCommand");
    }));
}

/// The verifier of stage `stage` (1 acceptance, 3 start, 7 completion) over the 1,x reports.
fn verifier(x: &mut Xml, tag: &str, stage: u8, failure_code: &str, window_s: u32) {
    x.open(tag, &[("name", s(tag.trim_end_matches("Verifier")))]);
    x.open(
        "CustomAlgorithm",
        &[("name", format!("pus1_stage_{stage}"))],
    );
    x.text(
        "AlgorithmText",
        &[("language", s("java"))],
        &format!(
            "org.yamcs.pus.Pus1Verifier({{stage: {stage}, template: \"failure code {{failure_code}}\"}})"
        ),
    );
    x.open("InputSet", &[]);
    for (reference, input) in [
        ("/yamcs/cmd/arg/apid", "sentApid"),
        ("/yamcs/cmdHist/ccsds-seqcount", "sentSeq"),
        ("/IPU/request_apid", "rcvdApid"),
        ("/IPU/request_sequence_count", "rcvdSeq"),
        ("/IPU/pus_subtype", "subtype"),
        ("/IPU/pus_service", "reportType"),
        (failure_code, "failure_code"),
    ] {
        x.empty(
            "InputParameterInstanceRef",
            &[("parameterRef", s(reference)), ("inputName", s(input))],
        );
    }
    x.close("InputSet");
    x.close("CustomAlgorithm");
    x.empty(
        "CheckWindow",
        &[
            ("timeToStopChecking", format!("PT{window_s}S")),
            ("timeWindowIsRelativeTo", s("commandRelease")),
        ],
    );
    x.close(tag);
}

/// One argument or fixed value of a meta-command.
enum CommandEntry {
    Argument {
        name: String,
        kind: FieldKind,
        unit: &'static str,
        range: Option<(f64, f64)>,
    },
    Fixed {
        name: String,
        value: u32,
        bits: usize,
    },
}

/// The meta-commands of `fields` (one per variant code and per parameter value), each a list of
/// entries and a name suffix.
fn command_variants(fields: &[Field]) -> Vec<(String, Vec<CommandEntry>)> {
    let mut variants: Vec<(String, Vec<CommandEntry>)> = vec![(String::new(), Vec::new())];
    let mut last_code: Option<(&'static str, ParamType, CodeTable)> = None;
    for (at, field) in fields.iter().enumerate() {
        let selects_variant = matches!(
            fields.get(at + 1),
            Some(Field {
                kind: FieldKind::Variant(_),
                ..
            })
        );
        let extend = |variants: Vec<(String, Vec<CommandEntry>)>,
                      options: Vec<(String, Vec<CommandEntry>)>|
         -> Vec<(String, Vec<CommandEntry>)> {
            let mut out = Vec::new();
            for (name, entries) in variants {
                for (suffix, more) in &options {
                    let mut e: Vec<CommandEntry> =
                        entries.iter().map(CommandEntry::clone_entry).collect();
                    e.extend(more.iter().map(CommandEntry::clone_entry));
                    let n = [name.as_str(), suffix.as_str()]
                        .iter()
                        .filter(|p| !p.is_empty())
                        .copied()
                        .collect::<Vec<_>>()
                        .join("_");
                    out.push((n, e));
                }
            }
            out
        };
        match field.kind {
            FieldKind::Code(t, table) if selects_variant => {
                last_code = Some((field.name, t, table));
            }
            // A code of a one-value table (the HK structure, the packet store) has nothing to
            // choose: fixed, so that the command needs no argument for it.
            FieldKind::Code(t, table) if table.codes().len() == 1 => {
                let value = table.codes()[0].0;
                for (_, entries) in &mut variants {
                    entries.push(CommandEntry::Fixed {
                        name: field.name.to_string(),
                        value,
                        bits: t.wire_len() * 8,
                    });
                }
            }
            FieldKind::Variant(table) => {
                let (code_name, t, _) = last_code.expect("a variant follows its code field");
                let options =
                    table
                        .codes()
                        .into_iter()
                        .filter_map(|(value, label)| {
                            let variant = table.variant(value)?;
                            Some(command_variants(variant).into_iter().map(
                                move |(suffix, entries)| {
                                    let mut all = vec![CommandEntry::Fixed {
                                        name: code_name.to_string(),
                                        value,
                                        bits: t.wire_len() * 8,
                                    }];
                                    all.extend(entries);
                                    let name = if suffix.is_empty() {
                                        snake(label)
                                    } else {
                                        format!("{}_{suffix}", snake(label))
                                    };
                                    (name, all)
                                },
                            ))
                        })
                        .flatten()
                        .collect();
                variants = extend(variants, options);
            }
            FieldKind::List {
                count,
                fields: element,
            } => {
                let one = |entries: Vec<CommandEntry>| {
                    let mut all = vec![CommandEntry::Fixed {
                        name: count.to_string(),
                        value: 1,
                        bits: 16,
                    }];
                    all.extend(entries);
                    all
                };
                let mut options: Vec<(String, Vec<CommandEntry>)> = Vec::new();
                if let [
                    id,
                    Field {
                        kind: FieldKind::ParameterValue,
                        ..
                    },
                ] = element
                {
                    for def in &PARAMETER_TABLE {
                        options.push((
                            def.name.to_string(),
                            one(vec![
                                CommandEntry::Fixed {
                                    name: id.name.to_string(),
                                    value: u32::from(def.id.value()),
                                    bits: 16,
                                },
                                CommandEntry::Argument {
                                    name: "value".to_string(),
                                    kind: parameter_value_kind(def),
                                    unit: def.unit,
                                    range: Some((def.min, def.max)),
                                },
                            ]),
                        ));
                    }
                } else {
                    let (_, entries) = command_variants(element).swap_remove(0);
                    options.push((String::new(), one(entries)));
                    if let [
                        Field {
                            kind: FieldKind::Code(_, CodeTable::Parameter),
                            ..
                        },
                    ] = element
                    {
                        // An empty 20,1 asks for every parameter (ICD section 3.9).
                        options.push((
                            "all".to_string(),
                            vec![CommandEntry::Fixed {
                                name: count.to_string(),
                                value: 0,
                                bits: 16,
                            }],
                        ));
                    }
                }
                variants = extend(variants, options);
            }
            _ => {
                let e = CommandEntry::Argument {
                    name: field.name.to_string(),
                    kind: field.kind,
                    unit: field.unit,
                    range: None,
                };
                for (_, entries) in &mut variants {
                    entries.push(e.clone_entry());
                }
            }
        }
    }
    variants
}

impl CommandEntry {
    fn clone_entry(&self) -> Self {
        match self {
            Self::Argument {
                name,
                kind,
                unit,
                range,
            } => Self::Argument {
                name: name.clone(),
                kind: *kind,
                unit,
                range: *range,
            },
            Self::Fixed { name, value, bits } => Self::Fixed {
                name: name.clone(),
                value: *value,
                bits: *bits,
            },
        }
    }
}

fn telecommands(root: &mut SpaceSystem, mt: MessageType) {
    if root.commands.is_empty() {
        tc_base(root);
    }
    let base_name = message_name(mt);
    for (suffix, entries) in command_variants(pus::tc::app_data_layout(mt)) {
        // A variant (8,1 functions, 20,3 parameters) is named after itself, or with the
        // message's name as prefix when it is a parameter (`set_parameter_values` ->
        // `set_bright_pixel_threshold`).
        let name = match (suffix.is_empty(), mt) {
            (true, _) => base_name.clone(),
            (false, MessageType::PERFORM_FUNCTION) => suffix.clone(),
            (false, _) => format!("{}_{suffix}", base_name.trim_end_matches("_values")),
        };
        let starts = name == snake(FunctionId::ProcessImage.name());
        for e in &entries {
            if let CommandEntry::Argument {
                name: arg,
                kind,
                unit,
                range,
            } = e
            {
                root.argument_types.push(field_type(
                    Flavour::Argument,
                    &format!("{name}_{arg}_type"),
                    *kind,
                    unit,
                    *range,
                ));
            }
        }
        root.commands.push(Xml::fragment(|x| {
            x.open(
                "MetaCommand",
                &[
                    ("name", name.clone()),
                    (
                        "shortDescription",
                        format!(
                            "TC {},{} {}",
                            mt.service,
                            mt.subtype,
                            mt.name().unwrap_or("")
                        ),
                    ),
                ],
            );
            x.open("BaseMetaCommand", &[("metaCommandRef", s("pus_tc"))]);
            x.open("ArgumentAssignmentList", &[]);
            x.empty(
                "ArgumentAssignment",
                &[
                    ("argumentName", s("service")),
                    ("argumentValue", s(mt.service)),
                ],
            );
            x.empty(
                "ArgumentAssignment",
                &[
                    ("argumentName", s("subtype")),
                    ("argumentValue", s(mt.subtype)),
                ],
            );
            x.close("ArgumentAssignmentList");
            x.close("BaseMetaCommand");
            let arguments: Vec<_> = entries
                .iter()
                .filter_map(|e| match e {
                    CommandEntry::Argument { name: arg, .. } => Some(arg.clone()),
                    CommandEntry::Fixed { .. } => None,
                })
                .collect();
            if !arguments.is_empty() {
                x.open("ArgumentList", &[]);
                for arg in &arguments {
                    x.empty(
                        "Argument",
                        &[
                            ("name", arg.clone()),
                            ("argumentTypeRef", format!("{name}_{arg}_type")),
                        ],
                    );
                }
                x.close("ArgumentList");
            }
            x.open("CommandContainer", &[("name", name.clone())]);
            x.open("EntryList", &[]);
            for e in &entries {
                match e {
                    CommandEntry::Argument { name: arg, .. } => {
                        x.empty("ArgumentRefEntry", &[("argumentRef", arg.clone())]);
                    }
                    CommandEntry::Fixed {
                        name: f,
                        value,
                        bits,
                    } => {
                        let hex = format!("{value:0width$X}", width = bits.div_ceil(8) * 2);
                        x.empty(
                            "FixedValueEntry",
                            &[
                                ("name", f.clone()),
                                ("binaryValue", hex),
                                ("sizeInBits", s(bits)),
                            ],
                        );
                    }
                }
            }
            x.close("EntryList");
            x.empty("BaseContainer", &[("containerRef", s("pus_tc"))]);
            x.close("CommandContainer");
            x.open("VerifierSet", &[]);
            verifier(
                x,
                "AcceptedVerifier",
                1,
                "/IPU/acceptance_failure/failure_code",
                10,
            );
            if starts {
                verifier(
                    x,
                    "ExecutionVerifier",
                    3,
                    "/IPU/start_failure/failure_code",
                    60,
                );
            }
            verifier(
                x,
                "CompleteVerifier",
                7,
                "/IPU/completion_failure/failure_code",
                120,
            );
            x.close("VerifierSet");
            x.close("MetaCommand");
        }));
    }
}
