//! `jamb call`: start a tree on a running `jamb serve` through `/jamb/run_tree`, print the
//! feedback and the result.

use std::io::Write as _;
use std::path::PathBuf;
use std::process::ExitCode;

use anyhow::anyhow;

use crate::backends::ros2::context::create_node;
use crate::backends::ros2::msg::jamb::RunTreeGoal;
use crate::backends::ros2::Ros2Config;
use crate::frontends::ros2_action::client::{call_run_tree, create_run_tree_client, CallOptions};

/// Start a tree on a running `jamb serve` and wait for its result.
#[derive(Debug, clap::Args)]
pub struct CallArgs {
    /// The tree's name (in the server's tree directories).
    pub tree: String,
    /// The tree to run inside the file (default: its main).
    #[arg(long)]
    pub main: Option<String>,
    /// Set a port of the main tree: key=value (repeatable).
    #[arg(long = "set", value_name = "KEY=VALUE")]
    pub set: Vec<String>,
    /// The parameters as YAML (instead of --set).
    #[arg(long, conflicts_with = "set")]
    pub params_yaml: Option<String>,
    /// The mission configuration whose `ros2` file names the action and the domain.
    #[arg(long)]
    pub config: Option<PathBuf>,
    /// Seconds to wait for the server to appear.
    #[arg(long, default_value_t = 15.0)]
    pub discovery_timeout: f64,
    /// Seconds to wait for the result.
    #[arg(long, default_value_t = 600.0)]
    pub timeout: f64,
    /// Print the report (YAML) after the result.
    #[arg(long)]
    pub report: bool,
}

/// `--set` pairs as a YAML mapping of strings.
fn params_yaml(set: &[String]) -> anyhow::Result<String> {
    let mut map = std::collections::BTreeMap::new();
    for s in set {
        let (k, v) = s
            .split_once('=')
            .ok_or_else(|| anyhow!("--set expects KEY=VALUE, got '{s}'"))?;
        map.insert(k.trim().to_string(), v.to_string());
    }
    if map.is_empty() {
        return Ok(String::new());
    }
    Ok(serde_saphyr::to_string(&map)?)
}

pub fn run(args: CallArgs) -> anyhow::Result<ExitCode> {
    let mission = crate::mission::MissionConfig::find(args.config.as_deref())?;
    let ros2 = Ros2Config::load(&mission.ros2)?;
    let goal = RunTreeGoal {
        tree: args.tree.clone(),
        main: args.main.clone().unwrap_or_default(),
        params_yaml: match &args.params_yaml {
            Some(y) => y.clone(),
            None => params_yaml(&args.set)?,
        },
    };
    let runtime = tokio::runtime::Builder::new_multi_thread()
        .worker_threads(1)
        .enable_all()
        .build()?;
    let outcome = runtime.block_on(async {
        let mut node = create_node(
            ros2.domain_id,
            ros2.localhost_only,
            &ros2.namespace,
            &format!("{}_call", ros2.node_name),
        )?;
        let client = create_run_tree_client(
            &mut node,
            ros2.service_mapping.mapping(),
            &ros2.run_tree.action,
        )?;
        let spinner = node.spinner().map_err(|e| anyhow!("spinner: {e:?}"))?;
        tokio::spawn(async move {
            let _ = spinner.spin().await;
        });
        let options = CallOptions {
            discovery_timeout: args.discovery_timeout,
            result_timeout: args.timeout,
            cancel_when: None,
            on_feedback: Some(Box::new(|f| {
                eprintln!("[{} recoveries] {}", f.recoveries, f.last_event);
            })),
        };
        anyhow::Ok(call_run_tree(&node, &client, goal, options).await?)
    })?;
    let r = &outcome.result;
    let mut out = std::io::stdout();
    let _ = writeln!(
        out,
        "status: {:?}\nsuccess: {}\nfailure_reason: {}\nserver found after {:.3} s; goal accepted \
         after {:.4} s, result after {:.4} s",
        outcome.status,
        r.success,
        r.failure_reason,
        outcome.discovery_seconds,
        outcome.accept_seconds,
        outcome.total_seconds
    );
    if args.report {
        let _ = writeln!(out, "{}", r.report_yaml);
    }
    Ok(if r.success {
        ExitCode::SUCCESS
    } else {
        ExitCode::FAILURE
    })
}
