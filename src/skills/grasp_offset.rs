//! A re-grasp after a slip lands elsewhere on the handle (another point of a bar, another
//! depth on a lever), and the door may have moved while it was let go (a closer swings it
//! back). The handle trajectory keeps following the point of the first grasp: later
//! observations are moved back by the offset between the two grasp points, turned with the
//! door since the re-grasp, so the learner sees one point on one circle or line instead of
//! two paths with a jump between them, and the opening is where the door now is.
//!
//! How the offset turns depends on the model, so the raw observations are kept
//! ([`RawTrajectory`]) and the whole trajectory is followed again with each new model:
//! points corrected with an early, wrong hypothesis would otherwise bend every later fit.

use nalgebra::{Rotation3, Unit, UnitQuaternion, Vector3};

use crate::learning::models::unwrap_angle;
use crate::learning::ArticulationModel;

/// The offset of a re-grasp from the followed handle point.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct GraspOffset {
    /// The raw handle position right after the re-grasp (odom).
    pub regrasped: Vector3<f64>,
    /// The re-grasp's point minus the followed point, at the re-grasp (odom).
    pub offset: Vector3<f64>,
}

impl GraspOffset {
    /// The offset of a re-grasp at `regrasped` from the followed point, last seen at
    /// `followed` before the hand let go. A handle is grasped again across the door's motion
    /// (along a bar, at another height), not along it, so both grasp points share the
    /// door's configuration along `model`: the followed point is first carried along the
    /// model to the re-grasp's configuration, which is where a door that moved while it was
    /// let go now stands. Without a model the door is taken to have stayed.
    pub fn between(
        followed: &Vector3<f64>,
        regrasped: &Vector3<f64>,
        model: Option<&ArticulationModel>,
    ) -> Self {
        let followed_now = match model {
            Some(m @ ArticulationModel::Revolute { center, axis, .. }) => {
                let from = m.configuration(followed);
                let to = unwrap_angle(m.configuration(regrasped), from);
                match Unit::try_new(*axis, 1e-9) {
                    Some(axis) => {
                        center + Rotation3::from_axis_angle(&axis, to - from) * (followed - center)
                    }
                    None => *followed,
                }
            }
            Some(ArticulationModel::Prismatic { direction, .. }) => {
                followed + direction * (regrasped - followed).dot(direction)
            }
            _ => *followed,
        };
        GraspOffset {
            regrasped: *regrasped,
            offset: regrasped - followed_now,
        }
    }

    /// Where the followed point is when the re-grasp's point is observed at `p`: the
    /// offset turns about a revolute hypothesis' axis by the angle the door swept since the
    /// re-grasp; along a line or without a model it stays as it was.
    pub fn followed_point(
        &self,
        p: &Vector3<f64>,
        model: Option<&ArticulationModel>,
    ) -> Vector3<f64> {
        let offset = match model {
            Some(m @ ArticulationModel::Revolute { axis, .. }) => {
                let start = m.configuration(&self.regrasped);
                let swept = unwrap_angle(m.configuration(p), start) - start;
                match Unit::try_new(*axis, 1e-9) {
                    Some(axis) => Rotation3::from_axis_angle(&axis, swept) * self.offset,
                    None => self.offset,
                }
            }
            _ => self.offset,
        };
        p - offset
    }
}

/// The raw handle positions behind a trajectory, and where each re-grasp began.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct RawTrajectory {
    /// Raw hand positions (odom), one per trajectory point.
    pub points: Vec<Vector3<f64>>,
    /// Per re-grasp: the index of its first point in `points`, and the raw hand position
    /// right after it (where the offset is measured).
    pub regrasps: Vec<(usize, Vector3<f64>)>,
    /// The grasp whose observations come last.
    pub grasp: u32,
    /// The trajectory last written from these points: another one on the port means the
    /// tree started a new trajectory.
    pub written: Vec<[f64; 3]>,
    /// The handle's measured orientation at each of `points`, where a step measured it
    /// (not at the grasp and unlatching points).
    pub orientations: Vec<Option<UnitQuaternion<f64>>>,
}

