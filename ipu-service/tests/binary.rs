//! The `ipu-service` binary as an operator runs it: JSON logs whose lines carry the TC's APID,
//! sequence count, message type and image ID, and a link event's link and peer, as JSON fields;
//! an orderly stop on SIGTERM; `--print-config` with `--config` and `--profile`; a service
//! started from a configuration file that makes the raw-CCSDS port (`--raw-ccsds`) a command
//! port, commanded through it with PUS TCs whose answers show the file's and the profile's
//! settings.

use std::io::{BufRead, BufReader};
use std::net::SocketAddr;
use std::process::{Child, ChildStdout, Command, Stdio};
use std::time::Duration;

use pus::ids::MessageType;
use pus::tc::{TcBuilder, Telecommand};
use serde_json::Value;
use transport::client::{ClientConfig, SpwClient};

struct Service {
    child: Child,
    lines: std::io::Lines<BufReader<ChildStdout>>,
    /// Lines read past while looking for another message, in order.
    backlog: Vec<Value>,
}

impl Service {
    fn start() -> Self {
        Self::start_with(&[])
    }

    /// The service on free loopback ports with JSON logs, and `extra` arguments.
    fn start_with(extra: &[&str]) -> Self {
        let mut child = Command::new(env!("CARGO_BIN_EXE_ipu-service"))
            .args([
                "--nominal",
                "127.0.0.1:0",
                "--redundant",
                "127.0.0.1:0",
                "--no-hk",
                "--log",
                "json",
            ])
            .args(extra)
            .env("RUST_LOG", "ipu_service=debug")
            .stdout(Stdio::piped())
            .spawn()
            .expect("the binary starts");
        let lines = BufReader::new(child.stdout.take().expect("piped")).lines();
        Self {
            child,
            lines,
            backlog: Vec::new(),
        }
    }

    /// The next JSON log line (the test fails if the process ends first).
    fn next_line(&mut self) -> Value {
        let line = self
            .lines
            .next()
            .expect("the service is still logging")
            .expect("stdout readable");
        serde_json::from_str(&line).unwrap_or_else(|e| panic!("not JSON ({e}): {line}"))
    }

    /// The first line logged with `message`, read already or not.
    fn until(&mut self, message: &str) -> Value {
        if let Some(at) = self
            .backlog
            .iter()
            .position(|l| l["fields"]["message"] == message)
        {
            return self.backlog.remove(at);
        }
        loop {
            let line = self.next_line();
            if line["fields"]["message"] == message {
                return line;
            }
            self.backlog.push(line);
        }
    }
}

impl Drop for Service {
    fn drop(&mut self) {
        let _ = self.child.kill();
    }
}

#[test]
fn json_logs_carry_the_tc_identity_and_link_fields_and_sigterm_stops_the_service() {
    let mut service = Service::start();
    let listening = service.until("IPU listening");
    let nominal: SocketAddr = listening["fields"]["nominal"]
        .as_str()
        .expect("nominal address field")
        .parse()
        .expect("an address");

    let runtime = tokio::runtime::Builder::new_current_thread()
        .enable_all()
        .build()
        .unwrap();
    runtime.block_on(async {
        let mut obc = SpwClient::connect(nominal, ClientConfig::default())
            .await
            .expect("link connects");
        // Deleting an image that is not stored: refused with an acceptance failure (1,2).
        let tc = TcBuilder::new(321, 0x42)
            .build(&Telecommand::DeleteImage { image_id: 77 })
            .unwrap();
        obc.send_packet(&tc).await.unwrap();
        // Read TM until the refusal, so its log lines are written.
        loop {
            let packet = tokio::time::timeout(Duration::from_secs(30), obc.recv_packet())
                .await
                .expect("the IPU answers")
                .expect("link open");
            let tm = pus::tm::parse_tm(&packet).expect("valid TM");
            if tm.header.message_type == MessageType::ACCEPTANCE_FAILURE {
                break;
            }
        }
    });

    // The link-up event: its data are JSON fields, not Rust debug text in one string.
    let up = service.until("link event");
    let fields = &up["fields"];
    assert_eq!(fields["event"], "up", "{up}");
    assert_eq!(fields["link"], "nominal", "{up}");
    let peer: SocketAddr = fields["peer"]
        .as_str()
        .expect("peer field")
        .parse()
        .expect("the peer is an address");
    assert!(peer.ip().is_loopback() && peer.port() != 0, "{up}");

    let line = service.until("TC");
    let span = &line["span"];
    assert_eq!(span["name"], "tc");
    assert_eq!(span["apid"], 0x065);
    assert_eq!(span["seq"], 321);
    assert_eq!(span["message_type"], "TC/TM[8,1]");
    assert_eq!(span["image_id"], 77);

    let status = sigterm(&mut service.child);
    assert!(
        status.success(),
        "SIGTERM ends the service cleanly: {status}"
    );
    service.until("IPU stopped");
}

