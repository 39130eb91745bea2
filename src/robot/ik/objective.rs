//! Task errors the IK solver drives to zero. A task maps the tip pose (in the chain's base
//! frame) to a 6-D error `e = [linear; angular]` and an optional projector `P` selecting the
//! directions that matter; the solver minimises `‖P (e − J·dq)‖²`. Implement [`IkObjective`]
//! for new constraints (e.g. Task Space Region bounds).

use nalgebra::{Isometry3, Matrix3, Matrix6, Unit, Vector3, Vector6};

use crate::geometry::pose_error;

/// The error of a task at one tip pose.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Residual {
    /// `[linear (m); angular (rad)]` in the chain's base frame, such that `J · dq ≈ error`
    /// moves the tip towards satisfying the task.
    pub error: Vector6<f64>,
    /// Symmetric projector onto the constrained directions; `None` means all six.
    pub projector: Option<Matrix6<f64>>,
}

impl Residual {
    /// The error with the projector applied: `P · e`.
    pub fn projected_error(&self) -> Vector6<f64> {
        match &self.projector {
            Some(p) => p * self.error,
            None => self.error,
        }
    }
}

/// A task-space error function for the IK solver.
pub trait IkObjective {
    /// The residual of the task when the tip is at `tip` (base frame).
    fn residual(&self, tip: &Isometry3<f64>) -> Residual;

    /// A position (base frame) the tip must reach exactly, if the task has one. The solver
    /// uses it only to skip arm-only attempts that cannot reach; `None` is always safe.
    fn required_position(&self) -> Option<Vector3<f64>> {
        None
    }
}

/// Reach a full 6-D pose: `e = [p* − p; log(R* Rᵀ)]`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PoseTarget {
    pub target: Isometry3<f64>,
}

impl IkObjective for PoseTarget {
    fn residual(&self, tip: &Isometry3<f64>) -> Residual {
        Residual {
            error: pose_error(tip, &self.target),
            projector: None,
        }
    }

    fn required_position(&self) -> Option<Vector3<f64>> {
        Some(self.target.translation.vector)
    }
}

/// Reach a position with any orientation: `e = [p* − p; 0]`, `P = diag(1,1,1,0,0,0)`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PositionTarget {
    pub target: Vector3<f64>,
}

impl IkObjective for PositionTarget {
    fn residual(&self, tip: &Isometry3<f64>) -> Residual {
        let d = self.target - tip.translation.vector;
        let mut p = Matrix6::zeros();
        p.fixed_view_mut::<3, 3>(0, 0)
            .copy_from(&Matrix3::identity());
        Residual {
            error: Vector6::new(d.x, d.y, d.z, 0.0, 0.0, 0.0),
            projector: Some(p),
        }
    }

    fn required_position(&self) -> Option<Vector3<f64>> {
        Some(self.target)
    }
}

/// Reach a pose up to a free rotation about `axis` (given in the tip frame), e.g. a
/// symmetric handle or a round knob: the tip's axis must align with the target's axis,
/// rotation about it is free.
///
/// With `a = R·axis`, `a* = R*·axis`: angular error `θ · (a × a*)/|a × a*|`,
/// `θ = atan2(|a × a*|, a · a*)`; projector `diag(I, I − a* a*ᵀ)`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct FreeAxisTarget {
    pub target: Isometry3<f64>,
    pub axis: Unit<Vector3<f64>>,
}

impl IkObjective for FreeAxisTarget {
    fn residual(&self, tip: &Isometry3<f64>) -> Residual {
        let d = self.target.translation.vector - tip.translation.vector;
        let a = tip.rotation * self.axis.into_inner();
        let a_star = self.target.rotation * self.axis.into_inner();
        let cross = a.cross(&a_star);
        let s = cross.norm();
        let c = a.dot(&a_star);
        let angle = s.atan2(c);
        let w = if s > 1e-12 {
            cross * (angle / s)
        } else if c > 0.0 {
            Vector3::zeros()
        } else {
            // Anti-parallel: rotate by π about any axis perpendicular to a.
            let helper = if a.x.abs() < 0.9 {
                Vector3::x()
            } else {
                Vector3::y()
            };
            a.cross(&helper).normalize() * std::f64::consts::PI
        };
        let mut p = Matrix6::identity();
        p.fixed_view_mut::<3, 3>(3, 3)
            .copy_from(&(Matrix3::identity() - a_star * a_star.transpose()));
        Residual {
            error: Vector6::new(d.x, d.y, d.z, w.x, w.y, w.z),
            projector: Some(p),
        }
    }

    fn required_position(&self) -> Option<Vector3<f64>> {
        Some(self.target.translation.vector)
    }
}
