//! Timing of the perception pipeline on one 640×480 synthetic frame (a door at 1.5 m with a
//! horizontal handle, depth noise, 2% missing pixels, 1% flying pixels), on one core: each
//! stage on its own, then the whole geometric pipeline (Alg. 5.2), then the detector runtime.
//!
//! `cargo bench --bench perception` prints wall-clock medians and p99 and the mean CPU time
//! per run of the benchmarking thread, in milliseconds. With
//! `JAMB_BENCH_EXPORT=DIR` it also writes the frame (`frame.pcd`), the door ROI
//! (`door_roi.pcd`) and the boxes (`boxes.json`) so other libraries can be timed on the
//! same data (see `benches/perception_open3d.py`).

use std::path::PathBuf;
use std::time::{Duration, Instant};

use jamb::perception::cloud::colour_image;
use jamb::perception::clustering::{euclidean_clusters, ClusterParams};
use jamb::perception::detection::{BoundingBox, Detection, DEFAULT_CLASSES};
use jamb::perception::letterbox::letterbox_into;
use jamb::perception::outlier_removal::{remove_statistical_outliers, OutlierRemovalParams};
use jamb::perception::pcd::{write_pcd, PcdEncoding};
use jamb::perception::pipeline::{estimate_grasps, PipelineParams};
use jamb::perception::ransac_plane::{ransac_plane, RansacParams};
use jamb::perception::roi::{extract_roi, stride_for_budget};
use jamb::perception::synthetic::{
    door_scene, level_camera_pose, render, DoorSpec, HandleSpec, PinholeCamera, SensorNoise,
};
use jamb::perception::voxel_grid::voxel_downsample;
use jamb::perception::{Detector, OrganizedCloud};
use nalgebra::{Isometry3, Point3, Vector3};

/// CPU time this thread has run, from `/proc/thread-self/schedstat` (nanoseconds; Linux), so
/// the numbers mean "one core" even when other processes share the machine.
fn thread_cpu_ns() -> Option<u64> {
    let text = std::fs::read_to_string("/proc/thread-self/schedstat").ok()?;
    text.split_whitespace().next()?.parse().ok()
}

fn time<T>(name: &str, runs: usize, mut f: impl FnMut() -> T) -> Duration {
    for _ in 0..runs.min(3) {
        std::hint::black_box(f());
    }
    let cpu0 = thread_cpu_ns();
    let mut samples: Vec<Duration> = (0..runs)
        .map(|_| {
            let t0 = Instant::now();
            std::hint::black_box(f());
            t0.elapsed()
        })
        .collect();
    let cpu = cpu0
        .zip(thread_cpu_ns())
        .map(|(a, b)| format!("cpu {:>9.3} ms/run", (b - a) as f64 / runs as f64 / 1e6))
        .unwrap_or_default();
    samples.sort_unstable();
    let median = samples[samples.len() / 2];
    let p99 = samples[((samples.len() - 1) as f64 * 0.99).round() as usize];
    println!(
        "{name:<44} median {:>9.3} ms   p99 {:>9.3} ms   {cpu}   ({runs} runs)",
        median.as_secs_f64() * 1e3,
        p99.as_secs_f64() * 1e3
    );
    median
}

fn det(class_id: usize, bbox: BoundingBox) -> Detection {
    Detection {
        class_id,
        class: DEFAULT_CLASSES[class_id].to_string(),
        score: 0.9,
        bbox,
    }
}

