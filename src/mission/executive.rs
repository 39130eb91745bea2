//! The executive: one robot, its skills, and the trees it can run. A mission layer starts a
//! run with [`Executive::start`] (or runs one to its end with [`Executive::run`]); one run
//! holds the robot at a time.

use std::path::{Path, PathBuf};
use std::sync::Arc;
use std::time::Duration;

use super::cancel::CancelToken;
use super::config::{BackendChoice, DetectorChoice, MissionConfig};
use super::progress::EventSink;
use super::report::MissionReport;
use super::run::{BuiltRun, Mission, MissionHandle, RunParts};
use super::scoring::Scorer;
use super::slot::{BusyPolicy, MissionSlot};
use crate::backends::sim::SimBackend;
use crate::bt::manifest::load_manifests;
use crate::bt::testing::{declare_mock, MockOutcome};
use crate::bt::{BuildOptions, NodeSpec, Observer, Registry, TreeSet, Value};
use crate::learning::config::LearningConfig;
use crate::learning::FitParams;
use crate::perception::geometric_detector::GeometricDetectorParams;
use crate::perception::Detector;
use crate::robot::interface::Robot;
use crate::robot::RobotModel;
use crate::semantic_map::SemanticMap;
use crate::skills::{self, DoorDetector, RunScope, Services};

/// Parameters of a mission: the main tree's ports by name.
pub type Params = std::collections::BTreeMap<String, Value>;

/// Why a mission could not start (once started, a mission always ends in a report).
#[derive(Debug, thiserror::Error)]
pub enum MissionError {
    /// The tree is unknown, or its file does not load and validate.
    #[error("tree: {0}")]
    Tree(String),
    /// A parameter is unknown or has the wrong type.
    #[error("parameters: {0}")]
    Params(String),
    /// The robot, the skills or the configuration could not be set up.
    #[error("setup: {0}")]
    Setup(String),
    /// Another mission holds the robot (one mission at a time).
    #[error("busy: mission {id} ({tree}) is running; one mission at a time")]
    Busy { id: String, tree: String },
}

impl MissionError {
    fn busy(running: &MissionHandle) -> Self {
        MissionError::Busy {
            id: running.id().to_string(),
            tree: running.tree().to_string(),
        }
    }
}

/// A loaded tree file, its checked parameters, and the palette it was loaded against.
pub type Prepared = (TreeSet, Vec<(String, Value)>, Registry);

/// Options of one run.
#[derive(Default)]
pub struct RunOptions {
    /// The tree to run inside the file (default: its `main`).
    pub main: Option<String>,
    /// Called on every tree event with the progress so far.
    pub on_event: Option<EventSink>,
    /// Extra observers (trace files, live views).
    pub observers: Vec<Box<dyn Observer>>,
    /// The run's cancel switch (a new one when `None`); [`MissionHandle::cancel`] trips it.
    pub cancel: Option<CancelToken>,
    /// Leaves (instance name or kind) replaced by scripted outcomes.
    pub mocks: Vec<(String, Vec<MockOutcome>)>,
    /// Accept a tree file path as well as a tree name (command line use).
    pub allow_paths: bool,
    /// The mission's id (a new UUID when `None`): a front-end that keeps its own records
    /// of missions names them alike.
    pub id: Option<String>,
    /// Add truth the robot does not see to the finished report (the simulator's, for
    /// scoring).
    pub scorers: Vec<Box<dyn Scorer>>,
}

struct Inner {
    config: MissionConfig,
    services: Arc<Services>,
    manifests: Vec<NodeSpec>,
    slot: Arc<MissionSlot>,
}

/// One robot with its skills, ready to run trees. Cloning is cheap and shares the robot
/// and its mission slot.
#[derive(Clone)]
pub struct Executive {
    inner: Arc<Inner>,
}

impl Executive {
    /// Sets up the robot, skills, detector and semantic map a config file describes.
    pub fn from_config(path: impl AsRef<Path>) -> anyhow::Result<Self> {
        Self::from_mission_config(MissionConfig::load(path)?)
    }

    /// Sets up what an already read (and perhaps amended) configuration describes: the
    /// built-in simulator's world of the configuration. Whoever wants the simulator's
    /// truth in reports builds the [`SimBackend`] itself and attaches a
    /// [`super::SimulatorScorer`] to the runs.
    pub fn from_mission_config(config: MissionConfig) -> anyhow::Result<Self> {
        let sim = simulator_for(&config)?;
        let detector = Arc::new(load_detector(&config)?);
        Ok(Self::with_robot(config, sim.robot(), detector)?)
    }

    /// An executive on any robot backend (the simulator, the ROS 2 HSR).
    pub fn with_robot(
        config: MissionConfig,
        robot: Robot,
        detector: Arc<DoorDetector>,
    ) -> Result<Self, MissionError> {
        Self::with_robot_watched(config, robot, detector, |r| r)
    }

