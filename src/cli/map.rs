//! `jamb map list|show ID|export FILE.yaml|import FILE.yaml`: the semantic map
//! of doors, for people.

use std::io::Write;
use std::path::PathBuf;
use std::process::ExitCode;

use crate::mission::MissionConfig;
use crate::semantic_map::{DoorRecord, SemanticMap};

/// Inspect, export and import the semantic map.
#[derive(Debug, clap::Args)]
pub struct MapArgs {
    /// Database file (default: DATA_DIR/semantic_map.sqlite, DATA_DIR from the mission
    /// configuration or JAMB_DATA_DIR: the map `jamb run` writes).
    #[arg(long, global = true)]
    pub db: Option<PathBuf>,
    /// The mission configuration (found as `jamb run` finds it when not given).
    #[arg(long, global = true)]
    pub config: Option<PathBuf>,
    #[command(subcommand)]
    pub action: MapAction,
}

#[derive(Debug, clap::Subcommand)]
pub enum MapAction {
    /// One line per door: id, class, model, handle position, failures.
    List,
    /// One door in full, as YAML.
    Show { id: String },
    /// Writes every door and experience to a YAML file.
    Export { file: PathBuf },
    /// Reads doors (and experiences) from a YAML file, in one transaction.
    Import { file: PathBuf },
}

fn summary(d: &DoorRecord) -> String {
    let p = d.handle_pose.position;
    format!(
        "{:<24} {:<18} {:<10} [{:.3}, {:.3}, {:.3}]  opening {}  failures {}",
        d.id,
        d.class.name(),
        d.model.map_or("-", |m| m.kind().name()),
        p.x,
        p.y,
        p.z,
        d.opening.map_or("-".to_string(), |o| format!("{o:.3}")),
        d.failures
    )
}

pub fn run(args: MapArgs) -> anyhow::Result<ExitCode> {
    let db = match args.db {
        Some(p) => p,
        None => {
            let config = MissionConfig::find(args.config.as_deref())?;
            let dir = config.data_dir.ok_or_else(|| {
                anyhow::anyhow!("the configuration names no data directory; pass --db")
            })?;
            dir.join(crate::semantic_map::DATABASE_FILE)
        }
    };
    let mut map = SemanticMap::open(&db)?;
    let stdout = std::io::stdout();
    let mut out = stdout.lock();
    match args.action {
        MapAction::List => {
            for d in map.doors()? {
                writeln!(out, "{}", summary(&d))?;
            }
            let store = map.experiences()?;
            writeln!(out, "{} experiences", store.experiences.len())?;
        }
        MapAction::Show { id } => match map.door(&id)? {
            Some(d) => write!(
                out,
                "{}",
                serde_saphyr::to_string(&d).map_err(|e| anyhow::anyhow!("{e}"))?
            )?,
            None => {
                eprintln!("no door {id:?} in {}", db.display());
                return Ok(ExitCode::from(1));
            }
        },
        MapAction::Export { file } => {
            map.export_yaml_file(&file)?;
            writeln!(out, "exported to {}", file.display())?;
        }
        MapAction::Import { file } => {
            map.import_yaml_file(&file)?;
            writeln!(out, "imported {}", file.display())?;
        }
    }
    Ok(ExitCode::SUCCESS)
}
