//! Contacts between the robot and the world, for scoring: every `PERIOD_US` of simulated
//! time the robot's collision shapes are tested against the scene's walls, panels, handles,
//! carcasses and furniture, and each contact that begins is logged once, until it ends.
//!
//! A contact is intended when the hand touches a door's handle or panel: grasping, pushing
//! and letting go of a door is the hand's work (its fingertips brush the panel behind a
//! bar handle). Every other contact — the base against a jamb, the arm against a swinging
//! panel, the hand against a wall — is one no plan asked for. The floor and ceiling are never
//! contacts.

use std::collections::BTreeSet;

use parry3d_f64::shape::SharedShape;

use super::scene::{build_scene, Label, Shape};
use super::state::SimState;
use crate::robot::collision::{CollisionModel, WorldObject};

/// How often contacts are checked (µs of simulated time).
pub const PERIOD_US: u64 = 20_000;

/// One contact that began.
#[derive(Debug, Clone, PartialEq)]
pub struct ContactEvent {
    /// Simulated time it began (s).
    pub time: f64,
    /// The robot link that touched.
    pub link: String,
    /// What it touched: `wall`, `panel of NAME`, `handle of NAME`, `carcass of NAME`,
    /// `box NAME`.
    pub object: String,
    /// The hand on a door's handle or panel.
    pub intended: bool,
}

/// The contact log and what touched at the last check.
#[derive(Debug, Clone)]
pub struct ContactLog {
    model: CollisionModel,
    touching: BTreeSet<(String, String)>,
    pub events: Vec<ContactEvent>,
}

impl ContactLog {
    pub fn new(model: CollisionModel) -> Self {
        ContactLog {
            model,
            touching: BTreeSet::new(),
            events: Vec::new(),
        }
    }

    /// The robot's collision shapes, posed at their last update.
    pub fn model(&self) -> &CollisionModel {
        &self.model
    }

    pub fn model_mut(&mut self) -> &mut CollisionModel {
        &mut self.model
    }
}

/// Tests the robot against the world now and logs the contacts that began.
pub fn check_contacts(state: &mut SimState) {
    let scene = build_scene(state);
    let mut objects = Vec::new();
    let mut labels = Vec::new();
    for p in &scene.primitives {
        if matches!(
            p.label,
            Label::Robot | Label::Floor | Label::Ceiling | Label::None
        ) {
            continue;
        }
        let shape = match p.shape {
            Shape::Cuboid(s) => SharedShape::new(s),
            Shape::Cylinder(s) => SharedShape::new(s),
            Shape::Capsule(s) => SharedShape::new(s),
            Shape::Ball(s) => SharedShape::new(s),
        };
        objects.push(WorldObject {
            name: object_name(state, p.label),
            pose: p.pose,
            shape,
        });
        labels.push(p.label);
    }
    let time = state.time();
    let log = &mut state.contacts;
    if log.model.set_link_poses(&state.link_poses).is_err() {
        return;
    }
    let mut now = BTreeSet::new();
    for (link, k) in log.model.world_contacts(&objects) {
        let link_name = state.robot.model.links[link].name.clone();
        let key = (link_name.clone(), objects[k].name.clone());
        if now.contains(&key) {
            continue;
        }
        if !log.touching.contains(&key) {
            let hand = link_name.starts_with("hand_");
            let intended = hand && matches!(labels[k], Label::Handle(_) | Label::Panel(_));
            log.events.push(ContactEvent {
                time,
                link: link_name,
                object: objects[k].name.clone(),
                intended,
            });
        }
        now.insert(key);
    }
    log.touching = now;
}

fn object_name(state: &SimState, label: Label) -> String {
    let door = |i: u16| {
        state
            .doors
            .get(i as usize)
            .map_or("?".to_string(), |d| d.name.clone())
    };
    match label {
        Label::Wall => "wall".into(),
        Label::Panel(i) => format!("panel of {}", door(i)),
        Label::Handle(i) => format!("handle of {}", door(i)),
        Label::Body(i) => format!("carcass of {}", door(i)),
        Label::Furniture(i) => format!(
            "box {}",
            state
                .spec
                .boxes
                .get(i as usize)
                .map_or("?", |b| b.name.as_str())
        ),
        Label::Floor | Label::Ceiling | Label::Robot | Label::None => String::new(),
    }
}
