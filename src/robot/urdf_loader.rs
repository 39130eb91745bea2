//! Builds a [`RobotModel`] from any URDF (via urdf-rs): revolute, continuous, prismatic,
//! fixed and mimic joints, with typed errors for malformed files, missing links and
//! links that do not form one tree.

use std::collections::{HashMap, VecDeque};
use std::path::Path;

use nalgebra::{Isometry3, Vector3};

use super::model::{
    Geometry, Joint, JointDrive, JointKind, Link, LinkGeometry, RobotModel, Variable,
};
use super::ModelError;
use crate::geometry::isometry_from_xyz_rpy;

impl RobotModel {
    /// Loads a URDF file.
    pub fn from_urdf_file(path: impl AsRef<Path>) -> Result<Self, ModelError> {
        let path = path.as_ref();
        let text = crate::files::read_to_string(path)
            .map_err(|e| ModelError::Parse(format!("{}: {e}", path.display())))?;
        Self::from_urdf_str(&text)
    }

    /// Loads a URDF document held in memory.
    pub fn from_urdf_str(text: &str) -> Result<Self, ModelError> {
        let robot =
            urdf_rs::read_from_string(text).map_err(|e| ModelError::Parse(e.to_string()))?;
        Self::from_urdf(&robot)
    }

    /// Converts a parsed urdf-rs robot.
    pub fn from_urdf(robot: &urdf_rs::Robot) -> Result<Self, ModelError> {
        build(robot)
    }
}

