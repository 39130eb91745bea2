//! The renderable scene at one instant: the room's surfaces, static boxes, and every door's
//! panel, handle and carcass as parry3d primitives posed in `odom`.

use nalgebra::{Isometry3, Point3, Translation3, UnitQuaternion, Vector3};
use parry3d_f64::shape::{Ball, Capsule, Cuboid, Cylinder};

use super::door::DoorModel;
use super::state::SimState;
use super::world::{DoorKind, HandleType};
use crate::geometry::glam_convert::to_parry_vector;

/// What a pixel shows, for ground-truth masks.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Label {
    /// Nothing within range.
    None,
    Floor,
    Ceiling,
    Wall,
    /// A static box, by index in the world file.
    Furniture(u16),
    /// A door's panel, by door index.
    Panel(u16),
    /// A door's handle.
    Handle(u16),
    /// A door's carcass (or a drawer's box).
    Body(u16),
    /// The robot itself (its arm and hand can occlude what the camera sees).
    Robot,
}

/// A primitive shape in its local frame (parry conventions: cylinders along local y).
#[derive(Debug, Clone, Copy)]
pub enum Shape {
    Cuboid(Cuboid),
    Cylinder(Cylinder),
    Capsule(Capsule),
    Ball(Ball),
}

/// One posed, coloured, labelled primitive.
#[derive(Debug, Clone, Copy)]
pub struct Primitive {
    pub shape: Shape,
    pub pose: Isometry3<f64>,
    pub colour: [u8; 3],
    pub label: Label,
}

/// The primitives to ray cast.
#[derive(Debug, Clone, Default)]
pub struct Scene {
    pub primitives: Vec<Primitive>,
}

impl Scene {
    fn cuboid(
        &mut self,
        centre: Isometry3<f64>,
        size: Vector3<f64>,
        colour: [u8; 3],
        label: Label,
    ) {
        self.primitives.push(Primitive {
            shape: Shape::Cuboid(Cuboid::new(to_parry_vector(&(size / 2.0)))),
            pose: centre,
            colour,
            label,
        });
    }

    /// A cylinder of `radius` from `a` to `b` (skipped when degenerate).
    fn rod(&mut self, a: Point3<f64>, b: Point3<f64>, radius: f64, colour: [u8; 3], label: Label) {
        let axis = b - a;
        let len = axis.norm();
        if len < 1e-9 {
            return;
        }
        let rotation =
            UnitQuaternion::rotation_between(&Vector3::y(), &axis).unwrap_or_else(|| {
                UnitQuaternion::from_axis_angle(&Vector3::x_axis(), std::f64::consts::PI)
            });
        self.primitives.push(Primitive {
            shape: Shape::Cylinder(Cylinder::new(len / 2.0, radius)),
            pose: Isometry3::from_parts(
                Translation3::from(nalgebra::center(&a, &b).coords),
                rotation,
            ),
            colour,
            label,
        });
    }

    fn ball(&mut self, centre: Point3<f64>, radius: f64, colour: [u8; 3], label: Label) {
        self.primitives.push(Primitive {
            shape: Shape::Ball(Ball::new(radius)),
            pose: Isometry3::translation(centre.x, centre.y, centre.z),
            colour,
            label,
        });
    }
}

/// Wall, floor and ceiling slab thickness (m).
const SLAB: f64 = 0.1;
/// Carcass wall thickness (m).
const CARCASS: f64 = 0.018;

