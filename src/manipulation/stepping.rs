//! A greedy stepping planner along a TSR constraint: the displacement is interpolated from
//! a start to an end in equal waypoints, and each waypoint's point region is reached by
//! projecting the previous configuration onto it (see [`super::projection`]). A waypoint is
//! accepted when the projection converges within the joint limits, the largest joint change
//! stays below a continuity bound, and the caller's collision check passes — and, when the
//! planner holds a [`ChainCollisionChecker`], the straight joint-space segment from the
//! previous waypoint is free of the obstacles at the checker's resolution. The arm is tried
//! first with the base held; the base joints are unlocked (weighted down) only when the arm
//! alone cannot reach or would jump. With [`SteppingPlanner::set_base_follow`] the base is
//! tried before either: it carries the arm unchanged along with the hand, the way a person
//! walks with a door, so a swinging panel keeps its distance from the base; then the first
//! candidate that converges and passes the checks is taken.

use nalgebra::{Isometry3, Vector3, Vector6};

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
    base_follow: Option<BaseFollow>,
}

/// How the base follows the hand (see [`SteppingPlanner::set_base_follow`]).
#[derive(Debug, Clone, PartialEq)]
pub struct BaseFollow {
    /// A floor line (point, unit direction) the base drifts towards as it follows, e.g. the
    /// middle of the doorway it will have to pass.
    pub drift_to: Option<(nalgebra::Vector2<f64>, nalgebra::Vector2<f64>)>,
    /// The most it drifts per waypoint (m).
    pub drift_per_waypoint: f64,
}

