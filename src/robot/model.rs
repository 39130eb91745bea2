//! The loaded robot: links in topological order (every parent before its children), the
//! joint that carries each link, and the independent joint variables `q`.
//!
//! Mimic joints are not variables: their value is `multiplier · q[source] + offset`.

use std::collections::HashMap;

use nalgebra::{Isometry3, Translation3, Unit, UnitQuaternion, Vector3};
use rand::Rng;

use super::ModelError;

/// How a joint moves its child relative to its parent.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum JointKind {
    /// Rigid connection.
    Fixed,
    /// Rotation about `axis` within limits.
    Revolute,
    /// Rotation about `axis` without limits.
    Continuous,
    /// Translation along `axis` within limits.
    Prismatic,
}

/// Where a movable joint's value comes from.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum JointDrive {
    /// A fixed joint.
    None,
    /// The joint is the independent variable `q[index]`.
    Variable(usize),
    /// The joint follows `multiplier · q[source] + offset`.
    Mimic {
        source: usize,
        multiplier: f64,
        offset: f64,
    },
}

impl JointDrive {
    /// The joint's position for configuration `q` (0 for fixed joints).
    #[inline]
    pub fn position(&self, q: &[f64]) -> f64 {
        match *self {
            JointDrive::None => 0.0,
            JointDrive::Variable(i) => q[i],
            JointDrive::Mimic {
                source,
                multiplier,
                offset,
            } => multiplier * q[source] + offset,
        }
    }
}

/// A joint: `T_child = T_parent · origin · motion(axis, position)`.
#[derive(Debug, Clone)]
pub struct Joint {
    pub name: String,
    pub kind: JointKind,
    /// Index of the parent link.
    pub parent: usize,
    /// Index of the child link.
    pub child: usize,
    /// Pose of the joint frame in the parent link frame.
    pub origin: Isometry3<f64>,
    /// Motion axis in the joint frame.
    pub axis: Unit<Vector3<f64>>,
    pub drive: JointDrive,
    /// URDF limits of this joint (−∞, ∞ for continuous and fixed joints).
    pub lower: f64,
    pub upper: f64,
}

impl Joint {
    /// `motion(axis, position)`: the rotation or translation the joint adds after its origin.
    #[inline]
    pub fn motion(&self, position: f64) -> Isometry3<f64> {
        match self.kind {
            JointKind::Fixed => Isometry3::identity(),
            JointKind::Revolute | JointKind::Continuous => Isometry3::from_parts(
                Translation3::identity(),
                UnitQuaternion::from_axis_angle(&self.axis, position),
            ),
            JointKind::Prismatic => Isometry3::from_parts(
                Translation3::from(self.axis.into_inner() * position),
                UnitQuaternion::identity(),
            ),
        }
    }

    /// `origin · motion(axis, position(q))`: the child frame in the parent frame.
    #[inline]
    pub fn transform(&self, q: &[f64]) -> Isometry3<f64> {
        match self.kind {
            JointKind::Fixed => self.origin,
            _ => self.origin * self.motion(self.drive.position(q)),
        }
    }
}

/// A primitive or mesh collision/visual shape, sized in metres.
#[derive(Debug, Clone, PartialEq)]
pub enum Geometry {
    /// Full side lengths.
    Box {
        size: Vector3<f64>,
    },
    /// Axis along the local Z, as in URDF.
    Cylinder {
        radius: f64,
        length: f64,
    },
    /// Axis along the local Z; `length` is between the two hemisphere centres.
    Capsule {
        radius: f64,
        length: f64,
    },
    Sphere {
        radius: f64,
    },
    /// A mesh file reference; jamb's collision checker ignores meshes.
    Mesh {
        filename: String,
        scale: Vector3<f64>,
    },
}

/// A shape placed in its link's frame.
#[derive(Debug, Clone, PartialEq)]
pub struct LinkGeometry {
    pub origin: Isometry3<f64>,
    pub geometry: Geometry,
}

/// A rigid body of the robot.
#[derive(Debug, Clone)]
pub struct Link {
    pub name: String,
    /// The joint whose child this link is (`None` for the root).
    pub parent_joint: Option<usize>,
    pub collisions: Vec<LinkGeometry>,
}

