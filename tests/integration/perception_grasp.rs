//! Alg. 5.2 end to end on synthetic frames with known geometry: door normals within 1°,
//! handle centroids within 1 cm, orientation, door assignment, several handles, and the
//! grasp pose's construction; plus degenerate frames.

use jamb::perception::detection::{BoundingBox, Detection, DEFAULT_CLASSES};
use jamb::perception::error::PerceptionError;
use jamb::perception::grasp::{grasp_pose, handle_frame, HandleOrientation, GRASP_STANDOFF};
use jamb::perception::pipeline::{estimate_grasps, FrameEstimate, PipelineParams};
use jamb::perception::synthetic::{
    door_scene, level_camera_pose, render, DoorScene, DoorSpec, HandleSpec, PinholeCamera,
    RenderedFrame, SensorNoise,
};
use jamb::perception::OrganizedCloud;
use nalgebra::{Isometry3, Point3, Translation3, Unit, UnitQuaternion, Vector3};

fn detection(class_id: usize, bbox: BoundingBox) -> Detection {
    Detection {
        class_id,
        class: DEFAULT_CLASSES[class_id].to_string(),
        score: 0.9,
        bbox,
    }
}

/// The handle box a detector would draw: the bar plus a margin of door around it.
fn grown(b: BoundingBox, camera: &PinholeCamera) -> BoundingBox {
    let mx = (0.4 * b.width()).max(6.0);
    let my = (0.4 * b.height()).max(6.0);
    BoundingBox {
        x1: b.x1 - mx,
        y1: b.y1 - my,
        x2: b.x2 + mx,
        y2: b.y2 + my,
    }
    .clipped(camera.width as f64, camera.height as f64)
}

struct Case {
    scene: DoorScene,
    frame: RenderedFrame,
    detections: Vec<Detection>,
    door_classes: Vec<usize>,
}

fn build(doors: &[DoorSpec], door_class: usize, seed: u64) -> Case {
    build_pitched(doors, door_class, seed, 0.0)
}

/// The doors as seen by a camera 1 m up, pitched down by `pitch` radians.
fn build_pitched(doors: &[DoorSpec], door_class: usize, seed: u64, pitch: f64) -> Case {
    let camera = PinholeCamera::default();
    let tilt = UnitQuaternion::from_axis_angle(&Vector3::x_axis(), pitch);
    let scene = door_scene(doors).rotated(tilt);
    let pose =
        level_camera_pose(1.0) * Isometry3::from_parts(Translation3::identity(), tilt.inverse());
    let frame = render(
        &camera,
        &scene.boxes,
        &SensorNoise {
            seed,
            ..SensorNoise::default()
        },
        pose,
    );
    let mut detections = Vec::new();
    let mut door_classes = Vec::new();
    for (label, _) in &scene.doors {
        detections.push(detection(
            door_class,
            scene.boxes[*label].pixel_box(&camera),
        ));
        door_classes.push(door_class);
    }
    for (label, _, _) in &scene.handles {
        detections.push(detection(
            1,
            grown(scene.boxes[*label].pixel_box(&camera), &camera),
        ));
    }
    Case {
        scene,
        frame,
        detections,
        door_classes,
    }
}

fn angle_deg(a: &Vector3<f64>, b: &Vector3<f64>) -> f64 {
    a.normalize()
        .dot(&b.normalize())
        .clamp(-1.0, 1.0)
        .acos()
        .to_degrees()
}

