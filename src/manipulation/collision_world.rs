//! Collision checking of a kinematic chain's configurations against plain obstacle boxes, with
//! parry3d: the robot's primitive link shapes (from [`crate::robot::collision`]) at the chain
//! configuration, the rest of the robot held at a fixed configuration, against the boxes and
//! against itself (the model's non-adjacent, not explicitly allowed pairs).
//!
//! The obstacles are plain boxes in the robot model's root frame (`odom` for the HSR, which is
//! also the base of its whole-body chain). Callers build the world from what they know (the
//! simulator's world boxes and door panels, a map, a perception result); this module reads no
//! ground truth. A bounding-sphere test against each box's axis-aligned bounds rejects far
//! pairs before parry's exact query: a shape with world bounding sphere `(c, r)` is skipped
//! for a box with bounds `[lo, hi]` when `‖c − clamp(c, lo, hi)‖ > r + margin`, and a pair
//! of robot shapes when `‖c₁ − c₂‖ > r₁ + r₂`.

use nalgebra::{Isometry3, Point3, Vector3};
use parry3d_f64::query;

use super::error::ManipulationError;
use crate::geometry::glam_convert::{point_from_parry, to_parry_pose};
use crate::robot::collision::{CollisionModel, CollisionPair, WorldObject};
use crate::robot::{KinematicChain, RobotModel};

/// A plain box obstacle: full side lengths `size`, centred at `pose` (model root frame).
#[derive(Debug, Clone, PartialEq)]
pub struct ObstacleBox {
    pub name: String,
    pub pose: Isometry3<f64>,
    pub size: Vector3<f64>,
}

/// The obstacles a planner must avoid, as parry shapes with their axis-aligned bounds.
#[derive(Clone, Default)]
pub struct CollisionWorld {
    objects: Vec<WorldObject>,
    /// Centre and half extents of each object's axis-aligned bounds.
    bounds: Vec<(Vector3<f64>, Vector3<f64>)>,
}

impl std::fmt::Debug for CollisionWorld {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("CollisionWorld")
            .field("objects", &self.names().collect::<Vec<_>>())
            .finish()
    }
}

impl CollisionWorld {
    /// An empty world.
    pub fn new() -> Self {
        Self::default()
    }

    /// A world of `boxes`.
    pub fn from_boxes<I>(boxes: I) -> Result<Self, ManipulationError>
    where
        I: IntoIterator<Item = ObstacleBox>,
    {
        let mut world = Self::new();
        for b in boxes {
            world.add_box(b.name, b.pose, b.size)?;
        }
        Ok(world)
    }

    /// Adds a box of full side lengths `size` centred at `pose` (all finite, sides > 0).
    pub fn add_box(
        &mut self,
        name: impl Into<String>,
        pose: Isometry3<f64>,
        size: Vector3<f64>,
    ) -> Result<(), ManipulationError> {
        let name = name.into();
        let finite = pose.translation.vector.iter().all(|v| v.is_finite())
            && pose.rotation.coords.iter().all(|v| v.is_finite());
        if !finite || !size.iter().all(|v| v.is_finite()) {
            return Err(ManipulationError::NonFinite(format!(
                "obstacle `{name}` pose or size"
            )));
        }
        if size.iter().any(|&v| v <= 0.0) {
            return Err(ManipulationError::BadParameter(format!(
                "obstacle `{name}` needs positive side lengths, got {size:?}"
            )));
        }
        let object = WorldObject::cuboid(name, pose, size)?;
        // Half extents of the rotated box's bounds: |R| · (size / 2).
        let half = pose.rotation.to_rotation_matrix().matrix().abs() * (size / 2.0);
        self.bounds.push((pose.translation.vector, half));
        self.objects.push(object);
        Ok(())
    }

    pub fn objects(&self) -> &[WorldObject] {
        &self.objects
    }

    pub fn names(&self) -> impl Iterator<Item = &str> {
        self.objects.iter().map(|o| o.name.as_str())
    }

    pub fn len(&self) -> usize {
        self.objects.len()
    }

    pub fn is_empty(&self) -> bool {
        self.objects.is_empty()
    }
}

/// Settings of [`ChainCollisionChecker`].
#[derive(Debug, Clone, PartialEq)]
pub struct CollisionCheckParams {
    /// Clearance required from the obstacles (m, default 0: touching counts as collision).
    pub margin: f64,
    /// Largest change of any chain variable between configurations checked along a segment
    /// (rad or m, default 0.05).
    pub resolution: f64,
    /// Also check the robot against itself (default true).
    pub self_collision: bool,
}

