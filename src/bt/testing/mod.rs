//! Tree tests: scripted mock leaves, counters over a run, a Rust test
//! harness on virtual time, and YAML scenario files.

mod harness;
mod mock;
mod rate;
mod scenario;
pub mod shapes;
mod stats;

pub use harness::{TreeConvert, TreeTest, TreeTestBuilder};
pub use mock::{
    declare_mock, mock_override, parse_outcome_list, MockLeaf, MockOutcome, MockScript,
    ScriptedStatus,
};
pub use rate::tick_rate;
pub use scenario::{
    run_scenario_file, run_scenarios, run_scenarios_converted, scenario_files, ScenarioReport,
};
pub use stats::RunStats;
