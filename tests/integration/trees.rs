//! Every shipped tree file loads and validates against the skill manifests.

use std::path::PathBuf;

use jamb::bt::TreeSet;

#[test]
fn every_tree_file_validates() {
    let root = PathBuf::from(env!("CARGO_MANIFEST_DIR"));
    let registry = jamb::cli::palette::registry(Some(&root.join("skills")), None).unwrap();
    let mut count = 0;
    for entry in std::fs::read_dir(root.join("trees")).unwrap() {
        let path = entry.unwrap().path();
        if path.extension().is_some_and(|e| e == "yaml") {
            if let Err(e) = TreeSet::load_file(&path, &registry, None) {
                panic!("{e}");
            }
            count += 1;
        }
    }
    assert!(count >= 4, "found {count} tree files");
}

#[test]
fn a_broken_tree_is_rejected_with_its_position() {
    let root = PathBuf::from(env!("CARGO_MANIFEST_DIR"));
    let registry = jamb::cli::palette::registry(Some(&root.join("skills")), None).unwrap();
    let yaml = "main: OpenDoor\ntrees:\n  OpenDoor:\n    root:\n      Sequence:\n        - DetectDoor: { door_clas: door }\n        - ReachIK: { target: \"{grasp}\", standoff_m: near }\n";
    let err = TreeSet::load_str(yaml, "trees/broken.yaml", &registry, None)
        .err()
        .unwrap()
        .to_string();
    assert!(err.contains("trees/broken.yaml:6:25: unknown port 'door_clas' of 'DetectDoor' (did you mean 'door_class'?)"), "{err}");
    assert!(err.contains("trees/broken.yaml:7:53: port 'standoff_m' of 'ReachIK': expected a number, found 'near'"), "{err}");
}

#[test]
fn validate_reports_what_only_building_the_tree_finds() {
    let dir = std::env::temp_dir().join(format!("jamb-validate-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let path = dir.join("bad_queue.yaml");
    std::fs::write(
        &path,
        "trees:\n  Main:\n    root:\n      LoopInt: { queue: \"1;two\", child: AlwaysSuccess }\n",
    )
    .unwrap();
    let out = std::process::Command::new(env!("CARGO_BIN_EXE_jamb"))
        .current_dir(env!("CARGO_MANIFEST_DIR"))
        .arg("validate")
        .arg(&path)
        .output()
        .unwrap();
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert!(!out.status.success(), "{stderr}");
    assert!(stderr.contains("'two' is not an integer"), "{stderr}");
    std::fs::remove_dir_all(&dir).ok();
}
