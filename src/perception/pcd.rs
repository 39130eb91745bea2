//! PCD files (PCL's point cloud format) in and out, so frames recorded on a real robot or with
//! PCL can be replayed. Parsing and encoding are done by the `pcd-rs` crate (ASCII, binary and
//! binary_compressed); this file maps its records to an [`OrganizedCloud`]: `x y z` as `F32`
//! or `F64` (rounded to the cloud's `f32`), colour from a packed `rgb`/`rgba` field (`F32` or `U32`), `WIDTH × HEIGHT` as the
//! grid, and `VIEWPOINT` as the sensor pose.

use std::io::{BufRead, Seek, Write};
use std::path::Path;

use nalgebra::{Isometry3, Quaternion, Translation3, UnitQuaternion};
use pcd_rs::{DataKind, DynReader, DynRecord, Field, Schema, ValueKind, ViewPoint, WriterInit};

use super::cloud::{OrganizedCloud, Rgb};
use super::error::{PerceptionError, Result};

/// How the point data is encoded in a written file.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum PcdEncoding {
    /// Human-readable, one point a line.
    Ascii,
    /// Raw little-endian records.
    Binary,
    /// LZF-compressed columns (PCL's `binary_compressed`).
    BinaryCompressed,
}

/// Reads a PCD file.
pub fn read_pcd(path: &Path) -> Result<OrganizedCloud> {
    let file = std::fs::File::open(path).map_err(|source| PerceptionError::Io {
        path: path.display().to_string(),
        source,
    })?;
    read_pcd_from(std::io::BufReader::new(file), &path.display().to_string())
}

/// Reads PCD data from any buffered reader; `name` is used in error messages.
pub fn read_pcd_from<R: BufRead>(reader: R, name: &str) -> Result<OrganizedCloud> {
    let err = |reason: String| PerceptionError::Pcd {
        path: name.to_string(),
        reason,
    };
    let reader = DynReader::from_reader(reader).map_err(|e| err(e.to_string()))?;
    let meta = reader.meta().clone();
    let field_index = |wanted: &[&str]| {
        meta.field_defs
            .iter()
            .position(|f| wanted.contains(&f.name.as_str()))
    };
    let (ix, iy, iz) = match (
        field_index(&["x"]),
        field_index(&["y"]),
        field_index(&["z"]),
    ) {
        (Some(x), Some(y), Some(z)) => (x, y, z),
        _ => return Err(err("the file has no x, y, z fields".into())),
    };
    let icolor = field_index(&["rgb", "rgba"]);
    let width = meta.width as usize;
    let height = meta.height as usize;
    let expected = width * height;
    let mut points = Vec::with_capacity(expected);
    let mut colors: Option<Vec<Rgb>> = icolor.map(|_| Vec::with_capacity(expected));
    for (n, record) in reader.enumerate() {
        let record = record.map_err(|e| err(format!("point {n}: {e}")))?;
        let coord = |i: usize| {
            scalar(&record.0[i]).ok_or_else(|| err(format!("point {n}: field {i} is empty")))
        };
        points.push([coord(ix)? as f32, coord(iy)? as f32, coord(iz)? as f32]);
        if let (Some(ic), Some(c)) = (icolor, colors.as_mut()) {
            c.push(unpack_rgb(&record.0[ic]));
        }
    }
    if points.len() != expected {
        return Err(err(format!(
            "header says {width}x{height} = {expected} points, data has {}",
            points.len()
        )));
    }
    Ok(OrganizedCloud::new(
        width,
        height,
        points,
        colors,
        viewpoint_to_pose(&meta.viewpoint),
    )?)
}

/// Writes a cloud as PCD with fields `x y z` (F32) and, when the cloud has colours, `rgb`
/// (PCL's packed float). NaN points are kept so an organized cloud stays organized.
pub fn write_pcd(cloud: &OrganizedCloud, path: &Path, encoding: PcdEncoding) -> Result<()> {
    let file = std::fs::File::create(path).map_err(|source| PerceptionError::Io {
        path: path.display().to_string(),
        source,
    })?;
    write_pcd_to(
        cloud,
        std::io::BufWriter::new(file),
        encoding,
        &path.display().to_string(),
    )
}

