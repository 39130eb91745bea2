//! The HSR over ROS 2 (ros2-client on RustDDS: no ROS installation needed): the robot
//! backend, and the built-in simulator as a ROS 2 node speaking the same topics and actions.
//! The mission layer's `/jamb/run_tree` action is a front-end, in
//! [`crate::frontends::ros2_action`]. Names, max ages and timeouts come
//! from `config/hsr_ros2.yaml`.

pub mod action_call;
pub mod action_serve;
pub mod backend;
pub mod clock;
pub mod cloud_decode;
pub mod cloud_encode;
pub mod config;
pub mod context;
pub mod discovery;
pub mod latest;
pub mod msg;
pub mod qos;
pub mod requests;
pub mod sim_motion;
pub mod sim_node;
pub mod tf;

pub use backend::{Ros2Backend, Ros2Error};
pub use cloud_decode::{decode_cloud, CloudDecodeError, DecodedCloud};
pub use config::Ros2Config;
