//! CBiRRT (Berenson, Srinivasa, Ferguson, Kuffner 2009): a bidirectional RRT in the joint
//! space of a [`crate::robot::KinematicChain`] from a start configuration to a goal TSR,
//! optionally under a path-constraint TSR.
//!
//! The goal tree is rooted at goal configurations: a pose is sampled from the goal region and
//! a seed configuration (the start first, then uniform in the sampling box) is projected onto
//! that pose's point region, then onto the whole region if that fails; roots are added while
//! the goal tree is empty and afterwards with probability `goal_probability` per iteration.
//! Each iteration samples `q_rand` in the box, extends the tree `Ta` from its nearest node
//! toward it with [`super::constrained_extend`] (step, project, check limits, continuity and
//! validity), extends the other tree `Tb` from its nearest node toward the configuration `Ta`
//! reached, and stops when the two meet; then the trees swap roles (nearest nodes from a
//! bucket k-d tree). The path is shortcut
//! smoothed under the same rules. Everything random comes from one ChaCha8 stream seeded by
//! [`CbirrtParams::seed`], so a plan is reproducible unless the optional time budget cuts it.

use std::time::{Duration, Instant};

use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;

use super::constrained_extend::{joint_distance, ExtendParams, Extender};
use super::error::ManipulationError;
use super::nearest::NearestIndex;
use super::projection::Projector;
use super::shortcut::{path_length, shortcut};
use super::tsr::Tsr;

/// Parameters of the planner.
#[derive(Debug, Clone, PartialEq)]
pub struct CbirrtParams {
    /// Seed of the random stream.
    pub seed: u64,
    /// Iterations (sample, extend both trees) before giving up (default 2000).
    pub max_iterations: usize,
    /// Optional wall-clock budget; reaching it makes the result depend on the machine.
    pub max_time: Option<Duration>,
    /// Step, continuity and validity-check settings of every extension.
    pub extend: ExtendParams,
    /// Chance per iteration of adding another goal root once there is one (default 0.1).
    pub goal_probability: f64,
    /// Most goal roots (default 20).
    pub max_goal_configurations: usize,
    /// Shortcut attempts on the found path (default 100; 0 keeps the raw path).
    pub shortcut_iterations: usize,
    /// Sampling box `[min, max]` per chain variable; empty means the joint limits, with
    /// `start ± π` for continuous joints. Rows with `min == max` pin the variable (its
    /// projection mobility is set to 0), e.g. the base of a mobile manipulator.
    pub sampling_bounds: Vec<[f64; 2]>,
}

impl Default for CbirrtParams {
    fn default() -> Self {
        Self {
            seed: 0,
            max_iterations: 2000,
            max_time: None,
            extend: ExtendParams::default(),
            goal_probability: 0.1,
            max_goal_configurations: 20,
            shortcut_iterations: 100,
            sampling_bounds: Vec::new(),
        }
    }
}

/// What a planning run did.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct CbirrtStats {
    pub iterations: usize,
    pub start_tree_nodes: usize,
    pub goal_tree_nodes: usize,
    /// Goal roots added.
    pub goal_configurations: usize,
    /// Goal samples tried (projections onto the goal region).
    pub goal_attempts: usize,
    /// Calls of the validity check.
    pub validity_checks: usize,
    /// Joint-space length before and after smoothing.
    pub raw_length: f64,
    pub smoothed_length: f64,
    /// Waypoints of the path before smoothing.
    pub raw_waypoints: usize,
    /// Time growing the trees (including goal sampling).
    pub planning_time: Duration,
    pub smoothing_time: Duration,
}

/// A found path: chain configurations from the start to a configuration in the goal region,
/// consecutive ones at most one extension step apart.
#[derive(Debug, Clone, PartialEq)]
pub struct CbirrtPlan {
    pub path: Vec<Vec<f64>>,
    pub stats: CbirrtStats,
}

/// Why no path was returned.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum CbirrtError {
    #[error(transparent)]
    Input(#[from] ManipulationError),
    #[error("the start configuration is in collision")]
    StartInCollision,
    #[error("the start configuration is {distance:.2e} away from the path constraint")]
    StartOffConstraint { distance: f64 },
    #[error(
        "no configuration in the goal region found within the budget ({} attempts in {} iterations)",
        stats.goal_attempts, stats.iterations
    )]
    GoalUnreachable { stats: CbirrtStats },
    #[error(
        "no path within the budget ({} iterations, {} + {} nodes, {} goal configurations)",
        stats.iterations, stats.start_tree_nodes, stats.goal_tree_nodes, stats.goal_configurations
    )]
    NoPath { stats: CbirrtStats },
}

