//! Decoding `sensor_msgs/PointCloud2` into plain points and colours, for any field layout:
//! field offsets inside `point_step`, datatypes INT8..FLOAT64, either byte order, padding
//! between points and at row ends (`row_step`), organized (`height > 1`) or not. Points whose
//! coordinates are not finite stay in place as invalid (`[NaN; 3]`), so an organized cloud
//! keeps its pixel layout.

use super::msg::sensor::{PointCloud2, PointField};

/// Why a PointCloud2 cannot be decoded.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
pub enum CloudDecodeError {
    #[error("the cloud has no points ({width}×{height})")]
    Empty { width: u32, height: u32 },
    #[error("no `{0}` field")]
    MissingField(String),
    #[error("field `{field}` has unknown datatype {datatype}")]
    UnknownDatatype { field: String, datatype: u8 },
    #[error("field `{field}` ({offset} + {size} bytes) does not fit in point_step {point_step}")]
    FieldOutsidePoint {
        field: String,
        offset: u32,
        size: u32,
        point_step: u32,
    },
    #[error("row_step {row_step} is shorter than width × point_step = {needed}")]
    RowTooShort { row_step: u64, needed: u64 },
    #[error("data has {len} bytes, the layout needs {needed}")]
    DataTooShort { len: usize, needed: u64 },
}

/// A decoded cloud: `points[v * width + u]`, `[NaN; 3]` for invalid points; `colours` when
/// the cloud has an `rgb`/`rgba` field or `r`, `g`, `b` fields.
#[derive(Debug, Clone, PartialEq)]
pub struct DecodedCloud {
    pub width: u32,
    pub height: u32,
    pub points: Vec<[f32; 3]>,
    pub colours: Option<Vec<[u8; 3]>>,
}

impl DecodedCloud {
    /// Number of points with finite coordinates.
    pub fn valid_count(&self) -> usize {
        self.points.iter().filter(|p| p[0].is_finite()).count()
    }
}

/// One scalar to read at a byte offset inside a point.
#[derive(Debug, Clone, Copy)]
struct Reader {
    offset: usize,
    datatype: u8,
    big_endian: bool,
}

/// Size in bytes of a PointField datatype.
pub fn datatype_size(datatype: u8) -> Option<u32> {
    match datatype {
        PointField::INT8 | PointField::UINT8 => Some(1),
        PointField::INT16 | PointField::UINT16 => Some(2),
        PointField::INT32 | PointField::UINT32 | PointField::FLOAT32 => Some(4),
        PointField::FLOAT64 => Some(8),
        _ => None,
    }
}

impl Reader {
    fn bytes<const N: usize>(&self, point: &[u8]) -> [u8; N] {
        let mut b = [0u8; N];
        b.copy_from_slice(&point[self.offset..self.offset + N]);
        if self.big_endian {
            b.reverse();
        }
        b
    }

    /// The value as f64 (`point` holds at least `offset + size` bytes, checked up front).
    fn f64(&self, point: &[u8]) -> f64 {
        match self.datatype {
            PointField::INT8 => point[self.offset] as i8 as f64,
            PointField::UINT8 => point[self.offset] as f64,
            PointField::INT16 => i16::from_le_bytes(self.bytes(point)) as f64,
            PointField::UINT16 => u16::from_le_bytes(self.bytes(point)) as f64,
            PointField::INT32 => i32::from_le_bytes(self.bytes(point)) as f64,
            PointField::UINT32 => u32::from_le_bytes(self.bytes(point)) as f64,
            PointField::FLOAT32 => f32::from_le_bytes(self.bytes(point)) as f64,
            _ => f64::from_le_bytes(self.bytes(point)),
        }
    }

    /// The raw 32 bits of a packed colour (`rgb` as FLOAT32 or UINT32, 0x00RRGGBB).
    fn packed(&self, point: &[u8]) -> u32 {
        match self.datatype {
            PointField::FLOAT32 | PointField::UINT32 | PointField::INT32 => {
                u32::from_le_bytes(self.bytes(point))
            }
            _ => self.f64(point) as u32,
        }
    }
}

/// Colour source: one packed field or three channel fields.
enum Colour {
    Packed(Reader),
    Channels([Reader; 3]),
}

fn reader(msg: &PointCloud2, name: &str) -> Result<Option<Reader>, CloudDecodeError> {
    let Some(field) = msg.fields.iter().find(|f| f.name == name) else {
        return Ok(None);
    };
    let size = datatype_size(field.datatype).ok_or_else(|| CloudDecodeError::UnknownDatatype {
        field: name.to_owned(),
        datatype: field.datatype,
    })?;
    if field.offset as u64 + size as u64 > msg.point_step as u64 {
        return Err(CloudDecodeError::FieldOutsidePoint {
            field: name.to_owned(),
            offset: field.offset,
            size,
            point_step: msg.point_step,
        });
    }
    Ok(Some(Reader {
        offset: field.offset as usize,
        datatype: field.datatype,
        big_endian: msg.is_bigendian,
    }))
}

