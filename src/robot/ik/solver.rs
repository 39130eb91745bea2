//! Damped least squares / Levenberg–Marquardt IK with joint limits, joint weights and
//! seeded random restarts.
//!
//! One step, with `W = diag(wᵢ)` the joint mobilities (0 = locked), `J` the (projected)
//! geometric Jacobian and `e` the (projected) task error:
//!
//! `dq = W Jᵀ (J W Jᵀ + λ I₆)⁻¹ e`, i.e. `(JᵀJ + λ W⁻¹) dq = Jᵀ e`,
//!
//! so a small `wᵢ` damps joint `i` strongly. Joints that would leave their limits are
//! clamped to the limit, removed from the free set and the rest re-solved for the error that
//! remains (an active-set projection, rather than clamping after the fact). `λ` follows the
//! Levenberg–Marquardt rule: a step is accepted only if it lowers `½‖e‖²` (then `λ` shrinks),
//! otherwise `λ` grows and the step is retried. An attempt stops on convergence, on
//! stagnation or after `max_iterations`; the solver then restarts from a random
//! configuration (deterministic given `random_seed`).
//!
//! Secondary joints (the HSR's virtual base joints) are held at their seed values for the
//! first `primary_attempts` attempts and only unlocked, with their weights, when the
//! primary joints alone cannot reach. A solution that moved them gets one more arm-only
//! attempt from its own primary joints with the secondary joints back at the seed, which
//! wins if it converges.

use nalgebra::{Isometry3, Matrix6, Matrix6xX, Vector6};
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;

use super::objective::IkObjective;
use crate::geometry::wrap_angle;
use crate::robot::chain::{joint_motion, KinematicChain};
use crate::robot::jacobian::chain_jacobian_unchecked;

/// Solver settings. [`IkOptions::default`] suits arms; [`IkOptions::whole_body`] adds base
/// weighting for a mobile manipulator chain.
#[derive(Debug, Clone, PartialEq)]
pub struct IkOptions {
    /// Iterations per attempt.
    pub max_iterations: usize,
    /// Attempts in total (the first from the seed, the others from random restarts).
    pub max_attempts: usize,
    /// Converged when the linear error is below this (m)…
    pub position_tolerance: f64,
    /// …and the angular error below this (rad).
    pub rotation_tolerance: f64,
    /// Mobility of each chain variable (`> 0`); empty means all 1.
    pub joint_weights: Vec<f64>,
    /// Chain variables moved only when the others alone cannot reach.
    pub secondary_joints: Vec<usize>,
    /// Attempts made with the secondary joints locked before unlocking them.
    pub primary_attempts: usize,
    /// Seed of the restart generator; every solve restarts it, so results do not depend on
    /// earlier solves.
    pub random_seed: u64,
}

impl Default for IkOptions {
    fn default() -> Self {
        Self {
            max_iterations: 80,
            max_attempts: 40,
            position_tolerance: 1e-5,
            rotation_tolerance: 1e-4,
            joint_weights: Vec::new(),
            secondary_joints: Vec::new(),
            primary_attempts: 0,
            random_seed: 0x6a61_6d62,
        }
    }
}

impl IkOptions {
    /// Options for a mobile manipulator chain: the joints named in `base_joints` (those present
    /// in the chain) become secondary with weight `base_weight`, tried after
    /// `primary_attempts` arm-only attempts.
    pub fn whole_body(
        chain: &KinematicChain,
        base_joints: &[&str],
        base_weight: f64,
        primary_attempts: usize,
    ) -> Self {
        let secondary: Vec<usize> = base_joints
            .iter()
            .filter_map(|n| chain.variable_index(n))
            .collect();
        let mut weights = vec![1.0; chain.dof()];
        for &i in &secondary {
            weights[i] = base_weight;
        }
        Self {
            joint_weights: weights,
            secondary_joints: secondary,
            primary_attempts,
            ..Self::default()
        }
    }
}

/// A converged solution.
#[derive(Debug, Clone, PartialEq)]
pub struct IkSolution {
    /// Chain variables (see [`KinematicChain::names`]).
    pub q: Vec<f64>,
    /// Tip pose at `q`, in the chain's base frame.
    pub pose: Isometry3<f64>,
    /// Remaining linear error (m) of the task.
    pub position_error: f64,
    /// Remaining angular error (rad) of the task.
    pub rotation_error: f64,
    /// Iterations over all attempts.
    pub iterations: usize,
    /// Attempts used (1 = converged from the seed).
    pub attempts: usize,
}

