//! `jamb sim`: the built-in door world. `jamb sim render` writes what the head camera sees.

use std::path::PathBuf;
use std::process::ExitCode;

use anyhow::Context;

use crate::backends::sim::label_boxes::{label_boxes, panel_class};
use crate::backends::sim::{output, SimBackend, WorldSpec};

/// Arguments of `jamb sim`.
#[derive(Debug, clap::Args)]
pub struct SimArgs {
    #[command(subcommand)]
    pub command: SimCommand,
}

/// What to do with the simulator.
#[derive(Debug, clap::Subcommand)]
pub enum SimCommand {
    /// Render one head-camera frame: rgb.png, depth.png, cloud.pcd and camera.json (and
    /// labels.txt with --labels).
    Render(RenderArgs),
}

/// Arguments of `jamb sim render`.
#[derive(Debug, clap::Args)]
pub struct RenderArgs {
    /// World file (YAML); the built-in default world when omitted.
    #[arg(long)]
    pub world: Option<PathBuf>,
    /// Output directory (created if missing).
    #[arg(long)]
    pub out: PathBuf,
    /// Point the head first: pan angle (rad).
    #[arg(long, allow_hyphen_values = true)]
    pub pan: Option<f64>,
    /// Point the head first: tilt angle (rad; negative looks down).
    #[arg(long, allow_hyphen_values = true)]
    pub tilt: Option<f64>,
    /// Open a door before rendering, as NAME=OPENING (rad or m); repeatable.
    #[arg(long = "open", value_name = "NAME=OPENING")]
    pub open: Vec<String>,
    /// Also write labels.txt: YOLO boxes (door, handle, cabinet door, refrigerator door) of
    /// every door and handle in view, from the simulator's ground truth.
    #[arg(long)]
    pub labels: bool,
    /// Write only rgb.png (and labels.txt): no depth image, cloud or camera file.
    #[arg(long)]
    pub rgb_only: bool,
}

/// Runs `jamb sim`.
pub fn run(args: SimArgs) -> anyhow::Result<ExitCode> {
    match args.command {
        SimCommand::Render(a) => render(a),
    }
}

fn render(args: RenderArgs) -> anyhow::Result<ExitCode> {
    let spec = match &args.world {
        Some(path) => WorldSpec::from_file(path)?,
        None => WorldSpec::default_world(),
    };
    let name = spec.name.clone();
    let panel_classes: Vec<usize> = spec.doors.iter().map(panel_class).collect();
    let sim = SimBackend::new(spec)?;
    let truth = sim.ground_truth();
    for item in &args.open {
        let (door, value) = item
            .split_once('=')
            .with_context(|| format!("--open expects NAME=OPENING, got `{item}`"))?;
        let value: f64 = value
            .parse()
            .with_context(|| format!("--open {door}: `{value}` is not a number"))?;
        anyhow::ensure!(
            truth.set_door_position(door, value),
            "no door named `{door}`"
        );
    }
    let robot = sim.robot();
    futures::executor::block_on(async {
        if args.pan.is_some() || args.tilt.is_some() {
            let state = robot.arm.joint_state().await?;
            let pan = args.pan.or(state.position("head_pan_joint")).unwrap_or(0.0);
            let tilt = args
                .tilt
                .or(state.position("head_tilt_joint"))
                .unwrap_or(0.0);
            robot.camera.point_head(pan, tilt).await?;
        }
        let frame = robot.camera.capture().await?;
        std::fs::create_dir_all(&args.out)
            .with_context(|| format!("cannot create {}", args.out.display()))?;
        output::write_png(&frame, &args.out.join("rgb.png"))?;
        if !args.rgb_only {
            output::write_depth_png(&frame, &args.out.join("depth.png"))?;
            output::write_pcd(&frame, &args.out.join("cloud.pcd"))?;
            output::write_camera_json(&frame, &name, &args.out.join("camera.json"))?;
        }
        if args.labels {
            let (w, h) = (frame.cloud.width() as u32, frame.cloud.height() as u32);
            let rendered = truth.render_labelled(false, 0);
            let mut text = String::new();
            for b in label_boxes(&rendered.labels, w, h, &panel_classes) {
                text.push_str(&b.yolo_line(w, h));
                text.push('\n');
            }
            let path = args.out.join("labels.txt");
            std::fs::write(&path, text)
                .with_context(|| format!("cannot write {}", path.display()))?;
        }
        println!(
            "world `{name}`: {}x{} frame, {} points with a return, written to {}",
            frame.cloud.width(),
            frame.cloud.height(),
            frame.cloud.finite_count(),
            args.out.display()
        );
        anyhow::Ok(())
    })?;
    Ok(ExitCode::SUCCESS)
}
