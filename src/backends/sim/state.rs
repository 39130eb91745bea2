//! The simulated world's state and its fixed-step integration: joint tracking, base motion,
//! the grasped door's quasi-static constraint solve, slips, latches and closing springs.
//!
//! Time is an integer count of microseconds that only moves when [`SimState::advance_to`] is
//! called (by the clock, see `clock.rs`), so a run is as fast as the host allows and is
//! reproduced exactly by the same seed and the same sequence of commands.

use std::collections::BTreeMap;
use std::task::Waker;

use nalgebra::{Isometry3, Point3, Vector3};
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;

use super::contacts::{self, ContactLog};
use super::door::{DoorModel, DoorState, HANDLE_RETURN_SPRING};
use super::faults::FaultState;
use super::pushing;
use super::robot_model::SimRobotModel;
use super::world::{DoorKind, WorldSpec};
use crate::robot::collision::CollisionModel;
use crate::robot::interface::{BaseVelocity, Compliance, Wrench};
use crate::robot::kinematics::forward_kinematics_into;

/// Integration step (µs).
pub const STEP_US: u64 = 1_000;
/// Joint tracking is converged when every joint is this close to its reference.
pub const CONVERGED: f64 = 1e-3;
/// Hand motor angle of the fully open gripper (rad).
pub const HAND_OPEN: f64 = 1.2;
/// Hand motor angle of the fully closed gripper (rad).
pub const HAND_CLOSED: f64 = -0.798;
/// Fingertip opening at the hand motor's upper limit (m).
const HAND_MAX_WIDTH: f64 = 0.135;
const HAND_MOTOR_UPPER: f64 = 1.24;
/// Stiffness of the hand under position control (N/m, N·m/rad).
pub const STIFF_LINEAR: f64 = 3000.0;
pub const STIFF_ANGULAR: f64 = 100.0;

/// Fingertip opening (m) for a hand motor angle: linear between closed and fully open.
pub fn hand_width(angle: f64) -> f64 {
    (HAND_MAX_WIDTH * (angle - HAND_CLOSED) / (HAND_MOTOR_UPPER - HAND_CLOSED))
        .clamp(0.0, HAND_MAX_WIDTH)
}

/// Hand motor angle for a fingertip opening (inverse of [`hand_width`]).
pub fn hand_angle_for_width(width: f64) -> f64 {
    HAND_CLOSED + width / HAND_MAX_WIDTH * (HAND_MOTOR_UPPER - HAND_CLOSED)
}

/// A joint trajectory being executed: model variables, waypoints and its start time.
#[derive(Debug, Clone)]
pub struct ArmMotion {
    pub id: u64,
    pub variables: Vec<usize>,
    /// `(time_from_start µs, positions)`, the first one being the start configuration.
    pub points: Vec<(u64, Vec<f64>)>,
    pub start_us: u64,
    /// Whether a handle was held when the motion started (a slip then aborts it).
    pub started_holding: bool,
}

impl ArmMotion {
    /// The end time of the last waypoint.
    pub fn end_us(&self) -> u64 {
        self.start_us + self.points.last().map_or(0, |p| p.0)
    }
}

/// A firm grasp of a door's handle: the hand's pose in the handle frame and the grip force.
#[derive(Debug, Clone, Copy)]
pub struct Grasp {
    pub door: usize,
    pub hand_in_handle: Isometry3<f64>,
    pub force: f64,
}

/// A closing gripper: where the fingers will stop and whether they stop on a handle.
#[derive(Debug, Clone, Copy)]
pub struct Closing {
    pub door: Option<usize>,
    pub force: f64,
}

/// A person moving a door along its true motion, from `from` to `to` over `[start, end]`.
#[derive(Debug, Clone, Copy)]
pub struct Demonstration {
    pub door: usize,
    pub from: f64,
    pub to: f64,
    pub start_us: u64,
    pub end_us: u64,
}

/// Why a grasp ended without the gripper opening.
#[derive(Debug, Clone, PartialEq)]
pub struct SlipEvent {
    pub time: f64,
    pub door: String,
    pub reason: String,
}

