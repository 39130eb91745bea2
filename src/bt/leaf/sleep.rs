use std::sync::Arc;
use std::time::Duration;

use crate::bt::blackboard::Blackboard;
use crate::bt::node::{Behavior, TickContext};
use crate::bt::param::Param;
use crate::bt::status::Status;

/// Returns `Running` until `msec` milliseconds of tree time have passed since
/// its first tick, then `Success`. `msec <= 0` succeeds at once.
pub struct Sleep {
    msec: Param<i64>,
    blackboard: Arc<Blackboard>,
    until: Option<Duration>,
}

impl Sleep {
    pub fn new(msec: Param<i64>, blackboard: Arc<Blackboard>) -> Self {
        Sleep {
            msec,
            blackboard,
            until: None,
        }
    }
}

impl Behavior for Sleep {
    fn tick(&mut self, cx: &mut TickContext<'_>) -> Status {
        let until = match self.until {
            Some(u) => u,
            None => {
                let msec = match self.msec.get(&self.blackboard) {
                    Ok(v) => v,
                    Err(e) => return cx.fail(e),
                };
                if msec <= 0 {
                    return Status::Success;
                }
                let u = cx.now + Duration::from_millis(msec as u64);
                self.until = Some(u);
                u
            }
        };
        if cx.now >= until {
            self.until = None;
            Status::Success
        } else {
            cx.request_wake_at(until);
            Status::Running
        }
    }

    fn halt(&mut self, _cx: &mut TickContext<'_>) {
        self.until = None;
    }
}
