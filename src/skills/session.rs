//! The state one mission accumulates across skills: the last camera frame (so boxes and
//! cloud come from the same instant), the wrench tare of the current grasp, the handle
//! that was grasped, the learner's view of the door, and what the report needs.

use nalgebra::Isometry3;

use crate::learning::{ExperienceStore, ModelKind, Selection};
use crate::manipulation::Tare;
use crate::robot::interface::CameraFrame;

use super::grasp_offset::RawTrajectory;
use super::values::{DetectionsValue, HandleValue, ModelValue};

/// Mission state shared by the skills.
pub struct Session {
    /// The last captured frame and its number.
    pub frame: Option<(u64, CameraFrame)>,
    pub frames_taken: u64,
    /// Wrench zero of the current grasp.
    pub tare: Option<Tare>,
    /// The palm position (odom) when the handle was grasped: where its trajectory starts.
    pub grasp_point: Option<nalgebra::Vector3<f64>>,
    /// The handle `EstimateGrasp` found last, and its frame in `odom`.
    pub last_handle: Option<(HandleValue, Isometry3<f64>)>,
    /// The handle as first grasped in this mission: its frame anchors the priors.
    pub first_handle: Option<(HandleValue, Isometry3<f64>)>,
    /// The stored door this mission works on, when the map knew it.
    pub known_door: Option<String>,
    /// Priors of every class, from the semantic map.
    pub experiences: ExperienceStore,
    /// The kind whose last step reported a mismatch: the next step uses another.
    pub ruled_out: Option<ModelKind>,
    /// The latest fit of the trajectory.
    pub selection: Option<Selection>,
    /// Whether the latest fit was merged with a stored experience, and the BIC gain.
    pub prior_used: Option<(usize, f64)>,
    /// Observations at which the selected model first stayed the same until the end.
    pub model_history: Vec<(usize, ModelKind)>,
    /// Mismatches reported by opening steps.
    pub mismatches: u32,
    /// Slips seen by skills.
    pub slips: u32,
    /// The hypothesis `UpdateModel` output last and the opening along it: the report's
    /// source when the tree keeps them in a subtree's scope.
    pub last_model: Option<(Option<ModelValue>, f64)>,
    /// Successful grasps so far (a re-grasp after a slip counts again).
    pub grasps: u32,
    /// The raw observations behind the trajectory the skills wrote last, with its
    /// re-grasps: the learner follows the first grasp's point again with each model.
    pub raw_trajectory: Option<RawTrajectory>,
}

impl Session {
    pub fn new(experiences: ExperienceStore) -> Self {
        Session {
            frame: None,
            frames_taken: 0,
            tare: None,
            grasp_point: None,
            last_handle: None,
            first_handle: None,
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
        for (n, kind) in self.model_history.iter().rev() {
            if *kind != last {
                break;
            }
            at = *n;
        }
        Some(at)
    }
}
