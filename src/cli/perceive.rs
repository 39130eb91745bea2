//! `jamb perceive`: runs the grasp-pose pipeline (thesis Alg. 5.2) on one recorded RGB-D frame
//! and prints what it found as JSON.

use std::path::PathBuf;
use std::process::ExitCode;
use std::time::{Duration, Instant};

use anyhow::{bail, Context};
use nalgebra::{Isometry3, Point3, Quaternion, Translation3, UnitQuaternion};
use serde_json::{json, Map, Value};

use crate::perception::boxes_file::read_boxes_file;
use crate::perception::cloud::colour_image;
use crate::perception::detection::{Detection, DEFAULT_CLASSES};
use crate::perception::grasp::HandleOrientation;
use crate::perception::model_card::ModelCard;
use crate::perception::pcd::read_pcd;
use crate::perception::pipeline::{estimate_grasps, FrameEstimate, PipelineParams};
use crate::perception::Detector;

/// Estimate door planes, handle positions and grasp poses from a recorded frame.
#[derive(Debug, clap::Args)]
pub struct PerceiveArgs {
    /// Organized PCD frame: points in the camera frame, VIEWPOINT = camera pose in odom.
    #[arg(long)]
    pub pcd: PathBuf,
    /// RGB image for the detector (default: the cloud's own colours).
    #[arg(long)]
    pub image: Option<PathBuf>,
    /// Detections: YOLO txt (normalised to the image) or JSON (pixels of the cloud grid).
    #[arg(long)]
    pub boxes: Option<PathBuf>,
    /// ONNX detector, with its `.card.yaml` beside it; used when --boxes is not given.
    #[arg(long)]
    pub model: Option<PathBuf>,
    /// Camera pose in odom as `x,y,z,qw,qx,qy,qz`, overriding the PCD VIEWPOINT.
    #[arg(long)]
    pub camera_pose: Option<String>,
    /// Run the pipeline N times and report the median time of every stage.
    #[arg(long, default_value_t = 1)]
    pub repeat: usize,
    /// Seed of the RANSAC sampler.
    #[arg(long, default_value_t = 0)]
    pub seed: u64,
}

/// Runs the command.
pub fn run(args: PerceiveArgs) -> anyhow::Result<ExitCode> {
    if args.repeat == 0 {
        bail!("--repeat must be at least 1");
    }
    let mut cloud = read_pcd(&args.pcd)?;
    if let Some(pose) = &args.camera_pose {
        cloud.sensor_pose = parse_pose(pose)?;
    }
    let (w, h) = (cloud.width() as f64, cloud.height() as f64);
    let mut detector_ms = None;
    let detections: Vec<Detection> = match (&args.boxes, &args.model) {
        (Some(boxes), model) => {
            let classes: Vec<String> = match model {
                Some(m) => ModelCard::for_model(m)?.classes,
                None => DEFAULT_CLASSES.iter().map(|s| s.to_string()).collect(),
            };
            read_boxes_file(boxes, w, h, &classes)?
        }
        (None, Some(model)) => {
            let detector = Detector::load(model)?;
            let image = match &args.image {
                Some(p) => image::open(p)
                    .with_context(|| format!("reading {}", p.display()))?
                    .to_rgb8(),
                None => colour_image(&cloud).context("the cloud has no colours; pass --image")?,
            };
            let t0 = Instant::now();
            let found = detector.detect(&image)?;
            detector_ms = Some(ms(t0.elapsed()));
            let (sx, sy) = (w / image.width() as f64, h / image.height() as f64);
            found
                .into_iter()
                .map(|mut d| {
                    d.bbox.x1 *= sx;
                    d.bbox.x2 *= sx;
                    d.bbox.y1 *= sy;
                    d.bbox.y2 *= sy;
                    d
                })
                .collect()
        }
        (None, None) => bail!("give --boxes FILE or --model FILE"),
    };

    let mut params = PipelineParams::default();
    params.door_ransac.seed = args.seed;
    params.handle_ransac.seed = args.seed;
    let mut runs: Vec<FrameEstimate> = Vec::with_capacity(args.repeat.min(1000));
    let mut stage_samples: Vec<Vec<Duration>> = Vec::new();
    for _ in 0..args.repeat {
        let estimate = estimate_grasps(&cloud, &detections, &params)?;
        let stages = estimate.timings.stages();
        stage_samples.resize(stages.len(), Vec::new());
        for (samples, (_, d)) in stage_samples.iter_mut().zip(stages) {
            samples.push(d);
        }
        if runs.is_empty() {
            runs.push(estimate);
        }
    }
    let estimate = &runs[0];
    let mut timings = Map::new();
    for ((name, _), samples) in estimate.timings.stages().iter().zip(&mut stage_samples) {
        timings.insert(name.to_string(), json!(ms(median(samples))));
    }
    if let Some(d) = detector_ms {
        timings.insert("detector".into(), json!(d));
    }
    let out = json!({
        "doors": estimate.doors.iter().map(|d| json!({
            "class": d.class,
            "normal": [d.normal.x, d.normal.y, d.normal.z],
            "centroid": point(&d.centroid),
            "inliers": d.inliers,
            "detection": d.detection,
        })).collect::<Vec<_>>(),
        "handles": estimate.handles.iter().map(|h| json!({
            "orientation": match h.orientation {
                HandleOrientation::Horizontal => "horizontal",
                HandleOrientation::Vertical => "vertical",
            },
            "centroid": point(&h.centroid),
            "grasp": matrix(&h.grasp),
            "grasp_odom": matrix(&h.grasp_odom),
            "door": h.door,
            "points": h.points,
            "detection": h.detection,
        })).collect::<Vec<_>>(),
        "skipped": estimate.skipped.iter().map(|s| json!({
            "detection": s.detection,
            "reason": s.error.to_string(),
        })).collect::<Vec<_>>(),
        "timings_ms": Value::Object(timings),
        "runs": args.repeat,
    });
    println!("{}", serde_json::to_string_pretty(&out)?);
    Ok(ExitCode::SUCCESS)
}

fn ms(d: Duration) -> f64 {
    (d.as_secs_f64() * 1e6).round() / 1e3
}

fn median(samples: &mut [Duration]) -> Duration {
    samples.sort_unstable();
    samples.get(samples.len() / 2).copied().unwrap_or_default()
}

fn point(p: &Point3<f64>) -> [f64; 3] {
    [p.x, p.y, p.z]
}

fn matrix(pose: &Isometry3<f64>) -> Vec<Vec<f64>> {
    let m = pose.to_homogeneous();
    (0..4)
        .map(|r| (0..4).map(|c| m[(r, c)]).collect())
        .collect()
}

fn parse_pose(text: &str) -> anyhow::Result<Isometry3<f64>> {
    let v: Vec<f64> = text
        .split(',')
        .map(|s| s.trim().parse::<f64>())
        .collect::<Result<_, _>>()
        .with_context(|| format!("--camera-pose `{text}`: expected 7 numbers x,y,z,qw,qx,qy,qz"))?;
    if v.len() != 7 || v.iter().any(|x| !x.is_finite()) {
        bail!("--camera-pose `{text}`: expected 7 finite numbers x,y,z,qw,qx,qy,qz");
    }
    let q = Quaternion::new(v[3], v[4], v[5], v[6]);
    if q.norm() < 1e-9 {
        bail!("--camera-pose `{text}`: the quaternion is zero");
    }
    Ok(Isometry3::from_parts(
        Translation3::new(v[0], v[1], v[2]),
        UnitQuaternion::from_quaternion(q),
    ))
}