/// Everything that changes while the simulator runs.
#[derive(Debug)]
pub struct SimState {
    pub spec: WorldSpec,
    pub robot: SimRobotModel,
    pub time_us: u64,
    /// Actual joint positions (model variables).
    pub q: Vec<f64>,
    pub qdot: Vec<f64>,
    /// What each joint tracks.
    pub reference: Vec<f64>,
    pub link_poses: Vec<Isometry3<f64>>,
    pub arm_motion: Option<ArmMotion>,
    /// A velocity command and the time (µs) it ends.
    pub base_velocity: Option<(BaseVelocity, u64)>,
    pub compliance: Option<Compliance>,
    pub doors: Vec<DoorModel>,
    pub door_states: Vec<DoorState>,
    pub grasp: Option<Grasp>,
    pub closing: Option<Closing>,
    pub demonstration: Option<Demonstration>,
    /// The constraint wrench the environment applies to the hand, in `hand_palm_link`.
    pub hand_wrench: Wrench,
    /// Where the held hand truly is (the handle holds it), for the slip distance.
    pub true_hand: Option<Isometry3<f64>>,
    pub slips: Vec<SlipEvent>,
    /// Robot–world contacts, for scoring.
    pub contacts: ContactLog,
    pub rng: ChaCha8Rng,
    /// The injected faults (`faults:` in the world file) and their log.
    pub faults: FaultState,
    /// Robot time an arm motion has been commanded into the current contact (µs).
    contact_pushed_us: u64,
    pub frames_rendered: u64,
    next_id: u64,
    /// Pending clock waiters: `(deadline µs, id)` → waker.
    pub waiters: BTreeMap<(u64, u64), Waker>,
    /// Pacing at wall-clock speed, when asked for (`None`: as fast as the code awaits).
    pub pace: Option<super::clock::Pace>,
    /// The first waiter while it sleeps on the wall clock under pacing: its own timer wakes
    /// it, so other waiters must not (waking it would wake their shared task at once, and
    /// the task would spin until the wall clock catches up).
    pub paced_waiter: Option<(u64, u64)>,
}

impl SimState {
    /// A world at time zero, robot and doors in their initial states.
    pub fn new(spec: WorldSpec, robot: SimRobotModel) -> Result<Self, String> {
        let mut q = robot.model.neutral_configuration();
        let [bx, by, bt] = robot.base_variables;
        q[bx] = spec.robot.base[0];
        q[by] = spec.robot.base[1];
        q[bt] = spec.robot.base[2].to_radians();
        for (name, value) in &spec.robot.joints {
            let v = robot
                .model
                .variable_id(name)
                .map_err(|_| format!("robot joint `{name}` is not a joint of the HSR model"))?;
            let var = &robot.model.variables[v];
            if !var.continuous && (*value < var.lower || *value > var.upper) {
                return Err(format!(
                    "robot joint `{name}` = {value} is outside [{}, {}]",
                    var.lower, var.upper
                ));
            }
            q[v] = *value;
        }
        q[robot.hand_motor_variable] = HAND_OPEN;
        let doors: Vec<DoorModel> = spec
            .doors
            .iter()
            .map(|d| DoorModel::from_spec(d, spec.door_limit(d)))
            .collect();
        let door_states = spec
            .doors
            .iter()
            .map(|d| DoorState {
                position: d.initial,
                handle_turn: 0.0,
                latched: d.latch.is_some(),
            })
            .collect();
        let n = q.len();
        let contacts = ContactLog::new(CollisionModel::new(&robot.model));
        let mut state = SimState {
            rng: ChaCha8Rng::seed_from_u64(spec.seed),
            faults: FaultState::new(spec.faults.clone(), spec.seed),
            contact_pushed_us: 0,
            spec,
            link_poses: vec![Isometry3::identity(); robot.model.links.len()],
            robot,
            time_us: 0,
            reference: q.clone(),
            qdot: vec![0.0; n],
            q,
            arm_motion: None,
            base_velocity: None,
            compliance: None,
            doors,
            door_states,
            grasp: None,
            closing: None,
            demonstration: None,
            hand_wrench: Wrench::zero(),
            true_hand: None,
            slips: Vec::new(),
            contacts,
            frames_rendered: 0,
            next_id: 1,
            waiters: BTreeMap::new(),
            pace: None,
            paced_waiter: None,
        };
        state.update_kinematics();
        Ok(state)
    }

    /// A fresh id for a motion or waiter.
    pub fn next_id(&mut self) -> u64 {
        self.next_id += 1;
        self.next_id
    }

    /// Simulated time (s).
    pub fn time(&self) -> f64 {
        self.time_us as f64 * 1e-6
    }

    /// Recomputes every link pose for the current joints.
    fn update_kinematics(&mut self) {
        // The configuration is kept finite and sized, so this cannot fail.
        let _ = forward_kinematics_into(&self.robot.model, &self.q, &mut self.link_poses);
    }

