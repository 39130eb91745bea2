//! Every integration test in one binary: one link of the whole crate instead
//! of one per file keeps `cargo test` fast on small machines.

mod sim_support;

mod http_api;
mod import_xml;
mod learning_articulation_data;
mod learning_cli;
mod learning_synthetic;
mod manipulation_cbirrt;
mod manipulation_collision;
mod manipulation_opening;
mod manipulation_opening_obstacles;
mod manipulation_projection;
mod manipulation_unlatch;
mod mission_sim;
mod perception_cli;
mod perception_detector;
mod perception_filters;
mod perception_grasp;
mod perception_pcd;
mod perception_voc;
mod robot_cli;
mod robot_collision;
mod robot_fk_reference;
mod robot_ik;
mod robot_jacobian;
mod robot_urdf_loader;
mod scenarios;
mod schema;
mod semantic_map_cli;
mod semantic_map_crash;
mod semantic_map_store;
mod sim_camera;
mod sim_cli;
mod sim_demonstration;
mod sim_determinism;
mod sim_door_opening;
mod sim_grasp;
mod sim_latch;
mod sim_trajectory;
mod sim_world;
mod sim_wrist;
mod skills_manifests;
mod trees;
mod visual;
