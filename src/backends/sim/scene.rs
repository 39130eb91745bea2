//! The renderable scene at one instant: the room's surfaces, static boxes, and every door's
//! panel, handle and carcass as parry3d primitives posed in `odom`.

use nalgebra::{Isometry3, Point3, Translation3, UnitQuaternion, Vector3};
use parry3d_f64::shape::{Ball, Cuboid, Cylinder};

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
}

/// A primitive shape in its local frame (parry conventions: cylinders along local y).
#[derive(Debug, Clone, Copy)]
pub enum Shape {
    Cuboid(Cuboid),
    Cylinder(Cylinder),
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
    scene.cuboid(
        Isometry3::translation(x0 - SLAB / 2.0, cy, h / 2.0),
        Vector3::new(SLAB, sy, h),
        wall,
        Label::Wall,
    );
    scene.cuboid(
        Isometry3::translation(x1 + SLAB / 2.0, cy, h / 2.0),
        Vector3::new(SLAB, sy, h),
        wall,
        Label::Wall,
    );
    scene.cuboid(
        Isometry3::translation(cx, y0 - SLAB / 2.0, h / 2.0),
        Vector3::new(sx, SLAB, h),
        wall,
        Label::Wall,
    );
    scene.cuboid(
        Isometry3::translation(cx, y1 + SLAB / 2.0, h / 2.0),
        Vector3::new(sx, SLAB, h),
        wall,
        Label::Wall,
    );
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
