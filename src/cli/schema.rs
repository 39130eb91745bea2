//! `jamb schema`: the JSON Schema of tree files, for editors.

use std::path::PathBuf;
use std::process::ExitCode;

use crate::bt::schema::tree_schema;

use super::palette;

/// Print a JSON Schema of the tree format with every node kind and skill.
#[derive(Debug, clap::Args)]
pub struct SchemaArgs {
    #[arg(long)]
    pub skills: Option<PathBuf>,
}

pub fn run(args: SchemaArgs) -> anyhow::Result<ExitCode> {
    let registry = palette::registry(args.skills.as_deref(), None)?;
    println!("{}", serde_json::to_string_pretty(&tree_schema(&registry))?);
    Ok(ExitCode::SUCCESS)
}