/// Sends SIGTERM through the `kill` utility (no libc binding needed) and waits for the exit.
fn sigterm(child: &mut Child) -> std::process::ExitStatus {
    let pid = child.id().to_string();
    let sent = Command::new("kill")
        .args(["-TERM", &pid])
        .status()
        .expect("kill runs");
    assert!(sent.success());
    child.wait().expect("the service exits")
}

/// `ipu-service ARGS` to its end: exit status, stdout, stderr.
fn run(args: &[&str]) -> (std::process::ExitStatus, String, String) {
    let out = Command::new(env!("CARGO_BIN_EXE_ipu-service"))
        .args(args)
        .output()
        .expect("the binary runs");
    (
        out.status,
        String::from_utf8(out.stdout).unwrap(),
        String::from_utf8(out.stderr).unwrap(),
    )
}

#[test]
fn print_config_shows_the_file_the_flags_and_the_profile() {
    use clamb_core::config::ClambConfig;
    use ipu_service::ServiceConfig;

    let dir = tempfile::tempdir().unwrap();
    let file = dir.path().join("ipu.toml");
    std::fs::write(
        &file,
        "[storage]\nimage_slots = 7\n[links]\nraw_ccsds_commanding = true\n\
         [clamb]\nradius_count = 11\n",
    )
    .unwrap();
    let file_s = file.to_str().unwrap();
    let (status, printed, stderr) = run(&["--config", file_s, "--no-hk", "--print-config"]);
    assert!(status.success(), "{stderr}");
    let config: ServiceConfig = toml::from_str(&printed).expect("the printed file parses");
    let mut expected = ServiceConfig::default();
    expected.storage.image_slots = 7;
    expected.links.raw_ccsds_commanding = true;
    expected.clamb.radius_count = 11;
    expected.timing.hk_enabled = false;
    assert_eq!(config, expected);
    // What it prints is a configuration file that gives itself back.
    let again = dir.path().join("printed.toml");
    std::fs::write(&again, &printed).unwrap();
    let (status, reprinted, _) = run(&["--config", again.to_str().unwrap(), "--print-config"]);
    assert!(status.success());
    assert_eq!(reprinted, printed);

    // The flight profile: CLAMB's flight preset (binned by 2), the rest as it was.
    let (status, printed, stderr) = run(&["--profile", "flight", "--print-config"]);
    assert!(status.success(), "{stderr}");
    let config: ServiceConfig = toml::from_str(&printed).unwrap();
    assert_eq!(config.clamb, ClambConfig::flight());
    assert_eq!(config.clamb.binning, 2);
    assert_eq!(
        ServiceConfig {
            clamb: ClambConfig::default(),
            ..config
        },
        ServiceConfig::default()
    );

    // Bad input: a message naming what is wrong, a failure exit, no configuration printed.
    let (status, printed, stderr) = run(&["--profile", "orbit", "--print-config"]);
    assert!(!status.success() && printed.is_empty());
    assert!(stderr.contains("unknown profile 'orbit'"), "{stderr}");
    let missing = dir.path().join("missing.toml");
    let (status, _, stderr) = run(&["--config", missing.to_str().unwrap(), "--print-config"]);
    assert!(!status.success());
    assert!(stderr.contains("missing.toml"), "{stderr}");
    std::fs::write(&file, "[storage]\nimage_slots = 0\n").unwrap();
    let (status, _, stderr) = run(&["--config", file_s, "--print-config"]);
    assert!(!status.success());
    assert!(stderr.contains("storage.image_slots"), "{stderr}");
}

/// TM from the raw-CCSDS port until `wanted` (the test fails after 30 s).
fn raw_until(
    runtime: &tokio::runtime::Runtime,
    ground: &mut transport::client::RawCcsdsClient,
    mut wanted: impl FnMut(&pus::tm::ParsedTm) -> bool,
) -> Vec<pus::tm::ParsedTm> {
    runtime.block_on(async {
        let mut seen = Vec::new();
        loop {
            let packet = tokio::time::timeout(Duration::from_secs(30), ground.recv_packet())
                .await
                .expect("the IPU answers on the ground port")
                .expect("readable")
                .expect("the port stays open");
            let tm = pus::tm::parse_tm(&packet).expect("valid TM");
            let done = wanted(&tm);
            seen.push(tm);
            if done {
                return seen;
            }
        }
    })
}

