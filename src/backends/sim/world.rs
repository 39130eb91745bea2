//! The world file: a room, the robot's start, sensor and gripper parameters, and the doors.
//! Loaded from YAML (`config/worlds/*.yaml`) and validated before a simulator is built.

use std::path::Path;

use serde::Deserialize;

/// Why a world file could not be used.
#[derive(Debug, thiserror::Error)]
pub enum WorldError {
    #[error("cannot read world file {path}: {source}")]
    Io {
        path: String,
        source: std::io::Error,
    },
    #[error("malformed world file {path}: {message}")]
    Parse { path: String, message: String },
    #[error("invalid world `{world}`: {what}: {reason}")]
    Invalid {
        world: String,
        what: String,
        reason: String,
    },
}

/// A whole world file.
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct WorldSpec {
    pub name: String,
    /// Seed of every random draw (sensor noise, random slips).
    #[serde(default)]
    pub seed: u64,
    pub room: RoomSpec,
    #[serde(default)]
    pub robot: RobotSpec,
    #[serde(default)]
    pub camera: CameraSpec,
    #[serde(default)]
    pub gripper: GripperSpec,
    #[serde(default)]
    pub wrist: WristSpec,
    pub doors: Vec<DoorSpec>,
    /// Static furniture and obstacles.
    #[serde(default)]
    pub boxes: Vec<BoxSpec>,
    /// Faults injected behind the robot interface (`faults.rs`); none by default.
    #[serde(default)]
    pub faults: super::faults::FaultSpec,
}

/// An axis-aligned room `[min, max] × [0, height]` in `odom`, with floor, walls and ceiling.
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RoomSpec {
    pub min: [f64; 2],
    pub max: [f64; 2],
    pub height: f64,
    #[serde(default = "default_wall_colour")]
    pub wall_colour: [u8; 3],
    #[serde(default = "default_floor_colour")]
    pub floor_colour: [u8; 3],
}

fn default_wall_colour() -> [u8; 3] {
    [215, 212, 200]
}
fn default_floor_colour() -> [u8; 3] {
    [150, 140, 125]
}

/// Where the robot starts: base pose in `odom` and joint positions by name.
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RobotSpec {
    /// `[x, y, yaw_deg]` of `base_footprint` in `odom`.
    #[serde(default)]
    pub base: [f64; 3],
    /// Initial joint positions (rad, m) by joint name; the rest start at zero.
    #[serde(default)]
    pub joints: indexmap::IndexMap<String, f64>,
    /// First-order tracking time constant of every joint (s).
    #[serde(default = "default_tracking_tau")]
    pub tracking_time_constant: f64,
}

fn default_tracking_tau() -> f64 {
    0.05
}

impl Default for RobotSpec {
    fn default() -> Self {
        RobotSpec {
            base: [0.0; 3],
            joints: indexmap::IndexMap::new(),
            tracking_time_constant: default_tracking_tau(),
        }
    }
}

/// The head camera's image size, intrinsics and noise model.
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct CameraSpec {
    pub width: u32,
    pub height: u32,
    pub fx: f64,
    pub fy: f64,
    pub cx: f64,
    pub cy: f64,
    /// Depth noise σ at 1 m (m); σ grows with the square of the range.
    pub sigma_at_1m: f64,
    /// Fraction of returns replaced by a spurious depth along the same ray.
    pub outlier_rate: f64,
    /// Returns at incidence angles beyond this (degrees from the normal) are dropped.
    pub grazing_limit_deg: f64,
    pub min_range: f64,
    pub max_range: f64,
}

impl Default for CameraSpec {
    fn default() -> Self {
        CameraSpec {
            width: 640,
            height: 480,
            fx: 537.4,
            fy: 537.4,
            cx: 319.5,
            cy: 239.5,
            sigma_at_1m: 0.0015,
            outlier_rate: 0.01,
            grazing_limit_deg: 80.0,
            min_range: 0.3,
            max_range: 6.0,
        }
    }
}

