//! A door's true kinematics: where its panel and handle are for an opening `x` (rad for
//! revolute doors, m for prismatic ones) and a handle turn `φ` (rad about the door normal).
//!
//! Revolute: `T_panel(x) = T₀ · Trans(h) · R_z(s·x) · Trans(−h)` with `h` the hinge point on the
//! front face and `s = ±1` from the hinge side and swing direction. Prismatic:
//! `T_panel(x) = T₀ · Trans(x · a)` with `a` its slide axis (the outward normal by default). The handle frame is `T_panel · Trans(pivot) · R_x(φ)`.

use nalgebra::{Isometry3, Point3, Translation3, UnitQuaternion, Vector3};

use super::world::{
    DoorKind, DoorSpec, HandleOrientation, HandleType, HingeSide, Opening, TurnDirection,
};

/// The fixed geometry of one door, derived from its spec.
#[derive(Debug, Clone)]
pub struct DoorModel {
    pub name: String,
    pub kind: DoorKind,
    /// The closed panel's front-face frame in `odom`.
    pub closed_pose: Isometry3<f64>,
    /// Hinge point on the front face, in the door frame (revolute only).
    pub hinge_point: Vector3<f64>,
    /// `+1` or `−1`: the rotation sign about z that opens a revolute door.
    pub swing_sign: f64,
    /// Unit direction a prismatic door slides along, in the door frame.
    pub slide_axis: Vector3<f64>,
    /// Opening limit (rad or m).
    pub limit: f64,
    pub width: f64,
    pub height: f64,
    pub thickness: f64,
    pub handle_kind: HandleType,
    /// Handle pivot (lever), centre (knob, bar) in the door frame.
    pub handle_pivot: Vector3<f64>,
    /// Grip segment in the handle frame: `start + t · (end − start)`, `t ∈ [0, 1]`.
    pub grip_start: Vector3<f64>,
    pub grip_end: Vector3<f64>,
    pub grip_radius: f64,
    /// Range of the handle turn φ (rad); both zero for a handle that cannot turn.
    pub turn_min: f64,
    pub turn_max: f64,
    /// Turn needed to release the latch, signed by its direction; `None` without latch.
    pub latch_turn: Option<f64>,
    pub friction: f64,
    pub spring: f64,
    pub damping: f64,
}

/// A handle's return spring about its pivot (N·m/rad).
pub const HANDLE_RETURN_SPRING: f64 = 0.3;
/// How far past the latch release a handle can turn before its stop (rad).
const HANDLE_OVERTRAVEL: f64 = 0.09;