/// An independent joint variable: one entry of the configuration vector `q`.
#[derive(Debug, Clone)]
pub struct Variable {
    /// Name of the joint it drives directly.
    pub name: String,
    /// Index of that joint.
    pub joint: usize,
    pub lower: f64,
    pub upper: f64,
    /// Continuous joints wrap around and have infinite limits.
    pub continuous: bool,
}

impl Variable {
    /// True when the variable cannot move (URDF limits with `lower == upper`).
    pub fn is_locked(&self) -> bool {
        !self.continuous && self.lower == self.upper
    }
}

/// A kinematic tree with its joint variables. Links are in topological order, `links[0]` is
/// the root, and `joints[j].child > joints[j].parent` for every joint.
#[derive(Debug, Clone)]
pub struct RobotModel {
    pub name: String,
    pub links: Vec<Link>,
    pub joints: Vec<Joint>,
    pub variables: Vec<Variable>,
    link_index: HashMap<String, usize>,
    joint_index: HashMap<String, usize>,
    variable_index: HashMap<String, usize>,
}

impl RobotModel {
    /// Assembles a model from parts that are already in topological order. Used by the
    /// URDF loader, which establishes the ordering and validity invariants.
    pub(crate) fn from_parts(
        name: String,
        links: Vec<Link>,
        joints: Vec<Joint>,
        variables: Vec<Variable>,
    ) -> Self {
        let link_index = links
            .iter()
            .enumerate()
            .map(|(i, l)| (l.name.clone(), i))
            .collect();
        let joint_index = joints
            .iter()
            .enumerate()
            .map(|(i, j)| (j.name.clone(), i))
            .collect();
        let variable_index = variables
            .iter()
            .enumerate()
            .map(|(i, v)| (v.name.clone(), i))
            .collect();
        Self {
            name,
            links,
            joints,
            variables,
            link_index,
            joint_index,
            variable_index,
        }
    }

    /// Number of independent joint variables (length of `q`).
    pub fn dof(&self) -> usize {
        self.variables.len()
    }

    /// The root link (no parent joint).
    pub fn root(&self) -> &Link {
        &self.links[0]
    }

    /// Index of a link by name.
    pub fn link_id(&self, name: &str) -> Result<usize, ModelError> {
        self.link_index
            .get(name)
            .copied()
            .ok_or_else(|| ModelError::MissingLink(name.to_owned()))
    }

    /// Index of a joint by name.
    pub fn joint_id(&self, name: &str) -> Result<usize, ModelError> {
        self.joint_index
            .get(name)
            .copied()
            .ok_or_else(|| ModelError::MissingJoint(name.to_owned()))
    }

    /// Index in `q` of the variable that a (non-mimic, movable) joint defines.
    pub fn variable_id(&self, joint_name: &str) -> Result<usize, ModelError> {
        self.variable_index
            .get(joint_name)
            .copied()
            .ok_or_else(|| ModelError::MissingJoint(joint_name.to_owned()))
    }

    /// Parent link of `link`, or `None` for the root.
    pub fn parent_link(&self, link: usize) -> Option<usize> {
        self.links[link].parent_joint.map(|j| self.joints[j].parent)
    }

    /// The configuration closest to all-zeros within limits.
    pub fn neutral_configuration(&self) -> Vec<f64> {
        self.variables
            .iter()
            .map(|v| 0.0_f64.clamp(v.lower, v.upper))
            .collect()
    }

    /// A uniformly random configuration within limits; continuous joints in `[-π, π)`.
    pub fn random_configuration<R: Rng + ?Sized>(&self, rng: &mut R) -> Vec<f64> {
        self.variables
            .iter()
            .map(|v| {
                if v.continuous {
                    rng.random_range(-std::f64::consts::PI..std::f64::consts::PI)
                } else if v.lower < v.upper {
                    rng.random_range(v.lower..=v.upper)
                } else {
                    v.lower
                }
            })
            .collect()
    }

    /// Checks that `q` has one finite value per variable.
    pub fn check_configuration(&self, q: &[f64]) -> Result<(), ModelError> {
        if q.len() != self.dof() {
            return Err(ModelError::BadConfiguration(format!(
                "expected {} values, got {}",
                self.dof(),
                q.len()
            )));
        }
        if let Some(i) = q.iter().position(|v| !v.is_finite()) {
            return Err(ModelError::BadConfiguration(format!(
                "value for `{}` is not finite",
                self.variables[i].name
            )));
        }
        Ok(())
    }
}
