//! The workspace's `Dockerfile` builds the tools image the job scripts name, and its binaries
//! run in it. Needs a container engine whose daemon answers (docker, else podman); without one
//! the test prints a note and passes, in CI too (CI does not depend on a container engine). A
//! usable engine must also reach the base images' registry: the build pulls them.

use std::path::Path;
use std::process::{Command, Stdio};

/// The first engine whose server answers.
fn engine() -> Option<&'static str> {
    ["docker", "podman"].into_iter().find(|engine| {
        Command::new(engine)
            .args(["version", "--format", "{{.Server.Version}}"])
            .stdin(Stdio::null())
            .output()
            .is_ok_and(|o| o.status.success() && !o.stdout.trim_ascii().is_empty())
    })
}

/// Runs `engine args` and returns its stdout; panics with its stderr if it fails.
fn run(engine: &str, args: &[&str]) -> String {
    let out = Command::new(engine)
        .args(args)
        .stdin(Stdio::null())
        .output()
        .expect("the engine runs");
    assert!(
        out.status.success(),
        "{engine} {}: {}",
        args.join(" "),
        String::from_utf8_lossy(&out.stderr)
    );
    String::from_utf8_lossy(&out.stdout).into_owned()
}

/// Removes the test's image however the test ends.
struct Image<'a> {
    engine: &'a str,
    tag: String,
}

impl Drop for Image<'_> {
    fn drop(&mut self) {
        let _ = Command::new(self.engine)
            .args(["image", "rm", "--force", &self.tag])
            .output();
    }
}

#[test]
fn the_tools_image_builds_and_runs_its_binaries() {
    let workspace = Path::new(env!("CARGO_MANIFEST_DIR")).join("../..");
    let job = std::fs::read_to_string(workspace.join("tools/jobs/campaign-k8s.yaml")).unwrap();
    assert!(
        job.contains("image: hera-ipu-tools:latest"),
        "the job names the image the Dockerfile's header documents"
    );
    let dockerfile = std::fs::read_to_string(workspace.join("Dockerfile")).unwrap();
    assert!(dockerfile.contains("docker build -t hera-ipu-tools:latest ."));

    let Some(engine) = engine() else {
        ipu_client::interop::skipped(
            "no container engine whose daemon answers (docker, podman): the Dockerfile was not built",
        );
        return;
    };
    let image = Image {
        engine,
        tag: format!("hera-ipu-tools:test-{}", std::process::id()),
    };
    let context = workspace.to_str().expect("a UTF-8 path");
    run(engine, &["build", "--tag", &image.tag, context]);
    let version = run(engine, &["run", "--rm", &image.tag, "ipu", "--version"]);
    assert_eq!(version.trim(), format!("ipu {}", env!("CARGO_PKG_VERSION")));
    let service = run(
        engine,
        &["run", "--rm", &image.tag, "ipu-service", "--version"],
    );
    assert!(service.starts_with("ipu-service "), "{service}");
    // The job's own command line parses in the image (its shell, the campaign options).
    let help = run(
        engine,
        &[
            "run",
            "--rm",
            &image.tag,
            "/bin/sh",
            "-c",
            "ipu campaign --help",
        ],
    );
    assert!(help.contains("--shard"), "{help}");
}
