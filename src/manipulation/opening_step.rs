//! One step of opening a door along the current model hypothesis (thesis Fig. 6.4): the
//! handle is moved by an increment along the hypothesis with the hand compliant (stiff along
//! the motion, soft across it), the hand positions (the handle trajectory) and wrenches are
//! recorded, and a model mismatch is reported when the constraint force — the part of the
//! force across the planned motion, `‖f − (f·t) t‖` — grows beyond a threshold, which sits
//! below the grip's slip limit. With no hypothesis the handle is pulled straight back along
//! the palm's −z (a prismatic motion along the pull direction, as the thesis starts). The loop
//! alternating steps and model updates lives in the task tree; each step is one call.
//!
//! The planned waypoints are checked against obstacles when the planner holds a collision
//! checker ([`SteppingPlanner::with_collision_checker`]); leave the door being opened out of
//! its world, or ignore the fingers' contacts with it
//! ([`super::ChainCollisionChecker::ignore_world_contacts`]).

use nalgebra::{Isometry3, UnitQuaternion, Vector3, Vector6};

use super::base_keep_out::BaseKeepOut;
use super::error::ManipulationError;
use super::from_model::regions_from_model;
use super::stepping::{waypoint_regions, BaseFollow, SteppingError, SteppingPlanner};
use super::wrench::{held_point as deflected, held_rotation, Tare};
use crate::learning::{ArticulationModel, OpenDirection};
use crate::robot::interface::{
    frames, Compliance, JointTrajectory, MotionGuard, Robot, RobotError, TrajectoryPoint,
};

/// Parameters of one opening step.
#[derive(Debug, Clone, PartialEq)]
pub struct OpeningStepParams {
    /// Increment along a revolute hypothesis (rad, default 10°).
    pub angle_increment: f64,
    /// Increment along a prismatic hypothesis (m, default 0.05).
    pub distance_increment: f64,
    /// Waypoints per step (default 5).
    pub waypoints: usize,
    /// Duration of each waypoint (s, default 0.15).
    pub waypoint_seconds: f64,
    /// Constraint force that means the hypothesis is wrong (N, default 10: the across
    /// stiffness times 3.3 cm of deviation from the hypothesis, well below the HSR's 24 N
    /// grip at 30 N grasp force, and above the few newtons the hand's own rotation and the
    /// door's friction cause on a right hypothesis).
    pub constraint_force_limit: f64,
    /// Stiffness along the motion (N/m, default 600).
    pub stiffness_along: f64,
    /// Stiffness across the motion (N/m, default 300).
    pub stiffness_across: f64,
    /// Rotational stiffness (N·m/rad, default 2: the wrist yields).
    pub stiffness_angular: f64,
    /// Which way the door opens from the grasp (default pull: the hand moves back along
    /// the palm's −z; push: ahead along +z).
    pub direction: OpenDirection,
    /// Whether the base first tries to carry the arm unchanged with the hand along a hinged
    /// door (default false): it walks with the door, so the panel keeps its distance.
    pub base_follow: bool,
    /// Where the base must not go (the wall, the swinging panel), when the door is known
    /// well enough to say; a start already inside it turns it off for the step.
    pub keep_out: Option<BaseKeepOut>,
}

impl Default for OpeningStepParams {
    fn default() -> Self {
        Self {
            angle_increment: 10f64.to_radians(),
            distance_increment: 0.05,
            waypoints: 5,
            waypoint_seconds: 0.15,
            constraint_force_limit: 10.0,
            stiffness_along: 600.0,
            stiffness_across: 300.0,
            stiffness_angular: 2.0,
            direction: OpenDirection::Pull,
            base_follow: false,
            keep_out: None,
        }
    }
}

/// What one step observed.
#[derive(Debug, Clone, PartialEq)]
pub struct StepRecord {
    /// Palm positions (odom) after each executed waypoint, starting with the initial one.
    pub hand_positions: Vec<Vector3<f64>>,
    /// Where the held handle is after each executed waypoint, starting with the initial
    /// one: the palm position plus the compliant deflection `R (f ⊘ k)` the handle's
    /// constraint force causes. This is the handle trajectory models are learned from; the
    /// palm positions alone follow the plan, not the door.
    pub handle_positions: Vec<Vector3<f64>>,
    /// The held handle's orientation (odom) at each of `handle_positions`: the measured
    /// palm's turned by the compliant rotational deflection the wrist's torque shows. A
    /// hinged door turns it with the door, which tells a short arc from its chord.
    pub handle_orientations: Vec<UnitQuaternion<f64>>,
    /// Palm-frame forces (relative to the tare) after each executed waypoint.
    pub forces: Vec<Vector3<f64>>,
    /// Largest constraint force seen (N).
    pub max_constraint_force: f64,
    /// The constraint force passed the limit: the hypothesis does not fit the door.
    pub mismatch: bool,
    /// Waypoints executed.
    pub executed: usize,
}

