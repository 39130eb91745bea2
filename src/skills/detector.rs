//! The door detector a robot is configured with: a trained ONNX model, or the model-free
//! geometric detector. Both read one camera frame of the robot interface as it is.

use image::RgbImage;

use crate::perception::cloud::colour_image;
use crate::perception::geometric_detector::{detect_geometric, GeometricDetectorParams};
use crate::perception::{Detection, Detector, PerceptionError};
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
            DoorDetector::Geometric(params) => detect_geometric(&frame.cloud, params),
        }
    }
}

/// The frame's colours as an image.
pub fn rgb_image(frame: &CameraFrame) -> Result<RgbImage, PerceptionError> {
    colour_image(&frame.cloud)
        .ok_or_else(|| PerceptionError::Shape("the camera frame has no colours".into()))
}
