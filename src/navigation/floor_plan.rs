//! Obstacles on the floor plan as oriented rectangles, with the distance from a point to the
//! nearest one: a disc of radius `r` centred at a point is clear when that distance exceeds
//! `r`.

use nalgebra::Vector2;

/// An oriented rectangle on the floor: centre, unit direction of its length, half length and
/// half width (m).
#[derive(Debug, Clone, PartialEq)]
pub struct Obstacle {
    pub name: String,
    pub centre: Vector2<f64>,
    pub along: Vector2<f64>,
    pub half_length: f64,
    pub half_width: f64,
}

impl Obstacle {
    /// The rectangle of `width` around the segment from `a` to `b` (`None` when degenerate
    /// or not finite).
    pub fn segment(
        name: impl Into<String>,
        a: Vector2<f64>,
        b: Vector2<f64>,
        width: f64,
    ) -> Option<Self> {
        let d = b - a;
        let length = d.norm();
        let finite = a.iter().chain(b.iter()).all(|v| v.is_finite()) && width.is_finite();
        if !finite || length < 1e-9 || width < 0.0 {
            return None;
        }
        Some(Obstacle {
            name: name.into(),
            centre: (a + b) / 2.0,
            along: d / length,
            half_length: length / 2.0,
            half_width: width / 2.0,
        })
    }

    /// Distance from `p` to the rectangle (0 inside).
    pub fn distance(&self, p: &Vector2<f64>) -> f64 {
        let d = p - self.centre;
        let across = Vector2::new(-self.along.y, self.along.x);
        let s = (d.dot(&self.along).abs() - self.half_length).max(0.0);
        let t = (d.dot(&across).abs() - self.half_width).max(0.0);
        s.hypot(t)
    }
}

/// The known obstacles.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct FloorPlan {
    pub obstacles: Vec<Obstacle>,
}

impl FloorPlan {
    /// Distance from `p` to the nearest obstacle and its name (infinite with none).
    pub fn clearance(&self, p: &Vector2<f64>) -> (f64, Option<&str>) {
        self.obstacles
            .iter()
            .map(|o| (o.distance(p), Some(o.name.as_str())))
            .fold(
                (f64::INFINITY, None),
                |best, c| {
                    if c.0 < best.0 {
                        c
                    } else {
                        best
                    }
                },
            )
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn distance_to_a_rotated_rectangle() {
        let o =
            Obstacle::segment("wall", Vector2::new(0.0, 0.0), Vector2::new(1.0, 1.0), 0.2).unwrap();
        // On the segment: inside.
        assert_eq!(o.distance(&Vector2::new(0.5, 0.5)), 0.0);
        // Across from the middle: the perpendicular distance less the half width.
        let p = Vector2::new(0.5, 0.5) + Vector2::new(-1.0, 1.0).normalize() * 0.6;
        assert!((o.distance(&p) - 0.5).abs() < 1e-12);
        // Beyond an end, along the segment.
        let q = Vector2::new(1.0, 1.0) + Vector2::new(1.0, 1.0).normalize() * 0.3;
        assert!((o.distance(&q) - 0.3).abs() < 1e-12);
        assert!(Obstacle::segment("x", Vector2::zeros(), Vector2::zeros(), 0.1).is_none());
        let plan = FloorPlan { obstacles: vec![o] };
        assert_eq!(plan.clearance(&q).1, Some("wall"));
    }
}
