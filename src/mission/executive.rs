//! The executive: one robot, its skills, and the trees it can run. A mission layer calls
//! [`Executive::run`] (or [`Executive::run_with`] for progress, cancellation and mocks).

use std::collections::{BTreeMap, BTreeSet, HashMap};
use std::path::{Path, PathBuf};
use std::sync::{Arc, Mutex};
use std::time::Instant;

use futures::future::{select, Either};

use super::cancel::CancelToken;
use super::config::{BackendChoice, DetectorChoice, MissionConfig};
use super::progress::{EventSink, MissionObserver};
use super::report::{DoorScore, LearnedModel, MissionReport, Outcome};
use crate::backends::sim::SimBackend;
use crate::bt::loader::LeafOverride;
use crate::bt::manifest::load_manifests;
use crate::bt::testing::{declare_mock, mock_override, MockOutcome, MockScript};
use crate::bt::{Blackboard, BuildOptions, NodeSpec, Observer, Registry, Status, TreeSet, Value};
use crate::learning::config::LearningConfig;
use crate::learning::FitParams;
use crate::perception::geometric_detector::GeometricDetectorParams;
use crate::perception::Detector;
use crate::robot::interface::Robot;
use crate::robot::RobotModel;
use crate::semantic_map::SemanticMap;
use crate::skills::values::ModelValue;
use crate::skills::{self, DoorDetector, Services};

/// Parameters of a mission: the main tree's ports by name.
pub type Params = BTreeMap<String, Value>;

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
    /// Halts the tree and stops the robot when cancelled.
    pub cancel: Option<CancelToken>,
    /// Leaves (instance name or kind) replaced by scripted outcomes.
    pub mocks: Vec<(String, Vec<MockOutcome>)>,
    /// Accept a tree file path as well as a tree name (command line use).
    pub allow_paths: bool,
}

/// One robot with its skills, ready to run trees.
pub struct Executive {
    config: MissionConfig,
    sim: Option<SimBackend>,
    services: Arc<Services>,
    manifests: Vec<NodeSpec>,
}

impl Executive {
    /// Sets up the robot, skills, detector and semantic map a config file describes.
    pub fn from_config(path: impl AsRef<Path>) -> anyhow::Result<Self> {
        Self::from_mission_config(MissionConfig::load(path)?)
    }

    /// Sets up what an already read (and perhaps amended) configuration describes.
    pub fn from_mission_config(config: MissionConfig) -> anyhow::Result<Self> {
        if config.backend == BackendChoice::Ros2 {
            anyhow::bail!(
                "the ros2 backend connects inside `jamb serve` (Executive::with_robot); \
                 this command runs the simulator"
            );
        }
        let sim = match &config.world {
            Some(world) => SimBackend::from_file(world)?,
            None => SimBackend::default_home()?,
        };
        let detector = Arc::new(load_detector(&config)?);
        Ok(Self::with_sim(config, sim, detector)?)
    }

    /// An executive on a given simulator (benchmarks and tests reuse one loaded detector).
    pub fn with_sim(
        config: MissionConfig,
        sim: SimBackend,
        detector: Arc<DoorDetector>,
    ) -> Result<Self, MissionError> {
        let robot = sim.robot();
        Self::build(config, robot, Some(sim), detector)
    }

    /// An executive on any robot backend (the ROS 2 HSR): no simulator truth to score with.
    pub fn with_robot(
        config: MissionConfig,
        robot: Robot,
        detector: Arc<DoorDetector>,
    ) -> Result<Self, MissionError> {
        Self::build(config, robot, None, detector)
    }