/// The planar pose `(x, y, yaw)` of a pose, for the base joints.
fn planar(pose: &Isometry3<f64>) -> [f64; 3] {
    let heading = pose.rotation * Vector3::x();
    [
        pose.translation.x,
        pose.translation.y,
        heading.y.atan2(heading.x),
    ]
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
            base_follow: None,
        })
    }

    /// Whether (and how) the base is first tried carrying the arm unchanged with the hand
    /// from waypoint to waypoint (only with three base joints: x, y and yaw, in that order).
    pub fn set_base_follow(&mut self, follow: Option<BaseFollow>) {
        self.base_follow = follow.filter(|_| self.params.base_joints.len() == 3);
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
            // The base in the hand's frame at the previous waypoint, which following keeps.
            let base_in_hand = match &self.base_follow {
                Some(_) => {
                    let hand = self
                        .projector
                        .chain()
                        .forward(&previous)
                        .map_err(ManipulationError::from)?;
                    Some(hand.inverse() * self.base_pose(&previous))
                }
                None => None,
            };
            let q = self.reach(index, &previous, tsr, base_in_hand.as_ref(), is_free)?;
            // Without following, the first converged candidate is the step, checked here.
            if base_in_hand.is_none() && !self.passes(&previous, &q, is_free) {
                return Err(SteppingError::Collision { index });
            }
            previous.clone_from(&q);
            path.push(q);
        }
        Ok(path)
    }

    /// The base's and the hand's poses in the chain's root frame at `q` (`None` without the
    /// three base joints or for a bad configuration).
    pub fn base_and_hand(&self, q: &[f64]) -> Option<(Isometry3<f64>, Isometry3<f64>)> {
        if self.params.base_joints.len() != 3 {
            return None;
        }
        let hand = self.projector.chain().forward(q).ok()?;
        Some((self.base_pose(q), hand))
    }

    /// The base's pose in the chain's root frame, from the base joints of `q`.
    fn base_pose(&self, q: &[f64]) -> Isometry3<f64> {
        let b = &self.params.base_joints;
        Isometry3::new(Vector3::new(q[b[0]], q[b[1]], 0.0), Vector3::z() * q[b[2]])
    }

    /// `previous` with the base moved to carry the arm along with the hand to `tsr`'s pose.
    fn followed(&self, previous: &[f64], tsr: &Tsr, base_in_hand: &Isometry3<f64>) -> Vec<f64> {
        let centre = Vector6::from(tsr.bounds().map(|[lo, hi]| (lo + hi) / 2.0));
        let [x, y, yaw] = planar(&(tsr.pose_at(&centre) * base_in_hand));
        let [x, y] = self.drifted([x, y]);
        let b = &self.params.base_joints;
        let mut q = previous.to_vec();
        q[b[0]] = x;
        q[b[1]] = y;
        q[b[2]] = previous[b[2]] + crate::geometry::wrap_angle(yaw - previous[b[2]]);
        q
    }

    /// A floor point moved towards the follow's drift line by at most its drift.
    fn drifted(&self, [x, y]: [f64; 2]) -> [f64; 2] {
        let Some(BaseFollow {
            drift_to: Some((point, direction)),
            drift_per_waypoint,
        }) = &self.base_follow
        else {
            return [x, y];
        };
        let p = nalgebra::Vector2::new(x, y);
        let on_line = point + direction * (p - point).dot(direction);
        let towards = on_line - p;
        let step = towards.norm().min(drift_per_waypoint.max(0.0));
        match towards.try_normalize(1e-9) {
            Some(u) => [x + u.x * step, y + u.y * step],
            None => [x, y],
        }
    }

    /// `previous` with only the base drifted, for the arm to reach from.
    fn drifted_in_place(&self, previous: &[f64]) -> Vec<f64> {
        let b = &self.params.base_joints;
        let [x, y] = self.drifted([previous[b[0]], previous[b[1]]]);
        let mut q = previous.to_vec();
        q[b[0]] = x;
        q[b[1]] = y;
        q
    }

    /// Whether `q`, reached from `previous`, passes the caller's check and the obstacles.
    fn passes(
        &mut self,
        previous: &[f64],
        q: &[f64],
        is_free: &mut dyn FnMut(&[f64]) -> bool,
    ) -> bool {
        is_free(q)
            && self
                .obstacles
                .as_mut()
                .is_none_or(|c| c.segment_is_free(previous, q))
    }

    fn reach(
        &mut self,
        index: usize,
        previous: &[f64],
        tsr: &Tsr,
        base_in_hand: Option<&Isometry3<f64>>,
        is_free: &mut dyn FnMut(&[f64]) -> bool,
    ) -> Result<Vec<f64>, SteppingError> {
        let mut last = SteppingError::Unreachable {
            index,
            distance: f64::INFINITY,
        };
        // Each candidate: a seed and the joint weights its projection moves.
        let mut candidates = Vec::with_capacity(3);
        if let Some(t) = base_in_hand {
            candidates.push((self.followed(previous, tsr, t), self.body_weights.clone()));
            // Towards the drift line on the spot, the arm reaching the rest.
            if self
                .base_follow
                .as_ref()
                .is_some_and(|f| f.drift_to.is_some())
            {
                candidates.push((self.drifted_in_place(previous), self.arm_weights.clone()));
            }
        }
        candidates.push((previous.to_vec(), self.arm_weights.clone()));
        candidates.push((previous.to_vec(), self.body_weights.clone()));
        // A converged projection that passes the checks first; only when none converges is
        // one that stalled within `accept_distance` taken.
        let mut stalled: Option<Vec<f64>> = None;
        for (seed, weights) in &candidates {
            self.projector.set_joint_weights(weights)?;
            let mut q = seed.clone();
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
            if !(p.converged || p.distance <= self.params.accept_distance) {
                last = SteppingError::Unreachable {
                    index,
                    distance: p.distance,
                };
                continue;
            }
            // A following base tries the next candidate when one does not pass.
            if base_in_hand.is_some() && !self.passes(previous, &q, is_free) {
                last = SteppingError::Collision { index };
                continue;
            }
            if p.converged {
                return Ok(q);
            }
            if stalled.is_none() {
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