#[test]
fn a_config_file_makes_the_raw_port_a_command_port_with_its_settings() {
    use pus::params::{ParamId, ParamValue};
    use pus::tm::TmReport;

    let dir = tempfile::tempdir().unwrap();
    let file = dir.path().join("ipu.toml");
    // Commanding on the ground port, and a packet store of 4 packets (HK shows it).
    std::fs::write(
        &file,
        "[links]\nraw_ccsds_commanding = true\n[packet_store]\nmax_packets = 4\n",
    )
    .unwrap();
    let mut service = Service::start_with(&[
        "--config",
        file.to_str().unwrap(),
        "--raw-ccsds",
        "127.0.0.1:0",
        "--profile",
        "flight",
    ]);
    let listening = service.until("IPU listening");
    // `raw_ccsds` is logged as an optional address: "Some(127.0.0.1:PORT)".
    let raw = listening["fields"]["raw_ccsds"]
        .as_str()
        .expect("raw_ccsds field");
    let raw: SocketAddr = raw
        .strip_prefix("Some(")
        .and_then(|a| a.strip_suffix(')'))
        .unwrap_or_else(|| panic!("the raw port is open: {raw}"))
        .parse()
        .unwrap();

    let runtime = tokio::runtime::Builder::new_current_thread()
        .enable_all()
        .build()
        .unwrap();
    let mut ground = runtime
        .block_on(transport::client::RawCcsdsClient::connect(raw))
        .unwrap();
    let source = 0x0777;
    // Sends `tc` on the ground port; its request ID.
    let send = |ground: &mut transport::client::RawCcsdsClient, seq: u16, tc: &Telecommand| {
        let packet = TcBuilder::new(seq, source).build(tc).unwrap();
        let id = pus::packet::RequestId(packet[..4].try_into().unwrap());
        runtime.block_on(ground.send_packet(packet.into())).unwrap();
        id
    };
    let completed = |id| {
        move |tm: &pus::tm::ParsedTm| tm.report == TmReport::CompletionSuccess { request_id: id }
    };

    // 17,1: 1,1, 17,2 and 1,7 to this source, on the ground port.
    let ping = send(&mut ground, 1, &Telecommand::Ping);
    let seen = raw_until(&runtime, &mut ground, completed(ping));
    let answers: Vec<_> = seen
        .iter()
        .filter(|tm| tm.header.destination_id == source)
        .collect();
    assert_eq!(
        answers
            .iter()
            .map(|tm| tm.header.message_type)
            .collect::<Vec<_>>(),
        [
            MessageType::ACCEPTANCE_SUCCESS,
            MessageType::ARE_YOU_ALIVE_REPORT,
            MessageType::COMPLETION_SUCCESS
        ]
    );

    // 20,1: the flight profile's binning is the BINNING parameter.
    let report = send(
        &mut ground,
        2,
        &Telecommand::ReportParameters {
            ids: vec![ParamId::Binning, ParamId::RadiusFactorCount],
        },
    );
    let seen = raw_until(&runtime, &mut ground, completed(report));
    let values = seen
        .iter()
        .find_map(|tm| match &tm.report {
            TmReport::ParameterReport(values) => Some(values.clone()),
            _ => None,
        })
        .expect("a 20,2");
    assert_eq!(
        values,
        [
            (ParamId::Binning, ParamValue::U8(2)),
            (ParamId::RadiusFactorCount, ParamValue::U16(9))
        ]
    );

    // 3,27: the packet store holds the configured 4 packets, and dropped the others.
    let hk = send(
        &mut ground,
        3,
        &Telecommand::HkOneShot {
            structure_ids: vec![1],
        },
    );
    let seen = raw_until(&runtime, &mut ground, completed(hk));
    let status = seen
        .iter()
        .find_map(|tm| match tm.report {
            TmReport::Housekeeping(s) => Some(s),
            _ => None,
        })
        .expect("a 3,25");
    assert_eq!(status.tm_stored, 4, "{status:?}");
    assert_eq!(
        status.tm_store_dropped,
        status.tms_sent - 1 - 4,
        "{status:?}"
    );
    assert_eq!(status.tcs_accepted, 3);
    assert_eq!(
        status.packets_discarded, 0,
        "TCs on the port are not discarded"
    );

    let status = sigterm(&mut service.child);
    assert!(status.success(), "{status}");
}
