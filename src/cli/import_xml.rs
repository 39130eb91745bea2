//! `jamb import-xml`: convert a BehaviorTree.CPP v4 XML file to jamb YAML.

use std::path::PathBuf;
use std::process::ExitCode;

use anyhow::Context;

use crate::bt::import_xml::import_xml;

/// Convert a BehaviorTree.CPP XML tree file to YAML (printed on standard
/// output); what cannot be converted is reported on standard error with its line.
#[derive(Debug, clap::Args)]
pub struct ImportXmlArgs {
    pub xml: PathBuf,
}

pub fn run(args: ImportXmlArgs) -> anyhow::Result<ExitCode> {
    let text = std::fs::read_to_string(&args.xml)
        .with_context(|| format!("cannot read {}", args.xml.display()))?;
    match import_xml(&text) {
        Ok(imported) => {
            print!("{}", imported.yaml);
            for issue in &imported.issues {
                eprintln!("{}:{}: {}", args.xml.display(), issue.line, issue.message);
            }
            Ok(if imported.issues.is_empty() {
                ExitCode::SUCCESS
            } else {
                ExitCode::from(3)
            })
        }
        Err(issue) => {
            eprintln!("{}:{}: {}", args.xml.display(), issue.line, issue.message);
            Ok(ExitCode::FAILURE)
        }
    }
}