fn build(robot: &urdf_rs::Robot) -> Result<RobotModel, ModelError> {
    if robot.links.is_empty() {
        return Err(ModelError::Empty);
    }
    let mut link_by_name: HashMap<&str, usize> = HashMap::new();
    for (i, l) in robot.links.iter().enumerate() {
        if link_by_name.insert(l.name.as_str(), i).is_some() {
            return Err(ModelError::Duplicate {
                kind: "link",
                name: l.name.clone(),
            });
        }
    }
    let mut joint_by_name: HashMap<&str, usize> = HashMap::new();
    // For each URDF link, the URDF joint whose child it is.
    let mut parent_joint_of: Vec<Option<usize>> = vec![None; robot.links.len()];
    // For each URDF link, the URDF joints it is the parent of.
    let mut children_of: Vec<Vec<usize>> = vec![Vec::new(); robot.links.len()];
    for (j, joint) in robot.joints.iter().enumerate() {
        if joint_by_name.insert(joint.name.as_str(), j).is_some() {
            return Err(ModelError::Duplicate {
                kind: "joint",
                name: joint.name.clone(),
            });
        }
        let parent = *link_by_name
            .get(joint.parent.link.as_str())
            .ok_or_else(|| ModelError::MissingLink(joint.parent.link.clone()))?;
        let child = *link_by_name
            .get(joint.child.link.as_str())
            .ok_or_else(|| ModelError::MissingLink(joint.child.link.clone()))?;
        if let Some(other) = parent_joint_of[child] {
            return Err(ModelError::NotATree(format!(
                "link `{}` is the child of both `{}` and `{}`",
                joint.child.link, robot.joints[other].name, joint.name
            )));
        }
        parent_joint_of[child] = Some(j);
        children_of[parent].push(j);
    }
    let roots: Vec<usize> = (0..robot.links.len())
        .filter(|&i| parent_joint_of[i].is_none())
        .collect();
    if roots.len() != 1 {
        let names: Vec<&str> = roots
            .iter()
            .map(|&i| robot.links[i].name.as_str())
            .collect();
        return Err(ModelError::NotATree(format!(
            "expected exactly one root link, found {}: {names:?}",
            roots.len()
        )));
    }

    // Breadth-first order from the root: every parent precedes its children.
    let mut order: Vec<usize> = Vec::with_capacity(robot.links.len());
    let mut joint_order: Vec<usize> = Vec::with_capacity(robot.joints.len());
    let mut queue = VecDeque::from([roots[0]]);
    while let Some(l) = queue.pop_front() {
        order.push(l);
        for &j in &children_of[l] {
            joint_order.push(j);
            queue.push_back(link_by_name[robot.joints[j].child.link.as_str()]);
        }
    }
    if order.len() != robot.links.len() {
        return Err(ModelError::NotATree(
            "some links are in a cycle, unreachable from the root".into(),
        ));
    }
    let mut new_link_index = vec![0usize; robot.links.len()];
    for (new, &old) in order.iter().enumerate() {
        new_link_index[old] = new;
    }
    let mut new_joint_index = vec![0usize; robot.joints.len()];
    for (new, &old) in joint_order.iter().enumerate() {
        new_joint_index[old] = new;
    }

    // Variables: movable joints that are not mimics, in tree order.
    let mut variables = Vec::new();
    let mut variable_of_joint: HashMap<usize, usize> = HashMap::new();
    for (new_j, &old_j) in joint_order.iter().enumerate() {
        let uj = &robot.joints[old_j];
        let (kind, lower, upper) = joint_kind_and_limits(uj)?;
        if kind != JointKind::Fixed && uj.mimic.is_none() {
            variable_of_joint.insert(old_j, variables.len());
            variables.push(Variable {
                name: uj.name.clone(),
                joint: new_j,
                lower,
                upper,
                continuous: kind == JointKind::Continuous,
            });
        }
    }

    let mut joints = Vec::with_capacity(robot.joints.len());
    for &old_j in &joint_order {
        let uj = &robot.joints[old_j];
        let (kind, lower, upper) = joint_kind_and_limits(uj)?;
        let origin = checked_pose(&uj.origin.xyz.0, &uj.origin.rpy.0).ok_or_else(|| {
            ModelError::BadJoint {
                joint: uj.name.clone(),
                reason: "origin is not finite".into(),
            }
        })?;
        let raw_axis = Vector3::from(uj.axis.xyz.0);
        let axis = if kind == JointKind::Fixed {
            Vector3::x_axis()
        } else {
            crate::geometry::pose::unit_direction(raw_axis, "joint axis").map_err(|e| {
                ModelError::BadJoint {
                    joint: uj.name.clone(),
                    reason: e.to_string(),
                }
            })?
        };
        let drive = if kind == JointKind::Fixed {
            JointDrive::None
        } else if uj.mimic.is_some() {
            resolve_mimic(robot, old_j, &joint_by_name, &variable_of_joint)?
        } else {
            JointDrive::Variable(variable_of_joint[&old_j])
        };
        joints.push(Joint {
            name: uj.name.clone(),
            kind,
            parent: new_link_index[link_by_name[uj.parent.link.as_str()]],
            child: new_link_index[link_by_name[uj.child.link.as_str()]],
            origin,
            axis,
            drive,
            lower,
            upper,
        });
    }

    let mut links = Vec::with_capacity(order.len());
    for &old in &order {
        let ul = &robot.links[old];
        let collisions = ul
            .collision
            .iter()
            .map(|c| convert_geometry(&ul.name, &c.origin, &c.geometry))
            .collect::<Result<Vec<_>, _>>()?;
        links.push(Link {
            name: ul.name.clone(),
            parent_joint: parent_joint_of[old].map(|j| new_joint_index[j]),
            collisions,
        });
    }
    Ok(RobotModel::from_parts(
        robot.name.clone(),
        links,
        joints,
        variables,
    ))
}

fn checked_pose(xyz: &[f64; 3], rpy: &[f64; 3]) -> Option<Isometry3<f64>> {
    (xyz.iter().chain(rpy.iter()).all(|v| v.is_finite())).then(|| isometry_from_xyz_rpy(*xyz, *rpy))
}

/// The joint's kind and its usable limits (±∞ for continuous, 0 for fixed).
fn joint_kind_and_limits(j: &urdf_rs::Joint) -> Result<(JointKind, f64, f64), ModelError> {
    let bad = |reason: String| ModelError::BadJoint {
        joint: j.name.clone(),
        reason,
    };
    let (lo, hi) = (j.limit.lower, j.limit.upper);
    match j.joint_type {
        urdf_rs::JointType::Fixed => Ok((JointKind::Fixed, 0.0, 0.0)),
        urdf_rs::JointType::Continuous => {
            Ok((JointKind::Continuous, f64::NEG_INFINITY, f64::INFINITY))
        }
        urdf_rs::JointType::Revolute | urdf_rs::JointType::Prismatic => {
            let kind = if j.joint_type == urdf_rs::JointType::Revolute {
                JointKind::Revolute
            } else {
                JointKind::Prismatic
            };
            if lo.is_nan() || hi.is_nan() {
                return Err(bad("limit is NaN".into()));
            }
            if lo > hi {
                return Err(bad(format!("lower limit {lo} exceeds upper limit {hi}")));
            }
            if !lo.is_finite() || !hi.is_finite() {
                if kind == JointKind::Revolute {
                    // URDF 1.2: an omitted revolute limit means an unbounded (continuous) joint.
                    return Ok((JointKind::Continuous, f64::NEG_INFINITY, f64::INFINITY));
                }
                return Err(bad("prismatic joint needs finite limits".into()));
            }
            Ok((kind, lo, hi))
        }
        ref other => Err(ModelError::UnsupportedJoint {
            joint: j.name.clone(),
            kind: format!("{other:?}"),
        }),
    }
}