fn check(case: &Case, est: &FrameEstimate) {
    assert!(est.skipped.is_empty(), "skipped: {:?}", est.skipped);
    assert_eq!(est.doors.len(), case.scene.doors.len());
    assert_eq!(est.handles.len(), case.scene.handles.len());
    for (door, (label, truth)) in est.doors.iter().zip(&case.scene.doors) {
        let err = angle_deg(&door.normal, truth);
        assert!(err < 1.0, "door {label}: normal off by {err:.3}°");
        assert_eq!(door.class, DEFAULT_CLASSES[case.door_classes[0]]);
        assert!(door.inliers > 100);
    }
    let odom = case.frame.cloud.sensor_pose;
    for (h, (label, horizontal, door)) in est.handles.iter().zip(&case.scene.handles) {
        let truth = case.frame.visible_centroid(*label).unwrap();
        let err = (h.centroid - truth).norm();
        assert!(
            err < 0.01,
            "handle {label}: centroid off by {:.1} mm",
            err * 1e3
        );
        let expected = if *horizontal {
            HandleOrientation::Horizontal
        } else {
            HandleOrientation::Vertical
        };
        assert_eq!(h.orientation, expected);
        assert_eq!(h.door, Some(*door));
        // Handle frame: x up in odom, z along the floor-projected door normal, at the centroid.
        let rot = h.frame_odom.rotation;
        assert!((rot * Vector3::x() - Vector3::z()).norm() < 1e-9);
        let n_odom = odom.rotation * case.scene.doors[*door].1;
        let n_floor = Vector3::new(n_odom.x, n_odom.y, 0.0).normalize();
        assert!(angle_deg(&(rot * Vector3::z()), &n_floor) < 1.0);
        // The frame sits at the grip point: the centroid moved along the door normal, less
        // than the handle's thickness behind the visible front.
        assert!((h.frame_odom.translation.vector - (odom * h.grip).coords).norm() < 1e-9);
        let shift = h.grip - h.centroid;
        assert!(
            shift.norm() < 0.03,
            "grip {:.3} m from the centroid",
            shift.norm()
        );
        // ... along the normal of the door surface around the handle (within 10°).
        let along = shift.cross(&(odom.rotation.inverse() * n_odom)).norm();
        assert!(along <= 10f64.to_radians().sin() * shift.norm() + 1e-9);
        // Grasp: 7 cm back along z, rolled 90° about z for a horizontal handle.
        let g = h.grasp_odom;
        let back = h.frame_odom.translation.vector - rot * Vector3::z() * GRASP_STANDOFF;
        assert!((g.translation.vector - back).norm() < 1e-9);
        let gx = g.rotation * Vector3::x();
        if *horizontal {
            assert!(gx.z.abs() < 1e-9, "horizontal grasp keeps x level");
        } else {
            assert!(
                (gx - Vector3::z()).norm() < 1e-9,
                "vertical grasp keeps x up"
            );
        }
        // The cloud-frame grasp is the odom one seen from the camera.
        assert!(((odom * h.grasp).to_homogeneous() - g.to_homogeneous()).norm() < 1e-9);
    }
}

fn single_door(distance: f64, yaw_deg: f64, horizontal: bool) -> DoorSpec {
    DoorSpec {
        center: Point3::new(-0.1, 0.0, distance),
        yaw: yaw_deg.to_radians(),
        size: Vector3::new(0.9, 2.0, 0.04),
        handles: vec![HandleSpec::bar((0.33, 0.05), horizontal)],
    }
}

#[test]
fn door_and_handle_at_1_to_2_m() {
    let params = PipelineParams::default();
    for (i, (d, yaw, horizontal)) in [
        (1.0, 0.0, true),
        (1.5, 20.0, true),
        (2.0, -25.0, false),
        (1.2, 35.0, false),
    ]
    .into_iter()
    .enumerate()
    {
        let case = build(&[single_door(d, yaw, horizontal)], 0, 10 + i as u64);
        let est = estimate_grasps(&case.frame.cloud, &case.detections, &params).unwrap();
        check(&case, &est);
    }
}

#[test]
fn pitched_camera_still_gives_a_level_handle_frame() {
    // Looking down 20° at a handle 15 cm below the camera: in the camera frame the door normal is tilted, in odom it is level,
    // and the handle frame is built from odom (z on the floor plane, x up).
    let pitch = 20f64.to_radians();
    let mut door = single_door(1.3, 20.0, true);
    door.handles[0].offset.1 = -0.15;
    let case = build_pitched(&[door], 0, 21, pitch);
    let n_odom = case.frame.cloud.sensor_pose.rotation * case.scene.doors[0].1;
    assert!(
        n_odom.z.abs() < 1e-9,
        "the scene's door is vertical in odom"
    );
    assert!(
        case.scene.doors[0].1.y.abs() > 0.3,
        "and tilted in the camera frame"
    );
    let est = estimate_grasps(
        &case.frame.cloud,
        &case.detections,
        &PipelineParams::default(),
    )
    .unwrap();
    check(&case, &est);
    let z = est.handles[0].frame_odom.rotation * Vector3::z();
    assert!(z.z.abs() < 1e-12);
}

#[test]
fn several_handles_on_several_doors() {
    let size = Vector3::new(0.42, 0.7, 0.02);
    let doors = [
        DoorSpec {
            center: Point3::new(-0.22, 0.1, 1.3),
            yaw: 10f64.to_radians(),
            size,
            handles: vec![HandleSpec::bar((0.15, 0.2), false)],
        },
        DoorSpec {
            center: Point3::new(0.24, 0.1, 1.32),
            yaw: 10f64.to_radians(),
            size,
            handles: vec![
                HandleSpec::bar((-0.13, 0.2), false),
                HandleSpec::bar((0.0, -0.22), true),
            ],
        },
    ];
    let case = build(&doors, 2, 3);
    let est = estimate_grasps(
        &case.frame.cloud,
        &case.detections,
        &PipelineParams::default(),
    )
    .unwrap();
    check(&case, &est);
    assert_eq!(est.handles.len(), 3);
}

#[test]
fn results_are_deterministic_given_the_seed() {
    let case = build(&[single_door(1.5, 10.0, true)], 0, 5);
    let params = PipelineParams::default();
    let a = estimate_grasps(&case.frame.cloud, &case.detections, &params).unwrap();
    let b = estimate_grasps(&case.frame.cloud, &case.detections, &params).unwrap();
    assert_eq!(a.doors, b.doors);
    assert_eq!(a.handles, b.handles);
}

