//! Priors from experience (thesis 6.7, Algorithm 6.2): trajectories of earlier
//! openings, grouped by door class, are models a new trajectory may join.
//!
//! A new trajectory `D_new` is merged with the stored `D_s` when one joint model
//! explains both better than two separate models (eq. 6.11):
//! `BIC(M_new+s | D_new ∪ D_s) < BIC(M_new | D_new) + BIC(M_s | D_s)`.
//! Of all merges that pass, the one with the largest BIC gain wins; with none, the
//! trajectory founds a new experience. Trajectories are compared in the handle
//! frame of their opening (see [`in_handle_frame`]), so that doors of one kind
//! at different places coincide.
//!
//! Eq. 6.11 asks one circle to explain both trajectories, so two openings of one door
//! grasped a few centimetres apart along the lever (two radii) never merge by it. Each
//! experience therefore also keeps its door's geometry in the handle frame (a
//! [`DoorPosterior`]: the hinge's tilt and its offset from the door plane, or the slide
//! direction; not the radius, which is where the hand held): a decided opening whose
//! geometry agrees joins the experience on geometry when no joint fit passes.

use nalgebra::{Isometry3, Point3, Vector3};
use serde::{Deserialize, Serialize};

use super::door_posterior::{DoorPosterior, Geometry};
use super::models::{ArticulationModel, ModelKind};
use super::params::FitParams;
use super::selection::{learn_openings, learn_with_seeds, Selection};
use super::LearningError;

/// The door classes of the perception system (thesis 6.7) plus drawers.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum DoorClass {
    Door,
    CabinetDoor,
    RefrigeratorDoor,
    Drawer,
}

impl DoorClass {
    pub const ALL: [DoorClass; 4] = [
        DoorClass::Door,
        DoorClass::CabinetDoor,
        DoorClass::RefrigeratorDoor,
        DoorClass::Drawer,
    ];

    /// The snake-case name used in files and the database.
    pub fn name(self) -> &'static str {
        match self {
            DoorClass::Door => "door",
            DoorClass::CabinetDoor => "cabinet_door",
            DoorClass::RefrigeratorDoor => "refrigerator_door",
            DoorClass::Drawer => "drawer",
        }
    }

    /// Parses the snake-case name (also accepts spaces or dashes for underscores).
    pub fn from_name(name: &str) -> Option<DoorClass> {
        let norm = name.trim().to_ascii_lowercase().replace([' ', '-'], "_");
        DoorClass::ALL.into_iter().find(|c| c.name() == norm)
    }
}

/// Observations expressed in the handle frame of the opening: `d' = T⁻¹ d` where
/// `T` is the handle pose at the grasp in the observations' frame.
pub fn in_handle_frame(points: &[Vector3<f64>], handle_pose: &Isometry3<f64>) -> Vec<Vector3<f64>> {
    let inv = handle_pose.inverse();
    points
        .iter()
        .map(|p| inv.transform_point(&Point3::from(*p)).coords)
        .collect()
}

/// One learned kind of door: the (merged) trajectories and their fitted models.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Experience {
    pub class: DoorClass,
    /// All observations of the merged openings, in the handle frame.
    pub points: Vec<Vector3<f64>>,
    /// How many openings were merged into this experience.
    pub openings: usize,
    /// Index in `points` where each opening starts (empty: one opening, or a store
    /// written before openings were kept apart).
    #[serde(default)]
    pub opening_starts: Vec<usize>,
    /// `Kinematic_Model(D_s)`: the selection fitted to `points`.
    pub selection: Selection,
    /// The door geometry of all its openings (handle frame, fused), also of those joined
    /// on geometry alone, whose points are not in `points`.
    #[serde(default)]
    pub geometry: Option<DoorPosterior>,
}

/// The door's normal in the handle frame (the frame's `z` points into the door).
pub const HANDLE_FRAME_NORMAL: Vector3<f64> = Vector3::new(0.0, 0.0, 1.0);

/// The door geometry a selection decides (handle frame), `None` when it does not: rigid,
/// ambiguous between kinds, or too short an opening to place the hinge.
pub fn decided_geometry(
    selection: &Selection,
    points: &[Vector3<f64>],
    params: &FitParams,
) -> Option<DoorPosterior> {
    if selection.best == ModelKind::Rigid || selection.is_ambiguous() {
        return None;
    }
    DoorPosterior::from_fit(
        &selection.best_candidate().fit.model,
        points,
        params.sigma,
        &HANDLE_FRAME_NORMAL,
    )
    .filter(|g| g.is_determined(Geometry::Kind))
}

impl Experience {
    /// Where each opening starts in `points` (`[0]` when not recorded).
    pub fn starts(&self) -> Vec<usize> {
        if self.opening_starts.is_empty() {
            vec![0]
        } else {
            self.opening_starts.clone()
        }
    }
}

