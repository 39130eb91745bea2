//! Incremental learning while a door is opened (thesis 6.6): observations are
//! added after every control step and all candidates are refitted, warm-started
//! from the previous step's models so the fit stays cheap and stable.

use nalgebra::Vector3;

use super::params::FitParams;
use super::priors::{DoorClass, ExperienceStore, PriorDecision};
use super::selection::{learn_with_seeds, Selection};
use super::LearningError;

/// The growing trajectory and its latest selection.
#[derive(Debug, Clone)]
pub struct IncrementalLearner {
    params: FitParams,
    points: Vec<Vector3<f64>>,
    latest: Option<Selection>,
}

impl IncrementalLearner {
    pub fn new(params: FitParams) -> Self {
        IncrementalLearner {
            params,
            points: Vec::new(),
            latest: None,
        }
    }

    /// Adds one observation and refits. A non-finite observation is rejected and
    /// leaves the learner unchanged.
    pub fn push(&mut self, observation: Vector3<f64>) -> Result<&Selection, LearningError> {
        if !observation.iter().all(|x| x.is_finite()) {
            return Err(LearningError::NonFinite {
                index: self.points.len(),
            });
        }
        self.points.push(observation);
        let seeds = self.latest.as_ref().map(|s| s.models()).unwrap_or_default();
        let selection = learn_with_seeds(&self.points, &self.params, &seeds)?;
        Ok(self.latest.insert(selection))
    }

    /// Adds one observation and checks the partial trajectory against the
    /// experiences of `class` (Algorithm 6.2 without storing): a known kind of door
    /// is recognised after a few observations, an unknown one keeps its own model.
    /// The selection kept for warm starts is the trajectory's own.
    pub fn push_with_priors(
        &mut self,
        observation: Vector3<f64>,
        store: &ExperienceStore,
        class: DoorClass,
    ) -> Result<PriorDecision, LearningError> {
        if !observation.iter().all(|x| x.is_finite()) {
            return Err(LearningError::NonFinite {
                index: self.points.len(),
            });
        }
        self.points.push(observation);
        let seeds = self.latest.as_ref().map(|s| s.models()).unwrap_or_default();
        let decision = store.decide(class, &self.points, &self.params, &seeds)?;
        self.latest = Some(decision.own.clone());
        Ok(decision)
    }

    /// The observations so far.
    pub fn points(&self) -> &[Vector3<f64>] {
        &self.points
    }

    /// The selection after the last observation.
    pub fn latest(&self) -> Option<&Selection> {
        self.latest.as_ref()
    }
}