/// A tree of configurations stored flat (`dof` values a node) with parent links and a
/// nearest-neighbour index.
#[derive(Debug, Clone)]
struct Tree {
    dof: usize,
    q: Vec<f64>,
    parent: Vec<Option<usize>>,
    index: NearestIndex,
}

impl Tree {
    fn new(dof: usize) -> Self {
        Self {
            dof,
            q: Vec::new(),
            parent: Vec::new(),
            index: NearestIndex::new(dof),
        }
    }

    fn len(&self) -> usize {
        self.parent.len()
    }

    fn node(&self, i: usize) -> &[f64] {
        &self.q[i * self.dof..(i + 1) * self.dof]
    }

    fn push(&mut self, q: &[f64], parent: Option<usize>) -> usize {
        self.q.extend_from_slice(q);
        self.parent.push(parent);
        let i = self.parent.len() - 1;
        self.index.insert(&self.q, i as u32);
        i
    }

    /// The node nearest to `q` (the tree is never empty when asked).
    fn nearest(&mut self, q: &[f64]) -> usize {
        self.index
            .nearest(&self.q, q)
            .map_or(0, |(i, _)| i as usize)
    }

    /// Configurations from node `i` back to its root.
    fn branch(&self, mut i: usize) -> Vec<Vec<f64>> {
        let mut out = vec![self.node(i).to_vec()];
        while let Some(p) = self.parent[i] {
            out.push(self.node(p).to_vec());
            i = p;
        }
        out
    }
}

/// The planner over one projector (its chain, joint mobilities and projection settings).
#[derive(Debug, Clone)]
pub struct Cbirrt {
    projector: Projector,
    params: CbirrtParams,
    extender: Extender,
}

impl Cbirrt {
    pub fn new(projector: Projector, params: CbirrtParams) -> Result<Self, ManipulationError> {
        params.extend.check()?;
        let n = projector.chain().dof();
        if !(0.0..=1.0).contains(&params.goal_probability) || params.max_goal_configurations == 0 {
            return Err(ManipulationError::BadParameter(
                "goal_probability must be in [0, 1] and max_goal_configurations > 0".into(),
            ));
        }
        if !params.sampling_bounds.is_empty() {
            if params.sampling_bounds.len() != n {
                return Err(ManipulationError::BadParameter(format!(
                    "{} sampling bounds for {n} chain variables",
                    params.sampling_bounds.len()
                )));
            }
            for (j, [lo, hi]) in params.sampling_bounds.iter().enumerate() {
                if !(lo.is_finite() && hi.is_finite()) {
                    return Err(ManipulationError::NonFinite(format!(
                        "sampling bound of `{}`",
                        projector.chain().names[j]
                    )));
                }
                if lo > hi {
                    return Err(ManipulationError::BadBounds(format!(
                        "sampling bound of `{}`: {lo} > {hi}",
                        projector.chain().names[j]
                    )));
                }
            }
        }
        Ok(Self {
            projector,
            params,
            extender: Extender::default(),
        })
    }

    pub fn projector(&self) -> &Projector {
        &self.projector
    }

    pub fn params(&self) -> &CbirrtParams {
        &self.params
    }

    /// A path from `q_start` (chain variables) into `goal`, every configuration on
    /// `constraint` when given; `is_free` is the validity (collision) check.
    pub fn plan(
        &mut self,
        q_start: &[f64],
        goal: &Tsr,
        constraint: Option<&Tsr>,
        is_free: &mut dyn FnMut(&[f64]) -> bool,
    ) -> Result<CbirrtPlan, CbirrtError> {
        let chain = self.projector.chain();
        chain.check(q_start).map_err(ManipulationError::from)?;
        let bounds = self.sampling_bounds(q_start)?;
        let saved = self.projector.options().joint_weights.clone();
        let weights: Vec<f64> = bounds
            .iter()
            .enumerate()
            .map(|(j, [lo, hi])| {
                if lo == hi {
                    0.0
                } else {
                    saved.get(j).copied().unwrap_or(1.0)
                }
            })
            .collect();
        self.projector.set_joint_weights(&weights)?;
        let result = self.plan_with_bounds(q_start, goal, constraint, &bounds, is_free);
        self.projector.set_joint_weights(&saved)?;
        result
    }