/// The scene for the world's current state.
pub fn build_scene(state: &SimState) -> Scene {
    let mut scene = Scene::default();
    let room = &state.spec.room;
    let (x0, y0, x1, y1, h) = (
        room.min[0],
        room.min[1],
        room.max[0],
        room.max[1],
        room.height,
    );
    let (cx, cy) = ((x0 + x1) / 2.0, (y0 + y1) / 2.0);
    let (sx, sy) = (x1 - x0 + 2.0 * SLAB, y1 - y0 + 2.0 * SLAB);
    let wall = room.wall_colour;
    scene.cuboid(
        Isometry3::translation(cx, cy, -SLAB / 2.0),
        Vector3::new(sx, sy, SLAB),
        room.floor_colour,
        Label::Floor,
    );
    scene.cuboid(
        Isometry3::translation(cx, cy, h + SLAB / 2.0),
        Vector3::new(sx, sy, SLAB),
        [240, 240, 240],
        Label::Ceiling,
    );
    // The four walls as boxes, with a doorway cut for every door set in a wall.
    let mut walls = vec![
        Aabb3::new([x0 - SLAB, y0 - SLAB, 0.0], [x0, y1 + SLAB, h]),
        Aabb3::new([x1, y0 - SLAB, 0.0], [x1 + SLAB, y1 + SLAB, h]),
        Aabb3::new([x0 - SLAB, y0 - SLAB, 0.0], [x1 + SLAB, y0, h]),
        Aabb3::new([x0 - SLAB, y1, 0.0], [x1 + SLAB, y1 + SLAB, h]),
    ];
    for (i, door) in state.doors.iter().enumerate() {
        if !state.spec.doors[i].in_wall {
            continue;
        }
        let doorway = doorway_box(door);
        walls = walls.iter().flat_map(|w| w.subtract(&doorway)).collect();
        add_space_beyond(&mut scene, door, room.floor_colour, wall);
    }
    for w in &walls {
        scene.cuboid(
            Isometry3::translation(w.centre()[0], w.centre()[1], w.centre()[2]),
            Vector3::from(w.size()),
            wall,
            Label::Wall,
        );
    }
    for (i, b) in state.spec.boxes.iter().enumerate() {
        let pose = Isometry3::from_parts(
            Translation3::new(b.pose.xyz[0], b.pose.xyz[1], b.pose.xyz[2]),
            UnitQuaternion::from_axis_angle(&Vector3::z_axis(), b.pose.yaw_deg.to_radians()),
        );
        scene.cuboid(
            pose,
            Vector3::from(b.size),
            b.colour,
            Label::Furniture(i as u16),
        );
    }
    add_robot(&mut scene, state);
    for (i, door) in state.doors.iter().enumerate() {
        let st = state.door_states[i];
        add_door(
            &mut scene,
            door,
            &state.spec.doors[i],
            i as u16,
            st.position,
            st.handle_turn,
        );
    }
    scene
}

fn add_door(
    scene: &mut Scene,
    door: &DoorModel,
    spec: &super::world::DoorSpec,
    index: u16,
    x: f64,
    phi: f64,
) {
    let (w, h, t) = (door.width, door.height, door.thickness);
    let panel = door.panel_pose(x);
    scene.cuboid(
        panel * Isometry3::translation(-t / 2.0, 0.0, 0.0),
        Vector3::new(t, w, h),
        spec.colour,
        Label::Panel(index),
    );

    // The handle: a post from the face to the pivot, then the grip.
    let handle = door.handle_pose(x, phi);
    let hs = &spec.handle;
    let colour = hs.colour;
    let label = Label::Handle(index);
    let face_point = |p: Vector3<f64>| panel * Point3::new(0.0, p.y, p.z);
    match door.handle_kind {
        HandleType::Lever => {
            let pivot = handle * Point3::origin();
            scene.rod(
                face_point(door.handle_pivot),
                pivot,
                hs.radius * 1.6,
                colour,
                label,
            );
            scene.rod(
                pivot,
                handle * Point3::from(door.grip_end),
                hs.radius,
                colour,
                label,
            );
        }
        HandleType::Knob => {
            let centre = handle * Point3::origin();
            scene.rod(
                face_point(door.handle_pivot),
                centre,
                door.grip_radius * 0.4,
                colour,
                label,
            );
            scene.ball(centre, door.grip_radius, colour, label);
        }
        HandleType::Bar => {
            let a = handle * Point3::from(door.grip_start);
            let b = handle * Point3::from(door.grip_end);
            scene.rod(a, b, hs.radius, colour, label);
            for end in [door.grip_start, door.grip_end] {
                let local = door.handle_pivot + end * 0.85;
                scene.rod(
                    face_point(local),
                    panel * Point3::from(local),
                    hs.radius * 0.8,
                    colour,
                    label,
                );
            }
        }
    }

    // A hollow carcass behind the closed panel; a drawer's box rides with its front.
    if let Some(body) = &spec.body {
        let frame = door.closed_pose;
        let d = body.depth;
        let bl = Label::Body(index);
        let c = body.colour;
        let back = -t - d;
        let mid = -t - d / 2.0;
        let gap = 0.004;
        let (wo, ho) = (w + 2.0 * CARCASS + gap, h + 2.0 * CARCASS + gap);
        scene.cuboid(
            frame * Isometry3::translation(back + CARCASS / 2.0, 0.0, 0.0),
            Vector3::new(CARCASS, wo, ho),
            c,
            bl,
        );
        for s in [-1.0, 1.0] {
            scene.cuboid(
                frame * Isometry3::translation(mid, s * (wo - CARCASS) / 2.0, 0.0),
                Vector3::new(d + t, CARCASS, ho),
                c,
                bl,
            );
            scene.cuboid(
                frame * Isometry3::translation(mid, 0.0, s * (ho - CARCASS) / 2.0),
                Vector3::new(d + t, wo, CARCASS),
                c,
                bl,
            );
        }
        if door.kind == DoorKind::Prismatic {
            let inner = d * 0.9;
            let bottom = panel * Isometry3::translation(-t - inner / 2.0, 0.0, -h * 0.4);
            scene.cuboid(bottom, Vector3::new(inner, w * 0.92, CARCASS), c, bl);
            for s in [-1.0, 1.0] {
                let side = panel * Isometry3::translation(-t - inner / 2.0, s * w * 0.45, -h * 0.1);
                scene.cuboid(side, Vector3::new(inner, CARCASS, h * 0.6), c, bl);
            }
        }
    }
}