/// Grasp tolerances and the grip's friction.
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct GripperSpec {
    /// Distance from the palm origin along its z axis to the centre of the closed fingers (m).
    pub grasp_depth: f64,
    /// Largest distance from that centre to the handle's grip axis that still grasps (m).
    pub position_tolerance: f64,
    /// Largest angle between the palm's z axis and the handle's approach direction (deg).
    pub approach_tolerance_deg: f64,
    /// Friction coefficient between fingers and handle: the grip holds `friction × force` N.
    pub friction: f64,
    /// Lever arm turning the grip capacity into a torque capacity (m).
    pub torque_arm: f64,
    /// Random slips per metre of hand travel while holding a handle. The default 0.1 matches
    /// the thesis's 4 slips in 30 openings of about 1.2 m of hand travel each.
    pub slip_rate_per_metre: f64,
}

impl Default for GripperSpec {
    fn default() -> Self {
        GripperSpec {
            grasp_depth: 0.05,
            position_tolerance: 0.02,
            approach_tolerance_deg: 25.0,
            friction: 0.8,
            torque_arm: 0.05,
            slip_rate_per_metre: 0.1,
        }
    }
}

/// Wrist force/torque sensor noise and bias, in `wrist_ft_sensor_frame`.
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct WristSpec {
    pub force_sigma: f64,
    pub torque_sigma: f64,
    pub force_bias: [f64; 3],
    pub torque_bias: [f64; 3],
}

impl Default for WristSpec {
    fn default() -> Self {
        WristSpec {
            force_sigma: 0.3,
            torque_sigma: 0.02,
            force_bias: [0.4, -0.2, 0.3],
            torque_bias: [0.01, 0.0, -0.01],
        }
    }
}

/// How a door moves.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum DoorKind {
    Revolute,
    Prismatic,
}

/// The panel edge a revolute door's hinge is on, as seen from the front.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum HingeSide {
    Left,
    Right,
}

/// Whether a revolute door swings towards the viewer (`pull`) or away (`push`).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Opening {
    Pull,
    Push,
}

/// The shape of a handle.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum HandleType {
    /// A lever that turns about the door normal at its pivot.
    Lever,
    /// A round knob that turns about the door normal.
    Knob,
    /// A fixed bar on two posts.
    Bar,
}

/// Which way a handle's grip runs.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum HandleOrientation {
    Vertical,
    Horizontal,
}

/// Turning direction as seen from the front of the door.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum TurnDirection {
    Clockwise,
    Counterclockwise,
}

/// A pose on the floor plan: position of a point and yaw of the frame (degrees).
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct PlanarPose {
    pub xyz: [f64; 3],
    #[serde(default)]
    pub yaw_deg: f64,
}

/// A door panel's size (m).
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct PanelSpec {
    pub width: f64,
    pub height: f64,
    pub thickness: f64,
}

/// A handle on the door's front face.
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct HandleSpec {
    #[serde(rename = "type")]
    pub kind: HandleType,
    pub orientation: HandleOrientation,
    /// `[y, z]` of the pivot (lever), centre (knob, bar) on the front face, from its centre (m).
    pub position: [f64; 2],
    /// Grip length (m); the knob's diameter for knobs.
    #[serde(default = "default_handle_length")]
    pub length: f64,
    /// Distance of the grip axis from the front face (m).
    #[serde(default = "default_standoff")]
    pub standoff: f64,
    /// Grip radius (m).
    #[serde(default = "default_handle_radius")]
    pub radius: f64,
    #[serde(default = "default_handle_colour")]
    pub colour: [u8; 3],
}

fn default_handle_length() -> f64 {
    0.12
}
fn default_standoff() -> f64 {
    0.06
}
fn default_handle_radius() -> f64 {
    0.011
}
fn default_handle_colour() -> [u8; 3] {
    [190, 190, 195]
}

/// A latch: the handle must be turned by `turn_deg` in `direction` before the door moves.
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct LatchSpec {
    pub turn_deg: f64,
    pub direction: TurnDirection,
}

