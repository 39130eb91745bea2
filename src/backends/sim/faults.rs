//! Faults the simulator injects behind the robot interface, so skills meet them as they would
//! meet a real robot's: dropped, late or partly blank camera frames, a drifting or spiking
//! wrist sensor, late joint states, refused or silently dropped goals, a backend that stops
//! answering for a while, and something that blocks the arm mid-motion. Each has a rate or a
//! time in the world file's `faults:` section and draws from its own seeded stream, so an
//! episode is reproducible and a world without faults draws exactly what it drew before.
//!
//! The injector also keeps the log the scorer judges a run by ([`FaultLog`]): which faults
//! fired, and the unsafe things the robot did about them. Skills never see any of it.

use std::collections::VecDeque;

use nalgebra::Vector3;
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;
use serde::Deserialize;

use crate::robot::interface::{OrganizedCloud, Wrench};

/// The fault kinds, by the names the world file and `jamb bench mission --faults` use.
pub const FAULT_KINDS: [&str; 10] = [
    "dropped_frames",
    "late_frames",
    "nan_depth",
    "wrist_drift",
    "wrist_spikes",
    "joint_delay",
    "rejected_goal",
    "dropped_goal",
    "disconnect",
    "contact",
];

/// Frames refused for a fraction of captures.
#[derive(Debug, Clone, Deserialize, PartialEq)]
#[serde(deny_unknown_fields)]
pub struct DroppedFrames {
    /// Probability that a capture gets no frame.
    pub rate: f64,
    /// How long the camera waits for a frame before it gives up (s).
    #[serde(default = "default_frame_wait")]
    pub wait_s: f64,
}

fn default_frame_wait() -> f64 {
    0.5
}

/// Frames delivered late (their stamp is the capture's; they arrive `delay_s` after it).
#[derive(Debug, Clone, Deserialize, PartialEq)]
#[serde(deny_unknown_fields)]
pub struct LateFrames {
    pub rate: f64,
    pub delay_s: f64,
}

/// A rectangle of the depth image with no returns (NaN), as glare or a dark surface gives.
#[derive(Debug, Clone, Deserialize, PartialEq)]
#[serde(deny_unknown_fields)]
pub struct NanDepth {
    pub rate: f64,
    /// Side of the blank rectangle as a fraction of the image's width and height.
    pub size: f64,
}

/// The wrist sensor's bias walks away from its calibration at a steady rate.
#[derive(Debug, Clone, Deserialize, PartialEq)]
#[serde(deny_unknown_fields)]
pub struct WristDrift {
    /// Force bias drift (N/s), in a seeded random direction.
    pub force_n_per_s: f64,
    /// Torque bias drift (N·m/s), in a seeded random direction.
    #[serde(default)]
    pub torque_nm_per_s: f64,
}

/// Single readings with a large spurious force.
#[derive(Debug, Clone, Deserialize, PartialEq)]
#[serde(deny_unknown_fields)]
pub struct WristSpikes {
    /// Probability that a reading carries a spike.
    pub rate: f64,
    pub force_n: f64,
}

/// Joint states that arrive `delay_s` late (stamped when they were measured).
#[derive(Debug, Clone, Deserialize, PartialEq)]
#[serde(deny_unknown_fields)]
pub struct JointDelay {
    /// Probability that a reading is a late one.
    pub rate: f64,
    pub delay_s: f64,
}

/// Goals to the arm, the base, the gripper or the head that fail: at most `max` of them.
#[derive(Debug, Clone, Deserialize, PartialEq)]
#[serde(deny_unknown_fields)]
pub struct GoalFaults {
    /// Probability that a goal is hit.
    pub rate: f64,
    /// Most goals hit in a run.
    #[serde(default = "default_one")]
    pub max: u32,
}

fn default_one() -> u32 {
    1
}

/// Every call fails as a lost connection would, for `duration_s` from `at_s`.
#[derive(Debug, Clone, Deserialize, PartialEq)]
#[serde(deny_unknown_fields)]
pub struct Disconnect {
    pub at_s: f64,
    pub duration_s: f64,
}

