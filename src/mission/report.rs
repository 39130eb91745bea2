//! The report of one mission: outcome, why it failed, how long it took, what every skill
//! did, the faults the tree recovered from, the learned model and the semantic-map entry.

use std::collections::BTreeMap;
use std::fmt::Write as _;

use serde::Serialize;

use super::progress::{Fault, SkillCount};
use crate::learning::OpenDirection;
use crate::semantic_map::DoorRecord;

/// How a mission ended.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum Outcome {
    Success,
    Failure,
    Cancelled,
}

/// The learned model at the end, with its posterior among the candidates.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct LearnedModel {
    pub kind: String,
    pub posterior: f64,
    pub observations: usize,
    /// The model parameters (odom).
    pub parameters: serde_json::Value,
    /// Every candidate kind's posterior.
    pub posteriors: BTreeMap<String, f64>,
    /// Observations after which the selected kind no longer changed.
    pub converged_after: Option<usize>,
    /// The stored experience the trajectory merged with (Alg. 6.2), if any.
    pub merged_with_experience: Option<usize>,
    /// The data could not decide between the candidates (the selected one's posterior
    /// below 0.9): the model reported is the safer hypothesis kept, not a confident one.
    #[serde(default)]
    pub ambiguous: bool,
    /// The kind `UpdateModel` chose at each fit, in order: how the learner got there.
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub history: Vec<ModelStep>,
}

/// One fit of the opening: the kind chosen after so many observations, at what robot time.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct ModelStep {
    pub observations: usize,
    pub kind: String,
    /// Robot time since the mission started (s).
    pub robot_time_s: f64,
}

impl LearnedModel {
    /// The first fit from which the chosen kind is `kind` at every later fit (and at the
    /// end): `(observations, robot time)`. `None` when the last fit's kind is another.
    pub fn right_from(&self, kind: &str) -> Option<(usize, f64)> {
        let mut at = None;
        for step in self.history.iter().rev() {
            if step.kind != kind {
                break;
            }
            at = Some((step.observations, step.robot_time_s));
        }
        at
    }
}

/// The simulator's truth about one door after the mission: for scoring runs only (the
/// skills never see it).
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct DoorScore {
    pub name: String,
    /// Opening (rad or m).
    pub opening: f64,
    pub revolute: bool,
    /// More than 5° or 5 cm open.
    pub open: bool,
}

/// A contact between the robot and the world that no plan asked for (the simulator's truth,
/// for scoring runs only): the base against a jamb, the arm against a panel.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct ContactScore {
    /// Robot time it began (s).
    pub time: f64,
    pub link: String,
    pub object: String,
}

/// Everything a mission layer wants to know afterwards.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct MissionReport {
    pub tree: String,
    pub outcome: Outcome,
    /// The failure reason code when it failed (`GripperSlipped`, `NoDoorFound`, ...).
    pub failure_reason: Option<String>,
    pub failure_message: Option<String>,
    /// The leaf whose failure ended the mission.
    pub failed_at: Option<String>,
    /// Wall-clock duration (s).
    pub duration_s: f64,
    /// Robot time the mission took (s): simulated time in the simulator.
    pub robot_time_s: f64,
    pub ticks: u64,
    /// Per skill kind: starts and outcomes.
    pub skills: BTreeMap<String, SkillCount>,
    /// Faults the tree carried on from, in order.
    pub recoveries: Vec<Fault>,
    /// Recoveries by reason.
    pub recoveries_by_reason: BTreeMap<String, u32>,
    /// The opening reached (rad or m), from the tree's `opening` entry.
    pub opening: Option<f64>,
    pub model: Option<LearnedModel>,
    /// Which way the door opened (pull or push), as the wrist found it (`Unlatch`).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub opens: Option<OpenDirection>,
    /// Whether the way `Unlatch` tried first resisted, so the door was opened the other way
    /// (false: the first way, the stored one for a known door, moved it).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub first_way_resisted: Option<bool>,
    /// Whether the door pulls itself shut, as the wrist felt it (`FeelCloser`).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub self_closing: Option<bool>,
    /// The pull towards shut the wrist felt at the end of the opening (N).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub closer_pull_n: Option<f64>,
    /// Whether the hand still holds a handle at the end, as the gripper reports it: a
    /// self-closing door held open until a mission (`release_door`) lets it go.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub holding_at_end: Option<bool>,
    /// The door's entry in the semantic map afterwards.
    pub door: Option<DoorRecord>,
    /// Why the robot could not be confirmed stopped and stiff at the end (a lost backend).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub safe_stop_error: Option<String>,
    /// Every simulated door's true state afterwards, when a scorer with the simulator's
    /// truth was attached to the run (scoring only; never seen by the skills).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub simulator: Option<Vec<DoorScore>>,
    /// The unplanned contacts during the mission, with the same scorer.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub unplanned_contacts: Option<Vec<ContactScore>>,
}

