//! Detector training labels from the simulator's per-pixel ground truth: one axis-aligned box
//! per visible door panel and per visible handle, with the detector's class (thesis 4.1.3:
//! door, handle, cabinet door, refrigerator door), written as YOLO text.

use super::scene::Label;
use super::world::DoorSpec;

/// Detector class index of a handle (the order of `perception::detection::DEFAULT_CLASSES`).
pub const HANDLE_CLASS_ID: usize = 1;

/// Fewest labelled pixels for a box to count as visible.
pub const MIN_BOX_PIXELS: usize = 12;

/// Panels at least this tall (m) on a carcass are refrigerator doors.
const FRIDGE_MIN_HEIGHT: f64 = 1.2;

/// The detector class of a door's panel: a carcass makes it a cabinet door (drawers too), or
/// a refrigerator door when at least 1.2 m tall; without one it is a room door.
pub fn panel_class(spec: &DoorSpec) -> usize {
    match &spec.body {
        None => 0,
        Some(_) if spec.panel.height >= FRIDGE_MIN_HEIGHT => 3,
        Some(_) => 2,
    }
}

/// A labelled box in pixel edges: `x1 ≤ u < x2`, `y1 ≤ v < y2`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct LabelBox {
    pub class_id: usize,
    /// Index of the door in the world file.
    pub door: usize,
    pub x1: u32,
    pub y1: u32,
    pub x2: u32,
    pub y2: u32,
}

impl LabelBox {
    /// The YOLO label line `class cx cy w h`, normalised by the image size.
    pub fn yolo_line(&self, width: u32, height: u32) -> String {
        let (w, h) = (width as f64, height as f64);
        format!(
            "{} {:.6} {:.6} {:.6} {:.6}",
            self.class_id,
            (self.x1 + self.x2) as f64 / 2.0 / w,
            (self.y1 + self.y2) as f64 / 2.0 / h,
            (self.x2 - self.x1) as f64 / w,
            (self.y2 - self.y1) as f64 / h,
        )
    }
}

#[derive(Clone, Copy)]
struct Extent {
    x1: u32,
    y1: u32,
    x2: u32,
    y2: u32,
    pixels: usize,
}

impl Extent {
    const EMPTY: Extent = Extent {
        x1: u32::MAX,
        y1: u32::MAX,
        x2: 0,
        y2: 0,
        pixels: 0,
    };

    fn add(&mut self, u: u32, v: u32) {
        self.x1 = self.x1.min(u);
        self.y1 = self.y1.min(v);
        self.x2 = self.x2.max(u + 1);
        self.y2 = self.y2.max(v + 1);
        self.pixels += 1;
    }

    fn union(&self, o: &Extent) -> Extent {
        Extent {
            x1: self.x1.min(o.x1),
            y1: self.y1.min(o.y1),
            x2: self.x2.max(o.x2),
            y2: self.y2.max(o.y2),
            pixels: self.pixels + o.pixels,
        }
    }
}

/// Boxes around the visible pixels of each door (panel and its handle together, since the
/// handle sits on the panel) and of each handle, for a `width × height` label image in row
/// order. `panel_classes[i]` is door `i`'s class ([`panel_class`]). Objects with fewer than
/// [`MIN_BOX_PIXELS`] visible pixels are left out. Doors first, then handles, by door index.
pub fn label_boxes(
    labels: &[Label],
    width: u32,
    height: u32,
    panel_classes: &[usize],
) -> Vec<LabelBox> {
    let n = panel_classes.len();
    let mut panels = vec![Extent::EMPTY; n];
    let mut handles = vec![Extent::EMPTY; n];
    if width == 0 || labels.len() != (width as usize) * (height as usize) {
        return Vec::new();
    }
    for (i, label) in labels.iter().enumerate() {
        let (u, v) = ((i % width as usize) as u32, (i / width as usize) as u32);
        match *label {
            Label::Panel(d) if (d as usize) < n => panels[d as usize].add(u, v),
            Label::Handle(d) if (d as usize) < n => handles[d as usize].add(u, v),
            _ => {}
        }
    }
    let boxed = |class_id: usize, door: usize, e: &Extent| {
        (e.pixels >= MIN_BOX_PIXELS).then_some(LabelBox {
            class_id,
            door,
            x1: e.x1,
            y1: e.y1,
            x2: e.x2,
            y2: e.y2,
        })
    };
    let doors = (0..n).filter_map(|d| {
        if panels[d].pixels < MIN_BOX_PIXELS {
            return None;
        }
        boxed(panel_classes[d], d, &panels[d].union(&handles[d]))
    });
    let handle_boxes = (0..n).filter_map(|d| boxed(HANDLE_CLASS_ID, d, &handles[d]));
    doors.chain(handle_boxes).collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    fn image(width: u32, height: u32, f: impl Fn(u32, u32) -> Label) -> Vec<Label> {
        (0..width * height)
            .map(|i| f(i % width, i / width))
            .collect()
    }

    #[test]
    fn boxes_cover_panel_and_handle_pixels() {
        // Door 0's panel in x 2..10, y 1..9 with its handle at x 10..14, y 4..7 (beyond the
        // panel's edge, as a protruding handle would look); door 1 hidden.
        let labels = image(20, 12, |u, v| {
            if (10..14).contains(&u) && (4..7).contains(&v) {
                Label::Handle(0)
            } else if (2..10).contains(&u) && (1..9).contains(&v) {
                Label::Panel(0)
            } else {
                Label::Wall
            }
        });
        let boxes = label_boxes(&labels, 20, 12, &[0, 2]);
        assert_eq!(boxes.len(), 2);
        assert_eq!(
            (
                boxes[0].class_id,
                boxes[0].x1,
                boxes[0].y1,
                boxes[0].x2,
                boxes[0].y2
            ),
            (0, 2, 1, 14, 9)
        );
        assert_eq!(
            (
                boxes[1].class_id,
                boxes[1].x1,
                boxes[1].y1,
                boxes[1].x2,
                boxes[1].y2
            ),
            (HANDLE_CLASS_ID, 10, 4, 14, 7)
        );
        assert_eq!(
            boxes[1].yolo_line(20, 12),
            "1 0.600000 0.458333 0.200000 0.250000"
        );
    }

    #[test]
    fn tiny_or_malformed_input_gives_no_boxes() {
        let labels = image(10, 10, |u, v| {
            if u < 2 && v < 2 {
                Label::Panel(0)
            } else {
                Label::None
            }
        });
        assert!(label_boxes(&labels, 10, 10, &[0]).is_empty());
        assert!(label_boxes(&labels, 10, 9, &[0]).is_empty());
        assert!(label_boxes(&[], 0, 0, &[0]).is_empty());
        // A panel index beyond the class list is ignored, not a panic.
        let stray = image(10, 10, |_, _| Label::Panel(5));
        assert!(label_boxes(&stray, 10, 10, &[0]).is_empty());
    }
}