impl RawTrajectory {
    /// A trajectory that starts with `points`, all of grasp `grasp`.
    pub fn starting(points: Vec<Vector3<f64>>, grasp: u32) -> Self {
        let n = points.len();
        RawTrajectory {
            points,
            regrasps: Vec::new(),
            grasp,
            written: Vec::new(),
            orientations: vec![None; n],
        }
    }

    /// Appends one step's raw observations taken under grasp `grasp`. Its first one is
    /// where the last step left the hand: skipped, unless the trajectory is empty. After a
    /// re-grasp it is where the new grasp holds the handle, the offset's measure.
    pub fn extend(&mut self, grasp: u32, step: &[Vector3<f64>]) {
        self.extend_poses(grasp, step, &[]);
    }

    /// As [`Self::extend`], with the handle's orientation at each point of the step
    /// (`orientations` empty, or as long as `step`).
    pub fn extend_poses(
        &mut self,
        grasp: u32,
        step: &[Vector3<f64>],
        orientations: &[UnitQuaternion<f64>],
    ) {
        let Some(first) = step.first() else {
            return;
        };
        let orientation = |i: usize| orientations.get(i).copied();
        let skip = if self.points.is_empty() {
            0
        } else {
            if grasp != self.grasp {
                self.regrasps.push((self.points.len(), *first));
            }
            1
        };
        self.points.extend_from_slice(&step[skip..]);
        self.orientations
            .extend((skip..step.len()).map(orientation));
        self.grasp = grasp;
    }

    /// The observations that carry the handle's orientation, as (index in `points`,
    /// orientation), when one grasp holds throughout: a re-grasp holds the handle turned
    /// another way, so its orientations are not comparable with the first grasp's.
    pub fn poses(&self) -> Option<Vec<(usize, UnitQuaternion<f64>)>> {
        if !self.regrasps.is_empty() {
            return None;
        }
        Some(
            self.orientations
                .iter()
                .enumerate()
                .filter_map(|(i, o)| o.map(|o| (i, o)))
                .collect(),
        )
    }