/// Follows a chain of mimics to an independent variable, composing `a·(b·q + c) + d`.
fn resolve_mimic(
    robot: &urdf_rs::Robot,
    joint: usize,
    joint_by_name: &HashMap<&str, usize>,
    variable_of_joint: &HashMap<usize, usize>,
) -> Result<JointDrive, ModelError> {
    let name = &robot.joints[joint].name;
    let (mut multiplier, mut offset) = (1.0, 0.0);
    let mut current = joint;
    for _ in 0..robot.joints.len() {
        let Some(m) = &robot.joints[current].mimic else {
            return match variable_of_joint.get(&current) {
                Some(&source) => Ok(JointDrive::Mimic {
                    source,
                    multiplier,
                    offset,
                }),
                None => Err(ModelError::BadJoint {
                    joint: name.clone(),
                    reason: format!("mimics fixed joint `{}`", robot.joints[current].name),
                }),
            };
        };
        let a = m.multiplier.unwrap_or(1.0);
        let b = m.offset.unwrap_or(0.0);
        if !a.is_finite() || !b.is_finite() {
            return Err(ModelError::BadJoint {
                joint: name.clone(),
                reason: "mimic factor is not finite".into(),
            });
        }
        // value(current) = a · value(source) + b, so the composed map is multiplier·(a·x + b) + offset.
        offset += multiplier * b;
        multiplier *= a;
        current = *joint_by_name
            .get(m.joint.as_str())
            .ok_or_else(|| ModelError::BadJoint {
                joint: name.clone(),
                reason: format!("mimics unknown joint `{}`", m.joint),
            })?;
    }
    Err(ModelError::BadJoint {
        joint: name.clone(),
        reason: "mimic joints form a cycle".into(),
    })
}

fn convert_geometry(
    link: &str,
    origin: &urdf_rs::Pose,
    geometry: &urdf_rs::Geometry,
) -> Result<LinkGeometry, ModelError> {
    let bad = |reason: &str| ModelError::BadGeometry {
        link: link.to_owned(),
        reason: reason.to_owned(),
    };
    let positive = |v: f64| v.is_finite() && v > 0.0;
    let origin =
        checked_pose(&origin.xyz.0, &origin.rpy.0).ok_or_else(|| bad("origin is not finite"))?;
    let geometry = match geometry {
        urdf_rs::Geometry::Box { size } => {
            if !size.0.iter().all(|&v| positive(v)) {
                return Err(bad("box sizes must be positive"));
            }
            Geometry::Box {
                size: Vector3::from(size.0),
            }
        }
        urdf_rs::Geometry::Cylinder { radius, length } => {
            if !positive(*radius) || !positive(*length) {
                return Err(bad("cylinder radius and length must be positive"));
            }
            Geometry::Cylinder {
                radius: *radius,
                length: *length,
            }
        }
        urdf_rs::Geometry::Capsule { radius, length } => {
            if !(positive(*radius) && length.is_finite() && *length >= 0.0) {
                return Err(bad(
                    "capsule radius must be positive and length non-negative",
                ));
            }
            Geometry::Capsule {
                radius: *radius,
                length: *length,
            }
        }
        urdf_rs::Geometry::Sphere { radius } => {
            if !positive(*radius) {
                return Err(bad("sphere radius must be positive"));
            }
            Geometry::Sphere { radius: *radius }
        }
        urdf_rs::Geometry::Mesh { filename, scale } => Geometry::Mesh {
            filename: filename.clone(),
            scale: scale
                .as_ref()
                .map(|s| Vector3::from(s.0))
                .unwrap_or_else(|| Vector3::repeat(1.0)),
        },
    };
    Ok(LinkGeometry { origin, geometry })
}
