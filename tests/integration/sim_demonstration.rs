//! Demonstration mode: a person opens a door along its true motion while the robot watches.

use crate::sim_support::sim;
use futures::executor::block_on;
use jamb::backends::sim::{Label, SimError};

const WORLD: &str = include_str!("../../config/worlds/single_door.yaml");

#[test]
fn a_demonstrated_opening_moves_the_door_and_shows_in_the_frames() {
    let sim = sim(WORLD);
    let truth = sim.ground_truth();
    let robot = sim.robot();
    assert!(truth.door("door").unwrap().latched);
    sim.start_demonstration("door", 1.2, 2.0).unwrap();
    block_on(async {
        let mut angles = Vec::new();
        let mut panel_pixels = Vec::new();
        let mut handle_heights = Vec::new();
        for _ in 0..5 {
            robot.clock.sleep(0.5).await.unwrap();
            let door = truth.door("door").unwrap();
            angles.push(door.position);
            handle_heights.push(door.grip_centre.z);
            let _frame = robot.camera.capture().await.unwrap();
            let labels = truth.render_labelled(false, 0).labels;
            panel_pixels.push(labels.iter().filter(|l| **l == Label::Panel(0)).count());
        }
        assert!(angles.windows(2).all(|w| w[1] >= w[0]), "{angles:?}");
        assert!(
            (angles[3] - 1.2).abs() < 1e-9,
            "reaches the target at 2 s: {angles:?}"
        );
        assert!((angles[0] - 0.0).abs() > 0.05 && angles[0] < 1.2);
        // The handle moves with the door (a horizontal arc: its height stays).
        assert!(handle_heights
            .windows(2)
            .all(|w| (w[1] - w[0]).abs() < 1e-9));
        // Swinging open towards the camera, the panel covers ever fewer pixels face-on.
        assert_ne!(panel_pixels[0], panel_pixels[3], "{panel_pixels:?}");
        let door = truth.door("door").unwrap();
        assert!(door.open && !door.latched);
    });
}

#[test]
fn demonstrations_need_a_known_door_and_a_duration() {
    let sim = sim(WORLD);
    assert!(matches!(
        sim.start_demonstration("gate", 1.0, 1.0),
        Err(SimError::UnknownDoor(_))
    ));
    assert!(matches!(
        sim.start_demonstration("door", 1.0, 0.0),
        Err(SimError::Invalid(_))
    ));
    assert!(matches!(
        sim.start_demonstration("door", f64::NAN, 1.0),
        Err(SimError::Invalid(_))
    ));
}
