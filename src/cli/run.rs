//! `jamb run`: load a tree, check it, and run it to completion.

use std::collections::HashMap;
use std::path::PathBuf;
use std::process::ExitCode;
use std::sync::{Arc, Mutex};

use anyhow::{anyhow, Context};

use crate::bt::loader::LeafOverride;
use crate::bt::testing::{declare_mock, mock_override, parse_outcome_list, MockScript};
use crate::bt::trace::{JsonLinesObserver, LogObserver};
use crate::bt::{Blackboard, BuildOptions, Observer, Status, TraceEvent, TreeSet, Value};

use super::live::{self, LiveState};
use super::palette;
use crate::bt::visual::TRACE_HEADER_KEY;
use std::io::Write as _;
use std::net::SocketAddr;

/// Run a tree until it finishes.
#[derive(Debug, clap::Args)]
pub struct RunArgs {
    /// The tree file.
    pub tree: PathBuf,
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
    /// Write the trace as JSON lines.
    #[arg(long, value_name = "FILE.jsonl")]
    pub trace: Option<PathBuf>,
    /// Print only failures and the result, not every leaf change.
    #[arg(long)]
    pub quiet: bool,
    /// Serve a live picture of the run on 127.0.0.1 (see --live-port).
    #[arg(long)]
    pub live: bool,
    /// Port of the live view (0 picks a free one).
    #[arg(long, default_value_t = 8471)]
    pub live_port: u16,
    /// With --live: seconds to keep serving after the run ends (default: until Ctrl-C).
    #[arg(long)]
    pub live_linger: Option<f64>,
    #[arg(long)]
    pub skills: Option<PathBuf>,
}

fn key_value(text: &str, what: &str) -> anyhow::Result<(String, String)> {
    let (k, v) = text
        .split_once('=')
        .ok_or_else(|| anyhow!("--{what} expects KEY=VALUE, got '{text}'"))?;
    Ok((k.trim().to_string(), v.to_string()))
}

/// Remembers the first leaf failure of the last root tick's cascade, to
/// say where a failed run failed.
#[derive(Default)]
struct FailureOrigin {
    leaf: Option<TraceEvent>,
}

impl Observer for FailureOrigin {
    fn on_event(&mut self, event: &TraceEvent) {
        if event.to == Status::Failure && event.node.is_leaf {
            self.leaf = Some(event.clone());
        }
    }
}

pub fn run(args: RunArgs) -> anyhow::Result<ExitCode> {
    let mut registry = palette::registry(args.skills.as_deref(), Some(&args.tree))?;
    let mut scripts: HashMap<String, Arc<Mutex<MockScript>>> = HashMap::new();
    for m in &args.mock {
        let (name, outcomes) = key_value(m, "mock")?;
        let outcomes = parse_outcome_list(&outcomes).map_err(|e| anyhow!("--mock {name}: {e}"))?;
        declare_mock(&mut registry, &name, &outcomes);
        scripts.insert(name, MockScript::new(outcomes));
    }
    let set = match TreeSet::load_file(&args.tree, &registry, args.main.as_deref()) {
        Ok(set) => set,
        Err(errors) => {
            eprintln!("{errors}");
            return Ok(ExitCode::FAILURE);
        }
    };
    let raw: Vec<(String, Value)> = args
        .set
        .iter()
        .map(|s| key_value(s, "set").map(|(k, v)| (k, Value::String(v))))
        .collect::<anyhow::Result<_>>()?;
    let params = set.check_params(&set.main, &raw).map_err(|e| anyhow!(e))?;
    let blackboard = Blackboard::new();
    for (k, v) in params {
        blackboard.set(&k, v);
    }
    let override_fn = mock_override(scripts);
    let mut tree = set.instantiate(
        &set.main,
        BuildOptions {
            blackboard: Some(blackboard),
            clock: None,
            leaf_override: Some(&override_fn as &LeafOverride),
        },
    )?;
    if let Some(path) = &args.trace {
        let file = std::fs::File::create(path)
            .with_context(|| format!("cannot create {}", path.display()))?;
        let mut out = std::io::BufWriter::new(file);
        let header = serde_json::json!({ TRACE_HEADER_KEY: tree.outline() });
        writeln!(out, "{header}").with_context(|| format!("cannot write {}", path.display()))?;
        tree.add_observer(Box::new(JsonLinesObserver::new(out)));
    }
    if !args.quiet {
        tree.add_observer(Box::new(LogObserver::new(std::io::stderr(), true)));
    }
    let origin = Arc::new(Mutex::new(FailureOrigin::default()));
    tree.add_observer(Box::new(origin.clone()));
    let runtime = tokio::runtime::Builder::new_multi_thread()
        .worker_threads(2)
        .enable_all()
        .build()?;
    if args.live {
        let state = LiveState::new(&set.main, tree.outline());
        tree.add_observer(Box::new(state.observer()));
        let addr = SocketAddr::from(([127, 0, 0, 1], args.live_port));
        let bound = runtime.block_on(live::serve(state, addr))?;
        eprintln!("live view: http://{bound}/");
    }
    let started = std::time::Instant::now();
    let status = runtime.block_on(tree.run());
    let elapsed = started.elapsed().as_secs_f64();
    if args.live {
        runtime.block_on(async {
            match args.live_linger {
                Some(seconds) => {
                    tokio::time::sleep(std::time::Duration::from_secs_f64(seconds.max(0.0))).await
                }
                None => {
                    eprintln!("run finished; the live view stays up until Ctrl-C");
                    let _ = tokio::signal::ctrl_c().await;
                }
            }
        });
    }
    match status {
        Status::Success | Status::Skipped => {
            println!(
                "result: {status} in {elapsed:.3} s ({} ticks)",
                tree.ticks()
            );
            Ok(ExitCode::SUCCESS)
        }
        _ => {
            let reason = tree
                .failure()
                .map(|f| f.to_string())
                .unwrap_or_else(|| "failed".into());
            let at = origin
                .lock()
                .ok()
                .and_then(|o| o.leaf.as_ref().map(|e| format!(" at {}", e.node.path)))
                .unwrap_or_default();
            println!(
                "result: failure in {elapsed:.3} s ({} ticks): {reason}{at}",
                tree.ticks()
            );
            Ok(ExitCode::FAILURE)
        }
    }
}