    /// [`Executive::with_robot`], with `watch` wrapping the interface exactly as the skills
    /// meet it (above the recovery): where a bench's judge observes what they receive.
    pub fn with_robot_watched(
        config: MissionConfig,
        robot: Robot,
        detector: Arc<DoorDetector>,
        watch: impl FnOnce(Robot) -> Robot,
    ) -> Result<Self, MissionError> {
        let setup = |e: String| MissionError::Setup(e);
        let model = RobotModel::from_urdf_file(&config.urdf)
            .map_err(|e| setup(format!("{}: {e}", config.urdf.display())))?;
        let map = match &config.data_dir {
            Some(dir) => {
                std::fs::create_dir_all(dir)
                    .map_err(|e| setup(format!("{}: {e}", dir.display())))?;
                Some(SemanticMap::open_in(dir).map_err(|e| setup(e.to_string()))?)
            }
            None => None,
        };
        let fit = match &config.learning {
            Some(path) => {
                LearningConfig::load(path)
                    .map_err(|e| setup(e.to_string()))?
                    .fit
            }
            None => FitParams::default(),
        };
        // Skills meet the robot through the interface's low-level recovery.
        let robot = watch(crate::robot::interface::with_recovery(
            robot,
            config.recovery,
        ));
        let services = Services::new(robot, model, detector, map, fit, config.learn_from)
            .map_err(|e| setup(e.to_string()))?;
        let manifests = load_manifests(&config.skills).map_err(|errors| {
            setup(
                errors
                    .iter()
                    .map(|e| e.to_string())
                    .collect::<Vec<_>>()
                    .join("\n"),
            )
        })?;
        Ok(Executive {
            inner: Arc::new(Inner {
                config,
                services,
                manifests,
                slot: Arc::new(MissionSlot::default()),
            }),
        })
    }

    pub fn config(&self) -> &MissionConfig {
        &self.inner.config
    }

    pub fn services(&self) -> &Arc<Services> {
        &self.inner.services
    }

    /// The mission running now, if any.
    pub fn running(&self) -> Option<MissionHandle> {
        self.inner.slot.running()
    }

    /// The node palette: built-ins plus every manifest, with the Rust skills attached to
    /// a fresh run scope (for checking and drawing trees; each run gets its own).
    pub fn registry(&self) -> Registry {
        let scope = RunScope::new(self.inner.services.clone()).ok();
        let mut registry = Registry::with_builtins();
        match scope {
            Some(scope) => {
                skills::register(&mut registry, self.inner.manifests.clone(), &scope);
            }
            None => {
                for spec in self.inner.manifests.clone() {
                    registry.register_declared(spec);
                }
            }
        }
        registry
    }

    /// The trees a mission may start by name.
    pub fn tree_names(&self) -> Vec<String> {
        self.inner.config.tree_names()
    }

    /// Runs a tree (by name) with parameters to the end.
    pub async fn run(&self, tree: &str, params: Params) -> Result<MissionReport, MissionError> {
        self.run_with(tree, params, RunOptions::default()).await
    }

    /// Runs a tree with progress callbacks, cancellation and mocks to the end; refused
    /// while another mission runs.
    pub async fn run_with(
        &self,
        tree: &str,
        params: Params,
        options: RunOptions,
    ) -> Result<MissionReport, MissionError> {
        Ok(self.start(tree, params, options)?.run().await)
    }

    fn tree_file(&self, tree: &str, allow_paths: bool) -> Result<PathBuf, MissionError> {
        let as_path = Path::new(tree);
        if allow_paths && (as_path.extension().is_some() || tree.contains('/')) {
            return if as_path.is_file() {
                Ok(as_path.to_path_buf())
            } else {
                Err(MissionError::Tree(format!("{tree}: no such file")))
            };
        }
        self.inner
            .config
            .tree_file(tree)
            .map_err(|e| MissionError::Tree(e.to_string()))
    }

    /// Loads and checks a tree and its parameters without running it.
    pub fn prepare(
        &self,
        tree: &str,
        params: &Params,
        options: &RunOptions,
    ) -> Result<Prepared, MissionError> {
        self.prepare_in(tree, params, options, self.registry())
    }

    fn prepare_in(
        &self,
        tree: &str,
        params: &Params,
        options: &RunOptions,
        mut registry: Registry,
    ) -> Result<Prepared, MissionError> {
        let file = self.tree_file(tree, options.allow_paths)?;
        for (name, outcomes) in &options.mocks {
            declare_mock(&mut registry, name, outcomes);
        }
        let set = TreeSet::load_file(&file, &registry, options.main.as_deref())
            .map_err(|e| MissionError::Tree(e.to_string()))?;
        let raw: Vec<(String, Value)> =
            params.iter().map(|(k, v)| (k.clone(), v.clone())).collect();
        let checked = set
            .check_params(&set.main, &raw)
            .map_err(MissionError::Params)?;
        Ok((set, checked, registry))
    }

    /// The node outline of a tree as it would run (for trace headers and live views).
    pub fn outline(
        &self,
        tree: &str,
        options: &RunOptions,
    ) -> Result<Vec<crate::bt::tree::OutlineNode>, MissionError> {
        let (set, _, _) = self.prepare(tree, &Params::new(), options)?;
        let built = set
            .instantiate(&set.main, BuildOptions::default())
            .map_err(|e| MissionError::Tree(e.to_string()))?;
        Ok(built.outline())
    }

