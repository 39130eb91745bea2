//! `jamb run`: load a tree, check it, and run it to completion.

use std::collections::HashMap;
use std::path::PathBuf;
use std::process::ExitCode;
use std::sync::{Arc, Mutex};

use anyhow::{anyhow, Context};

use crate::bt::loader::{LeafOverride, OverrideArgs};
use crate::bt::testing::{parse_outcome_list, MockLeaf, MockScript};
use crate::bt::trace::{JsonLinesObserver, LogObserver};
use crate::bt::{Behavior, Blackboard, BuildOptions, Observer, Status, TraceEvent, TreeSet, Value};

use super::palette;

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
        if !registry.contains(&name) {
            let mut spec =
                crate::bt::NodeSpec::new(&name, crate::bt::Category::Leaf, "mocked leaf");
            spec.open_ports = true;
            registry.register(
                spec,
                Arc::new(|_| Err("mocks are built by the runner".to_string())),
            );
        }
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
    let override_fn = move |a: OverrideArgs<'_>| -> Option<Box<dyn Behavior>> {
        let script = scripts
            .get(&a.info.name)
            .or_else(|| scripts.get(&a.info.kind))?;
        Some(Box::new(MockLeaf::new(
            script.clone(),
            a.ports.clone(),
            a.blackboard.clone(),
        )))
    };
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
        tree.add_observer(Box::new(JsonLinesObserver::new(std::io::BufWriter::new(
            file,
        ))));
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
    let started = std::time::Instant::now();
    let status = runtime.block_on(tree.run());
    let elapsed = started.elapsed().as_secs_f64();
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