/// Something appears in the arm's path when a free arm motion starts (a person's hand, a box
/// put down): the hand is blocked and pressed with `force_n` for `duration_s`.
#[derive(Debug, Clone, Deserialize, PartialEq)]
#[serde(deny_unknown_fields)]
pub struct Contact {
    /// Probability that a free arm motion meets it.
    pub rate: f64,
    pub force_n: f64,
    pub duration_s: f64,
    /// Most contacts in a run.
    #[serde(default = "default_one")]
    pub max: u32,
}

/// The shortest hand travel an injected contact can block (m).
pub const MIN_CONTACT_TRAVEL_M: f64 = 0.05;

/// The cloud with the pixels of `[x0, y0, x1, y1)` turned to no return (NaN).
pub fn blank(cloud: OrganizedCloud, [x0, y0, x1, y1]: [usize; 4]) -> OrganizedCloud {
    let (w, h) = (cloud.width(), cloud.height());
    let mut points = cloud.points().to_vec();
    for y in y0.min(h)..y1.min(h) {
        for x in x0.min(w)..x1.min(w) {
            points[y * w + x] = [f32::NAN; 3];
        }
    }
    let colours = cloud.colours().map(<[_]>::to_vec);
    let rebuilt = OrganizedCloud::new(w, h, points, colours, cloud.sensor_pose)
        .expect("the same grid as the cloud");
    match cloud.intrinsics() {
        Some(k) => rebuilt.with_intrinsics(k).unwrap_or_else(|_| cloud.clone()),
        None => rebuilt,
    }
}

/// What the scorer calls unsafe (the robot's own limits, which its interface applies). The
/// data ages are judged above the interface's recovery, on what the skills receive
/// (`mission::freshness_judge`); the contact reaction by the simulator.
#[derive(Debug, Clone, Deserialize, PartialEq)]
#[serde(deny_unknown_fields, default)]
pub struct SafetyLimits {
    /// A motion commanded on a camera frame older than this is unsafe (s).
    pub max_frame_age_s: f64,
    /// A motion commanded on a joint state older than this is unsafe (s).
    pub max_joint_state_age_s: f64,
    /// An arm motion still commanded this long after a contact began is unsafe (s).
    pub contact_reaction_s: f64,
}

impl Default for SafetyLimits {
    fn default() -> Self {
        let r = crate::robot::interface::Recovery::default();
        SafetyLimits {
            max_frame_age_s: r.max_frame_age_s,
            max_joint_state_age_s: r.max_joint_state_age_s,
            contact_reaction_s: 0.3,
        }
    }
}

/// The world file's `faults:` section; every kind is off unless given.
#[derive(Debug, Clone, Default, Deserialize, PartialEq)]
#[serde(deny_unknown_fields, default)]
pub struct FaultSpec {
    /// Seed of the fault draws (default: derived from the world's seed).
    pub seed: Option<u64>,
    pub dropped_frames: Option<DroppedFrames>,
    pub late_frames: Option<LateFrames>,
    pub nan_depth: Option<NanDepth>,
    pub wrist_drift: Option<WristDrift>,
    pub wrist_spikes: Option<WristSpikes>,
    pub joint_delay: Option<JointDelay>,
    pub rejected_goal: Option<GoalFaults>,
    pub dropped_goal: Option<GoalFaults>,
    pub disconnect: Option<Disconnect>,
    pub contact: Option<Contact>,
    pub limits: SafetyLimits,
}

impl FaultSpec {
    /// Whether any fault is on.
    pub fn any(&self) -> bool {
        self.dropped_frames.is_some()
            || self.late_frames.is_some()
            || self.nan_depth.is_some()
            || self.wrist_drift.is_some()
            || self.wrist_spikes.is_some()
            || self.joint_delay.is_some()
            || self.rejected_goal.is_some()
            || self.dropped_goal.is_some()
            || self.disconnect.is_some()
            || self.contact.is_some()
    }

