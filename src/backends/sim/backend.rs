//! The simulator as a robot backend: implements every interface trait over the shared
//! world state. Commands set references in the state and then wait on the simulated clock;
//! a guard held by each command's future stops the motion when the future is dropped.

use std::sync::{Arc, Mutex};

use futures::FutureExt;
use nalgebra::{Isometry3, UnitQuaternion, Vector3};

use super::clock::{self, lock, Shared, WaitUntil};
use super::faults::{FrameFault, GoalFault};
use super::ground_truth::GroundTruth;
use super::render::{render, DepthNoise};
use super::robot_model::SimRobotModel;
use super::scene::build_scene;
use super::state::{
    hand_angle_for_width, hand_width, ArmMotion, Closing, Demonstration, SimState, HAND_CLOSED,
    HAND_OPEN,
};
use super::world::{WorldError, WorldSpec};
use crate::geometry::wrap_angle;
use crate::robot::interface::{
    frames, Arm, Base, BaseVelocity, Camera, CameraFrame, CameraIntrinsics, Clock, Compliance,
    ForceTorqueSensor, FrameLookup, Gripper, GripperState, JointState, JointTrajectory, Robot,
    RobotError, RobotFuture, Wrench,
};

/// How often a waiting command re-checks its condition (s of simulated time).
const POLL_PERIOD: f64 = 0.01;
/// Extra simulated time a motion may take beyond its nominal end before it times out (s).
const SETTLE_TIMEOUT: f64 = 5.0;

/// Why the simulator could not be built or a scenario request failed.
#[derive(Debug, thiserror::Error)]
pub enum SimError {
    #[error(transparent)]
    World(#[from] WorldError),
    #[error("robot model: {0}")]
    Model(String),
    #[error("no door named `{0}`")]
    UnknownDoor(String),
    #[error("invalid request: {0}")]
    Invalid(String),
}

/// The built-in door world as a robot. Give skills [`SimBackend::robot`]; keep the backend
/// itself (for [`SimBackend::ground_truth`] and demonstrations) in scoring and test code.
#[derive(Debug, Clone)]
pub struct SimBackend {
    shared: Shared,
    intrinsics: CameraIntrinsics,
    noise: DepthNoise,
}

impl SimBackend {
    /// A simulator of `world`.
    pub fn new(world: WorldSpec) -> Result<Self, SimError> {
        world.validate()?;
        let model = SimRobotModel::hsr().map_err(SimError::Model)?;
        let c = &world.camera;
        let intrinsics = CameraIntrinsics {
            width: c.width,
            height: c.height,
            fx: c.fx,
            fy: c.fy,
            cx: c.cx,
            cy: c.cy,
        };
        let noise = DepthNoise {
            sigma_at_1m: c.sigma_at_1m,
            outlier_rate: c.outlier_rate,
            min_incidence_cos: c.grazing_limit_deg.to_radians().cos(),
            min_range: c.min_range,
            max_range: c.max_range,
        };
        let state = SimState::new(world, model).map_err(SimError::Invalid)?;
        Ok(SimBackend {
            shared: Arc::new(Mutex::new(state)),
            intrinsics,
            noise,
        })
    }

    /// A simulator of the built-in default home (room door, cabinet, drawer, fridge).
    pub fn default_home() -> Result<Self, SimError> {
        Self::new(WorldSpec::default_world())
    }

    /// A simulator of a world file.
    pub fn from_file(path: impl AsRef<std::path::Path>) -> Result<Self, SimError> {
        Self::new(WorldSpec::from_file(path)?)
    }

    /// The robot handle skills receive; it exposes only the interface traits.
    pub fn robot(&self) -> Robot {
        Robot::from_backend(Arc::new(self.clone()))
    }

    /// Paces simulated time at wall-clock speed from now on (`jamb run --realtime`, for
    /// people watching the live view). Without it the simulator runs as fast as the code
    /// awaiting it allows; either way one seed gives one run. Needs a tokio runtime with
    /// its timer.
    pub fn pace_at_wall_speed(&self) {
        let mut s = lock(&self.shared);
        s.pace = Some(super::clock::Pace {
            wall_origin: std::time::Instant::now(),
            sim_origin_us: s.time_us,
        });
    }

