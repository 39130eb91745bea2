//! Nonlinear least-squares refinement of a hypothesis on its (soft) inliers:
//! minimises `Σᵢ zᵢ eᵢ²` with the EM inlier weights `zᵢ`, which is the M-step for
//! θ of the Gaussian/uniform mixture.

use nalgebra::{Matrix3, Matrix6, Vector3, Vector6};

use super::models::{any_perpendicular, ArticulationModel};

/// Weighted mean `Σ zᵢ dᵢ / Σ zᵢ`; `None` when the weights sum to zero.
fn weighted_mean(points: &[Vector3<f64>], weights: &[f64]) -> Option<(Vector3<f64>, f64)> {
    let mut sum = Vector3::zeros();
    let mut total = 0.0;
    for (p, &w) in points.iter().zip(weights) {
        sum += p * w;
        total += w;
    }
    (total > 1e-12).then(|| (sum / total, total))
}

/// Rigid: the weighted mean minimises `Σ zᵢ |dᵢ − x|²`.
pub fn refine_rigid(points: &[Vector3<f64>], weights: &[f64]) -> Option<ArticulationModel> {
    weighted_mean(points, weights).map(|(position, _)| ArticulationModel::Rigid { position })
}

/// Prismatic: the weighted total-least-squares line, in closed form — through the
/// weighted mean, along the principal eigenvector of the weighted scatter
/// `Σ zᵢ (dᵢ − ā)(dᵢ − ā)ᵀ`. The direction keeps the sign of `previous`.
pub fn refine_prismatic(
    points: &[Vector3<f64>],
    weights: &[f64],
    previous: &Vector3<f64>,
) -> Option<ArticulationModel> {
    let (mean, _) = weighted_mean(points, weights)?;
    let mut scatter = Matrix3::zeros();
    for (p, &w) in points.iter().zip(weights) {
        let v = p - mean;
        scatter += v * v.transpose() * w;
    }
    let eig = scatter.symmetric_eigen();
    let (imax, _) = eig
        .eigenvalues
        .iter()
        .enumerate()
        .fold(
            (0, f64::MIN),
            |best, (i, &l)| if l > best.1 { (i, l) } else { best },
        );
    let mut direction: Vector3<f64> = eig.eigenvectors.column(imax).into_owned();
    if direction.norm().is_nan() || direction.norm() <= 0.5 {
        return None;
    }
    direction.normalize_mut();
    if direction.dot(previous) < 0.0 {
        direction = -direction;
    }
    Some(ArticulationModel::Prismatic {
        origin: mean,
        direction,
    })
}

/// Weighted cost `Σ zᵢ eᵢ²` of a circle.
fn circle_cost(
    points: &[Vector3<f64>],
    weights: &[f64],
    c: &Vector3<f64>,
    n: &Vector3<f64>,
    r: f64,
) -> f64 {
    points
        .iter()
        .zip(weights)
        .map(|(p, &w)| {
            let v = p - c;
            let h = v.dot(n);
            let rho = (v - n * h).norm();
            w * (h * h + (rho - r) * (rho - r))
        })
        .sum()
}