/// `a` refined by `b` (either alone when the other is missing or they cannot be fused).
fn fuse(a: Option<DoorPosterior>, b: Option<DoorPosterior>) -> Option<DoorPosterior> {
    match (a, b) {
        (Some(a), Some(b)) => a.fused(&b).or(Some(a)),
        (a, b) => a.or(b),
    }
}

/// The outcome of Algorithm 6.2 for one new trajectory.
#[derive(Debug, Clone, PartialEq)]
pub struct PriorDecision {
    /// Index (in the store) of the experience the trajectory merges with.
    pub merged_with: Option<usize>,
    /// The model to use now: the joint fit when merged, else the new data's own.
    pub selection: Selection,
    /// The new data's own fit, `Kinematic_Model(D_new)`.
    pub own: Selection,
    /// `BIC(M_new) + BIC(M_s) − BIC(M_new+s)` of the chosen merge (0 if none, or merged on
    /// geometry).
    pub bic_gain: f64,
    /// Squared Mahalanobis distance of the door geometries when the merge is on geometry
    /// (no joint fit passed eq. 6.11, the hinge agreed); `None` otherwise.
    pub geometry_distance: Option<f64>,
    /// The new data's door geometry, when its fit decides one.
    pub own_geometry: Option<DoorPosterior>,
}

/// All experiences, of every class.
#[derive(Debug, Clone, Default, PartialEq, Serialize, Deserialize)]
pub struct ExperienceStore {
    pub experiences: Vec<Experience>,
}

impl ExperienceStore {
    pub fn new() -> Self {
        Self::default()
    }

    /// Experiences of one class, with their store indices.
    pub fn of_class(&self, class: DoorClass) -> impl Iterator<Item = (usize, &Experience)> {
        self.experiences
            .iter()
            .enumerate()
            .filter(move |(_, e)| e.class == class)
    }

    /// Algorithm 6.2 without changing the store: which experience of `class`, if
    /// any, `new` should merge with, and the model to use. `seeds` (e.g. the last
    /// step's models) warm-start the new data's own fit; each joint fit is
    /// warm-started from the experience's models.
    pub fn decide(
        &self,
        class: DoorClass,
        new: &[Vector3<f64>],
        params: &FitParams,
        seeds: &[ArticulationModel],
    ) -> Result<PriorDecision, LearningError> {
        let own = learn_with_seeds(new, params, seeds)?;
        let own_bic = own.best_bic();
        let mut best: Option<(usize, Selection, f64)> = None;
        let mut joint = Vec::new();
        for (index, exp) in self.of_class(class) {
            joint.clear();
            joint.extend_from_slice(&exp.points);
            joint.extend_from_slice(new);
            let mut starts = exp.starts();
            starts.push(exp.points.len());
            let mut joint_seeds = exp.selection.models();
            joint_seeds.extend_from_slice(&own.models());
            let fit = learn_openings(&joint, None, &starts, params, &joint_seeds)?;
            let gain = own_bic + exp.selection.best_bic() - fit.best_bic();
            if gain > 0.0 && best.as_ref().is_none_or(|(_, _, g)| gain > *g) {
                best = Some((index, fit, gain));
            }
        }
        let own_geometry = decided_geometry(&own, new, params);
        if let Some((index, selection, bic_gain)) = best {
            return Ok(PriorDecision {
                merged_with: Some(index),
                selection,
                own,
                bic_gain,
                geometry_distance: None,
                own_geometry,
            });
        }
        let on_geometry = own_geometry.as_ref().and_then(|g| {
            self.of_class(class)
                .filter(|(_, e)| e.selection.best == own.best)
                .filter_map(|(i, e)| {
                    let stored = e.geometry.as_ref()?;
                    stored
                        .agrees_with(g, Geometry::Kind)
                        .then(|| (i, stored.distance(g, Geometry::Kind)))
                        .and_then(|(i, d)| Some((i, d?)))
                })
                .min_by(|a, b| a.1.total_cmp(&b.1))
        });
        Ok(PriorDecision {
            merged_with: on_geometry.map(|(i, _)| i),
            selection: own.clone(),
            own,
            bic_gain: 0.0,
            geometry_distance: on_geometry.map(|(_, d)| d),
            own_geometry,
        })
    }

    /// Applies a decision for a finished opening: merges `new` into the chosen
    /// experience, or stores it as a new one. Returns the experience's index.
    pub fn commit(
        &mut self,
        class: DoorClass,
        new: &[Vector3<f64>],
        decision: PriorDecision,
    ) -> usize {
        let geometry = decision.own_geometry.clone();
        match decision.merged_with {
            Some(index) if decision.geometry_distance.is_some() => {
                // Joined on geometry: another circle (grasp) of the same kind of hinge. Its
                // points would not fit the experience's circle; its geometry refines it.
                let exp = &mut self.experiences[index];
                exp.openings += 1;
                exp.geometry = fuse(exp.geometry.take(), geometry);
                index
            }
            Some(index) => {
                let exp = &mut self.experiences[index];
                exp.geometry = fuse(exp.geometry.take(), geometry);
                exp.opening_starts = exp.starts();
                exp.opening_starts.push(exp.points.len());
                exp.points.extend_from_slice(new);
                exp.openings += 1;
                exp.selection = decision.selection;
                index
            }
            None => {
                self.experiences.push(Experience {
                    class,
                    points: new.to_vec(),
                    openings: 1,
                    opening_starts: vec![0],
                    selection: decision.own,
                    geometry,
                });
                self.experiences.len() - 1
            }
        }
    }

