//! The URDF loader accepts any well-formed tree and gives typed errors for bad files.

use jamb::robot::kinematics::{forward_kinematics, link_pose};
use jamb::robot::{JointKind, KinematicChain, ModelError, RobotModel};
use rand::SeedableRng;
use rand_chacha::ChaCha8Rng;

const OURS: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/urdf/hsrb.urdf");
const ARM7: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/urdf/arm7.urdf");

fn robot(body: &str) -> String {
    format!("<robot name=\"t\">{body}</robot>")
}

#[test]
fn loads_all_joint_kinds_and_mimics() {
    let text = robot(
        r#"<link name="a"/><link name="b"/><link name="c"/><link name="d"/><link name="e"/>
        <joint name="j1" type="revolute"><parent link="a"/><child link="b"/>
          <axis xyz="0 0 2"/><limit lower="-1" upper="1" effort="1" velocity="1"/></joint>
        <joint name="j2" type="prismatic"><parent link="b"/><child link="c"/>
          <origin xyz="0 0 1"/><axis xyz="1 0 0"/><limit lower="0" upper="0.5" effort="1" velocity="1"/></joint>
        <joint name="j3" type="continuous"><parent link="c"/><child link="d"/><axis xyz="0 1 0"/></joint>
        <joint name="j4" type="revolute"><parent link="d"/><child link="e"/>
          <axis xyz="0 0 1"/><limit lower="-3" upper="3" effort="1" velocity="1"/>
          <mimic joint="j1" multiplier="2" offset="0.1"/></joint>"#,
    );
    let m = RobotModel::from_urdf_str(&text).unwrap();
    assert_eq!(m.dof(), 3);
    assert_eq!(
        m.joints[m.joint_id("j3").unwrap()].kind,
        JointKind::Continuous
    );
    assert!((m.joints[m.joint_id("j1").unwrap()].axis.z - 1.0).abs() < 1e-15);
    let q = [0.3, 0.2, 0.0];
    let e = link_pose(&m, &q, m.link_id("e").unwrap()).unwrap();
    let d = link_pose(&m, &q, m.link_id("d").unwrap()).unwrap();
    // e is rotated from d about z by 2·0.3 + 0.1.
    assert!(((d.rotation.inverse() * e.rotation).angle() - 0.7).abs() < 1e-12);
    let chain = KinematicChain::new(&m, "a", "e").unwrap();
    assert_eq!(chain.dof(), 3);
}

