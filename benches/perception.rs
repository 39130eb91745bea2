//! Timing and accuracy of the perception pipeline on synthetic 640×480 frames with known truth
//! (a door with a horizontal bar handle, depth noise, 2% missing pixels, 1% flying pixels), on
//! one core: each stage on its own, then the whole geometric pipeline (Alg. 5.2) with its
//! accuracy against the truth, then Open3D on the same frames in the same run, then the
//! detector runtime. Two frames: the door at 1.5 m (a 312×480 box) and at 1.0 m (the box of
//! about 226k pixels a grasp stance sees).
//!
//! `cargo bench --bench perception` prints wall-clock medians and p99 and the mean CPU time
//! per run of the benchmarking thread, in milliseconds. Open3D is timed by
//! `benches/perception_open3d.py` on the frames this bench writes, when a Python with `open3d`
//! is found (`JAMB_OPEN3D_PYTHON`, else `python3`; `pip install open3d`); otherwise that part
//! is skipped with a message. `JAMB_BENCH_EXPORT=DIR` keeps the written frames in `DIR`.
//! The shipped detector's inference is timed beside onnxruntime's on the same input by
//! `benches/detector_onnxruntime.py` (`JAMB_ORT_PYTHON`, else `python3`; `pip install
//! onnxruntime`), skipped with a message when none imports it. `-- detector` runs only the
//! detector's part.

use std::path::{Path, PathBuf};
use std::process::Command;
use std::time::{Duration, Instant};

use jamb::perception::cloud::colour_image;
use jamb::perception::clustering::{euclidean_clusters, ClusterParams};
use jamb::perception::detection::{BoundingBox, Detection, DEFAULT_CLASSES};
use jamb::perception::letterbox::letterbox_into;
use jamb::perception::organized_knn::mean_knn_distances_with_stats;
use jamb::perception::organized_roi::OrganizedRoi;
use jamb::perception::outlier_removal::{
    remove_statistical_outliers, remove_statistical_outliers_organized,
};
use jamb::perception::pcd::{write_pcd, PcdEncoding};
use jamb::perception::pipeline::{estimate_grasps, FrameEstimate, PipelineParams};
use jamb::perception::ransac_plane::{ransac_plane, RansacParams};
use jamb::perception::roi::{extract_roi, stride_for_budget};
use jamb::perception::synthetic::{
    door_scene, level_camera_pose, render, DoorScene, DoorSpec, HandleSpec, PinholeCamera,
    RenderedFrame, SensorNoise,
};
use jamb::perception::voxel_grid::voxel_downsample;
use jamb::perception::Detector;
use nalgebra::{Point3, Vector3};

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
        "{name:<52} median {:>9.3} ms   p99 {:>9.3} ms   {cpu}   ({runs} runs)",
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

/// One benchmark frame with its truth.
struct Bench {
    name: &'static str,
    scene: DoorScene,
    frame: RenderedFrame,
    detections: Vec<Detection>,
}