impl MissionReport {
    /// A few human-readable lines.
    pub fn summary(&self) -> String {
        let mut s = String::new();
        let outcome = match self.outcome {
            Outcome::Success => "success".to_string(),
            Outcome::Cancelled => "cancelled".to_string(),
            Outcome::Failure => format!(
                "failure: {}{}",
                self.failure_reason.as_deref().unwrap_or("unknown"),
                self.failed_at
                    .as_ref()
                    .map(|p| format!(" at {p}"))
                    .unwrap_or_default()
            ),
        };
        let _ = writeln!(s, "mission {}: {outcome}", self.tree);
        if let Some(m) = &self.failure_message {
            let _ = writeln!(s, "  reason: {m}");
        }
        let _ = writeln!(
            s,
            "  time: {:.1} s robot time, {:.2} s wall, {} ticks",
            self.robot_time_s, self.duration_s, self.ticks
        );
        if let Some(o) = self.opening {
            let _ = writeln!(
                s,
                "  opening reached: {o:.3} ({:.1} deg if hinged)",
                o.to_degrees()
            );
        }
        if let Some(opens) = self.opens {
            let how = if self.first_way_resisted == Some(true) {
                format!(" (after the {} resisted)", opens.other())
            } else {
                String::new()
            };
            let _ = writeln!(s, "  opens by: {opens}{how}");
        }
        if let Some(pull) = self.closer_pull_n {
            let _ = writeln!(s, "  pull towards shut at the end: {pull:.1} N");
        }
        match (self.self_closing, self.holding_at_end) {
            (Some(true), Some(true)) => {
                let _ = writeln!(
                    s,
                    "  door closes by itself: held open by the hand (run `release_door` to let go)"
                );
            }
            (Some(true), _) => {
                let _ = writeln!(s, "  door closes by itself: let go, it shuts");
            }
            (_, Some(true)) => {
                let _ = writeln!(s, "  the hand still holds the handle");
            }
            _ => {}
        }
        if self.recoveries.is_empty() {
            let _ = writeln!(s, "  recoveries: none");
        } else {
            let by: Vec<String> = self
                .recoveries_by_reason
                .iter()
                .map(|(r, n)| format!("{r} x{n}"))
                .collect();
            let _ = writeln!(
                s,
                "  recoveries: {} ({})",
                self.recoveries.len(),
                by.join(", ")
            );
        }
        if let Some(m) = &self.model {
            let _ = writeln!(
                s,
                "  model: {} (posterior {:.3}, {} observations, converged after {}){}{}",
                m.kind,
                m.posterior,
                m.observations,
                m.converged_after.map_or("-".to_string(), |n| n.to_string()),
                m.merged_with_experience
                    .map(|i| format!(", merged with experience {i}"))
                    .unwrap_or_default(),
                if m.ambiguous {
                    ", AMBIGUOUS: the data could not decide"
                } else {
                    ""
                }
            );
        }
        if let Some(d) = &self.door {
            let posterior = d
                .posterior
                .as_ref()
                .map(|p| match p.radius() {
                    Some((r, sd)) => {
                        format!(", radius {r:.3} ± {sd:.3} m over {} openings", p.visits)
                    }
                    None => format!(", {} openings", p.visits),
                })
                .unwrap_or_default();
            let _ = writeln!(
                s,
                "  semantic map: door '{}' ({}){posterior}",
                d.id,
                d.class.name()
            );
        }
        if let Some(e) = &self.safe_stop_error {
            let _ = writeln!(
                s,
                "  WARNING: the robot was not confirmed stopped and stiff: {e}"
            );
        }
        if let Some(doors) = &self.simulator {
            let text: Vec<String> = doors
                .iter()
                .map(|d| {
                    let amount = if d.revolute {
                        format!("{:.1} deg", d.opening.to_degrees())
                    } else {
                        format!("{:.3} m", d.opening)
                    };
                    format!("{} {amount}{}", d.name, if d.open { " (open)" } else { "" })
                })
                .collect();
            let _ = writeln!(s, "  simulator truth (scoring only): {}", text.join(", "));
        }
        if let Some(contacts) = &self.unplanned_contacts {
            let text: Vec<String> = contacts
                .iter()
                .take(5)
                .map(|c| format!("{} on {} at {:.1} s", c.link, c.object, c.time))
                .collect();
            let more = contacts.len().saturating_sub(5);
            let _ = writeln!(
                s,
                "  unplanned contacts (simulator truth): {}{}",
                if text.is_empty() {
                    "none".to_string()
                } else {
                    text.join(", ")
                },
                if more > 0 {
                    format!(" and {more} more")
                } else {
                    String::new()
                }
            );
        }
        let skills: Vec<String> = self
            .skills
            .iter()
            .map(|(k, c)| format!("{k} {}/{}", c.succeeded, c.started))
            .collect();
        let _ = writeln!(s, "  skills (succeeded/started): {}", skills.join(", "));
        s
    }
}

#[cfg(test)]
mod model_history_tests {
    use super::*;

    fn step(observations: usize, kind: &str, robot_time_s: f64) -> ModelStep {
        ModelStep {
            observations,
            kind: kind.into(),
            robot_time_s,
        }
    }

    #[test]
    fn right_from_is_the_first_fit_of_the_last_unbroken_run_of_the_kind() {
        let model = LearnedModel {
            kind: "revolute".into(),
            posterior: 0.99,
            observations: 30,
            parameters: serde_json::Value::Null,
            posteriors: BTreeMap::new(),
            converged_after: None,
            merged_with_experience: None,
            ambiguous: false,
            history: vec![
                step(3, "prismatic", 1.0),
                step(6, "revolute", 2.0),
                step(9, "prismatic", 3.0),
                step(12, "revolute", 4.0),
                step(15, "revolute", 5.0),
            ],
        };
        assert_eq!(model.right_from("revolute"), Some((12, 4.0)));
        assert_eq!(model.right_from("prismatic"), None);
    }
}