/// Why a step could not be carried out.
#[derive(Debug, thiserror::Error)]
pub enum OpeningStepError {
    #[error(transparent)]
    Plan(#[from] SteppingError),
    #[error(transparent)]
    Input(#[from] ManipulationError),
    #[error(transparent)]
    Robot(#[from] RobotError),
}

/// How far a following base drifts towards its line per waypoint (m): 5 waypoints a step
/// move it up to 10 cm a step, a few centimetres at a time for the arm to absorb.
const DRIFT_PER_WAYPOINT: f64 = 0.05;

/// Stiffness per palm axis: `k_across + (k_along − k_across) |tᵢ|` for the motion tangent
/// `t` in palm axes.
fn compliance_for(tangent_palm: &Vector3<f64>, p: &OpeningStepParams) -> Compliance {
    Compliance {
        linear: tangent_palm
            .map(|t| p.stiffness_across + (p.stiffness_along - p.stiffness_across) * t.abs()),
        angular: Vector3::repeat(p.stiffness_angular),
    }
}

/// The unit direction the hand moves in along `model` at `p`, signed towards `opening`
/// (the way the door opens from the hand, e.g. the palm's −z for a pull).
pub(super) fn motion_tangent(
    model: &ArticulationModel,
    p: &Vector3<f64>,
    opening: &Vector3<f64>,
) -> Vector3<f64> {
    let t = match model {
        ArticulationModel::Revolute { center, axis, .. } => axis.cross(&(p - center)),
        ArticulationModel::Prismatic { direction, .. } => *direction,
        ArticulationModel::Rigid { .. } => *opening,
    };
    let t = t.try_normalize(1e-9).unwrap_or(*opening);
    if t.dot(opening) < 0.0 {
        -t
    } else {
        t
    }
}

/// Runs one opening step from the current grasp along `hypothesis` (`None`: straight along
/// the palm's z, back for a pull and ahead for a push).
/// `tare` is the wrench zero taken once after grasping, before the first step, so that the
/// constraint force built up over earlier steps is seen.
pub async fn opening_step(
    robot: &Robot,
    planner: &mut SteppingPlanner,
    hypothesis: Option<&ArticulationModel>,
    tare: &Tare,
    params: &OpeningStepParams,
) -> Result<StepRecord, OpeningStepError> {
    if params.waypoints == 0
        || params.constraint_force_limit.is_nan()
        || params.constraint_force_limit <= 0.0
    {
        return Err(ManipulationError::BadParameter(
            "waypoints and force limit must be > 0".into(),
        )
        .into());
    }
    // Start from where the handle is across the motion, not where the palm is commanded:
    // under impedance control the commanded palm is off the door's path by the deflection
    // `f/k`, and planning from it would carry that offset (and its force) into every later
    // step. The deflection along the motion is the drive against friction and is kept.
    let palm: Isometry3<f64> = robot.frames.pose_of(frames::HAND_PALM, frames::ODOM)?;
    let relaxed = Compliance {
        linear: Vector3::repeat(params.stiffness_across),
        angular: Vector3::repeat(params.stiffness_angular),
    };
    let hand_guard = MotionGuard::compliant(robot, relaxed).await?;
    let result = step_along(
        robot,
        &hand_guard,
        planner,
        hypothesis,
        tare,
        params,
        palm,
        relaxed,
    )
    .await;
    let stiff = hand_guard.finish().await;
    let record = result?;
    stiff?;
    Ok(record)
}

/// The step itself, from the palm pose `palm` with the hand already `relaxed` by `guard`.
#[allow(clippy::too_many_arguments)]
async fn step_along(
    robot: &Robot,
    guard: &MotionGuard,
    planner: &mut SteppingPlanner,
    hypothesis: Option<&ArticulationModel>,
    tare: &Tare,
    params: &OpeningStepParams,
    palm: Isometry3<f64>,
    relaxed: Compliance,
) -> Result<StepRecord, OpeningStepError> {
    let f_rest = tare.read(robot).await?.force;
    let pull = palm.rotation * params.direction.in_palm();
    let straight = ArticulationModel::Prismatic {
        origin: palm.translation.vector,
        direction: pull,
    };
    let model = hypothesis.unwrap_or(&straight);
    let amount = match model {
        ArticulationModel::Revolute { .. } => params.angle_increment,
        _ => params.distance_increment,
    };
    let offset = deflected(&palm, &f_rest, &relaxed) - palm.translation.vector;
    let along = motion_tangent(model, &palm.translation.vector, &pull);
    let mut hand = palm;
    hand.translation.vector += offset - along * offset.dot(&along);
    let regions = regions_from_model(model, &hand, &pull, amount)?;
    let goal_d = regions.goal.bounds().map(|[lo, _]| lo);
    let waypoints = waypoint_regions(
        &regions.constraint,
        &Vector6::zeros(),
        &Vector6::from(goal_d),
        params.waypoints,
    )?;

    let chain = planner.projector().chain();
    let names = chain.names.clone();
    let state = robot.arm.joint_state().await?;
    let q0 = state.positions_of(&names)?;
    let flat = |p: &Isometry3<f64>| nalgebra::Vector2::new(p.translation.x, p.translation.y);
    let keep_out = params.keep_out.as_ref().filter(|k| {
        planner
            .base_and_hand(&q0)
            .is_none_or(|(base, hand)| k.allows(&flat(&base), &flat(&hand)))
    });
    // The base walks with a hinged door; a drawer or a straight pull leaves it to the arm.
    let revolute = matches!(model, ArticulationModel::Revolute { .. });
    planner.set_base_follow((params.base_follow && revolute).then(|| BaseFollow {
        drift_to: keep_out.and_then(|k| k.drift_to),
        drift_per_waypoint: DRIFT_PER_WAYPOINT,
    }));
    let planned = match keep_out {
        // The check reads poses from a copy of the planner, which `plan` holds mutably.
        Some(k) => {
            let check = planner.clone();
            let mut is_free = |q: &[f64]| {
                check
                    .base_and_hand(q)
                    .is_none_or(|(base, hand)| k.allows(&flat(&base), &flat(&hand)))
            };
            planner.plan(&q0, &waypoints, &mut is_free)
        }
        None => planner.plan(&q0, &waypoints, &mut |_| true),
    };
    planner.set_base_follow(None);
    let path = planned?;
    let planned: Vec<Vector3<f64>> = path
        .iter()
        .map(|q| {
            planner
                .projector()
                .chain()
                .forward(q)
                .map(|t| t.translation.vector)
        })
        .collect::<Result<_, _>>()
        .map_err(ManipulationError::from)?;

    let first_tangent = (planned[0] - hand.translation.vector)
        .try_normalize(1e-9)
        .unwrap_or(pull);
    let compliance = compliance_for(&(hand.rotation.inverse() * first_tangent), params);
    guard.set_compliance(compliance).await?;
    let w0 = tare.read(robot).await?;
    let f0 = w0.force;
    let mut record = StepRecord {
        hand_positions: vec![hand.translation.vector],
        handle_positions: vec![deflected(&hand, &f0, &compliance)],
        handle_orientations: vec![held_rotation(&palm, &w0.torque, &compliance)],
        forces: vec![f0],
        max_constraint_force: 0.0,
        mismatch: false,
        executed: 0,
    };
    let mut previous = hand.translation.vector;
    for (q, target) in path.iter().zip(&planned) {
        robot
            .arm
            .follow_trajectory(JointTrajectory {
                joint_names: names.clone(),
                points: vec![TrajectoryPoint {
                    positions: q.clone(),
                    time_from_start: params.waypoint_seconds,
                }],
            })
            .await?;
        let now = robot.frames.pose_of(frames::HAND_PALM, frames::ODOM)?;
        let w = tare.read(robot).await?;
        let f_palm = w.force;
        let f = now.rotation * f_palm;
        let t = (target - previous).try_normalize(1e-9).unwrap_or(pull);
        let across = (f - t * f.dot(&t)).norm();
        record.max_constraint_force = record.max_constraint_force.max(across);
        record.hand_positions.push(now.translation.vector);
        record
            .handle_positions
            .push(deflected(&now, &f_palm, &compliance));
        record
            .handle_orientations
            .push(held_rotation(&now, &w.torque, &compliance));
        record.forces.push(f_palm);
        record.executed += 1;
        previous = *target;
        if across > params.constraint_force_limit {
            record.mismatch = true;
            break;
        }
    }
    Ok(record)
}
