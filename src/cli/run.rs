//! `jamb run`: load a tree, check it, and run it on the configured robot (the built-in
//! simulator by default), showing progress, ending with a report.

use std::io::Write as _;
use std::net::SocketAddr;
use std::path::PathBuf;
use std::process::ExitCode;
use std::sync::Arc;

use anyhow::{anyhow, Context};

use super::live::{self, LiveState};
use super::run_progress::RunProgress;
use crate::bt::testing::parse_outcome_list;
use crate::bt::trace::JsonLinesObserver;
use crate::bt::visual::TRACE_HEADER_KEY;
use crate::bt::{Observer, Value};
use crate::mission::executive::load_detector;
use crate::mission::{
    simulator_for, Executive, MissionConfig, MissionError, Outcome, Params, RunOptions,
    SimulatorScorer,
};

/// Run a tree until it finishes.
#[derive(Debug, clap::Args)]
pub struct RunArgs {
    /// The tree file (or the name of a tree in the configured tree directories).
    pub tree: String,
    /// The tree to run (default: the file's main).
    #[arg(long)]
    pub main: Option<String>,
    /// Set a port of the main tree: key=value (repeatable).
    #[arg(long = "set", value_name = "KEY=VALUE")]
    pub set: Vec<String>,
    /// Replace a leaf (instance name or kind) by a mock: NAME=outcome,outcome...
    /// (success, failure[:Code], skipped, running[:N[:then]]).
    #[arg(long = "mock", value_name = "NAME=OUTCOMES")]
    pub mock: Vec<String>,
    /// The mission configuration (default: $JAMB_CONFIG, ./config/default.yaml,
    /// ~/.config/jamb/config.yaml, the built-in defaults; the first that exists).
    #[arg(long)]
    pub config: Option<PathBuf>,
    /// The simulator's world file (overrides the configuration's).
    #[arg(long)]
    pub world: Option<PathBuf>,
    /// Print the final report as JSON on stdout.
    #[arg(long)]
    pub json: bool,
    /// Write the trace as JSON lines.
    #[arg(long, value_name = "FILE.jsonl")]
    pub trace: Option<PathBuf>,
    /// Print only the report, no progress.
    #[arg(long)]
    pub quiet: bool,
    /// Print every status change of every node as well.
    #[arg(short, long, conflicts_with = "quiet")]
    pub verbose: bool,
    /// Serve a live picture of the run on 127.0.0.1 (see --live-port).
    #[arg(long)]
    pub live: bool,
    /// Port of the live view (0 picks a free one).
    #[arg(long, default_value_t = 8471)]
    pub live_port: u16,
    /// Pace the simulator at wall-clock speed (for watching the live view); without it the
    /// simulated robot runs as fast as the machine allows, on the same simulated time.
    #[arg(long)]
    pub realtime: bool,
    /// With --live: seconds to keep serving after the run ends (default: until Ctrl-C).
    #[arg(long)]
    pub live_linger: Option<f64>,
    /// The skill manifests directory (overrides the configuration's).
    #[arg(long)]
    pub skills: Option<PathBuf>,
}

fn key_value(text: &str, what: &str) -> anyhow::Result<(String, String)> {
    let (k, v) = text
        .split_once('=')
        .ok_or_else(|| anyhow!("--{what} expects KEY=VALUE, got '{text}'"))?;
    Ok((k.trim().to_string(), v.to_string()))
}