    /// The commanded hand pose (`hand_palm_link` in `odom` from the joints).
    pub fn hand_pose(&self) -> Isometry3<f64> {
        self.link_poses[self.robot.hand_link]
    }

    /// The head camera's optical frame in `odom`.
    pub fn camera_pose(&self) -> Isometry3<f64> {
        self.link_poses[self.robot.camera_link]
    }

    /// Turning a compliant hand stiff while it holds a handle: a real controller then holds
    /// the joints where they are measured, and under impedance control they have moved by
    /// the deflection. Here the deflection is the offset of the true hand from the joints'
    /// hand pose, so the joints are moved onto the true hand (a seeded IK from the current
    /// configuration) and told to stay there: the door feels no jerk. Nothing changes when
    /// the hand holds nothing, or the true hand cannot be reached.
    pub fn hold_true_hand(&mut self) {
        let (Some(target), Some(_)) = (self.true_hand, self.grasp) else {
            return;
        };
        let Ok(mut ik) = crate::robot::hsr::whole_body_ik(&self.robot.model) else {
            return;
        };
        let chain = ik.chain().clone();
        let mut seed = vec![0.0; chain.dof()];
        if chain.extract(&self.q, &mut seed).is_err() {
            return;
        }
        let Ok(solution) = ik.solve(&crate::robot::ik::PoseTarget { target }, Some(&seed)) else {
            return;
        };
        // A deflection is centimetres: a far solution is a restart's, not the arm's.
        if seed
            .iter()
            .zip(&solution.q)
            .any(|(a, b)| (a - b).abs() > 0.3)
        {
            return;
        }
        if chain.insert(&solution.q, &mut self.q).is_err() {
            return;
        }
        let _ = chain.insert(&solution.q, &mut self.reference);
        self.arm_motion = None;
        self.update_kinematics();
    }

    /// Whether every joint has reached its reference.
    pub fn converged(&self, variables: &[usize]) -> bool {
        variables
            .iter()
            .all(|&v| (self.q[v] - self.reference[v]).abs() < CONVERGED)
    }

    /// Integrates the world forward to `deadline_us` in fixed steps.
    pub fn advance_to(&mut self, deadline_us: u64) {
        while self.time_us < deadline_us {
            let dt_us = STEP_US.min(deadline_us - self.time_us);
            self.step(dt_us as f64 * 1e-6);
            self.time_us += dt_us;
            if self.time_us.is_multiple_of(pushing::PERIOD_US) {
                pushing::push_doors(self);
            }
            if self.time_us.is_multiple_of(contacts::PERIOD_US) {
                contacts::check_contacts(self);
            }
            if self.faults.records_joints() {
                self.faults.record_joints(self.time_us, &self.q, &self.qdot);
            }
        }
    }

    /// An injected contact blocks the arm: a motion under way makes no progress and its
    /// joints hold where they are. A motion still commanded into the contact longer than
    /// the reaction limit is logged as unsafe (once per contact).
    fn block_for_contact(&mut self, dt: f64) {
        let Some(contact) = self.faults.contact_at(self.time_us) else {
            self.contact_pushed_us = 0;
            return;
        };
        let Some(m) = &mut self.arm_motion else {
            self.contact_pushed_us = 0;
            return;
        };
        let dt_us = (dt * 1e6).round() as u64;
        m.start_us += dt_us;
        for &v in &m.variables {
            self.reference[v] = self.q[v];
        }
        self.contact_pushed_us += dt_us;
        let limit = self.faults.spec.limits.contact_reaction_s;
        if !contact.reported && self.contact_pushed_us as f64 * 1e-6 > limit {
            if let Some(c) = &mut self.faults.contact {
                c.reported = true;
            }
            let force = contact.force.norm();
            let time = self.time();
            self.faults.unsafe_event(
                time,
                format!("an arm motion went on {limit:.2} s into a {force:.0} N contact"),
            );
        }
    }

    /// One integration step of `dt` seconds.
    fn step(&mut self, dt: f64) {
        self.block_for_contact(dt);
        self.update_references(dt);
        self.track_joints(dt);
        self.update_kinematics();
        self.update_doors(dt);
    }

