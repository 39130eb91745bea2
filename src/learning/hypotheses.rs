//! Hypotheses from minimal samples, MLESAC's proposal step: a point, the line
//! through two points, the circle through three.

use nalgebra::Vector3;

use super::models::{any_perpendicular, ArticulationModel};

/// Rigid hypothesis: the sampled point itself.
pub fn rigid_from(p: &Vector3<f64>) -> ArticulationModel {
    ArticulationModel::Rigid { position: *p }
}

/// Prismatic hypothesis through `a` then `b` (`b` observed later, so `q` grows
/// with time). `None` when the points coincide.
pub fn line_through(a: &Vector3<f64>, b: &Vector3<f64>) -> Option<ArticulationModel> {
    let d = b - a;
    let len = d.norm();
    if len.is_nan() || len <= 1e-9 {
        return None;
    }
    Some(ArticulationModel::Prismatic {
        origin: *a,
        direction: d / len,
    })
}

/// Revolute hypothesis: the circle through `a`, `b`, `c` (in time order, so the
/// motion is a positive rotation about the axis). With `u = b − a`, `v = c − a`,
/// `w = u × v`, the centre is `a + ((|u|² v − |v|² u) × w) / (2 |w|²)`.
/// `None` when the points are (nearly) collinear or the radius exceeds `max_radius`.
pub fn circle_through(
    a: &Vector3<f64>,
    b: &Vector3<f64>,
    c: &Vector3<f64>,
    max_radius: f64,
) -> Option<ArticulationModel> {
    let u = b - a;
    let v = c - a;
    let w = u.cross(&v);
    let w2 = w.norm_squared();
    let scale = u.norm_squared() * v.norm_squared();
    if w2.is_nan() || scale.is_nan() || w2 <= 1e-12 * scale || scale <= 0.0 {
        return None;
    }
    let offset = (v * u.norm_squared() - u * v.norm_squared()).cross(&w) / (2.0 * w2);
    let radius = offset.norm();
    if !(radius.is_finite() && radius <= max_radius && radius > 0.0) {
        return None;
    }
    let axis = w / w2.sqrt();
    let reference = -offset / radius;
    let reference = if reference.iter().all(|x| x.is_finite()) {
        reference
    } else {
        any_perpendicular(&axis)
    };
    Some(ArticulationModel::Revolute {
        center: a + offset,
        axis,
        radius,
        reference,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn circle_through_three_points_contains_them() {
        let model = ArticulationModel::Revolute {
            center: Vector3::new(0.3, 0.2, 0.7),
            axis: Vector3::new(0.1, 0.2, 1.0).normalize(),
            radius: 0.6,
            reference: any_perpendicular(&Vector3::new(0.1, 0.2, 1.0).normalize()),
        };
        let (a, b, c) = (
            model.point_at(0.1),
            model.point_at(0.5),
            model.point_at(1.2),
        );
        let fit = circle_through(&a, &b, &c, 20.0).expect("circle");
        let ArticulationModel::Revolute {
            center,
            axis,
            radius,
            ..
        } = fit
        else {
            panic!("not revolute")
        };
        assert!((radius - 0.6).abs() < 1e-9);
        assert!((center - Vector3::new(0.3, 0.2, 0.7)).norm() < 1e-9);
        assert!(axis.dot(&Vector3::new(0.1, 0.2, 1.0).normalize()) > 1.0 - 1e-9);
        for p in [a, b, c] {
            assert!(fit.residual(&p) < 1e-9);
        }
    }

    #[test]
    fn collinear_points_give_no_circle() {
        let a = Vector3::zeros();
        assert!(circle_through(&a, &Vector3::x(), &(Vector3::x() * 2.0), 20.0).is_none());
        assert!(line_through(&a, &a).is_none());
    }
}
