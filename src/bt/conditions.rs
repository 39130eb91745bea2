//! Pre- and post-conditions on any node, with BehaviorTree.CPP v4's order
//! and timing:
//!
//! - `_failureIf`, `_successIf`, `_skipIf` are checked (in that order) only
//!   while the node is idle: when true the node returns that status without
//!   being ticked.
//! - `_while` is checked on every tick: false while idle skips the node;
//!   false while running halts it and returns `Skipped`.
//! - `_onSuccess`, `_onFailure` run after the node finishes that way; `_post`
//!   after it finishes either way; `_onHalted` after a running node is halted
//!   (and then `_post` does not run).

use std::sync::Arc;

use super::blackboard::Blackboard;
use super::script::{Enums, Script, ScriptError};
use super::status::Status;

/// The condition keys, in the order pre-conditions are checked.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum ConditionKind {
    FailureIf,
    SuccessIf,
    SkipIf,
    While,
    OnSuccess,
    OnFailure,
    Post,
    OnHalted,
}

impl ConditionKind {
    pub const ALL: [ConditionKind; 8] = [
        ConditionKind::FailureIf,
        ConditionKind::SuccessIf,
        ConditionKind::SkipIf,
        ConditionKind::While,
        ConditionKind::OnSuccess,
        ConditionKind::OnFailure,
        ConditionKind::Post,
        ConditionKind::OnHalted,
    ];

    pub fn key(self) -> &'static str {
        match self {
            ConditionKind::FailureIf => "_failureIf",
            ConditionKind::SuccessIf => "_successIf",
            ConditionKind::SkipIf => "_skipIf",
            ConditionKind::While => "_while",
            ConditionKind::OnSuccess => "_onSuccess",
            ConditionKind::OnFailure => "_onFailure",
            ConditionKind::Post => "_post",
            ConditionKind::OnHalted => "_onHalted",
        }
    }

    pub fn from_key(key: &str) -> Option<ConditionKind> {
        ConditionKind::ALL.into_iter().find(|k| k.key() == key)
    }
}

/// The scripts attached to one node, with the scope they run in.
pub struct Conditions {
    scripts: Vec<(ConditionKind, Script)>,
    scope: Arc<Blackboard>,
    enums: Arc<Enums>,
}

/// What the pre-conditions decided.
pub enum Pre {
    /// Tick the node normally.
    Tick,
    /// Return this status without ticking (from idle).
    Return(Status),
    /// `_while` turned false while running: halt, then return `Skipped`.
    HaltAndSkip,
}

impl Conditions {
    pub fn new(
        scripts: Vec<(ConditionKind, Script)>,
        scope: Arc<Blackboard>,
        enums: Arc<Enums>,
    ) -> Self {
        Conditions {
            scripts,
            scope,
            enums,
        }
    }

    fn get(&self, kind: ConditionKind) -> Option<&Script> {
        self.scripts
            .iter()
            .find(|(k, _)| *k == kind)
            .map(|(_, s)| s)
    }

    fn test(&self, kind: ConditionKind) -> Result<Option<bool>, ScriptError> {
        match self.get(kind) {
            Some(s) => s
                .test(&self.scope, &self.enums)
                .map(Some)
                .map_err(|e| ScriptError(format!("{} '{}': {e}", kind.key(), s.source))),
            None => Ok(None),
        }
    }

    fn run(&self, kind: ConditionKind) -> Result<(), ScriptError> {
        match self.get(kind) {
            Some(s) => s
                .run(&self.scope, &self.enums)
                .map(|_| ())
                .map_err(|e| ScriptError(format!("{} '{}': {e}", kind.key(), s.source))),
            None => Ok(()),
        }
    }

    /// Checks the pre-conditions for a node whose status before this tick is `before`.
    pub fn pre(&self, before: Status) -> Result<Pre, ScriptError> {
        if before == Status::Running {
            return Ok(match self.test(ConditionKind::While)? {
                Some(false) => Pre::HaltAndSkip,
                _ => Pre::Tick,
            });
        }
        let checks = [
            (ConditionKind::FailureIf, Status::Failure),
            (ConditionKind::SuccessIf, Status::Success),
            (ConditionKind::SkipIf, Status::Skipped),
        ];
        for (kind, status) in checks {
            if self.test(kind)? == Some(true) {
                return Ok(Pre::Return(status));
            }
        }
        if self.test(ConditionKind::While)? == Some(false) {
            return Ok(Pre::Return(Status::Skipped));
        }
        Ok(Pre::Tick)
    }

    /// Runs the post-conditions for the status the node returned.
    pub fn post(&self, status: Status) -> Result<(), ScriptError> {
        match status {
            Status::Success => self.run(ConditionKind::OnSuccess)?,
            Status::Failure => self.run(ConditionKind::OnFailure)?,
            _ => return Ok(()),
        }
        self.run(ConditionKind::Post)
    }

    /// Runs `_onHalted`; errors cannot change a halt, so they are returned
    /// only for the trace.
    pub fn halted(&self) -> Result<(), ScriptError> {
        self.run(ConditionKind::OnHalted)
    }
}