/// Why IK failed.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum IkError {
    /// No attempt converged; the best configuration found and its remaining error.
    #[error("IkUnreachable: remaining error {position_error:.3e} m, {rotation_error:.3e} rad after {iterations} iterations")]
    Unreachable {
        best_q: Vec<f64>,
        position_error: f64,
        rotation_error: f64,
        iterations: usize,
    },
    /// Solutions were found but the caller's filter (e.g. collision check) refused them all.
    #[error("IkUnreachable: all {rejected} solutions found were rejected (e.g. in collision) after {iterations} iterations")]
    AllRejected { rejected: usize, iterations: usize },
    /// The seed has the wrong length or non-finite values.
    #[error("bad IK seed: {0}")]
    BadSeed(String),
    /// Options inconsistent with the chain.
    #[error("bad IK options: {0}")]
    BadOptions(String),
    /// The objective returned a non-finite error.
    #[error("IK objective returned a non-finite error")]
    NonFiniteObjective,
}

/// Tip pose, projected Jacobian and projected error at one configuration.
#[derive(Debug, Clone)]
struct Evaluation {
    pose: Isometry3<f64>,
    jacobian: Matrix6xX<f64>,
    error: Vector6<f64>,
    cost: f64,
}

impl Evaluation {
    fn new(dof: usize) -> Self {
        Self {
            pose: Isometry3::identity(),
            jacobian: Matrix6xX::zeros(dof),
            error: Vector6::zeros(),
            cost: 0.0,
        }
    }
}

/// An IK solver for one chain, owning every buffer it needs so `solve` allocates only its
/// result.
#[derive(Debug, Clone)]
pub struct IkSolver {
    chain: KinematicChain,
    options: IkOptions,
    weights: Vec<f64>,
    secondary: Vec<bool>,
    q: Vec<f64>,
    q_trial: Vec<f64>,
    q_best: Vec<f64>,
    dq: Vec<f64>,
    free: Vec<bool>,
    mobility: Vec<f64>,
    current: Evaluation,
    trial: Evaluation,
    /// Where the primary joints begin and how far their sub-chain can reach, when every
    /// secondary joint precedes every primary one (see [`primary_reach`]).
    primary_reach: Option<(usize, f64)>,
}

impl IkSolver {
    /// A solver for `chain` with `options` (checked against the chain).
    pub fn new(chain: KinematicChain, options: IkOptions) -> Result<Self, IkError> {
        let n = chain.dof();
        if n == 0 {
            return Err(IkError::BadOptions("chain has no movable joints".into()));
        }
        let weights = if options.joint_weights.is_empty() {
            vec![1.0; n]
        } else {
            options.joint_weights.clone()
        };
        if weights.len() != n || weights.iter().any(|w| !(w.is_finite() && *w > 0.0)) {
            return Err(IkError::BadOptions(format!(
                "need {n} positive finite joint weights, got {:?}",
                options.joint_weights
            )));
        }
        let mut secondary = vec![false; n];
        for &i in &options.secondary_joints {
            if i >= n {
                return Err(IkError::BadOptions(format!(
                    "secondary joint index {i} out of range for {n} variables"
                )));
            }
            secondary[i] = true;
        }
        let tolerances_ok = [options.position_tolerance, options.rotation_tolerance]
            .iter()
            .all(|t| t.is_finite() && *t > 0.0);
        if !tolerances_ok || options.max_iterations == 0 || options.max_attempts == 0 {
            return Err(IkError::BadOptions(
                "tolerances must be positive and iteration/attempt counts non-zero".into(),
            ));
        }
        let primary_reach = primary_reach(&chain, &secondary);
        Ok(Self {
            weights,
            secondary,
            q: vec![0.0; n],
            q_trial: vec![0.0; n],
            q_best: vec![0.0; n],
            dq: vec![0.0; n],
            free: vec![false; n],
            mobility: vec![0.0; n],
            current: Evaluation::new(n),
            trial: Evaluation::new(n),
            primary_reach,
            chain,
            options,
        })
    }

    /// The chain this solver works on.
    pub fn chain(&self) -> &KinematicChain {
        &self.chain
    }

    /// The solver's options.
    pub fn options(&self) -> &IkOptions {
        &self.options
    }

    /// Solves `objective` starting from `seed` (chain variables; `None` = the configuration
    /// nearest zero within limits). Seeds outside the limits are clamped into them.
    pub fn solve<O: IkObjective + ?Sized>(
        &mut self,
        objective: &O,
        seed: Option<&[f64]>,
    ) -> Result<IkSolution, IkError> {
        self.solve_filtered(objective, seed, |_| true)
    }

