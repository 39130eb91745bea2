//! Writes a camera frame for people to look at: the RGB image as PNG, the cloud as a binary
//! PCL `.pcd` (fields x y z rgb, organized, viewpoint = camera pose) and the camera as JSON.

use std::io::Write;
use std::path::Path;

use crate::robot::interface::{frames, CameraFrame};

/// Writes the frame's colours as an 8-bit RGB PNG.
pub fn write_png(frame: &CameraFrame, path: &Path) -> anyhow::Result<()> {
    let c = &frame.cloud;
    let file = std::io::BufWriter::new(std::fs::File::create(path)?);
    let mut encoder = png::Encoder::new(file, c.width() as u32, c.height() as u32);
    encoder.set_color(png::ColorType::Rgb);
    encoder.set_depth(png::BitDepth::Eight);
    let mut writer = encoder.write_header()?;
    let data: Vec<u8> = c
        .colours()
        .unwrap_or_default()
        .iter()
        .flatten()
        .copied()
        .collect();
    writer.write_image_data(&data)?;
    Ok(())
}

/// Writes the depth as an 8-bit grey PNG scaled to the frame's own depth range (near bright,
/// far dark, no return black).
pub fn write_depth_png(frame: &CameraFrame, path: &Path) -> anyhow::Result<()> {
    let c = &frame.cloud;
    let finite = || c.points().iter().map(|p| p[2]).filter(|z| z.is_finite());
    let near = finite().fold(f32::INFINITY, f32::min);
    let far = finite().fold(0.0f32, f32::max);
    let span = (far - near).max(1e-3);
    let file = std::io::BufWriter::new(std::fs::File::create(path)?);
    let mut encoder = png::Encoder::new(file, c.width() as u32, c.height() as u32);
    encoder.set_color(png::ColorType::Grayscale);
    encoder.set_depth(png::BitDepth::Eight);
    let mut writer = encoder.write_header()?;
    let data: Vec<u8> = c
        .points()
        .iter()
        .map(|p| {
            if p[2].is_finite() {
                (255.0 * (1.0 - ((p[2] - near) / span).clamp(0.0, 1.0)) + 0.5).max(1.0) as u8
            } else {
                0
            }
        })
        .collect();
    writer.write_image_data(&data)?;
    Ok(())
}

/// Writes the organized cloud as binary PCD v0.7 (points in the optical frame).
pub fn write_pcd(frame: &CameraFrame, path: &Path) -> anyhow::Result<()> {
    let c = &frame.cloud;
    let t = c.sensor_pose.translation.vector;
    let q = c.sensor_pose.rotation;
    let mut out = std::io::BufWriter::new(std::fs::File::create(path)?);
    write!(
        out,
        "# .PCD v0.7 - Point Cloud Data file format\nVERSION 0.7\nFIELDS x y z rgb\nSIZE 4 4 4 4\n\
         TYPE F F F F\nCOUNT 1 1 1 1\nWIDTH {}\nHEIGHT {}\nVIEWPOINT {} {} {} {} {} {} {}\n\
         POINTS {}\nDATA binary\n",
        c.width(),
        c.height(),
        t.x,
        t.y,
        t.z,
        q.w,
        q.i,
        q.j,
        q.k,
        c.len()
    )?;
    for (i, p) in c.points().iter().enumerate() {
        let col = c.colours().map_or([0; 3], |cs| cs[i]);
        let rgb = ((col[0] as u32) << 16) | ((col[1] as u32) << 8) | col[2] as u32;
        for v in p {
            out.write_all(&v.to_le_bytes())?;
        }
        out.write_all(&f32::from_bits(rgb).to_le_bytes())?;
    }
    out.flush()?;
    Ok(())
}

/// Writes the camera's intrinsics, pose and frame metadata as JSON.
pub fn write_camera_json(frame: &CameraFrame, world: &str, path: &Path) -> anyhow::Result<()> {
    let c = &frame.cloud;
    let t = c.sensor_pose.translation.vector;
    let q = c.sensor_pose.rotation;
    let m = c.sensor_pose.to_homogeneous();
    let rows: Vec<Vec<f64>> = (0..4)
        .map(|r| (0..4).map(|k| m[(r, k)]).collect())
        .collect();
    let json = serde_json::json!({
        "world": world,
        "stamp": frame.stamp,
        "frame_id": frame.frame_id,
        "parent_frame": frames::ODOM,
        "intrinsics": c.intrinsics(),
        "pose": {
            "translation": [t.x, t.y, t.z],
            "quaternion_xyzw": [q.i, q.j, q.k, q.w],
            "matrix_row_major": rows,
        },
        "valid_points": c.finite_count(),
    });
    std::fs::write(path, serde_json::to_string_pretty(&json)? + "\n")?;
    Ok(())
}