/// Revolute: Levenberg–Marquardt on the circle's geometric residuals.
///
/// Each observation gives two residuals, the height `h = v·n` above the plane and
/// the radial error `ρ − r` (`v = d − c`, `ρ = |v − h n|`, `ŵ = (v − h n)/ρ`).
/// Unknowns: `δc ∈ ℝ³`, a tangent step `(α, β)` of `n` along `u₁, u₂ ⊥ n`, `δr`:
/// `∂h = (−n, v·u₁, v·u₂, 0)`, `∂(ρ − r) = (−ŵ, −h ŵ·u₁, −h ŵ·u₂, −1)`.
/// Fixed-size 6×6 normal equations, no allocation.
pub fn refine_revolute(
    points: &[Vector3<f64>],
    weights: &[f64],
    initial: &ArticulationModel,
    iterations: usize,
    max_radius: f64,
) -> Option<ArticulationModel> {
    let ArticulationModel::Revolute {
        center,
        axis,
        radius,
        reference,
    } = *initial
    else {
        return None;
    };
    let (mut c, mut n, mut r) = (center, axis, radius);
    let mut cost = circle_cost(points, weights, &c, &n, r);
    let mut lambda = 1e-3;
    for _ in 0..iterations {
        let u1 = any_perpendicular(&n);
        let u2 = n.cross(&u1);
        let mut jtj = Matrix6::<f64>::zeros();
        let mut jtr = Vector6::<f64>::zeros();
        for (p, &w) in points.iter().zip(weights) {
            if w < 1e-9 {
                continue;
            }
            let v = p - c;
            let h = v.dot(&n);
            let in_plane = v - n * h;
            let rho = in_plane.norm();
            let jh = Vector6::new(-n.x, -n.y, -n.z, v.dot(&u1), v.dot(&u2), 0.0);
            jtj += jh * jh.transpose() * w;
            jtr += jh * (h * w);
            if rho > 1e-12 {
                let wh = in_plane / rho;
                let jr = Vector6::new(
                    -wh.x,
                    -wh.y,
                    -wh.z,
                    -h * wh.dot(&u1),
                    -h * wh.dot(&u2),
                    -1.0,
                );
                jtj += jr * jr.transpose() * w;
                jtr += jr * ((rho - r) * w);
            }
        }
        let mut improved = false;
        for _ in 0..6 {
            let mut damped = jtj;
            for i in 0..6 {
                damped[(i, i)] += lambda * jtj[(i, i)] + 1e-12;
            }
            let Some(chol) = damped.cholesky() else {
                lambda *= 10.0;
                continue;
            };
            let step = chol.solve(&(-jtr));
            let c_new = c + Vector3::new(step[0], step[1], step[2]);
            let n_new = (n + u1 * step[3] + u2 * step[4]).normalize();
            // Projected onto the feasible radii (0, max_radius].
            let r_new = (r + step[5]).clamp(1e-6, max_radius);
            let cost_new = circle_cost(points, weights, &c_new, &n_new, r_new);
            if cost_new.is_finite() && cost_new < cost {
                // Converged: a step under 10 nm or a relative gain under 1e-10.
                let small = step.norm() < 1e-8 || cost - cost_new < 1e-10 * cost;
                c = c_new;
                n = n_new;
                r = r_new;
                cost = cost_new;
                lambda = (lambda / 3.0).max(1e-9);
                improved = !small;
                break;
            }
            lambda *= 4.0;
        }
        if !improved {
            break;
        }
    }
    let reference = {
        let projected = reference - n * reference.dot(&n);
        if projected.norm() > 1e-6 {
            projected.normalize()
        } else {
            any_perpendicular(&n)
        }
    };
    let model = ArticulationModel::Revolute {
        center: c,
        axis: n,
        radius: r,
        reference,
    };
    model.is_finite().then_some(model)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn lm_converges_from_a_perturbed_circle() {
        let truth = ArticulationModel::Revolute {
            center: Vector3::new(0.2, -0.4, 0.8),
            axis: Vector3::z(),
            radius: 0.45,
            reference: Vector3::x(),
        };
        let points: Vec<_> = (0..40).map(|i| truth.point_at(i as f64 * 0.04)).collect();
        let weights = vec![1.0; points.len()];
        let start = ArticulationModel::Revolute {
            center: Vector3::new(0.23, -0.38, 0.81),
            axis: Vector3::new(0.05, -0.03, 1.0).normalize(),
            radius: 0.5,
            reference: Vector3::x(),
        };
        let fit = refine_revolute(&points, &weights, &start, 30, 20.0).expect("fit");
        let ArticulationModel::Revolute { center, radius, .. } = fit else {
            panic!()
        };
        assert!((radius - 0.45).abs() < 1e-6, "radius {radius}");
        assert!((center - Vector3::new(0.2, -0.4, 0.8)).norm() < 1e-6);
    }

    #[test]
    fn weighted_line_ignores_zero_weight_points() {
        let mut points: Vec<_> = (0..10)
            .map(|i| Vector3::new(i as f64 * 0.1, 0.0, 0.0))
            .collect();
        points.push(Vector3::new(0.5, 1.0, 0.0));
        let mut weights = vec![1.0; 10];
        weights.push(0.0);
        let fit = refine_prismatic(&points, &weights, &Vector3::x()).expect("line");
        let ArticulationModel::Prismatic { direction, .. } = fit else {
            panic!()
        };
        assert!(direction.dot(&Vector3::x()) > 1.0 - 1e-12);
    }
}
