//! The chain collision checker agrees with the robot's collision model (its bounding-sphere
//! shortcuts only skip pairs that cannot touch), honours ignored links, and checks segments.

use jamb::manipulation::{ChainCollisionChecker, CollisionCheckParams, CollisionWorld};
use jamb::robot::interface::frames;
use jamb::robot::{hsr, KinematicChain, RobotModel};
use nalgebra::{Isometry3, UnitQuaternion, Vector3};
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;

const HSR: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/urdf/hsrb.urdf");

fn shelf() -> CollisionWorld {
    let mut world = CollisionWorld::new();
    world
        .add_box(
            "shelf_board",
            Isometry3::translation(0.75, 0.0, 0.65),
            Vector3::new(0.6, 1.0, 0.03),
        )
        .unwrap();
    world
}

fn world() -> CollisionWorld {
    let mut world = shelf();
    world
        .add_box(
            "slanted_panel",
            Isometry3::from_parts(
                Vector3::new(0.5, -0.4, 0.9).into(),
                UnitQuaternion::from_euler_angles(0.3, 0.2, 0.8),
            ),
            Vector3::new(0.04, 0.8, 1.2),
        )
        .unwrap();
    world
}

#[test]
fn checker_agrees_with_the_collision_model_on_random_configurations() {
    let model = RobotModel::from_urdf_file(HSR).unwrap();
    let chain = KinematicChain::new(&model, frames::ODOM, frames::HAND_PALM).unwrap();
    let q_rest = hsr::folded_configuration(&model).unwrap();
    let mut reference = hsr::collision_model(&model).unwrap();
    let mut checker = ChainCollisionChecker::new(
        &model,
        reference.clone(),
        chain.clone(),
        &q_rest,
        world(),
        CollisionCheckParams::default(),
    )
    .unwrap();
    let mut rng = ChaCha8Rng::seed_from_u64(11);
    let (mut world_hits, mut self_hits) = (0, 0);
    let mut q_model = q_rest.clone();
    for _ in 0..400 {
        let q: Vec<f64> = (0..chain.dof())
            .map(|j| match j {
                0 | 1 => rng.random_range(-0.3..0.3),
                2 => rng.random_range(-1.0..1.0),
                _ => rng.random_range(chain.lower[j]..=chain.upper[j]),
            })
            .collect();
        chain.insert(&q, &mut q_model).unwrap();
        reference.update(&model, &q_model).unwrap();
        let world_hit = reference
            .first_world_collision(world().objects(), 0.0)
            .is_some();
        let self_hit = reference.first_self_collision(0.0).is_some();
        world_hits += usize::from(world_hit);
        self_hits += usize::from(self_hit);
        assert_eq!(checker.is_free(&q), !world_hit && !self_hit, "{q:?}");
    }
    eprintln!("{world_hits} world and {self_hits} self collisions in 400 configurations");
    assert!(world_hits > 20 && self_hits > 10 && world_hits + self_hits < 390);
    assert_eq!(checker.checks(), 400);
}

#[test]
fn ignored_links_and_segments() {
    let model = RobotModel::from_urdf_file(HSR).unwrap();
    let chain = KinematicChain::new(&model, frames::ODOM, frames::HAND_PALM).unwrap();
    let q_rest = hsr::folded_configuration(&model).unwrap();
    let mut q = vec![0.0; chain.dof()];
    chain.extract(&q_rest, &mut q).unwrap();
    let mut boxed = CollisionWorld::new();
    // A 1 cm cube at the centre of a hand shape.
    let mut checker = ChainCollisionChecker::new(
        &model,
        hsr::collision_model(&model).unwrap(),
        chain.clone(),
        &q_rest,
        CollisionWorld::new(),
        CollisionCheckParams::default(),
    )
    .unwrap();
    let mut reference = hsr::collision_model(&model).unwrap();
    reference.update(&model, &q_rest).unwrap();
    let hand_shape = reference
        .shapes
        .iter()
        .find(|s| reference.link_names[s.link].starts_with("hand_"))
        .expect("the hand has primitive shapes");
    let centre = (reference.link_poses()[hand_shape.link] * hand_shape.local).translation;
    boxed
        .add_box(
            "cube",
            Isometry3::from_parts(centre, UnitQuaternion::identity()),
            Vector3::repeat(0.01),
        )
        .unwrap();
    checker.set_world(boxed);
    let hit = checker
        .first_collision(&q)
        .unwrap()
        .expect("the cube is inside the hand");
    assert!(
        hit.first.starts_with("hand_") || hit.first.starts_with("wrist_"),
        "{hit:?}"
    );
    let hand_links: Vec<&str> = model
        .links
        .iter()
        .map(|l| l.name.as_str())
        .filter(|n| n.starts_with("hand_") || n.starts_with("wrist_"))
        .collect();
    checker.ignore_world_contacts(&hand_links).unwrap();
    assert!(checker.is_free(&q));
    assert!(checker.ignore_world_contacts(&["no_such_link"]).is_err());
    // Bad configurations are not free, and count as errors when asked directly.
    assert!(!checker.is_free(&q[..4]));
    assert!(checker.first_collision(&[f64::NAN; 8]).is_err());
    // A segment through the board is caught between free endpoints: the arm swinging down
    // from folded to stretched ahead under the board.
    let mut checker = ChainCollisionChecker::new(
        &model,
        hsr::collision_model(&model).unwrap(),
        chain.clone(),
        &q_rest,
        shelf(),
        CollisionCheckParams::default(),
    )
    .unwrap();
    let mut below = q.clone();
    let above = q.clone();
    let flex = chain.variable_index("arm_flex_joint").unwrap();
    below[flex] = -1.57;
    below[chain.variable_index("wrist_flex_joint").unwrap()] = 0.0;
    let lift = chain.variable_index("arm_lift_joint").unwrap();
    below[lift] = 0.1;
    assert!(
        checker.is_free(&below),
        "{:?}",
        checker.first_collision(&below)
    );
    assert!(
        checker.is_free(&above),
        "{:?}",
        checker.first_collision(&above)
    );
    assert!(!checker.segment_is_free(&below, &above));
}
