//! Which way a door opens as seen from the side the robot works on: towards the robot
//! (pull) or away from it (push). A hinged door's circle and a drawer's line do not say it;
//! the wrist finds it while unlatching and the semantic map keeps it with the model.

use nalgebra::Vector3;
use serde::{Deserialize, Serialize};

/// The way a door opens from where the robot grasps it.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum OpenDirection {
    /// Towards the robot: the hand moves back along the palm's −z.
    #[default]
    Pull,
    /// Away from the robot: the hand moves ahead along the palm's +z.
    Push,
}

impl OpenDirection {
    /// Its name in trees, reports and the semantic map.
    pub fn name(self) -> &'static str {
        match self {
            OpenDirection::Pull => "pull",
            OpenDirection::Push => "push",
        }
    }

    /// The direction of that name (`pull` or `push`).
    pub fn from_name(name: &str) -> Option<Self> {
        match name {
            "pull" => Some(OpenDirection::Pull),
            "push" => Some(OpenDirection::Push),
            _ => None,
        }
    }

    /// The other way.
    pub fn other(self) -> Self {
        match self {
            OpenDirection::Pull => OpenDirection::Push,
            OpenDirection::Push => OpenDirection::Pull,
        }
    }

    /// The hand's opening direction in palm axes, for a grasp whose palm z points into the
    /// handle: `−z` when pulling, `+z` when pushing.
    pub fn in_palm(self) -> Vector3<f64> {
        match self {
            OpenDirection::Pull => -Vector3::z(),
            OpenDirection::Push => Vector3::z(),
        }
    }
}

impl std::fmt::Display for OpenDirection {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(self.name())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn names_round_trip_and_the_other_way_is_opposite() {
        for d in [OpenDirection::Pull, OpenDirection::Push] {
            assert_eq!(OpenDirection::from_name(d.name()), Some(d));
            assert_eq!(d.other().other(), d);
            assert_eq!(d.in_palm(), -d.other().in_palm());
        }
        assert_eq!(OpenDirection::from_name("sideways"), None);
        assert_eq!(OpenDirection::default(), OpenDirection::Pull);
    }
}
