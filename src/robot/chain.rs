//! A serial chain from a base link down to a tip link, flattened for speed: fixed joints are
//! folded into the next joint's origin, locked joints (`lower == upper`) become fixed, and
//! mimic joints point at the chain variable they follow.
//!
//! Chain FK: `T = O₀ · M₀(q) · O₁ · M₁(q) ⋯ O_tip`, with `Oᵢ` the folded fixed transforms.

use nalgebra::{Isometry3, Unit, Vector3};

use super::model::{JointDrive, JointKind};
use super::{ModelError, RobotModel};

/// One moving joint of a chain.
#[derive(Debug, Clone)]
pub struct ChainJoint {
    /// Fixed transform from the previous moving joint's frame (or the base) to this joint.
    pub origin: Isometry3<f64>,
    pub axis: Unit<Vector3<f64>>,
    /// `true` for prismatic, `false` for revolute/continuous.
    pub prismatic: bool,
    /// Index into the chain's variables.
    pub variable: usize,
    /// Joint position = `multiplier · q_chain[variable] + offset`.
    pub multiplier: f64,
    pub offset: f64,
    /// Model joint index (for names and diagnostics).
    pub model_joint: usize,
}

/// A flattened serial chain with its own variable vector `q_chain`.
#[derive(Debug, Clone)]
pub struct KinematicChain {
    pub base: usize,
    pub tip: usize,
    pub joints: Vec<ChainJoint>,
    /// Fixed transform from the last moving joint to the tip link.
    pub tip_offset: Isometry3<f64>,
    /// Model variable index of each chain variable, in order of first appearance from the base.
    pub variables: Vec<usize>,
    pub lower: Vec<f64>,
    pub upper: Vec<f64>,
    pub continuous: Vec<bool>,
    pub names: Vec<String>,
    /// Number of variables of the model the chain was built from.
    pub model_dof: usize,
}

impl KinematicChain {
    /// The chain from link `base` down to link `tip` (by name).
    pub fn new(model: &RobotModel, base: &str, tip: &str) -> Result<Self, ModelError> {
        let b = model.link_id(base)?;
        let t = model.link_id(tip)?;
        Self::from_ids(model, b, t)
    }

    /// The chain from link index `base` down to link index `tip`.
    pub fn from_ids(model: &RobotModel, base: usize, tip: usize) -> Result<Self, ModelError> {
        // Model joints from the base to the tip.
        let mut path = Vec::new();
        let mut current = tip;
        while current != base {
            let Some(j) = model.links[current].parent_joint else {
                return Err(ModelError::NotConnected {
                    base: model.links[base].name.clone(),
                    tip: model.links[tip].name.clone(),
                });
            };
            path.push(j);
            current = model.joints[j].parent;
        }
        path.reverse();

        let mut chain = KinematicChain {
            base,
            tip,
            joints: Vec::new(),
            tip_offset: Isometry3::identity(),
            variables: Vec::new(),
            lower: Vec::new(),
            upper: Vec::new(),
            continuous: Vec::new(),
            names: Vec::new(),
            model_dof: model.dof(),
        };
        let mut pending = Isometry3::identity();
        for j in path {
            let joint = &model.joints[j];
            let (source, multiplier, offset) = match joint.drive {
                JointDrive::None => (None, 0.0, 0.0),
                JointDrive::Variable(v) => (Some(v), 1.0, 0.0),
                JointDrive::Mimic {
                    source,
                    multiplier,
                    offset,
                } => (Some(source), multiplier, offset),
            };
            let movable = match source {
                Some(v) => !model.variables[v].is_locked(),
                None => false,
            };
            if !movable || joint.kind == JointKind::Fixed {
                // Fold into the pending fixed transform at its (only) position.
                let position =
                    source.map_or(0.0, |v| multiplier * model.variables[v].lower + offset);
                pending *= joint.origin * joint.motion(position);
                continue;
            }
            let v = source.expect("movable joints have a source variable");
            let variable = match chain.variables.iter().position(|&x| x == v) {
                Some(i) => i,
                None => {
                    let var = &model.variables[v];
                    chain.variables.push(v);
                    chain.lower.push(var.lower);
                    chain.upper.push(var.upper);
                    chain.continuous.push(var.continuous);
                    chain.names.push(var.name.clone());
                    chain.variables.len() - 1
                }
            };
            chain.joints.push(ChainJoint {
                origin: pending * joint.origin,
                axis: joint.axis,
                prismatic: joint.kind == JointKind::Prismatic,
                variable,
                multiplier,
                offset,
                model_joint: j,
            });
            pending = Isometry3::identity();
        }
        chain.tip_offset = pending;
        Ok(chain)
    }

