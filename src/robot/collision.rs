//! Collision checking with parry3d: the robot's primitive collision shapes at a configuration
//! against world shapes (door panels, walls, handles) and against each other, plus distance
//! queries for safety margins.
//!
//! Self-collision skips adjacent links: a link and the nearest ancestor that has collision
//! geometry (so geometry-less frames between them do not hide the adjacency), and any pair
//! explicitly allowed (e.g. the HSR's finger pairs, which touch when the hand closes).
//! Mesh geometry is skipped; it is counted in [`CollisionModel::skipped_meshes`].

use nalgebra::{Isometry3, UnitQuaternion, Vector3};
use parry3d_f64::query;
use parry3d_f64::shape::SharedShape;

use super::kinematics::forward_kinematics_into;
use super::model::Geometry;
use super::{ModelError, RobotModel};
use crate::geometry::glam_convert::to_parry_pose;

/// One primitive attached to a link.
#[derive(Clone)]
pub struct LinkShape {
    pub link: usize,
    /// Pose of the parry shape in the link frame (URDF origin, plus the axis change for
    /// cylinders: parry's cylinders are along Y, URDF's along Z).
    pub local: Isometry3<f64>,
    pub shape: SharedShape,
}

/// A named obstacle in the chain's root frame.
#[derive(Clone)]
pub struct WorldObject {
    pub name: String,
    pub pose: Isometry3<f64>,
    pub shape: SharedShape,
}

impl WorldObject {
    /// An obstacle from a primitive [`Geometry`] (meshes are refused).
    pub fn new(
        name: impl Into<String>,
        pose: Isometry3<f64>,
        geometry: &Geometry,
    ) -> Result<Self, ModelError> {
        let name = name.into();
        let (shape, correction) =
            shape_from_geometry(geometry).ok_or_else(|| ModelError::BadGeometry {
                link: name.clone(),
                reason: "world objects must be primitives with positive, finite sizes".into(),
            })?;
        Ok(Self {
            name,
            pose: pose * correction,
            shape,
        })
    }

    /// A box of full side lengths `size` centred at `pose`.
    pub fn cuboid(
        name: impl Into<String>,
        pose: Isometry3<f64>,
        size: Vector3<f64>,
    ) -> Result<Self, ModelError> {
        Self::new(name, pose, &Geometry::Box { size })
    }
}

/// What collided (or is closest): link names, or a link and a world object name.
#[derive(Debug, Clone, PartialEq)]
pub struct CollisionPair {
    pub first: String,
    pub second: String,
    /// Separation distance (0 when touching or overlapping).
    pub distance: f64,
}

/// The robot's collision shapes and the link pairs checked for self-collision.
#[derive(Clone)]
pub struct CollisionModel {
    pub shapes: Vec<LinkShape>,
    /// Pairs of indices into `shapes` tested for self-collision.
    pub self_pairs: Vec<(usize, usize)>,
    pub link_names: Vec<String>,
    pub skipped_meshes: usize,
    link_poses: Vec<Isometry3<f64>>,
}

impl std::fmt::Debug for CollisionModel {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("CollisionModel")
            .field("shapes", &self.shapes.len())
            .field("self_pairs", &self.self_pairs.len())
            .field("skipped_meshes", &self.skipped_meshes)
            .finish()
    }
}

impl CollisionModel {
    /// Collects the primitive collision shapes of `model` and the non-adjacent pairs.
    pub fn new(model: &RobotModel) -> Self {
        let mut shapes = Vec::new();
        let mut skipped_meshes = 0;
        for (link_id, link) in model.links.iter().enumerate() {
            for g in &link.collisions {
                match shape_from_geometry(&g.geometry) {
                    Some((shape, correction)) => shapes.push(LinkShape {
                        link: link_id,
                        local: g.origin * correction,
                        shape,
                    }),
                    None => skipped_meshes += 1,
                }
            }
        }
        let has_geometry: Vec<bool> = (0..model.links.len())
            .map(|l| shapes.iter().any(|s| s.link == l))
            .collect();
        // Nearest ancestor with geometry, for every link.
        let geometric_parent: Vec<Option<usize>> = (0..model.links.len())
            .map(|l| {
                let mut current = model.parent_link(l);
                while let Some(p) = current {
                    if has_geometry[p] {
                        return Some(p);
                    }
                    current = model.parent_link(p);
                }
                None
            })
            .collect();
        let mut self_pairs = Vec::new();
        for i in 0..shapes.len() {
            for j in i + 1..shapes.len() {
                let (a, b) = (shapes[i].link, shapes[j].link);
                let adjacent =
                    a == b || geometric_parent[a] == Some(b) || geometric_parent[b] == Some(a);
                if !adjacent {
                    self_pairs.push((i, j));
                }
            }
        }
        Self {
            shapes,
            self_pairs,
            link_names: model.links.iter().map(|l| l.name.clone()).collect(),
            skipped_meshes,
            link_poses: vec![Isometry3::identity(); model.links.len()],
        }
    }