pub fn run(args: RunArgs) -> anyhow::Result<ExitCode> {
    let mut config = MissionConfig::find(args.config.as_deref())?;
    if let Some(world) = &args.world {
        config.world = Some(world.clone());
    }
    if let Some(skills) = &args.skills {
        config.skills = skills.clone();
    }
    let sim = simulator_for(&config)?;
    if args.realtime {
        sim.pace_at_wall_speed();
    }
    let detector = Arc::new(load_detector(&config)?);
    let executive = Executive::with_robot(config, sim.robot(), detector)?;

    let mut mocks = Vec::new();
    for m in &args.mock {
        let (name, outcomes) = key_value(m, "mock")?;
        let outcomes = parse_outcome_list(&outcomes).map_err(|e| anyhow!("--mock {name}: {e}"))?;
        mocks.push((name, outcomes));
    }
    let mut params = Params::new();
    for s in &args.set {
        let (k, v) = key_value(s, "set")?;
        params.insert(k, Value::String(v));
    }
    let mut options = RunOptions {
        main: args.main.clone(),
        mocks,
        allow_paths: true,
        // The report gets the simulator's truth; the skills never see it.
        scorers: vec![Box::new(SimulatorScorer::new(&sim))],
        ..RunOptions::default()
    };
    let outline = match executive.outline(&args.tree, &options) {
        Ok(o) => o,
        Err(MissionError::Tree(e)) => {
            eprintln!("{e}");
            return Ok(ExitCode::FAILURE);
        }
        Err(e) => return Err(e.into()),
    };
    let mut observers: Vec<Box<dyn Observer>> = Vec::new();
    if let Some(path) = &args.trace {
        let file = std::fs::File::create(path)
            .with_context(|| format!("cannot create {}", path.display()))?;
        let mut out = std::io::BufWriter::new(file);
        let header = serde_json::json!({ TRACE_HEADER_KEY: outline });
        writeln!(out, "{header}").with_context(|| format!("cannot write {}", path.display()))?;
        observers.push(Box::new(JsonLinesObserver::new(out)));
    }
    let progress = (!args.quiet).then(|| {
        let (display, sink) = RunProgress::start(args.verbose);
        options.on_event = Some(sink);
        display
    });
    let runtime = tokio::runtime::Builder::new_current_thread()
        .enable_all()
        .build()?;
    if args.live {
        let state = LiveState::new(&args.tree, outline);
        observers.push(Box::new(state.observer()));
        let addr = SocketAddr::from(([127, 0, 0, 1], args.live_port));
        let bound = runtime.block_on(live::serve(state, addr))?;
        eprintln!("live view: http://{bound}/");
    }
    options.observers = observers;
    let result = runtime.block_on(executive.run_with(&args.tree, params, options));
    if let Some(display) = &progress {
        display.finish();
    }
    let report = match result {
        Ok(r) => r,
        Err(MissionError::Tree(e)) | Err(MissionError::Params(e)) => {
            eprintln!("{e}");
            return Ok(ExitCode::FAILURE);
        }
        Err(e) => return Err(e.into()),
    };
    if args.live {
        runtime.block_on(async {
            match args.live_linger {
                Some(seconds) if seconds.is_finite() => {
                    tokio::time::sleep(std::time::Duration::from_secs_f64(seconds.max(0.0))).await
                }
                _ => {
                    eprintln!("run finished; the live view stays up until Ctrl-C");
                    let _ = tokio::signal::ctrl_c().await;
                }
            }
        });
    }
    if args.json {
        // A reader that went away (`| head`) is not an error of the run.
        let _ = writeln!(
            std::io::stdout(),
            "{}",
            serde_json::to_string_pretty(&report)?
        );
    } else {
        let _ = write!(std::io::stdout(), "{}", report.summary());
        let result = match report.outcome {
            Outcome::Success => format!(
                "result: success in {:.3} s ({} ticks)",
                report.duration_s, report.ticks
            ),
            _ => format!(
                "result: {} in {:.3} s ({} ticks): {}{}",
                if report.outcome == Outcome::Cancelled {
                    "cancelled"
                } else {
                    "failure"
                },
                report.duration_s,
                report.ticks,
                report
                    .failure_message
                    .clone()
                    .or(report.failure_reason.clone())
                    .unwrap_or_default(),
                report
                    .failed_at
                    .as_ref()
                    .map(|p| format!(" at {p}"))
                    .unwrap_or_default()
            ),
        };
        let _ = writeln!(std::io::stdout(), "{result}");
    }
    Ok(if report.outcome == Outcome::Success {
        ExitCode::SUCCESS
    } else {
        ExitCode::FAILURE
    })
}
