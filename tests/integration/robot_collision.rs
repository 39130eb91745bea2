//! Collision checking: the arm pushed through a door panel is detected, the folded arm is
//! free, self-collisions are found while adjacent links are skipped, and distances give
//! margins.

use jamb::robot::collision::{CollisionModel, WorldObject};
use jamb::robot::{hsr, RobotModel};
use nalgebra::{Isometry3, Vector3};

const HSR: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/urdf/hsrb.urdf");

fn door_at(x: f64) -> WorldObject {
    // A 0.9 m wide, 2 m tall, 40 mm thick door panel facing the robot.
    WorldObject::cuboid(
        "door_panel",
        Isometry3::translation(x, 0.0, 1.0),
        Vector3::new(0.04, 0.9, 2.0),
    )
    .unwrap()
}

fn walls() -> Vec<WorldObject> {
    vec![
        WorldObject::cuboid(
            "wall_left",
            Isometry3::translation(0.0, 1.5, 1.25),
            Vector3::new(4.0, 0.1, 2.5),
        )
        .unwrap(),
        WorldObject::cuboid(
            "wall_right",
            Isometry3::translation(0.0, -1.5, 1.25),
            Vector3::new(4.0, 0.1, 2.5),
        )
        .unwrap(),
    ]
}

fn set(model: &RobotModel, q: &mut [f64], name: &str, value: f64) {
    q[model.variable_id(name).unwrap()] = value;
}

#[test]
fn folded_arm_is_collision_free() {
    let model = RobotModel::from_urdf_file(HSR).unwrap();
    let mut collision = hsr::collision_model(&model).unwrap();
    let q = hsr::folded_configuration(&model).unwrap();
    let mut world = walls();
    world.push(door_at(0.8));
    collision.update(&model, &q).unwrap();
    assert_eq!(collision.first_self_collision(0.0), None);
    assert_eq!(collision.first_world_collision(&world, 0.0), None);
    assert!(collision.is_free(&model, &q, &world, 0.01).unwrap());
}

#[test]
fn arm_through_door_panel_is_detected() {
    let model = RobotModel::from_urdf_file(HSR).unwrap();
    let mut collision = hsr::collision_model(&model).unwrap();
    let mut q = hsr::folded_configuration(&model).unwrap();
    // Arm stretched forward horizontally at shoulder height 0.6 m: it reaches about 0.75 m.
    set(&model, &mut q, "arm_lift_joint", 0.26);
    set(
        &model,
        &mut q,
        "arm_flex_joint",
        -std::f64::consts::FRAC_PI_2,
    );
    set(&model, &mut q, "arm_roll_joint", 0.0);
    set(&model, &mut q, "wrist_flex_joint", 0.0);
    let door = [door_at(0.55)];
    collision.update(&model, &q).unwrap();
    let hit = collision
        .first_world_collision(&door, 0.0)
        .expect("arm crosses the door panel");
    assert_eq!(hit.second, "door_panel");
    assert!(
        hit.first.starts_with("arm_")
            || hit.first.starts_with("wrist_")
            || hit.first.starts_with("hand_"),
        "{}",
        hit.first
    );
    assert_eq!(collision.first_self_collision(0.0), None);
    // Moving the door out of reach clears it.
    assert!(collision.is_free(&model, &q, &[door_at(1.2)], 0.0).unwrap());
}

#[test]
fn distance_query_gives_margins() {
    let model = RobotModel::from_urdf_file(HSR).unwrap();
    let mut collision = hsr::collision_model(&model).unwrap();
    let q = hsr::folded_configuration(&model).unwrap();
    collision.update(&model, &q).unwrap();
    let door = [door_at(1.0)];
    // The base (radius 0.215 m) is the front-most part: the gap is 1.0 − 0.02 − 0.215.
    let nearest = collision.min_world_distance(&door).unwrap();
    assert!((nearest.distance - 0.765).abs() < 1e-6, "{nearest:?}");
    assert_eq!(nearest.first, "base_link");
    assert!(collision.first_world_collision(&door, 0.7).is_none());
    assert!(collision.first_world_collision(&door, 0.8).is_some());
    assert!(collision.min_self_distance().unwrap().distance > 0.0);
}

#[test]
fn self_collision_is_found_and_adjacent_links_are_skipped() {
    let model = RobotModel::from_urdf_file(HSR).unwrap();
    let mut collision = hsr::collision_model(&model).unwrap();
    let mut q = hsr::folded_configuration(&model).unwrap();
    // Lift down and the arm flexed fully down and back drives it into the base.
    set(&model, &mut q, "arm_flex_joint", -2.62);
    set(&model, &mut q, "wrist_flex_joint", 0.0);
    collision.update(&model, &q).unwrap();
    let hit = collision
        .first_self_collision(0.0)
        .expect("arm hits the base");
    assert!(
        [hit.first.as_str(), hit.second.as_str()].contains(&"base_link"),
        "{hit:?}"
    );

    // The shoulder sits on the base's column (adjacent): never checked.
    let unfiltered = CollisionModel::new(&model);
    let base = model.link_id("base_link").unwrap();
    let shoulder = model.link_id("arm_lift_link").unwrap();
    let checked = |c: &CollisionModel, a: usize, b: usize| {
        c.self_pairs.iter().any(|&(i, j)| {
            let (x, y) = (c.shapes[i].link, c.shapes[j].link);
            (x == a && y == b) || (x == b && y == a)
        })
    };
    assert!(!checked(&unfiltered, base, shoulder));
    // The wrist roll body and the wrist flex body are adjacent through geometry-less frames.
    assert!(!checked(
        &unfiltered,
        model.link_id("wrist_flex_link").unwrap(),
        model.link_id("wrist_roll_link").unwrap()
    ));
    assert!(checked(
        &unfiltered,
        base,
        model.link_id("arm_flex_link").unwrap()
    ));
    let torso = model.link_id("torso_lift_link").unwrap();
    let head = model.link_id("head_tilt_link").unwrap();
    assert!(checked(&unfiltered, torso, head) && !checked(&collision, torso, head));
}

#[test]
fn world_objects_refuse_bad_sizes() {
    assert!(
        WorldObject::cuboid("bad", Isometry3::identity(), Vector3::new(0.0, 1.0, 1.0)).is_err()
    );
    assert!(WorldObject::cuboid(
        "nan",
        Isometry3::identity(),
        Vector3::new(f64::NAN, 1.0, 1.0)
    )
    .is_err());
}

#[test]
fn reference_model_meshes_are_skipped() {
    let reference = concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../shared/data/urdf/hsrb4s.urdf"
    );
    if !std::path::Path::new(reference).exists() {
        println!("skipping: reference URDF {reference} is absent");
        return;
    }
    let model = RobotModel::from_urdf_file(reference).unwrap();
    let collision = CollisionModel::new(&model);
    // 18 mesh collisions are skipped; the 3 cylinders and 2 spheres are kept.
    assert_eq!(collision.skipped_meshes, 18, "{collision:?}");
    assert_eq!(collision.shapes.len(), 5);
}
