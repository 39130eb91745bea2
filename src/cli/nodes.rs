//! `jamb nodes`: the palette of node kinds with their parameters and ports.

use std::path::PathBuf;
use std::process::ExitCode;

use crate::bt::{Category, PortDirection};

use super::palette;

/// List the node kinds (built-ins and skills) with their ports.
#[derive(Debug, clap::Args)]
pub struct NodesArgs {
    #[arg(long)]
    pub skills: Option<PathBuf>,
}

pub fn run(args: NodesArgs) -> anyhow::Result<ExitCode> {
    let registry = palette::registry(args.skills.as_deref(), None)?;
    let groups = [
        ("Controls", "control"),
        ("Decorators", "decorator"),
        ("Leaves", "leaf"),
        ("Subtrees", "subtree"),
    ];
    for (title, category) in groups {
        println!("{title}:");
        for spec in registry.specs().filter(|s| s.category.name() == category) {
            let children = match spec.category {
                Category::Control {
                    min,
                    max: Some(max),
                } if min == max => format!(" [{min} children]"),
                Category::Control {
                    min,
                    max: Some(max),
                } => format!(" [{min}-{max} children]"),
                Category::Control { min, max: None } if min > 1 => {
                    format!(" [at least {min} children]")
                }
                _ => String::new(),
            };
            println!("  {}{children} — {}", spec.kind, spec.description);
            for p in &spec.ports {
                let dir = match p.direction {
                    PortDirection::Input => "in",
                    PortDirection::Output => "out",
                    PortDirection::Inout => "inout",
                };
                let default = p
                    .default
                    .as_ref()
                    .map(|d| format!(" = {d}"))
                    .unwrap_or_default();
                let desc = if p.description.is_empty() {
                    String::new()
                } else {
                    format!("  {}", p.description)
                };
                println!("      {dir:<5} {}: {}{default}{desc}", p.name, p.ty);
            }
            if !spec.failures.is_empty() {
                println!("      fails with: {}", spec.failures.join(", "));
            }
        }
    }
    Ok(ExitCode::SUCCESS)
}