fn bench_frame(name: &'static str, distance: f64) -> Bench {
    let camera = PinholeCamera::default();
    let scene = door_scene(&[DoorSpec {
        center: Point3::new(-0.1, 0.0, distance),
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
    let door_box = scene.boxes[scene.doors[0].0].pixel_box(&camera);
    let hb = scene.boxes[scene.handles[0].0].pixel_box(&camera);
    let (mx, my) = ((0.4 * hb.width()).max(6.0), (0.4 * hb.height()).max(6.0));
    let handle_box = BoundingBox {
        x1: hb.x1 - mx,
        y1: hb.y1 - my,
        x2: hb.x2 + mx,
        y2: hb.y2 + my,
    };
    Bench {
        name,
        scene,
        frame,
        detections: vec![det(0, door_box), det(1, handle_box)],
    }
}

/// Errors against the truth: door normal (degrees), handle centroid against the centroid of
/// the handle's visible surface (mm), grip point against the bar's axis centre (mm).
struct Accuracy {
    normal_deg: f64,
    centroid_mm: f64,
    grip_mm: f64,
}

fn accuracy(bench: &Bench, est: &FrameEstimate) -> Accuracy {
    let truth_normal = bench.scene.doors[0].1;
    let handle_label = bench.scene.handles[0].0;
    let visible = bench.frame.visible_centroid(handle_label).unwrap();
    let axis = Point3::from(bench.scene.boxes[handle_label].pose.translation.vector);
    let door = &est.doors[0];
    let handle = &est.handles[0];
    Accuracy {
        normal_deg: door.normal.angle(&truth_normal).to_degrees(),
        centroid_mm: (handle.centroid - visible).norm() * 1e3,
        grip_mm: (handle.grip - axis).norm() * 1e3,
    }
}

fn print_accuracy(name: &str, a: &Accuracy) {
    println!(
        "   accuracy ({name}): door normal {:.4}°, handle centroid {:.2} mm, grip point {:.2} mm",
        a.normal_deg, a.centroid_mm, a.grip_mm
    );
}

fn stages(bench: &Bench, params: &PipelineParams) {
    let cloud = &bench.frame.cloud;
    let door_px = bench.detections[0].bbox.pixels();
    let handle_px = bench.detections[1].bbox.pixels();
    let stride = stride_for_budget(
        door_px.width(),
        door_px.height(),
        params.max_door_roi_points,
    );
    let full = OrganizedRoi::extract(cloud, &door_px, 1).unwrap();
    let strided = OrganizedRoi::extract(cloud, &door_px, stride).unwrap();
    let handle = OrganizedRoi::extract(cloud, &handle_px, 1).unwrap();
    println!(
        "door box {}x{} px ({} points, stride {stride} -> {}); handle box {}x{} px ({} points)",
        door_px.width(),
        door_px.height(),
        full.len(),
        strided.len(),
        handle_px.width(),
        handle_px.height(),
        handle.len()
    );
    let sor = params.outlier_removal;
    println!("-- stages, door box --");
    time("roi extraction (door, strided)", 200, || {
        OrganizedRoi::extract(cloud, &door_px, stride).unwrap()
    });
    let label = |what: &str, n: usize| format!("{what} ({n} pts)");
    time(
        &label("outlier removal k=50, image neighbours", strided.len()),
        100,
        || remove_statistical_outliers_organized(&strided, &sor).unwrap(),
    );
    time(
        &label("outlier removal k=50, voxel grid/k-d tree", strided.len()),
        30,
        || remove_statistical_outliers(strided.points(), &sor).unwrap(),
    );
    let denoised = remove_statistical_outliers_organized(&strided, &sor).unwrap();
    time(&label("voxel grid 15 mm", denoised.len()), 200, || {
        voxel_downsample(&denoised, params.voxel_leaf).unwrap()
    });
    let filtered = voxel_downsample(&denoised, params.voxel_leaf).unwrap();
    time(&label("RANSAC plane + refit", filtered.len()), 200, || {
        ransac_plane(&filtered, &params.door_ransac).unwrap()
    });
    println!("-- stages, handle box --");
    time("roi extraction (handle)", 200, || {
        OrganizedRoi::extract(cloud, &handle_px, 1).unwrap()
    });
    time(
        &label("outlier removal k=50, image neighbours", handle.len()),
        200,
        || remove_statistical_outliers_organized(&handle, &sor).unwrap(),
    );
    time(
        &label("outlier removal k=50, voxel grid/k-d tree", handle.len()),
        100,
        || remove_statistical_outliers(handle.points(), &sor).unwrap(),
    );
    let handle_denoised = remove_statistical_outliers_organized(&handle, &sor).unwrap();
    time(
        &label("RANSAC plane + refit", handle_denoised.len()),
        200,
        || ransac_plane(&handle_denoised, &RansacParams::default()).unwrap(),
    );
    time(
        &label("Euclidean clustering", handle_denoised.len()),
        100,
        || euclidean_clusters(&handle_denoised, &ClusterParams::default()).unwrap(),
    );
    println!("-- the thesis order without the stride, door box --");
    time(
        &label("outlier removal k=50, image neighbours", full.len()),
        10,
        || remove_statistical_outliers_organized(&full, &sor).unwrap(),
    );
    time(
        &label("outlier removal k=50, voxel grid/k-d tree", full.len()),
        5,
        || remove_statistical_outliers(full.points(), &sor).unwrap(),
    );
    let (_, search) = mean_knn_distances_with_stats(&full, sor.k, "bench").unwrap();
    println!(
        "   image windows settled {} points ({:.2} windows each), the k-d tree {} ({:.2}%)",
        search.by_window,
        search.windows_tried as f64 / (search.by_window + search.by_tree) as f64,
        search.by_tree,
        100.0 * search.by_tree as f64 / full.len() as f64
    );
    // The same filter, the same points kept: the search differs, the answer must not.
    let a = remove_statistical_outliers_organized(&full, &sor).unwrap();
    let b = remove_statistical_outliers(extract_roi(cloud, &door_px, 1).unwrap().as_slice(), &sor)
        .unwrap();
    println!(
        "   both searches keep {} of {} points{}",
        a.len(),
        full.len(),
        if a == b {
            " (identical)"
        } else {
            " (DIFFERENT)"
        }
    );
}

/// Runs the whole pipeline with `params`, prints its time and accuracy; returns the median.
fn whole(bench: &Bench, name: &str, params: &PipelineParams, runs: usize) -> Duration {
    let cloud = &bench.frame.cloud;
    let est = estimate_grasps(cloud, &bench.detections, params).unwrap();
    assert_eq!((est.doors.len(), est.handles.len()), (1, 1));
    let median = time(name, runs, || {
        estimate_grasps(cloud, &bench.detections, params).unwrap()
    });
    let stage_ms: Vec<String> = est
        .timings
        .stages()
        .iter()
        .filter(|(_, d)| !d.is_zero())
        .map(|(n, d)| format!("{n} {:.2}", d.as_secs_f64() * 1e3))
        .collect();
    println!("   stage split of one run (ms): {}", stage_ms.join(", "));
    print_accuracy(name, &accuracy(bench, &est));
    median
}

/// Writes the frame, the boxes and the truth for `benches/perception_open3d.py`.
fn export(bench: &Bench, dir: &Path) {
    std::fs::create_dir_all(dir).unwrap();
    write_pcd(
        &bench.frame.cloud,
        &dir.join("frame.pcd"),
        PcdEncoding::Binary,
    )
    .unwrap();
    std::fs::write(
        dir.join("boxes.json"),
        serde_json::to_string_pretty(&bench.detections).unwrap(),
    )
    .unwrap();
    let handle_label = bench.scene.handles[0].0;
    let visible = bench.frame.visible_centroid(handle_label).unwrap();
    let axis = bench.scene.boxes[handle_label].pose.translation.vector;
    let normal = bench.scene.doors[0].1;
    let truth = serde_json::json!({
        "door_normal": [normal.x, normal.y, normal.z],
        "handle_visible_centroid": [visible.x, visible.y, visible.z],
        "handle_axis_centre": [axis.x, axis.y, axis.z],
    });
    std::fs::write(dir.join("truth.json"), truth.to_string()).unwrap();
}

/// A Python that can import open3d, or why there is none.
fn open3d_python() -> Result<String, String> {
    let python = std::env::var("JAMB_OPEN3D_PYTHON").unwrap_or_else(|_| "python3".into());
    match Command::new(&python).args(["-c", "import open3d"]).output() {
        Ok(out) if out.status.success() => Ok(python),
        Ok(_) => Err(format!(
            "{python} cannot import open3d (pip install open3d, or set JAMB_OPEN3D_PYTHON)"
        )),
        Err(e) => Err(format!("{python} did not start: {e}")),
    }
}

/// Runs the Open3D script on an exported frame; its median for the whole pipeline.
fn open3d(python: &str, dir: &Path) -> Option<f64> {
    let script = concat!(env!("CARGO_MANIFEST_DIR"), "/benches/perception_open3d.py");
    let out = Command::new(python)
        .arg(script)
        .arg(dir)
        .env("OMP_NUM_THREADS", "1")
        .output()
        .ok()?;
    let text = String::from_utf8_lossy(&out.stdout);
    for line in text.lines() {
        println!("   {line}");
    }
    if !out.status.success() {
        println!(
            "   open3d script failed: {}",
            String::from_utf8_lossy(&out.stderr)
        );
        return None;
    }
    text.lines()
        .find(|l| l.starts_with("whole pipeline"))
        .and_then(|l| l.split("median").nth(1))
        .and_then(|rest| rest.split_whitespace().next())
        .and_then(|ms| ms.parse().ok())
}

fn main() {
    // `cargo bench --bench perception -- detector` runs the detector's part alone.
    let detector_only = std::env::args().skip(1).any(|a| a == "detector");
    if !detector_only {
        geometric_pipeline();
    }
    detector_runtime();
}

/// The point-cloud pipeline's stages and whole runs on both frames, beside Open3D.
fn geometric_pipeline() {
    let params = PipelineParams::default();
    let full_resolution = PipelineParams {
        max_door_roi_points: usize::MAX,
        ..PipelineParams::default()
    };
    let python = open3d_python();
    let keep = std::env::var_os("JAMB_BENCH_EXPORT").map(PathBuf::from);
    let scratch =
        std::env::temp_dir().join(format!("jamb-perception-bench-{}", std::process::id()));
    for (name, distance) in [("door at 1.5 m", 1.5), ("door at 1.0 m", 1.0)] {
        let bench = bench_frame(name, distance);
        println!(
            "\n==== {} (640x480, {} finite points) ====",
            bench.name,
            bench.frame.cloud.finite_count()
        );
        stages(&bench, &params);
        println!("-- whole geometric pipeline (Alg. 5.2, 1 door + 1 handle) --");
        let ours = whole(&bench, "estimate_grasps (default)", &params, 100);
        println!(
            "=> {:.0} frames/s on one core (thesis: 6 frames/s)",
            1.0 / ours.as_secs_f64()
        );
        let no_refit = PipelineParams {
            door_refit_passes: 0,
            ..PipelineParams::default()
        };
        whole(
            &bench,
            "estimate_grasps (no full-box refit of the door)",
            &no_refit,
            50,
        );
        let ours_full = whole(
            &bench,
            "estimate_grasps (no stride: the thesis's order)",
            &full_resolution,
            10,
        );
        let slug = if distance > 1.2 {
            "door_1_5m"
        } else {
            "door_1_0m"
        };
        let dir = keep.clone().unwrap_or_else(|| scratch.clone()).join(slug);
        export(&bench, &dir);
        println!("-- Open3D on the same frame, one thread --");
        match &python {
            Ok(python) => {
                if let Some(o3d_ms) = open3d(python, &dir) {
                    let ratio = |d: Duration| o3d_ms / (d.as_secs_f64() * 1e3);
                    println!(
                        "=> Open3D / jamb: {:.1}x (default), {:.1}x (no stride)",
                        ratio(ours),
                        ratio(ours_full)
                    );
                }
            }
            Err(why) => println!("   skipped: {why}"),
        }
    }
    if keep.is_none() {
        let _ = std::fs::remove_dir_all(&scratch);
    }
}

/// The detector: letterboxing, the fixture's overhead, the shipped model, and its inference
/// beside onnxruntime's.
fn detector_runtime() {
    println!("\n-- detector runtime --");
    let bench = bench_frame("door at 1.5 m", 1.5);
    let image = colour_image(&bench.frame.cloud).unwrap();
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
        &format!("shipped door detector ({w}x{h}), 640x480 frame, one look"),
        30,
        || detector.detect_once(&image).unwrap(),
    );
    if detector.second_look.is_some() {
        time(
            &format!("shipped door detector ({w}x{h}), with its second look"),
            30,
            || detector.detect(&image).unwrap(),
        );
    }
    tract_beside_onnxruntime(&detector, &shipped, &image);
}

/// A Python that can import onnxruntime, or why there is none.
fn onnxruntime_python() -> Result<String, String> {
    let python = std::env::var("JAMB_ORT_PYTHON").unwrap_or_else(|_| "python3".into());
    match Command::new(&python)
        .args(["-c", "import onnxruntime"])
        .output()
    {
        Ok(out) if out.status.success() => Ok(python),
        _ => Err(format!(
            "{python} cannot import onnxruntime (pip install onnxruntime, or set JAMB_ORT_PYTHON)"
        )),
    }
}

/// The shipped model's inference alone, tract against onnxruntime on the same input, one
/// thread each, alternating in three rounds so a busy machine hits both alike.
fn tract_beside_onnxruntime(detector: &Detector, model: &Path, image: &image::RgbImage) {
    let (w, h) = detector.input_size();
    let mut input = Vec::new();
    letterbox_into(image, w, h, &mut input);
    let (output, _) = detector.infer(&input).unwrap();
    println!("\n-- detector inference: tract beside onnxruntime (one thread each) --");
    let python = match onnxruntime_python() {
        Ok(python) => python,
        Err(why) => {
            time(&format!("tract inference ({w}x{h})"), 30, || {
                detector.infer(&input).unwrap()
            });
            println!("   onnxruntime skipped: {why}");
            return;
        }
    };
    println!("tract's time per operator kind, one inference (mean of 10):");
    if let Ok(rows) = detector.profile_inference(&input, 10) {
        for (name, time, nodes) in rows.iter().take(12) {
            println!(
                "   {name:<28} {:>8.3} ms  ({nodes} nodes)",
                time.as_secs_f64() * 1e3
            );
        }
    }
    let dir = std::env::temp_dir().join(format!("jamb-ort-bench-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let to_bytes = |v: &[f32]| v.iter().flat_map(|x| x.to_le_bytes()).collect::<Vec<u8>>();
    std::fs::write(dir.join("input.f32"), to_bytes(&input)).unwrap();
    std::fs::write(dir.join("output.f32"), to_bytes(&output)).unwrap();
    let script = concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/benches/detector_onnxruntime.py"
    );
    for round in 1..=3 {
        let cpu0 = thread_cpu_ns();
        let tract = time(
            &format!("round {round}: tract inference ({w}x{h})"),
            30,
            || detector.infer(&input).unwrap(),
        );
        // `time` runs 3 warm-ups and 30 timed runs on this thread.
        let tract_cpu_ms = cpu0
            .zip(thread_cpu_ns())
            .map(|(a, b)| (b - a) as f64 / 33.0 / 1e6);
        let out = Command::new(&python)
            .env("OMP_NUM_THREADS", "1")
            .arg(script)
            .arg(model)
            .arg(dir.join("input.f32"))
            .arg(dir.join("output.f32"))
            .arg("30")
            .output();
        match out {
            Ok(out) if out.status.success() => {
                let line = String::from_utf8_lossy(&out.stdout).trim().to_string();
                let field = |name: &str| {
                    let mut words = line.split_whitespace();
                    words.find(|w| *w == name)?;
                    words.next()?.parse::<f64>().ok()
                };
                match (field("median_ms"), field("cpu_ms")) {
                    (Some(ms), cpu) => {
                        println!(
                            "round {round}: onnxruntime inference ({w}x{h})         median {ms:>9.3} ms   ({line})"
                        );
                        let cpu_ratio = tract_cpu_ms
                            .zip(cpu)
                            .map(|(t, o)| format!(", CPU time {:.2}", t / o))
                            .unwrap_or_default();
                        println!(
                            "round {round}: tract / onnxruntime: wall median {:.2}{cpu_ratio}",
                            tract.as_secs_f64() * 1e3 / ms
                        );
                    }
                    _ => println!("   onnxruntime printed: {line}"),
                }
            }
            Ok(out) => println!(
                "   onnxruntime script failed: {}",
                String::from_utf8_lossy(&out.stderr).trim()
            ),
            Err(e) => println!("   onnxruntime script could not start: {e}"),
        }
    }
    let _ = std::fs::remove_dir_all(&dir);
}