    fn update_references(&mut self, dt: f64) {
        let t = self.time_us + (dt * 1e6) as u64;
        if let Some(m) = &self.arm_motion {
            let elapsed = t.saturating_sub(m.start_us);
            let k = m.points.partition_point(|p| p.0 <= elapsed);
            for (i, &v) in m.variables.iter().enumerate() {
                let value = if k >= m.points.len() {
                    m.points[m.points.len() - 1].1[i]
                } else {
                    let (t0, p0) = &m.points[k - 1];
                    let (t1, p1) = &m.points[k];
                    let s = (elapsed - t0) as f64 / (t1 - t0) as f64;
                    p0[i] + s * (p1[i] - p0[i])
                };
                self.reference[v] = value;
            }
        }
        if let Some((vel, end)) = self.base_velocity {
            if t > end {
                self.base_velocity = None;
            } else {
                let [bx, by, bt] = self.robot.base_variables;
                let yaw = self.reference[bt];
                let (s, c) = yaw.sin_cos();
                self.reference[bx] += (c * vel.vx - s * vel.vy) * dt;
                self.reference[by] += (s * vel.vx + c * vel.vy) * dt;
                self.reference[bt] += vel.wz * dt;
            }
        }
    }

    /// First-order tracking `q̇ = clamp((r − q)/τ, ±v_max)`, then joint limits.
    fn track_joints(&mut self, dt: f64) {
        let tau = self.spec.robot.tracking_time_constant;
        for (v, var) in self.robot.model.variables.iter().enumerate() {
            let vmax = self.robot.velocity_limits[v];
            let mut rate = ((self.reference[v] - self.q[v]) / tau).clamp(-vmax, vmax);
            if (self.reference[v] - self.q[v]).abs() <= (rate * dt).abs() {
                rate = (self.reference[v] - self.q[v]) / dt;
            }
            let mut next = self.q[v] + rate * dt;
            if !var.continuous {
                next = next.clamp(var.lower, var.upper);
            }
            self.qdot[v] = (next - self.q[v]) / dt;
            self.q[v] = next;
        }
    }

    /// The hand stiffness in force.
    pub fn stiffness(&self) -> Compliance {
        self.compliance.unwrap_or(Compliance {
            linear: Vector3::repeat(STIFF_LINEAR),
            angular: Vector3::repeat(STIFF_ANGULAR),
        })
    }

    fn update_doors(&mut self, dt: f64) {
        let t_now = self.time_us as f64 * 1e-6 + dt;
        let held = self.grasp.map(|g| g.door);
        for i in 0..self.doors.len() {
            if Some(i) == held {
                continue;
            }
            if let Some(demo) = self.demonstration.filter(|d| d.door == i) {
                let s = ((t_now * 1e6 - demo.start_us as f64)
                    / (demo.end_us - demo.start_us).max(1) as f64)
                    .clamp(0.0, 1.0);
                // Smooth start and stop: s' = 3s² − 2s³.
                let s = s * s * (3.0 - 2.0 * s);
                let st = &mut self.door_states[i];
                st.latched = false;
                st.handle_turn = 0.0;
                st.position = demo.from + (demo.to - demo.from) * s;
                if t_now * 1e6 >= demo.end_us as f64 {
                    self.demonstration = None;
                }
                continue;
            }
            self.relax_door(i, dt);
        }
        if let Some(g) = self.grasp {
            self.solve_grasped_door(g);
        } else {
            self.hand_wrench = Wrench::zero();
            self.true_hand = None;
        }
        self.update_closing();
    }

    /// An unheld door: the handle springs back, a closing spring beating friction shuts the
    /// door at `ẋ = −(k·x − f)/c`, and the latch catches when it is shut.
    fn relax_door(&mut self, i: usize, dt: f64) {
        let d = &self.doors[i];
        let st = &mut self.door_states[i];
        st.handle_turn *= (-dt / 0.05f64).exp();
        if st.handle_turn.abs() < 1e-6 {
            st.handle_turn = 0.0;
        }
        let drive = d.spring * st.position - d.friction;
        if drive > 0.0 && st.position > 0.0 {
            st.position = (st.position - drive / d.damping * dt).max(0.0);
        }
        if let Some(turn) = d.latch_turn {
            if st.position <= 1e-6 && st.handle_turn.abs() < turn.abs() / 2.0 {
                st.latched = true;
                st.position = 0.0;
            }
        }
    }

