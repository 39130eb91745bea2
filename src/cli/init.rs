//! `jamb init DIR`: an editable copy of the built-in defaults (configuration, worlds,
//! trees, skill manifests, the URDF and the detector) to start a project from.

use std::path::PathBuf;
use std::process::ExitCode;

use anyhow::Context;

/// Write an editable copy of the built-in defaults.
#[derive(Debug, clap::Args)]
pub struct InitArgs {
    /// The directory to write into (created when missing).
    pub dir: PathBuf,
    /// Replace files of the defaults that already exist there.
    #[arg(long)]
    pub force: bool,
}

pub fn run(args: InitArgs) -> anyhow::Result<ExitCode> {
    let written = crate::files::write_builtin_copy(&args.dir, args.force)
        .with_context(|| format!("jamb init {}", args.dir.display()))?;
    let config = args.dir.join(crate::mission::config::CHECKOUT_CONFIG);
    println!("wrote {} files under {}", written.len(), args.dir.display());
    println!(
        "run a tree from there with `jamb run open_door` (in {}), or anywhere with \
         `jamb run --config {} open_door` or JAMB_CONFIG={}",
        args.dir.display(),
        config.display(),
        config.display()
    );
    Ok(ExitCode::SUCCESS)
}
