//! Robot backends: implementations of the robot interface.

pub mod sim;