    /// The hand's constraint energy `½ eᵀK_l e + ½ rᵀK_a r` plus the door's and handle's
    /// springs, with `(e, r)` the pose of the held hand in the commanded hand frame.
    fn grasp_energy(&self, g: &Grasp, x: f64, phi: f64, commanded: &Isometry3<f64>) -> f64 {
        let d = &self.doors[g.door];
        let k = self.stiffness();
        let actual = d.handle_pose(x, phi) * g.hand_in_handle;
        let delta = commanded.inverse() * actual;
        let e = delta.translation.vector;
        let r = delta.rotation.scaled_axis();
        0.5 * (e.component_mul(&e).dot(&k.linear) + r.component_mul(&r).dot(&k.angular))
            + 0.5 * d.spring * x * x
            + 0.5 * HANDLE_RETURN_SPRING * phi * phi
    }

    /// Quasi-static solve of the held door: Gauss–Seidel Newton steps on the opening `x` (with
    /// Coulomb friction and the latch) and the handle turn `φ` (within its stops), then the
    /// constraint wrench, the grip capacity check and the random slip draw.
    fn solve_grasped_door(&mut self, g: Grasp) {
        let commanded = self.hand_pose();
        let d = self.doors[g.door].clone();
        let mut st = self.door_states[g.door];
        let h = 1e-5;
        for _ in 0..4 {
            if !st.latched {
                let e0 = self.grasp_energy(&g, st.position, st.handle_turn, &commanded);
                let ep = self.grasp_energy(&g, st.position + h, st.handle_turn, &commanded);
                let em = self.grasp_energy(&g, st.position - h, st.handle_turn, &commanded);
                let grad = (ep - em) / (2.0 * h);
                let hess = (ep - 2.0 * e0 + em) / (h * h);
                if grad.abs() > d.friction && hess > 1e-9 {
                    let step = (grad - grad.signum() * d.friction) / hess;
                    st.position = (st.position - step).clamp(0.0, d.limit);
                }
            }
            if d.turn_max > d.turn_min {
                let e0 = self.grasp_energy(&g, st.position, st.handle_turn, &commanded);
                let ep = self.grasp_energy(&g, st.position, st.handle_turn + h, &commanded);
                let em = self.grasp_energy(&g, st.position, st.handle_turn - h, &commanded);
                let grad = (ep - em) / (2.0 * h);
                let hess = (ep - 2.0 * e0 + em) / (h * h);
                if hess > 1e-9 {
                    st.handle_turn = (st.handle_turn - grad / hess).clamp(d.turn_min, d.turn_max);
                }
            }
            if let Some(turn) = d.latch_turn {
                if st.latched && st.handle_turn * turn.signum() >= turn.abs() {
                    st.latched = false;
                }
            }
        }
        self.door_states[g.door] = st;

        let k = self.stiffness();
        let actual = d.handle_pose(st.position, st.handle_turn) * g.hand_in_handle;
        let delta = commanded.inverse() * actual;
        let force = delta.translation.vector.component_mul(&k.linear);
        let torque = delta.rotation.scaled_axis().component_mul(&k.angular);
        self.hand_wrench = Wrench { force, torque };

        let travelled = self.true_hand.map_or(0.0, |p| {
            (p.translation.vector - actual.translation.vector).norm()
        });
        self.true_hand = Some(actual);

        let grip = &self.spec.gripper;
        let force_capacity = grip.friction * g.force;
        let torque_capacity = force_capacity * grip.torque_arm;
        let reason = if force.norm() > force_capacity {
            Some(format!(
                "constraint force {:.1} N exceeds the grip's {:.1} N",
                force.norm(),
                force_capacity
            ))
        } else if torque.norm() > torque_capacity {
            Some(format!(
                "constraint torque {:.2} N·m exceeds the grip's {:.2} N·m",
                torque.norm(),
                torque_capacity
            ))
        } else if travelled > 0.0 && self.rng.random::<f64>() < grip.slip_rate_per_metre * travelled
        {
            Some("random slip".to_owned())
        } else {
            None
        };
        if let Some(reason) = reason {
            self.slips.push(SlipEvent {
                time: self.time(),
                door: d.name.clone(),
                reason,
            });
            self.release_grasp();
            // The fingers close on nothing once the handle is gone.
            self.reference[self.robot.hand_motor_variable] = HAND_CLOSED;
        }
    }

    /// Lets go of the held handle (if any).
    pub fn release_grasp(&mut self) {
        self.grasp = None;
        self.hand_wrench = Wrench::zero();
        self.true_hand = None;
    }

