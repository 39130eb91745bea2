//! The Rust API for tree tests: load a tree, mock leaves by instance name or
//! kind, tick on virtual time, and inspect statuses, counts and the trace.
//!
//! ```
//! use jamb::bt::testing::{MockOutcome, TreeTest};
//! use jamb::bt::{Registry, Status};
//!
//! let yaml = "trees: { Main: { root: { RetryUntilSuccessful: { num_attempts: 3, child: Grasp } } } }";
//! let mut test = TreeTest::builder(Registry::with_builtins())
//!     .mock("Grasp", vec![MockOutcome::failure("GraspMissed"), MockOutcome::success()])
//!     .load_str(yaml)
//!     .unwrap();
//! assert_eq!(test.run(100), Status::Success);
//! assert_eq!(test.calls("Grasp"), 2);
//! ```

use std::collections::HashMap;
use std::path::Path;
use std::sync::{Arc, Mutex, MutexGuard};
use std::time::Duration;

use crate::bt::blackboard::Blackboard;
use crate::bt::clock::VirtualClock;
use crate::bt::loader::{BuildOptions, LeafOverride, TreeSet};
use crate::bt::ports::Value;
use crate::bt::registry::Registry;
use crate::bt::status::Status;
use crate::bt::tree::Tree;
use crate::bt::yaml::YamlNode;

use super::mock::{declare_mock, mock_override, MockOutcome, MockScript};
use super::stats::RunStats;

/// Turns a loaded tree set into the one to run, for example its XML
/// round trip, so a test can check that the conversion keeps behaviour.
pub type TreeConvert = Arc<dyn Fn(&TreeSet) -> Result<TreeSet, String> + Send + Sync>;

/// Sets up a [`TreeTest`].
pub struct TreeTestBuilder {
    registry: Registry,
    mocks: Vec<(String, Vec<MockOutcome>)>,
    entries: Vec<(String, Value)>,
    main: Option<String>,
    tick: Duration,
    convert: Option<TreeConvert>,
}

impl TreeTestBuilder {
    /// Replaces every leaf whose instance name (preferred) or kind is `key`.
    /// The kind need not be registered.
    pub fn mock(mut self, key: &str, outcomes: Vec<MockOutcome>) -> Self {
        self.mocks.push((key.to_string(), outcomes));
        self
    }

    /// An initial blackboard entry.
    pub fn entry(mut self, key: &str, value: impl Into<Value>) -> Self {
        self.entries.push((key.to_string(), value.into()));
        self
    }

    /// Runs this tree instead of the file's `main`.
    pub fn main(mut self, tree: &str) -> Self {
        self.main = Some(tree.to_string());
        self
    }

    /// Virtual time per root tick (default 10 ms).
    pub fn tick_duration(mut self, tick: Duration) -> Self {
        self.tick = tick;
        self
    }

    /// Runs the tree `convert` makes of the loaded one (with the mocks declared).
    pub fn convert(mut self, convert: TreeConvert) -> Self {
        self.convert = Some(convert);
        self
    }

    /// The registry with every mocked key declared as an open-ported leaf,
    /// unless it is already a registered kind.
    fn registry_with_mocks(&self) -> Registry {
        let mut registry = self.registry.clone();
        for (key, outcomes) in &self.mocks {
            declare_mock(&mut registry, key, outcomes);
        }
        registry
    }

    pub fn load_file(self, path: &Path) -> Result<TreeTest, String> {
        let registry = self.registry_with_mocks();
        let set =
            TreeSet::load_file(path, &registry, self.main.as_deref()).map_err(|e| e.to_string())?;
        self.build(&set)
    }

    pub fn load_str(self, yaml: &str) -> Result<TreeTest, String> {
        let registry = self.registry_with_mocks();
        let set = TreeSet::load_str(yaml, "<inline>", &registry, self.main.as_deref())
            .map_err(|e| e.to_string())?;
        self.build(&set)
    }

    pub fn load_document(
        self,
        doc: &YamlNode,
        label: &str,
        dir: &Path,
    ) -> Result<TreeTest, String> {
        let registry = self.registry_with_mocks();
        let set = TreeSet::load_document(doc, label, dir, &registry, self.main.as_deref())
            .map_err(|e| e.to_string())?;
        self.build(&set)
    }