    /// The trajectory of the first grasp's point, offsets turned along `model`.
    pub fn followed(&self, model: Option<&ArticulationModel>) -> Vec<Vector3<f64>> {
        let mut followed: Vec<Vector3<f64>> = Vec::with_capacity(self.points.len());
        let mut offset: Option<GraspOffset> = None;
        let mut regrasps = self.regrasps.iter().peekable();
        for (i, p) in self.points.iter().enumerate() {
            while let Some((_, at)) = regrasps.next_if(|(start, _)| *start == i) {
                offset = followed
                    .last()
                    .map(|last| GraspOffset::between(last, at, model));
            }
            followed.push(match &offset {
                Some(o) => o.followed_point(p, model),
                None => *p,
            });
        }
        followed
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A door hinged on the z axis through the origin.
    fn hinged_at_origin(radius: f64) -> ArticulationModel {
        ArticulationModel::Revolute {
            center: Vector3::zeros(),
            axis: Vector3::z(),
            radius,
            reference: Vector3::x(),
        }
    }

    /// The point `r` from the hinge at height `z`, the door open by `a` rad.
    fn at(r: f64, z: f64, a: f64) -> Vector3<f64> {
        Vector3::new(r * a.cos(), r * a.sin(), z)
    }

    #[test]
    fn a_raw_trajectory_is_followed_again_with_each_model() {
        let door = hinged_at_origin(0.6);
        let mut raw = RawTrajectory::starting(vec![at(0.6, 0.0, 0.0), at(0.6, 0.0, 0.1)], 1);
        raw.extend(1, &[at(0.6, 0.0, 0.1), at(0.6, 0.0, 0.2)]);
        // The hand slips at 0.2 rad and grasps 0.1 m nearer the hinge.
        raw.extend(
            2,
            &[at(0.5, 0.0, 0.2), at(0.5, 0.0, 0.6), at(0.5, 0.0, 1.0)],
        );
        assert_eq!(raw.points.len(), 5);
        assert_eq!(raw.regrasps, vec![(3, at(0.5, 0.0, 0.2))]);
        let along_door = raw.followed(Some(&door));
        for (p, a) in along_door.iter().zip([0.0, 0.1, 0.2, 0.6, 1.0]) {
            assert!((p - at(0.6, 0.0, a)).norm() < 1e-12, "at {a} rad");
        }
        // Without a model the offset stays as it was at the re-grasp: off the circle.
        let unturned = raw.followed(None);
        assert!((unturned[4] - at(0.6, 0.0, 1.0)).norm() > 0.05);
        assert_eq!(unturned[..3], along_door[..3]);
    }

    #[test]
    fn a_regrasp_on_a_swinging_door_follows_the_first_grasp_point() {
        // Hinge on the z axis at the origin; first grasp 0.6 m out, re-grasp 0.5 m out and
        // 3 cm higher (another point of a bar), both at 0.4 rad when the hand re-grasps.
        let door = hinged_at_origin(0.6);
        let g = GraspOffset::between(&at(0.6, 0.0, 0.4), &at(0.5, 0.03, 0.4), Some(&door));
        for a in [0.4, 0.7, 1.2] {
            let followed = g.followed_point(&at(0.5, 0.03, a), Some(&door));
            assert!((followed - at(0.6, 0.0, a)).norm() < 1e-12, "at {a} rad");
        }
    }

    #[test]
    fn a_door_that_swung_back_while_let_go_is_followed_from_where_it_now_is() {
        // A closer swings the door from 0.8 back to 0.3 rad between the slip and the
        // re-grasp, which lands 0.1 m nearer the hinge.
        let door = hinged_at_origin(0.6);
        let mut raw = RawTrajectory::starting(vec![at(0.6, 0.0, 0.0), at(0.6, 0.0, 0.8)], 1);
        raw.extend(
            2,
            &[at(0.5, 0.0, 0.3), at(0.5, 0.0, 0.6), at(0.5, 0.0, 1.0)],
        );
        // The re-grasp's own first observation marks where it began; the steps go on from it.
        let followed = raw.followed(Some(&door));
        assert_eq!(followed.len(), 4);
        for (p, a) in followed.iter().zip([0.0, 0.8, 0.6, 1.0]) {
            assert!((p - at(0.6, 0.0, a)).norm() < 1e-12, "at {a} rad: {p:?}");
        }
        // A drawer pushed back 5 cm while let go, re-grasped 2 cm to the side.
        let drawer = ArticulationModel::Prismatic {
            origin: Vector3::zeros(),
            direction: Vector3::x(),
        };
        let mut raw = RawTrajectory::starting(vec![Vector3::zeros(), Vector3::x() * 0.2], 1);
        raw.extend(
            2,
            &[Vector3::new(0.15, 0.02, 0.0), Vector3::new(0.3, 0.02, 0.0)],
        );
        let followed = raw.followed(Some(&drawer));
        assert_eq!(followed.len(), 3);
        assert!((followed[2] - Vector3::new(0.3, 0.0, 0.0)).norm() < 1e-12);
    }

    #[test]
    fn along_a_line_the_offset_stays() {
        let g = GraspOffset::between(
            &Vector3::new(0.2, 0.0, 0.0),
            &Vector3::new(0.2, 0.05, 0.0),
            None,
        );
        let p = g.followed_point(&Vector3::new(0.3, 0.05, 0.0), None);
        assert!((p - Vector3::new(0.3, 0.0, 0.0)).norm() < 1e-12);
    }
}
