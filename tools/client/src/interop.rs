//! Running an independent Python decoder (tests/python/requirements*.txt) from a Rust test: the
//! script prints one JSON object; exit code 3 means a Python module (or Java, for Yamcs) is missing.

use std::io::Write;
use std::path::Path;

use serde_json::Value;

/// Runs `python3 SCRIPT ARGS...` and returns its JSON output. Returns `None` (after a loud note)
/// when Python or one of its modules is missing, unless the `CI` environment variable is set, in
/// which case that panics: CI must run every interop test. Panics if the script fails.
pub fn run_python_json(script: &Path, args: &[&str]) -> Option<Value> {
    let in_ci = std::env::var_os("CI").is_some();
    let output = match std::process::Command::new("python3")
        .arg(script)
        .args(args)
        .output()
    {
        Ok(o) => o,
        Err(e) => {
            assert!(!in_ci, "python3 not runnable in CI: {e}");
            skipped(&format!(
                "python3 not found ({e}); {} did not run",
                script.display()
            ));
            return None;
        }
    };
    if output.status.code() == Some(3) {
        let why = String::from_utf8_lossy(&output.stderr);
        assert!(!in_ci, "missing in CI: {why}");
        skipped(&format!(
            "{}; .ci/run installs what the interop tests need (tests/python/requirements*.txt, a \
             Java runtime for Yamcs)",
            why.trim()
        ));
        return None;
    }
    assert!(
        output.status.success(),
        "{} failed: {}",
        script.display(),
        String::from_utf8_lossy(&output.stderr)
    );
    Some(serde_json::from_slice(&output.stdout).expect("the script prints one JSON object"))
}

/// The note of a skipped test, written to the process's stderr itself: the test harness
/// captures `eprintln!` of a passing test, and a silent skip would read as a pass.
pub fn skipped(why: &str) {
    let _ = writeln!(std::io::stderr(), "\n!!!!! NOTE: test SKIPPED: {why}\n");
}
