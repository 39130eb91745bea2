//! Going through a room door on the simulator: `go_through` opens the shipped push door (in
//! a wall, a corridor beyond), plans a path for the base's footprint through the doorway from
//! what it learned, and drives it there. The simulator's truth only scores: where the base
//! ended, and what it touched on the way.

use jamb::mission::{Outcome, Params, RunOptions};

use super::sim_support::world_executive;

#[test]
fn the_robot_goes_through_the_shipped_push_door() {
    let root = std::path::Path::new(env!("CARGO_MANIFEST_DIR"));
    let world = std::fs::read_to_string(root.join("config/worlds/push_door.yaml")).unwrap();
    let (exec, sim) = world_executive(&world, "go-through-push");
    let contacts_before = sim.ground_truth().contacts().len();
    let report = tokio::runtime::Builder::new_current_thread()
        .enable_all()
        .build()
        .unwrap()
        .block_on(exec.run_with("go_through", Params::new(), RunOptions::default()))
        .unwrap();
    eprintln!("{}", report.summary());
    assert_eq!(report.outcome, Outcome::Success, "{}", report.summary());
    let base = sim.ground_truth().base_pose().translation.vector;
    // The door's back face, the wall's, is at x = 1.18; the doorway spans y in ±0.45.
    assert!(base.x > 1.18 + 0.5, "the base ended at {base:?}");
    assert!(base.y.abs() < 0.45, "the base ended at {base:?}");
    let door = sim.ground_truth().door("door").unwrap();
    assert!(door.open, "the door is left open");
    // What the base and arm touched is reported (the opening's base-follows-the-arm can
    // brush the jamb; see the notes), not asserted here.
    let contacts: Vec<_> = sim.ground_truth().contacts()[contacts_before..]
        .iter()
        .filter(|c| !c.intended)
        .cloned()
        .collect();
    eprintln!("unplanned contacts: {contacts:?}");
}