    /// Like [`Self::solve`], but a converged configuration is kept only if `accept` returns
    /// true for it (e.g. a collision check); otherwise the solver restarts and looks for
    /// another. Fails with [`IkError::AllRejected`] when solutions were found but refused.
    pub fn solve_filtered<O: IkObjective + ?Sized>(
        &mut self,
        objective: &O,
        seed: Option<&[f64]>,
        mut accept: impl FnMut(&[f64]) -> bool,
    ) -> Result<IkSolution, IkError> {
        let n = self.chain.dof();
        let mut seed_q = vec![0.0; n];
        match seed {
            Some(s) if s.len() != n => {
                return Err(IkError::BadSeed(format!(
                    "expected {n} values, got {}",
                    s.len()
                )))
            }
            Some(s) if s.iter().any(|v| !v.is_finite()) => {
                return Err(IkError::BadSeed("non-finite value".into()))
            }
            Some(s) => seed_q.copy_from_slice(s),
            None => {}
        }
        for (i, v) in seed_q.iter_mut().enumerate() {
            *v = self.clamp(i, *v);
        }

        let mut rng = ChaCha8Rng::seed_from_u64(self.options.random_seed);
        let has_secondary = self.secondary.iter().any(|&s| s);
        let primary_attempts = if has_secondary && self.primary_joints_may_reach(objective, &seed_q)
        {
            self.options.primary_attempts
        } else {
            0
        };
        let mut best_cost = f64::INFINITY;
        let mut best_errors = (f64::INFINITY, f64::INFINITY);
        let mut iterations = 0;
        let mut rejected = 0;
        for attempt in 0..self.options.max_attempts {
            let lock_secondary = attempt < primary_attempts;
            for i in 0..n {
                self.mobility[i] = if lock_secondary && self.secondary[i] {
                    0.0
                } else {
                    self.weights[i]
                };
            }
            // Restart from the seed at the first attempt of each phase, else from random
            // primary joints with the secondary joints at their seed values.
            let from_seed = attempt == 0 || attempt == primary_attempts;
            for (i, &seed_value) in seed_q.iter().enumerate() {
                self.q[i] = if from_seed || self.secondary[i] {
                    seed_value
                } else {
                    self.random_value(i, &mut rng)
                };
            }
            let (converged, used) = self.attempt(objective)?;
            iterations += used;
            if converged && !accept(&self.q) {
                rejected += 1;
                continue;
            }
            if converged {
                if !lock_secondary && has_secondary && primary_attempts > 0 {
                    iterations += self.pull_back_secondary(objective, &seed_q, &mut accept)?;
                }
                let (position_error, rotation_error) = split_norms(&self.current.error);
                return Ok(IkSolution {
                    q: self.q.clone(),
                    pose: self.current.pose,
                    position_error,
                    rotation_error,
                    iterations,
                    attempts: attempt + 1,
                });
            }
            if self.current.cost < best_cost {
                best_cost = self.current.cost;
                best_errors = split_norms(&self.current.error);
                self.q_best.copy_from_slice(&self.q);
            }
        }
        if rejected > 0 {
            return Err(IkError::AllRejected {
                rejected,
                iterations,
            });
        }
        Err(IkError::Unreachable {
            best_q: self.q_best.clone(),
            position_error: best_errors.0,
            rotation_error: best_errors.1,
            iterations,
        })
    }

    /// False when the task's required position is farther from the first primary joint (with
    /// the secondary joints at the seed) than the primary sub-chain can reach, so arm-only
    /// attempts are hopeless.
    fn primary_joints_may_reach<O: IkObjective + ?Sized>(
        &self,
        objective: &O,
        seed_q: &[f64],
    ) -> bool {
        let (Some((start, reach)), Some(target)) =
            (self.primary_reach, objective.required_position())
        else {
            return true;
        };
        let mut pose = Isometry3::identity();
        for joint in &self.chain.joints[..start] {
            pose *= joint.origin * joint_motion(joint, seed_q);
        }
        pose *= self.chain.joints[start].origin;
        (target - pose.translation.vector).norm() <= reach + self.options.position_tolerance
    }

