//! The door detector a robot is configured with: a trained ONNX model, or the model-free
//! geometric detector. Both read one camera frame of the robot interface.

use image::RgbImage;
use nalgebra::Point3;

use crate::perception::geometric_detector::{detect_geometric, GeometricDetectorParams};
use crate::perception::{Detection, Detector, OrganizedCloud, PerceptionError};
use crate::robot::interface::CameraFrame;

/// Which detector finds doors and handles.
pub enum DoorDetector {
    /// A YOLO-style ONNX model with its model card.
    Onnx(Box<Detector>),
    /// Handles as protrusions from vertical planes; cannot tell door classes apart.
    Geometric(GeometricDetectorParams),
}

impl DoorDetector {
    /// `onnx` or `geometric`.
    pub fn name(&self) -> &'static str {
        match self {
            DoorDetector::Onnx(_) => "onnx",
            DoorDetector::Geometric(_) => "geometric",
        }
    }

    /// Whether door boxes carry a meaningful class (door, cabinet door, ...).
    pub fn knows_classes(&self) -> bool {
        matches!(self, DoorDetector::Onnx(_))
    }

    /// Boxes in `frame`'s pixels.
    pub fn detect(&self, frame: &CameraFrame) -> Result<Vec<Detection>, PerceptionError> {
        match self {
            DoorDetector::Onnx(detector) => detector.detect(&rgb_image(frame)?),
            DoorDetector::Geometric(params) => detect_geometric(&perception_cloud(frame)?, params),
        }
    }
}

/// The frame's colours as an image.
pub fn rgb_image(frame: &CameraFrame) -> Result<RgbImage, PerceptionError> {
    let c = &frame.cloud;
    let data: Vec<u8> = c.colours.iter().flatten().copied().collect();
    RgbImage::from_raw(c.width, c.height, data).ok_or_else(|| {
        PerceptionError::Shape(format!(
            "{}x{} image with {} colours",
            c.width,
            c.height,
            c.colours.len()
        ))
    })
}

/// The frame's cloud as the perception pipeline's organized cloud (same pixels, camera
/// pose as the sensor pose).
pub fn perception_cloud(frame: &CameraFrame) -> Result<OrganizedCloud, PerceptionError> {
    let c = &frame.cloud;
    let points = c
        .points
        .iter()
        .map(|p| Point3::new(p[0] as f64, p[1] as f64, p[2] as f64))
        .collect();
    OrganizedCloud::new(
        c.width as usize,
        c.height as usize,
        points,
        Some(c.colours.clone()),
        c.camera_pose,
    )
}