/// A carcass box behind the panel (cabinet, fridge, chest of drawers).
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct BodySpec {
    pub depth: f64,
    #[serde(default = "default_body_colour")]
    pub colour: [u8; 3],
}

fn default_body_colour() -> [u8; 3] {
    [235, 235, 232]
}

/// One door. Its frame is the closed panel's front-face centre: x the outward normal (towards
/// the viewer), y to the viewer's right, z up.
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct DoorSpec {
    pub name: String,
    pub kind: DoorKind,
    pub pose: PlanarPose,
    pub panel: PanelSpec,
    #[serde(default = "default_panel_colour")]
    pub colour: [u8; 3],
    /// Revolute doors: hinge edge and swing direction.
    #[serde(default)]
    pub hinge: Option<HingeSide>,
    #[serde(default)]
    pub opens: Option<Opening>,
    /// Revolute doors: opening limit (deg).
    #[serde(default)]
    pub limit_deg: Option<f64>,
    /// Prismatic doors: travel (m) along `axis`.
    #[serde(default)]
    pub travel: Option<f64>,
    /// Prismatic doors: the slide direction in the door frame (default `[1, 0, 0]`, straight
    /// out; `[0, 1, 0]` slides to the viewer's right).
    #[serde(default)]
    pub axis: Option<[f64; 3]>,
    pub handle: HandleSpec,
    #[serde(default)]
    pub latch: Option<LatchSpec>,
    /// Coulomb friction of the joint (N·m for revolute, N for prismatic).
    #[serde(default)]
    pub friction: f64,
    /// Closing spring stiffness (N·m/rad or N/m), pulling the door shut.
    #[serde(default)]
    pub spring: f64,
    /// Damping of the unheld door's closing motion (N·m·s/rad or N·s/m).
    #[serde(default = "default_damping")]
    pub damping: f64,
    /// Initial opening (rad or m).
    #[serde(default)]
    pub initial: f64,
    #[serde(default)]
    pub body: Option<BodySpec>,
    /// The door is set in a room wall: a doorway is cut behind it and a short corridor lies
    /// beyond. Its back face must lie on a wall and its yaw be a multiple of 90°.
    #[serde(default)]
    pub in_wall: bool,
}

fn default_panel_colour() -> [u8; 3] {
    [160, 118, 78]
}
fn default_damping() -> f64 {
    2.0
}

/// A static box (furniture, door frames).
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct BoxSpec {
    pub name: String,
    /// Centre of the box in `odom` and its yaw.
    pub pose: PlanarPose,
    pub size: [f64; 3],
    #[serde(default = "default_body_colour")]
    pub colour: [u8; 3],
}

impl WorldSpec {
    /// Reads and validates a world file.
    pub fn from_file(path: impl AsRef<Path>) -> Result<Self, WorldError> {
        let path = path.as_ref();
        let text = crate::files::read_to_string(path).map_err(|source| WorldError::Io {
            path: path.display().to_string(),
            source,
        })?;
        Self::from_yaml(&text, &path.display().to_string())
    }

    /// Parses and validates world YAML; `origin` names the source in errors.
    pub fn from_yaml(text: &str, origin: &str) -> Result<Self, WorldError> {
        let spec: WorldSpec = serde_saphyr::from_str(text).map_err(|e| WorldError::Parse {
            path: origin.to_owned(),
            message: e.to_string(),
        })?;
        spec.validate()?;
        Ok(spec)
    }

    /// The built-in default world: a room door, a cabinet, a fridge and a drawer.
    pub fn default_world() -> Self {
        Self::from_yaml(DEFAULT_WORLD, "config/worlds/default.yaml")
            .expect("the embedded default world is valid")
    }

    fn invalid(&self, what: impl Into<String>, reason: impl Into<String>) -> WorldError {
        WorldError::Invalid {
            world: self.name.clone(),
            what: what.into(),
            reason: reason.into(),
        }
    }

