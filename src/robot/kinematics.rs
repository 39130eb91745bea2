//! Forward kinematics of the whole tree: `T_link = T_parent · origin · motion(q)`, evaluated
//! root-first in one pass thanks to the model's topological link order.

use nalgebra::Isometry3;

use super::{ModelError, RobotModel};
use crate::geometry::FrameTree;

/// Writes the pose of every link in the root frame into `poses` (one entry per link).
///
/// Allocation-free; `q` and `poses` must have the model's sizes (checked, typed error).
pub fn forward_kinematics_into(
    model: &RobotModel,
    q: &[f64],
    poses: &mut [Isometry3<f64>],
) -> Result<(), ModelError> {
    model.check_configuration(q)?;
    if poses.len() != model.links.len() {
        return Err(ModelError::BadConfiguration(format!(
            "pose buffer has {} entries for {} links",
            poses.len(),
            model.links.len()
        )));
    }
    poses[0] = Isometry3::identity();
    for joint in &model.joints {
        // Parents precede children, so the parent's pose is already final.
        poses[joint.child] = poses[joint.parent] * joint.transform(q);
    }
    Ok(())
}

/// The pose of every link in the root frame (allocates the output vector).
pub fn forward_kinematics(
    model: &RobotModel,
    q: &[f64],
) -> Result<Vec<Isometry3<f64>>, ModelError> {
    let mut poses = vec![Isometry3::identity(); model.links.len()];
    forward_kinematics_into(model, q, &mut poses)?;
    Ok(poses)
}

/// The pose of one link in the root frame, walking only its ancestors (allocation-free).
pub fn link_pose(model: &RobotModel, q: &[f64], link: usize) -> Result<Isometry3<f64>, ModelError> {
    model.check_configuration(q)?;
    if link >= model.links.len() {
        return Err(ModelError::MissingLink(format!("#{link}")));
    }
    let mut pose = Isometry3::identity();
    let mut current = link;
    while let Some(j) = model.links[current].parent_joint {
        let joint = &model.joints[j];
        pose = joint.transform(q) * pose;
        current = joint.parent;
    }
    Ok(pose)
}

/// The pose of link `link` in the frame of link `reference`: `T_reference⁻¹ · T_link`
/// (link first, in the order of every frame lookup, e.g. [`FrameTree::lookup`]).
pub fn relative_pose(
    model: &RobotModel,
    q: &[f64],
    link: usize,
    reference: usize,
) -> Result<Isometry3<f64>, ModelError> {
    Ok(link_pose(model, q, reference)?.inverse() * link_pose(model, q, link)?)
}

/// A [`FrameTree`] with every link of the model at configuration `q`, rooted at the model's
/// root link, for TF-style lookups between any two links.
pub fn frame_tree(model: &RobotModel, q: &[f64]) -> Result<FrameTree, ModelError> {
    model.check_configuration(q)?;
    let mut tree = FrameTree::new();
    tree.add_root(&model.root().name);
    for joint in &model.joints {
        tree.set(
            &model.links[joint.parent].name,
            &model.links[joint.child].name,
            joint.transform(q),
        )
        .map_err(|e| ModelError::BadConfiguration(e.to_string()))?;
    }
    Ok(tree)
}
