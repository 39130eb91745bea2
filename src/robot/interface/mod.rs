//! The hardware interface the skills talk to: async, cancellable traits for the base, the
//! whole-body arm, the gripper, the wrist force/torque sensor, the head RGB-D camera, frame
//! lookup and the robot's clock, bundled in a [`Robot`] handle. Units and frame names are
//! ROS's (metres, radians, seconds, newtons; `odom`, `base_footprint`, `hand_palm_link`, ...).
//!
//! Every command returns a future; dropping it before it resolves stops the motion, as
//! cancelling an action goal does on the real robot. Backends (the built-in simulator, ROS 2)
//! implement the traits; skills only ever see a [`Robot`].

pub mod cloud;
pub mod error;
pub mod frames;
pub mod guard;
pub mod handle;
pub mod recovery;
pub mod traits;
pub mod types;

pub use cloud::{CameraIntrinsics, OrganizedCloud};
pub use error::RobotError;
pub use guard::{make_safe, MotionGuard};
pub use handle::Robot;
pub use recovery::{with_recovery, Recovery};
pub use traits::{Arm, Base, Camera, Clock, ForceTorqueSensor, FrameLookup, Gripper, RobotFuture};
pub use types::{
    BaseVelocity, CameraFrame, Compliance, GripperState, JointState, JointTrajectory,
    TrajectoryPoint, Wrench,
};
