//! What the semantic map stores about a door, as plain serialisable values.

use nalgebra::{Isometry3, Quaternion, Translation3, UnitQuaternion, Vector3};
use serde::{Deserialize, Serialize};

use crate::learning::{ArticulationModel, DoorClass, DoorPosterior, Experience, OpenDirection};

/// A handle pose in the map frame: position (m) and orientation quaternion
/// `[qx, qy, qz, qw]`.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct HandlePose {
    pub position: Vector3<f64>,
    pub orientation: [f64; 4],
}

impl HandlePose {
    pub fn from_isometry(pose: &Isometry3<f64>) -> Self {
        let q = pose.rotation.quaternion();
        HandlePose {
            position: pose.translation.vector,
            orientation: [q.i, q.j, q.k, q.w],
        }
    }

    /// The pose as an isometry; `None` if the quaternion is zero or not finite.
    pub fn to_isometry(&self) -> Option<Isometry3<f64>> {
        let [x, y, z, w] = self.orientation;
        let q = Quaternion::new(w, x, y, z);
        if q.norm().is_nan() || q.norm() <= 1e-9 || !self.position.iter().all(|v| v.is_finite()) {
            return None;
        }
        Some(Isometry3::from_parts(
            Translation3::from(self.position),
            UnitQuaternion::from_quaternion(q),
        ))
    }

    /// True when every number is finite and the quaternion is not zero.
    pub fn is_valid(&self) -> bool {
        self.orientation.iter().all(|v| v.is_finite()) && self.to_isometry().is_some()
    }
}

/// One door of the home.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct DoorRecord {
    /// Unique name, e.g. `kitchen-fridge`.
    pub id: String,
    pub class: DoorClass,
    /// The handle pose when closed, in the map frame.
    pub handle_pose: HandlePose,
    /// The learned kinematic model and its parameters (map frame), once opened.
    #[serde(default)]
    pub model: Option<ArticulationModel>,
    /// The last opening's handle trajectory (map frame).
    #[serde(default)]
    pub trajectory: Vec<Vector3<f64>>,
    /// Opening reached: radians for revolute, metres for prismatic.
    #[serde(default)]
    pub opening: Option<f64>,
    /// When it was last opened, seconds since the Unix epoch.
    #[serde(default)]
    pub last_opened_unix: Option<i64>,
    /// How many attempts to open it failed.
    #[serde(default)]
    pub failures: u32,
    /// Whether the door pulls itself shut (a closer beating its friction), as last felt.
    #[serde(default)]
    pub self_closing: Option<bool>,
    /// Which way it opens from the side the robot grasps it, as last found by the wrist.
    #[serde(default)]
    pub opens: Option<OpenDirection>,
    /// The door's geometry over all its openings (map frame) with its uncertainty: one
    /// door, one model, refined by each visit. `model` is its mean.
    #[serde(default)]
    pub posterior: Option<DoorPosterior>,
}

impl DoorRecord {
    /// The door's normal in the map frame: the handle frame's `z` points into the door.
    pub fn normal(&self) -> Vector3<f64> {
        self.handle_pose
            .to_isometry()
            .map_or(Vector3::x(), |p| p.rotation * Vector3::z())
    }

    /// Refines the door's model with one more opening (`model` fitted to `trajectory`,
    /// noise `sigma`): when the new fit's hinge (or slide) agrees with the stored
    /// posterior, the two fuse and `model` becomes their mean; otherwise (another kind,
    /// another hinge: the door was replaced, or the old fit was wrong) the new opening
    /// starts the posterior again. Returns whether it fused.
    pub fn refine_model(
        &mut self,
        model: Option<ArticulationModel>,
        trajectory: &[Vector3<f64>],
        sigma: f64,
    ) -> bool {
        self.trajectory = trajectory.to_vec();
        let Some(model) = model else {
            self.model = None;
            self.posterior = None;
            return false;
        };
        let own = DoorPosterior::from_fit(&model, trajectory, sigma, &self.normal());
        let fused = match (&self.posterior, &own) {
            (Some(stored), Some(own))
                if stored.agrees_with(own, crate::learning::Geometry::Axis) =>
            {
                stored.fused(own)
            }
            _ => None,
        };
        let merged = fused.is_some();
        self.posterior = fused.or(own);
        self.model = Some(
            self.posterior
                .as_ref()
                .and_then(|p| p.applied_to(&model))
                .unwrap_or(model),
        );
        merged
    }

    /// A door known by its class and handle pose only.
    pub fn new(id: impl Into<String>, class: DoorClass, handle_pose: HandlePose) -> Self {
        DoorRecord {
            id: id.into(),
            class,
            handle_pose,
            model: None,
            trajectory: Vec::new(),
            opening: None,
            last_opened_unix: None,
            failures: 0,
            self_closing: None,
            opens: None,
            posterior: None,
        }
    }
}

/// The whole map as one document, for YAML import and export.
#[derive(Debug, Clone, Default, PartialEq, Serialize, Deserialize)]
pub struct MapDocument {
    #[serde(default)]
    pub doors: Vec<DoorRecord>,
    #[serde(default)]
    pub experiences: Vec<Experience>,
}