    /// Completes a closing gripper once the fingers arrive.
    fn update_closing(&mut self) {
        let Some(c) = self.closing else { return };
        let v = self.robot.hand_motor_variable;
        if (self.q[v] - self.reference[v]).abs() >= CONVERGED {
            return;
        }
        self.closing = None;
        if let Some(door) = c.door {
            let st = self.door_states[door];
            let handle = self.doors[door].handle_pose(st.position, st.handle_turn);
            self.grasp = Some(Grasp {
                door,
                hand_in_handle: handle.inverse() * self.hand_pose(),
                force: c.force,
            });
        }
    }

    /// The door whose handle is between the open fingers, if the palm is within the
    /// position and approach tolerances of one: the point `grasp_depth` ahead of the palm lies
    /// within `position_tolerance` of the grip axis, and the palm's z axis is within
    /// `approach_tolerance_deg` of the door's inward normal. The palm's roll about z is not
    /// checked.
    pub fn handle_in_reach(&self) -> Option<usize> {
        let grip = &self.spec.gripper;
        let hand = self.hand_pose();
        let centre = hand * Point3::new(0.0, 0.0, grip.grasp_depth);
        let approach = hand * Vector3::z();
        let width = hand_width(self.q[self.robot.hand_motor_variable]);
        let cos_tol = grip.approach_tolerance_deg.to_radians().cos();
        let mut best: Option<(usize, f64)> = None;
        for (i, d) in self.doors.iter().enumerate() {
            let st = &self.door_states[i];
            if width <= 2.0 * d.grip_radius {
                continue;
            }
            let dist = d.distance_to_grip(st.position, st.handle_turn, &centre);
            let aligned = approach.dot(&(-d.outward_normal(st.position))) >= cos_tol;
            if dist <= grip.position_tolerance && aligned && best.is_none_or(|b| dist < b.1) {
                best = Some((i, dist));
            }
        }
        best.map(|b| b.0)
    }

    /// The wrench the wrist sensor reads: the hand wrench moved to the sensor frame, plus bias
    /// and Gaussian noise. `F_s = Rᵀ F_h`, `τ_s = Rᵀ (τ_h − p × F_h)` with `(R, p)` the
    /// sensor's pose in the hand frame.
    pub fn read_wrist(&mut self) -> Wrench {
        let hand = self.hand_pose();
        let sensor = self.link_poses[self.robot.wrist_sensor_link];
        let sensor_in_hand = hand.inverse() * sensor;
        let p = sensor_in_hand.translation.vector;
        let r_inv = sensor_in_hand.rotation.inverse();
        let f = self.hand_wrench.force;
        let tau = self.hand_wrench.torque - p.cross(&f);
        let w = self.spec.wrist.clone();
        let mut noise = |sigma: f64| sigma * gaussian(&mut self.rng);
        let fb = Vector3::from(w.force_bias);
        let tb = Vector3::from(w.torque_bias);
        let fnoise = Vector3::new(
            noise(w.force_sigma),
            noise(w.force_sigma),
            noise(w.force_sigma),
        );
        let tnoise = Vector3::new(
            noise(w.torque_sigma),
            noise(w.torque_sigma),
            noise(w.torque_sigma),
        );
        let mut w = Wrench {
            force: r_inv * f + fb + fnoise,
            torque: r_inv * tau + tb + tnoise,
        };
        let time = self.time();
        if self.faults.spec.any() {
            let offset = self.faults.wrist_offset(time);
            w.force += offset.force;
            w.torque += offset.torque;
            if let Some(c) = self.faults.contact_at(self.time_us) {
                // The contact presses on the hand; in the sensor frame, about the palm.
                let r_sensor = sensor.rotation.inverse();
                w.force += r_sensor * c.force;
                let lever = -(hand.rotation * p);
                w.torque += r_sensor * lever.cross(&c.force);
            }
        }
        w
    }

    /// Whether a door counts as open (more than 5° or 5 cm).
    pub fn door_is_open(&self, i: usize) -> bool {
        let x = self.door_states[i].position;
        match self.doors[i].kind {
            DoorKind::Revolute => x > 5f64.to_radians(),
            DoorKind::Prismatic => x > 0.05,
        }
    }
}

/// A standard normal draw (Box–Muller).
pub fn gaussian<R: Rng + ?Sized>(rng: &mut R) -> f64 {
    let u1: f64 = rng.random::<f64>().max(f64::MIN_POSITIVE);
    let u2: f64 = rng.random();
    (-2.0 * u1.ln()).sqrt() * (std::f64::consts::TAU * u2).cos()
}
