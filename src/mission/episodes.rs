//! Randomised door-world episodes for the mission benchmark: one door in front of the robot
//! with a random kind and class, hinge side, radius (0.3–1.0 m), handle type and
//! orientation, latch direction, friction and spring (a closer on about a fifth of hinged
//! doors), opening direction (three in four room doors, a quarter of hinged doors, seen from
//! their push side), a perturbed robot start pose, camera noise and a random slip rate
//! around the thesis's.

use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;

use crate::learning::OpenDirection;

/// Which doors the episodes draw.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq, clap::ValueEnum)]
pub enum DoorSet {
    /// Doors as homes have them: push doors and closers among them.
    #[default]
    Homes,
    /// The thesis's doors: every hinged door pulled, none with a closer (the same episodes
    /// otherwise, seed for seed).
    Thesis,
    /// Room doors to go through: every door a room door 0.75–0.97 m wide, set in a wall
    /// with a corridor beyond, pushed or pulled, some with a closer.
    Doorways,
    /// The homes' episodes, seed for seed, opened only a little: hinged doors to
    /// 10°–20° ([`SHORT_TARGET_RAD`]) and drawers 5 cm ([`SHORT_TARGET_M`]). Short arcs are
    /// where the hand's positions alone cannot tell a hinge from a slide (a 10° arc bows
    /// 1–4 mm off its chord), so this set scores model selection where it is hard.
    Short,
}

/// The openings asked by [`DoorSet::Short`]: hinged (rad, drawn per episode) and drawers (m).
pub const SHORT_TARGET_RAD: std::ops::Range<f64> = 0.1745..0.3491;
pub const SHORT_TARGET_M: f64 = 0.05;

/// Where a doorway episode's far side is, for scoring an arrival: the door faces −x, its
/// back face (the wall's) in the plane `x = plane_x`, its doorway centred on `y = centre_y`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct DoorwayTruth {
    pub plane_x: f64,
    pub centre_y: f64,
    pub width: f64,
}

/// The opening asked of a door the robot is to go through (rad).
pub const GO_THROUGH_RAD: f64 = 1.5;

/// One generated episode.
#[derive(Debug, Clone, PartialEq)]
pub struct Episode {
    pub seed: u64,
    /// `door`, `cabinet door`, `refrigerator door` or `drawer`.
    pub class: &'static str,
    /// True for a hinged door, false for a drawer.
    pub revolute: bool,
    /// Hinge-to-handle radius (m) for hinged doors, at the handle's place near the free
    /// edge (a horizontal bar sits further in, so that it lies on the panel).
    pub radius: f64,
    /// The opening the tree is asked for (rad or m).
    pub target: f64,
    /// A hinged door with a closer that beats its friction: it swings shut when let go.
    pub self_closing: bool,
    /// Which way the door opens from the robot's side (drawers: pull).
    pub opens: OpenDirection,
    /// The doorway of a [`DoorSet::Doorways`] episode.
    pub doorway: Option<DoorwayTruth>,
    /// The world file's text.
    pub world: String,
}

/// The opening asked of hinged doors (rad) and of drawers (m).
pub const TARGET_RAD: f64 = 1.4;
pub const TARGET_M: f64 = 0.3;

/// The name the generated door has in the world.
pub const DOOR_NAME: &str = "door";

fn pick<'a, T>(rng: &mut ChaCha8Rng, items: &'a [T]) -> &'a T {
    &items[rng.random_range(0..items.len())]
}

