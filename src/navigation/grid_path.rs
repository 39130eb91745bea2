//! The shortest path for a disc-shaped base between two points of a [`FloorPlan`]: A* over
//! a grid whose cells are free when the disc, inflated by a clearance, misses every obstacle;
//! then shortcuts wherever the straight line stays clear, and waypoints every few centimetres
//! for a base that drives straight between goals.
//!
//! A base that ends an opening close to a panel may start inside the clearance: near the
//! start a cell only needs as much room as the start has (never less than the bare disc), so
//! the path leaves without pretending the robot is elsewhere.

use nalgebra::Vector2;
use pathfinding::prelude::astar;

use super::floor_plan::FloorPlan;

/// How paths are planned.
#[derive(Debug, Clone, PartialEq)]
pub struct PathParams {
    /// Grid cell size (m, default 0.04).
    pub resolution: f64,
    /// The base's footprint radius (m, default 0.215: the HSR's 0.43 m disc).
    pub robot_radius: f64,
    /// Room kept beyond the footprint (m, default 0.05).
    pub clearance: f64,
    /// How far around the start and goal the grid reaches (m, default 1.5).
    pub margin: f64,
    /// Within this distance of the start, cells need only the start's own room (m, default 0.3).
    pub escape: f64,
    /// Spacing of the returned waypoints (m, default 0.1).
    pub spacing: f64,
}

impl Default for PathParams {
    fn default() -> Self {
        PathParams {
            resolution: 0.04,
            robot_radius: 0.215,
            clearance: 0.05,
            margin: 1.5,
            escape: 0.3,
            spacing: 0.1,
        }
    }
}

/// Why no path was found.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum PathError {
    #[error("the base already touches {obstacle} ({distance:.3} m from its centre)")]
    StartBlocked { obstacle: String, distance: f64 },
    #[error("the goal is {distance:.3} m from {obstacle}, closer than the footprint needs")]
    GoalBlocked { obstacle: String, distance: f64 },
    #[error("no path keeps {needed:.2} m from every obstacle")]
    NoPath { needed: f64 },
    #[error("bad input: {0}")]
    BadInput(String),
}

/// Largest grid the planner builds (cells).
const MAX_CELLS: usize = 1_000_000;

/// Waypoints from `start` to `goal` (both included), `params.spacing` apart.
pub fn plan_path(
    plan: &FloorPlan,
    start: Vector2<f64>,
    goal: Vector2<f64>,
    params: &PathParams,
) -> Result<Vec<Vector2<f64>>, PathError> {
    let positive = [params.resolution, params.robot_radius, params.spacing];
    let finite = start.iter().chain(goal.iter()).all(|v| v.is_finite());
    if !finite || positive.iter().any(|v| !v.is_finite() || *v <= 0.0) {
        return Err(PathError::BadInput(
            "start, goal and sizes must be finite, sizes > 0".into(),
        ));
    }
    let needed = params.robot_radius + params.clearance.max(0.0);
    let (start_room, near_start) = plan.clearance(&start);
    if start_room <= params.robot_radius {
        return Err(PathError::StartBlocked {
            obstacle: near_start.unwrap_or("?").into(),
            distance: start_room,
        });
    }
    let (goal_room, near_goal) = plan.clearance(&goal);
    if goal_room <= needed {
        return Err(PathError::GoalBlocked {
            obstacle: near_goal.unwrap_or("?").into(),
            distance: goal_room,
        });
    }
    let room_needed = |p: &Vector2<f64>| {
        if (p - start).norm() < params.escape {
            needed.min(start_room)
        } else {
            needed
        }
    };
    let free = |p: &Vector2<f64>| plan.clearance(p).0 >= room_needed(p);

    let lo = start.inf(&goal).add_scalar(-params.margin);
    let hi = start.sup(&goal).add_scalar(params.margin);
    let r = params.resolution;
    let (nx, ny) = (
        ((hi.x - lo.x) / r).ceil() as i64 + 1,
        ((hi.y - lo.y) / r).ceil() as i64 + 1,
    );
    if (nx * ny) as usize > MAX_CELLS {
        return Err(PathError::BadInput(format!(
            "a {nx} x {ny} grid is too large; coarsen the resolution"
        )));
    }
    let centre = |c: (i64, i64)| Vector2::new(lo.x + c.0 as f64 * r, lo.y + c.1 as f64 * r);
    let cell = |p: &Vector2<f64>| {
        (
            ((p.x - lo.x) / r).round() as i64,
            ((p.y - lo.y) / r).round() as i64,
        )
    };
    let mut known = std::collections::HashMap::new();
    let mut is_free = |c: (i64, i64)| -> bool {
        *known
            .entry(c)
            .or_insert_with(|| c.0 >= 0 && c.1 >= 0 && c.0 < nx && c.1 < ny && free(&centre(c)))
    };
    let (s, g) = (cell(&start), cell(&goal));
    let mm = |d: f64| (d * 1000.0).round() as i64;
    let found = astar(
        &s,
        |&c| {
            let mut next = Vec::with_capacity(8);
            for (dx, dy) in [
                (1, 0),
                (-1, 0),
                (0, 1),
                (0, -1),
                (1, 1),
                (1, -1),
                (-1, 1),
                (-1, -1),
            ] {
                let n = (c.0 + dx, c.1 + dy);
                if n == g || is_free(n) {
                    next.push((n, mm(r * f64::hypot(dx as f64, dy as f64))));
                }
            }
            next
        },
        |&c| mm(r * (((c.0 - g.0) as f64).hypot((c.1 - g.1) as f64))),
        |&c| c == g,
    );
    let Some((cells, _)) = found else {
        return Err(PathError::NoPath { needed });
    };
    let mut points: Vec<Vector2<f64>> = cells.iter().map(|&c| centre(c)).collect();
    points[0] = start;
    if let Some(last) = points.last_mut() {
        *last = goal;
    }
    let clear_line = |a: &Vector2<f64>, b: &Vector2<f64>| {
        let n = ((b - a).norm() / (r / 2.0)).ceil().max(1.0) as usize;
        (0..=n).all(|i| free(&(a + (b - a) * (i as f64 / n as f64))))
    };
    let corners = shortcut(&points, clear_line);
    Ok(resample(&corners, params.spacing))
}

