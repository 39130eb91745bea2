//! The async, cancellable traits a backend implements. Futures are boxed so the traits are
//! object-safe and a [`super::Robot`] can hold any backend; dropping a command's future before
//! it resolves stops that motion.

use futures::future::BoxFuture;
use nalgebra::Isometry3;

use super::{
    BaseVelocity, CameraFrame, CameraIntrinsics, Compliance, GripperState, JointState,
    JointTrajectory, RobotError, Wrench,
};

/// The future every interface call returns.
pub type RobotFuture<'a, T> = BoxFuture<'a, Result<T, RobotError>>;

/// The robot's notion of time (simulated time in the simulator, wall time on hardware).
/// Skills wait on it rather than on the wall clock so simulated runs go faster than real time.
pub trait Clock: Send + Sync {
    /// Seconds since the backend started.
    fn now(&self) -> f64;
    /// Resolves once `seconds` of robot time have passed.
    fn sleep(&self, seconds: f64) -> RobotFuture<'_, ()>;
}

/// The omnidirectional base.
pub trait Base: Send + Sync {
    /// `base_footprint` in `odom`.
    fn pose(&self) -> RobotFuture<'_, Isometry3<f64>>;
    /// Drives to a planar goal (`base_footprint` in `odom`; only x, y and yaw are used).
    fn move_to(&self, goal: Isometry3<f64>) -> RobotFuture<'_, ()>;
    /// Drives at a velocity in `base_footprint` for `seconds`, then stops.
    fn drive(&self, velocity: BaseVelocity, seconds: f64) -> RobotFuture<'_, ()>;
    /// Stops the base where it is: any goal or velocity command ends.
    fn stop(&self) -> RobotFuture<'_, ()>;
}

/// The whole-body arm (arm joints and, optionally, the base joints).
pub trait Arm: Send + Sync {
    /// Positions and velocities of every joint.
    fn joint_state(&self) -> RobotFuture<'_, JointState>;
    /// Follows a joint trajectory; resolves when its last point is reached. Fails with
    /// [`RobotError::GraspLost`] (and stops) if a held object slips during the motion, and
    /// with [`RobotError::Rejected`] if a newer command preempts it.
    fn follow_trajectory(&self, trajectory: JointTrajectory) -> RobotFuture<'_, ()>;
    /// Stops at the current position.
    fn stop(&self) -> RobotFuture<'_, ()>;
    /// Switches the hand to impedance control with the given stiffness (`Some`), or back to
    /// stiff position control (`None`).
    fn set_compliance(&self, compliance: Option<Compliance>) -> RobotFuture<'_, ()>;
}

/// The parallel gripper.
pub trait Gripper: Send + Sync {
    /// Opens fully.
    fn open(&self) -> RobotFuture<'_, ()>;
    /// Closes with `force` newtons; resolves with whether an object is held.
    fn grasp(&self, force: f64) -> RobotFuture<'_, bool>;
    /// Opening and whether an object is held.
    fn state(&self) -> RobotFuture<'_, GripperState>;
}

/// The wrist force/torque sensor.
pub trait ForceTorqueSensor: Send + Sync {
    /// The wrench the environment applies to the hand, in `wrist_ft_sensor_frame`.
    fn wrench(&self) -> RobotFuture<'_, Wrench>;
}

/// The head RGB-D camera and the pan/tilt unit that points it.
pub trait Camera: Send + Sync {
    /// The camera's intrinsics.
    fn intrinsics(&self) -> CameraIntrinsics;
    /// Captures one frame (organized cloud with aligned colours and the camera pose).
    fn capture(&self) -> RobotFuture<'_, CameraFrame>;
    /// Points the head (rad); resolves when the joints arrive.
    fn point_head(&self, pan: f64, tilt: f64) -> RobotFuture<'_, ()>;
}

/// TF-like lookup of frames at the current state.
pub trait FrameLookup: Send + Sync {
    /// The pose of `frame` expressed in `reference` (`T_reference_frame`).
    fn pose_of(&self, frame: &str, reference: &str) -> Result<Isometry3<f64>, RobotError>;
}