/// The episode of one seed from a door set (the same seed gives the same episode).
pub fn episode(seed: u64, set: DoorSet) -> Episode {
    let mut rng = ChaCha8Rng::seed_from_u64(seed ^ 0x6570_6973_6f64_6573);
    let doorways = set == DoorSet::Doorways;
    let drawn = *pick(
        &mut rng,
        &["door", "cabinet door", "refrigerator door", "drawer"],
    );
    let class = if doorways { "door" } else { drawn };
    let revolute = class != "drawer";
    let distance = rng.random_range(1.05..1.45);
    let lateral = rng.random_range(-0.15..0.15);
    let skew = rng.random_range(-8.0..8.0);
    // A door set in a wall faces straight into the room; the robot's start is still skewed.
    let yaw = if doorways { 180.0 } else { 180.0 + skew };
    let base = [
        rng.random_range(-0.1..0.1),
        rng.random_range(-0.1..0.1),
        rng.random_range(-8.0..8.0),
    ];
    let sigma = rng.random_range(0.001..0.004);
    let outliers = rng.random_range(0.0..0.01);
    let slip_rate = rng.random_range(0.05..0.2);
    let mut radius = 0.0;
    let mut self_closing = false;
    let mut opens = OpenDirection::Pull;
    let mut doorway = None;
    let door = if revolute {
        radius = rng.random_range(0.3..1.0);
        if doorways {
            radius = 0.7 + (radius - 0.3) / 0.7 * 0.22;
        }
        let margin = rng.random_range(0.05..0.09);
        let width: f64 = radius + margin;
        if doorways {
            doorway = Some(DoorwayTruth {
                plane_x: distance + 0.03,
                centre_y: lateral,
                width,
            });
        }
        let hinge = *pick(&mut rng, &["left", "right"]);
        // The handle sits `margin` from the edge opposite the hinge; the door frame's y runs
        // to the viewer's right.
        let y = if hinge == "right" {
            -(width / 2.0 - margin)
        } else {
            width / 2.0 - margin
        };
        let (height, centre_z, handle_z) = match class {
            "door" => (2.0, 1.0, rng.random_range(-0.1..0.05)),
            "refrigerator door" => (1.7, 0.86, rng.random_range(-0.05..0.2)),
            _ => {
                let h = rng.random_range(0.5..0.8);
                (
                    h,
                    rng.random_range(0.55..0.95),
                    rng.random_range(-0.1..0.1) * h,
                )
            }
        };
        let handle = match (class, rng.random_range(0..3)) {
            ("door", 0) => format!(
                "{{ type: knob, orientation: horizontal, position: [{:.3}, {handle_z:.3}], length: 0.06 }}",
                y - y.signum() * 0.01
            ),
            ("door", _) => format!(
                "{{ type: lever, orientation: horizontal, position: [{:.3}, {handle_z:.3}], length: {:.3} }}",
                y - y.signum() * 0.02,
                rng.random_range(0.1..0.14)
            ),
            (_, k) => {
                let drawn: f64 = rng.random_range(0.12..0.3);
                // A horizontal bar lies along the panel, on its outer half: at most half the
                // panel long, moved in from the edge until its end, with its post, is 2 cm
                // inside the panel.
                let length = if k == 0 { drawn.min(width / 2.0) } else { drawn };
                let y = if k == 0 {
                    let inset = margin.max(length / 2.0 + 0.02);
                    y.signum() * (width / 2.0 - inset)
                } else {
                    y
                };
                format!(
                    "{{ type: bar, orientation: {}, position: [{y:.3}, {handle_z:.3}], length: {length:.3}, standoff: {:.3}, radius: 0.008 }}",
                    if k == 0 { "horizontal" } else { "vertical" },
                    rng.random_range(0.03..0.045)
                )
            }
        };
        // Bars cannot turn, so only lever and knob doors (class `door`) are latched.
        let latched = class == "door";
        let latch = if latched {
            format!(
                "    latch: {{ turn_deg: {:.0}, direction: {} }}\n",
                rng.random_range(25.0..40.0),
                pick(&mut rng, &["clockwise", "counterclockwise"])
            )
        } else {
            String::new()
        };
        let body = if class == "door" {
            String::new()
        } else {
            format!(
                "    body: {{ depth: {:.2} }}\n",
                rng.random_range(0.35..0.6)
            )
        };
        let limit_deg: f64 = rng.random_range(100.0..120.0);
        let friction = rng.random_range(0.1..0.8);
        // A closing spring weaker than friction over the whole swing: the door stays where
        // it is left (self-closing doors would shut after the release).
        let mut spring = rng.random_range(0.0..0.9) * friction / limit_deg.to_radians();
        // About a fifth have a closer: at the target it pulls the handle back towards shut
        // with 1.5-6 N beyond the friction (a light room-door closer, a fridge's), so the
        // door swings shut from a few tens of degrees when let go.
        // Drawn in every set, so the sets share every other draw.
        self_closing = rng.random_bool(0.2) && set != DoorSet::Thesis;
        let pull_at_target = rng.random_range(1.5..6.0);
        if self_closing {
            spring = (pull_at_target * radius + friction) / TARGET_RAD;
        }
        // Room doors are met from either side; cabinets and fridges open towards the user.
        if class == "door" && rng.random_bool(0.75) && set != DoorSet::Thesis {
            opens = OpenDirection::Push;
        }
        let in_wall = if doorways { "    in_wall: true\n" } else { "" };
        format!(
            "  - name: {DOOR_NAME}\n    kind: revolute\n    pose: {{ xyz: [{distance:.3}, {lateral:.3}, {centre_z:.3}], yaw_deg: {yaw:.1} }}\n\
             \x20   panel: {{ width: {width:.3}, height: {height:.3}, thickness: 0.03 }}\n    hinge: {hinge}\n    opens: {opens}\n\
             \x20   limit_deg: {:.0}\n    handle: {handle}\n{latch}    friction: {:.2}\n    spring: {:.3}\n{body}{in_wall}",
            limit_deg, friction, spring,
        )
    } else {
        let width = rng.random_range(0.4..0.65);
        let height = rng.random_range(0.15..0.3);
        format!(
            "  - name: {DOOR_NAME}\n    kind: prismatic\n    pose: {{ xyz: [{distance:.3}, {lateral:.3}, {:.3}], yaw_deg: {yaw:.1} }}\n\
             \x20   panel: {{ width: {width:.3}, height: {height:.3}, thickness: 0.02 }}\n    travel: {:.2}\n\
             \x20   handle: {{ type: bar, orientation: horizontal, position: [0.0, 0.0], length: {:.2}, standoff: 0.035, radius: 0.007 }}\n\
             \x20   friction: {:.1}\n    body: {{ depth: 0.45 }}\n",
            rng.random_range(0.55..0.95),
            rng.random_range(0.38..0.5),
            rng.random_range(0.12..0.22),
            rng.random_range(0.5..3.0),
        )
    };
    // A door in a wall has its back face on the room's far wall.
    let room_x = doorway.map_or(3.0, |d| d.plane_x);
    let world = format!(
        "name: episode-{seed}\nseed: {seed}\nroom: {{ min: [-1.5, -2.5], max: [{room_x:.3}, 2.5], height: 2.5 }}\n\
         robot:\n  base: [{:.3}, {:.3}, {:.1}]\n  joints: {{ head_tilt_joint: -0.35, wrist_flex_joint: -1.57 }}\n\
         camera: {{ sigma_at_1m: {sigma:.4}, outlier_rate: {outliers:.4} }}\n\
         gripper: {{ slip_rate_per_metre: {slip_rate:.3} }}\ndoors:\n{door}",
        base[0], base[1], base[2]
    );
    Episode {
        seed,
        class,
        revolute,
        radius,
        target: match (revolute, doorways, set == DoorSet::Short) {
            (true, true, _) => GO_THROUGH_RAD,
            // Drawn from a generator of its own, so the world is the homes' one.
            (true, false, true) => ChaCha8Rng::seed_from_u64(seed ^ 0x7368_6f72_7420_6172)
                .random_range(SHORT_TARGET_RAD),
            (true, false, false) => TARGET_RAD,
            (false, _, true) => SHORT_TARGET_M,
            (false, _, false) => TARGET_M,
        },
        self_closing,
        opens,
        doorway,
        world,
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::backends::sim::WorldSpec;

    #[test]
    fn episodes_are_valid_worlds_and_reproducible() {
        let mut classes = std::collections::BTreeSet::new();
        for seed in 0..200 {
            let e = episode(seed, DoorSet::Homes);
            WorldSpec::from_yaml(&e.world, "episode")
                .and_then(|w| w.validate().map(|_| w))
                .unwrap_or_else(|err| panic!("seed {seed}: {err}\n{}", e.world));
            assert_eq!(e, episode(seed, DoorSet::Homes));
            if e.revolute {
                assert!((0.3..1.0).contains(&e.radius));
            }
            classes.insert(e.class);
        }
        assert_eq!(classes.len(), 4);
        let closers = (0..200)
            .filter(|&s| episode(s, DoorSet::Homes).self_closing)
            .count();
        assert!((20..60).contains(&closers), "{closers} of 200 self-closing");
        let hinged = (0..400).filter(|&s| episode(s, DoorSet::Homes).revolute);
        let (pushed, all) = hinged.fold((0, 0), |(p, n), s| {
            let push = episode(s, DoorSet::Homes).opens == OpenDirection::Push;
            (p + usize::from(push), n + 1)
        });
        assert!(
            (all / 6..all / 3).contains(&pushed),
            "{pushed} of {all} hinged doors pushed"
        );
    }

    #[test]
    fn the_short_set_is_the_homes_episodes_opened_a_little() {
        for seed in 0..100 {
            let homes = episode(seed, DoorSet::Homes);
            let short = episode(seed, DoorSet::Short);
            assert_eq!(short.world, homes.world, "seed {seed}");
            if short.revolute {
                assert!(SHORT_TARGET_RAD.contains(&short.target), "{}", short.target);
            } else {
                assert_eq!(short.target, SHORT_TARGET_M);
            }
        }
    }

    #[test]
    fn the_thesis_set_is_the_same_episodes_pulled_without_closers() {
        for seed in 0..100 {
            let homes = episode(seed, DoorSet::Homes);
            let thesis = episode(seed, DoorSet::Thesis);
            assert_eq!(thesis.opens, OpenDirection::Pull);
            assert!(!thesis.self_closing);
            assert_eq!((thesis.class, thesis.radius), (homes.class, homes.radius));
            if homes.opens == OpenDirection::Pull && !homes.self_closing {
                assert_eq!(thesis.world, homes.world, "seed {seed}");
            }
        }
    }
}