/// Writes PCD data to any seekable writer; `name` is used in error messages.
pub fn write_pcd_to<W: Write + Seek>(
    cloud: &OrganizedCloud,
    writer: W,
    encoding: PcdEncoding,
    name: &str,
) -> Result<()> {
    let err = |e: pcd_rs::Error| PerceptionError::Pcd {
        path: name.to_string(),
        reason: e.to_string(),
    };
    let mut fields = vec![
        ("x", ValueKind::F32, 1),
        ("y", ValueKind::F32, 1),
        ("z", ValueKind::F32, 1),
    ];
    if cloud.colours().is_some() {
        fields.push(("rgb", ValueKind::F32, 1));
    }
    let mut out = WriterInit {
        width: cloud.width() as u64,
        height: cloud.height() as u64,
        viewpoint: pose_to_viewpoint(&cloud.sensor_pose),
        data_kind: match encoding {
            PcdEncoding::Ascii => DataKind::Ascii,
            PcdEncoding::Binary => DataKind::Binary,
            PcdEncoding::BinaryCompressed => DataKind::BinaryCompressed,
        },
        schema: Some(Schema::from_iter(fields)),
        version: None,
    }
    .build_from_writer::<DynRecord, W>(writer)
    .map_err(err)?;
    for (i, p) in cloud.points().iter().enumerate() {
        let mut record = vec![
            Field::F32(vec![p[0]]),
            Field::F32(vec![p[1]]),
            Field::F32(vec![p[2]]),
        ];
        if let Some(colors) = cloud.colours() {
            let [r, g, b] = colors[i];
            record.push(Field::F32(vec![pcd_rs::rgb_to_float(r, g, b)]));
        }
        out.push(&DynRecord(record)).map_err(err)?;
    }
    out.finish().map_err(err)
}

/// The first value of a numeric field as f64.
fn scalar(field: &Field) -> Option<f64> {
    Some(match field {
        Field::F32(v) => *v.first()? as f64,
        Field::F64(v) => *v.first()?,
        Field::I8(v) => *v.first()? as f64,
        Field::I16(v) => *v.first()? as f64,
        Field::I32(v) => *v.first()? as f64,
        Field::I64(v) => *v.first()? as f64,
        Field::U8(v) => *v.first()? as f64,
        Field::U16(v) => *v.first()? as f64,
        Field::U32(v) => *v.first()? as f64,
        Field::U64(v) => *v.first()? as f64,
    })
}

/// PCL packs colour as `0x00RRGGBB` (or `0xAARRGGBB`) in the bits of an F32 or U32.
fn unpack_rgb(field: &Field) -> Rgb {
    let bits = match field {
        Field::F32(v) => v.first().map(|f| f.to_bits()).unwrap_or(0),
        Field::U32(v) => v.first().copied().unwrap_or(0),
        Field::I32(v) => v.first().map(|i| *i as u32).unwrap_or(0),
        _ => 0,
    };
    [(bits >> 16) as u8, (bits >> 8) as u8, bits as u8]
}

/// `VIEWPOINT tx ty tz qw qx qy qz` as an isometry.
pub fn viewpoint_to_pose(v: &ViewPoint) -> Isometry3<f64> {
    let q = Quaternion::new(v.qw, v.qx, v.qy, v.qz);
    let rotation = if q.norm() > 1e-12 {
        UnitQuaternion::from_quaternion(q)
    } else {
        UnitQuaternion::identity()
    };
    Isometry3::from_parts(Translation3::new(v.tx, v.ty, v.tz), rotation)
}

/// An isometry as `VIEWPOINT tx ty tz qw qx qy qz`.
pub fn pose_to_viewpoint(pose: &Isometry3<f64>) -> ViewPoint {
    let t = pose.translation.vector;
    let q = pose.rotation.quaternion();
    ViewPoint {
        tx: t.x,
        ty: t.y,
        tz: t.z,
        qw: q.w,
        qx: q.i,
        qy: q.j,
        qz: q.k,
    }
}