fn required(msg: &PointCloud2, name: &str) -> Result<Reader, CloudDecodeError> {
    reader(msg, name)?.ok_or_else(|| CloudDecodeError::MissingField(name.to_owned()))
}

/// Decodes a cloud. The layout is checked once up front (fields inside a point, rows and
/// data long enough), so the per-point loop only reads: for row `v` and column `u` the point
/// starts at byte `v·row_step + u·point_step`.
pub fn decode_cloud(msg: &PointCloud2) -> Result<DecodedCloud, CloudDecodeError> {
    let (width, height) = (msg.width, msg.height);
    if width == 0 || height == 0 {
        return Err(CloudDecodeError::Empty { width, height });
    }
    let xyz = [
        required(msg, "x")?,
        required(msg, "y")?,
        required(msg, "z")?,
    ];
    let colour = match (reader(msg, "rgb")?, reader(msg, "rgba")?) {
        (Some(r), _) | (None, Some(r)) => Some(Colour::Packed(r)),
        (None, None) => match (reader(msg, "r")?, reader(msg, "g")?, reader(msg, "b")?) {
            (Some(r), Some(g), Some(b)) => Some(Colour::Channels([r, g, b])),
            _ => None,
        },
    };
    let point_step = msg.point_step as u64;
    let row_len = width as u64 * point_step;
    let row_step = msg.row_step as u64;
    if row_step < row_len {
        return Err(CloudDecodeError::RowTooShort {
            row_step,
            needed: row_len,
        });
    }
    let needed = (height as u64 - 1) * row_step + row_len;
    if (msg.data.len() as u64) < needed {
        return Err(CloudDecodeError::DataTooShort {
            len: msg.data.len(),
            needed,
        });
    }
    let n = width as usize * height as usize;
    let mut points = Vec::with_capacity(n);
    let mut colours = colour.as_ref().map(|_| Vec::with_capacity(n));
    let (point_step, row_step) = (point_step as usize, row_step as usize);
    for v in 0..height as usize {
        let row = &msg.data[v * row_step..v * row_step + row_len as usize];
        for point in row.chunks_exact(point_step) {
            let p = [
                xyz[0].f64(point) as f32,
                xyz[1].f64(point) as f32,
                xyz[2].f64(point) as f32,
            ];
            points.push(if p.iter().all(|c| c.is_finite()) {
                p
            } else {
                [f32::NAN; 3]
            });
            if let (Some(out), Some(c)) = (colours.as_mut(), colour.as_ref()) {
                out.push(match c {
                    Colour::Packed(r) => {
                        let bits = r.packed(point);
                        [(bits >> 16) as u8, (bits >> 8) as u8, bits as u8]
                    }
                    Colour::Channels(ch) => ch.map(|r| r.f64(point).clamp(0.0, 255.0) as u8),
                });
            }
        }
    }
    Ok(DecodedCloud {
        width,
        height,
        points,
        colours,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    fn field(name: &str, offset: u32, datatype: u8) -> PointField {
        PointField {
            name: name.into(),
            offset,
            datatype,
            count: 1,
        }
    }

    /// A cloud from points written by `write(point_bytes, index)`.
    fn cloud(
        width: u32,
        height: u32,
        fields: Vec<PointField>,
        point_step: u32,
        row_step: u32,
        big: bool,
        write: impl Fn(&mut [u8], usize),
    ) -> PointCloud2 {
        let mut data = vec![0u8; (row_step * height) as usize];
        for v in 0..height as usize {
            for u in 0..width as usize {
                let start = v * row_step as usize + u * point_step as usize;
                write(
                    &mut data[start..start + point_step as usize],
                    v * width as usize + u,
                );
            }
        }
        PointCloud2 {
            height,
            width,
            fields,
            is_bigendian: big,
            point_step,
            row_step,
            data,
            ..Default::default()
        }
    }

    #[test]
    fn float32_xyz_with_packed_rgb_padding_and_row_padding() {
        // x y z _pad rgb _pad: 24-byte points, 8 bytes of padding at each row end.
        let fields = vec![
            field("x", 0, PointField::FLOAT32),
            field("y", 4, PointField::FLOAT32),
            field("z", 8, PointField::FLOAT32),
            field("rgb", 16, PointField::FLOAT32),
        ];
        let msg = cloud(3, 2, fields, 24, 3 * 24 + 8, false, |p, i| {
            let i = i as f32;
            p[0..4].copy_from_slice(&i.to_le_bytes());
            p[4..8].copy_from_slice(&(-i).to_le_bytes());
            p[8..12].copy_from_slice(&(1.0 + i).to_le_bytes());
            let rgb = 0x00_10_20_30u32 + i as u32;
            p[16..20].copy_from_slice(&rgb.to_le_bytes());
        });
        let c = decode_cloud(&msg).unwrap();
        assert_eq!((c.width, c.height, c.points.len()), (3, 2, 6));
        assert_eq!(c.points[4], [4.0, -4.0, 5.0]);
        assert_eq!(c.colours.unwrap()[5], [0x10, 0x20, 0x35]);
    }

    #[test]
    fn big_endian_float64_and_integer_fields() {
        let fields = vec![
            field("z", 0, PointField::FLOAT64),
            field("x", 8, PointField::INT16),
            field("y", 10, PointField::UINT32),
            field("r", 14, PointField::UINT8),
            field("g", 15, PointField::UINT8),
            field("b", 16, PointField::UINT8),
        ];
        let msg = cloud(2, 1, fields, 17, 34, true, |p, i| {
            p[0..8].copy_from_slice(&(2.5 + i as f64).to_be_bytes());
            p[8..10].copy_from_slice(&(-3i16 - i as i16).to_be_bytes());
            p[10..14].copy_from_slice(&(70_000u32 + i as u32).to_be_bytes());
            p[14] = 200;
            p[15] = 100;
            p[16] = i as u8;
        });
        let c = decode_cloud(&msg).unwrap();
        assert_eq!(c.points[1], [-4.0, 70_001.0, 3.5]);
        assert_eq!(c.colours.unwrap()[1], [200, 100, 1]);
    }

    #[test]
    fn int8_uint16_int32_layouts_without_colour() {
        let fields = vec![
            field("x", 0, PointField::INT8),
            field("y", 1, PointField::UINT16),
            field("z", 3, PointField::INT32),
        ];
        let msg = cloud(1, 3, fields, 7, 7, false, |p, i| {
            p[0] = (-(i as i8)) as u8;
            p[1..3].copy_from_slice(&(500u16 + i as u16).to_le_bytes());
            p[3..7].copy_from_slice(&(-100_000i32).to_le_bytes());
        });
        let c = decode_cloud(&msg).unwrap();
        assert_eq!(c.points[2], [-2.0, 502.0, -100_000.0]);
        assert!(c.colours.is_none());
    }

    #[test]
    fn nan_points_stay_in_place_as_invalid() {
        let fields = vec![
            field("x", 0, PointField::FLOAT32),
            field("y", 4, PointField::FLOAT32),
            field("z", 8, PointField::FLOAT32),
        ];
        let msg = cloud(2, 2, fields, 12, 24, false, |p, i| {
            let z = if i == 1 { f32::NAN } else { 1.0 };
            p[0..4].copy_from_slice(&1.0f32.to_le_bytes());
            p[4..8].copy_from_slice(&(if i == 3 { f32::INFINITY } else { 0.0 }).to_le_bytes());
            p[8..12].copy_from_slice(&z.to_le_bytes());
        });
        let c = decode_cloud(&msg).unwrap();
        assert_eq!(c.points.len(), 4);
        assert_eq!(c.valid_count(), 2);
        assert!(c.points[1].iter().all(|v| v.is_nan()));
        assert!(c.points[3].iter().all(|v| v.is_nan()));
    }

    #[test]
    fn malformed_layouts_are_typed_errors() {
        let xyz = || {
            vec![
                field("x", 0, PointField::FLOAT32),
                field("y", 4, PointField::FLOAT32),
                field("z", 8, PointField::FLOAT32),
            ]
        };
        let good = cloud(2, 2, xyz(), 12, 24, false, |_, _| {});
        assert!(decode_cloud(&good).is_ok());

        let mut short = good.clone();
        short.data.truncate(40);
        assert_eq!(
            decode_cloud(&short),
            Err(CloudDecodeError::DataTooShort {
                len: 40,
                needed: 48
            })
        );
        let mut bad_offset = good.clone();
        bad_offset.fields[2].offset = 10;
        assert!(matches!(
            decode_cloud(&bad_offset),
            Err(CloudDecodeError::FieldOutsidePoint { ref field, .. }) if field == "z"
        ));
        let mut bad_type = good.clone();
        bad_type.fields[0].datatype = 9;
        assert!(matches!(
            decode_cloud(&bad_type),
            Err(CloudDecodeError::UnknownDatatype { datatype: 9, .. })
        ));
        let mut no_z = good.clone();
        no_z.fields.pop();
        assert_eq!(
            decode_cloud(&no_z),
            Err(CloudDecodeError::MissingField("z".into()))
        );
        let mut narrow_rows = good.clone();
        narrow_rows.row_step = 20;
        assert!(matches!(
            decode_cloud(&narrow_rows),
            Err(CloudDecodeError::RowTooShort { .. })
        ));
        let mut empty = good;
        empty.width = 0;
        assert!(matches!(
            decode_cloud(&empty),
            Err(CloudDecodeError::Empty { .. })
        ));
    }
}
