//! Leaves: built-in actions and the adapter that runs async skills.

mod always;
mod context;
mod script_leaf;
mod set_blackboard;
mod skill;
mod sleep;
mod unset_blackboard;
mod was_entry_updated;

pub use always::{AlwaysFailure, AlwaysSuccess, Fail};
pub use context::{LeafContext, PortBindings};
pub use script_leaf::{ScriptCondition, ScriptLeaf};
pub use set_blackboard::SetBlackboard;
pub use skill::{FnSkill, LeafFuture, LeafResult, Skill, SkillLeaf};
pub use sleep::Sleep;
pub use unset_blackboard::UnsetBlackboard;
pub use was_entry_updated::WasEntryUpdated;