impl DoorModel {
    /// Builds the model from a validated spec.
    pub fn from_spec(spec: &DoorSpec, limit: f64) -> Self {
        let closed_pose = Isometry3::from_parts(
            Translation3::new(spec.pose.xyz[0], spec.pose.xyz[1], spec.pose.xyz[2]),
            UnitQuaternion::from_axis_angle(&Vector3::z_axis(), spec.pose.yaw_deg.to_radians()),
        );
        let w = spec.panel.width;
        let (hinge_point, swing_sign) = match (spec.hinge, spec.opens) {
            (Some(side), Some(opens)) => {
                let y = if side == HingeSide::Right {
                    w / 2.0
                } else {
                    -w / 2.0
                };
                let side_sign = if side == HingeSide::Right { 1.0 } else { -1.0 };
                let open_sign = if opens == Opening::Pull { 1.0 } else { -1.0 };
                (Vector3::new(0.0, y, 0.0), side_sign * open_sign)
            }
            _ => (Vector3::zeros(), 1.0),
        };
        let h = &spec.handle;
        let handle_pivot = Vector3::new(h.standoff, h.position[0], h.position[1]);
        let towards_centre = if h.position[0] > 0.0 { -1.0 } else { 1.0 };
        let along = match h.orientation {
            HandleOrientation::Horizontal => Vector3::y(),
            HandleOrientation::Vertical => Vector3::z(),
        };
        let (grip_start, grip_end, grip_radius) = match h.kind {
            HandleType::Lever => {
                let dir = match h.orientation {
                    HandleOrientation::Horizontal => Vector3::y() * towards_centre,
                    HandleOrientation::Vertical => -Vector3::z(),
                };
                (dir * 0.03, dir * h.length, h.radius)
            }
            HandleType::Knob => (Vector3::zeros(), Vector3::zeros(), h.length / 2.0),
            HandleType::Bar => (
                -along * (h.length / 2.0),
                along * (h.length / 2.0),
                h.radius,
            ),
        };
        let latch_turn = spec.latch.as_ref().map(|l| {
            let t = l.turn_deg.to_radians();
            match l.direction {
                TurnDirection::Counterclockwise => t,
                TurnDirection::Clockwise => -t,
            }
        });
        let (turn_min, turn_max) = match latch_turn {
            Some(t) if t > 0.0 => (0.0, t + HANDLE_OVERTRAVEL),
            Some(t) => (t - HANDLE_OVERTRAVEL, 0.0),
            None => (0.0, 0.0),
        };
        DoorModel {
            name: spec.name.clone(),
            kind: spec.kind,
            closed_pose,
            hinge_point,
            swing_sign,
            slide_axis: spec
                .axis
                .map(Vector3::from)
                .and_then(|a| a.try_normalize(1e-9))
                .unwrap_or_else(Vector3::x),
            limit,
            width: w,
            height: spec.panel.height,
            thickness: spec.panel.thickness,
            handle_kind: h.kind,
            handle_pivot,
            grip_start,
            grip_end,
            grip_radius,
            turn_min,
            turn_max,
            latch_turn,
            friction: spec.friction,
            spring: spec.spring,
            damping: spec.damping,
        }
    }

    /// The panel's front-face frame in `odom` at opening `x`.
    pub fn panel_pose(&self, x: f64) -> Isometry3<f64> {
        match self.kind {
            DoorKind::Revolute => {
                let h = Translation3::from(self.hinge_point);
                let r = UnitQuaternion::from_axis_angle(&Vector3::z_axis(), self.swing_sign * x);
                self.closed_pose
                    * Isometry3::from_parts(h, UnitQuaternion::identity())
                    * Isometry3::from_parts(Translation3::identity(), r)
                    * Isometry3::from_parts(h.inverse(), UnitQuaternion::identity())
            }
            DoorKind::Prismatic => self.closed_pose * Translation3::from(self.slide_axis * x),
        }
    }

    /// The handle frame in `odom` at opening `x` and turn `phi`.
    pub fn handle_pose(&self, x: f64, phi: f64) -> Isometry3<f64> {
        self.panel_pose(x)
            * Isometry3::from_parts(
                Translation3::from(self.handle_pivot),
                UnitQuaternion::from_axis_angle(&Vector3::x_axis(), phi),
            )
    }

    /// The grip centre (middle of the grip segment) in `odom`.
    pub fn grip_centre(&self, x: f64, phi: f64) -> Point3<f64> {
        self.handle_pose(x, phi) * Point3::from((self.grip_start + self.grip_end) / 2.0)
    }

    /// Distance from a point in `odom` to the grip segment's axis.
    pub fn distance_to_grip(&self, x: f64, phi: f64, p: &Point3<f64>) -> f64 {
        let local = self.handle_pose(x, phi).inverse() * p;
        let d = self.grip_end - self.grip_start;
        let len2 = d.norm_squared();
        let t = if len2 > 0.0 {
            ((local.coords - self.grip_start).dot(&d) / len2).clamp(0.0, 1.0)
        } else {
            0.0
        };
        (local.coords - (self.grip_start + d * t)).norm()
    }

    /// The outward normal of the panel in `odom` at opening `x` (a grasp approaches against it).
    pub fn outward_normal(&self, x: f64) -> Vector3<f64> {
        self.panel_pose(x) * Vector3::x()
    }
}

/// A door's changing state.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct DoorState {
    /// Opening (rad or m), in `[0, limit]`.
    pub position: f64,
    /// Handle turn about the door normal (rad).
    pub handle_turn: f64,
    /// Whether the latch holds the door shut.
    pub latched: bool,
}
