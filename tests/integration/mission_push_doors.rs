//! Doors that open away from the robot, on the simulator: `open_door` finds that a lever or
//! knob door on either hinge side resists the pull and gives way to a push, pushes it open
//! with the handle held (the base following the arm), records the direction, and pushes a
//! door it knows from the start. The simulator's truth only scores.

use jamb::backends::sim::SimBackend;
use jamb::learning::OpenDirection;
use jamb::mission::{Executive, MissionReport, Outcome, Params, RunOptions};

use super::sim_support::{executive_in, world_executive};

#[derive(Clone, Copy, Debug)]
enum Handle {
    Lever,
    Knob,
}

/// The single-door world, its door opening away (push) on `hinge` with `handle`, latched,
/// no random slips.
fn push_world(hinge: &str, handle: Handle) -> String {
    let root = std::path::Path::new(env!("CARGO_MANIFEST_DIR"));
    let text = std::fs::read_to_string(root.join("config/worlds/single_door.yaml")).unwrap();
    let lever =
        "handle: { type: lever, orientation: horizontal, position: [-0.37, -0.05], length: 0.12 }";
    assert!(
        text.contains(lever) && text.contains("hinge: right"),
        "the world file changed"
    );
    // The handle sits near the edge opposite the hinge (door frame y runs to the right).
    let y = if hinge == "right" { -0.37 } else { 0.37 };
    let handle = match handle {
        Handle::Lever => format!(
            "handle: {{ type: lever, orientation: horizontal, position: [{y}, -0.05], length: 0.12 }}"
        ),
        Handle::Knob => format!(
            "handle: {{ type: knob, orientation: horizontal, position: [{y}, -0.05], length: 0.06 }}"
        ),
    };
    text.replace("opens: pull", "opens: push")
        .replace("hinge: right", &format!("hinge: {hinge}"))
        .replace(lever, &handle)
        .replace(
            "seed: 7\n",
            "seed: 7\ngripper: { slip_rate_per_metre: 0.0 }\n",
        )
}

fn run(exec: &Executive) -> MissionReport {
    tokio::runtime::Builder::new_current_thread()
        .enable_all()
        .build()
        .unwrap()
        .block_on(exec.run_with("open_door", Params::new(), RunOptions::default()))
        .unwrap()
}

fn door_angle(sim: &SimBackend) -> f64 {
    sim.ground_truth().door("door").unwrap().position
}

fn assert_pushed_open(report: &MissionReport, sim: &SimBackend, what: &str) {
    eprintln!("{what}:\n{}", report.summary());
    assert_eq!(
        report.outcome,
        Outcome::Success,
        "{what}: {}",
        report.summary()
    );
    assert_eq!(report.opens, Some(OpenDirection::Push), "{what}");
    let angle = door_angle(sim);
    assert!(angle > 0.9 * 1.4, "{what}: the door is open {angle:.2} rad");
    let door = report.door.as_ref().expect("the door is recorded");
    assert_eq!(door.opens, Some(OpenDirection::Push), "{what}");
}

#[test]
fn lever_and_knob_push_doors_open_on_either_hinge_side() {
    for hinge in ["left", "right"] {
        for handle in [Handle::Lever, Handle::Knob] {
            let what = format!("{handle:?} push door hinged {hinge}");
            let name = format!("push-{hinge}-{handle:?}");
            let (exec, sim) = world_executive(&push_world(hinge, handle), &name);
            let report = run(&exec);
            assert_pushed_open(&report, &sim, &what);
            assert_eq!(
                report.first_way_resisted,
                Some(true),
                "{what}: pulled first"
            );
        }
    }
}

#[test]
fn a_known_push_door_is_pushed_from_the_start() {
    let world = push_world("right", Handle::Lever);
    let data = std::env::temp_dir().join(format!("jamb-push-known-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&data);
    std::fs::create_dir_all(&data).unwrap();
    let (exec, sim) = executive_in(&world, &data);
    let first = run(&exec);
    assert_pushed_open(&first, &sim, "first visit");
    assert_eq!(first.first_way_resisted, Some(true));
    drop(exec);
    // Back at the door, shut again: the map says it is pushed.
    let (exec, sim) = executive_in(&world, &data);
    let again = run(&exec);
    assert_pushed_open(&again, &sim, "second visit");
    assert_eq!(
        again.first_way_resisted,
        Some(false),
        "the known push door is pushed first: {}",
        again.summary()
    );
    let _ = std::fs::remove_dir_all(&data);
}

#[test]
fn a_self_closing_push_door_is_held_open() {
    let world = push_world("left", Handle::Lever).replace("spring: 0.5", "spring: 2.5");
    let (exec, sim) = world_executive(&world, "push-closer");
    let report = run(&exec);
    assert_pushed_open(&report, &sim, "self-closing push door");
    assert_eq!(report.self_closing, Some(true), "{}", report.summary());
    assert_eq!(report.holding_at_end, Some(true), "{}", report.summary());
}
