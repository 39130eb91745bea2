//! The binary runs its main job outside a checkout: from an empty directory, with a home
//! directory of its own, on the defaults built into it; files on disk take precedence.

use std::path::{Path, PathBuf};
use std::process::{Command, Output};

/// A fresh directory under the system's temporary directory.
fn fresh_dir(name: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("jamb-anywhere-{name}-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap();
    dir
}

/// `jamb` started in `cwd` with `home` as its home and none of jamb's variables set.
fn jamb(cwd: &Path, home: &Path) -> Command {
    let mut command = Command::new(env!("CARGO_BIN_EXE_jamb"));
    command
        .current_dir(cwd)
        .env("HOME", home)
        .env_remove("XDG_CONFIG_HOME")
        .env_remove("XDG_DATA_HOME")
        .env_remove("JAMB_CONFIG")
        .env_remove("JAMB_DATA_DIR");
    command
}

fn report(output: &Output) -> serde_json::Value {
    assert!(
        output.status.success(),
        "stdout: {}\nstderr: {}",
        String::from_utf8_lossy(&output.stdout),
        String::from_utf8_lossy(&output.stderr)
    );
    serde_json::from_slice(&output.stdout).expect("the report is JSON")
}

/// A tree that succeeds without moving the robot: whoever runs it used this tree file.
const MARKER_TREE: &str =
    "main: Marker\ntrees:\n  Marker:\n    root:\n      Script: { code: \"done := true\" }\n";

#[test]
fn an_empty_directory_runs_the_door_by_name_and_by_path_on_the_built_in_defaults() {
    let cwd = fresh_dir("empty");
    let home = fresh_dir("home");
    let by_name = report(
        &jamb(&cwd, &home)
            .args(["run", "open_door", "--json", "--quiet"])
            .output()
            .unwrap(),
    );
    assert_eq!(by_name["outcome"], "success", "{by_name}");
    let map = home.join(".local/share/jamb/semantic_map.sqlite");
    assert!(
        map.is_file(),
        "the semantic map goes to the user's data directory"
    );
    assert_eq!(
        std::fs::read_dir(&cwd).unwrap().count(),
        0,
        "nothing is written to the working directory"
    );

    let checkout_tree = Path::new(env!("CARGO_MANIFEST_DIR")).join("trees/open_door.yaml");
    let by_path = report(
        &jamb(&cwd, &home)
            .arg("run")
            .arg(&checkout_tree)
            .args(["--json", "--quiet"])
            .output()
            .unwrap(),
    );
    assert_eq!(by_path["outcome"], "success", "{by_path}");
    let _ = std::fs::remove_dir_all(&cwd);
    let _ = std::fs::remove_dir_all(&home);
}

#[test]
fn init_writes_a_copy_that_files_on_disk_choose_in_order() {
    let cwd = fresh_dir("init");
    let home = fresh_dir("init-home");
    let elsewhere = fresh_dir("init-elsewhere");
    let init = jamb(&cwd, &home)
        .args(["init", "project"])
        .output()
        .unwrap();
    assert!(
        init.status.success(),
        "{}",
        String::from_utf8_lossy(&init.stderr)
    );
    let project = cwd.join("project");
    for file in [
        "config/default.yaml",
        "config/worlds/default.yaml",
        "trees/open_door.yaml",
        "skills/Unlatch.yaml",
        "urdf/hsrb.urdf",
        "models/door_detector.onnx",
    ] {
        assert!(project.join(file).is_file(), "{file}");
    }
    let again = jamb(&cwd, &home)
        .args(["init", "project"])
        .output()
        .unwrap();
    assert!(!again.status.success(), "init never replaces files unasked");
    assert!(String::from_utf8_lossy(&again.stderr).contains("--force"));

    std::fs::write(project.join("trees/marker.yaml"), MARKER_TREE).unwrap();
    let run_marker = |cwd: &Path, config: Option<&Path>| {
        let mut command = jamb(cwd, &home);
        command.args(["run", "marker", "--json", "--quiet"]);
        if let Some(config) = config {
            command.env("JAMB_CONFIG", config);
        }
        command.output().unwrap()
    };
    // The built-in defaults know no tree `marker`, and say where they looked.
    let builtin = run_marker(&elsewhere, None);
    assert!(!builtin.status.success());
    let stderr = String::from_utf8_lossy(&builtin.stderr);
    assert!(
        stderr.contains("no tree 'marker' in builtin:/trees"),
        "{stderr}"
    );
    // A checkout's config in the working directory.
    assert_eq!(report(&run_marker(&project, None))["tree"], "Marker");
    // JAMB_CONFIG from anywhere.
    let config = project.join("config/default.yaml");
    assert_eq!(
        report(&run_marker(&elsewhere, Some(&config)))["tree"],
        "Marker"
    );
    // The user's configuration directory.
    let user = home.join(".config/jamb");
    std::fs::create_dir_all(&user).unwrap();
    let trees = project.join("trees");
    std::fs::write(
        user.join("config.yaml"),
        format!("trees: [{}]\ndata_dir: data\n", trees.display()),
    )
    .unwrap();
    assert_eq!(report(&run_marker(&elsewhere, None))["tree"], "Marker");
    // A typo in the user's file is an error that names the file, not a silent default.
    std::fs::write(user.join("config.yaml"), "tress: [x]\n").unwrap();
    let typo = run_marker(&elsewhere, None);
    assert!(!typo.status.success());
    let stderr = String::from_utf8_lossy(&typo.stderr);
    assert!(stderr.contains(".config/jamb/config.yaml"), "{stderr}");
    for dir in [cwd, home, elsewhere] {
        let _ = std::fs::remove_dir_all(dir);
    }
}