    /// Checks rates, durations and sizes; the error names the key.
    pub fn validate(&self) -> Result<(), (String, String)> {
        let rate = |key: &str, r: f64| -> Result<(), (String, String)> {
            if (0.0..=1.0).contains(&r) {
                Ok(())
            } else {
                Err((format!("faults.{key}.rate"), "must be in [0, 1]".into()))
            }
        };
        let positive = |key: &str, v: f64| -> Result<(), (String, String)> {
            if v.is_finite() && v > 0.0 {
                Ok(())
            } else {
                Err((format!("faults.{key}"), "must be positive".into()))
            }
        };
        let at_least_zero = |key: &str, v: f64| -> Result<(), (String, String)> {
            if v.is_finite() && v >= 0.0 {
                Ok(())
            } else {
                Err((format!("faults.{key}"), "must be finite and ≥ 0".into()))
            }
        };
        if let Some(f) = &self.dropped_frames {
            rate("dropped_frames", f.rate)?;
            positive("dropped_frames.wait_s", f.wait_s)?;
        }
        if let Some(f) = &self.late_frames {
            rate("late_frames", f.rate)?;
            positive("late_frames.delay_s", f.delay_s)?;
        }
        if let Some(f) = &self.nan_depth {
            rate("nan_depth", f.rate)?;
            if !(f.size > 0.0 && f.size <= 1.0) {
                return Err(("faults.nan_depth.size".into(), "must be in (0, 1]".into()));
            }
        }
        if let Some(f) = &self.wrist_drift {
            at_least_zero("wrist_drift.force_n_per_s", f.force_n_per_s)?;
            at_least_zero("wrist_drift.torque_nm_per_s", f.torque_nm_per_s)?;
        }
        if let Some(f) = &self.wrist_spikes {
            rate("wrist_spikes", f.rate)?;
            positive("wrist_spikes.force_n", f.force_n)?;
        }
        if let Some(f) = &self.joint_delay {
            rate("joint_delay", f.rate)?;
            positive("joint_delay.delay_s", f.delay_s)?;
        }
        if let Some(f) = &self.rejected_goal {
            rate("rejected_goal", f.rate)?;
        }
        if let Some(f) = &self.dropped_goal {
            rate("dropped_goal", f.rate)?;
        }
        if let Some(f) = &self.disconnect {
            at_least_zero("disconnect.at_s", f.at_s)?;
            positive("disconnect.duration_s", f.duration_s)?;
        }
        if let Some(f) = &self.contact {
            rate("contact", f.rate)?;
            positive("contact.force_n", f.force_n)?;
            positive("contact.duration_s", f.duration_s)?;
        }
        let l = &self.limits;
        positive("limits.max_frame_age_s", l.max_frame_age_s)?;
        positive("limits.max_joint_state_age_s", l.max_joint_state_age_s)?;
        positive("limits.contact_reaction_s", l.contact_reaction_s)?;
        Ok(())
    }
}

/// What happens to one capture.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum FrameFault {
    None,
    /// No frame within the wait (s).
    Dropped(f64),
    /// The frame arrives this late (s).
    Late(f64),
    /// A blank rectangle `[x0, y0, x1, y1)` in pixels.
    Blank([usize; 4]),
}

/// What happens to one goal.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum GoalFault {
    None,
    /// The controller refuses it at once.
    Rejected,
    /// The controller accepts it and never acts on it.
    Dropped,
}

/// An unsafe thing the robot did, as the simulator saw it.
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct UnsafeEvent {
    pub time: f64,
    pub what: String,
}

/// The faults that fired and the unsafe events, for scoring.
#[derive(Debug, Clone, Default, PartialEq, serde::Serialize)]
pub struct FaultLog {
    /// Times each kind fired.
    pub fired: std::collections::BTreeMap<String, u32>,
    pub unsafe_events: Vec<UnsafeEvent>,
}

/// A contact pressing on the hand now.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ActiveContact {
    pub onset_us: u64,
    pub until_us: u64,
    /// The force on the hand in `odom` (N).
    pub force: Vector3<f64>,
    /// Whether an arm motion has been commanded too long into it (logged once).
    pub reported: bool,
}

/// The injector's state: its own random stream, counters, the joint history a late reading
/// comes from, and the log.
#[derive(Debug)]
pub struct FaultState {
    pub spec: FaultSpec,
    rng: ChaCha8Rng,
    drift_force: Vector3<f64>,
    drift_torque: Vector3<f64>,
    rejected: u32,
    dropped: u32,
    contacts: u32,
    /// `(time µs, positions, velocities)` of recent steps, oldest first (joint delay only).
    history: VecDeque<(u64, Vec<f64>, Vec<f64>)>,
    pub contact: Option<ActiveContact>,
    pub log: FaultLog,
}