    /// Checks sizes, limits and references; every problem is a typed error naming its place.
    pub fn validate(&self) -> Result<(), WorldError> {
        let r = &self.room;
        let finite = |v: &[f64]| v.iter().all(|x| x.is_finite());
        if !finite(&[r.min[0], r.min[1], r.max[0], r.max[1], r.height])
            || r.max[0] <= r.min[0]
            || r.max[1] <= r.min[1]
            || r.height <= 0.0
        {
            return Err(self.invalid("room", "needs finite min < max and a positive height"));
        }
        if !finite(&self.robot.base) || self.robot.tracking_time_constant <= 0.0 {
            return Err(self.invalid(
                "robot",
                "base must be finite and the tracking time constant positive",
            ));
        }
        if let Some((name, _)) = self.robot.joints.iter().find(|(_, v)| !v.is_finite()) {
            return Err(self.invalid(format!("robot joint `{name}`"), "not finite"));
        }
        let c = &self.camera;
        if c.width == 0
            || c.height == 0
            || !finite(&[c.fx, c.fy, c.cx, c.cy])
            || c.fx <= 0.0
            || c.fy <= 0.0
        {
            return Err(self.invalid(
                "camera",
                "needs a non-empty image and positive focal lengths",
            ));
        }
        if !(0.0..=1.0).contains(&c.outlier_rate)
            || c.sigma_at_1m < 0.0
            || !(0.0..90.0).contains(&c.grazing_limit_deg)
            || c.min_range < 0.0
            || c.max_range <= c.min_range
        {
            return Err(self.invalid(
                "camera",
                "noise, outlier rate in [0, 1], grazing limit in [0, 90) and 0 ≤ min_range < max_range",
            ));
        }
        let g = &self.gripper;
        if !finite(&[
            g.grasp_depth,
            g.position_tolerance,
            g.approach_tolerance_deg,
            g.friction,
        ]) || g.position_tolerance <= 0.0
            || g.friction <= 0.0
            || g.torque_arm <= 0.0
            || g.slip_rate_per_metre < 0.0
        {
            return Err(self.invalid(
                "gripper",
                "tolerances, friction and torque arm must be positive",
            ));
        }
        let w = &self.wrist;
        if w.force_sigma < 0.0
            || w.torque_sigma < 0.0
            || !finite(&w.force_bias)
            || !finite(&w.torque_bias)
        {
            return Err(self.invalid("wrist", "noise must be ≥ 0 and biases finite"));
        }
        if self.doors.is_empty() {
            return Err(self.invalid("doors", "a world needs at least one door"));
        }
        for (i, d) in self.doors.iter().enumerate() {
            if self.doors[..i].iter().any(|o| o.name == d.name) {
                return Err(self.invalid(format!("door `{}`", d.name), "name used twice"));
            }
            self.validate_door(d)?;
        }
        if let Err((what, reason)) = self.faults.validate() {
            return Err(self.invalid(what, reason));
        }
        for b in &self.boxes {
            if !finite(&b.pose.xyz) || !b.size.iter().all(|s| s.is_finite() && *s > 0.0) {
                return Err(self.invalid(
                    format!("box `{}`", b.name),
                    "needs a finite pose and positive size",
                ));
            }
        }
        Ok(())
    }

