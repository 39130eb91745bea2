//! A detected object: class, confidence and a box in the image's pixel coordinates. The
//! detector produces these, box files are parsed into them, and the grasp pipeline turns
//! them into 3-D doors and handles.

use serde::{Deserialize, Serialize};

use super::roi::PixelBox;

/// The classes of thesis 4.1.3, in the order of the DoorDetect dataset (`obj.names`).
pub const DEFAULT_CLASSES: [&str; 4] = ["door", "handle", "cabinet door", "refrigerator door"];

/// The class name that marks a handle; every other class is a kind of door.
pub const HANDLE_CLASS: &str = "handle";

/// An axis-aligned box `[x1, x2) × [y1, y2)` in pixels, origin at the top-left corner.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct BoundingBox {
    /// Left edge.
    pub x1: f64,
    /// Top edge.
    pub y1: f64,
    /// Right edge.
    pub x2: f64,
    /// Bottom edge.
    pub y2: f64,
}

impl BoundingBox {
    /// Box from its centre and size.
    pub fn from_center(cx: f64, cy: f64, w: f64, h: f64) -> Self {
        Self {
            x1: cx - w / 2.0,
            y1: cy - h / 2.0,
            x2: cx + w / 2.0,
            y2: cy + h / 2.0,
        }
    }

    /// Width (0 if inverted).
    pub fn width(&self) -> f64 {
        (self.x2 - self.x1).max(0.0)
    }

    /// Height (0 if inverted).
    pub fn height(&self) -> f64 {
        (self.y2 - self.y1).max(0.0)
    }

    /// Area.
    pub fn area(&self) -> f64 {
        self.width() * self.height()
    }

    /// Centre point.
    pub fn center(&self) -> (f64, f64) {
        ((self.x1 + self.x2) / 2.0, (self.y1 + self.y2) / 2.0)
    }

    /// Whether `(x, y)` lies inside.
    pub fn contains(&self, x: f64, y: f64) -> bool {
        x >= self.x1 && x <= self.x2 && y >= self.y1 && y <= self.y2
    }

    /// Intersection over union, `|A ∩ B| / |A ∪ B|` (0 when both are empty).
    pub fn iou(&self, other: &Self) -> f64 {
        let iw = (self.x2.min(other.x2) - self.x1.max(other.x1)).max(0.0);
        let ih = (self.y2.min(other.y2) - self.y1.max(other.y1)).max(0.0);
        let inter = iw * ih;
        let union = self.area() + other.area() - inter;
        if union > 0.0 {
            inter / union
        } else {
            0.0
        }
    }

    /// The box grown on every side by `fraction` of its size, at least `min_px` pixels.
    pub fn grown(&self, fraction: f64, min_px: f64) -> Self {
        let mx = (fraction * self.width()).max(min_px);
        let my = (fraction * self.height()).max(min_px);
        Self {
            x1: self.x1 - mx,
            y1: self.y1 - my,
            x2: self.x2 + mx,
            y2: self.y2 + my,
        }
    }

    /// The box clipped to a `width × height` image.
    pub fn clipped(&self, width: f64, height: f64) -> Self {
        Self {
            x1: self.x1.clamp(0.0, width),
            y1: self.y1.clamp(0.0, height),
            x2: self.x2.clamp(0.0, width),
            y2: self.y2.clamp(0.0, height),
        }
    }

    /// The pixels whose centres the box covers.
    pub fn pixels(&self) -> PixelBox {
        PixelBox::covering(self.x1, self.y1, self.x2, self.y2)
    }
}

/// One detection.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Detection {
    /// Class index in the model's class list.
    pub class_id: usize,
    /// Class name.
    pub class: String,
    /// Confidence in `[0, 1]`.
    pub score: f64,
    /// Box in pixels of the original image.
    #[serde(rename = "box")]
    pub bbox: BoundingBox,
}

impl Detection {
    /// Whether this is a handle (every other class is a door).
    pub fn is_handle(&self) -> bool {
        self.class == HANDLE_CLASS
    }
}