    /// Checks a request and takes the robot for it: the returned [`Mission`] holds the
    /// executive's one mission slot until it has run (or is dropped). Refused with
    /// [`MissionError::Busy`] while another mission holds it; nothing moves before
    /// [`Mission::run`].
    pub fn start(
        &self,
        tree: &str,
        params: Params,
        options: RunOptions,
    ) -> Result<Mission, MissionError> {
        let run = self.build(tree, params, options)?;
        self.claim(run)
            .map_err(|(_, running)| MissionError::busy(&running))
    }

    /// [`Executive::start`] under a busy policy: with [`BusyPolicy::Preempt`] a running
    /// mission is cancelled (its tree halted, the robot stopped) and waited for, at most
    /// `wait`, before this one starts. A request that does not check out never cancels
    /// the running mission. The running mission must be driven elsewhere (its own thread
    /// or task) for the wait to end.
    pub async fn start_with_policy(
        &self,
        tree: &str,
        params: Params,
        options: RunOptions,
        policy: BusyPolicy,
        wait: Duration,
    ) -> Result<Mission, MissionError> {
        let run = self.build(tree, params, options)?;
        let (run, running) = match (self.claim(run), policy) {
            (Ok(mission), _) => return Ok(mission),
            (Err((_, running)), BusyPolicy::Refuse) => return Err(MissionError::busy(&running)),
            (Err(busy), BusyPolicy::Preempt) => busy,
        };
        if !running.stop(wait).await {
            // Still holding the robot: the new mission cannot have it.
            return Err(MissionError::busy(&running));
        }
        self.claim(*run)
            .map_err(|(_, running)| MissionError::busy(&running))
    }

    /// Checks a request and builds its tree for a run of its own; nothing moves.
    fn build(
        &self,
        tree: &str,
        params: Params,
        options: RunOptions,
    ) -> Result<BuiltRun, MissionError> {
        let scope = RunScope::new(self.inner.services.clone())
            .map_err(|e| MissionError::Setup(e.to_string()))?;
        let mut registry = Registry::with_builtins();
        skills::register(&mut registry, self.inner.manifests.clone(), &scope);
        let (set, checked, registry) = self.prepare_in(tree, &params, &options, registry)?;
        let id = options
            .id
            .unwrap_or_else(|| uuid::Uuid::new_v4().to_string());
        let handle = MissionHandle::new(id, tree, options.cancel.unwrap_or_default());
        let parts = RunParts {
            on_event: options.on_event,
            observers: options.observers,
            mocks: options.mocks,
            scorers: options.scorers,
        };
        BuiltRun::build(self, handle, &set, checked, &registry, scope, parts)
            .map_err(|e| MissionError::Tree(e.to_string()))
    }

    /// Takes the mission slot for a built run, or hands it back with the mission that
    /// holds the slot.
    fn claim(&self, run: BuiltRun) -> Result<Mission, (Box<BuiltRun>, MissionHandle)> {
        match self.inner.slot.claim(run.handle()) {
            Ok(claim) => Ok(Mission {
                executive: self.clone(),
                run,
                claim,
            }),
            Err(running) => Err((Box::new(run), running)),
        }
    }
}

/// The built-in simulator with the configuration's world (the default home without one).
pub fn simulator_for(config: &MissionConfig) -> anyhow::Result<SimBackend> {
    if config.backend == BackendChoice::Ros2 {
        anyhow::bail!(
            "the ros2 backend connects inside `jamb serve` (Executive::with_robot); \
             this command runs the simulator"
        );
    }
    Ok(match &config.world {
        Some(world) => SimBackend::from_file(world)?,
        None => SimBackend::default_home()?,
    })
}

/// Lowest detection score the skills' detector returns. `DetectDoor` applies its own
/// `score_threshold` (the card's 0.25 by default), so a tree can accept weaker boxes on a
/// retry; the card's threshold would hide them.
pub const DETECTION_SCORE_FLOOR: f64 = 0.05;

/// The detector the config asks for.
pub fn load_detector(config: &MissionConfig) -> anyhow::Result<DoorDetector> {
    let onnx = || -> anyhow::Result<DoorDetector> {
        let mut d = Detector::load(&config.model)
            .map_err(|e| anyhow::anyhow!("{}: {e}", config.model.display()))?;
        d.score_threshold = d.score_threshold.min(DETECTION_SCORE_FLOOR);
        Ok(DoorDetector::Onnx(Box::new(d)))
    };
    match config.detector {
        DetectorChoice::Onnx => onnx(),
        DetectorChoice::Geometric => {
            Ok(DoorDetector::Geometric(GeometricDetectorParams::default()))
        }
        DetectorChoice::Auto if crate::files::is_file(&config.model) => onnx(),
        DetectorChoice::Auto => Ok(DoorDetector::Geometric(GeometricDetectorParams::default())),
    }
}
