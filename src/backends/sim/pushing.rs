//! Doors the robot pushes without holding them: a hinged panel that the robot's shapes cut
//! into turns, the short way, until it clears them (within its limits). A door its closer
//! swings back against the robot is held off the same way, so it closes behind the robot
//! once the robot has passed. A panel that cannot turn clear (shut against its frame, at its
//! limit, latched) stays where it is, and the contact log sees the collision.

use parry3d_f64::shape::SharedShape;

use super::state::SimState;
use super::world::DoorKind;
use crate::robot::collision::WorldObject;

/// How often pushes are resolved (µs of simulated time).
pub const PERIOD_US: u64 = 5_000;
/// Angle increment of the search for a clear panel (rad).
const SEARCH_STEP: f64 = 0.5 * std::f64::consts::PI / 180.0;
/// Largest turn one push resolves (rad): more is a collision, not a push.
const MAX_TURN: f64 = 0.35;

/// The panel of door `i` at opening `x`, as a collision object.
fn panel(state: &SimState, i: usize, x: f64) -> WorldObject {
    let d = &state.doors[i];
    let pose = d.panel_pose(x) * nalgebra::Translation3::new(-d.thickness / 2.0, 0.0, 0.0);
    WorldObject {
        name: d.name.clone(),
        pose,
        shape: SharedShape::cuboid(d.thickness / 2.0, d.width / 2.0, d.height / 2.0),
    }
}

/// Turns every unheld, unlatched hinged panel the robot cuts into until it clears.
pub fn push_doors(state: &mut SimState) {
    let held = state.grasp.map(|g| g.door);
    let candidates: Vec<usize> = (0..state.doors.len())
        .filter(|&i| {
            Some(i) != held
                && state.doors[i].kind == DoorKind::Revolute
                && !state.door_states[i].latched
        })
        .collect();
    if candidates.is_empty() {
        return;
    }
    if state
        .contacts
        .model_mut()
        .set_link_poses(&state.link_poses)
        .is_err()
    {
        return;
    }
    for i in candidates {
        let x = state.door_states[i].position;
        let touching = |state: &SimState, x: f64| {
            !state
                .contacts
                .model()
                .world_contacts(std::slice::from_ref(&panel(state, i, x)))
                .is_empty()
        };
        if !touching(state, x) {
            continue;
        }
        let limit = state.doors[i].limit;
        let steps = (MAX_TURN / SEARCH_STEP).ceil() as usize;
        let clear = (1..=steps).find_map(|k| {
            let turn = k as f64 * SEARCH_STEP;
            [x + turn, x - turn]
                .into_iter()
                .find(|&to| (0.0..=limit).contains(&to) && !touching(state, to))
        });
        if let Some(to) = clear {
            state.door_states[i].position = to;
        }
    }
}