    fn build(
        config: MissionConfig,
        robot: Robot,
        sim: Option<SimBackend>,
        detector: Arc<DoorDetector>,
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
        let services =
            Services::new(robot, model, detector, map, fit).map_err(|e| setup(e.to_string()))?;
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
            config,
            sim,
            services,
            manifests,
        })
    }

    pub fn config(&self) -> &MissionConfig {
        &self.config
    }

    /// The simulator, when the backend is one (for scoring, never for deciding).
    pub fn sim(&self) -> Option<&SimBackend> {
        self.sim.as_ref()
    }

    pub fn services(&self) -> &Arc<Services> {
        &self.services
    }

    /// The node palette: built-ins plus every manifest, with the Rust skills attached.
    pub fn registry(&self) -> Registry {
        let mut registry = Registry::with_builtins();
        skills::register(&mut registry, self.manifests.clone(), &self.services);
        registry
    }

    /// The trees a mission may start by name.
    pub fn tree_names(&self) -> Vec<String> {
        self.config.tree_names()
    }

    /// Runs a tree (by name) with parameters to the end.
    pub async fn run(&self, tree: &str, params: Params) -> Result<MissionReport, MissionError> {
        self.run_with(tree, params, RunOptions::default()).await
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
        self.config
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
        let file = self.tree_file(tree, options.allow_paths)?;
        let mut registry = self.registry();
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

    /// Runs a tree with progress callbacks, cancellation and mocks.
    pub async fn run_with(
        &self,
        tree: &str,
        params: Params,
        options: RunOptions,
    ) -> Result<MissionReport, MissionError> {
        let (set, checked, registry) = self.prepare(tree, &params, &options)?;
        let RunOptions {
            on_event,
            observers,
            cancel,
            mocks,
            ..
        } = options;
        self.services.reset_session();
        let blackboard = Blackboard::new();
        for (k, v) in checked {
            blackboard.set(&k, v);
        }
        let scripts: HashMap<String, Arc<Mutex<MockScript>>> = mocks
            .into_iter()
            .map(|(name, outcomes)| (name, MockScript::new(outcomes)))
            .collect();
        let override_fn = mock_override(scripts);
        let mut tree_instance = set
            .instantiate(
                &set.main,
                BuildOptions {
                    blackboard: Some(blackboard),
                    clock: None,
                    leaf_override: Some(&override_fn as &LeafOverride),
                },
            )
            .map_err(|e| MissionError::Tree(e.to_string()))?;
        let builtins: BTreeSet<String> = Registry::with_builtins()
            .specs()
            .map(|s| s.kind.clone())
            .collect();
        let actions: BTreeSet<String> = registry
            .specs()
            .filter(|s| !s.condition && !builtins.contains(&s.kind))
            .map(|s| s.kind.clone())
            .collect();
        let observer = Arc::new(Mutex::new(MissionObserver::new(actions, on_event)));
        tree_instance.add_observer(Box::new(observer.clone()));
        for o in observers {
            tree_instance.add_observer(o);
        }

        let robot = self.services.robot.clone();
        let robot_start = robot.clock.now();
        let started = Instant::now();
        let cancel = cancel.unwrap_or_default();
        let status = {
            let run = tree_instance.run();
            let cancelled = cancel.cancelled();
            futures::pin_mut!(run, cancelled);
            match select(run, cancelled).await {
                Either::Left((status, _)) => Some(status),
                Either::Right(_) => None,
            }
        };
        let outcome = match status {
            Some(Status::Success | Status::Skipped) => Outcome::Success,
            Some(_) => Outcome::Failure,
            None => {
                tree_instance.halt();
                let _ = robot.arm.stop().await;
                Outcome::Cancelled
            }
        };
        let duration_s = started.elapsed().as_secs_f64();
        let robot_time_s = robot.clock.now() - robot_start;

        let obs = observer.lock().unwrap_or_else(|e| e.into_inner());
        let mut recoveries = obs.faults.clone();
        let last_fault = if outcome == Outcome::Failure {
            recoveries.pop()
        } else {
            None
        };
        let failure = tree_instance.failure().cloned();
        let mut by_reason = BTreeMap::new();
        for f in &recoveries {
            *by_reason.entry(f.reason.clone()).or_insert(0) += 1;
        }
        let bb = tree_instance.blackboard();
        let session = self.services.session();
        // A tree that opens the door in a subtree (`open_fridge.yaml` wraps `OpenDoor`)
        // keeps these in the subtree's scope: then the learner's last output tells.
        let (last_model, last_opening) = session
            .last_model
            .clone()
            .map_or((None, None), |(m, o)| (m, Some(o)));
        let opening = bb.get("opening").and_then(|v| v.as_f64()).or(last_opening);
        let final_model: Option<ModelValue> = bb
            .get("model")
            .and_then(|v| serde_json::from_value(v).ok())
            .or(last_model);
        let model = final_model.map(|m| LearnedModel {
            kind: m.kind().name().to_string(),
            posterior: m.posterior,
            observations: m.observations,
            parameters: serde_json::to_value(m.model).unwrap_or(Value::Null),
            posteriors: session
                .selection
                .as_ref()
                .map(|s| {
                    s.candidates
                        .iter()
                        .map(|c| (c.kind().name().to_string(), c.posterior))
                        .collect()
                })
                .unwrap_or_default(),
            converged_after: session.converged_after(),
            merged_with_experience: session.prior_used.map(|(i, _)| i),
        });
        let door_id = session.known_door.clone();
        drop(session);
        let door = door_id.and_then(|id| {
            self.services
                .with_map(|m| m.door(&id))
                .and_then(|r| r.ok().flatten())
        });
        Ok(MissionReport {
            tree: set.main.clone(),
            outcome,
            failure_reason: match outcome {
                Outcome::Failure => failure
                    .as_ref()
                    .map(|f| f.code.clone())
                    .or(last_fault.as_ref().map(|f| f.reason.clone())),
                Outcome::Cancelled => Some("Cancelled".into()),
                Outcome::Success => None,
            },
            failure_message: match outcome {
                Outcome::Failure => failure.map(|f| f.message),
                _ => None,
            },
            failed_at: last_fault.map(|f| f.path),
            duration_s,
            robot_time_s,
            ticks: tree_instance.ticks(),
            skills: obs.skills.clone(),
            recoveries_by_reason: by_reason,
            recoveries,
            opening,
            model,
            door,
            simulator: self.sim.as_ref().map(score_doors),
        })
    }
}

/// Every simulated door's true state (scoring only).
pub fn score_doors(sim: &SimBackend) -> Vec<DoorScore> {
    let truth = sim.ground_truth();
    truth
        .door_names()
        .iter()
        .filter_map(|n| truth.door(n))
        .map(|d| DoorScore {
            name: d.name.clone(),
            opening: d.position,
            revolute: d.kind == crate::backends::sim::world::DoorKind::Revolute,
            open: d.open,
        })
        .collect()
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
        DetectorChoice::Auto if config.model.is_file() => onnx(),
        DetectorChoice::Auto => Ok(DoorDetector::Geometric(GeometricDetectorParams::default())),
    }
}