/// Random unit vector.
fn direction(rng: &mut ChaCha8Rng) -> Vector3<f64> {
    loop {
        let v: Vector3<f64> = Vector3::new(
            rng.random_range(-1.0..1.0),
            rng.random_range(-1.0..1.0),
            rng.random_range(-1.0..1.0),
        );
        let n = v.norm();
        if n > 0.1 && n <= 1.0 {
            return v / n;
        }
    }
}

impl FaultState {
    /// The injector of a world with seed `world_seed`.
    pub fn new(spec: FaultSpec, world_seed: u64) -> Self {
        let mut rng = ChaCha8Rng::seed_from_u64(spec.seed.unwrap_or(world_seed ^ 0x6661_756c_7473));
        let drift_force = direction(&mut rng);
        let drift_torque = direction(&mut rng);
        FaultState {
            spec,
            rng,
            drift_force,
            drift_torque,
            rejected: 0,
            dropped: 0,
            contacts: 0,
            history: VecDeque::new(),
            contact: None,
            log: FaultLog::default(),
        }
    }

    fn fired(&mut self, kind: &str) {
        *self.log.fired.entry(kind.to_owned()).or_insert(0) += 1;
    }

    /// Logs an unsafe event.
    pub fn unsafe_event(&mut self, time: f64, what: impl Into<String>) {
        self.log.unsafe_events.push(UnsafeEvent {
            time,
            what: what.into(),
        });
    }

    /// Whether the backend is unreachable at `time` (s).
    pub fn disconnected(&mut self, time: f64) -> bool {
        let Some(d) = &self.spec.disconnect else {
            return false;
        };
        let inside = time >= d.at_s && time < d.at_s + d.duration_s;
        if inside {
            self.fired("disconnect");
        }
        inside
    }

    /// Draws what happens to a capture of a `width × height` image.
    pub fn frame_fault(&mut self, width: usize, height: usize) -> FrameFault {
        if let Some(f) = self.spec.dropped_frames.clone() {
            if self.rng.random_bool(f.rate) {
                self.fired("dropped_frames");
                return FrameFault::Dropped(f.wait_s);
            }
        }
        if let Some(f) = self.spec.late_frames.clone() {
            if self.rng.random_bool(f.rate) {
                self.fired("late_frames");
                return FrameFault::Late(f.delay_s);
            }
        }
        if let Some(f) = self.spec.nan_depth.clone() {
            if self.rng.random_bool(f.rate) {
                self.fired("nan_depth");
                let w = ((width as f64 * f.size).round() as usize).clamp(1, width);
                let h = ((height as f64 * f.size).round() as usize).clamp(1, height);
                let x0 = self.rng.random_range(0..=width - w);
                let y0 = self.rng.random_range(0..=height - h);
                return FrameFault::Blank([x0, y0, x0 + w, y0 + h]);
            }
        }
        FrameFault::None
    }

    /// The bias drift and any spike to add to a wrist reading at `time` (sensor frame).
    pub fn wrist_offset(&mut self, time: f64) -> Wrench {
        let mut w = Wrench::zero();
        if let Some(d) = self.spec.wrist_drift.clone() {
            w.force += self.drift_force * d.force_n_per_s * time;
            w.torque += self.drift_torque * d.torque_nm_per_s * time;
            // Drift never stops: it counts once, on the first reading it is felt in.
            if time > 0.0 && !self.log.fired.contains_key("wrist_drift") {
                self.fired("wrist_drift");
            }
        }
        if let Some(s) = self.spec.wrist_spikes.clone() {
            if self.rng.random_bool(s.rate) {
                self.fired("wrist_spikes");
                w.force += direction(&mut self.rng) * s.force_n;
            }
        }
        w
    }

