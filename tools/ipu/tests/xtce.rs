//! The mission database for Yamcs: the shipped `ground/yamcs/mdb/ipu.xml` is exactly what
//! `ipu xtce` writes, it says what `docs/icd.md` says (message types, HK fields, parameters and
//! their ranges), and it is valid against the XTCE 1.2 schema (an independent validator in
//! Python, `tests/python/xtce_schema.py`).

use std::path::{Path, PathBuf};
use std::process::Command;

use roxmltree::{Document, Node};

fn workspace() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../..")
}

fn generated() -> String {
    let out = Command::new(env!("CARGO_BIN_EXE_ipu"))
        .arg("xtce")
        .output()
        .expect("ipu runs");
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    String::from_utf8(out.stdout).expect("UTF-8")
}

#[test]
fn the_shipped_database_is_what_the_generator_writes() {
    let dir = tempfile::tempdir().unwrap();
    let file = dir.path().join("ipu.xml");
    let status = Command::new(env!("CARGO_BIN_EXE_ipu"))
        .args(["xtce", "-o"])
        .arg(&file)
        .status()
        .expect("ipu runs");
    assert!(status.success());
    let written = std::fs::read_to_string(&file).unwrap();
    assert_eq!(written, generated(), "-o and stdout give the same document");
    let shipped = std::fs::read_to_string(workspace().join("ground/yamcs/mdb/ipu.xml")).unwrap();
    assert!(
        shipped == written,
        "ground/yamcs/mdb/ipu.xml is not what the generator writes: regenerate it with \
         `cargo run -p ipu-tools --bin ipu -- xtce -o ground/yamcs/mdb/ipu.xml`"
    );
}

#[test]
fn an_unwritable_output_is_exit_code_2_with_one_line() {
    let out = Command::new(env!("CARGO_BIN_EXE_ipu"))
        .args(["xtce", "-o", "/nonexistent-folder/ipu.xml"])
        .output()
        .expect("ipu runs");
    assert_eq!(out.status.code(), Some(2));
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(
        err.starts_with("ipu xtce: cannot write /nonexistent-folder/ipu.xml")
            && err.lines().count() == 1,
        "{err}"
    );
}

/// The rows of the `docs/icd.md` table whose header starts with `first_header`.
fn icd_table(first_header: &str) -> Vec<Vec<String>> {
    let icd = std::fs::read_to_string(workspace().join("docs/icd.md")).unwrap();
    let cells = |line: &str| -> Vec<String> {
        line.trim()
            .trim_matches('|')
            .split('|')
            .map(|c| c.trim().trim_matches('`').to_string())
            .collect()
    };
    let mut lines = icd.lines().skip_while(|l| {
        !l.starts_with('|') || cells(l).first().map(String::as_str) != Some(first_header)
    });
    assert!(
        lines.next().is_some(),
        "no table '{first_header}' in docs/icd.md"
    );
    lines
        .skip(1)
        .take_while(|l| l.starts_with('|'))
        .map(cells)
        .collect()
}

fn named<'a, 'i>(root: Node<'a, 'i>, tag: &str, name: &str) -> Vec<Node<'a, 'i>> {
    root.descendants()
        .filter(|n| n.has_tag_name(tag) && n.attribute("name") == Some(name))
        .collect()
}

/// The space system named `name` directly under the root.
fn system<'a, 'i>(doc: &'a Document<'i>, name: &str) -> Node<'a, 'i> {
    doc.root_element()
        .children()
        .find(|n| n.has_tag_name("SpaceSystem") && n.attribute("name") == Some(name))
        .unwrap_or_else(|| panic!("no space system {name}"))
}

/// The type of parameter `name` declared in `system`: its element and the type name.
fn parameter_type<'a, 'i>(system: Node<'a, 'i>, name: &str) -> Node<'a, 'i> {
    let parameter = system
        .descendants()
        .find(|n| n.has_tag_name("Parameter") && n.attribute("name") == Some(name))
        .unwrap_or_else(|| panic!("no parameter {name}"));
    let type_name = parameter.attribute("parameterTypeRef").unwrap();
    system
        .descendants()
        .find(|n| n.attribute("name") == Some(type_name) && n.tag_name().name().ends_with("Type"))
        .unwrap_or_else(|| panic!("no type {type_name}"))
}

/// The wire size in bits of a type element, from its data encoding.
fn encoded_bits(ty: Node<'_, '_>) -> u32 {
    ty.descendants()
        .find(|n| n.tag_name().name().ends_with("DataEncoding"))
        .and_then(|e| e.attribute("sizeInBits"))
        .and_then(|b| b.parse().ok())
        .unwrap_or_else(|| panic!("no encoding size in {:?}", ty.attribute("name")))
}

fn icd_bits(icd_type: &str) -> u32 {
    match icd_type {
        "u8" | "bool" => 8,
        "u16" => 16,
        "u32" | "f32" => 32,
        other => panic!("ICD type {other}"),
    }
}

