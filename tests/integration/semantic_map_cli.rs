//! `jamb map import|list|show|export` end to end.

use std::path::PathBuf;
use std::process::Command;

fn jamb(args: &[&str]) -> (bool, String) {
    let out = Command::new(env!("CARGO_BIN_EXE_jamb"))
        .args(args)
        .output()
        .unwrap();
    (out.status.success(), String::from_utf8(out.stdout).unwrap())
}

#[test]
fn map_commands_import_list_show_export() {
    let dir = PathBuf::from(env!("CARGO_TARGET_TMPDIR"))
        .join(format!("semantic_map_cli_{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap();
    let db = dir.join("map.sqlite");
    let db = db.to_str().unwrap();
    let input = dir.join("in.yaml");
    std::fs::write(
        &input,
        "doors:\n  - id: kitchen-fridge\n    class: refrigerator_door\n    handle_pose:\n      position: [1.5, -0.25, 1.1]\n      orientation: [0.0, 0.0, 0.7071067811865476, 0.7071067811865476]\n    model:\n      model: revolute\n      center: [1.5, 0.3, 1.1]\n      axis: [0.0, 0.0, 1.0]\n      radius: 0.55\n      reference: [0.0, -1.0, 0.0]\n    opening: 1.4\n    failures: 1\n",
    )
    .unwrap();
    let (ok, _) = jamb(&["map", "--db", db, "import", input.to_str().unwrap()]);
    assert!(ok);
    let (ok, out) = jamb(&["map", "--db", db, "list"]);
    assert!(ok);
    assert!(
        out.contains("kitchen-fridge")
            && out.contains("refrigerator_door")
            && out.contains("revolute")
    );
    let (ok, out) = jamb(&["map", "--db", db, "show", "kitchen-fridge"]);
    assert!(ok);
    assert!(out.contains("radius: 0.55"), "{out}");
    let (ok, _) = jamb(&["map", "--db", db, "show", "attic"]);
    assert!(!ok);
    let exported = dir.join("out.yaml");
    let (ok, _) = jamb(&["map", "--db", db, "export", exported.to_str().unwrap()]);
    assert!(ok);
    let text = std::fs::read_to_string(&exported).unwrap();
    assert!(text.contains("kitchen-fridge"));
    // Re-importing the export into a fresh map reproduces it.
    let db2 = dir.join("map2.sqlite");
    let db2 = db2.to_str().unwrap();
    assert!(jamb(&["map", "--db", db2, "import", exported.to_str().unwrap()]).0);
    let again = dir.join("again.yaml");
    assert!(jamb(&["map", "--db", db2, "export", again.to_str().unwrap()]).0);
    assert_eq!(std::fs::read_to_string(&again).unwrap(), text);
}
