//! Named coordinate frames in a tree, TF-style: each frame has a parent and its pose in the
//! parent; [`FrameTree::lookup`] composes the path between any two frames.
//!
//! `lookup(frame, reference)` returns `T_reference_frame`, the pose of `frame` in `reference`,
//! so a point `p` in `frame` coordinates is `lookup(frame, reference) * p` in `reference`
//! coordinates. The argument order is that of every frame lookup in the crate
//! ([`FrameLookup::pose_of`](crate::robot::interface::FrameLookup::pose_of), the ROS 2 TF
//! buffer, the simulator): the frame asked about first, the frame it is expressed in second.

use std::collections::HashMap;

use nalgebra::Isometry3;

/// Why a frame operation failed.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum FrameError {
    #[error("unknown frame `{0}`")]
    Unknown(String),
    #[error("frames `{0}` and `{1}` are not connected")]
    NotConnected(String, String),
    #[error("frame `{frame}`: {reason}")]
    Invalid { frame: String, reason: String },
}

#[derive(Debug, Clone)]
struct Entry {
    parent: Option<usize>,
    /// Pose of this frame in its parent (identity for roots).
    pose: Isometry3<f64>,
}

/// A forest of named frames.
#[derive(Debug, Clone, Default)]
pub struct FrameTree {
    names: Vec<String>,
    entries: Vec<Entry>,
    index: HashMap<String, usize>,
}

impl FrameTree {
    /// An empty tree.
    pub fn new() -> Self {
        Self::default()
    }

    /// Adds a root frame (no parent), or keeps it if it exists.
    pub fn add_root(&mut self, name: &str) {
        if !self.index.contains_key(name) {
            self.push(name, None, Isometry3::identity());
        }
    }

    /// Sets `child`'s pose in `parent` (the parent must exist; the child is created if new).
    /// Re-parenting is allowed unless it would make `child` its own ancestor.
    pub fn set(
        &mut self,
        parent: &str,
        child: &str,
        pose: Isometry3<f64>,
    ) -> Result<(), FrameError> {
        if !pose
            .translation
            .vector
            .iter()
            .chain(pose.rotation.coords.iter())
            .all(|v| v.is_finite())
        {
            return Err(FrameError::Invalid {
                frame: child.to_owned(),
                reason: "pose is not finite".into(),
            });
        }
        let p = self.id(parent)?;
        match self.index.get(child).copied() {
            None => {
                self.push(child, Some(p), pose);
            }
            Some(c) => {
                let mut a = Some(p);
                while let Some(x) = a {
                    if x == c {
                        return Err(FrameError::Invalid {
                            frame: child.to_owned(),
                            reason: format!("cannot be a descendant of itself via `{parent}`"),
                        });
                    }
                    a = self.entries[x].parent;
                }
                self.entries[c] = Entry {
                    parent: Some(p),
                    pose,
                };
            }
        }
        Ok(())
    }

    /// True when the frame exists.
    pub fn contains(&self, name: &str) -> bool {
        self.index.contains_key(name)
    }

    /// Names of all frames, in insertion order.
    pub fn frames(&self) -> impl Iterator<Item = &str> {
        self.names.iter().map(String::as_str)
    }

    /// `T_reference_frame`: the pose of `frame` expressed in `reference` (frame first, in the
    /// order of [`FrameLookup::pose_of`](crate::robot::interface::FrameLookup::pose_of)).
    pub fn lookup(&self, frame: &str, reference: &str) -> Result<Isometry3<f64>, FrameError> {
        let (f, r) = (self.id(frame)?, self.id(reference)?);
        let (root_f, in_root_f) = self.to_root(f);
        let (root_r, in_root_r) = self.to_root(r);
        if root_f != root_r {
            return Err(FrameError::NotConnected(
                frame.to_owned(),
                reference.to_owned(),
            ));
        }
        Ok(in_root_r.inverse() * in_root_f)
    }

    fn id(&self, name: &str) -> Result<usize, FrameError> {
        self.index
            .get(name)
            .copied()
            .ok_or_else(|| FrameError::Unknown(name.to_owned()))
    }

    fn push(&mut self, name: &str, parent: Option<usize>, pose: Isometry3<f64>) -> usize {
        let id = self.entries.len();
        self.names.push(name.to_owned());
        self.entries.push(Entry { parent, pose });
        self.index.insert(name.to_owned(), id);
        id
    }

    /// The root of `frame` and the pose of `frame` in it.
    fn to_root(&self, frame: usize) -> (usize, Isometry3<f64>) {
        let mut pose = Isometry3::identity();
        let mut current = frame;
        while let Some(p) = self.entries[current].parent {
            pose = self.entries[current].pose * pose;
            current = p;
        }
        (current, pose)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::geometry::isometry_from_xyz_rpy;
    use nalgebra::Point3;

    #[test]
    fn lookup_composes_paths() {
        let mut tree = FrameTree::new();
        tree.add_root("map");
        let base = isometry_from_xyz_rpy([1.0, 2.0, 0.0], [0.0, 0.0, 0.5]);
        let cam = isometry_from_xyz_rpy([0.1, 0.0, 1.2], [0.3, -0.2, 0.0]);
        let door = isometry_from_xyz_rpy([3.0, 0.0, 0.0], [0.0, 0.0, 1.0]);
        tree.set("map", "base", base).unwrap();
        tree.set("base", "camera", cam).unwrap();
        tree.set("map", "door", door).unwrap();
        let t = tree.lookup("door", "camera").unwrap();
        let expected = (base * cam).inverse() * door;
        assert!((t.to_homogeneous() - expected.to_homogeneous()).abs().max() < 1e-12);
        let p = Point3::new(0.1, 0.2, 0.3);
        let via_map = (base * cam).inverse() * (door * p);
        assert!((t * p - via_map).norm() < 1e-12);
        assert!(
            (tree.lookup("base", "base").unwrap().to_homogeneous()
                - Isometry3::identity().to_homogeneous())
            .abs()
            .max()
                < 1e-15
        );
    }

    #[test]
    fn errors_are_typed() {
        let mut tree = FrameTree::new();
        tree.add_root("a");
        tree.add_root("b");
        tree.set("a", "c", Isometry3::identity()).unwrap();
        assert!(matches!(
            tree.lookup("zz", "a"),
            Err(FrameError::Unknown(_))
        ));
        assert!(matches!(
            tree.lookup("b", "c"),
            Err(FrameError::NotConnected(..))
        ));
        assert!(matches!(
            tree.set("nope", "d", Isometry3::identity()),
            Err(FrameError::Unknown(_))
        ));
        assert!(matches!(
            tree.set("c", "a", Isometry3::identity()),
            Err(FrameError::Invalid { .. })
        ));
        let nan = Isometry3::translation(f64::NAN, 0.0, 0.0);
        assert!(matches!(
            tree.set("a", "e", nan),
            Err(FrameError::Invalid { .. })
        ));
    }
}
