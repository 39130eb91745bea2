//! What really happens in the simulated world, for scoring code and tests only. Skills get a
//! [`crate::robot::interface::Robot`], which has no way to reach this.

use nalgebra::{Isometry3, Point3};

use super::clock::{lock, Shared};
use super::contacts::ContactEvent;
use super::render::{render, DepthNoise, Rendered};
use super::scene::build_scene;
use super::state::SlipEvent;
use super::world::DoorKind;
use crate::geometry::Plane;
use crate::robot::interface::{CameraIntrinsics, Compliance, Wrench};

/// The true state of one door.
#[derive(Debug, Clone, PartialEq)]
pub struct DoorTruth {
    pub name: String,
    pub kind: DoorKind,
    /// Opening (rad or m).
    pub position: f64,
    pub limit: f64,
    pub handle_turn: f64,
    pub latched: bool,
    /// More than 5° or 5 cm open.
    pub open: bool,
    /// The panel's front-face frame in `odom` (x outward).
    pub panel_pose: Isometry3<f64>,
    /// The handle frame in `odom`.
    pub handle_pose: Isometry3<f64>,
    /// The grip centre in `odom`, where a grasp should close.
    pub grip_centre: Point3<f64>,
    /// The panel's front-face plane in `odom`, normal outward.
    pub front_plane: Plane,
    /// The door's true motion: revolute hinge axis (point, unit direction) in `odom`, or the
    /// prismatic axis through the grip centre.
    pub axis_point: Point3<f64>,
    pub axis_direction: nalgebra::Vector3<f64>,
}

impl DoorTruth {
    /// Distance from the grip centre to the hinge axis (revolute doors; 0 for prismatic).
    pub fn radius(&self) -> f64 {
        match self.kind {
            DoorKind::Revolute => {
                let d = self.grip_centre - self.axis_point;
                let a = self.axis_direction.normalize();
                (d - a * d.dot(&a)).norm()
            }
            DoorKind::Prismatic => 0.0,
        }
    }
}

/// Read access to the simulator's truth.
#[derive(Debug, Clone)]
pub struct GroundTruth {
    shared: Shared,
    intrinsics: CameraIntrinsics,
    noise: DepthNoise,
}

impl GroundTruth {
    pub(super) fn new(shared: Shared, intrinsics: CameraIntrinsics, noise: DepthNoise) -> Self {
        GroundTruth {
            shared,
            intrinsics,
            noise,
        }
    }

    /// Simulated time (s).
    pub fn time(&self) -> f64 {
        lock(&self.shared).time()
    }

    /// Names of the doors, in world-file order.
    pub fn door_names(&self) -> Vec<String> {
        lock(&self.shared)
            .doors
            .iter()
            .map(|d| d.name.clone())
            .collect()
    }

    /// The truth about one door.
    pub fn door(&self, name: &str) -> Option<DoorTruth> {
        let s = lock(&self.shared);
        let i = s.doors.iter().position(|d| d.name == name)?;
        let d = &s.doors[i];
        let st = s.door_states[i];
        let panel_pose = d.panel_pose(st.position);
        let normal = panel_pose * nalgebra::Vector3::x();
        let front_plane =
            Plane::from_point_normal(Point3::from(panel_pose.translation.vector), normal).ok()?;
        let (axis_point, axis_direction) = match d.kind {
            DoorKind::Revolute => (
                d.closed_pose * Point3::from(d.hinge_point),
                d.closed_pose * nalgebra::Vector3::z() * d.swing_sign,
            ),
            DoorKind::Prismatic => (
                d.grip_centre(st.position, st.handle_turn),
                d.closed_pose * d.slide_axis,
            ),
        };
        Some(DoorTruth {
            name: d.name.clone(),
            kind: d.kind,
            position: st.position,
            limit: d.limit,
            handle_turn: st.handle_turn,
            latched: st.latched,
            open: s.door_is_open(i),
            panel_pose,
            handle_pose: d.handle_pose(st.position, st.handle_turn),
            grip_centre: d.grip_centre(st.position, st.handle_turn),
            front_plane,
            axis_point,
            axis_direction,
        })
    }

