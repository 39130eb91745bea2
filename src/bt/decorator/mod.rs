//! Decorators: one child, BehaviorTree.CPP v4 semantics.

mod delay;
mod entry_updated;
mod force;
mod inverter;
mod keep_running_until_failure;
mod loop_node;
mod precondition;
mod queue;
mod repeat;
mod retry;
mod run_once;
mod subtree;
mod timeout;

pub use delay::Delay;
pub use entry_updated::EntryUpdated;
pub use force::{ForceFailure, ForceSuccess};
pub use inverter::Inverter;
pub use keep_running_until_failure::KeepRunningUntilFailure;
pub use loop_node::{Loop, QueueSource};
pub use precondition::Precondition;
pub use queue::Element;
pub use repeat::Repeat;
pub use retry::RetryUntilSuccessful;
pub use run_once::RunOnce;
pub use subtree::SubTree;
pub use timeout::Timeout;

/// The `children` accessors every decorator shares.
macro_rules! one_child {
    () => {
        fn children(&self) -> &[crate::bt::node::TreeNode] {
            std::slice::from_ref(&self.child)
        }

        fn children_mut(&mut self) -> &mut [crate::bt::node::TreeNode] {
            std::slice::from_mut(&mut self.child)
        }
    };
}
pub(crate) use one_child;
