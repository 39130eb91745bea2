//! A greedy stepping planner along a TSR constraint: the displacement is interpolated from
//! a start to an end in equal waypoints, and each waypoint's point region is reached by
//! projecting the previous configuration onto it (see [`super::projection`]). A waypoint is
//! accepted when the projection converges within the joint limits, the largest joint change
//! stays below a continuity bound, and the caller's collision check passes — and, when the
//! planner holds a [`ChainCollisionChecker`], the straight joint-space segment from the
//! previous waypoint is free of the obstacles at the checker's resolution. The arm is tried
//! first with the base held; the base joints are unlocked (weighted down) only when the arm
//! alone cannot reach or would jump.

use nalgebra::Vector6;

use super::collision_world::ChainCollisionChecker;
use super::error::ManipulationError;
use super::projection::Projector;
use super::tsr::Tsr;

/// Parameters of the stepping planner.
#[derive(Debug, Clone, PartialEq)]
pub struct SteppingParams {
    /// Largest change of any chain variable between waypoints (rad or m, default 0.25).
    pub max_joint_step: f64,
    /// Chain indices of the base joints, held unless needed.
    pub base_joints: Vec<usize>,
    /// Mobility of the base joints once unlocked (default 0.25, the HSR's IK weighting).
    pub base_weight: f64,
    /// A waypoint whose projection stalls this close to its region is taken (TSR distance,
    /// default 5e-3: 5 mm or 0.3°, which the compliant hand absorbs with 1.5 N). Near joint
    /// limits the damped iteration creeps and would otherwise refuse a reachable step.
    pub accept_distance: f64,
}

impl Default for SteppingParams {
    fn default() -> Self {
        Self {
            max_joint_step: 0.25,
            base_joints: Vec::new(),
            base_weight: 0.25,
            accept_distance: 5e-3,
        }
    }
}

/// Why a waypoint could not be reached.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum SteppingError {
    #[error("waypoint {index}: projection did not converge (distance {distance:.2e})")]
    Unreachable { index: usize, distance: f64 },
    #[error("waypoint {index}: joint step {step:.3} exceeds the continuity bound")]
    Discontinuous { index: usize, step: f64 },
    #[error("waypoint {index}: configuration in collision")]
    Collision { index: usize },
    #[error(transparent)]
    Input(#[from] ManipulationError),
}

/// The point regions of `n` equal steps of the displacement from `from` to `to` along
/// `region` (its frame and offset, every bound row pinned to the interpolated value).
pub fn waypoint_regions(
    region: &Tsr,
    from: &Vector6<f64>,
    to: &Vector6<f64>,
    n: usize,
) -> Result<Vec<Tsr>, ManipulationError> {
    if n == 0 {
        return Err(ManipulationError::BadParameter(
            "at least one waypoint".into(),
        ));
    }
    (1..=n)
        .map(|k| {
            let d = from + (to - from) * (k as f64 / n as f64);
            let bounds = std::array::from_fn(|i| [d[i], d[i]]);
            Tsr::new(*region.t0_w(), *region.tw_e(), bounds)
        })
        .collect()
}

/// The greedy planner over one projector.
#[derive(Debug, Clone)]
pub struct SteppingPlanner {
    projector: Projector,
    params: SteppingParams,
    arm_weights: Vec<f64>,
    body_weights: Vec<f64>,
    obstacles: Option<ChainCollisionChecker>,
}

impl SteppingPlanner {
    pub fn new(projector: Projector, params: SteppingParams) -> Result<Self, ManipulationError> {
        let n = projector.chain().dof();
        if params.base_joints.iter().any(|&i| i >= n) {
            return Err(ManipulationError::BadParameter(
                "base joint index out of the chain".into(),
            ));
        }
        if !(params.max_joint_step > 0.0 && params.base_weight > 0.0) {
            return Err(ManipulationError::BadParameter(
                "max_joint_step and base_weight must be > 0".into(),
            ));
        }
        let mut arm_weights = vec![1.0; n];
        let mut body_weights = vec![1.0; n];
        for &i in &params.base_joints {
            arm_weights[i] = 0.0;
            body_weights[i] = params.base_weight;
        }
        Ok(Self {
            projector,
            params,
            arm_weights,
            body_weights,
            obstacles: None,
        })
    }

