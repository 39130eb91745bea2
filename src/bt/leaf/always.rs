use crate::bt::node::{Behavior, TickContext};
use crate::bt::status::{Failure, Status};

/// Returns `Success` at once.
pub struct AlwaysSuccess;

impl Behavior for AlwaysSuccess {
    fn tick(&mut self, _cx: &mut TickContext<'_>) -> Status {
        Status::Success
    }
}

/// Returns `Failure` at once, with reason `AlwaysFailure`.
pub struct AlwaysFailure;

impl Behavior for AlwaysFailure {
    fn tick(&mut self, cx: &mut TickContext<'_>) -> Status {
        cx.fail(Failure::code("AlwaysFailure"))
    }
}

/// Fails at once with a reason the tree names: a tree states why it gives up (a door that
/// will not stay open, say) instead of `AlwaysFailure`.
pub struct Fail {
    pub failure: Failure,
}

impl Behavior for Fail {
    fn tick(&mut self, cx: &mut TickContext<'_>) -> Status {
        cx.fail(self.failure.clone())
    }
}