    /// Stops checking the pair of links `a`, `b` for self-collision.
    pub fn allow_pair(&mut self, model: &RobotModel, a: &str, b: &str) -> Result<(), ModelError> {
        let (a, b) = (model.link_id(a)?, model.link_id(b)?);
        let shapes = &self.shapes;
        self.self_pairs.retain(|&(i, j)| {
            let (x, y) = (shapes[i].link, shapes[j].link);
            !((x == a && y == b) || (x == b && y == a))
        });
        Ok(())
    }

    /// Computes link poses for `q` (kept inside the model) so the queries below can run.
    pub fn update(&mut self, model: &RobotModel, q: &[f64]) -> Result<(), ModelError> {
        if self.link_poses.len() != model.links.len() {
            return Err(ModelError::BadConfiguration(
                "collision model built for another robot".into(),
            ));
        }
        forward_kinematics_into(model, q, &mut self.link_poses)
    }

    /// Takes link poses already computed for the robot's configuration (a simulator keeps
    /// them every step), instead of running the forward kinematics again.
    pub fn set_link_poses(&mut self, poses: &[Isometry3<f64>]) -> Result<(), ModelError> {
        if poses.len() != self.link_poses.len() {
            return Err(ModelError::BadConfiguration(
                "link poses of another robot".into(),
            ));
        }
        self.link_poses.copy_from_slice(poses);
        Ok(())
    }

    /// Poses of the links at the last [`Self::update`].
    pub fn link_poses(&self) -> &[Isometry3<f64>] {
        &self.link_poses
    }

    fn shape_pose(&self, s: &LinkShape) -> parry3d_f64::math::Pose {
        to_parry_pose(&(self.link_poses[s.link] * s.local))
    }

    /// The first robot shape closer than `margin` to a world object (`margin = 0`: touching or
    /// overlapping), at the last [`Self::update`].
    pub fn first_world_collision(
        &self,
        world: &[WorldObject],
        margin: f64,
    ) -> Option<CollisionPair> {
        for s in &self.shapes {
            let ps = self.shape_pose(s);
            for o in world {
                let po = to_parry_pose(&o.pose);
                if let Some(d) = within(&ps, &s.shape, &po, &o.shape, margin) {
                    return Some(CollisionPair {
                        first: self.link_names[s.link].clone(),
                        second: o.name.clone(),
                        distance: d,
                    });
                }
            }
        }
        None
    }

    /// Every robot shape touching or overlapping a world object at the last update, as
    /// `(link index, world index)` pairs (one per pair, however many shapes a link has). A
    /// bounding-sphere test rejects far pairs before the exact one.
    pub fn world_contacts(&self, world: &[WorldObject]) -> Vec<(usize, usize)> {
        let spheres: Vec<(Vector3<f64>, f64)> = world
            .iter()
            .map(|o| bounding_sphere(&o.pose, &o.shape))
            .collect();
        let mut pairs = Vec::new();
        for s in &self.shapes {
            let pose = self.link_poses[s.link] * s.local;
            let (centre, radius) = bounding_sphere(&pose, &s.shape);
            let ps = to_parry_pose(&pose);
            for (k, o) in world.iter().enumerate() {
                let (c, r) = spheres[k];
                if (centre - c).norm() > radius + r || pairs.contains(&(s.link, k)) {
                    continue;
                }
                if within(&ps, &s.shape, &to_parry_pose(&o.pose), &o.shape, 0.0).is_some() {
                    pairs.push((s.link, k));
                }
            }
        }
        pairs
    }

    /// The first pair of non-adjacent links closer than `margin`, at the last update.
    pub fn first_self_collision(&self, margin: f64) -> Option<CollisionPair> {
        for &(i, j) in &self.self_pairs {
            let (a, b) = (&self.shapes[i], &self.shapes[j]);
            if let Some(d) = within(
                &self.shape_pose(a),
                &a.shape,
                &self.shape_pose(b),
                &b.shape,
                margin,
            ) {
                return Some(CollisionPair {
                    first: self.link_names[a.link].clone(),
                    second: self.link_names[b.link].clone(),
                    distance: d,
                });
            }
        }
        None
    }

