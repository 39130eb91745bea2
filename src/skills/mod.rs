//! The leaf skills of the door trees: thin adapters from typed ports to the robot interface
//! and the algorithm modules (perception, manipulation, learning, semantic map). Each skill
//! is declared by a manifest `skills/<Name>.yaml` (ports, parameters with defaults, failure
//! reasons); [`register`] attaches the Rust implementation to every manifest it knows, and
//! a test checks that both agree.
//!
//! Skills see the world only through [`crate::robot::interface::Robot`]. Halting a skill
//! drops its future, which stops the motion it commanded (a guarantee of the interface).

pub mod approach_door;
pub mod detect_door;
pub mod detector;
pub mod estimate_grasp;
pub mod failures;
pub mod feel_closer;
pub mod follow_path;
pub mod grasp;
pub mod grasp_offset;
pub mod is_door_open;
pub mod is_holding;
pub mod look_at;
pub mod motion;
pub mod move_base;
pub mod open_with_tsr;
pub mod plan_through_door;
pub mod reach_ik;
pub mod recall_door;
pub mod record_semantic_map;
pub mod release;
pub mod retreat;
pub mod run_scope;
pub mod services;
pub mod unlatch;
pub mod update_model;
pub mod values;

use std::sync::Arc;

use crate::bt::{FnSkill, LeafContext, LeafFuture, NodeSpec, Registry, Skill};

pub use detector::DoorDetector;
pub use run_scope::{RunMemory, RunScope};
pub use services::{Services, ServicesError};

/// One Rust skill: its kind, every port and parameter name it reads or writes, and its body.
/// Parameter defaults live in the skill's manifest only.
pub struct SkillDef {
    pub name: &'static str,
    pub ports: &'static [&'static str],
    pub run: fn(Arc<RunScope>, LeafContext) -> LeafFuture,
}

/// Every skill implemented in Rust.
pub const ALL: [&SkillDef; 19] = [
    &approach_door::DEF,
    &look_at::DEF,
    &detect_door::DEF,
    &estimate_grasp::DEF,
    &reach_ik::DEF,
    &grasp::DEF,
    &release::DEF,
    &is_holding::DEF,
    &unlatch::DEF,
    &open_with_tsr::DEF,
    &update_model::DEF,
    &feel_closer::DEF,
    &is_door_open::DEF,
    &retreat::DEF,
    &move_base::DEF,
    &plan_through_door::DEF,
    &follow_path::DEF,
    &recall_door::DEF,
    &record_semantic_map::DEF,
];

/// The Rust skill of a kind.
pub fn find(name: &str) -> Option<&'static SkillDef> {
    ALL.iter().copied().find(|d| d.name == name)
}

/// Attaches the Rust skill to each manifest spec that has one (the others stay declared:
/// trees using them load and fail with `NoSkill` when ticked), bound to one run's scope.
/// Returns the kinds attached.
pub fn register(
    registry: &mut Registry,
    specs: Vec<NodeSpec>,
    services: &Arc<RunScope>,
) -> Vec<&'static str> {
    let mut attached = Vec::new();
    for name in failures::ROBOT_FAILURES {
        registry.add_enum(name);
    }
    for spec in specs {
        match find(&spec.kind) {
            Some(def) => {
                let services = services.clone();
                let run = def.run;
                registry.register_skill(spec, move || {
                    let services = services.clone();
                    Box::new(FnSkill(move |ctx: LeafContext| run(services.clone(), ctx)))
                        as Box<dyn Skill>
                });
                attached.push(def.name);
            }
            None => registry.register_declared(spec),
        }
    }
    attached
}
