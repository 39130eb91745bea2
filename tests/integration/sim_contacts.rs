//! The simulator logs robot–world contacts for scoring: the base driven into a box touches
//! it once (one event however long it stays), and nothing is logged while the robot stands
//! clear.

use futures::executor::block_on;
use nalgebra::{Isometry3, Translation3, UnitQuaternion};

use crate::sim_support::{lever_door_world, sim};

/// The lever-door room with a crate 1 m to the robot's left.
fn world() -> String {
    lever_door_world(None, 1)
        + "boxes:\n  - name: crate\n    pose: { xyz: [0.0, 1.0, 0.25] }\n    size: [0.6, 0.3, 0.5]\n"
}

fn base_at(y: f64) -> Isometry3<f64> {
    Isometry3::from_parts(Translation3::new(0.0, y, 0.0), UnitQuaternion::identity())
}

#[test]
fn driving_into_a_box_is_one_unplanned_contact() {
    let sim = sim(&world());
    let robot = sim.robot();
    block_on(async {
        robot.clock.sleep(0.5).await.unwrap();
        assert!(sim.ground_truth().contacts().is_empty(), "standing clear");
        // The base (a 0.215 m disc) reaches the box's face at y = 0.85 when its centre is
        // at 0.635: driving to 0.75 runs it 11 cm into the box.
        robot.base.move_to(base_at(0.75)).await.unwrap();
        robot.clock.sleep(0.5).await.unwrap();
    });
    let contacts = sim.ground_truth().contacts();
    eprintln!("{contacts:?}");
    let on_box: Vec<_> = contacts
        .iter()
        .filter(|c| c.object == "box crate")
        .collect();
    assert_eq!(on_box.iter().filter(|c| c.link == "base_link").count(), 1);
    assert!(on_box.iter().all(|c| !c.intended));
}