    pub fn projector(&self) -> &Projector {
        &self.projector
    }

    /// Checks every step against `checker`'s obstacles too (along the segment from the
    /// previous waypoint), in addition to the closure given to [`Self::plan`]. The checker
    /// must be built over the planner's chain variables.
    pub fn with_collision_checker(
        mut self,
        checker: ChainCollisionChecker,
    ) -> Result<Self, ManipulationError> {
        self.set_collision_checker(Some(checker))?;
        Ok(self)
    }

    /// Replaces or removes the held collision checker.
    pub fn set_collision_checker(
        &mut self,
        checker: Option<ChainCollisionChecker>,
    ) -> Result<(), ManipulationError> {
        if let Some(c) = &checker {
            if c.chain().variables != self.projector.chain().variables {
                return Err(ManipulationError::BadParameter(
                    "the collision checker is built over other chain variables".into(),
                ));
            }
        }
        self.obstacles = checker;
        Ok(())
    }

    /// The held collision checker, e.g. to move its obstacles as the door opens.
    pub fn collision_checker_mut(&mut self) -> Option<&mut ChainCollisionChecker> {
        self.obstacles.as_mut()
    }

    /// Configurations (chain variables) through `waypoints` from `q_start`. `is_free` is the
    /// collision check (true when the configuration is collision-free).
    pub fn plan(
        &mut self,
        q_start: &[f64],
        waypoints: &[Tsr],
        is_free: &mut dyn FnMut(&[f64]) -> bool,
    ) -> Result<Vec<Vec<f64>>, SteppingError> {
        self.projector
            .chain()
            .check(q_start)
            .map_err(ManipulationError::from)?;
        let mut path = Vec::with_capacity(waypoints.len());
        let mut previous = q_start.to_vec();
        for (index, tsr) in waypoints.iter().enumerate() {
            let q = self.reach(index, &previous, tsr)?;
            let segment_free = self
                .obstacles
                .as_mut()
                .is_none_or(|c| c.segment_is_free(&previous, &q));
            if !segment_free || !is_free(&q) {
                return Err(SteppingError::Collision { index });
            }
            previous.clone_from(&q);
            path.push(q);
        }
        Ok(path)
    }

    fn reach(
        &mut self,
        index: usize,
        previous: &[f64],
        tsr: &Tsr,
    ) -> Result<Vec<f64>, SteppingError> {
        let mut last = SteppingError::Unreachable {
            index,
            distance: f64::INFINITY,
        };
        let weight_sets = [self.arm_weights.clone(), self.body_weights.clone()];
        // A converged projection first (the arm alone, then with the base); only when none
        // converges is one that stalled within `accept_distance` taken.
        let mut stalled: Option<Vec<f64>> = None;
        for weights in &weight_sets {
            self.projector.set_joint_weights(weights)?;
            let mut q = previous.to_vec();
            let p = self.projector.project(tsr, &mut q)?;
            let step = q
                .iter()
                .zip(previous)
                .map(|(a, b)| (a - b).abs())
                .fold(0.0, f64::max);
            if step > self.params.max_joint_step {
                last = SteppingError::Discontinuous { index, step };
                continue;
            }
            if p.converged {
                return Ok(q);
            }
            if p.distance <= self.params.accept_distance && stalled.is_none() {
                stalled = Some(q);
            }
            last = SteppingError::Unreachable {
                index,
                distance: p.distance,
            };
        }
        if let Some(q) = stalled {
            return Ok(q);
        }
        Err(last)
    }
}
