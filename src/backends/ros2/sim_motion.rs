//! The simulator node's trajectory controllers: goals of the arm, head, base and gripper
//! `follow_joint_trajectory` actions wait for their start stamp (zero: now), and the goals
//! stamped with the same start are merged into one whole-body motion of the simulator, as
//! the HSR's controllers start split whole-body trajectories together. Dropping a goal's
//! future (cancel, preemption) stops the merged motion.

use std::cell::RefCell;
use std::rc::Rc;

use futures::future::{select, select_all, Either};
use tokio::sync::oneshot;

use crate::backends::sim::SimBackend;
use crate::geometry::wrap_angle;
use crate::robot::interface::{Arm, Camera, Gripper, JointTrajectory, RobotError, TrajectoryPoint};

/// One controller's part of a motion, waiting for its start.
pub struct Part {
    /// Simulated start time (s); 0 starts at once.
    pub start: f64,
    pub names: Vec<String>,
    /// `(time_from_start, positions)` per point.
    pub points: Vec<(f64, Vec<f64>)>,
    pub done: oneshot::Sender<Result<(), RobotError>>,
}

/// The joints the simulator node treats specially.
#[derive(Debug, Clone)]
pub struct JointRoles {
    pub head: Vec<String>,
    pub hand: String,
    /// The base yaw joint, whose targets are unwrapped near the current yaw.
    pub yaw: String,
    pub hand_open: f64,
}

/// Parts waiting for their start time.
#[derive(Clone, Default)]
pub struct MotionQueue {
    waiting: Rc<RefCell<Vec<Part>>>,
}

impl MotionQueue {
    /// Queues a part; the receiver yields its outcome.
    pub fn push(
        &self,
        start: f64,
        names: Vec<String>,
        points: Vec<(f64, Vec<f64>)>,
    ) -> oneshot::Receiver<Result<(), RobotError>> {
        let (done, rx) = oneshot::channel();
        self.waiting.borrow_mut().push(Part {
            start,
            names,
            points,
            done,
        });
        rx
    }

    /// Starts every part due at `now`, merging parts of equal non-zero start stamps.
    pub fn start_due(&self, now: f64, sim: &SimBackend, roles: &JointRoles) {
        let due: Vec<Part> = {
            let mut waiting = self.waiting.borrow_mut();
            let (due, later): (Vec<Part>, Vec<Part>) = waiting
                .drain(..)
                .filter(|p| !p.done.is_closed())
                .partition(|p| p.start <= now + 1e-9);
            *waiting = later;
            due
        };
        let mut groups: Vec<Vec<Part>> = Vec::new();
        for part in due {
            match groups
                .iter_mut()
                .find(|g| part.start > 0.0 && g[0].start == part.start)
            {
                Some(g) => g.push(part),
                None => groups.push(vec![part]),
            }
        }
        for group in groups {
            tokio::task::spawn_local(execute(sim.clone(), roles.clone(), group));
        }
    }
}

/// The parts as one trajectory: their joints side by side; they must share their times.
fn merge(parts: &[Part]) -> Result<JointTrajectory, RobotError> {
    let mut t = JointTrajectory::default();
    let times: Vec<f64> = parts[0].points.iter().map(|p| p.0).collect();
    for part in parts {
        if part.points.len() != times.len()
            || part
                .points
                .iter()
                .zip(&times)
                .any(|(p, t)| (p.0 - t).abs() > 1e-6)
        {
            return Err(RobotError::rejected(
                "trajectory",
                "parts of one motion must share their point times",
            ));
        }
        t.joint_names.extend(part.names.iter().cloned());
    }
    t.points = times
        .iter()
        .enumerate()
        .map(|(i, &time_from_start)| TrajectoryPoint {
            positions: parts
                .iter()
                .flat_map(|p| p.points[i].1.iter().copied())
                .collect(),
            time_from_start,
        })
        .collect();
    Ok(t)
}

/// Runs one merged motion on the simulator.
async fn motion(
    sim: &SimBackend,
    roles: &JointRoles,
    mut t: JointTrajectory,
) -> Result<(), RobotError> {
    if t.joint_names.len() == 1 && t.joint_names[0] == roles.hand {
        let target = t.points.last().map_or(roles.hand_open, |p| p.positions[0]);
        if (target - roles.hand_open).abs() > 0.2 {
            return Err(RobotError::rejected(
                "gripper",
                "the simulated gripper only opens by trajectory; close it with the grasp action",
            ));
        }
        return sim.open().await;
    }
    if !t.joint_names.is_empty() && t.joint_names.iter().all(|n| roles.head.contains(n)) {
        let last = t
            .points
            .last()
            .map(|p| p.positions.clone())
            .unwrap_or_default();
        let value = |name: &str| {
            t.joint_names
                .iter()
                .position(|n| n == name)
                .map(|i| last[i])
        };
        let state = sim.joint_state().await?;
        let current = |name: &str| state.position(name).unwrap_or(0.0);
        let (pan, tilt) = (&roles.head[0], &roles.head[1]);
        return sim
            .point_head(
                value(pan).unwrap_or(current(pan)),
                value(tilt).unwrap_or(current(tilt)),
            )
            .await;
    }
    if let Some(col) = t.joint_names.iter().position(|n| *n == roles.yaw) {
        let state = sim.joint_state().await?;
        let mut previous = state.position(&roles.yaw).unwrap_or(0.0);
        for p in &mut t.points {
            p.positions[col] = previous + wrap_angle(p.positions[col] - previous);
            previous = p.positions[col];
        }
    }
    sim.follow_trajectory(t).await
}

/// Runs a group of parts and reports the outcome to each; a part whose goal went away (its
/// receiver dropped) stops the motion.
async fn execute(sim: SimBackend, roles: JointRoles, mut parts: Vec<Part>) {
    let result = match merge(&parts) {
        Err(e) => Err(e),
        Ok(t) => {
            let run = motion(&sim, &roles, t);
            let closed = select_all(parts.iter_mut().map(|p| Box::pin(p.done.closed())));
            futures::pin_mut!(run);
            match select(run, closed).await {
                Either::Left((r, _)) => r,
                Either::Right(_) => Err(RobotError::rejected(
                    "trajectory",
                    "another part of the motion was cancelled",
                )),
            }
        }
    };
    for part in parts {
        let _ = part.done.send(result.clone());
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn part(names: &[&str], points: Vec<(f64, Vec<f64>)>) -> Part {
        Part {
            start: 1.0,
            names: names.iter().map(|s| s.to_string()).collect(),
            points,
            done: oneshot::channel().0,
        }
    }

    #[test]
    fn parts_merge_side_by_side_and_must_share_times() {
        let arm = part(
            &["a", "b"],
            vec![(0.5, vec![1.0, 2.0]), (1.0, vec![3.0, 4.0])],
        );
        let base = part(&["x"], vec![(0.5, vec![5.0]), (1.0, vec![6.0])]);
        let t = merge(&[arm, base]).unwrap();
        assert_eq!(t.joint_names, vec!["a", "b", "x"]);
        assert_eq!(t.points[1].positions, vec![3.0, 4.0, 6.0]);
        let arm = part(&["a"], vec![(0.5, vec![1.0])]);
        let base = part(&["x"], vec![(0.7, vec![5.0])]);
        assert!(merge(&[arm, base]).is_err());
    }
}