/// The corners left when every run of points is replaced by the straight line from its
/// first point to the furthest one still in clear line of sight.
fn shortcut(
    points: &[Vector2<f64>],
    clear: impl Fn(&Vector2<f64>, &Vector2<f64>) -> bool,
) -> Vec<Vector2<f64>> {
    let mut corners = vec![points[0]];
    let mut i = 0;
    while i + 1 < points.len() {
        let mut j = points.len() - 1;
        while j > i + 1 && !clear(&points[i], &points[j]) {
            j -= 1;
        }
        corners.push(points[j]);
        i = j;
    }
    corners
}

/// Points along the polyline, at most `spacing` apart, every corner kept.
fn resample(corners: &[Vector2<f64>], spacing: f64) -> Vec<Vector2<f64>> {
    let mut out = vec![corners[0]];
    for w in corners.windows(2) {
        let n = ((w[1] - w[0]).norm() / spacing).ceil().max(1.0) as usize;
        for k in 1..=n {
            out.push(w[0] + (w[1] - w[0]) * (k as f64 / n as f64));
        }
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::navigation::Obstacle;

    fn wall_with_gap(gap: f64) -> FloorPlan {
        // A wall along y at x = 1 with a gap of `gap` centred on y = 0.
        let half = gap / 2.0;
        FloorPlan {
            obstacles: vec![
                Obstacle::segment("left", Vector2::new(1.0, half), Vector2::new(1.0, 3.0), 0.1)
                    .unwrap(),
                Obstacle::segment(
                    "right",
                    Vector2::new(1.0, -3.0),
                    Vector2::new(1.0, -half),
                    0.1,
                )
                .unwrap(),
            ],
        }
    }

    #[test]
    fn a_path_goes_through_a_gap_wide_enough_and_keeps_its_clearance() {
        let plan = wall_with_gap(0.8);
        let params = PathParams::default();
        let path = plan_path(
            &plan,
            Vector2::new(0.0, 1.0),
            Vector2::new(2.0, 0.0),
            &params,
        )
        .unwrap();
        assert_eq!(path[0], Vector2::new(0.0, 1.0));
        assert_eq!(*path.last().unwrap(), Vector2::new(2.0, 0.0));
        for w in path.windows(2) {
            assert!((w[1] - w[0]).norm() <= params.spacing + 1e-9);
        }
        for p in &path {
            let room = plan.clearance(p).0;
            assert!(
                room >= params.robot_radius + params.clearance - 1e-9,
                "{p:?}: {room}"
            );
        }
        // It crosses the wall's line inside the gap.
        let crossing = path
            .windows(2)
            .find(|w| w[0].x < 1.0 && w[1].x >= 1.0)
            .unwrap();
        assert!(crossing[1].y.abs() < 0.4 - 0.215);
    }

    #[test]
    fn a_gap_narrower_than_the_footprint_has_no_path() {
        let plan = wall_with_gap(0.45);
        let err = plan_path(
            &plan,
            Vector2::new(0.0, 0.0),
            Vector2::new(2.0, 0.0),
            &PathParams::default(),
        )
        .unwrap_err();
        assert!(matches!(err, PathError::NoPath { .. }), "{err}");
    }

    #[test]
    fn a_start_inside_the_clearance_may_leave_but_a_touching_one_may_not() {
        let plan = wall_with_gap(0.9);
        // 0.24 m from the wall's face: inside the 0.265 m needed, outside the bare disc.
        let near = Vector2::new(1.0 - 0.05 - 0.24, 1.0);
        let path = plan_path(&plan, near, Vector2::new(2.0, 0.0), &PathParams::default());
        assert!(path.is_ok(), "{path:?}");
        let touching = Vector2::new(1.0 - 0.05 - 0.2, 1.0);
        let err = plan_path(
            &plan,
            touching,
            Vector2::new(2.0, 0.0),
            &PathParams::default(),
        );
        assert!(
            matches!(err, Err(PathError::StartBlocked { .. })),
            "{err:?}"
        );
        let bad = plan_path(
            &plan,
            Vector2::new(f64::NAN, 0.0),
            Vector2::new(2.0, 0.0),
            &PathParams::default(),
        );
        assert!(matches!(bad, Err(PathError::BadInput(_))));
    }
}