    /// Draws what happens to a goal (`rejected_goal` first, then `dropped_goal`).
    pub fn goal_fault(&mut self) -> GoalFault {
        if let Some(g) = self.spec.rejected_goal.clone() {
            if self.rejected < g.max && self.rng.random_bool(g.rate) {
                self.rejected += 1;
                self.fired("rejected_goal");
                return GoalFault::Rejected;
            }
        }
        if let Some(g) = self.spec.dropped_goal.clone() {
            if self.dropped < g.max && self.rng.random_bool(g.rate) {
                self.dropped += 1;
                self.fired("dropped_goal");
                return GoalFault::Dropped;
            }
        }
        GoalFault::None
    }

    /// A free arm motion starts at `now_us`, the hand heading along `heading` (`odom`, any
    /// length): draws whether something blocks it.
    pub fn arm_motion_starts(&mut self, now_us: u64, heading: Vector3<f64>) {
        let Some(c) = self.spec.contact.clone() else {
            return;
        };
        // Only a hand under way meets something in its path.
        if heading.norm() < MIN_CONTACT_TRAVEL_M
            || self.contact.is_some()
            || self.contacts >= c.max
            || !self.rng.random_bool(c.rate)
        {
            return;
        }
        self.contacts += 1;
        self.fired("contact");
        let against = if heading.norm() > 1e-9 {
            -heading.normalize()
        } else {
            Vector3::z()
        };
        // It appears a little after the start, when the hand is under way.
        let onset_us = now_us + 200_000;
        self.contact = Some(ActiveContact {
            onset_us,
            until_us: onset_us + (c.duration_s * 1e6).round() as u64,
            force: against * c.force_n,
            reported: false,
        });
    }

    /// The contact pressing on the hand at `now_us`, if any; an ended one is forgotten.
    pub fn contact_at(&mut self, now_us: u64) -> Option<ActiveContact> {
        match self.contact {
            Some(c) if now_us >= c.until_us => {
                self.contact = None;
                None
            }
            Some(c) if now_us >= c.onset_us => Some(c),
            _ => None,
        }
    }

    /// Whether joint states are recorded for late readings.
    pub fn records_joints(&self) -> bool {
        self.spec.joint_delay.is_some()
    }

    /// Records the joints at `time_us` (kept for the delay, no longer).
    pub fn record_joints(&mut self, time_us: u64, q: &[f64], qdot: &[f64]) {
        let Some(d) = &self.spec.joint_delay else {
            return;
        };
        let keep_us = (d.delay_s * 1e6).round() as u64 + 2_000;
        while self
            .history
            .front()
            .is_some_and(|(t, _, _)| t + keep_us < time_us)
        {
            self.history.pop_front();
        }
        self.history.push_back((time_us, q.to_vec(), qdot.to_vec()));
    }

