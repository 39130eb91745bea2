//! `jamb perceive` and `jamb detect` as a user runs them: files in, JSON out.

use std::path::{Path, PathBuf};
use std::process::Command;

use jamb::perception::detection::{BoundingBox, Detection, DEFAULT_CLASSES};
use jamb::perception::pcd::{write_pcd, PcdEncoding};
use jamb::perception::synthetic::{
    door_scene, level_camera_pose, render, DoorSpec, HandleSpec, PinholeCamera, SensorNoise,
};
use nalgebra::{Point3, Vector3};
use serde_json::Value;

fn temp_dir(name: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("jamb-{name}-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap();
    dir
}

fn jamb(args: &[&str]) -> (bool, Value, String) {
    let out = Command::new(env!("CARGO_BIN_EXE_jamb"))
        .args(args)
        .output()
        .unwrap();
    let stderr = String::from_utf8_lossy(&out.stderr).into_owned();
    let json = serde_json::from_slice(&out.stdout).unwrap_or(Value::Null);
    (out.status.success(), json, stderr)
}

fn vec3(v: &Value) -> Vector3<f64> {
    Vector3::new(
        v[0].as_f64().unwrap(),
        v[1].as_f64().unwrap(),
        v[2].as_f64().unwrap(),
    )
}

#[test]
fn perceive_prints_doors_handles_grasps_and_timings() {
    let dir = temp_dir("perceive");
    let camera = PinholeCamera::default();
    let scene = door_scene(&[DoorSpec {
        center: Point3::new(0.0, 0.0, 1.6),
        yaw: 0.3,
        size: Vector3::new(0.9, 2.0, 0.04),
        handles: vec![HandleSpec::bar((0.33, 0.0), true)],
    }]);
    let frame = render(
        &camera,
        &scene.boxes,
        &SensorNoise::default(),
        level_camera_pose(1.0),
    );
    let pcd = dir.join("frame.pcd");
    write_pcd(&frame.cloud, &pcd, PcdEncoding::BinaryCompressed).unwrap();
    let hb = scene.boxes[scene.handles[0].0].pixel_box(&camera);
    let handle_box = BoundingBox {
        x1: hb.x1 - 15.0,
        y1: hb.y1 - 8.0,
        x2: hb.x2 + 15.0,
        y2: hb.y2 + 8.0,
    };
    let dets = vec![
        Detection {
            class_id: 0,
            class: DEFAULT_CLASSES[0].into(),
            score: 0.9,
            bbox: scene.boxes[0].pixel_box(&camera),
        },
        Detection {
            class_id: 1,
            class: DEFAULT_CLASSES[1].into(),
            score: 0.8,
            bbox: handle_box,
        },
    ];
    let boxes = dir.join("boxes.json");
    std::fs::write(&boxes, serde_json::to_string(&dets).unwrap()).unwrap();

    let (ok, out, err) = jamb(&[
        "perceive",
        "--pcd",
        pcd.to_str().unwrap(),
        "--boxes",
        boxes.to_str().unwrap(),
        "--repeat",
        "3",
    ]);
    assert!(ok, "{err}");
    let door = &out["doors"][0];
    assert_eq!(door["class"], "door");
    let angle = vec3(&door["normal"]).angle(&scene.doors[0].1).to_degrees();
    assert!(angle < 1.0, "normal off by {angle}°");
    assert!(door["inliers"].as_u64().unwrap() > 100);
    assert!((vec3(&door["centroid"]).z - 1.6).abs() < 0.2);
    let handle = &out["handles"][0];
    assert_eq!(handle["orientation"], "horizontal");
    assert_eq!(handle["door"], 0);
    let truth = frame.visible_centroid(scene.handles[0].0).unwrap();
    assert!((vec3(&handle["centroid"]) - truth.coords).norm() < 0.01);
    let grasp = handle["grasp"].as_array().unwrap();
    assert_eq!(grasp.len(), 4);
    assert!(grasp.iter().all(|row| row.as_array().unwrap().len() == 4));
    assert_eq!(grasp[3], serde_json::json!([0.0, 0.0, 0.0, 1.0]));
    for stage in [
        "roi",
        "outlier_removal",
        "downsample",
        "ransac",
        "handle_points",
        "grasp",
        "total",
    ] {
        assert!(out["timings_ms"][stage].as_f64().unwrap() >= 0.0, "{stage}");
    }
    assert_eq!(out["runs"], 3);

    // The same boxes as YOLO text, normalised to the 640×480 grid.
    let yolo = dir.join("boxes.txt");
    let line = |c: usize, b: &BoundingBox| {
        let (cx, cy) = b.center();
        format!(
            "{c} {} {} {} {}\n",
            cx / 640.0,
            cy / 480.0,
            b.width() / 640.0,
            b.height() / 480.0
        )
    };
    std::fs::write(&yolo, line(0, &dets[0].bbox) + &line(1, &dets[1].bbox)).unwrap();
    let (ok, out2, err) = jamb(&[
        "perceive",
        "--pcd",
        pcd.to_str().unwrap(),
        "--boxes",
        yolo.to_str().unwrap(),
    ]);
    assert!(ok, "{err}");
    assert_eq!(out2["handles"].as_array().unwrap().len(), 1);

    // Boxes from the detector instead: the fixture model sees no saturated colour in this
    // frame's colours, so nothing is found, but the run and its timing are reported.
    let model = concat!(env!("CARGO_MANIFEST_DIR"), "/tests/fixtures/tiny_yolo.onnx");
    let (ok, out3, err) = jamb(&["perceive", "--pcd", pcd.to_str().unwrap(), "--model", model]);
    assert!(ok, "{err}");
    assert!(out3["doors"].as_array().unwrap().is_empty());
    assert!(out3["timings_ms"]["detector"].as_f64().unwrap() > 0.0);

    let (ok, _, err) = jamb(&["perceive", "--pcd", pcd.to_str().unwrap()]);
    assert!(!ok && err.contains("--boxes"), "{err}");
    let (ok, _, err) = jamb(&[
        "perceive",
        "--pcd",
        "/nonexistent.pcd",
        "--boxes",
        boxes.to_str().unwrap(),
    ]);
    assert!(!ok && err.contains("nonexistent"), "{err}");
    std::fs::remove_dir_all(&dir).unwrap();
}

fn write_png(path: &Path, w: u32, h: u32, patch: (u32, u32, u32, u32)) {
    image::RgbImage::from_fn(w, h, |x, y| {
        if x >= patch.0 && x < patch.2 && y >= patch.1 && y < patch.3 {
            image::Rgb([255, 0, 0])
        } else {
            image::Rgb([255, 255, 255])
        }
    })
    .save(path)
    .unwrap();
}

#[test]
fn detect_prints_detections_and_voc_scores() {
    let dir = temp_dir("detect");
    let (images, labels) = (dir.join("images"), dir.join("labels"));
    std::fs::create_dir_all(&images).unwrap();
    std::fs::create_dir_all(&labels).unwrap();
    // The fixture's 48-px boxes around the red patch all overlap this door label with IoU 0.53.
    write_png(&images.join("a.png"), 128, 64, (32, 16, 64, 48));
    std::fs::write(labels.join("a.txt"), "0 0.375 0.5 0.375 0.75\n").unwrap();
    write_png(&images.join("b.png"), 64, 64, (0, 0, 0, 0));
    std::fs::write(labels.join("b.txt"), "").unwrap();
    let model = concat!(env!("CARGO_MANIFEST_DIR"), "/tests/fixtures/tiny_yolo.onnx");

    let (ok, out, err) = jamb(&[
        "detect",
        "--model",
        model,
        "--images",
        images.to_str().unwrap(),
    ]);
    assert!(ok, "{err}");
    assert_eq!(out["images"].as_array().unwrap().len(), 2);
    assert_eq!(out["images"][0]["detections"][0]["class"], "door");
    assert!(out["images"][1]["detections"]
        .as_array()
        .unwrap()
        .is_empty());
    assert!(out["latency_ms"]["median"].as_f64().unwrap() > 0.0);
    assert!(out.get("evaluation").is_none());

    let (ok, out, err) = jamb(&[
        "detect",
        "--model",
        model,
        "--images",
        images.to_str().unwrap(),
        "--labels",
        labels.to_str().unwrap(),
    ]);
    assert!(ok, "{err}");
    let eval = &out["evaluation"];
    assert_eq!(eval["per_class"][0]["class"], "door");
    assert_eq!(eval["per_class"][0]["ap"], 1.0);
    assert_eq!(eval["per_class"][0]["ground_truth"], 1);
    assert!(eval["per_class"][1]["ap"].is_null());
    assert_eq!(eval["map"], 1.0);

    std::fs::remove_file(labels.join("b.txt")).unwrap();
    let (ok, _, err) = jamb(&[
        "detect",
        "--model",
        model,
        "--images",
        images.to_str().unwrap(),
        "--labels",
        labels.to_str().unwrap(),
    ]);
    assert!(!ok && err.contains("b.txt"), "{err}");

    // --list takes only the named images (b.txt is gone, so b.png must be skipped), and a
    // listed image that is not there is an error.
    let list = dir.join("split.txt");
    std::fs::write(&list, "# held out\na.png\n").unwrap();
    let (ok, out, err) = jamb(&[
        "detect",
        "--model",
        model,
        "--images",
        images.to_str().unwrap(),
        "--labels",
        labels.to_str().unwrap(),
        "--list",
        list.to_str().unwrap(),
    ]);
    assert!(ok, "{err}");
    assert_eq!(out["images"].as_array().unwrap().len(), 1);
    assert_eq!(out["evaluation"]["map"], 1.0);
    std::fs::write(&list, "a.png\nmissing.png\n").unwrap();
    let (ok, _, err) = jamb(&[
        "detect",
        "--model",
        model,
        "--images",
        images.to_str().unwrap(),
        "--list",
        list.to_str().unwrap(),
    ]);
    assert!(!ok && err.contains("2 images, 1 of them found"), "{err}");
    std::fs::remove_dir_all(&dir).unwrap();
}