/// Colour of the robot's shells.
const ROBOT_COLOUR: [u8; 3] = [70, 72, 78];

/// The robot's collision primitives at its current joints, except the head's own (the camera
/// sits inside them).
fn add_robot(scene: &mut Scene, state: &SimState) {
    use crate::robot::Geometry;
    let model = &state.robot.model;
    // URDF cylinders and capsules run along z, parry's along y: turn y onto z.
    let y_to_z = UnitQuaternion::from_axis_angle(&Vector3::x_axis(), std::f64::consts::FRAC_PI_2);
    for (link, pose) in model.links.iter().zip(&state.link_poses) {
        if link.name.starts_with("head_") {
            continue;
        }
        for g in &link.collisions {
            let at = pose * g.origin;
            let (shape, at) = match &g.geometry {
                Geometry::Box { size } => (
                    Shape::Cuboid(Cuboid::new(to_parry_vector(&(size / 2.0)))),
                    at,
                ),
                Geometry::Cylinder { radius, length } => (
                    Shape::Cylinder(Cylinder::new(length / 2.0, *radius)),
                    at * y_to_z,
                ),
                Geometry::Capsule { radius, length } => (
                    Shape::Capsule(Capsule::new_y(length / 2.0, *radius)),
                    at * y_to_z,
                ),
                Geometry::Sphere { radius } => (Shape::Ball(Ball::new(*radius)), at),
                Geometry::Mesh { .. } => continue,
            };
            scene.primitives.push(Primitive {
                shape,
                pose: at,
                colour: ROBOT_COLOUR,
                label: Label::Robot,
            });
        }
    }
}

/// An axis-aligned box `[min, max]`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Aabb3 {
    pub min: [f64; 3],
    pub max: [f64; 3],
}

impl Aabb3 {
    pub fn new(min: [f64; 3], max: [f64; 3]) -> Self {
        Aabb3 { min, max }
    }

    fn centre(&self) -> [f64; 3] {
        [0, 1, 2].map(|k| (self.min[k] + self.max[k]) / 2.0)
    }

    fn size(&self) -> [f64; 3] {
        [0, 1, 2].map(|k| self.max[k] - self.min[k])
    }

    /// `self − hole` as at most six disjoint boxes: slabs below and above the hole along x,
    /// then along y within the hole's x range, then along z within both.
    pub fn subtract(&self, hole: &Aabb3) -> Vec<Aabb3> {
        if (0..3).any(|k| hole.max[k] <= self.min[k] || hole.min[k] >= self.max[k]) {
            return vec![*self];
        }
        let mut pieces = Vec::new();
        let mut core = *self;
        for k in 0..3 {
            if hole.min[k] > core.min[k] {
                let mut below = core;
                below.max[k] = hole.min[k];
                pieces.push(below);
                core.min[k] = hole.min[k];
            }
            if hole.max[k] < core.max[k] {
                let mut above = core;
                above.min[k] = hole.max[k];
                pieces.push(above);
                core.max[k] = hole.max[k];
            }
        }
        pieces
    }
}

