//! Doors that close by themselves, on the simulator: `open_door` feels the closer's pull
//! after the opening and ends holding such a door open, and `release_door` lets it go; a
//! door held only by its friction is let go at once. The simulator's truth only scores.

use jamb::backends::sim::SimBackend;
use jamb::mission::{Executive, MissionReport, Outcome, Params, RunOptions};

use super::sim_support::world_executive;

/// The single-door world with a closing spring of `spring` N·m/rad and no random slips.
fn world(spring: f64) -> String {
    let root = std::path::Path::new(env!("CARGO_MANIFEST_DIR"));
    let text = std::fs::read_to_string(root.join("config/worlds/single_door.yaml")).unwrap();
    assert!(text.contains("spring: 0.5"), "the world file changed");
    text.replace("spring: 0.5", &format!("spring: {spring}"))
        .replace(
            "seed: 7\n",
            "seed: 7\ngripper: { slip_rate_per_metre: 0.0 }\n",
        )
}

fn run(exec: &Executive, tree: &str) -> MissionReport {
    run_with(exec, tree, Params::new())
}

fn run_with(exec: &Executive, tree: &str, params: Params) -> MissionReport {
    tokio::runtime::Builder::new_current_thread()
        .enable_all()
        .build()
        .unwrap()
        .block_on(exec.run_with(tree, params, RunOptions::default()))
        .unwrap()
}

fn door_angle(sim: &SimBackend) -> f64 {
    sim.ground_truth().door("door").unwrap().position
}

#[test]
fn a_self_closing_door_is_held_open_until_it_is_released() {
    let (exec, sim) = world_executive(&world(2.5), "closer-held");
    let opened = run(&exec, "open_door");
    eprintln!("{}", opened.summary());
    assert_eq!(opened.outcome, Outcome::Success, "{}", opened.summary());
    assert_eq!(opened.self_closing, Some(true), "{}", opened.summary());
    assert_eq!(opened.holding_at_end, Some(true), "{}", opened.summary());
    let held = door_angle(&sim);
    assert!(held > 1.2, "held at {:.2} rad", held);
    assert_eq!(
        sim.ground_truth().compliance(),
        None,
        "the door is held with a stiff hand"
    );
    let door = opened.door.as_ref().expect("the door is recorded");
    assert_eq!(door.self_closing, Some(true));

    let released = run(&exec, "release_door");
    eprintln!("{}", released.summary());
    assert_eq!(released.outcome, Outcome::Success, "{}", released.summary());
    assert_eq!(released.holding_at_end, Some(false));
    let after = door_angle(&sim);
    assert!(
        after < held - 0.2,
        "the released door swings shut: {held:.2} -> {after:.2} rad"
    );
}

#[test]
fn a_door_held_by_its_friction_is_let_go() {
    let (exec, sim) = world_executive(&world(0.5), "closer-friction");
    let report = run(&exec, "open_door");
    eprintln!("{}", report.summary());
    assert_eq!(report.outcome, Outcome::Success, "{}", report.summary());
    assert_eq!(report.self_closing, Some(false), "{}", report.summary());
    assert_eq!(report.holding_at_end, Some(false));
    assert!(door_angle(&sim) > 1.2);
}

/// A fridge 1.1 m ahead whose door pulls itself shut with about 4 N at the handle at 80°.
fn fridge_world() -> String {
    "name: fridge-closer\nseed: 11\nroom: { min: [-1.5, -2.0], max: [2.5, 2.0], height: 2.5 }\n\
     gripper: { slip_rate_per_metre: 0.0 }\n\
     robot:\n  joints: { head_tilt_joint: -0.35, wrist_flex_joint: -1.57 }\n\
     doors:\n  - name: door\n    kind: revolute\n    pose: { xyz: [1.1, 0.0, 0.85], yaw_deg: 180 }\n\
     \x20   panel: { width: 0.6, height: 1.7, thickness: 0.05 }\n    colour: [240, 240, 242]\n\
     \x20   hinge: right\n    opens: pull\n    limit_deg: 120\n\
     \x20   handle: { type: bar, orientation: vertical, position: [-0.26, 0.2], length: 0.3, standoff: 0.04 }\n\
     \x20   friction: 0.5\n    spring: 2.0\n    body: { depth: 0.6, colour: [240, 240, 242] }\n"
        .to_string()
}

#[test]
fn a_self_closing_fridge_is_held_open() {
    let (exec, sim) = world_executive(&fridge_world(), "closer-fridge");
    let params: Params = [("door_class".to_string(), "refrigerator door".into())]
        .into_iter()
        .collect();
    let report = run_with(&exec, "open_door", params);
    eprintln!("{}", report.summary());
    assert_eq!(report.outcome, Outcome::Success, "{}", report.summary());
    assert_eq!(report.self_closing, Some(true), "{}", report.summary());
    assert_eq!(report.holding_at_end, Some(true));
    assert!(
        door_angle(&sim) > 1.2,
        "held at {:.2} rad",
        door_angle(&sim)
    );
}
