//! What a skill reaches during one run: the executive's shared services and the run's
//! private memory. Data that one skill hands to another goes through ports (the tree's YAML
//! shows it); what stays here is private to the run: the frame cache (a cloud is too big
//! for the blackboard; detections name their frame), the learner's history, the stored
//! priors, and the counts the report needs. Each run gets its own scope, so two runs
//! never share it.

use std::ops::Deref;
use std::sync::{Arc, Mutex, MutexGuard};

use crate::learning::{ExperienceStore, ModelKind, OpenDirection, Selection};
use crate::manipulation::CloserReading;
use crate::robot::interface::CameraFrame;

use super::grasp_offset::RawTrajectory;
use super::services::Services;
use super::values::{DetectionsValue, ModelValue};

/// The scope of one run: [`Services`] (by `Deref`) and the run's [`RunMemory`].
pub struct RunScope {
    shared: Arc<Services>,
    memory: Mutex<RunMemory>,
}

impl RunScope {
    /// A new run's scope: empty memory, the priors as the semantic map has them now.
    pub fn new(shared: Arc<Services>) -> Result<Arc<Self>, crate::semantic_map::MapError> {
        let experiences = shared
            .with_map(|m| m.experiences())
            .transpose()?
            .unwrap_or_default();
        Ok(Arc::new(RunScope {
            shared,
            memory: Mutex::new(RunMemory::new(experiences)),
        }))
    }

    /// The run's memory (short critical sections only; never held across an await).
    pub fn memory(&self) -> MutexGuard<'_, RunMemory> {
        self.memory.lock().unwrap_or_else(|e| e.into_inner())
    }
}

impl Deref for RunScope {
    type Target = Services;
    fn deref(&self) -> &Services {
        &self.shared
    }
}

/// What one run remembers privately across its skills.
pub struct RunMemory {
    /// The last captured frame and its number.
    pub frame: Option<(u64, CameraFrame)>,
    pub frames_taken: u64,
    /// The stored door this run works on (recalled or recorded), for the report.
    pub known_door: Option<String>,
    /// Priors of every class, from the semantic map.
    pub experiences: ExperienceStore,
    /// The kind whose last step reported a mismatch: the next step uses another.
    pub ruled_out: Option<ModelKind>,
    /// The latest fit of the trajectory.
    pub selection: Option<Selection>,
    /// Whether the latest fit was merged with a stored experience, and the BIC gain.
    pub prior_used: Option<(usize, f64)>,
    /// Every fit's chosen kind: (observations, kind, robot clock time (s)). The report's
    /// convergence (and the bench's "right from") are read from it.
    pub model_history: Vec<(usize, ModelKind, f64)>,
    /// Mismatches reported by opening steps.
    pub mismatches: u32,
    /// Slips seen by skills.
    pub slips: u32,
    /// The hypothesis `UpdateModel` output last and the opening along it: the report's
    /// source when the tree keeps them in a subtree's scope.
    pub last_model: Option<(Option<ModelValue>, f64)>,
    /// Successful grasps so far (a re-grasp after a slip counts again): numbers the holds.
    pub grasps: u32,
    /// The raw observations behind the trajectory the skills wrote last, with its
    /// re-grasps: the learner follows the first grasp's point again with each model.
    pub raw_trajectory: Option<RawTrajectory>,
    /// What `FeelCloser` last felt, for the report.
    pub closer: Option<CloserReading>,
    /// The way `Unlatch` found the door opens, and whether the way it tried first resisted,
    /// for the report.
    pub opens: Option<(OpenDirection, bool)>,
}

impl RunMemory {
    pub fn new(experiences: ExperienceStore) -> Self {
        RunMemory {
            frame: None,
            frames_taken: 0,
            known_door: None,
            experiences,
            ruled_out: None,
            selection: None,
            prior_used: None,
            model_history: Vec::new(),
            mismatches: 0,
            slips: 0,
            last_model: None,
            grasps: 0,
            raw_trajectory: None,
            closer: None,
            opens: None,
        }
    }

    /// The captured frame the boxes of `detections` came from; `StaleFrame` when a newer
    /// frame has replaced it.
    pub fn frame_of(
        &self,
        detections: &DetectionsValue,
    ) -> Result<CameraFrame, crate::bt::Failure> {
        match &self.frame {
            Some((id, frame)) if *id == detections.frame => Ok(frame.clone()),
            _ => Err(crate::bt::Failure::new(
                "StaleFrame",
                format!(
                    "the detections are of frame {}, which is no longer the latest",
                    detections.frame
                ),
            )),
        }
    }

    /// Observations after which the final model kind never changed again (convergence).
    pub fn converged_after(&self) -> Option<usize> {
        let last = self.model_history.last()?.1;
        let mut at = self.model_history.last()?.0;
        for (n, kind, _) in self.model_history.iter().rev() {
            if *kind != last {
                break;
            }
            at = *n;
        }
        Some(at)
    }
}
