//! One robot, one mission: the slot every front-end (the library, HTTP, ROS 2) starts runs
//! through. A start while a run holds the slot is refused with the running mission named;
//! preempting is cancelling that run and waiting for it to free the slot.

use std::sync::{Arc, Mutex};

use super::report::MissionReport;
use super::run::MissionHandle;

/// What a front-end does when a mission is asked for while one runs.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, serde::Deserialize, serde::Serialize)]
#[serde(rename_all = "snake_case")]
pub enum BusyPolicy {
    /// Refuse the new mission, naming the running one.
    #[default]
    #[serde(alias = "reject")]
    Refuse,
    /// Cancel the running mission (tree halted, robot stopped), then start the new one.
    Preempt,
}

/// The executive's mission slot.
#[derive(Default)]
pub struct MissionSlot {
    running: Mutex<Option<MissionHandle>>,
}

impl MissionSlot {
    /// The mission holding the slot, if any.
    pub fn running(&self) -> Option<MissionHandle> {
        self.lock().clone()
    }

    /// Takes the slot for `handle`, or names the mission that holds it.
    pub fn claim(self: &Arc<Self>, handle: &MissionHandle) -> Result<SlotClaim, MissionHandle> {
        let mut running = self.lock();
        if let Some(other) = running.as_ref() {
            return Err(other.clone());
        }
        *running = Some(handle.clone());
        Ok(SlotClaim {
            slot: self.clone(),
            handle: Some(handle.clone()),
        })
    }

    fn lock(&self) -> std::sync::MutexGuard<'_, Option<MissionHandle>> {
        self.running.lock().unwrap_or_else(|e| e.into_inner())
    }

    fn release(&self, handle: &MissionHandle) {
        let mut running = self.lock();
        if running.as_ref().is_some_and(|r| r.id() == handle.id()) {
            *running = None;
        }
    }
}

/// A run's hold on the slot. Finishing it (or dropping it, for a mission never run to its
/// end) frees the slot first and then tells the mission's watchers it ended, so that a
/// preempting start that waited for the end finds the slot free.
pub struct SlotClaim {
    slot: Arc<MissionSlot>,
    handle: Option<MissionHandle>,
}

impl SlotClaim {
    /// Frees the slot and publishes the report.
    pub fn finish(mut self, report: MissionReport) {
        if let Some(handle) = self.handle.take() {
            self.slot.release(&handle);
            handle.publish_end(Some(Arc::new(report)));
        }
    }
}

impl Drop for SlotClaim {
    fn drop(&mut self) {
        if let Some(handle) = self.handle.take() {
            self.slot.release(&handle);
            handle.publish_end(None);
        }
    }
}
