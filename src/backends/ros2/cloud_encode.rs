//! Encoding an organized cloud as `sensor_msgs/PointCloud2` the way RGB-D drivers publish
//! it: `x y z` FLOAT32 and a packed `rgb` FLOAT32 (0x00RRGGBB bits), 16 bytes a point,
//! little-endian, NaN for no return.

use super::msg::sensor::{PointCloud2, PointField};
use super::msg::std_msgs::Header;

/// The PointCloud2 of `points`/`colours` (row-major, `width × height`, same lengths).
pub fn encode_cloud(
    header: Header,
    width: u32,
    height: u32,
    points: &[[f32; 3]],
    colours: &[[u8; 3]],
) -> PointCloud2 {
    let field = |name: &str, offset| PointField {
        name: name.into(),
        offset,
        datatype: PointField::FLOAT32,
        count: 1,
    };
    let mut data = Vec::with_capacity(points.len() * 16);
    for (i, p) in points.iter().enumerate() {
        for c in p {
            data.extend_from_slice(&c.to_le_bytes());
        }
        let [r, g, b] = colours.get(i).copied().unwrap_or([0; 3]);
        let packed = (r as u32) << 16 | (g as u32) << 8 | b as u32;
        data.extend_from_slice(&packed.to_le_bytes());
    }
    PointCloud2 {
        header,
        height,
        width,
        fields: vec![
            field("x", 0),
            field("y", 4),
            field("z", 8),
            field("rgb", 12),
        ],
        is_bigendian: false,
        point_step: 16,
        row_step: 16 * width,
        data,
        is_dense: points.iter().all(|p| p[0].is_finite()),
    }
}

#[cfg(test)]
mod tests {
    use super::super::cloud_decode::decode_cloud;
    use super::*;

    #[test]
    fn encoded_clouds_decode_to_the_same_points() {
        let points = vec![
            [0.1, 0.2, 1.5],
            [f32::NAN; 3],
            [-0.3, 0.0, 2.0],
            [1.0, 1.0, 1.0],
        ];
        let colours = vec![[1, 2, 3], [0, 0, 0], [255, 128, 7], [9, 9, 9]];
        let msg = encode_cloud(Header::new(1.0, "cam"), 2, 2, &points, &colours);
        assert!(!msg.is_dense);
        let c = decode_cloud(&msg).unwrap();
        assert_eq!(c.points[2], points[2]);
        assert!(c.points[1][0].is_nan());
        assert_eq!(c.colours.unwrap(), colours);
    }
}