    /// Builds the tree from a loaded set (converted first, when asked),
    /// with the mocks in place.
    pub fn build(self, set: &TreeSet) -> Result<TreeTest, String> {
        let converted;
        let set = match &self.convert {
            Some(convert) => {
                converted = convert(set)?;
                &converted
            }
            None => set,
        };
        let scripts: HashMap<String, Arc<Mutex<MockScript>>> = self
            .mocks
            .into_iter()
            .map(|(k, outcomes)| (k, MockScript::new(outcomes)))
            .collect();
        let override_fn = mock_override(scripts);
        let clock = Arc::new(VirtualClock::new());
        let blackboard = Blackboard::new();
        for (k, v) in self.entries {
            blackboard
                .set(&k, v)
                .map_err(|e| format!("initial blackboard: {e}"))?;
        }
        let stats = Arc::new(Mutex::new(RunStats::default()));
        let mut tree = set
            .instantiate(
                &set.main,
                BuildOptions {
                    blackboard: Some(blackboard),
                    clock: Some(clock.clone()),
                    leaf_override: Some(&override_fn as &LeafOverride),
                },
            )
            .map_err(|e| e.to_string())?;
        tree.add_observer(Box::new(stats.clone()));
        Ok(TreeTest {
            tree,
            clock,
            stats,
            tick: self.tick,
            steps: Vec::new(),
        })
    }
}

/// A tree under test on virtual time.
pub struct TreeTest {
    tree: Tree,
    clock: Arc<VirtualClock>,
    stats: Arc<Mutex<RunStats>>,
    tick: Duration,
    /// The status each step returned.
    steps: Vec<Status>,
}

impl TreeTest {
    pub fn builder(registry: Registry) -> TreeTestBuilder {
        TreeTestBuilder {
            registry,
            mocks: Vec::new(),
            entries: Vec::new(),
            main: None,
            tick: Duration::from_millis(10),
            convert: None,
        }
    }

    /// One step: [`Tree::tick_once`] (the root, re-ticked at once while a
    /// node asks for a wake-up), then virtual time moves on by the tick
    /// duration.
    pub fn tick(&mut self) -> Status {
        let status = self.tree.tick_once();
        self.end_step(status)
    }

    /// One step of exactly one root tick ([`Tree::tick_exactly_once`]),
    /// then virtual time moves on by the tick duration.
    pub fn tick_exactly_once(&mut self) -> Status {
        let status = self.tree.tick_exactly_once();
        self.end_step(status)
    }

    fn end_step(&mut self, status: Status) -> Status {
        self.steps.push(status);
        self.clock.advance(self.tick);
        status
    }

    /// Steps with [`TreeTest::tick`] until the root is not `Running` or
    /// `max_steps` steps were made.
    pub fn run(&mut self, max_steps: u64) -> Status {
        self.run_with(max_steps, TreeTest::tick)
    }

    /// Steps with [`TreeTest::tick_exactly_once`] until the root is not
    /// `Running` or `max_steps` steps were made.
    pub fn run_exactly_once(&mut self, max_steps: u64) -> Status {
        self.run_with(max_steps, TreeTest::tick_exactly_once)
    }

    fn run_with(&mut self, max_steps: u64, step: fn(&mut TreeTest) -> Status) -> Status {
        let mut status = self.tree.status();
        for _ in 0..max_steps {
            status = step(self);
            if status != Status::Running {
                break;
            }
        }
        status
    }

    /// The status every step returned, in order.
    pub fn step_statuses(&self) -> &[Status] {
        &self.steps
    }

    pub fn halt(&mut self) {
        self.tree.halt();
    }

    pub fn tree(&self) -> &Tree {
        &self.tree
    }

    pub fn blackboard(&self) -> &Arc<Blackboard> {
        self.tree.blackboard()
    }

    pub fn stats(&self) -> MutexGuard<'_, RunStats> {
        self.stats.lock().unwrap_or_else(|p| p.into_inner())
    }

    /// Starts of the leaves matching `key` (instance name or kind).
    pub fn calls(&self, key: &str) -> usize {
        self.stats().calls(key)
    }

    pub fn ticked(&self, key: &str) -> usize {
        self.stats().ticked(key)
    }

    pub fn halted(&self, key: &str) -> usize {
        self.stats().halted(key)
    }

    /// Root ticks so far (wake-up re-ticks included).
    pub fn ticks(&self) -> u64 {
        self.tree.ticks()
    }

    /// The trace so far, one readable line per event.
    pub fn trace_lines(&self) -> Vec<String> {
        self.stats().events.iter().map(|e| e.to_line()).collect()
    }
}