fn main() {
    let camera = PinholeCamera::default();
    let scene = door_scene(&[DoorSpec {
        center: Point3::new(-0.1, 0.0, 1.5),
        yaw: 15f64.to_radians(),
        size: Vector3::new(0.9, 2.0, 0.04),
        handles: vec![HandleSpec::bar((0.33, 0.05), true)],
    }]);
    let frame = render(
        &camera,
        &scene.boxes,
        &SensorNoise::default(),
        level_camera_pose(1.0),
    );
    let cloud: &OrganizedCloud = &frame.cloud;
    let door_box = scene.boxes[scene.doors[0].0].pixel_box(&camera);
    let hb = scene.boxes[scene.handles[0].0].pixel_box(&camera);
    let (mx, my) = ((0.4 * hb.width()).max(6.0), (0.4 * hb.height()).max(6.0));
    let handle_box = BoundingBox {
        x1: hb.x1 - mx,
        y1: hb.y1 - my,
        x2: hb.x2 + mx,
        y2: hb.y2 + my,
    };
    let detections = vec![det(0, door_box), det(1, handle_box)];
    let params = PipelineParams::default();

    let door_px = door_box.pixels();
    let handle_px = handle_box.pixels();
    let stride = stride_for_budget(
        door_px.width(),
        door_px.height(),
        params.max_door_roi_points,
    );
    let full_door_roi = extract_roi(cloud, &door_px, 1).unwrap();
    let door_roi = extract_roi(cloud, &door_px, stride).unwrap();
    let handle_roi = extract_roi(cloud, &handle_px, 1).unwrap();
    println!(
        "frame {}x{}, {} finite points; door box {}x{} px ({} points, stride {stride} -> {}); handle box {}x{} px ({} points)",
        cloud.width(),
        cloud.height(),
        cloud.finite_count(),
        door_px.width(),
        door_px.height(),
        full_door_roi.len(),
        door_roi.len(),
        handle_px.width(),
        handle_px.height(),
        handle_roi.len()
    );

    if let Some(dir) = std::env::var_os("JAMB_BENCH_EXPORT").map(PathBuf::from) {
        std::fs::create_dir_all(&dir).unwrap();
        write_pcd(cloud, &dir.join("frame.pcd"), PcdEncoding::Binary).unwrap();
        let roi_cloud = OrganizedCloud::unorganized(&door_roi, Isometry3::identity());
        write_pcd(&roi_cloud, &dir.join("door_roi.pcd"), PcdEncoding::Binary).unwrap();
        std::fs::write(
            dir.join("boxes.json"),
            serde_json::to_string_pretty(&detections).unwrap(),
        )
        .unwrap();
        println!(
            "exported frame.pcd, door_roi.pcd, boxes.json to {}",
            dir.display()
        );
    }

    println!("\n-- stages, door box --");
    let sor = OutlierRemovalParams::default();
    time("roi extraction (door, strided)", 200, || {
        extract_roi(cloud, &door_px, stride).unwrap()
    });
    time(
        &format!("outlier removal k=50 ({} pts)", door_roi.len()),
        30,
        || remove_statistical_outliers(&door_roi, &sor).unwrap(),
    );
    let denoised = remove_statistical_outliers(&door_roi, &sor).unwrap();
    time(
        &format!("voxel grid 15 mm ({} pts)", denoised.len()),
        200,
        || voxel_downsample(&denoised, 0.015).unwrap(),
    );
    let filtered = voxel_downsample(&denoised, 0.015).unwrap();
    time(
        &format!("RANSAC plane + refit ({} pts)", filtered.len()),
        200,
        || ransac_plane(&filtered, &RansacParams::default()).unwrap(),
    );

    println!("\n-- stages, handle box --");
    time("roi extraction (handle)", 200, || {
        extract_roi(cloud, &handle_px, 1).unwrap()
    });
    time(
        &format!("outlier removal k=50 ({} pts)", handle_roi.len()),
        100,
        || remove_statistical_outliers(&handle_roi, &sor).unwrap(),
    );
    let handle_denoised = remove_statistical_outliers(&handle_roi, &sor).unwrap();
    time(
        &format!("RANSAC plane + refit ({} pts)", handle_denoised.len()),
        200,
        || ransac_plane(&handle_denoised, &RansacParams::default()).unwrap(),
    );
    time(
        &format!("Euclidean clustering ({} pts)", handle_denoised.len()),
        100,
        || euclidean_clusters(&handle_denoised, &ClusterParams::default()).unwrap(),
    );

    println!("\n-- the thesis order without the stride, door box --");
    time(
        &format!("outlier removal k=50 ({} pts)", full_door_roi.len()),
        5,
        || remove_statistical_outliers(&full_door_roi, &sor).unwrap(),
    );

    println!("\n-- whole geometric pipeline (Alg. 5.2, 1 door + 1 handle) --");
    let est = estimate_grasps(cloud, &detections, &params).unwrap();
    assert_eq!((est.doors.len(), est.handles.len()), (1, 1));
    let whole = time("estimate_grasps", 100, || {
        estimate_grasps(cloud, &detections, &params).unwrap()
    });
    println!(
        "=> {:.0} frames/s on one core (thesis: 6 frames/s)",
        1.0 / whole.as_secs_f64()
    );
    let mut stage_ms: Vec<(&str, f64)> = est
        .timings
        .stages()
        .iter()
        .map(|(n, d)| (*n, d.as_secs_f64() * 1e3))
        .collect();
    stage_ms.retain(|(_, ms)| *ms > 0.0);
    println!("   stage split of one run (ms): {stage_ms:?}");

    println!("\n-- detector runtime --");
    let image = colour_image(cloud).unwrap();
    let mut tensor = Vec::new();
    time("letterbox 640x480 -> 320x320 + normalise", 100, || {
        letterbox_into(&image, 320, 320, &mut tensor)
    });
    time("letterbox 640x480 -> 640x640 + normalise", 50, || {
        letterbox_into(&image, 640, 640, &mut tensor)
    });
    let fixture = PathBuf::from(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/tests/fixtures/tiny_yolo.onnx"
    ));
    let detector = Detector::load(&fixture).unwrap();
    time("tiny YOLO-layout fixture (64x64, 64 anchors)", 200, || {
        detector.detect(&image).unwrap()
    });
    println!("   (the fixture is not a trained model: this is the runtime's overhead, not a network's latency)");
    let shipped = PathBuf::from(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/models/door_detector.onnx"
    ));
    let detector = Detector::load(&shipped).unwrap();
    let (w, h) = detector.input_size();
    time(
        &format!("shipped door detector ({w}x{h}), 640x480 frame"),
        30,
        || detector.detect(&image).unwrap(),
    );
}