    /// After a solution that moved the secondary joints, tries once more with them back at
    /// their seed values and the primary joints starting from the solution: if the primary
    /// joints alone now converge (and the filter accepts), that solution replaces it.
    /// Returns the iterations used; `self.q` / `self.current` hold the kept solution.
    fn pull_back_secondary<O: IkObjective + ?Sized>(
        &mut self,
        objective: &O,
        seed_q: &[f64],
        accept: &mut impl FnMut(&[f64]) -> bool,
    ) -> Result<usize, IkError> {
        let n = self.q.len();
        if (0..n).all(|i| !self.secondary[i] || self.q[i] == seed_q[i]) {
            return Ok(0);
        }
        self.q_best.copy_from_slice(&self.q);
        let (pose, error, cost) = (self.current.pose, self.current.error, self.current.cost);
        for (i, &seed_value) in seed_q.iter().enumerate() {
            if self.secondary[i] {
                self.q[i] = seed_value;
                self.mobility[i] = 0.0;
            }
        }
        let (converged, used) = self.attempt(objective)?;
        if !(converged && accept(&self.q)) {
            self.q.copy_from_slice(&self.q_best);
            // Only pose, error and cost of the evaluation are read after a solve.
            self.current.pose = pose;
            self.current.error = error;
            self.current.cost = cost;
        }
        Ok(used)
    }

    /// One Levenberg–Marquardt run from `self.q`; returns (converged, iterations used).
    fn attempt<O: IkObjective + ?Sized>(
        &mut self,
        objective: &O,
    ) -> Result<(bool, usize), IkError> {
        const STALL_RATIO: f64 = 0.95;
        const MAX_STALLS: usize = 5;
        const LAMBDA_MAX: f64 = 1e5;
        let mut lambda = 1e-2;
        let mut stalls = 0;
        evaluate(&self.chain, objective, &self.q, &mut self.current)?;
        for iteration in 0..self.options.max_iterations {
            if self.converged(&self.current.error) {
                return Ok((true, iteration));
            }
            self.step(lambda);
            for i in 0..self.q.len() {
                let v = self.q[i] + self.dq[i];
                self.q_trial[i] = if self.chain.continuous[i] {
                    wrap_angle(v)
                } else {
                    self.clamp(i, v)
                };
            }
            evaluate(&self.chain, objective, &self.q_trial, &mut self.trial)?;
            if self.trial.cost < self.current.cost {
                stalls = if self.trial.cost > STALL_RATIO * self.current.cost {
                    stalls + 1
                } else {
                    0
                };
                std::mem::swap(&mut self.current, &mut self.trial);
                std::mem::swap(&mut self.q, &mut self.q_trial);
                lambda = (lambda * 0.3).max(1e-9);
            } else {
                stalls += 1;
                lambda *= 10.0;
            }
            if stalls >= MAX_STALLS || lambda > LAMBDA_MAX {
                return Ok((self.converged(&self.current.error), iteration + 1));
            }
        }
        Ok((
            self.converged(&self.current.error),
            self.options.max_iterations,
        ))
    }

    /// Writes the damped, weighted, limit-respecting step into `self.dq`.
    fn step(&mut self, lambda: f64) {
        let n = self.q.len();
        let jac = &self.current.jacobian;
        let mut remaining = self.current.error;
        for i in 0..n {
            self.free[i] = self.mobility[i] > 0.0;
            self.dq[i] = 0.0;
        }
        for _pass in 0..4 {
            let mut a = Matrix6::identity() * lambda;
            for i in (0..n).filter(|&i| self.free[i]) {
                let c: Vector6<f64> = jac.fixed_view::<6, 1>(0, i).into_owned();
                a.syger(self.mobility[i], &c, &c, 1.0);
            }
            let Some(cholesky) = a.cholesky() else { break };
            let y = cholesky.solve(&remaining);
            let mut clamped_any = false;
            for i in 0..n {
                if !self.free[i] {
                    continue;
                }
                let c: Vector6<f64> = jac.fixed_view::<6, 1>(0, i).into_owned();
                let d = self.mobility[i] * c.dot(&y);
                self.dq[i] = d;
                if !self.chain.continuous[i] {
                    let target = self.q[i] + d;
                    let clamped = self.clamp(i, target);
                    if clamped != target {
                        self.dq[i] = clamped - self.q[i];
                        self.free[i] = false;
                        remaining -= c * self.dq[i];
                        clamped_any = true;
                    }
                }
            }
            if !clamped_any {
                break;
            }
        }
    }

    fn converged(&self, error: &Vector6<f64>) -> bool {
        let (p, r) = split_norms(error);
        p < self.options.position_tolerance && r < self.options.rotation_tolerance
    }

    fn clamp(&self, i: usize, v: f64) -> f64 {
        if self.chain.continuous[i] {
            wrap_angle(v)
        } else {
            v.clamp(self.chain.lower[i], self.chain.upper[i])
        }
    }