    /// The closest robot–world pair and its distance (`None` with no shapes or objects).
    pub fn min_world_distance(&self, world: &[WorldObject]) -> Option<CollisionPair> {
        let mut best: Option<CollisionPair> = None;
        for s in &self.shapes {
            let ps = self.shape_pose(s);
            for o in world {
                let d = distance(&ps, &s.shape, &to_parry_pose(&o.pose), &o.shape);
                if best.as_ref().is_none_or(|b| d < b.distance) {
                    best = Some(CollisionPair {
                        first: self.link_names[s.link].clone(),
                        second: o.name.clone(),
                        distance: d,
                    });
                }
            }
        }
        best
    }

    /// The closest pair of non-adjacent links and its distance.
    pub fn min_self_distance(&self) -> Option<CollisionPair> {
        let mut best: Option<CollisionPair> = None;
        for &(i, j) in &self.self_pairs {
            let (a, b) = (&self.shapes[i], &self.shapes[j]);
            let d = distance(&self.shape_pose(a), &a.shape, &self.shape_pose(b), &b.shape);
            if best.as_ref().is_none_or(|x| d < x.distance) {
                best = Some(CollisionPair {
                    first: self.link_names[a.link].clone(),
                    second: self.link_names[b.link].clone(),
                    distance: d,
                });
            }
        }
        best
    }

    /// Whether configuration `q` is free of world and self collisions with `margin`.
    pub fn is_free(
        &mut self,
        model: &RobotModel,
        q: &[f64],
        world: &[WorldObject],
        margin: f64,
    ) -> Result<bool, ModelError> {
        self.update(model, q)?;
        Ok(self.first_world_collision(world, margin).is_none()
            && self.first_self_collision(margin).is_none())
    }
}

/// `Some(distance)` when two shapes are closer than `margin` (or intersect for `margin = 0`).
fn within(
    p1: &parry3d_f64::math::Pose,
    s1: &SharedShape,
    p2: &parry3d_f64::math::Pose,
    s2: &SharedShape,
    margin: f64,
) -> Option<f64> {
    if margin <= 0.0 {
        let hit = query::intersection_test(p1, s1.as_ref(), p2, s2.as_ref())
            .map(|r| r.intersecting)
            .unwrap_or(false);
        hit.then_some(0.0)
    } else {
        let d = distance(p1, s1, p2, s2);
        (d < margin).then_some(d)
    }
}

fn distance(
    p1: &parry3d_f64::math::Pose,
    s1: &SharedShape,
    p2: &parry3d_f64::math::Pose,
    s2: &SharedShape,
) -> f64 {
    // All primitive pairs are supported by parry's default dispatcher.
    query::distance(p1, s1.as_ref(), p2, s2.as_ref())
        .map(|r| r.distance)
        .unwrap_or(f64::INFINITY)
}

/// A sphere around a posed shape (centre in the pose's frame of reference, radius).
fn bounding_sphere(pose: &Isometry3<f64>, shape: &SharedShape) -> (Vector3<f64>, f64) {
    let sphere = shape.compute_local_bounding_sphere();
    let centre = crate::geometry::glam_convert::vector_from_parry(&sphere.center);
    (
        (pose * nalgebra::Point3::from(centre)).coords,
        sphere.radius,
    )
}

/// The parry shape for a primitive and the pose correction from URDF's shape frame to parry's
/// (cylinders: URDF axis Z, parry axis Y, so rotate by +90° about X). Meshes give `None`.
pub fn shape_from_geometry(geometry: &Geometry) -> Option<(SharedShape, Isometry3<f64>)> {
    let ok = |v: f64| v.is_finite() && v > 0.0;
    match *geometry {
        Geometry::Box { size } if size.iter().all(|&v| ok(v)) => Some((
            SharedShape::cuboid(size.x / 2.0, size.y / 2.0, size.z / 2.0),
            Isometry3::identity(),
        )),
        Geometry::Cylinder { radius, length } if ok(radius) && ok(length) => {
            let y_to_z = Isometry3::from_parts(
                nalgebra::Translation3::identity(),
                UnitQuaternion::from_axis_angle(&Vector3::x_axis(), std::f64::consts::FRAC_PI_2),
            );
            Some((SharedShape::cylinder(length / 2.0, radius), y_to_z))
        }
        Geometry::Capsule { radius, length }
            if ok(radius) && length.is_finite() && length >= 0.0 =>
        {
            Some((
                SharedShape::capsule_z(length / 2.0, radius),
                Isometry3::identity(),
            ))
        }
        Geometry::Sphere { radius } if ok(radius) => {
            Some((SharedShape::ball(radius), Isometry3::identity()))
        }
        _ => None,
    }
}
