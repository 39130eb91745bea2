//! The geometric Jacobian of a chain, in the chain's base frame.
//!
//! Column of joint `i` with axis `zᵢ` through point `pᵢ` (base frame), tip at `p`:
//! revolute `[zᵢ × (p − pᵢ); zᵢ]`, prismatic `[zᵢ; 0]`, so `[v; ω] = J(q) · q̇`.
//! A mimic joint adds `multiplier ·` its column to the column of the variable it follows.

use nalgebra::{Isometry3, Matrix6xX, Vector3};

use super::chain::{joint_motion, KinematicChain};
use super::ModelError;

/// Writes the geometric Jacobian into `jacobian` (6 × dof, linear rows first) and returns the
/// tip pose, in one allocation-free pass.
///
/// Because `zᵢ × (p − pᵢ) = zᵢ × p − zᵢ × pᵢ`, the pass accumulates `−Σ m zᵢ × pᵢ` and
/// `Σ m zᵢ` per column before the tip is known and adds `(Σ m zᵢ) × p` at the end.
pub fn chain_jacobian(
    chain: &KinematicChain,
    q: &[f64],
    jacobian: &mut Matrix6xX<f64>,
) -> Result<Isometry3<f64>, ModelError> {
    if q.len() != chain.dof() || jacobian.ncols() != chain.dof() {
        return Err(ModelError::BadConfiguration(format!(
            "chain has {} variables, got q of {} and a Jacobian of {} columns",
            chain.dof(),
            q.len(),
            jacobian.ncols()
        )));
    }
    Ok(chain_jacobian_unchecked(chain, q, jacobian))
}

/// [`chain_jacobian`] without the size check, for solvers that checked once up front.
pub(crate) fn chain_jacobian_unchecked(
    chain: &KinematicChain,
    q: &[f64],
    jacobian: &mut Matrix6xX<f64>,
) -> Isometry3<f64> {
    jacobian.fill(0.0);
    let mut pose = Isometry3::identity();
    for joint in &chain.joints {
        pose *= joint.origin;
        let z: Vector3<f64> = pose.rotation * joint.axis.into_inner();
        let m = joint.multiplier;
        let mut col = jacobian.column_mut(joint.variable);
        if joint.prismatic {
            col[0] += m * z.x;
            col[1] += m * z.y;
            col[2] += m * z.z;
        } else {
            let zp = z.cross(&pose.translation.vector);
            col[0] -= m * zp.x;
            col[1] -= m * zp.y;
            col[2] -= m * zp.z;
            col[3] += m * z.x;
            col[4] += m * z.y;
            col[5] += m * z.z;
        }
        pose *= joint_motion(joint, q);
    }
    pose *= chain.tip_offset;
    let p = pose.translation.vector;
    for mut col in jacobian.column_iter_mut() {
        let w = Vector3::new(col[3], col[4], col[5]);
        let wp = w.cross(&p);
        col[0] += wp.x;
        col[1] += wp.y;
        col[2] += wp.z;
    }
    pose
}
