//! `jamb sim render` writes a PNG, a depth PNG, a PCD and the camera JSON.

use std::process::Command;

#[test]
fn render_writes_the_frame_files() {
    let out = std::env::temp_dir().join(format!("jamb_sim_render_{}", std::process::id()));
    let world = concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/config/worlds/single_door.yaml"
    );
    let status = Command::new(env!("CARGO_BIN_EXE_jamb"))
        .args(["sim", "render", "--world", world, "--out"])
        .arg(&out)
        .args(["--tilt", "-0.1", "--open", "door=0.3"])
        .status()
        .unwrap();
    assert!(status.success());
    let png = std::fs::read(out.join("rgb.png")).unwrap();
    assert_eq!(&png[..8], b"\x89PNG\r\n\x1a\n");
    let pcd = std::fs::read(out.join("cloud.pcd")).unwrap();
    let header_end = pcd.windows(12).position(|w| w == b"DATA binary\n").unwrap() + 12;
    let header = std::str::from_utf8(&pcd[..header_end]).unwrap();
    assert!(header.contains("WIDTH 640\nHEIGHT 480\n"), "{header}");
    assert_eq!(pcd.len() - header_end, 640 * 480 * 16);
    let camera: serde_json::Value =
        serde_json::from_slice(&std::fs::read(out.join("camera.json")).unwrap()).unwrap();
    assert_eq!(camera["frame_id"], "head_rgbd_sensor_rgb_frame");
    assert_eq!(camera["intrinsics"]["width"], 640);
    assert!(camera["valid_points"].as_u64().unwrap() > 300_000);
    assert!(out.join("depth.png").exists());
    std::fs::remove_dir_all(&out).unwrap();

    let bad = Command::new(env!("CARGO_BIN_EXE_jamb"))
        .args(["sim", "render", "--out"])
        .arg(std::env::temp_dir())
        .args(["--open", "gate=1"])
        .output()
        .unwrap();
    assert!(!bad.status.success());
    assert!(String::from_utf8_lossy(&bad.stderr).contains("gate"));
}

#[test]
fn render_labels_writes_yolo_boxes_of_the_door_and_its_handle() {
    let out = std::env::temp_dir().join(format!("jamb_sim_labels_{}", std::process::id()));
    let world = concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/config/worlds/single_door.yaml"
    );
    let status = Command::new(env!("CARGO_BIN_EXE_jamb"))
        .args(["sim", "render", "--world", world, "--out"])
        .arg(&out)
        .args(["--tilt", "-0.2", "--labels", "--rgb-only"])
        .status()
        .unwrap();
    assert!(status.success());
    assert!(out.join("rgb.png").exists());
    assert!(
        !out.join("cloud.pcd").exists(),
        "--rgb-only writes no cloud"
    );
    let text = std::fs::read_to_string(out.join("labels.txt")).unwrap();
    let boxes: Vec<Vec<f64>> = text
        .lines()
        .map(|l| l.split_whitespace().map(|v| v.parse().unwrap()).collect())
        .collect();
    // The lone door (no carcass: class 0) fills the view; its lever (class 1) is small and
    // inside the door's box.
    assert_eq!(boxes.len(), 2, "{text}");
    let (door, handle) = (&boxes[0], &boxes[1]);
    assert_eq!((door[0], handle[0]), (0.0, 1.0));
    assert!(door[3] > 0.3 && door[4] > 0.5, "{text}");
    assert!(handle[3] < 0.2 && handle[4] < 0.1, "{text}");
    for k in [1, 2] {
        assert!((handle[k] - door[k]).abs() < door[k + 2] / 2.0, "{text}");
    }
    std::fs::remove_dir_all(&out).unwrap();
}