    /// Ground truth for scoring and tests (true door states, handle poses, slips).
    pub fn ground_truth(&self) -> GroundTruth {
        GroundTruth::new(self.shared.clone(), self.intrinsics, self.noise)
    }

    /// Demonstration mode: a person moves `door` along its true motion to `to` (rad or m,
    /// clamped to its limit) over `seconds` of simulated time, starting now; the latch is
    /// released by them. The robot can watch with its camera meanwhile.
    pub fn start_demonstration(&self, door: &str, to: f64, seconds: f64) -> Result<(), SimError> {
        if !(to.is_finite() && seconds.is_finite() && seconds > 0.0) {
            return Err(SimError::Invalid(
                "demonstration needs a finite target and a positive duration".into(),
            ));
        }
        let mut s = lock(&self.shared);
        let i = s
            .doors
            .iter()
            .position(|d| d.name == door)
            .ok_or_else(|| SimError::UnknownDoor(door.to_owned()))?;
        if s.grasp.is_some_and(|g| g.door == i) {
            return Err(SimError::Invalid(format!("the robot holds `{door}`")));
        }
        let to = to.clamp(0.0, s.doors[i].limit);
        let start_us = s.time_us;
        s.demonstration = Some(Demonstration {
            door: i,
            from: s.door_states[i].position,
            to,
            start_us,
            end_us: start_us + (seconds * 1e6).round() as u64,
        });
        Ok(())
    }

    fn wait(&self, seconds: f64) -> WaitUntil {
        clock::sleep(&self.shared, seconds)
    }

    /// A goal the controller accepted and then dropped: nothing moves, and the wait for
    /// its end runs out after `seconds`.
    async fn dropped_goal(&self, what: &str, seconds: f64) -> RobotError {
        self.wait(seconds).await;
        RobotError::Timeout {
            what: what.to_owned(),
            seconds,
        }
    }

    /// Waits until `done` holds or `timeout` seconds pass, checking every [`POLL_PERIOD`].
    async fn wait_for(
        &self,
        what: &str,
        timeout: f64,
        mut done: impl FnMut(&mut SimState) -> Result<bool, RobotError>,
    ) -> Result<(), RobotError> {
        let start = lock(&self.shared).time();
        loop {
            {
                let mut s = lock(&self.shared);
                if done(&mut s)? {
                    return Ok(());
                }
                if s.time() - start > timeout {
                    return Err(RobotError::Timeout {
                        what: what.to_owned(),
                        seconds: timeout,
                    });
                }
            }
            self.wait(POLL_PERIOD).await;
        }
    }
}

/// Stops the variables' motion (holds them where they are) when dropped, unless disarmed.
struct HoldOnDrop {
    shared: Shared,
    variables: Vec<usize>,
    arm_motion: Option<u64>,
    armed: bool,
}

impl Drop for HoldOnDrop {
    fn drop(&mut self) {
        if !self.armed {
            return;
        }
        let mut s = lock(&self.shared);
        for &v in &self.variables {
            s.reference[v] = s.q[v];
        }
        if let Some(id) = self.arm_motion {
            if s.arm_motion.as_ref().is_some_and(|m| m.id == id) {
                s.arm_motion = None;
            }
        }
        if s.base_velocity.is_some() && self.variables.contains(&s.robot.base_variables[0]) {
            s.base_velocity = None;
        }
        if self.variables.contains(&s.robot.hand_motor_variable) {
            s.closing = None;
        }
    }
}

impl HoldOnDrop {
    fn new(shared: &Shared, variables: Vec<usize>, arm_motion: Option<u64>) -> Self {
        HoldOnDrop {
            shared: shared.clone(),
            variables,
            arm_motion,
            armed: true,
        }
    }
}

/// Fails every call while an injected disconnect lasts.
fn reachable(s: &mut SimState) -> Result<(), RobotError> {
    let time = s.time();
    if s.faults.disconnected(time) {
        return Err(RobotError::Disconnected("the robot does not answer".into()));
    }
    Ok(())
}

/// Draws whether a goal is refused or silently dropped.
fn admit_goal(s: &mut SimState, what: &str) -> Result<GoalFault, RobotError> {
    reachable(s)?;
    if !s.spec.faults.any() {
        return Ok(GoalFault::None);
    }
    let fault = s.faults.goal_fault();
    if fault == GoalFault::Rejected {
        return Err(RobotError::rejected(
            what,
            "the controller refused the goal",
        ));
    }
    Ok(fault)
}

/// Seconds a set of joints needs to reach its references at their velocity limits.
fn travel_time(s: &SimState, variables: &[usize]) -> f64 {
    variables
        .iter()
        .map(|&v| (s.reference[v] - s.q[v]).abs() / s.robot.velocity_limits[v])
        .fold(0.0, f64::max)
}

impl Clock for SimBackend {
    fn now(&self) -> f64 {
        lock(&self.shared).time()
    }

