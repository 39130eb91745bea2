//! The values skills exchange through the blackboard, as JSON: poses, detections, handles,
//! trajectories and kinematic models. Port types in `skills/*.yaml` name these.

use nalgebra::{Isometry3, Quaternion, Translation3, UnitQuaternion, Vector3};
use serde::{Deserialize, Serialize};

use crate::bt::Failure;
use crate::learning::{ArticulationModel, ModelKind, OpenDirection};
use crate::perception::grasp::HandleOrientation;
use crate::perception::Detection;

/// A pose in `odom`: position (m) and orientation as a quaternion `[x, y, z, w]`
/// (port type `Pose`).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct PoseValue {
    pub position: [f64; 3],
    pub orientation: [f64; 4],
}

impl PoseValue {
    pub fn from_isometry(pose: &Isometry3<f64>) -> Self {
        let t = pose.translation.vector;
        let q = pose.rotation.quaternion();
        PoseValue {
            position: [t.x, t.y, t.z],
            orientation: [q.i, q.j, q.k, q.w],
        }
    }

    /// The isometry; a non-finite or zero quaternion is a `PortType` failure.
    pub fn to_isometry(&self) -> Result<Isometry3<f64>, Failure> {
        let [x, y, z, w] = self.orientation;
        let q = Quaternion::new(w, x, y, z);
        let finite = self
            .position
            .iter()
            .chain(self.orientation.iter())
            .all(|v| v.is_finite());
        if !finite || q.norm() < 1e-9 {
            return Err(Failure::new(
                "PortType",
                format!("pose is not a finite rigid transform: {self:?}"),
            ));
        }
        Ok(Isometry3::from_parts(
            Translation3::from(Vector3::from(self.position)),
            UnitQuaternion::from_quaternion(q),
        ))
    }
}

/// What `DetectDoor` saw (port type `Detections`): the boxes of one camera frame, which
/// `EstimateGrasp` then reads from the same frame.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct DetectionsValue {
    /// Which captured frame the boxes belong to.
    pub frame: u64,
    /// Robot time of the frame (s).
    pub stamp: f64,
    /// The door class asked for.
    pub door_class: String,
    /// The detector that produced the boxes (`onnx` or `geometric`).
    pub detector: String,
    pub boxes: Vec<Detection>,
}

/// A handle found by `EstimateGrasp` (port type `Handle`), in `odom`.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct HandleValue {
    pub door_class: String,
    pub centroid: [f64; 3],
    pub orientation: HandleOrientation,
    /// The door's normal, pointing into the door (away from the robot).
    pub door_normal: [f64; 3],
    /// The handle frame (thesis 5.1.2): z into the door, x up.
    pub frame: PoseValue,
    /// The palm pose that grasps it.
    pub grasp: PoseValue,
}

/// The learned model a step follows (port type `KinematicModel`): the model's parameters
/// plus how probable the learner found it.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct ModelValue {
    #[serde(flatten)]
    pub model: ArticulationModel,
    /// Posterior probability of this kind among the candidates.
    #[serde(default)]
    pub posterior: f64,
    /// Observations it was fitted to.
    #[serde(default)]
    pub observations: usize,
}

impl ModelValue {
    pub fn kind(&self) -> ModelKind {
        self.model.kind()
    }
}

/// A handle trajectory (port type `Trajectory`): positions in `odom`, oldest first.
pub type TrajectoryValue = Vec<[f64; 3]>;

/// A firm grasp as `Grasp` leaves it (port type `Hold`), valid until the hand opens: the
/// wrench zero at rest after the fingers closed (`Unlatch` re-zeroes it once the handle is
/// free), where the palm was (odom), the grasp's number in this run (a re-grasp counts
/// again, which tells the learner where a new grasp's points begin), and the frame of the
/// handle as first grasped, in which the class's experiences are stored and recalled.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct HoldValue {
    pub tare: crate::manipulation::Tare,
    pub point: [f64; 3],
    pub grasp: u32,
    #[serde(default)]
    pub anchor: Option<PoseValue>,
    /// The zero taken as the fingers closed, before anything pulled on the door. `Unlatch`'s
    /// re-zero keeps whatever the freed handle still pulled with, which is right for the
    /// steps' constraint force but hides part of a force the door itself exerts (a closer's
    /// pull), which is read against this one.
    #[serde(default)]
    pub grasped_tare: Option<crate::manipulation::Tare>,
}

/// `tare`, or a wrench zero taken now when no grasp handed one over (a step run on its own,
/// a mocked `Grasp`).
pub async fn tare_or_take(
    tare: Option<crate::manipulation::Tare>,
    robot: &crate::robot::interface::Robot,
) -> Result<crate::manipulation::Tare, Failure> {
    match tare {
        Some(t) => Ok(t),
        None => crate::manipulation::Tare::take(robot)
            .await
            .map_err(super::failures::robot_failure),
    }
}

/// The `opens` port: `pull`, `push`, or not known yet (null, unset, empty). Anything else
/// is a `PortType` failure.
pub fn opens_input(ctx: &crate::bt::LeafContext) -> Result<Option<OpenDirection>, Failure> {
    let Some(name) = ctx.input_opt::<String>("opens")? else {
        return Ok(None);
    };
    if name.is_empty() {
        return Ok(None);
    }
    OpenDirection::from_name(&name).map(Some).ok_or_else(|| {
        Failure::new(
            "PortType",
            format!("opens is '{name}'; a door opens by 'pull' or 'push'"),
        )
    })
}

/// The trajectory as vectors.
pub fn trajectory_points(t: &TrajectoryValue) -> Vec<Vector3<f64>> {
    t.iter().map(|p| Vector3::from(*p)).collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn poses_round_trip_and_bad_quaternions_fail() {
        let pose = Isometry3::new(Vector3::new(1.0, 2.0, 3.0), Vector3::new(0.1, -0.2, 0.3));
        let back = PoseValue::from_isometry(&pose).to_isometry().unwrap();
        assert!((back.translation.vector - pose.translation.vector).norm() < 1e-12);
        assert!(back.rotation.angle_to(&pose.rotation) < 1e-12);
        let bad = PoseValue {
            position: [0.0; 3],
            orientation: [0.0; 4],
        };
        assert_eq!(bad.to_isometry().unwrap_err().code, "PortType");
    }

    #[test]
    fn a_model_value_is_the_model_plus_its_posterior() {
        let v = ModelValue {
            model: ArticulationModel::Prismatic {
                origin: Vector3::zeros(),
                direction: Vector3::x(),
            },
            posterior: 0.7,
            observations: 4,
        };
        let json = serde_json::to_value(&v).unwrap();
        assert_eq!(json["model"], "prismatic");
        assert_eq!(json["posterior"], 0.7);
        let back: ModelValue = serde_json::from_value(json).unwrap();
        assert_eq!(back, v);
    }
}
