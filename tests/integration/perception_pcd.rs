//! PCD round trips (ASCII, binary, binary_compressed; organized and not) and reading a file
//! as PCL writes it.

use jamb::perception::pcd::{read_pcd, read_pcd_from, write_pcd, write_pcd_to, PcdEncoding};
use jamb::perception::OrganizedCloud;
use nalgebra::{Isometry3, Point3, Translation3, UnitQuaternion, Vector3};

fn sample(width: usize, height: usize, colors: bool) -> OrganizedCloud {
    let n = width * height;
    let points = (0..n)
        .map(|i| {
            if i % 5 == 3 {
                Point3::new(f64::NAN, f64::NAN, f64::NAN)
            } else {
                Point3::new(i as f64 * 0.25, -(i as f64) * 0.5, 1.0 + i as f64 * 0.125)
            }
        })
        .collect::<Vec<_>>();
    let colors = colors.then(|| (0..n).map(|i| [i as u8, 255 - i as u8, 7]).collect());
    let pose = Isometry3::from_parts(
        Translation3::new(0.5, -0.25, 1.0),
        UnitQuaternion::from_axis_angle(&Vector3::z_axis(), 0.5),
    );
    OrganizedCloud::from_points(width, height, &points, colors, pose).unwrap()
}

fn same(a: &OrganizedCloud, b: &OrganizedCloud) {
    assert_eq!((a.width(), a.height()), (b.width(), b.height()));
    for (p, q) in a.points().iter().zip(b.points()) {
        if p[0].is_nan() {
            assert!(q.iter().all(|v| v.is_nan()));
        } else {
            assert_eq!(p, q, "F32 fields keep the stored points exactly");
        }
    }
    assert_eq!(a.colours(), b.colours());
    let d = a.sensor_pose.inverse() * b.sensor_pose;
    assert!(d.translation.vector.norm() < 1e-9 && d.rotation.angle() < 1e-9);
}

#[test]
fn round_trips_in_every_encoding() {
    for encoding in [
        PcdEncoding::Ascii,
        PcdEncoding::Binary,
        PcdEncoding::BinaryCompressed,
    ] {
        for (w, h, colors) in [(4, 3, true), (7, 1, false), (5, 2, false)] {
            let cloud = sample(w, h, colors);
            let mut buf = std::io::Cursor::new(Vec::new());
            write_pcd_to(&cloud, &mut buf, encoding, "mem").unwrap();
            let back = read_pcd_from(std::io::Cursor::new(buf.into_inner()), "mem").unwrap();
            same(&cloud, &back);
            assert_eq!(back.is_organized(), h > 1);
        }
    }
}

#[test]
fn round_trips_through_a_file() {
    let dir = std::env::temp_dir().join(format!("jamb-pcd-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let path = dir.join("frame.pcd");
    let cloud = sample(6, 4, true);
    write_pcd(&cloud, &path, PcdEncoding::Binary).unwrap();
    same(&cloud, &read_pcd(&path).unwrap());
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn reads_pcl_ascii_with_packed_rgb_and_nan() {
    // 0x00FF8000 packed in a float's bits, as PCL writes it.
    let rgb = f32::from_bits(0x00FF_8000);
    let text = format!(
        "# .PCD v0.7 - Point Cloud Data file format\nVERSION 0.7\nFIELDS x y z rgb\nSIZE 4 4 4 4\n\
         TYPE F F F F\nCOUNT 1 1 1 1\nWIDTH 2\nHEIGHT 2\nVIEWPOINT 1 2 3 1 0 0 0\nPOINTS 4\nDATA ascii\n\
         0.1 0.2 1.5 {rgb:e}\nnan nan nan {rgb:e}\n-0.1 0.25 1.25 {rgb:e}\n0 0 2 {rgb:e}\n"
    );
    let cloud = read_pcd_from(std::io::Cursor::new(text.into_bytes()), "pcl.pcd").unwrap();
    assert_eq!((cloud.width(), cloud.height()), (2, 2));
    assert!(cloud.points()[1][0].is_nan());
    assert!(cloud.point(1, 0).is_none());
    assert!((cloud.point(0, 1).unwrap() - Point3::new(-0.1, 0.25, 1.25)).norm() < 1e-6);
    assert_eq!(cloud.colours().unwrap()[0], [255, 128, 0]);
    assert_eq!(cloud.finite_count(), 3);
    assert!((cloud.sensor_pose.translation.vector - Vector3::new(1.0, 2.0, 3.0)).norm() < 1e-12);
}

#[test]
fn bad_files_are_errors() {
    let no_xyz = "VERSION 0.7\nFIELDS a\nSIZE 4\nTYPE F\nCOUNT 1\nWIDTH 1\nHEIGHT 1\nVIEWPOINT 0 0 0 1 0 0 0\nPOINTS 1\nDATA ascii\n1\n";
    assert!(read_pcd_from(std::io::Cursor::new(no_xyz.as_bytes().to_vec()), "a.pcd").is_err());
    assert!(read_pcd_from(std::io::Cursor::new(b"garbage".to_vec()), "b.pcd").is_err());
    assert!(read_pcd(std::path::Path::new("/nonexistent/x.pcd")).is_err());
}