    fn sleep(&self, seconds: f64) -> RobotFuture<'_, ()> {
        let wait = self.wait(seconds);
        async move {
            wait.await;
            Ok(())
        }
        .boxed()
    }
}

impl Base for SimBackend {
    fn pose(&self) -> RobotFuture<'_, Isometry3<f64>> {
        let mut s = lock(&self.shared);
        let pose = reachable(&mut s).map(|()| s.link_poses[s.robot.base_link]);
        async move { pose }.boxed()
    }

    fn move_to(&self, goal: Isometry3<f64>) -> RobotFuture<'_, ()> {
        async move {
            let yaw = goal.rotation.euler_angles().2;
            if !goal.translation.vector.iter().all(|v| v.is_finite()) || !yaw.is_finite() {
                return Err(RobotError::rejected("base goal", "not finite"));
            }
            let fault = admit_goal(&mut lock(&self.shared), "base goal")?;
            if fault == GoalFault::Dropped {
                return Err(self.dropped_goal("base goal", SETTLE_TIMEOUT).await);
            }
            let (vars, timeout) = {
                let mut s = lock(&self.shared);
                let vars = s.robot.base_variables;
                let current = s.q[vars[2]];
                s.reference[vars[0]] = goal.translation.x;
                s.reference[vars[1]] = goal.translation.y;
                s.reference[vars[2]] = current + wrap_angle(yaw - current);
                s.base_velocity = None;
                (vars.to_vec(), travel_time(&s, &vars) * 2.0 + SETTLE_TIMEOUT)
            };
            let mut guard = HoldOnDrop::new(&self.shared, vars.clone(), None);
            let result = self
                .wait_for("base goal", timeout, |s| Ok(s.converged(&vars)))
                .await;
            guard.armed = result.is_err();
            result
        }
        .boxed()
    }

    fn drive(&self, velocity: BaseVelocity, seconds: f64) -> RobotFuture<'_, ()> {
        async move {
            velocity.check_command(seconds)?;
            let fault = admit_goal(&mut lock(&self.shared), "base velocity")?;
            if fault == GoalFault::Dropped {
                return Err(self
                    .dropped_goal("base velocity", seconds + SETTLE_TIMEOUT)
                    .await);
            }
            let vars = {
                let mut s = lock(&self.shared);
                let end = s.time_us + (seconds * 1e6).round() as u64;
                s.base_velocity = Some((velocity, end));
                s.robot.base_variables.to_vec()
            };
            let guard = HoldOnDrop::new(&self.shared, vars, None);
            self.wait(seconds).await;
            drop(guard);
            Ok(())
        }
        .boxed()
    }

    fn stop(&self) -> RobotFuture<'_, ()> {
        let mut s = lock(&self.shared);
        let result = reachable(&mut s);
        if result.is_ok() {
            s.base_velocity = None;
            for v in s.robot.base_variables {
                s.reference[v] = s.q[v];
            }
        }
        async move { result }.boxed()
    }
}