impl Default for CollisionCheckParams {
    fn default() -> Self {
        Self {
            margin: 0.0,
            resolution: 0.05,
            self_collision: true,
        }
    }
}

/// Collision checks of chain configurations: the chain variables are written into a full
/// model configuration whose other variables (head, gripper, …) stay at `q_rest`.
#[derive(Clone)]
pub struct ChainCollisionChecker {
    model: RobotModel,
    collision: CollisionModel,
    chain: KinematicChain,
    q_model: Vec<f64>,
    world: CollisionWorld,
    params: CollisionCheckParams,
    /// Whether each robot shape is checked against the world.
    world_checked: Vec<bool>,
    /// Bounding sphere of each robot shape: centre in the link frame, radius.
    spheres: Vec<(Point3<f64>, f64)>,
    /// Bounding-sphere centres in the world at the last update.
    centres: Vec<Point3<f64>>,
    segment: Vec<f64>,
    checks: usize,
}

impl std::fmt::Debug for ChainCollisionChecker {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("ChainCollisionChecker")
            .field("world", &self.world)
            .field("params", &self.params)
            .field("checks", &self.checks)
            .finish()
    }
}

impl ChainCollisionChecker {
    /// A checker for `chain` (built from `model`) with `collision` (e.g.
    /// [`crate::robot::hsr::collision_model`]), the other variables at `q_rest` (a full model
    /// configuration), against `world`.
    pub fn new(
        model: &RobotModel,
        collision: CollisionModel,
        chain: KinematicChain,
        q_rest: &[f64],
        world: CollisionWorld,
        params: CollisionCheckParams,
    ) -> Result<Self, ManipulationError> {
        if chain.model_dof != model.dof() || q_rest.len() != model.dof() {
            return Err(ManipulationError::BadParameter(format!(
                "chain built for {} variables, model has {}, q_rest has {}",
                chain.model_dof,
                model.dof(),
                q_rest.len()
            )));
        }
        if q_rest.iter().any(|v| !v.is_finite()) {
            return Err(ManipulationError::NonFinite("q_rest".into()));
        }
        let margin_ok = params.margin.is_finite() && params.margin >= 0.0;
        let resolution_ok = params.resolution.is_finite() && params.resolution > 0.0;
        if !(margin_ok && resolution_ok) {
            return Err(ManipulationError::BadParameter(
                "margin must be ≥ 0 and resolution > 0".into(),
            ));
        }
        // A probe update checks the collision model was built for this robot.
        let mut collision = collision;
        collision.update(model, q_rest)?;
        let spheres = collision
            .shapes
            .iter()
            .map(|s| {
                let sphere = s.shape.compute_local_bounding_sphere();
                (s.local * point_from_parry(&sphere.center), sphere.radius)
            })
            .collect();
        Ok(Self {
            world_checked: vec![true; collision.shapes.len()],
            centres: vec![Point3::origin(); collision.shapes.len()],
            spheres,
            model: model.clone(),
            collision,
            chain,
            q_model: q_rest.to_vec(),
            world,
            params,
            segment: Vec::new(),
            checks: 0,
        })
    }

    /// Stops checking the shapes of these links against the world (e.g. the fingers that hold
    /// the handle of the door being opened).
    pub fn ignore_world_contacts(&mut self, links: &[&str]) -> Result<(), ManipulationError> {
        for name in links {
            let id = self.model.link_id(name)?;
            for (checked, s) in self.world_checked.iter_mut().zip(&self.collision.shapes) {
                if s.link == id {
                    *checked = false;
                }
            }
        }
        Ok(())
    }

    pub fn chain(&self) -> &KinematicChain {
        &self.chain
    }

    pub fn world(&self) -> &CollisionWorld {
        &self.world
    }

    /// Replaces the obstacles (a door panel moves as the door opens).
    pub fn set_world(&mut self, world: CollisionWorld) {
        self.world = world;
    }

    pub fn params(&self) -> &CollisionCheckParams {
        &self.params
    }

    /// Configurations checked so far.
    pub fn checks(&self) -> usize {
        self.checks
    }

