//! What every skill shares: the robot handle, the robot's kinematic model and solvers, the
//! door detector, the learner's settings, and the semantic map. Per-run state is in [`super::run_scope`].

use crate::learning::config::LearnFrom;
use std::sync::{Arc, Mutex};

use crate::learning::FitParams;
use crate::manipulation::{ProjectionOptions, Projector, SteppingParams, SteppingPlanner};
use crate::perception::PipelineParams;
use crate::robot::ik::IkSolver;
use crate::robot::interface::{frames, Robot};
use crate::robot::{hsr, KinematicChain, RobotModel};
use crate::semantic_map::SemanticMap;

use super::detector::DoorDetector;

/// The solvers that plan motions; one motion is planned at a time.
pub struct Motion {
    /// Whole-body IK (base joints secondary).
    pub ik: IkSolver,
    /// The greedy planner along opening constraints.
    pub planner: SteppingPlanner,
}

/// The skills' shared world, built once per robot and shared by its runs.
pub struct Services {
    pub robot: Robot,
    pub model: RobotModel,
    pub detector: Arc<DoorDetector>,
    pub perception: PipelineParams,
    pub fit: FitParams,
    /// What `UpdateModel` learns from.
    pub learn_from: LearnFrom,
    /// The semantic map, when a data directory is configured.
    pub map: Option<Mutex<SemanticMap>>,
    pub motion: tokio::sync::Mutex<Motion>,
}

/// Why the services could not be set up.
#[derive(Debug, thiserror::Error)]
pub enum ServicesError {
    #[error("robot model: {0}")]
    Model(String),
    #[error("semantic map: {0}")]
    Map(#[from] crate::semantic_map::MapError),
}

impl Services {
    /// Services for `robot` described by `model` (an HSR-like whole-body chain from `odom`
    /// to `hand_palm_link`).
    pub fn new(
        robot: Robot,
        model: RobotModel,
        detector: Arc<DoorDetector>,
        map: Option<SemanticMap>,
        fit: FitParams,
        learn_from: LearnFrom,
    ) -> Result<Arc<Self>, ServicesError> {
        let ik = hsr::whole_body_ik(&model).map_err(|e| ServicesError::Model(e.to_string()))?;
        let chain = KinematicChain::new(&model, frames::ODOM, frames::HAND_PALM)
            .map_err(|e| ServicesError::Model(e.to_string()))?;
        let base_joints = hsr::BASE_JOINTS
            .iter()
            .filter_map(|n| chain.variable_index(n))
            .collect();
        let projector = Projector::new(chain, ProjectionOptions::default())
            .map_err(|e| ServicesError::Model(e.to_string()))?;
        let planner = SteppingPlanner::new(
            projector,
            SteppingParams {
                base_joints,
                ..SteppingParams::default()
            },
        )
        .map_err(|e| ServicesError::Model(e.to_string()))?;
        Ok(Arc::new(Services {
            robot,
            model,
            detector,
            perception: PipelineParams::default(),
            fit,
            learn_from,
            map: map.map(Mutex::new),
            motion: tokio::sync::Mutex::new(Motion { ik, planner }),
        }))
    }

    /// Runs `f` on the semantic map, if there is one.
    pub fn with_map<T>(
        &self,
        f: impl FnOnce(&mut SemanticMap) -> Result<T, crate::semantic_map::MapError>,
    ) -> Option<Result<T, crate::semantic_map::MapError>> {
        let map = self.map.as_ref()?;
        let mut guard = map.lock().unwrap_or_else(|e| e.into_inner());
        Some(f(&mut guard))
    }
}