impl Arm for SimBackend {
    fn joint_state(&self) -> RobotFuture<'_, JointState> {
        let mut s = lock(&self.shared);
        let state = reachable(&mut s).map(|()| {
            let now = s.time();
            let now_us = s.time_us;
            let (stamp, positions, velocities) = match s.faults.late_joints(now_us) {
                Some(late) => late,
                None => (now, s.q.clone(), s.qdot.clone()),
            };
            JointState {
                stamp,
                names: s
                    .robot
                    .model
                    .variables
                    .iter()
                    .map(|v| v.name.clone())
                    .collect(),
                positions,
                velocities,
            }
        });
        async move { state }.boxed()
    }

    fn follow_trajectory(&self, trajectory: JointTrajectory) -> RobotFuture<'_, ()> {
        async move {
            trajectory
                .validate()
                .map_err(|reason| RobotError::rejected("trajectory", reason))?;
            let fault = admit_goal(&mut lock(&self.shared), "trajectory")?;
            if fault == GoalFault::Dropped {
                let seconds = trajectory.points.last().map_or(0.0, |p| p.time_from_start);
                return Err(self
                    .dropped_goal("trajectory", seconds + SETTLE_TIMEOUT)
                    .await);
            }
            let (id, variables, end, holding) = {
                let mut s = lock(&self.shared);
                let mut variables = Vec::with_capacity(trajectory.joint_names.len());
                for name in &trajectory.joint_names {
                    let v = s
                        .robot
                        .model
                        .variable_id(name)
                        .map_err(|_| RobotError::UnknownJoint(name.clone()))?;
                    if v == s.robot.hand_motor_variable {
                        return Err(RobotError::rejected(
                            "trajectory",
                            "the hand motor is driven by the gripper",
                        ));
                    }
                    variables.push(v);
                }
                for (i, p) in trajectory.points.iter().enumerate() {
                    for (&v, &x) in variables.iter().zip(&p.positions) {
                        let var = &s.robot.model.variables[v];
                        if !var.continuous && (x < var.lower - 1e-9 || x > var.upper + 1e-9) {
                            return Err(RobotError::rejected(
                                "trajectory",
                                format!(
                                    "point {i}: `{}` = {x} is outside [{}, {}]",
                                    var.name, var.lower, var.upper
                                ),
                            ));
                        }
                    }
                }
                let mut points =
                    vec![(0u64, variables.iter().map(|&v| s.q[v]).collect::<Vec<_>>())];
                for p in &trajectory.points {
                    let t = (p.time_from_start * 1e6).round() as u64;
                    if t == 0 {
                        points[0].1 = p.positions.clone();
                    } else {
                        points.push((t, p.positions.clone()));
                    }
                }
                let id = s.next_id();
                let motion = ArmMotion {
                    id,
                    variables: variables.clone(),
                    points,
                    start_us: s.time_us,
                    started_holding: s.grasp.is_some(),
                };
                let end = motion.end_us() as f64 * 1e-6;
                let holding = motion.started_holding;
                if !holding && s.faults.spec.contact.is_some() {
                    let heading = hand_travel(&s, &motion);
                    let now = s.time_us;
                    s.faults.arm_motion_starts(now, heading);
                }
                s.base_velocity = None;
                s.arm_motion = Some(motion);
                (id, variables, end, holding)
            };
            let mut guard = HoldOnDrop::new(&self.shared, variables.clone(), Some(id));
            let timeout = end - self.now() + SETTLE_TIMEOUT;
            let result = self
                .wait_for("trajectory", timeout, |s| {
                    if s.arm_motion.as_ref().is_none_or(|m| m.id != id) {
                        return Err(RobotError::rejected(
                            "trajectory",
                            "preempted by another command",
                        ));
                    }
                    if holding && s.grasp.is_none() {
                        let reason = s
                            .slips
                            .last()
                            .map_or("handle released".to_owned(), |e| e.reason.clone());
                        return Err(RobotError::GraspLost(reason));
                    }
                    Ok(s.time() >= end && s.converged(&variables))
                })
                .await;
            match &result {
                Ok(()) => {
                    guard.armed = false;
                    let mut s = lock(&self.shared);
                    if s.arm_motion.as_ref().is_some_and(|m| m.id == id) {
                        s.arm_motion = None;
                    }
                }
                Err(RobotError::Rejected { .. }) => guard.armed = false,
                Err(_) => {}
            }
            result
        }
        .boxed()
    }

    fn stop(&self) -> RobotFuture<'_, ()> {
        let mut s = lock(&self.shared);
        let result = reachable(&mut s);
        if result.is_ok() {
            s.arm_motion = None;
            s.base_velocity = None;
            let hand = s.robot.hand_motor_variable;
            for v in 0..s.q.len() {
                if v != hand {
                    s.reference[v] = s.q[v];
                }
            }
        }
        async move { result }.boxed()
    }

    fn set_compliance(&self, compliance: Option<Compliance>) -> RobotFuture<'_, ()> {
        let result = match compliance.map(|c| c.validate()) {
            Some(Err(reason)) => Err(RobotError::rejected("compliance", reason)),
            _ => {
                let mut s = lock(&self.shared);
                reachable(&mut s).map(|()| {
                    if compliance.is_none() && s.compliance.is_some() {
                        s.hold_true_hand();
                    }
                    s.compliance = compliance;
                })
            }
        };
        async move { result }.boxed()
    }
}