#[test]
fn the_database_says_what_the_icd_says() {
    let xml = generated();
    let doc = Document::parse(&xml).expect("well-formed XML");
    let root = doc.root_element();
    assert_eq!(
        root.tag_name().namespace(),
        Some("http://www.omg.org/spec/XTCE/20180204")
    );

    // Every message type: a container restricted to its service and subtype (TM), or a
    // meta-command assigning them (TC).
    let message_types = icd_table("message type");
    assert!(message_types.len() >= 30);
    for row in &message_types {
        let (service, subtype) = row[0].split_once(',').unwrap();
        let name = ipu_tools::xtce::snake(&row[2]);
        let restricted = |n: &Node<'_, '_>, parameter: &str, value: &str| {
            n.descendants().any(|c| {
                c.has_tag_name("Comparison")
                    && c.attribute("parameterRef") == Some(parameter)
                    && c.attribute("value") == Some(value)
            })
        };
        if row[1] == "TM" {
            let container = named(system(&doc, &name), "SequenceContainer", &name);
            assert_eq!(container.len(), 1, "{row:?}");
            assert!(
                restricted(&container[0], "/IPU/pus_service", service)
                    && restricted(&container[0], "/IPU/pus_subtype", subtype),
                "{row:?}"
            );
        } else {
            let assigns = |n: &Node<'_, '_>, argument: &str, value: &str| {
                n.descendants().any(|c| {
                    c.has_tag_name("ArgumentAssignment")
                        && c.attribute("argumentName") == Some(argument)
                        && c.attribute("argumentValue") == Some(value)
                })
            };
            let commands: Vec<_> = root
                .descendants()
                .filter(|n| {
                    n.has_tag_name("MetaCommand")
                        && assigns(n, "service", service)
                        && assigns(n, "subtype", subtype)
                })
                .collect();
            assert!(!commands.is_empty(), "no meta-command for {row:?}");
        }
    }

    // The HK structure: every field of the ICD's table, in its size.
    let ipu_status = system(&doc, "housekeeping_report")
        .children()
        .find(|n| n.attribute("name") == Some("ipu_status"))
        .expect("the IPU status structure");
    let hk = icd_table("HK field");
    assert!(hk.len() >= 15);
    for row in &hk {
        let ty = parameter_type(ipu_status, &row[0]);
        assert_eq!(encoded_bits(ty), icd_bits(&row[1]), "{row:?}");
    }

    // The parameters: a value in 20,2 of each, in its type, and a set command checking its range.
    let report = system(&doc, "parameter_value_report");
    let parameters = icd_table("parameter ID");
    assert!(parameters.len() >= 20);
    for row in &parameters {
        let (name, icd_type, min, max) = (&row[1], &row[2], &row[3], &row[4]);
        let ty = parameter_type(report, name);
        assert_eq!(encoded_bits(ty), icd_bits(icd_type), "{row:?}");
        let expected_tag = match icd_type.as_str() {
            "f32" => "FloatParameterType",
            "bool" => "BooleanParameterType",
            _ => "IntegerParameterType",
        };
        assert_eq!(ty.tag_name().name(), expected_tag, "{row:?}");
        let command = format!("set_parameter_{name}");
        assert_eq!(named(root, "MetaCommand", &command).len(), 1, "{command}");
        let id = u32::from_str_radix(row[0].trim_start_matches("0x"), 16).unwrap();
        let arg_type = named(
            root,
            &argument_tag(icd_type),
            &format!("{command}_value_type"),
        );
        assert_eq!(arg_type.len(), 1, "{command}");
        if icd_type != "bool" {
            let range = arg_type[0]
                .descendants()
                .find(|n| n.has_tag_name("ValidRange"))
                .unwrap_or_else(|| panic!("{command}: no range"));
            let bound = |a: &str| range.attribute(a).unwrap().parse::<f64>().unwrap();
            assert_eq!(
                bound("minInclusive"),
                min.parse::<f64>().unwrap(),
                "{command}"
            );
            assert_eq!(
                bound("maxInclusive"),
                max.parse::<f64>().unwrap(),
                "{command}"
            );
        }
        // The ID is a fixed value of the command's container.
        let fixed = named(root, "MetaCommand", &command)[0]
            .descendants()
            .find(|n| {
                n.has_tag_name("FixedValueEntry") && n.attribute("name") == Some("parameter_id")
            })
            .and_then(|n| n.attribute("binaryValue"))
            .map(|v| u32::from_str_radix(v, 16).unwrap());
        assert_eq!(fixed, Some(id), "{command}");
    }
}

fn argument_tag(icd_type: &str) -> String {
    match icd_type {
        "f32" => "FloatArgumentType",
        "bool" => "BooleanArgumentType",
        _ => "IntegerArgumentType",
    }
    .to_string()
}

#[test]
fn the_database_is_valid_xtce_1_2() {
    let dir = tempfile::tempdir().unwrap();
    let file = dir.path().join("ipu.xml");
    std::fs::write(&file, generated()).unwrap();
    let script = workspace().join("tests/python/xtce_schema.py");
    let Some(result) = ipu_client::interop::run_python_json(&script, &[file.to_str().unwrap()])
    else {
        return;
    };
    assert_eq!(result["schema_version"], "1.2", "{result}");
    assert_eq!(result["errors"], serde_json::json!([]), "{result}");
    // The validator does find errors: the same document with an element the schema lacks.
    let broken = dir.path().join("broken.xml");
    std::fs::write(
        &broken,
        generated().replacen("<UnitSet/>", "<UnitSet/><Colour/>", 1),
    )
    .unwrap();
    let result =
        ipu_client::interop::run_python_json(&script, &[broken.to_str().unwrap()]).unwrap();
    assert_eq!(
        result["errors"].as_array().map(Vec::len),
        Some(1),
        "{result}"
    );
}