    /// The door whose handle the robot holds.
    pub fn held_door(&self) -> Option<String> {
        let s = lock(&self.shared);
        s.grasp.map(|g| s.doors[g.door].name.clone())
    }

    /// Where the base truly is (`base_footprint` in `odom`).
    pub fn base_pose(&self) -> Isometry3<f64> {
        let s = lock(&self.shared);
        s.link_poses[s.robot.base_link]
    }

    /// Every robot–world contact that began so far (checked every 20 ms of simulated time).
    pub fn contacts(&self) -> Vec<ContactEvent> {
        lock(&self.shared).contacts.events.clone()
    }

    /// Every slip so far.
    pub fn slips(&self) -> Vec<SlipEvent> {
        lock(&self.shared).slips.clone()
    }

    /// The noise-free constraint wrench on the hand, in `hand_palm_link`.
    pub fn hand_wrench(&self) -> Wrench {
        lock(&self.shared).hand_wrench
    }

    /// Where the held hand truly is (the handle's grip holds it), if holding.
    pub fn true_hand_pose(&self) -> Option<Isometry3<f64>> {
        lock(&self.shared).true_hand
    }

    /// The hand's compliance now (`None`: stiff position control).
    pub fn compliance(&self) -> Option<Compliance> {
        lock(&self.shared).compliance
    }

    /// Whether a motion is commanded now: an arm trajectory or a base velocity.
    pub fn motion_commanded(&self) -> bool {
        let s = lock(&self.shared);
        s.arm_motion.is_some() || s.base_velocity.is_some()
    }

    /// Whether the base is still commanded to move: a velocity command, or a goal it has
    /// not reached. (A base stopped as the run ended keeps its last step's velocity, as no
    /// time has passed for it to settle; that is not motion commanded.)
    pub fn base_moving(&self) -> bool {
        let s = lock(&self.shared);
        s.base_velocity.is_some()
            || s.robot
                .base_variables
                .iter()
                .any(|&v| (s.reference[v] - s.q[v]).abs() > 1e-3)
    }

    /// The injected faults that fired and the unsafe events the simulator logged.
    pub fn fault_log(&self) -> super::faults::FaultLog {
        lock(&self.shared).faults.log.clone()
    }

    /// The commanded hand pose from the joints (`hand_palm_link` in `odom`).
    pub fn commanded_hand_pose(&self) -> Isometry3<f64> {
        lock(&self.shared).hand_pose()
    }

    /// Moves a door (test setup): opening clamped to its limit, latch engaged only when shut.
    pub fn set_door_position(&self, name: &str, position: f64) -> bool {
        let mut s = lock(&self.shared);
        let Some(i) = s.doors.iter().position(|d| d.name == name) else {
            return false;
        };
        if !position.is_finite() {
            return false;
        }
        let limit = s.doors[i].limit;
        let has_latch = s.doors[i].latch_turn.is_some();
        let st = &mut s.door_states[i];
        st.position = position.clamp(0.0, limit);
        st.latched = has_latch && st.position == 0.0;
        true
    }

    /// Renders the current view with per-pixel labels; `noisy` chooses the camera's noise model
    /// or exact depths. Does not advance the camera's own frame counter.
    pub fn render_labelled(&self, noisy: bool, seed: u64) -> Rendered {
        let (scene, pose) = {
            let s = lock(&self.shared);
            (build_scene(&s), s.camera_pose())
        };
        let noise = if noisy {
            self.noise
        } else {
            DepthNoise::none(self.noise.min_range, self.noise.max_range)
        };
        render(&scene, &self.intrinsics, &pose, &noise, seed)
    }
}
