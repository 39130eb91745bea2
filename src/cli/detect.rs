//! `jamb detect`: runs the ONNX door/handle detector over a directory of images and prints the
//! detections as JSON; with `--labels`, also the per-class AP and mAP of PASCAL VOC 2012
//! (thesis 4.1.6).

use std::path::{Path, PathBuf};
use std::process::ExitCode;
use std::time::{Duration, Instant};

use anyhow::{bail, Context};
use serde_json::json;

use crate::perception::boxes_file::parse_yolo_labels;
use crate::perception::voc_eval::{evaluate_voc, EvalImage};
use crate::perception::Detector;

/// Score threshold used when evaluating, so the whole precision–recall curve is traced.
pub const EVAL_SCORE_THRESHOLD: f64 = 0.001;

/// Detect doors and handles in images; with labels, score the detector.
#[derive(Debug, clap::Args)]
pub struct DetectArgs {
    /// ONNX model, with its `.card.yaml` beside it.
    #[arg(long)]
    pub model: PathBuf,
    /// Directory of .jpg / .jpeg / .png images.
    #[arg(long)]
    pub images: PathBuf,
    /// Directory of YOLO label files (`<image stem>.txt`); enables AP / mAP.
    #[arg(long)]
    pub labels: Option<PathBuf>,
    /// Only the images named in this file (one file name a line, `#` comments), e.g. a
    /// model's held-out split.
    #[arg(long)]
    pub list: Option<PathBuf>,
    /// Minimum score (default: the card's; 0.001 when evaluating).
    #[arg(long)]
    pub score_threshold: Option<f64>,
    /// NMS IoU threshold (default: the card's).
    #[arg(long)]
    pub iou_threshold: Option<f64>,
    /// Look at each detected door again for its handles, even if the card does not ask.
    #[arg(long, conflicts_with = "one_look")]
    pub second_look: bool,
    /// Look once, even if the card asks for a second look.
    #[arg(long)]
    pub one_look: bool,
}

/// Runs the command.
pub fn run(args: DetectArgs) -> anyhow::Result<ExitCode> {
    let mut detector = Detector::load(&args.model)?;
    if let Some(s) = args.score_threshold {
        detector.score_threshold = s;
    } else if args.labels.is_some() {
        detector.score_threshold = EVAL_SCORE_THRESHOLD;
    }
    if let Some(t) = args.iou_threshold {
        detector.iou_threshold = t;
    }
    if args.one_look {
        detector.second_look = None;
    } else if args.second_look && detector.second_look.is_none() {
        detector.second_look = Some(Default::default());
    }
    let mut images = list_images(&args.images)?;
    if let Some(list) = &args.list {
        images = select_listed(images, list)?;
    }
    if images.is_empty() {
        bail!("no .jpg/.jpeg/.png images in {}", args.images.display());
    }
    let classes = detector.classes().to_vec();
    let mut per_image = Vec::with_capacity(images.len());
    let mut eval = Vec::new();
    let mut times = Vec::with_capacity(images.len());
    for path in &images {
        let img = image::open(path)
            .with_context(|| format!("reading {}", path.display()))?
            .to_rgb8();
        let t0 = Instant::now();
        let detections = detector.detect(&img)?;
        times.push(t0.elapsed());
        if let Some(dir) = &args.labels {
            let stem = path.file_stem().unwrap_or_default();
            let label_path = dir.join(stem).with_extension("txt");
            let text = std::fs::read_to_string(&label_path)
                .with_context(|| format!("reading {}", label_path.display()))?;
            let ground_truth = parse_yolo_labels(
                &text,
                img.width() as f64,
                img.height() as f64,
                &classes,
                &label_path.display().to_string(),
            )?;
            eval.push(EvalImage {
                detections: detections.clone(),
                ground_truth,
            });
        }
        per_image.push(json!({
            "image": path.file_name().map(|n| n.to_string_lossy().into_owned()),
            "width": img.width(),
            "height": img.height(),
            "detections": detections,
        }));
    }
    times.sort_unstable();
    let pick = |q: f64| ms(times[((times.len() - 1) as f64 * q).round() as usize]);
    let (in_w, in_h) = detector.input_size();
    let mut out = json!({
        "model": args.model.display().to_string(),
        "input_size": [in_w, in_h],
        "score_threshold": detector.score_threshold,
        "iou_threshold": detector.iou_threshold,
        "second_look": detector.second_look.is_some(),
        "images": per_image,
        "latency_ms": { "median": pick(0.5), "p99": pick(0.99), "max": pick(1.0) },
    });
    if args.labels.is_some() {
        out["evaluation"] = serde_json::to_value(evaluate_voc(&eval, &classes))?;
    }
    println!("{}", serde_json::to_string_pretty(&out)?);
    Ok(ExitCode::SUCCESS)
}

fn ms(d: Duration) -> f64 {
    (d.as_secs_f64() * 1e6).round() / 1e3
}

/// The images whose file names `list` names; a listed name with no image is an error, so a
/// split is never scored on fewer images than it lists.
fn select_listed(images: Vec<PathBuf>, list: &Path) -> anyhow::Result<Vec<PathBuf>> {
    let text =
        std::fs::read_to_string(list).with_context(|| format!("reading {}", list.display()))?;
    let wanted: std::collections::BTreeSet<&str> = text
        .lines()
        .map(str::trim)
        .filter(|l| !l.is_empty() && !l.starts_with('#'))
        .collect();
    let selected: Vec<PathBuf> = images
        .into_iter()
        .filter(|p| {
            p.file_name()
                .and_then(|n| n.to_str())
                .is_some_and(|n| wanted.contains(n))
        })
        .collect();
    if selected.len() != wanted.len() {
        bail!(
            "{} names {} images, {} of them found",
            list.display(),
            wanted.len(),
            selected.len()
        );
    }
    Ok(selected)
}

fn list_images(dir: &Path) -> anyhow::Result<Vec<PathBuf>> {
    let mut out = Vec::new();
    for entry in std::fs::read_dir(dir).with_context(|| format!("reading {}", dir.display()))? {
        let path = entry?.path();
        let ext = path
            .extension()
            .map(|e| e.to_string_lossy().to_ascii_lowercase())
            .unwrap_or_default();
        if matches!(ext.as_str(), "jpg" | "jpeg" | "png") {
            out.push(path);
        }
    }
    out.sort();
    Ok(out)
}
