//! A second, closer look at each detected door for its handles. Handles are small: in a
//! whole frame letterboxed to the network's input a handle may be a few pixels tall. Cropping
//! the frame around a door and running the detector on the crop enlarges the handle by the
//! crop's zoom; the handles found there are mapped back into the frame and merged with the
//! first look's by non-maximum suppression. Doors come from the first look only.

use image::RgbImage;
use serde::Deserialize;

use super::detection::{BoundingBox, Detection};
use super::error::Result;
use super::nms::non_max_suppression;

/// When and how closely to look again.
#[derive(Debug, Clone, Copy, PartialEq, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SecondLookParams {
    /// Most doors looked at again, highest score first (each costs one more inference).
    #[serde(default = "default_max_doors")]
    pub max_doors: usize,
    /// Least score of a door worth a second look.
    #[serde(default = "default_min_door_score")]
    pub min_door_score: f64,
    /// The crop is the door's box grown by this fraction of its size on every side, so a
    /// handle on the box's edge is whole in the crop.
    #[serde(default = "default_grow")]
    pub grow: f64,
    /// Least enlargement of the crop over the first look; a door that fills the frame gains
    /// nothing from a second look.
    #[serde(default = "default_min_zoom")]
    pub min_zoom: f64,
}

fn default_max_doors() -> usize {
    2
}
fn default_min_door_score() -> f64 {
    0.3
}
fn default_grow() -> f64 {
    0.15
}
fn default_min_zoom() -> f64 {
    1.4
}

impl Default for SecondLookParams {
    fn default() -> Self {
        Self {
            max_doors: default_max_doors(),
            min_door_score: default_min_door_score(),
            grow: default_grow(),
            min_zoom: default_min_zoom(),
        }
    }
}

/// The crops worth a second look: `(x, y, width, height)` in `image`'s pixels, for the
/// highest-scored doors of `first` whose crop the network would see at least
/// `min_zoom` times larger than it saw the whole frame (`input` is the network's input size).
pub fn crops_to_look_at(
    first: &[Detection],
    image_size: (u32, u32),
    input: (u32, u32),
    params: &SecondLookParams,
) -> Vec<(u32, u32, u32, u32)> {
    let (w, h) = (image_size.0 as f64, image_size.1 as f64);
    let (in_w, in_h) = (input.0 as f64, input.1 as f64);
    let frame_scale = (in_w / w).min(in_h / h);
    let mut doors: Vec<&Detection> = first
        .iter()
        .filter(|d| !d.is_handle() && d.score >= params.min_door_score)
        .collect();
    doors.sort_by(|a, b| b.score.total_cmp(&a.score));
    let mut crops = Vec::new();
    for door in doors.into_iter().take(params.max_doors) {
        let c = door.bbox.grown(params.grow, 4.0).clipped(w, h);
        let (x0, y0) = (c.x1.floor(), c.y1.floor());
        let (cw, ch) = (c.x2.ceil() - x0, c.y2.ceil() - y0);
        if cw < 8.0 || ch < 8.0 {
            continue;
        }
        let crop_scale = (in_w / cw).min(in_h / ch);
        if crop_scale < params.min_zoom * frame_scale {
            continue;
        }
        crops.push((x0 as u32, y0 as u32, cw as u32, ch as u32));
    }
    crops
}

/// The handles `detect` finds in each crop, in `image`'s pixels, merged with `first` by
/// per-class NMS at `iou_threshold`, at most `max_keep`.
pub fn look_again(
    image: &RgbImage,
    first: Vec<Detection>,
    crops: &[(u32, u32, u32, u32)],
    iou_threshold: f64,
    max_keep: usize,
    mut detect: impl FnMut(&RgbImage) -> Result<Vec<Detection>>,
) -> Result<Vec<Detection>> {
    if crops.is_empty() {
        return Ok(first);
    }
    let mut all = first;
    for &(x, y, cw, ch) in crops {
        let crop = image::imageops::crop_imm(image, x, y, cw, ch).to_image();
        for mut d in detect(&crop)? {
            if !d.is_handle() {
                continue;
            }
            d.bbox = BoundingBox {
                x1: d.bbox.x1 + x as f64,
                y1: d.bbox.y1 + y as f64,
                x2: d.bbox.x2 + x as f64,
                y2: d.bbox.y2 + y as f64,
            };
            all.push(d);
        }
    }
    Ok(non_max_suppression(all, iou_threshold, max_keep))
}

#[cfg(test)]
mod tests {
    use super::*;

    fn det(class: &str, score: f64, x1: f64, y1: f64, x2: f64, y2: f64) -> Detection {
        Detection {
            class_id: usize::from(class == "handle"),
            class: class.into(),
            score,
            bbox: BoundingBox { x1, y1, x2, y2 },
        }
    }

    #[test]
    fn small_doors_are_looked_at_and_frame_filling_ones_are_not() {
        let first = vec![
            det("door", 0.9, 0.0, 0.0, 640.0, 480.0),
            det("door", 0.8, 100.0, 100.0, 200.0, 300.0),
            det("door", 0.1, 300.0, 100.0, 400.0, 300.0),
            det("handle", 0.9, 110.0, 200.0, 120.0, 210.0),
        ];
        let crops = crops_to_look_at(&first, (640, 480), (416, 416), &Default::default());
        assert_eq!(crops.len(), 1, "{crops:?}");
        let (x, y, w, h) = crops[0];
        assert!(
            x < 100 && y < 100 && x + w > 200 && y + h > 300,
            "{crops:?}"
        );
        assert!(x + w <= 640 && y + h <= 480);
    }

    #[test]
    fn handles_found_in_a_crop_come_back_in_frame_pixels_and_merge() {
        let image = RgbImage::new(640, 480);
        let first = vec![
            det("door", 0.9, 100.0, 100.0, 200.0, 300.0),
            det("handle", 0.4, 170.0, 190.0, 180.0, 200.0),
        ];
        let crops = vec![(90, 80, 120, 240)];
        let merged = look_again(&image, first, &crops, 0.45, 300, |crop| {
            assert_eq!((crop.width(), crop.height()), (120, 240));
            Ok(vec![
                // The same handle, seen better, and a door the crop also sees (ignored).
                det("handle", 0.8, 80.0, 110.0, 90.0, 120.0),
                det("door", 0.9, 0.0, 0.0, 120.0, 240.0),
            ])
        })
        .unwrap();
        let handles: Vec<_> = merged.iter().filter(|d| d.is_handle()).collect();
        assert_eq!(handles.len(), 1, "{merged:?}");
        assert_eq!(handles[0].score, 0.8);
        assert_eq!(handles[0].bbox.x1, 170.0);
        assert_eq!(handles[0].bbox.y1, 190.0);
        assert_eq!(merged.iter().filter(|d| !d.is_handle()).count(), 1);
    }
}
