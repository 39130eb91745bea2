//! A TF buffer of the latest transform of each child frame (from `/tf` and `/tf_static`),
//! answering `T_reference_frame` by chaining up to the common root. Latest-only: the robot
//! interface asks for frames at the current state.

use std::collections::HashMap;
use std::sync::Mutex;
use std::time::Instant;

use nalgebra::Isometry3;

use super::msg::geometry::TransformStamped;
use crate::robot::interface::RobotError;

#[derive(Debug, Clone)]
struct Edge {
    parent: String,
    /// `T_parent_child`.
    transform: Isometry3<f64>,
    at: Instant,
    is_static: bool,
}

/// The latest transform per child frame.
#[derive(Debug, Default)]
pub struct TfBuffer {
    edges: Mutex<HashMap<String, Edge>>,
}

/// Frames deeper than this are a loop in the tree.
const MAX_DEPTH: usize = 64;

impl TfBuffer {
    pub fn new() -> Self {
        Self::default()
    }

    /// Stores transforms (non-finite ones are dropped).
    pub fn insert(&self, transforms: &[TransformStamped], is_static: bool) {
        let now = Instant::now();
        let mut edges = self.edges.lock().unwrap_or_else(|e| e.into_inner());
        for t in transforms {
            let Ok(transform) = Isometry3::try_from(&t.transform) else {
                continue;
            };
            let child = t.child_frame_id.trim_start_matches('/').to_owned();
            let parent = t.header.frame_id.trim_start_matches('/').to_owned();
            if child.is_empty() || child == parent {
                continue;
            }
            edges.insert(
                child,
                Edge {
                    parent,
                    transform,
                    at: now,
                    is_static,
                },
            );
        }
    }

    /// The names of `frame` and its ancestors, nearest first.
    fn ancestors(edges: &HashMap<String, Edge>, frame: &str) -> Result<Vec<String>, RobotError> {
        let mut names = vec![frame.to_owned()];
        while let Some(edge) = edges.get(names.last().map(String::as_str).unwrap_or_default()) {
            if names.len() > MAX_DEPTH {
                return Err(RobotError::Backend(format!("tf: loop above `{frame}`")));
            }
            names.push(edge.parent.clone());
        }
        Ok(names)
    }

    /// `T_ancestor_frame` along the chain up to `ancestor`; a dynamic edge older than
    /// `max_age` s is stale.
    fn up_to(
        edges: &HashMap<String, Edge>,
        frame: &str,
        ancestor: &str,
        max_age: f64,
    ) -> Result<Isometry3<f64>, RobotError> {
        let mut pose = Isometry3::identity();
        let mut current = frame.to_owned();
        while current != ancestor {
            let Some(edge) = edges.get(&current) else {
                return Err(RobotError::UnknownFrame(current));
            };
            let age = edge.at.elapsed().as_secs_f64();
            if !edge.is_static && age > max_age {
                return Err(RobotError::SensorUnavailable {
                    sensor: "tf".into(),
                    reason: format!(
                        "{} -> {current} is stale ({age:.2} s old, max age {max_age} s)",
                        edge.parent
                    ),
                });
            }
            pose = edge.transform * pose;
            current = edge.parent.clone();
        }
        Ok(pose)
    }

    /// `T_reference_frame`, the pose of `frame` in `reference`, chained through their
    /// nearest common ancestor (only the edges on that path must be fresh). Frame first, in
    /// the order of [`FrameLookup::pose_of`](crate::robot::interface::FrameLookup::pose_of).
    pub fn lookup(
        &self,
        frame: &str,
        reference: &str,
        max_age: f64,
    ) -> Result<Isometry3<f64>, RobotError> {
        let (frame, reference) = (
            frame.trim_start_matches('/'),
            reference.trim_start_matches('/'),
        );
        if frame == reference {
            return Ok(Isometry3::identity());
        }
        let edges = self.edges.lock().unwrap_or_else(|e| e.into_inner());
        let known = |f: &str| edges.contains_key(f) || edges.values().any(|e| e.parent == f);
        for f in [frame, reference] {
            if !known(f) {
                return Err(RobotError::UnknownFrame(f.to_owned()));
            }
        }
        let above_frame = Self::ancestors(&edges, frame)?;
        let above_reference = Self::ancestors(&edges, reference)?;
        let common = above_frame
            .iter()
            .find(|a| above_reference.contains(a))
            .ok_or_else(|| {
                RobotError::UnknownFrame(format!("{frame} and {reference} are not connected"))
            })?;
        let t_cf = Self::up_to(&edges, frame, common, max_age)?;
        let t_cr = Self::up_to(&edges, reference, common, max_age)?;
        Ok(t_cr.inverse() * t_cf)
    }
}

#[cfg(test)]
mod tests {
    use super::super::msg::geometry::Transform;
    use super::super::msg::std_msgs::Header;
    use super::*;
    use nalgebra::Vector3;

    fn edge(parent: &str, child: &str, iso: Isometry3<f64>) -> TransformStamped {
        TransformStamped {
            header: Header::new(0.0, parent),
            child_frame_id: child.into(),
            transform: Transform::from(&iso),
        }
    }

    #[test]
    fn chains_through_the_common_root() {
        let tf = TfBuffer::new();
        let a = Isometry3::new(Vector3::new(1.0, 0.0, 0.0), Vector3::new(0.0, 0.0, 0.5));
        let b = Isometry3::new(Vector3::new(0.0, 2.0, 0.0), Vector3::new(0.3, 0.0, 0.0));
        let c = Isometry3::new(Vector3::new(0.0, 0.0, 3.0), Vector3::zeros());
        tf.insert(&[edge("odom", "base", a), edge("base", "hand", b)], false);
        tf.insert(&[edge("base", "camera", c)], true);
        let hand_in_odom = tf.lookup("hand", "odom", 1.0).unwrap();
        assert!((hand_in_odom.to_homogeneous() - (a * b).to_homogeneous()).norm() < 1e-12);
        let hand_in_camera = tf.lookup("hand", "camera", 1.0).unwrap();
        let expected = c.inverse() * b;
        assert!((hand_in_camera.to_homogeneous() - expected.to_homogeneous()).norm() < 1e-12);
        assert!(matches!(
            tf.lookup("nowhere", "odom", 1.0),
            Err(RobotError::UnknownFrame(_))
        ));
        tf.insert(&[edge("map", "island", c)], false);
        assert!(tf.lookup("island", "odom", 1.0).is_err());
        std::thread::sleep(std::time::Duration::from_millis(20));
        assert!(matches!(
            tf.lookup("hand", "odom", 0.01),
            Err(RobotError::SensorUnavailable { .. })
        ));
        assert!(
            tf.lookup("camera", "base", 0.01).is_ok(),
            "static edges never go stale"
        );
    }
}
