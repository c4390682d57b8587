//! The campaign job scripts of `tools/jobs/`: the Slurm array script's body, run as a plain shell
//! with the array variables set and a stand-in `ipu` on the PATH that records its arguments, and
//! the Kubernetes indexed Job's command, expanded for a completion index. Each must run `ipu
//! campaign` on its own shard of the job's shard count, into its own folder, with arguments the
//! real `ipu campaign` parser accepts.

use std::path::Path;
use std::process::Command;

use clap::Parser;
use ipu_tools::campaign::Shard;
use ipu_tools::cli::campaign::{Args, CampaignAlgorithm};
use ipu_tools::cli::scene::Scenario;

#[derive(Parser)]
struct Campaign {
    #[command(flatten)]
    args: Args,
}

const JOBS: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/../jobs");

/// `argv` (`campaign ...`) through the real parser of `ipu campaign`; checks the shard and the
/// output folder, and returns the arguments.
fn parse_campaign(argv: &[String], index: usize, count: usize, out: &str) -> Args {
    assert_eq!(
        argv.first().map(String::as_str),
        Some("campaign"),
        "{argv:?}"
    );
    let parsed = Campaign::try_parse_from(argv)
        .unwrap_or_else(|e| panic!("ipu campaign refuses {argv:?}: {e}"))
        .args;
    assert!(parsed.command.is_none(), "a run, not a merge");
    let run = &parsed.run;
    assert_eq!(run.shard.parse::<Shard>().unwrap(), Shard { index, count });
    assert_eq!(run.out, Path::new(out));
    parsed
}

#[test]
fn the_slurm_script_runs_its_array_task_s_shard() {
    let script = Path::new(JOBS).join("campaign-slurm.sh");
    let text = std::fs::read_to_string(&script).unwrap();
    // The array it asks Slurm for is the shard count it falls back on.
    assert!(text.contains("#SBATCH --array=0-19"), "{text}");
    assert!(text.contains("SLURM_ARRAY_TASK_COUNT:-20"), "{text}");

    let dir = tempfile::tempdir().unwrap();
    let bin = dir.path().join("bin");
    std::fs::create_dir(&bin).unwrap();
    let fake = bin.join("ipu");
    // The stand-in `ipu`: one argument per line, into the file the test reads.
    std::fs::write(
        &fake,
        "#!/bin/sh\nfor a in \"$@\"; do echo \"$a\"; done > \"$IPU_ARGS\"\n",
    )
    .unwrap();
    Command::new("chmod").arg("+x").arg(&fake).status().unwrap();
    let path = format!("{}:{}", bin.display(), std::env::var("PATH").unwrap());
    let args_file = dir.path().join("args");
    let sh = |task: Option<&str>, count: Option<&str>| {
        let mut command = Command::new("bash");
        command
            .arg(&script)
            .current_dir(dir.path())
            .env("PATH", &path)
            .env("IPU_ARGS", &args_file)
            .env_remove("SLURM_ARRAY_TASK_ID")
            .env_remove("SLURM_ARRAY_TASK_COUNT")
            .env_remove("SLURM_CPUS_PER_TASK");
        if let Some(task) = task {
            command.env("SLURM_ARRAY_TASK_ID", task);
        }
        if let Some(count) = count {
            command.env("SLURM_ARRAY_TASK_COUNT", count);
        }
        command.output().unwrap()
    };

    let out = sh(Some("7"), None);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let argv: Vec<String> = std::fs::read_to_string(&args_file)
        .unwrap()
        .lines()
        .map(String::from)
        .collect();
    let parsed = parse_campaign(&argv, 7, 20, "runs/mc/shard-7");
    let run = &parsed.run;
    assert_eq!(run.scene.scenario, Scenario::MonteCarlo);
    assert_eq!((run.scene.frames, run.scene.seed), (Some(2000), Some(42)));
    assert_eq!(run.algorithm, CampaignAlgorithm::ThresholdCentroid);

    // A smaller array: the count Slurm gives wins.
    let out = sh(Some("2"), Some("4"));
    assert!(out.status.success());
    let argv: Vec<String> = std::fs::read_to_string(&args_file)
        .unwrap()
        .lines()
        .map(String::from)
        .collect();
    parse_campaign(&argv, 2, 4, "runs/mc/shard-2");

    // Outside an array task it stops before running anything, and says why.
    std::fs::remove_file(&args_file).unwrap();
    let out = sh(None, None);
    assert!(!out.status.success());
    assert!(
        String::from_utf8_lossy(&out.stderr).contains("run as a Slurm array task"),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    assert!(!args_file.exists(), "ipu was not run");
}

/// The value of `key: N` at the start of a line of `text`.
fn number(text: &str, key: &str) -> usize {
    text.lines()
        .find_map(|l| l.trim().strip_prefix(key))
        .and_then(|v| v.trim().parse().ok())
        .unwrap_or_else(|| panic!("no {key} in the Job"))
}

#[test]
fn the_kubernetes_job_runs_one_shard_per_completion_index() {
    let text = std::fs::read_to_string(Path::new(JOBS).join("campaign-k8s.yaml")).unwrap();
    assert!(text.contains("kind: Job") && text.contains("completionMode: Indexed"));
    let completions = number(&text, "completions:");
    assert_eq!(number(&text, "parallelism:"), completions);
    assert!(text.contains(r#"command: ["/bin/sh", "-c"]"#), "{text}");
    // The folded scalar (`- >-`) under `args:`: its lines joined by spaces.
    let lines: Vec<&str> = text.lines().collect();
    let start = lines
        .iter()
        .position(|l| l.trim() == "- >-")
        .expect("the shell command under args")
        + 1;
    let indent = lines[start].len() - lines[start].trim_start().len();
    let command: Vec<&str> = lines[start..]
        .iter()
        .take_while(|l| l.len() - l.trim_start().len() >= indent && !l.trim().is_empty())
        .map(|l| l.trim())
        .collect();
    let command = command.join(" ");
    // Run by /bin/sh with the index Kubernetes sets, `ipu` standing in as `echo`.
    let index = 5;
    let out = Command::new("/bin/sh")
        .arg("-c")
        .arg(format!(
            "ipu() {{ for a in \"$@\"; do echo \"$a\"; done; }}; {command}"
        ))
        .env("JOB_COMPLETION_INDEX", index.to_string())
        .output()
        .unwrap();
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let argv: Vec<String> = String::from_utf8(out.stdout)
        .unwrap()
        .lines()
        .map(String::from)
        .collect();
    let parsed = parse_campaign(&argv, index, completions, "/runs/mc/shard-5");
    assert_eq!(parsed.run.scene.scenario, Scenario::MonteCarlo);
}