#[test]
fn handle_without_door_uses_its_own_surface() {
    let mut case = build(&[single_door(1.4, 15.0, true)], 0, 8);
    case.detections.remove(0);
    let est = estimate_grasps(
        &case.frame.cloud,
        &case.detections,
        &PipelineParams::default(),
    )
    .unwrap();
    assert_eq!(est.handles.len(), 1);
    let h = &est.handles[0];
    assert_eq!(h.door, None);
    let n_odom = case.frame.cloud.sensor_pose.rotation * case.scene.doors[0].1;
    let n_floor = Vector3::new(n_odom.x, n_odom.y, 0.0);
    assert!(angle_deg(&(h.frame_odom.rotation * Vector3::z()), &n_floor) < 3.0);
}

#[test]
fn empty_and_all_nan_clouds_are_errors() {
    let det = [detection(
        0,
        BoundingBox {
            x1: 0.0,
            y1: 0.0,
            x2: 4.0,
            y2: 4.0,
        },
    )];
    let params = PipelineParams::default();
    let empty = OrganizedCloud::new(0, 0, vec![], None, Isometry3::identity()).unwrap();
    assert!(matches!(
        estimate_grasps(&empty, &det, &params),
        Err(PerceptionError::TooFewPoints { .. })
    ));
    let all_nan =
        OrganizedCloud::new(8, 8, vec![[f32::NAN; 3]; 64], None, Isometry3::identity()).unwrap();
    assert!(matches!(
        estimate_grasps(&all_nan, &det, &params),
        Err(PerceptionError::TooFewPoints { .. })
    ));
}

#[test]
fn collinear_and_empty_boxes_are_skipped_with_reasons() {
    // Only one row of the grid is valid, and its points lie on a line.
    let (w, h) = (40, 30);
    let nan = Point3::new(f64::NAN, f64::NAN, f64::NAN);
    let mut pts = vec![nan; w * h];
    for x in 0..w {
        pts[10 * w + x] = Point3::new(x as f64 * 0.01, 0.0, 1.5);
    }
    let cloud = OrganizedCloud::from_points(w, h, &pts, None, level_camera_pose(1.0)).unwrap();
    let dets = [
        detection(
            0,
            BoundingBox {
                x1: 0.0,
                y1: 5.0,
                x2: 40.0,
                y2: 15.0,
            },
        ),
        detection(
            0,
            BoundingBox {
                x1: 0.0,
                y1: 20.0,
                x2: 40.0,
                y2: 30.0,
            },
        ),
        detection(
            1,
            BoundingBox {
                x1: 100.0,
                y1: 100.0,
                x2: 120.0,
                y2: 110.0,
            },
        ),
    ];
    let est = estimate_grasps(&cloud, &dets, &PipelineParams::default()).unwrap();
    assert!(est.doors.is_empty() && est.handles.is_empty());
    assert_eq!(est.skipped.len(), 3);
    assert!(
        matches!(est.skipped[0].error, PerceptionError::Degenerate(_)),
        "{}",
        est.skipped[0].error
    );
    assert!(matches!(
        est.skipped[1].error,
        PerceptionError::TooFewPoints { .. }
    ));
    assert!(matches!(
        est.skipped[2].error,
        PerceptionError::BoxOutsideCloud { .. }
    ));
}

#[test]
fn vertical_normal_gives_an_error_not_a_nan_pose() {
    let n = Unit::new_normalize(Vector3::new(0.01, 0.0, 1.0));
    assert!(matches!(
        handle_frame(&Point3::new(1.0, 0.0, 1.0), &n),
        Err(PerceptionError::VerticalNormal(_))
    ));
    let nan = Unit::new_unchecked(Vector3::new(f64::NAN, 0.0, 0.0));
    assert!(handle_frame(&Point3::new(1.0, 0.0, 1.0), &nan).is_err());
}

#[test]
fn handle_frame_matches_the_thesis_rotation() {
    // R = [(0,0,1) (a_y,−a_x,0) (a_x,a_y,0)] for a door normal a in the floor plane.
    let a = Vector3::new(0.6, 0.8, 0.0);
    let h = handle_frame(&Point3::new(1.0, 2.0, 0.9), &Unit::new_normalize(a)).unwrap();
    let m = h.rotation.to_rotation_matrix();
    let expected = nalgebra::Matrix3::new(0.0, 0.8, 0.6, 0.0, -0.6, 0.8, 1.0, 0.0, 0.0);
    assert!((m.matrix() - expected).norm() < 1e-12);
    let g = grasp_pose(&h, HandleOrientation::Horizontal, 0.07);
    assert!((g.translation.vector - (Vector3::new(1.0, 2.0, 0.9) - a * 0.07)).norm() < 1e-12);
    assert!((g.rotation * Vector3::x() - Vector3::new(0.8, -0.6, 0.0)).norm() < 1e-12);
}