    fn sampling_bounds(&self, q_start: &[f64]) -> Result<Vec<[f64; 2]>, CbirrtError> {
        let chain = self.projector.chain();
        let bounds: Vec<[f64; 2]> = if self.params.sampling_bounds.is_empty() {
            (0..chain.dof())
                .map(|j| {
                    if chain.continuous[j] {
                        [
                            q_start[j] - std::f64::consts::PI,
                            q_start[j] + std::f64::consts::PI,
                        ]
                    } else {
                        [chain.lower[j], chain.upper[j]]
                    }
                })
                .collect()
        } else {
            self.params.sampling_bounds.clone()
        };
        let inside = q_start
            .iter()
            .zip(&bounds)
            .all(|(q, [lo, hi])| *q >= lo - 1e-9 && *q <= hi + 1e-9);
        if !inside || !chain.within_limits(q_start, 1e-9) {
            return Err(ManipulationError::BadParameter(
                "the start configuration is outside the joint limits or the sampling bounds".into(),
            )
            .into());
        }
        Ok(bounds)
    }

    fn plan_with_bounds(
        &mut self,
        q_start: &[f64],
        goal: &Tsr,
        constraint: Option<&Tsr>,
        bounds: &[[f64; 2]],
        is_free: &mut dyn FnMut(&[f64]) -> bool,
    ) -> Result<CbirrtPlan, CbirrtError> {
        let started = Instant::now();
        let mut checks = 0usize;
        let mut counted = |q: &[f64]| {
            checks += 1;
            is_free(q)
        };
        let chain = self.projector.chain().clone();
        let dof = chain.dof();
        let tolerance = self.projector.options().tolerance;
        if let Some(c) = constraint {
            let distance = c.distance(&chain.forward(q_start).map_err(ManipulationError::from)?);
            if distance > tolerance {
                return Err(CbirrtError::StartOffConstraint { distance });
            }
        }
        if !counted(q_start) {
            return Err(CbirrtError::StartInCollision);
        }
        let mut stats = CbirrtStats::default();
        let start_pose = chain.forward(q_start).map_err(ManipulationError::from)?;
        if goal.distance(&start_pose) <= tolerance {
            stats.start_tree_nodes = 1;
            stats.planning_time = started.elapsed();
            stats.raw_waypoints = 1;
            stats.validity_checks = checks;
            return Ok(CbirrtPlan {
                path: vec![q_start.to_vec()],
                stats,
            });
        }

        let mut rng = ChaCha8Rng::seed_from_u64(self.params.seed);
        let mut start_tree = Tree::new(dof);
        start_tree.push(q_start, None);
        let mut goal_tree = Tree::new(dof);
        let mut q_rand = vec![0.0; dof];
        let mut q_goal = vec![0.0; dof];
        let (mut q_from, mut q_target) = (Vec::with_capacity(dof), Vec::with_capacity(dof));
        // `forward` is true while the start tree is Ta.
        let mut forward = true;
        let mut connection: Option<(usize, usize)> = None;
        let params = self.params.clone();

        while stats.iterations < params.max_iterations {
            if params.max_time.is_some_and(|t| started.elapsed() >= t) {
                break;
            }
            stats.iterations += 1;
            let roots = stats.goal_configurations;
            if roots == 0
                || (roots < params.max_goal_configurations
                    && rng.random_bool(params.goal_probability))
            {
                stats.goal_attempts += 1;
                let seed_from_start = stats.goal_attempts == 1;
                if self.sample_goal(
                    goal,
                    constraint,
                    bounds,
                    q_start,
                    seed_from_start,
                    &mut q_goal,
                    &mut rng,
                )? && counted(&q_goal)
                {
                    goal_tree.push(&q_goal, None);
                    stats.goal_configurations += 1;
                }
                if stats.goal_configurations == 0 {
                    continue;
                }
            }
            sample_box(bounds, &mut rng, &mut q_rand);
            let (ta, tb) = if forward {
                (&mut start_tree, &mut goal_tree)
            } else {
                (&mut goal_tree, &mut start_tree)
            };
            let a_reached = extend_tree(
                &mut self.extender,
                &mut self.projector,
                constraint,
                &params.extend,
                ta,
                &q_rand,
                &mut q_from,
                &mut counted,
            )?;
            q_target.clear();
            q_target.extend_from_slice(ta.node(a_reached));
            let b_reached = extend_tree(
                &mut self.extender,
                &mut self.projector,
                constraint,
                &params.extend,
                tb,
                &q_target,
                &mut q_from,
                &mut counted,
            )?;
            if joint_distance(tb.node(b_reached), &q_target) <= params.extend.reach_tolerance {
                connection = Some(if forward {
                    (a_reached, b_reached)
                } else {
                    (b_reached, a_reached)
                });
                break;
            }
            forward = !forward;
        }
        stats.start_tree_nodes = start_tree.len();
        stats.goal_tree_nodes = goal_tree.len();
        stats.planning_time = started.elapsed();
        let Some((in_start, in_goal)) = connection else {
            stats.validity_checks = checks;
            return Err(if stats.goal_configurations == 0 {
                CbirrtError::GoalUnreachable { stats }
            } else {
                CbirrtError::NoPath { stats }
            });
        };

        let mut path = start_tree.branch(in_start);
        path.reverse();
        let to_goal = goal_tree.branch(in_goal);
        // The meeting nodes lie within the reach tolerance: keep one of them.
        path.extend(to_goal.into_iter().skip(1));
        stats.raw_waypoints = path.len();
        stats.raw_length = path_length(&path);

        let smoothing = Instant::now();
        shortcut(
            &mut path,
            &mut self.projector,
            constraint,
            &params.extend,
            &mut self.extender,
            params.shortcut_iterations,
            &mut counted,
            &mut rng,
        )?;
        stats.smoothing_time = smoothing.elapsed();
        stats.smoothed_length = path_length(&path);
        stats.validity_checks = checks;
        Ok(CbirrtPlan { path, stats })
    }

