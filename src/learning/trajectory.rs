//! Reading handle trajectories from text: one observation a line, `x y z` or
//! `x y z qx qy qz qw` (metres, unit quaternion), `#` starts a comment.

use std::path::Path;

use nalgebra::{Quaternion, UnitQuaternion, Vector3};

use super::LearningError;

/// A recorded handle trajectory, in time order.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct Trajectory {
    pub positions: Vec<Vector3<f64>>,
    /// Present when every line carried a quaternion.
    pub orientations: Option<Vec<UnitQuaternion<f64>>>,
}

/// Parses trajectory text. Lines must all have 3 or all have 7 numbers.
pub fn parse_trajectory(text: &str) -> Result<Trajectory, LearningError> {
    let mut positions = Vec::new();
    let mut orientations = Vec::new();
    let mut columns: Option<usize> = None;
    for (i, raw) in text.lines().enumerate() {
        let line_no = i + 1;
        let content = raw.split('#').next().unwrap_or("").trim();
        if content.is_empty() {
            continue;
        }
        let mut values = [0.0f64; 7];
        let mut count = 0;
        for token in content.split_whitespace() {
            if count == 7 {
                return Err(LearningError::Parse {
                    line: line_no,
                    why: "more than 7 numbers".into(),
                });
            }
            values[count] = token.parse::<f64>().map_err(|_| LearningError::Parse {
                line: line_no,
                why: format!("not a number: {token:?}"),
            })?;
            if !values[count].is_finite() {
                return Err(LearningError::Parse {
                    line: line_no,
                    why: format!("not finite: {token:?}"),
                });
            }
            count += 1;
        }
        if count != 3 && count != 7 {
            return Err(LearningError::Parse {
                line: line_no,
                why: format!("expected 3 or 7 numbers, got {count}"),
            });
        }
        match columns {
            None => columns = Some(count),
            Some(c) if c != count => {
                return Err(LearningError::Parse {
                    line: line_no,
                    why: format!("{count} numbers where earlier lines have {c}"),
                })
            }
            Some(_) => {}
        }
        positions.push(Vector3::new(values[0], values[1], values[2]));
        if count == 7 {
            let q = Quaternion::new(values[6], values[3], values[4], values[5]);
            if q.norm().is_nan() || q.norm() <= 1e-9 {
                return Err(LearningError::Parse {
                    line: line_no,
                    why: "zero quaternion".into(),
                });
            }
            orientations.push(UnitQuaternion::from_quaternion(q));
        }
    }
    Ok(Trajectory {
        positions,
        orientations: (columns == Some(7)).then_some(orientations),
    })
}

/// Reads and parses a trajectory file.
pub fn read_trajectory(path: &Path) -> anyhow::Result<Trajectory> {
    let text =
        std::fs::read_to_string(path).map_err(|e| anyhow::anyhow!("{}: {e}", path.display()))?;
    parse_trajectory(&text).map_err(|e| anyhow::anyhow!("{}: {e}", path.display()))
}

/// Writes positions in the same format (`x y z` a line).
pub fn format_trajectory(positions: &[Vector3<f64>]) -> String {
    let mut out = String::with_capacity(positions.len() * 32);
    for p in positions {
        out.push_str(&format!("{} {} {}\n", p.x, p.y, p.z));
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn parses_positions_comments_and_quaternions() {
        let t = parse_trajectory("# header\n0 1 2\n\n3 4 5 # trailing\n").unwrap();
        assert_eq!(t.positions.len(), 2);
        assert!(t.orientations.is_none());
        let t = parse_trajectory("0 0 0 0 0 0 2\n").unwrap();
        assert_eq!(t.orientations.unwrap()[0], UnitQuaternion::identity());
    }

    #[test]
    fn rejects_bad_lines() {
        assert!(matches!(
            parse_trajectory("1 2\n"),
            Err(LearningError::Parse { line: 1, .. })
        ));
        assert!(parse_trajectory("1 2 3\n1 2 3 0 0 0 1\n").is_err());
        assert!(parse_trajectory("1 nan 3\n").is_err());
        assert!(parse_trajectory("1 x 3\n").is_err());
        assert!(parse_trajectory("0 0 0 0 0 0 0\n").is_err());
    }

    #[test]
    fn format_round_trips() {
        let pts = vec![Vector3::new(0.1, -0.25, 3.0), Vector3::new(1e-7, 2.0, -0.5)];
        let back = parse_trajectory(&format_trajectory(&pts)).unwrap();
        assert_eq!(back.positions, pts);
    }
}
