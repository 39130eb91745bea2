//! The mission layer's `/jamb/run_tree` ROS 2 action (`jamb_interfaces/action/RunTree`):
//! the server `jamb serve` offers, and the client `jamb call` uses.

pub mod client;
pub mod server;
