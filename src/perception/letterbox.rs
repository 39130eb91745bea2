//! Letterbox resizing, as YOLO exports expect: scale the image by
//! `r = min(W_in / w, H_in / h)` keeping its aspect, centre it on a `W_in × H_in` canvas of
//! grey (114), and remember `r` and the padding so boxes can be mapped back,
//! `x = (x' − pad_x) / r`.

use image::{imageops, Rgb, RgbImage};

/// How an image was placed on the network input.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Letterbox {
    /// Scale factor `r`.
    pub scale: f64,
    /// Left padding in input pixels.
    pub pad_x: f64,
    /// Top padding in input pixels.
    pub pad_y: f64,
}

impl Letterbox {
    /// The placement of a `width × height` image on a `in_w × in_h` input.
    pub fn fit(width: u32, height: u32, in_w: u32, in_h: u32) -> Self {
        let scale = (in_w as f64 / width.max(1) as f64).min(in_h as f64 / height.max(1) as f64);
        let (new_w, new_h) = scaled_size(width, height, scale);
        Self {
            scale,
            pad_x: ((in_w - new_w.min(in_w)) / 2) as f64,
            pad_y: ((in_h - new_h.min(in_h)) / 2) as f64,
        }
    }

    /// Maps a point of the network input back to the original image.
    pub fn to_original(&self, x: f64, y: f64) -> (f64, f64) {
        ((x - self.pad_x) / self.scale, (y - self.pad_y) / self.scale)
    }
}

fn scaled_size(width: u32, height: u32, scale: f64) -> (u32, u32) {
    (
        ((width as f64 * scale).round() as u32).max(1),
        ((height as f64 * scale).round() as u32).max(1),
    )
}

/// Letterboxes `image` to `in_w × in_h` and writes it to `tensor` as planar RGB (`NCHW`,
/// channel-major) normalised to `[0, 1]`. `tensor` is resized to `3·in_w·in_h`.
pub fn letterbox_into(image: &RgbImage, in_w: u32, in_h: u32, tensor: &mut Vec<f32>) -> Letterbox {
    let lb = Letterbox::fit(image.width(), image.height(), in_w, in_h);
    let (new_w, new_h) = scaled_size(image.width(), image.height(), lb.scale);
    let (new_w, new_h) = (new_w.min(in_w), new_h.min(in_h));
    let resized = if (new_w, new_h) == image.dimensions() {
        image.clone()
    } else {
        imageops::resize(image, new_w, new_h, imageops::FilterType::Triangle)
    };
    let plane = (in_w * in_h) as usize;
    tensor.clear();
    tensor.resize(3 * plane, 114.0 / 255.0);
    let (px, py) = (lb.pad_x as u32, lb.pad_y as u32);
    for (x, y, Rgb([r, g, b])) in resized.enumerate_pixels() {
        let i = ((y + py) * in_w + (x + px)) as usize;
        tensor[i] = *r as f32 / 255.0;
        tensor[plane + i] = *g as f32 / 255.0;
        tensor[2 * plane + i] = *b as f32 / 255.0;
    }
    lb
}