    fn validate_door(&self, d: &DoorSpec) -> Result<(), WorldError> {
        let what = format!("door `{}`", d.name);
        let err = |reason: &str| self.invalid(what.clone(), reason);
        let p = &d.panel;
        if ![p.width, p.height, p.thickness]
            .iter()
            .all(|s| s.is_finite() && *s > 0.0)
        {
            return Err(err("panel sizes must be positive"));
        }
        if !d.pose.xyz.iter().all(|v| v.is_finite()) || !d.pose.yaw_deg.is_finite() {
            return Err(err("pose must be finite"));
        }
        match d.kind {
            DoorKind::Revolute => {
                if d.hinge.is_none() || d.opens.is_none() {
                    return Err(err("a revolute door needs `hinge` and `opens`"));
                }
                match d.limit_deg {
                    Some(l) if l > 0.0 && l <= 180.0 => {}
                    _ => return Err(err("a revolute door needs `limit_deg` in (0, 180]")),
                }
                if d.travel.is_some() || d.axis.is_some() {
                    return Err(err("`travel` and `axis` are for prismatic doors"));
                }
            }
            DoorKind::Prismatic => {
                match d.travel {
                    Some(t) if t > 0.0 && t.is_finite() => {}
                    _ => return Err(err("a prismatic door needs a positive `travel`")),
                }
                if let Some(a) = d.axis {
                    let n = (a[0] * a[0] + a[1] * a[1] + a[2] * a[2]).sqrt();
                    if !(n.is_finite() && n > 1e-9) {
                        return Err(err("`axis` must be a finite non-zero direction"));
                    }
                }
                if d.hinge.is_some() || d.opens.is_some() || d.limit_deg.is_some() {
                    return Err(err(
                        "`hinge`, `opens` and `limit_deg` are for revolute doors",
                    ));
                }
            }
        }
        let h = &d.handle;
        if ![h.length, h.standoff, h.radius]
            .iter()
            .all(|s| s.is_finite() && *s > 0.0)
            || h.standoff <= h.radius
        {
            return Err(err(
                "handle length, radius and standoff must be positive, standoff > radius",
            ));
        }
        if h.position[0].abs() > p.width / 2.0 || h.position[1].abs() > p.height / 2.0 {
            return Err(err("handle position lies outside the panel"));
        }
        if let Some(l) = &d.latch {
            if !(l.turn_deg > 0.0 && l.turn_deg < 90.0) {
                return Err(err("latch turn_deg must be in (0, 90)"));
            }
            if h.kind == HandleType::Bar {
                return Err(err(
                    "a bar handle cannot turn, so it cannot release a latch",
                ));
            }
        }
        if !(d.friction >= 0.0 && d.spring >= 0.0 && d.damping > 0.0) {
            return Err(err("friction and spring must be ≥ 0, damping > 0"));
        }
        let limit = self.door_limit(d);
        if !(d.initial >= 0.0 && d.initial <= limit) {
            return Err(err("initial opening must be within the limit"));
        }
        if d.latch.is_some() && d.initial > 0.0 {
            return Err(err("a latched door must start closed"));
        }
        if let Some(b) = &d.body {
            if !(b.depth > 0.0 && b.depth.is_finite()) {
                return Err(err("body depth must be positive"));
            }
        }
        if d.in_wall && !self.lies_on_a_wall(d) {
            return Err(err(
                "an in_wall door needs a yaw that is a multiple of 90° and its back face on a room wall, facing into the room",
            ));
        }
        Ok(())
    }

    /// Whether a door's closed back face lies (within 5 cm) on one of the room's walls, its
    /// outward normal pointing into the room.
    fn lies_on_a_wall(&self, d: &DoorSpec) -> bool {
        let yaw = d.pose.yaw_deg.rem_euclid(360.0);
        let quarter = (yaw / 90.0).round();
        if (yaw - quarter * 90.0).abs() > 1e-6 {
            return false;
        }
        let (s, c) = d.pose.yaw_deg.to_radians().sin_cos();
        let (nx, ny) = (c.round(), s.round());
        let back = [
            d.pose.xyz[0] - nx * d.panel.thickness,
            d.pose.xyz[1] - ny * d.panel.thickness,
        ];
        let r = &self.room;
        let near = |a: f64, b: f64| (a - b).abs() < 0.05;
        (nx > 0.5 && near(back[0], r.min[0]))
            || (nx < -0.5 && near(back[0], r.max[0]))
            || (ny > 0.5 && near(back[1], r.min[1]))
            || (ny < -0.5 && near(back[1], r.max[1]))
    }

    /// Opening limit of a door in its own unit (rad or m).
    pub fn door_limit(&self, d: &DoorSpec) -> f64 {
        match d.kind {
            DoorKind::Revolute => d.limit_deg.unwrap_or(90.0).to_radians(),
            DoorKind::Prismatic => d.travel.unwrap_or(0.0),
        }
    }
}

/// The default world, embedded so `jamb` works without any files.
pub const DEFAULT_WORLD: &str = include_str!("../../../config/worlds/default.yaml");
