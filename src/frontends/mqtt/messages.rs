//! What jamb publishes about missions and accepts as commands, as JSON.

use serde::{Deserialize, Serialize};

use crate::mission::{MissionReport, Outcome, Params, Progress};
use crate::semantic_map::MissionRecord;

/// A start command: the tree by name, its parameters, optionally the tree inside the file.
#[derive(Debug, Clone, PartialEq, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct StartCommand {
    pub tree: String,
    #[serde(default)]
    pub main: Option<String>,
    #[serde(default)]
    pub params: Params,
}

impl StartCommand {
    /// Reads a command payload; the error says what is wrong with it.
    pub fn parse(payload: &[u8]) -> Result<Self, String> {
        let text = std::str::from_utf8(payload)
            .map_err(|_| "the start command is not UTF-8 text".to_string())?;
        serde_json::from_str(text).map_err(|e| {
            format!(
                "malformed start command (expected {{\"tree\": NAME, \"params\": {{...}}}}): {e}"
            )
        })
    }
}

/// The answer to one command on the response topic.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Response {
    pub command: &'static str,
    pub accepted: bool,
    /// The started mission's id.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub id: Option<String>,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub tree: Option<String>,
    /// Why the command was refused.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub error: Option<String>,
    /// The tree port a parameter error is about.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub port: Option<String>,
}

impl Response {
    /// A command carried out, for the mission `id` of `tree`.
    pub fn accepted(command: &'static str, id: &str, tree: &str) -> Self {
        Response {
            command,
            accepted: true,
            id: Some(id.to_string()),
            tree: Some(tree.to_string()),
            error: None,
            port: None,
        }
    }

    pub fn refused(command: &'static str, tree: Option<&str>, error: impl Into<String>) -> Self {
        Response {
            command,
            accepted: false,
            id: None,
            tree: tree.map(String::from),
            error: Some(error.into()),
            port: None,
        }
    }
}

/// The mission sensor's state and attributes.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct MissionMessage {
    /// `idle`, `running`, `succeeded`, `failed`, `cancelled` or `interrupted` (jamb was
    /// killed while the mission ran; published by the next jamb as it starts).
    pub state: &'static str,
    pub id: Option<String>,
    pub tree: Option<String>,
    pub active_node: Option<String>,
    pub phase: Option<String>,
    pub recoveries: u32,
    pub robot_time_s: Option<f64>,
    pub failure_reason: Option<String>,
    pub failure_message: Option<String>,
}

impl MissionMessage {
    /// Nothing has run since jamb started.
    pub fn idle() -> Self {
        MissionMessage {
            state: "idle",
            id: None,
            tree: None,
            active_node: None,
            phase: None,
            recoveries: 0,
            robot_time_s: None,
            failure_reason: None,
            failure_message: None,
        }
    }

    /// A mission running now.
    pub fn running(id: &str, tree: &str, progress: &Progress) -> Self {
        let some = |s: &str| (!s.is_empty()).then(|| s.to_string());
        MissionMessage {
            state: "running",
            id: Some(id.to_string()),
            tree: Some(tree.to_string()),
            active_node: some(&progress.active_path),
            phase: some(&progress.phase),
            recoveries: progress.recoveries,
            robot_time_s: Some(progress.time_s),
            failure_reason: None,
            failure_message: None,
        }
    }

    /// A mission its server stopped (was killed) while it ran, from its record as the next
    /// server marked it interrupted: its last recorded progress, and why it has no report.
    pub fn interrupted(record: &MissionRecord) -> Self {
        let report = &record.report;
        let text = |key: &str| {
            report
                .get(key)
                .and_then(|v| v.as_str())
                .filter(|s| !s.is_empty())
                .map(str::to_string)
        };
        let recoveries = report
            .get("recoveries")
            .and_then(|v| v.as_u64())
            .map_or(0, |n| n.min(u64::from(u32::MAX)) as u32);
        MissionMessage {
            state: "interrupted",
            id: Some(record.id.clone()),
            tree: Some(record.tree.clone()),
            active_node: text("active_path"),
            phase: text("phase"),
            recoveries,
            robot_time_s: report.get("time_s").and_then(|v| v.as_f64()),
            failure_reason: None,
            failure_message: Some(format!(
                "interrupted: jamb stopped while the mission ran, {} s after its start; it has no report",
                record.finished_unix - record.started_unix
            )),
        }
    }

    /// A mission that has ended with `report`.
    pub fn finished(id: &str, tree: &str, report: &MissionReport) -> Self {
        MissionMessage {
            state: match report.outcome {
                Outcome::Success => "succeeded",
                Outcome::Failure => "failed",
                Outcome::Cancelled => "cancelled",
            },
            id: Some(id.to_string()),
            tree: Some(tree.to_string()),
            active_node: report.failed_at.clone(),
            phase: None,
            recoveries: report.recoveries.len() as u32,
            robot_time_s: Some(report.robot_time_s),
            failure_reason: report.failure_reason.clone(),
            failure_message: report.failure_message.clone(),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn start_commands_are_read_strictly() {
        let c =
            StartCommand::parse(br#"{"tree": "open_door", "params": {"target": 1.2}}"#).unwrap();
        assert_eq!(c.tree, "open_door");
        assert_eq!(c.params["target"], serde_json::json!(1.2));
        assert!(StartCommand::parse(br#"{"tree": "open_door"}"#).is_ok());
        for bad in [
            &b"open_door"[..],
            b"{}",
            br#"{"tree": 3}"#,
            br#"{"tree":"a","x":1}"#,
            b"\xff",
        ] {
            assert!(StartCommand::parse(bad).is_err(), "{bad:?}");
        }
    }

    #[test]
    fn an_interrupted_record_is_published_with_its_last_progress() {
        let record = MissionRecord {
            id: "m-7".into(),
            tree: "open_door".into(),
            outcome: "interrupted".into(),
            started_unix: 100,
            finished_unix: 112,
            report: serde_json::json!({
                "active_path": "OpenDoor/Grasp", "last_event": "e", "recoveries": 2,
                "ticks": 300, "phase": "", "time_s": 41.5
            }),
        };
        let m = MissionMessage::interrupted(&record);
        assert_eq!(m.state, "interrupted");
        assert_eq!(
            (m.id.as_deref(), m.tree.as_deref()),
            (Some("m-7"), Some("open_door"))
        );
        assert_eq!(m.active_node.as_deref(), Some("OpenDoor/Grasp"));
        assert_eq!(
            (m.phase, m.recoveries, m.robot_time_s),
            (None, 2, Some(41.5))
        );
        let why = m.failure_message.unwrap();
        assert!(why.contains("stopped while the mission ran"), "{why}");
        assert!(why.contains("12 s after its start"), "{why}");
        // A record with no progress in it (or a foreign one) still makes a message.
        let bare = MissionRecord {
            report: serde_json::Value::Null,
            ..record
        };
        let m = MissionMessage::interrupted(&bare);
        assert_eq!(
            (m.state, m.recoveries, m.robot_time_s),
            ("interrupted", 0, None)
        );
    }
}