    /// The first collision at chain configuration `q` (`None` when free).
    pub fn first_collision(
        &mut self,
        q: &[f64],
    ) -> Result<Option<CollisionPair>, ManipulationError> {
        self.chain.check(q)?;
        self.chain.insert(q, &mut self.q_model)?;
        self.collision.update(&self.model, &self.q_model)?;
        self.checks += 1;
        let poses = self.collision.link_poses();
        for ((c, s), (local, _)) in self
            .centres
            .iter_mut()
            .zip(&self.collision.shapes)
            .zip(&self.spheres)
        {
            *c = poses[s.link] * local;
        }
        if let Some(hit) = self.first_world_collision() {
            return Ok(Some(hit));
        }
        if self.params.self_collision {
            return Ok(self.first_self_collision());
        }
        Ok(None)
    }

    /// True when `q` is collision-free; a bad configuration counts as not free.
    pub fn is_free(&mut self, q: &[f64]) -> bool {
        matches!(self.first_collision(q), Ok(None))
    }

    /// True when the straight joint-space segment from `a` to `b` is free: `b` and the
    /// configurations every [`CollisionCheckParams::resolution`] between (not `a`, which the
    /// caller has already accepted).
    pub fn segment_is_free(&mut self, a: &[f64], b: &[f64]) -> bool {
        if a.len() != b.len() {
            return false;
        }
        let largest = a
            .iter()
            .zip(b)
            .map(|(x, y)| (y - x).abs())
            .fold(0.0, f64::max);
        if !largest.is_finite() {
            return false;
        }
        let steps = ((largest / self.params.resolution).ceil() as usize).max(1);
        let mut q = std::mem::take(&mut self.segment);
        q.clear();
        q.extend_from_slice(a);
        let mut free = true;
        for k in 1..=steps {
            let s = k as f64 / steps as f64;
            for ((qi, x), y) in q.iter_mut().zip(a).zip(b) {
                *qi = x + (y - x) * s;
            }
            if !self.is_free(&q) {
                free = false;
                break;
            }
        }
        self.segment = q;
        free
    }

    /// A validity closure for [`super::SteppingPlanner::plan`] and [`super::Cbirrt::plan`].
    pub fn validity(&mut self) -> impl FnMut(&[f64]) -> bool + '_ {
        move |q| self.is_free(q)
    }

    fn first_world_collision(&self) -> Option<CollisionPair> {
        let poses = self.collision.link_poses();
        let margin = self.params.margin;
        for (i, s) in self.collision.shapes.iter().enumerate() {
            if !self.world_checked[i] {
                continue;
            }
            let pose = poses[s.link] * s.local;
            let (c, radius) = (self.centres[i], self.spheres[i].1);
            let mut parry_pose = None;
            for (o, (bc, half)) in self.world.objects.iter().zip(&self.world.bounds) {
                let offset = c.coords - bc;
                let outside = offset.map(f64::abs) - half;
                let gap = outside.map(|v| v.max(0.0)).norm();
                if gap > radius + margin {
                    continue;
                }
                let ps = *parry_pose.get_or_insert_with(|| to_parry_pose(&pose));
                let po = to_parry_pose(&o.pose);
                let hit = if margin <= 0.0 {
                    query::intersection_test(&ps, s.shape.as_ref(), &po, o.shape.as_ref())
                        .map(|r| r.intersecting)
                        .unwrap_or(true)
                } else {
                    query::distance(&ps, s.shape.as_ref(), &po, o.shape.as_ref())
                        .map(|r| r.distance < margin)
                        .unwrap_or(true)
                };
                if hit {
                    return Some(CollisionPair {
                        first: self.collision.link_names[s.link].clone(),
                        second: o.name.clone(),
                        distance: 0.0,
                    });
                }
            }
        }
        None
    }

    /// The first non-adjacent pair of robot shapes that intersect (bounding spheres first).
    fn first_self_collision(&self) -> Option<CollisionPair> {
        let poses = self.collision.link_poses();
        let shapes = &self.collision.shapes;
        for &(i, j) in &self.collision.self_pairs {
            let reach = self.spheres[i].1 + self.spheres[j].1;
            if (self.centres[i] - self.centres[j]).norm_squared() > reach * reach {
                continue;
            }
            let (a, b) = (&shapes[i], &shapes[j]);
            let pa = to_parry_pose(&(poses[a.link] * a.local));
            let pb = to_parry_pose(&(poses[b.link] * b.local));
            let hit = query::intersection_test(&pa, a.shape.as_ref(), &pb, b.shape.as_ref())
                .map(|r| r.intersecting)
                .unwrap_or(true);
            if hit {
                return Some(CollisionPair {
                    first: self.collision.link_names[a.link].clone(),
                    second: self.collision.link_names[b.link].clone(),
                    distance: 0.0,
                });
            }
        }
        None
    }
}