    fn random_value(&self, i: usize, rng: &mut ChaCha8Rng) -> f64 {
        let (lo, hi) = (self.chain.lower[i], self.chain.upper[i]);
        if self.chain.continuous[i] {
            rng.random_range(-std::f64::consts::PI..std::f64::consts::PI)
        } else if lo < hi {
            rng.random_range(lo..=hi)
        } else {
            lo
        }
    }
}

/// `(k, R)`: chain joint `k` is the first primary one and no secondary joint follows it, and
/// every tip position the joints from `k` on can produce lies within `R` of joint `k`'s frame.
///
/// By the triangle inequality `R = Σ_{j>k} |tⱼ| + Σ_{prismatic j≥k} maxᵢ|travelⱼ| + |t_tip|`,
/// with `tⱼ` the translation of joint `j`'s (folded) origin: rotations keep lengths.
fn primary_reach(chain: &KinematicChain, secondary: &[bool]) -> Option<(usize, f64)> {
    let start = chain.joints.iter().position(|j| !secondary[j.variable])?;
    if chain.joints[start..].iter().any(|j| secondary[j.variable]) {
        return None;
    }
    let mut reach = chain.tip_offset.translation.vector.norm();
    for (k, joint) in chain.joints.iter().enumerate().skip(start) {
        if k > start {
            reach += joint.origin.translation.vector.norm();
        }
        if joint.prismatic {
            let v = joint.variable;
            let ends = [chain.lower[v], chain.upper[v]]
                .map(|x| (joint.multiplier * x + joint.offset).abs());
            reach += ends[0].max(ends[1]);
        }
    }
    reach.is_finite().then_some((start, reach))
}

/// FK + Jacobian + residual at `q`, with the task's projector applied to both.
fn evaluate<O: IkObjective + ?Sized>(
    chain: &KinematicChain,
    objective: &O,
    q: &[f64],
    out: &mut Evaluation,
) -> Result<(), IkError> {
    out.pose = chain_jacobian_unchecked(chain, q, &mut out.jacobian);
    let residual = objective.residual(&out.pose);
    match residual.projector {
        Some(p) => {
            out.error = p * residual.error;
            for mut col in out.jacobian.column_iter_mut() {
                let c: Vector6<f64> = p * col.fixed_rows::<6>(0);
                col.copy_from(&c);
            }
        }
        None => out.error = residual.error,
    }
    if !out.error.iter().all(|v| v.is_finite()) {
        return Err(IkError::NonFiniteObjective);
    }
    out.cost = 0.5 * out.error.norm_squared();
    Ok(())
}

/// (‖linear‖, ‖angular‖) of a 6-D error.
fn split_norms(e: &Vector6<f64>) -> (f64, f64) {
    (e.fixed_rows::<3>(0).norm(), e.fixed_rows::<3>(3).norm())
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::robot::interface::frames;
    use crate::robot::RobotModel;
    use rand::SeedableRng;

    #[test]
    fn primary_reach_bounds_every_reachable_tip() {
        let path = concat!(env!("CARGO_MANIFEST_DIR"), "/urdf/hsrb.urdf");
        let model = RobotModel::from_urdf_file(path).unwrap();
        let chain = KinematicChain::new(&model, frames::ODOM, frames::HAND_PALM).unwrap();
        let secondary: Vec<bool> = chain.names.iter().map(|n| n.starts_with("odom_")).collect();
        let (start, reach) = primary_reach(&chain, &secondary).unwrap();
        assert_eq!(chain.names[chain.joints[start].variable], "arm_lift_joint");
        let mut rng = ChaCha8Rng::seed_from_u64(5);
        let mut q = vec![0.0; chain.dof()];
        let mut farthest: f64 = 0.0;
        for _ in 0..2000 {
            let full = model.random_configuration(&mut rng);
            chain.extract(&full, &mut q).unwrap();
            let mut frame = Isometry3::identity();
            for joint in &chain.joints[..start] {
                frame *= joint.origin * joint_motion(joint, &q);
            }
            frame *= chain.joints[start].origin;
            let tip = chain.forward(&q).unwrap();
            let d = (tip.translation.vector - frame.translation.vector).norm();
            assert!(d <= reach + 1e-12, "{d} > {reach}");
            farthest = farthest.max(d);
        }
        // The bound is not wildly loose: sampled reach gets within 20% of it.
        assert!(farthest > 0.8 * reach, "{farthest} vs {reach}");
        // Secondary joints after a primary one disable the screen.
        let mut mixed = secondary.clone();
        mixed[chain.dof() - 1] = true;
        assert!(primary_reach(&chain, &mixed).is_none());
    }
}