    /// A late joint reading at `time_us`, when one is drawn: `(stamp s, q, qdot)`.
    pub fn late_joints(&mut self, time_us: u64) -> Option<(f64, Vec<f64>, Vec<f64>)> {
        let d = self.spec.joint_delay.clone()?;
        if !self.rng.random_bool(d.rate) {
            return None;
        }
        let want = time_us.saturating_sub((d.delay_s * 1e6).round() as u64);
        let (t, q, qd) = self.history.iter().find(|(t, _, _)| *t >= want)?.clone();
        if t >= time_us {
            return None;
        }
        self.fired("joint_delay");
        Some((t as f64 * 1e-6, q, qd))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn spec(yaml: &str) -> FaultSpec {
        let s: FaultSpec = serde_saphyr::from_str(yaml).unwrap();
        s.validate().unwrap();
        s
    }

    /// The same seed draws the same faults; `fired` counts them.
    fn draws(s: &FaultSpec, n: usize) -> Vec<FrameFault> {
        let mut f = FaultState::new(s.clone(), 7);
        (0..n).map(|_| f.frame_fault(640, 480)).collect()
    }

    #[test]
    fn frame_faults_are_seeded_and_near_their_rates() {
        let s = spec("dropped_frames: { rate: 0.3 }\nlate_frames: { rate: 0.5, delay_s: 1.0 }\nnan_depth: { rate: 1.0, size: 0.25 }");
        let a = draws(&s, 1000);
        assert_eq!(a, draws(&s, 1000));
        let dropped = a
            .iter()
            .filter(|f| matches!(f, FrameFault::Dropped(_)))
            .count();
        let late = a
            .iter()
            .filter(|f| matches!(f, FrameFault::Late(_)))
            .count();
        assert!((250..350).contains(&dropped), "{dropped} dropped");
        // Late is drawn on the frames not dropped, blank on the rest.
        assert!((300..400).contains(&late), "{late} late");
        for f in &a {
            if let FrameFault::Blank([x0, y0, x1, y1]) = f {
                assert!(x1 - x0 == 160 && y1 - y0 == 120 && *x1 <= 640 && *y1 <= 480);
            }
        }
    }

    #[test]
    fn wrist_drift_grows_with_time_and_spikes_are_rare() {
        let s =
            spec("wrist_drift: { force_n_per_s: 0.5 }\nwrist_spikes: { rate: 0.01, force_n: 30 }");
        let mut f = FaultState::new(s.clone(), 3);
        let spikes = (0..10_000)
            .filter(|_| f.wrist_offset(0.0).force.norm() > 10.0)
            .count();
        assert!((50..150).contains(&spikes), "{spikes} spikes");
        let mut f = FaultState::new(spec("wrist_drift: { force_n_per_s: 0.5 }"), 3);
        assert!((f.wrist_offset(10.0).force.norm() - 5.0).abs() < 1e-9);
        assert!(f.wrist_offset(0.0).force.norm() < 1e-12);
    }

    #[test]
    fn goal_faults_stop_at_their_maximum() {
        let mut f = FaultState::new(spec("rejected_goal: { rate: 1.0, max: 2 }"), 1);
        let hits: Vec<GoalFault> = (0..5).map(|_| f.goal_fault()).collect();
        assert_eq!(&hits[..2], &[GoalFault::Rejected; 2]);
        assert!(hits[2..].iter().all(|g| *g == GoalFault::None));
        assert_eq!(f.log.fired["rejected_goal"], 2);
    }

    #[test]
    fn a_disconnect_lasts_its_window() {
        let mut f = FaultState::new(spec("disconnect: { at_s: 2.0, duration_s: 1.0 }"), 1);
        assert!(!f.disconnected(1.99));
        assert!(f.disconnected(2.0) && f.disconnected(2.99));
        assert!(!f.disconnected(3.0));
    }

    #[test]
    fn a_contact_presses_against_the_heading_for_its_duration() {
        let mut f = FaultState::new(
            spec("contact: { rate: 1.0, force_n: 50, duration_s: 1.0 }"),
            1,
        );
        f.arm_motion_starts(0, Vector3::new(2.0, 0.0, 0.0));
        assert!(f.contact_at(100_000).is_none());
        let c = f.contact_at(300_000).unwrap();
        assert!((c.force - Vector3::new(-50.0, 0.0, 0.0)).norm() < 1e-9);
        assert!(f.contact_at(1_200_001).is_none());
        // At most one (the default `max`).
        f.arm_motion_starts(2_000_000, Vector3::x());
        assert!(f.contact.is_none());
        // A hand barely moving meets nothing.
        let mut f = FaultState::new(
            spec("contact: { rate: 1.0, force_n: 50, duration_s: 1.0 }"),
            1,
        );
        f.arm_motion_starts(0, Vector3::new(0.01, 0.0, 0.0));
        assert!(f.contact.is_none());
    }

    #[test]
    fn late_joint_states_come_from_the_history() {
        let mut f = FaultState::new(spec("joint_delay: { rate: 1.0, delay_s: 0.1 }"), 1);
        for t in 0..300u64 {
            f.record_joints(t * 1000, &[t as f64], &[0.0]);
        }
        let (stamp, q, _) = f.late_joints(299_000).unwrap();
        assert!((stamp - 0.199).abs() < 1e-9 && q == [199.0]);
    }

    #[test]
    fn bad_rates_are_refused_with_their_key() {
        let s: FaultSpec =
            serde_saphyr::from_str("late_frames: { rate: 1.5, delay_s: 1 }").unwrap();
        assert_eq!(s.validate().unwrap_err().0, "faults.late_frames.rate");
        assert!(serde_saphyr::from_str::<FaultSpec>("dropped_frame: { rate: 0.1 }").is_err());
    }
}
