//! Shortcut smoothing of a joint-space path under the same rules as the planner's extensions:
//! pick two waypoints `i < j` at random, extend from `path[i]` toward `path[j]` (projected onto
//! the path constraint, checked for limits, continuity and validity, see
//! [`super::constrained_extend`]), and splice the new segment in when it reaches `path[j]` and
//! is shorter in joint space than `path[i..=j]`.

use rand::Rng;

use super::constrained_extend::{joint_distance, ExtendParams, Extender, Extension};
use super::error::ManipulationError;
use super::projection::Projector;
use super::tsr::Tsr;

/// The joint-space length `Σ ‖qₖ₊₁ − qₖ‖` of a path.
pub fn path_length(path: &[Vec<f64>]) -> f64 {
    path.windows(2).map(|w| joint_distance(&w[0], &w[1])).sum()
}

/// Shortcuts `path` in place over `iterations` random attempts; the endpoints never move.
#[allow(clippy::too_many_arguments)]
pub(crate) fn shortcut<R: Rng + ?Sized>(
    path: &mut Vec<Vec<f64>>,
    projector: &mut Projector,
    constraint: Option<&Tsr>,
    params: &ExtendParams,
    extender: &mut Extender,
    iterations: usize,
    is_free: &mut dyn FnMut(&[f64]) -> bool,
    rng: &mut R,
) -> Result<(), ManipulationError> {
    let mut segment: Vec<Vec<f64>> = Vec::new();
    for _ in 0..iterations {
        if path.len() < 3 {
            break;
        }
        let i = rng.random_range(0..path.len() - 2);
        let j = rng.random_range(i + 2..path.len());
        segment.clear();
        let outcome = extender.extend(
            projector,
            constraint,
            params,
            &path[i],
            &path[j],
            is_free,
            &mut |q| segment.push(q.to_vec()),
        )?;
        if outcome != Extension::Reached {
            continue;
        }
        // The last step lies within the reach tolerance of path[j], which stays exact.
        segment.pop();
        let old = path_length(&path[i..=j]);
        let mut new = 0.0;
        let mut previous = &path[i];
        for q in segment.iter().chain(std::iter::once(&path[j])) {
            new += joint_distance(previous, q);
            previous = q;
        }
        if new < old - 1e-9 {
            path.splice(i + 1..j, segment.drain(..));
        }
    }
    Ok(())
}