impl Gripper for SimBackend {
    fn open(&self) -> RobotFuture<'_, ()> {
        async move {
            let fault = admit_goal(&mut lock(&self.shared), "gripper open")?;
            if fault == GoalFault::Dropped {
                return Err(self.dropped_goal("gripper open", SETTLE_TIMEOUT).await);
            }
            let v = {
                let mut s = lock(&self.shared);
                s.release_grasp();
                s.closing = None;
                let v = s.robot.hand_motor_variable;
                s.reference[v] = HAND_OPEN;
                v
            };
            let mut guard = HoldOnDrop::new(&self.shared, vec![v], None);
            let result = self
                .wait_for("gripper open", SETTLE_TIMEOUT, |s| Ok(s.converged(&[v])))
                .await;
            guard.armed = result.is_err();
            result
        }
        .boxed()
    }

    fn grasp(&self, force: f64) -> RobotFuture<'_, bool> {
        async move {
            if !(force.is_finite() && force > 0.0) {
                return Err(RobotError::rejected("grasp", "force must be positive"));
            }
            let fault = admit_goal(&mut lock(&self.shared), "grasp")?;
            if fault == GoalFault::Dropped {
                return Err(self.dropped_goal("grasp", SETTLE_TIMEOUT).await);
            }
            let v = {
                let mut s = lock(&self.shared);
                s.release_grasp();
                let door = s.handle_in_reach();
                let v = s.robot.hand_motor_variable;
                s.reference[v] = match door {
                    Some(d) => hand_angle_for_width(2.0 * s.doors[d].grip_radius).max(HAND_CLOSED),
                    None => HAND_CLOSED,
                };
                s.closing = Some(Closing { door, force });
                v
            };
            let mut guard = HoldOnDrop::new(&self.shared, vec![v], None);
            let result = self
                .wait_for("grasp", SETTLE_TIMEOUT, |s| {
                    Ok(s.closing.is_none() && s.converged(&[v]))
                })
                .await;
            guard.armed = result.is_err();
            result?;
            Ok(lock(&self.shared).grasp.is_some())
        }
        .boxed()
    }

    fn state(&self) -> RobotFuture<'_, GripperState> {
        let mut s = lock(&self.shared);
        let state = reachable(&mut s).map(|()| GripperState {
            width: hand_width(s.q[s.robot.hand_motor_variable]),
            holding: s.grasp.is_some(),
        });
        async move { state }.boxed()
    }
}

impl ForceTorqueSensor for SimBackend {
    fn wrench(&self) -> RobotFuture<'_, Wrench> {
        let mut s = lock(&self.shared);
        let w = reachable(&mut s).map(|()| s.read_wrist());
        async move { w }.boxed()
    }
}

impl Camera for SimBackend {
    fn intrinsics(&self) -> CameraIntrinsics {
        self.intrinsics
    }