    /// Number of chain variables (length of `q_chain`).
    pub fn dof(&self) -> usize {
        self.variables.len()
    }

    /// Chain FK `T_base→tip(q_chain)`; allocation-free. `q` must have [`Self::dof`] finite
    /// entries (typed error otherwise).
    pub fn forward(&self, q: &[f64]) -> Result<Isometry3<f64>, ModelError> {
        self.check(q)?;
        Ok(self.forward_unchecked(q))
    }

    /// Checks that `q` has one finite value per chain variable.
    pub fn check(&self, q: &[f64]) -> Result<(), ModelError> {
        if q.len() != self.dof() {
            return Err(ModelError::BadConfiguration(format!(
                "chain has {} variables ({}), got {} values",
                self.dof(),
                self.names.join(", "),
                q.len()
            )));
        }
        if let Some(i) = q.iter().position(|v| !v.is_finite()) {
            return Err(ModelError::BadConfiguration(format!(
                "value for `{}` is not finite",
                self.names[i]
            )));
        }
        Ok(())
    }

    /// [`Self::forward`] for a `q` already checked.
    pub(crate) fn forward_unchecked(&self, q: &[f64]) -> Isometry3<f64> {
        let mut pose = Isometry3::identity();
        for joint in &self.joints {
            pose *= joint.origin;
            pose *= joint_motion(joint, q);
        }
        pose * self.tip_offset
    }

    /// Copies this chain's variables out of a full model configuration.
    pub fn extract(&self, q_model: &[f64], q_chain: &mut [f64]) -> Result<(), ModelError> {
        self.check_sizes(q_model.len(), q_chain.len())?;
        for (dst, &v) in q_chain.iter_mut().zip(&self.variables) {
            *dst = q_model[v];
        }
        Ok(())
    }

    /// Writes this chain's variables into a full model configuration.
    pub fn insert(&self, q_chain: &[f64], q_model: &mut [f64]) -> Result<(), ModelError> {
        self.check_sizes(q_model.len(), q_chain.len())?;
        for (src, &v) in q_chain.iter().zip(&self.variables) {
            q_model[v] = *src;
        }
        Ok(())
    }

    fn check_sizes(&self, model_len: usize, chain_len: usize) -> Result<(), ModelError> {
        if model_len != self.model_dof || chain_len != self.dof() {
            return Err(ModelError::BadConfiguration(format!(
                "expected {} model and {} chain values, got {model_len} and {chain_len}",
                self.model_dof,
                self.dof()
            )));
        }
        Ok(())
    }

    /// Index of a chain variable by joint name.
    pub fn variable_index(&self, joint_name: &str) -> Option<usize> {
        self.names.iter().position(|n| n == joint_name)
    }

    /// True when `q` is within limits (to `tolerance`) for every chain variable.
    pub fn within_limits(&self, q: &[f64], tolerance: f64) -> bool {
        q.iter()
            .zip(self.lower.iter().zip(&self.upper))
            .all(|(&v, (&lo, &hi))| v >= lo - tolerance && v <= hi + tolerance)
    }
}

/// `motion(axis, multiplier·q[variable] + offset)` of one chain joint.
#[inline]
pub(crate) fn joint_motion(joint: &ChainJoint, q: &[f64]) -> Isometry3<f64> {
    let position = joint.multiplier * q[joint.variable] + joint.offset;
    if joint.prismatic {
        Isometry3::from_parts(
            nalgebra::Translation3::from(joint.axis.into_inner() * position),
            nalgebra::UnitQuaternion::identity(),
        )
    } else {
        Isometry3::from_parts(
            nalgebra::Translation3::identity(),
            nalgebra::UnitQuaternion::from_axis_angle(&joint.axis, position),
        )
    }
}