    /// Algorithm 6.2 for a finished opening: decide, then update the store.
    pub fn add(
        &mut self,
        class: DoorClass,
        new: &[Vector3<f64>],
        params: &FitParams,
    ) -> Result<(usize, PriorDecision), LearningError> {
        let decision = self.decide(class, new, params, &[])?;
        let index = self.commit(class, new, decision.clone());
        Ok((index, decision))
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::learning::models::ModelKind;
    use crate::learning::synthetic::{observe, Mechanism, Observation};
    use rand::SeedableRng;
    use rand_chacha::ChaCha8Rng;

    fn opening(m: Mechanism, q_end: f64, count: usize, seed: u64) -> Vec<Vector3<f64>> {
        let obs = Observation {
            count,
            sigma: 0.003,
            outlier_ratio: 0.0,
            outlier_extent: 0.0,
        };
        observe(
            &m.model(&Isometry3::identity()),
            q_end,
            &obs,
            &mut ChaCha8Rng::seed_from_u64(seed),
        )
    }

    #[test]
    fn same_kind_merges_other_kind_founds_a_new_experience() {
        let params = FitParams::default();
        let door = Mechanism::Revolute {
            radius: 0.5,
            hinge_left: true,
        };
        let mut store = ExperienceStore::new();
        let (i0, d0) = store
            .add(DoorClass::Door, &opening(door, 1.3, 40, 1), &params)
            .unwrap();
        assert_eq!((i0, d0.merged_with), (0, None));
        let (i1, d1) = store
            .add(DoorClass::Door, &opening(door, 1.0, 30, 2), &params)
            .unwrap();
        assert_eq!((i1, d1.merged_with), (0, Some(0)));
        assert!(d1.bic_gain > 0.0);
        assert_eq!(store.experiences[0].openings, 2);
        // The merged openings keep their own travelled ranges.
        assert_eq!(store.experiences[0].opening_starts, vec![0, 40]);
        let merged = &store.experiences[0].selection;
        let stretches = &merged.best_candidate().fit.stretch_observations;
        assert_eq!(stretches, &vec![40, 30], "{stretches:?}");
        let (i2, d2) = store
            .add(
                DoorClass::Door,
                &opening(Mechanism::Prismatic, 0.4, 40, 3),
                &params,
            )
            .unwrap();
        assert_eq!((i2, d2.merged_with), (1, None));
        assert_eq!(store.experiences[1].selection.best, ModelKind::Prismatic);
        // Another class never sees these experiences.
        let (i3, d3) = store
            .add(DoorClass::Drawer, &opening(door, 1.0, 30, 4), &params)
            .unwrap();
        assert_eq!((i3, d3.merged_with), (2, None));
    }

    #[test]
    fn one_door_grasped_elsewhere_on_its_lever_merges_on_its_hinge() {
        let params = FitParams::default();
        let at = |radius: f64| Mechanism::Revolute {
            radius,
            hinge_left: true,
        };
        let mut store = ExperienceStore::new();
        let (_, d0) = store
            .add(DoorClass::Door, &opening(at(0.75), 1.3, 50, 7), &params)
            .unwrap();
        assert!(d0.own_geometry.is_some(), "a long arc decides the hinge");
        // The hinge stays where it is; the hand held the lever 4 cm further out.
        let (i1, d1) = store
            .add(DoorClass::Door, &opening(at(0.79), 1.2, 50, 8), &params)
            .unwrap();
        assert_eq!((i1, d1.merged_with), (0, Some(0)), "{d1:?}");
        let e = &store.experiences[0];
        assert_eq!(e.openings, 2);
        assert_eq!(e.geometry.as_ref().map(|g| g.visits), Some(2));
        // A drawer of the same class is another kind of door.
        let (i2, d2) = store
            .add(
                DoorClass::Door,
                &opening(Mechanism::Prismatic, 0.4, 40, 9),
                &params,
            )
            .unwrap();
        assert_eq!((i2, d2.merged_with), (1, None));
    }

    #[test]
    fn class_names_round_trip() {
        for c in DoorClass::ALL {
            assert_eq!(DoorClass::from_name(c.name()), Some(c));
        }
        assert_eq!(
            DoorClass::from_name("Cabinet door"),
            Some(DoorClass::CabinetDoor)
        );
        assert_eq!(DoorClass::from_name("window"), None);
    }
}