    /// Projects a seed onto a pose sampled from `goal` (then onto `goal` itself if that
    /// fails) into `q`; true when the result is in the region, in the box and on the
    /// constraint.
    #[allow(clippy::too_many_arguments)]
    fn sample_goal(
        &mut self,
        goal: &Tsr,
        constraint: Option<&Tsr>,
        bounds: &[[f64; 2]],
        q_start: &[f64],
        seed_from_start: bool,
        q: &mut [f64],
        rng: &mut ChaCha8Rng,
    ) -> Result<bool, ManipulationError> {
        let d = goal.sample_displacement(rng);
        let point = Tsr::new(
            *goal.t0_w(),
            *goal.tw_e(),
            std::array::from_fn(|i| [d[i], d[i]]),
        )?;
        if seed_from_start {
            q.copy_from_slice(q_start);
        } else {
            sample_box(bounds, rng, q);
        }
        if !self.projector.project(&point, q)?.converged
            && !self.projector.project(goal, q)?.converged
        {
            return Ok(false);
        }
        let tolerance = self.projector.options().tolerance;
        let in_box = q
            .iter()
            .zip(bounds)
            .all(|(v, [lo, hi])| *v >= lo - 1e-9 && *v <= hi + 1e-9);
        let on_constraint = match constraint {
            Some(c) => {
                let pose = self.projector.chain().forward(q)?;
                c.distance(&pose) <= tolerance
            }
            None => true,
        };
        Ok(in_box && on_constraint && self.projector.chain().within_limits(q, 1e-9))
    }
}

/// Extends `tree` from its node nearest to `target` (`from` is scratch); returns the last
/// node added (the nearest node when trapped).
#[allow(clippy::too_many_arguments)]
fn extend_tree(
    extender: &mut Extender,
    projector: &mut Projector,
    constraint: Option<&Tsr>,
    params: &ExtendParams,
    tree: &mut Tree,
    target: &[f64],
    from: &mut Vec<f64>,
    is_free: &mut dyn FnMut(&[f64]) -> bool,
) -> Result<usize, ManipulationError> {
    let near = tree.nearest(target);
    from.clear();
    from.extend_from_slice(tree.node(near));
    let mut last = near;
    extender.extend(
        projector,
        constraint,
        params,
        from,
        target,
        is_free,
        &mut |q| last = tree.push(q, Some(last)),
    )?;
    Ok(last)
}