    fn capture(&self) -> RobotFuture<'_, CameraFrame> {
        let k = self.intrinsics;
        let prepared = {
            let mut s = lock(&self.shared);
            reachable(&mut s).map(|()| {
                let fault = if s.spec.faults.any() {
                    s.faults.frame_fault(k.width as usize, k.height as usize)
                } else {
                    FrameFault::None
                };
                if let FrameFault::Dropped(wait) = fault {
                    return Err(wait);
                }
                s.frames_rendered += 1;
                let seed = s.spec.seed ^ s.frames_rendered.wrapping_mul(0x9E37_79B9_7F4A_7C15);
                Ok((build_scene(&s), s.camera_pose(), seed, s.time(), fault))
            })
        };
        let rendered = match prepared {
            Ok(Ok((scene, pose, seed, stamp, fault))) => Ok((
                render(&scene, &k, &pose, &self.noise, seed).cloud,
                stamp,
                fault,
            )),
            Ok(Err(wait)) => Err(Some(wait)),
            Err(e) => return async move { Err(e) }.boxed(),
        };
        async move {
            let (mut cloud, stamp, fault) = match rendered {
                Ok(r) => r,
                Err(wait) => {
                    self.wait(wait.unwrap_or(0.0)).await;
                    return Err(RobotError::SensorUnavailable {
                        sensor: "head camera".into(),
                        reason: format!("no frame within {:.2} s", wait.unwrap_or(0.0)),
                    });
                }
            };
            match fault {
                FrameFault::Late(delay) => self.wait(delay).await,
                FrameFault::Blank(rect) => cloud = super::faults::blank(cloud, rect),
                _ => {}
            }
            Ok(CameraFrame {
                stamp,
                frame_id: frames::HEAD_RGBD_SENSOR_RGB.to_owned(),
                cloud,
            })
        }
        .boxed()
    }

    fn point_head(&self, pan: f64, tilt: f64) -> RobotFuture<'_, ()> {
        async move {
            let fault = admit_goal(&mut lock(&self.shared), "head")?;
            if fault == GoalFault::Dropped {
                return Err(self.dropped_goal("head", SETTLE_TIMEOUT).await);
            }
            let vars = {
                let mut s = lock(&self.shared);
                let vars = s.robot.head_variables;
                for (&v, x) in vars.iter().zip([pan, tilt]) {
                    let var = &s.robot.model.variables[v];
                    if !x.is_finite() || x < var.lower || x > var.upper {
                        return Err(RobotError::rejected(
                            "head",
                            format!(
                                "`{}` = {x} is outside [{}, {}]",
                                var.name, var.lower, var.upper
                            ),
                        ));
                    }
                }
                s.reference[vars[0]] = pan;
                s.reference[vars[1]] = tilt;
                vars.to_vec()
            };
            let mut guard = HoldOnDrop::new(&self.shared, vars.clone(), None);
            let result = self
                .wait_for("head", SETTLE_TIMEOUT, |s| Ok(s.converged(&vars)))
                .await;
            guard.armed = result.is_err();
            result
        }
        .boxed()
    }
}

impl FrameLookup for SimBackend {
    fn pose_of(&self, frame: &str, reference: &str) -> Result<Isometry3<f64>, RobotError> {
        let s = lock(&self.shared);
        let f = s
            .robot
            .link_for_frame(frame)
            .ok_or_else(|| RobotError::UnknownFrame(frame.to_owned()))?;
        let r = s
            .robot
            .link_for_frame(reference)
            .ok_or_else(|| RobotError::UnknownFrame(reference.to_owned()))?;
        Ok(s.link_poses[r].inverse() * s.link_poses[f])
    }
}

/// Where a motion takes the hand from where it is now (`odom`), by forward kinematics of
/// its last waypoint.
fn hand_travel(s: &SimState, motion: &ArmMotion) -> Vector3<f64> {
    let Some((_, last)) = motion.points.last() else {
        return Vector3::zeros();
    };
    let mut q = s.q.clone();
    for (&v, &x) in motion.variables.iter().zip(last) {
        q[v] = x;
    }
    let mut poses = s.link_poses.clone();
    if crate::robot::kinematics::forward_kinematics_into(&s.robot.model, &q, &mut poses).is_err() {
        return Vector3::zeros();
    }
    poses[s.robot.hand_link].translation.vector - s.hand_pose().translation.vector
}

/// A planar pose `(x, y, yaw)` as an isometry (handy for base goals).
pub fn planar_pose(x: f64, y: f64, yaw: f64) -> Isometry3<f64> {
    Isometry3::from_parts(
        nalgebra::Translation3::new(x, y, 0.0),
        UnitQuaternion::from_axis_angle(&Vector3::z_axis(), yaw),
    )
}
