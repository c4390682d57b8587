//! The `ipu-service` binary as an operator runs it: JSON logs whose lines carry the TC's APID,
//! sequence count, message type and image ID, and a link event's link and peer, as JSON fields;
//! and an orderly stop on SIGTERM.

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
