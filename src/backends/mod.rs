//! Robot backends: implementations of the robot interface.

pub mod ros2;
pub mod sim;
