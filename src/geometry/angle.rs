//! The one angle-wrapping convention of the crate.

use std::f64::consts::{PI, TAU};

/// `a` brought into `(-π, π]` (the same angle, plus a multiple of 2π).
///
/// One convention for every caller (IK continuous joints, base yaw goals, revolute
/// articulation configurations), so a half turn always reads `+π`, never `-π`.
pub fn wrap_angle(a: f64) -> f64 {
    a - TAU * ((a + PI) / TAU).ceil() + TAU
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn wraps_into_half_open_interval_keeping_the_angle() {
        for a in [-7.0, -3.2, -0.1, 0.0, 0.1, 3.1, 3.2, 9.0, 100.0, -100.0] {
            let w = wrap_angle(a);
            assert!(w > -PI && w <= PI, "{a} -> {w}");
            let turns = (a - w) / TAU;
            assert!((turns - turns.round()).abs() < 1e-9, "{a} -> {w}");
        }
    }

    #[test]
    fn half_turns_read_plus_pi() {
        assert_eq!(wrap_angle(PI), PI);
        assert_eq!(wrap_angle(-PI), PI);
        assert_eq!(wrap_angle(3.0 * PI), PI);
        assert_eq!(wrap_angle(0.0), 0.0);
        assert_eq!(wrap_angle(0.5), 0.5);
        assert_eq!(wrap_angle(-0.5), -0.5);
    }
}
