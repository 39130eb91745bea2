//! `jamb run` off a terminal prints phase changes and recoveries, one line each, and with
//! `-v` every status change as well; the report goes to standard output.

use std::process::Command;

/// Runs the door tree on the default home with a gripper slippery enough (3 slips a metre
/// held, the opening about a metre) that it slips whatever the run draws; the tree recovers.
fn run(extra: &[&str]) -> (String, String) {
    let dir = std::env::temp_dir().join(format!(
        "jamb-run-progress-{}-{}",
        std::process::id(),
        extra.len()
    ));
    std::fs::create_dir_all(&dir).unwrap();
    let root = std::path::Path::new(env!("CARGO_MANIFEST_DIR"));
    let home = std::fs::read_to_string(root.join("config/worlds/default.yaml")).unwrap();
    let world = dir.join("slippery.yaml");
    std::fs::write(
        &world,
        format!("{home}\ngripper:\n  slip_rate_per_metre: 3.0\n"),
    )
    .unwrap();
    let output = Command::new(env!("CARGO_BIN_EXE_jamb"))
        .current_dir(root)
        .env("JAMB_DATA_DIR", dir.join("data"))
        .args(["run", "trees/open_door.yaml", "--world"])
        .arg(&world)
        .args(extra)
        .output()
        .unwrap();
    let _ = std::fs::remove_dir_all(&dir);
    let stderr = String::from_utf8_lossy(&output.stderr).into_owned();
    assert!(output.status.success(), "{stderr}");
    (String::from_utf8_lossy(&output.stdout).into_owned(), stderr)
}

#[test]
fn off_a_terminal_only_phases_and_recoveries_are_printed() {
    let (stdout, stderr) = run(&[]);
    let lines: Vec<&str> = stderr.lines().collect();
    assert!(
        lines
            .iter()
            .all(|l| l.contains("] phase: ") || l.contains("] fault ")),
        "{stderr}"
    );
    let phases: Vec<&str> = lines
        .iter()
        .filter_map(|l| l.split("] phase: ").nth(1))
        .collect();
    for step in ["GraspHandle", "recover_slips", "RecordSemanticMap"] {
        assert!(phases.contains(&step), "{phases:?}");
    }
    assert!(
        lines.iter().any(|l| l.contains("] fault 1: ")),
        "the first recovery is numbered 1: {stderr}"
    );
    assert!(
        lines
            .iter()
            .any(|l| l.contains("] fault ") && l.contains("OpenWithTSR failed with GripperSlipped")),
        "a slip while opening is printed: {stderr}"
    );
    assert!(lines.len() < 30, "{} lines: {stderr}", lines.len());
    assert!(stdout.contains("mission OpenDoor: success"), "{stdout}");
    assert!(stdout.contains("(GripperSlipped x"), "{stdout}");

    let (_, verbose) = run(&["-v"]);
    let changes = verbose.lines().filter(|l| l.contains(" -> ")).count();
    assert!(changes > 1000, "{changes} status changes with -v");
    assert!(verbose.contains("OpenWithTSR: running -> failure (GripperSlipped)"));
}
