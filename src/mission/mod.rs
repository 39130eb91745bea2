//! The mission layer's entry point: [`Executive`] starts a tree by name with parameters on
//! the configured robot and hands back a [`Mission`]; its [`MissionHandle`]s report
//! progress, cancel it (the tree is halted and the robot stopped) and await the
//! [`MissionReport`]. One mission runs at a time, whichever front-end starts it.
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
pub mod catalogue;
pub mod config;
pub mod episodes;
pub mod executive;
pub mod fault_bench;
pub mod freshness_judge;
pub mod progress;
pub mod report;
pub mod robot_time;
pub mod run;
pub mod scoring;
pub mod slot;

pub use cancel::CancelToken;
pub use config::{DetectorChoice, HttpConfig, MissionConfig, MqttConfig};
pub use executive::{simulator_for, Executive, MissionError, Params, RunOptions};
pub use progress::Progress;
pub use report::{MissionReport, Outcome};
pub use run::{Mission, MissionHandle, MissionState};
pub use scoring::{Scorer, SimulatorScorer};
pub use slot::BusyPolicy;
