//! `urdf/hsrb.urdf` must have exactly the kinematics of Toyota's generated hsrb4s.urdf:
//! the hand palm, head RGB-D sensor and wrist F/T frames agree to 1e-9 m (and 1e-9 rad)
//! over 1,000 random in-limit configurations.

use jamb::robot::interface::frames;
use jamb::robot::kinematics::{forward_kinematics, relative_pose};
use jamb::robot::{hsr, RobotModel};
use rand::SeedableRng;
use rand_chacha::ChaCha8Rng;

const REFERENCE: &str = concat!(
    env!("CARGO_MANIFEST_DIR"),
    "/../shared/data/urdf/hsrb4s.urdf"
);
const OURS: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/urdf/hsrb.urdf");

#[test]
fn hsrb_matches_reference_forward_kinematics() {
    if !std::path::Path::new(REFERENCE).exists() {
        println!("skipping: reference URDF {REFERENCE} is absent");
        return;
    }
    let reference = RobotModel::from_urdf_file(REFERENCE).expect("reference loads");
    let ours = RobotModel::from_urdf_file(OURS).expect("urdf/hsrb.urdf loads");

    // Same joint set (ours adds only the virtual base joints) with the same properties.
    for rj in &reference.joints {
        let oj = &ours.joints[ours.joint_id(&rj.name).expect("joint present in ours")];
        assert_eq!(oj.kind, rj.kind, "{}", rj.name);
        assert_eq!(
            ours.links[oj.parent].name, reference.links[rj.parent].name,
            "{}",
            rj.name
        );
        assert_eq!(
            ours.links[oj.child].name, reference.links[rj.child].name,
            "{}",
            rj.name
        );
        assert!(
            (oj.axis.into_inner() - rj.axis.into_inner()).norm() < 1e-12,
            "{}",
            rj.name
        );
        assert!(
            (oj.origin.to_homogeneous() - rj.origin.to_homogeneous())
                .abs()
                .max()
                < 1e-12,
            "{}",
            rj.name
        );
        assert_eq!((oj.lower, oj.upper), (rj.lower, rj.upper), "{}", rj.name);
    }
    assert_eq!(ours.joints.len(), reference.joints.len() + 3);
    for name in hsr::BASE_JOINTS {
        ours.variable_id(name).expect("virtual base joint");
    }

    let links = [
        frames::HAND_PALM,
        frames::HEAD_RGBD_SENSOR_LINK,
        frames::WRIST_FT_SENSOR,
    ];
    let ref_ids: Vec<usize> = links
        .iter()
        .map(|f| reference.link_id(f).unwrap())
        .collect();
    let our_ids: Vec<usize> = links.iter().map(|f| ours.link_id(f).unwrap()).collect();
    let our_footprint = ours.link_id(frames::BASE_FOOTPRINT).unwrap();
    // Reference variable i lives at ours.variables[map[i]].
    let map: Vec<usize> = reference
        .variables
        .iter()
        .map(|v| ours.variable_id(&v.name).unwrap())
        .collect();

    let mut rng = ChaCha8Rng::seed_from_u64(7);
    let mut worst: f64 = 0.0;
    for _ in 0..1000 {
        let q_ours = ours.random_configuration(&mut rng);
        let mut q_ref = vec![0.0; reference.dof()];
        for (i, &j) in map.iter().enumerate() {
            q_ref[i] = q_ours[j];
        }
        let ref_poses = forward_kinematics(&reference, &q_ref).unwrap();
        for (k, (&ri, &oi)) in ref_ids.iter().zip(&our_ids).enumerate() {
            let expected = ref_poses[ri];
            let got = relative_pose(&ours, &q_ours, oi, our_footprint).unwrap();
            let dp = (expected.translation.vector - got.translation.vector).norm();
            let dr = expected.rotation.angle_to(&got.rotation);
            worst = worst.max(dp);
            assert!(
                dp < 1e-9 && dr < 1e-9,
                "{}: {dp:e} m, {dr:e} rad at {q_ours:?}",
                links[k]
            );
        }
    }
    println!("worst translation difference: {worst:e} m");
}

#[test]
fn virtual_base_joints_move_the_footprint() {
    let ours = RobotModel::from_urdf_file(OURS).expect("urdf/hsrb.urdf loads");
    let mut q = ours.neutral_configuration();
    q[ours.variable_id("odom_x").unwrap()] = 1.0;
    q[ours.variable_id("odom_y").unwrap()] = -2.0;
    q[ours.variable_id("odom_t").unwrap()] = std::f64::consts::FRAC_PI_2;
    let poses = forward_kinematics(&ours, &q).unwrap();
    let fp = poses[ours.link_id(frames::BASE_FOOTPRINT).unwrap()];
    assert!((fp.translation.vector - nalgebra::Vector3::new(1.0, -2.0, 0.0)).norm() < 1e-12);
    let x_axis = fp.rotation * nalgebra::Vector3::x();
    assert!((x_axis - nalgebra::Vector3::y()).norm() < 1e-12);
    // torso_lift_joint follows arm_lift_joint at half speed.
    q[ours.variable_id("arm_lift_joint").unwrap()] = 0.4;
    let poses = forward_kinematics(&ours, &q).unwrap();
    let torso = poses[ours.link_id("torso_lift_link").unwrap()];
    let base = poses[ours.link_id("base_link").unwrap()];
    assert!(((base.inverse() * torso).translation.z - (0.752 + 0.2)).abs() < 1e-12);
}