#[test]
fn malformed_inputs_are_typed_errors() {
    assert!(matches!(
        RobotModel::from_urdf_str("<robot"),
        Err(ModelError::Parse(_))
    ));
    let missing = robot(
        r#"<link name="a"/><joint name="j" type="fixed"><parent link="a"/><child link="zz"/></joint>"#,
    );
    assert!(
        matches!(RobotModel::from_urdf_str(&missing), Err(ModelError::MissingLink(n)) if n == "zz")
    );
    let two_roots = robot(r#"<link name="a"/><link name="b"/>"#);
    assert!(matches!(
        RobotModel::from_urdf_str(&two_roots),
        Err(ModelError::NotATree(_))
    ));
    let cycle = robot(
        r#"<link name="r"/><link name="a"/><link name="b"/>
        <joint name="j1" type="fixed"><parent link="a"/><child link="b"/></joint>
        <joint name="j2" type="fixed"><parent link="b"/><child link="a"/></joint>"#,
    );
    assert!(matches!(
        RobotModel::from_urdf_str(&cycle),
        Err(ModelError::NotATree(_))
    ));
    let zero_axis = robot(
        r#"<link name="a"/><link name="b"/><joint name="j" type="continuous"><parent link="a"/><child link="b"/><axis xyz="0 0 0"/></joint>"#,
    );
    assert!(matches!(
        RobotModel::from_urdf_str(&zero_axis),
        Err(ModelError::BadJoint { .. })
    ));
    let inverted = robot(
        r#"<link name="a"/><link name="b"/><joint name="j" type="revolute"><parent link="a"/><child link="b"/><limit lower="1" upper="-1" effort="1" velocity="1"/></joint>"#,
    );
    assert!(matches!(
        RobotModel::from_urdf_str(&inverted),
        Err(ModelError::BadJoint { .. })
    ));
    let bad_mimic = robot(
        r#"<link name="a"/><link name="b"/><joint name="j" type="continuous"><parent link="a"/><child link="b"/><mimic joint="nope"/></joint>"#,
    );
    assert!(matches!(
        RobotModel::from_urdf_str(&bad_mimic),
        Err(ModelError::BadJoint { .. })
    ));
    let bad_box = robot(
        r#"<link name="a"><collision><geometry><box size="0 1 1"/></geometry></collision></link>"#,
    );
    assert!(matches!(
        RobotModel::from_urdf_str(&bad_box),
        Err(ModelError::BadGeometry { .. })
    ));
    assert!(matches!(
        RobotModel::from_urdf_file("/nonexistent.urdf"),
        Err(ModelError::Parse(_))
    ));
}

#[test]
fn chains_must_connect() {
    let m = RobotModel::from_urdf_file(OURS).unwrap();
    let err = KinematicChain::new(&m, "hand_palm_link", "base_link").unwrap_err();
    assert!(matches!(err, ModelError::NotConnected { .. }));
    let err = KinematicChain::new(&m, "head_tilt_link", "hand_palm_link").unwrap_err();
    assert!(matches!(err, ModelError::NotConnected { .. }));
    assert!(matches!(
        KinematicChain::new(&m, "odom", "nope"),
        Err(ModelError::MissingLink(_))
    ));
    assert!(forward_kinematics(&m, &[0.0]).is_err());
    let mut q = m.neutral_configuration();
    q[0] = f64::NAN;
    assert!(matches!(
        forward_kinematics(&m, &q),
        Err(ModelError::BadConfiguration(_))
    ));
}

#[test]
fn chain_forward_kinematics_equals_tree_forward_kinematics() {
    for (path, base, tip) in [
        (OURS, "odom", "hand_palm_link"),
        (OURS, "base_footprint", "head_rgbd_sensor_link"),
        (ARM7, "arm7_link0", "arm7_hand_tcp"),
    ] {
        let m = RobotModel::from_urdf_file(path).unwrap();
        let chain = KinematicChain::new(&m, base, tip).unwrap();
        let (b, t) = (m.link_id(base).unwrap(), m.link_id(tip).unwrap());
        let mut rng = ChaCha8Rng::seed_from_u64(3);
        let mut qc = vec![0.0; chain.dof()];
        for _ in 0..200 {
            let q = m.random_configuration(&mut rng);
            let poses = forward_kinematics(&m, &q).unwrap();
            chain.extract(&q, &mut qc).unwrap();
            let expected = poses[b].inverse() * poses[t];
            let got = chain.forward(&qc).unwrap();
            assert!(
                (expected.to_homogeneous() - got.to_homogeneous())
                    .abs()
                    .max()
                    < 1e-12
            );
        }
    }
}

#[test]
fn hsr_whole_body_chain_has_the_documented_joints() {
    let m = RobotModel::from_urdf_file(OURS).unwrap();
    let chain = KinematicChain::new(&m, "odom", "hand_palm_link").unwrap();
    assert_eq!(chain.names, jamb::robot::hsr::WHOLE_BODY_JOINTS.to_vec());
}

#[test]
fn frame_tree_lookups_match_forward_kinematics() {
    let m = RobotModel::from_urdf_file(OURS).unwrap();
    let mut rng = ChaCha8Rng::seed_from_u64(21);
    let q = m.random_configuration(&mut rng);
    let tree = jamb::robot::kinematics::frame_tree(&m, &q).unwrap();
    let poses = forward_kinematics(&m, &q).unwrap();
    let (cam, palm) = (
        m.link_id("head_rgbd_sensor_link").unwrap(),
        m.link_id("hand_palm_link").unwrap(),
    );
    let expected = poses[cam].inverse() * poses[palm];
    let got = tree
        .lookup("hand_palm_link", "head_rgbd_sensor_link")
        .unwrap();
    assert!(
        (expected.to_homogeneous() - got.to_homogeneous())
            .abs()
            .max()
            < 1e-12
    );
}