/// The doorway a door in a wall needs: its closed panel's footprint, through any wall depth.
fn doorway_box(door: &DoorModel) -> Aabb3 {
    let (w, h) = (door.width, door.height);
    let mut min = [f64::INFINITY; 3];
    let mut max = [f64::NEG_INFINITY; 3];
    for (y, z) in [(-w / 2.0, -h / 2.0), (w / 2.0, h / 2.0)] {
        for x in [-2.0 * SLAB - door.thickness, 2.0 * SLAB] {
            let p = door.closed_pose * Point3::new(x, y, z);
            for k in 0..3 {
                min[k] = min[k].min(p[k]);
                max[k] = max[k].max(p[k]);
            }
        }
    }
    Aabb3::new(min, max)
}

/// Depth of the corridor behind a doorway (m).
const BEYOND_DEPTH: f64 = 1.5;

/// A short corridor behind a doorway (floor, ceiling, side walls and an end wall), so an open
/// door shows depth behind it rather than a void.
fn add_space_beyond(scene: &mut Scene, door: &DoorModel, floor: [u8; 3], wall: [u8; 3]) {
    let half_w = door.width / 2.0 + 0.6;
    let back = -door.thickness - SLAB;
    let z_floor = door.closed_pose.translation.z - door.height / 2.0;
    let height = door.height + 0.4;
    let frame = door.closed_pose;
    let mid = back - BEYOND_DEPTH / 2.0;
    let colour = wall.map(|c| (c as f64 * 0.9) as u8);
    let piece =
        |scene: &mut Scene, centre: [f64; 3], size: [f64; 3], colour: [u8; 3], label: Label| {
            scene.cuboid(
                frame * Isometry3::translation(centre[0], centre[1], centre[2]),
                Vector3::from(size),
                colour,
                label,
            );
        };
    let zc = z_floor - frame.translation.z;
    piece(
        scene,
        [mid, 0.0, zc - SLAB / 2.0],
        [BEYOND_DEPTH, 2.0 * half_w, SLAB],
        floor,
        Label::Floor,
    );
    piece(
        scene,
        [mid, 0.0, zc + height + SLAB / 2.0],
        [BEYOND_DEPTH, 2.0 * half_w, SLAB],
        [240, 240, 240],
        Label::Ceiling,
    );
    for side in [-1.0, 1.0] {
        piece(
            scene,
            [mid, side * (half_w + SLAB / 2.0), zc + height / 2.0],
            [BEYOND_DEPTH, SLAB, height],
            colour,
            Label::Wall,
        );
    }
    piece(
        scene,
        [back - BEYOND_DEPTH - SLAB / 2.0, 0.0, zc + height / 2.0],
        [SLAB, 2.0 * half_w + 2.0 * SLAB, height],
        colour,
        Label::Wall,
    );
}

#[cfg(test)]
mod tests {
    use super::*;

    fn volume(b: &Aabb3) -> f64 {
        b.size().iter().product()
    }

    #[test]
    fn subtracting_a_hole_keeps_the_rest() {
        let wall = Aabb3::new([0.0, 0.0, 0.0], [0.1, 4.0, 2.5]);
        let hole = Aabb3::new([-1.0, 1.5, 0.0], [1.0, 2.4, 2.0]);
        let pieces = wall.subtract(&hole);
        assert_eq!(
            pieces.len(),
            3,
            "left, right and above the doorway: {pieces:?}"
        );
        let expected = volume(&wall) - 0.1 * 0.9 * 2.0;
        let total: f64 = pieces.iter().map(volume).sum();
        assert!((total - expected).abs() < 1e-12);
        // No piece overlaps the hole.
        for p in &pieces {
            assert_eq!(p.subtract(&hole), vec![*p]);
        }
        let apart = Aabb3::new([5.0, 5.0, 5.0], [6.0, 6.0, 6.0]);
        assert_eq!(wall.subtract(&apart), vec![wall]);
    }
}