/// A configuration uniform in the box (pinned rows give their value).
fn sample_box<R: Rng + ?Sized>(bounds: &[[f64; 2]], rng: &mut R, q: &mut [f64]) {
    for (v, [lo, hi]) in q.iter_mut().zip(bounds) {
        *v = if hi > lo {
            rng.random_range(*lo..=*hi)
        } else {
            *lo
        };
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::manipulation::projection::ProjectionOptions;
    use crate::robot::{KinematicChain, RobotModel};
    use nalgebra::Isometry3;

    /// Two 0.5 m links turning about z.
    const PLANAR: &str = r#"<robot name="planar">
      <link name="base"/><link name="upper"/><link name="fore"/><link name="tip"/>
      <joint name="shoulder" type="revolute"><parent link="base"/><child link="upper"/>
        <axis xyz="0 0 1"/><limit lower="-3" upper="3" effort="1" velocity="1"/></joint>
      <joint name="elbow" type="revolute"><parent link="upper"/><child link="fore"/>
        <origin xyz="0.5 0 0"/><axis xyz="0 0 1"/>
        <limit lower="-2.5" upper="2.5" effort="1" velocity="1"/></joint>
      <joint name="end" type="fixed"><parent link="fore"/><child link="tip"/>
        <origin xyz="0.5 0 0"/></joint>
    </robot>"#;

    fn planner(seed: u64) -> Cbirrt {
        let model = RobotModel::from_urdf_str(PLANAR).unwrap();
        let chain = KinematicChain::new(&model, "base", "tip").unwrap();
        let projector = Projector::new(chain, ProjectionOptions::default()).unwrap();
        Cbirrt::new(
            projector,
            CbirrtParams {
                seed,
                ..CbirrtParams::default()
            },
        )
        .unwrap()
    }

    /// The tip within 1 cm of (−0.5, 0.5) in the plane, any orientation about z.
    fn goal() -> Tsr {
        use std::f64::consts::{FRAC_PI_2, PI};
        Tsr::new(
            Isometry3::translation(-0.5, 0.5, 0.0),
            Isometry3::identity(),
            [
                [-0.01, 0.01],
                [-0.01, 0.01],
                [0.0, 0.0],
                [-PI, PI],
                [-FRAC_PI_2, FRAC_PI_2],
                [-PI, PI],
            ],
        )
        .unwrap()
    }

    /// A joint-space wall: the shoulder may not pass 1 rad unless the elbow is bent past 1.5.
    fn free(q: &[f64]) -> bool {
        !((0.8..1.2).contains(&q[0]) && q[1] < 1.5)
    }

    #[test]
    fn plans_around_a_joint_space_wall_into_the_goal() {
        let mut planner = planner(1);
        let start = [0.0, 0.0];
        let plan = planner.plan(&start, &goal(), None, &mut free).unwrap();
        assert_eq!(plan.path[0], start);
        let end = plan.path.last().unwrap();
        let pose = planner.projector().chain().forward(end).unwrap();
        assert!(goal().distance(&pose) < 1e-5);
        // Checks every 0.05 rad along each step leave at most a sliver of the wall's edge
        // between them: dense points never enter the wall shrunk by that resolution.
        let r = planner.params().extend.collision_resolution;
        let inner = |q: &[f64]| (0.8 + r..1.2 - r).contains(&q[0]) && q[1] < 1.5 - r;
        for w in plan.path.windows(2) {
            assert!(free(&w[1]));
            for k in 0..=20 {
                let s = k as f64 / 20.0;
                let q = [
                    w[0][0] + (w[1][0] - w[0][0]) * s,
                    w[0][1] + (w[1][1] - w[0][1]) * s,
                ];
                assert!(!inner(&q), "{q:?}");
            }
            assert!(joint_distance(&w[0], &w[1]) <= planner.params().extend.step_size + 1e-9);
        }
        let straight_hits = (0..=100).any(|k| {
            let s = k as f64 / 100.0;
            !free(&[end[0] * s, end[1] * s])
        });
        assert!(straight_hits, "the wall stands between start and goal");
        assert!(plan.stats.smoothed_length <= plan.stats.raw_length + 1e-12);
        assert!((path_length(&plan.path) - plan.stats.smoothed_length).abs() < 1e-12);
    }

    #[test]
    fn a_start_in_the_goal_is_the_whole_path() {
        let mut planner = planner(0);
        // Shoulder 90°, elbow 90°: the tip at (−0.5, 0.5).
        let start = [std::f64::consts::FRAC_PI_2, std::f64::consts::FRAC_PI_2];
        let plan = planner.plan(&start, &goal(), None, &mut |_| true).unwrap();
        assert_eq!(plan.path, vec![start.to_vec()]);
    }

    #[test]
    fn nearest_node_is_found() {
        let mut tree = Tree::new(2);
        tree.push(&[0.0, 0.0], None);
        tree.push(&[1.0, 0.0], Some(0));
        tree.push(&[1.0, 1.0], Some(1));
        assert_eq!(tree.nearest(&[0.9, 0.8]), 2);
        assert_eq!(tree.nearest(&[0.6, -0.1]), 1);
        assert_eq!(tree.nearest(&[-5.0, 0.0]), 0);
        assert_eq!(
            tree.branch(2),
            vec![vec![1.0, 1.0], vec![1.0, 0.0], vec![0.0, 0.0]]
        );
    }
}
