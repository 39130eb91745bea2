//! The mission layer's entry point: [`Executive`] starts a tree by name with parameters on
//! the configured robot, reports progress while it runs, can be cancelled (the tree is
//! halted and the robot stopped), and returns a [`MissionReport`].
//!
//! ```no_run
//! # async fn demo() -> anyhow::Result<()> {
//! use jamb::mission::{Executive, Params};
//! let executive = Executive::from_config("config/default.yaml")?;
//! let report = executive.run("open_door", Params::new()).await?;
//! println!("{}", report.summary());
//! # Ok(()) }
//! ```

pub mod bench;
pub mod cancel;
pub mod config;
pub mod episodes;
pub mod executive;
pub mod progress;
pub mod report;

pub use cancel::CancelToken;
pub use config::{DetectorChoice, HttpConfig, MissionConfig};
pub use executive::{Executive, MissionError, Params, RunOptions};
pub use progress::Progress;
pub use report::{MissionReport, Outcome};
