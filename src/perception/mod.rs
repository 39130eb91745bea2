//! Perception: organized point clouds, their filters, plane fitting and clustering, the ONNX
//! door/handle detector, and the grasp-pose estimation of thesis ch. 4 and Alg. 5.2.
//!
//! Everything here is pure functions over plain data (clouds, boxes, poses); only the
//! `pcd`, `boxes_file`, `model_card` and `detector` files touch the file system.

pub mod boxes_file;
pub mod cloud;
pub mod clustering;
pub mod detection;
pub mod detector;
pub mod error;
pub mod geometric_detector;
pub mod grasp;
pub mod kdtree;
pub mod knn_grid;
pub mod letterbox;
pub mod model_card;
pub mod nms;
pub mod organized_knn;
pub mod organized_roi;
pub mod outlier_removal;
pub mod pcd;
pub mod pipeline;
pub mod plane;
pub mod ransac_plane;
pub mod roi;
pub mod second_look;
pub mod synthetic;
pub mod voc_eval;
pub mod voxel_grid;
pub mod yolo_decode;

pub use cloud::OrganizedCloud;
pub use detection::{BoundingBox, Detection};
pub use detector::Detector;
pub use error::PerceptionError;
pub use pipeline::{estimate_grasps, FrameEstimate, PipelineParams};
