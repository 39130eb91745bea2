//! World files: the shipped ones load; malformed ones are clear, typed errors.

use jamb::backends::sim::{SimBackend, SimError, WorldError, WorldSpec};

const GOOD: &str = include_str!("../../config/worlds/single_door.yaml");

fn load(yaml: &str) -> Result<WorldSpec, WorldError> {
    WorldSpec::from_yaml(yaml, "test.yaml")
}

fn invalid_reason(yaml: &str) -> String {
    match load(yaml) {
        Err(WorldError::Invalid { what, reason, .. }) => format!("{what}: {reason}"),
        other => panic!("expected an invalid world, got {other:?}"),
    }
}

#[test]
fn shipped_worlds_load_and_build() {
    let dir = concat!(env!("CARGO_MANIFEST_DIR"), "/config/worlds");
    let mut count = 0;
    for entry in std::fs::read_dir(dir).unwrap() {
        let path = entry.unwrap().path();
        if path.extension().is_some_and(|e| e == "yaml") {
            SimBackend::from_file(&path).unwrap_or_else(|e| panic!("{}: {e}", path.display()));
            count += 1;
        }
    }
    assert!(count >= 3);
    let default = WorldSpec::default_world();
    let names: Vec<&str> = default.doors.iter().map(|d| d.name.as_str()).collect();
    assert_eq!(names, ["room_door", "cabinet", "drawer", "fridge"]);
}

#[test]
fn unknown_fields_and_bad_syntax_are_parse_errors() {
    let typo = GOOD.replace("friction: 0.8", "fricton: 0.8");
    let e = load(&typo).unwrap_err();
    eprintln!("{e}");
    assert!(matches!(e, WorldError::Parse { .. }), "{e}");
    assert!(e.to_string().contains("fricton"), "{e}");
    let broken = GOOD.replace("room:\n", "room: [\n");
    let e = load(&broken).unwrap_err();
    assert!(matches!(e, WorldError::Parse { .. }), "{e}");
    assert!(e.to_string().contains("test.yaml"), "{e}");
    let e = load(&GOOD.replace("kind: revolute", "kind: sliding")).unwrap_err();
    assert!(e.to_string().contains("sliding"), "{e}");
}

#[test]
fn inconsistent_doors_are_invalid() {
    assert!(invalid_reason(&GOOD.replace("    hinge: right\n", "")).contains("hinge"));
    assert!(invalid_reason(&GOOD.replace("limit_deg: 100", "limit_deg: 0")).contains("limit_deg"));
    assert!(invalid_reason(&GOOD.replace("width: 0.9", "width: -0.9")).contains("panel"));
    assert!(
        invalid_reason(&GOOD.replace("position: [-0.37, -0.05]", "position: [-0.6, -0.05]"))
            .contains("outside the panel")
    );
    assert!(invalid_reason(&GOOD.replace("type: lever", "type: bar")).contains("bar"));
    assert!(invalid_reason(&GOOD.replace("turn_deg: 40", "turn_deg: 95")).contains("turn_deg"));
    let twice = format!("{GOOD}{}", &GOOD[GOOD.find("  - name: door").unwrap()..]);
    assert!(invalid_reason(&twice).contains("twice"));
    assert!(invalid_reason(&GOOD.replace("max: [2.5, 2.0]", "max: [-2.5, 2.0]")).contains("room"));
}

#[test]
fn doors_in_walls_must_sit_on_a_wall() {
    // single_door's panel stands in the middle of the room.
    let floating = GOOD.replace(
        "    friction: 0.8\n",
        "    friction: 0.8\n    in_wall: true\n",
    );
    assert!(invalid_reason(&floating).contains("in_wall"));
    // Moved so its back face is on the wall at x = 2.5, it is fine.
    let on_wall = floating.replace("xyz: [1.14, 0.0, 1.0]", "xyz: [2.46, 0.0, 1.0]");
    load(&on_wall).unwrap();
    let skewed = on_wall.replace("yaw_deg: 180", "yaw_deg: 170");
    assert!(invalid_reason(&skewed).contains("in_wall"));
}

#[test]
fn unknown_robot_joints_are_rejected() {
    let spec = load(&GOOD.replace("wrist_flex_joint: -1.57", "elbow_joint: 0.1")).unwrap();
    let e = SimBackend::new(spec).unwrap_err();
    assert!(matches!(e, SimError::Invalid(_)), "{e}");
    assert!(e.to_string().contains("elbow_joint"), "{e}");
}
