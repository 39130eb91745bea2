//! Mock leaves that follow a script of outcomes, one per start.

use std::sync::{Arc, Mutex};

use crate::bt::blackboard::Blackboard;
use crate::bt::leaf::PortBindings;
use crate::bt::node::{Behavior, TickContext};
use crate::bt::ports::{PortValue, Value};
use crate::bt::script::{Enums, Script};
use crate::bt::status::{Failure, Status};
use crate::bt::yaml::YamlNode;

/// What a mocked leaf does when started.
#[derive(Debug, Clone, PartialEq)]
pub enum MockOutcome {
    /// Succeed, writing these outputs (port name → value) first.
    Success(Vec<(String, Value)>),
    Failure(Failure),
    Skipped,
    /// `Running` for `ticks` ticks (forever when `None`), then `then`.
    Running {
        ticks: Option<u32>,
        then: Box<MockOutcome>,
    },
    /// Runs a script over the blackboard: a `false` result fails with
    /// `ConditionFalse`, anything else succeeds; a script error fails.
    Script(Script),
    /// Returns the status a script evaluates to (see [`ScriptedStatus`]).
    StatusScript(Box<ScriptedStatus>),
}

/// A mock outcome computed over the blackboard, as BehaviorTree.CPP's
/// `TestNode` does: `status` (its `return_status_script`) evaluates to
/// `SUCCESS`, `FAILURE`, `SKIPPED` or `RUNNING` (a name or its enum number);
/// then `on_success` or `on_failure` runs for that status (`success_script`,
/// `failure_script`) and `post` after any (`post_script`). `RUNNING`
/// evaluates `status` again next tick.
#[derive(Debug, Clone, PartialEq)]
pub struct ScriptedStatus {
    pub status: Script,
    pub on_success: Option<Script>,
    pub on_failure: Option<Script>,
    pub post: Option<Script>,
}

impl MockOutcome {
    pub fn success() -> Self {
        MockOutcome::Success(Vec::new())
    }

    pub fn failure(code: &str) -> Self {
        MockOutcome::Failure(Failure::new(code.to_string(), "mocked failure"))
    }

    /// Running on every tick until halted (a success if ever left to finish).
    pub fn running_until_halted() -> Self {
        MockOutcome::Running {
            ticks: None,
            then: Box::new(MockOutcome::success()),
        }
    }

    /// The status `code` evaluates to, e.g.
    /// `"counter > 2 ? SUCCESS : FAILURE"`; `post` runs after it each time.
    pub fn status_script(code: &str, post: Option<&str>) -> Result<Self, String> {
        let parse = |what: &str, code: Option<&str>| {
            code.map(Script::parse)
                .transpose()
                .map_err(|e| format!("{what}: {e}"))
        };
        Ok(MockOutcome::StatusScript(Box::new(ScriptedStatus {
            status: Script::parse(code).map_err(|e| format!("status_script: {e}"))?,
            on_success: None,
            on_failure: None,
            post: parse("post_script", post)?,
        })))
    }

    pub fn running_then(ticks: u32, then: MockOutcome) -> Self {
        MockOutcome::Running {
            ticks: Some(ticks),
            then: Box::new(then),
        }
    }

    /// Calls `f` with every failure code this outcome can report.
    pub fn visit_failures(&self, f: &mut dyn FnMut(&str)) {
        match self {
            MockOutcome::Failure(failure) => f(&failure.code),
            MockOutcome::Running { then, .. } => then.visit_failures(f),
            MockOutcome::Success(_)
            | MockOutcome::Skipped
            | MockOutcome::Script(_)
            | MockOutcome::StatusScript(_) => {}
        }
    }

    /// Reads the scenario forms: `success`, `failure`, `skipped`, `running`,
    /// `{failure: Code}`, `{success: {outputs: {port: value}}}`,
    /// `{running: N, then: OUTCOME}`, `{script: "code"}`,
    /// `{status_script: "code"}` with optional `success_script`,
    /// `failure_script` and `post_script`.
    pub fn from_yaml(node: &YamlNode) -> Result<MockOutcome, String> {
        if let Some(word) = node.as_str() {
            return match word {
                "success" => Ok(MockOutcome::success()),
                "failure" => Ok(MockOutcome::Failure(Failure::new("MockFailure", "mocked failure"))),
                "skipped" => Ok(MockOutcome::Skipped),
                "running" => Ok(MockOutcome::running_until_halted()),
                other => Err(format!("unknown mock outcome '{other}' (success, failure, skipped, running, or a mapping)")),
            };
        }
        let Some(entries) = node.as_map() else {
            return Err(format!(
                "a mock outcome is a word or a mapping, found {}",
                node.shape()
            ));
        };
        let key = |k: &str| node.get(k);
        if let Some(ticks) = key("running") {
            let ticks = ticks
                .as_str()
                .and_then(|t| t.parse::<u32>().ok())
                .ok_or("`running:` takes a number of ticks")?;
            let then = match key("then") {
                Some(t) => MockOutcome::from_yaml(t)?,
                None => MockOutcome::success(),
            };
            return Ok(MockOutcome::running_then(ticks, then));
        }
        const SCRIPTS: [&str; 3] = ["success_script", "failure_script", "post_script"];
        if let Some(code) = key("status_script") {
            let script = |k: &str| -> Result<Option<Script>, String> {
                key(k)
                    .map(|c| {
                        let text = c
                            .as_str()
                            .ok_or(format!("`{k}:` takes the script's code"))?;
                        Script::parse(text).map_err(|e| format!("{k}: {e}"))
                    })
                    .transpose()
            };
            if let Some((k, _)) = entries.iter().find(|(k, _)| {
                let k = k.as_str().unwrap_or_default();
                k != "status_script" && !SCRIPTS.contains(&k)
            }) {
                return Err(format!(
                    "`{}` does not go with `status_script:` (success_script, failure_script, post_script do)",
                    k.as_str().unwrap_or_default()
                ));
            }
            let text = code
                .as_str()
                .ok_or("`status_script:` takes the script's code")?;
            return Ok(MockOutcome::StatusScript(Box::new(ScriptedStatus {
                status: Script::parse(text).map_err(|e| format!("status_script: {e}"))?,
                on_success: script("success_script")?,
                on_failure: script("failure_script")?,
                post: script("post_script")?,
            })));
        }
        if let Some(k) = SCRIPTS.iter().find(|k| key(k).is_some()) {
            return Err(format!("`{k}:` goes with `status_script:`"));
        }
        if let Some(code) = key("script") {
            let text = code.as_str().ok_or("`script:` takes the script's code")?;
            let script = Script::parse(text).map_err(|e| format!("mock script: {e}"))?;
            return Ok(MockOutcome::Script(script));
        }
        if let Some(f) = key("failure") {
            let failure = match (f.as_str(), f.get("code")) {
                (Some(code), _) => Failure::new(code.to_string(), "mocked failure"),
                (None, Some(code)) => Failure::new(
                    code.as_str().unwrap_or("MockFailure").to_string(),
                    f.get("message")
                        .and_then(|m| m.as_str())
                        .unwrap_or("mocked failure")
                        .to_string(),
                ),
                _ => return Err("`failure:` takes a reason code or {code:, message:}".into()),
            };
            return Ok(MockOutcome::Failure(failure));
        }
        if let Some(s) = key("success") {
            let mut outputs = Vec::new();
            if let Some(map) = s.get("outputs").and_then(|o| o.as_map()) {
                for (k, v) in map {
                    let name = k.as_str().ok_or("output names are text")?;
                    outputs.push((name.to_string(), v.to_value()));
                }
            } else if !s.is_null() && s.get("outputs").is_none() {
                return Err("`success:` takes `{outputs: {port: value}}`".into());
            }
            return Ok(MockOutcome::Success(outputs));
        }
        let keys: Vec<&str> = entries.iter().filter_map(|(k, _)| k.as_str()).collect();
        Err(format!(
            "unknown mock outcome with keys {} (expected success, failure or running)",
            keys.join(", ")
        ))
    }
}

/// The outcomes of one mock key, shared by every instance it replaces:
/// each start takes the next outcome; the last one repeats.
#[derive(Debug)]
pub struct MockScript {
    outcomes: Vec<MockOutcome>,
    next: usize,
}

impl MockScript {
    pub fn new(outcomes: Vec<MockOutcome>) -> Arc<Mutex<MockScript>> {
        Arc::new(Mutex::new(MockScript { outcomes, next: 0 }))
    }

    fn take(&mut self) -> MockOutcome {
        let i = self.next.min(self.outcomes.len().saturating_sub(1));
        self.next += 1;
        self.outcomes
            .get(i)
            .cloned()
            .unwrap_or_else(MockOutcome::success)
    }
}

/// A leaf that plays a [`MockScript`].
pub struct MockLeaf {
    script: Arc<Mutex<MockScript>>,
    ports: PortBindings,
    blackboard: Arc<Blackboard>,
    enums: Arc<Enums>,
    /// While running: ticks left (None = forever) and the final outcome.
    running: Option<(Option<u32>, MockOutcome)>,
}

impl MockLeaf {
    pub fn new(
        script: Arc<Mutex<MockScript>>,
        ports: PortBindings,
        blackboard: Arc<Blackboard>,
        enums: Arc<Enums>,
    ) -> Self {
        MockLeaf {
            script,
            ports,
            blackboard,
            enums,
            running: None,
        }
    }

    fn finish(&mut self, outcome: MockOutcome, cx: &mut TickContext<'_>) -> Status {
        match outcome {
            MockOutcome::Success(outputs) => {
                for (port, value) in outputs {
                    let key = match self.ports.values.get(&port) {
                        Some(PortValue::Entry(key)) => key.clone(),
                        _ => port,
                    };
                    if let Err(e) = self.blackboard.set(&key, value) {
                        return cx.fail(Failure::new("PortType", format!("mock output: {e}")));
                    }
                }
                Status::Success
            }
            MockOutcome::Failure(f) => cx.fail(f),
            MockOutcome::Skipped => Status::Skipped,
            MockOutcome::Script(script) => match script.run(&self.blackboard, &self.enums) {
                Ok(serde_json::Value::Bool(false)) => cx.fail(Failure::new(
                    "ConditionFalse",
                    format!("mock script '{}' is false", script.source),
                )),
                Ok(_) => Status::Success,
                Err(e) => cx.fail(Failure::new(
                    "ScriptError",
                    format!("mock script '{}': {e}", script.source),
                )),
            },
            MockOutcome::StatusScript(scripted) => match self.scripted(&scripted) {
                Ok(Status::Running) => {
                    self.running = Some((Some(0), MockOutcome::StatusScript(scripted)));
                    Status::Running
                }
                Ok(Status::Failure) => cx.fail(Failure::new(
                    "MockFailure",
                    format!("mock status_script '{}' is FAILURE", scripted.status.source),
                )),
                Ok(status) => status,
                Err(message) => cx.fail(Failure::new("ScriptError", message)),
            },
            MockOutcome::Running { ticks, then } => {
                if ticks == Some(0) {
                    return self.finish(*then, cx);
                }
                self.running = Some((ticks.map(|t| t - 1), *then));
                Status::Running
            }
        }
    }
}

impl MockLeaf {
    /// Evaluates a scripted status and runs the scripts that follow it.
    fn scripted(&self, s: &ScriptedStatus) -> Result<Status, String> {
        let run = |what: &str, script: &Script| {
            script
                .run(&self.blackboard, &self.enums)
                .map_err(|e| format!("mock {what} '{}': {e}", script.source))
        };
        let value = run("status_script", &s.status)?;
        let status = scripted_status(&value).ok_or_else(|| {
            format!(
                "mock status_script '{}' is {value}, not SUCCESS, FAILURE, SKIPPED or RUNNING",
                s.status.source
            )
        })?;
        let branch = match status {
            Status::Success => s.on_success.as_ref().map(|b| ("success_script", b)),
            Status::Failure => s.on_failure.as_ref().map(|b| ("failure_script", b)),
            _ => None,
        };
        if let Some((what, script)) = branch {
            run(what, script)?;
        }
        if let Some(post) = &s.post {
            run("post_script", post)?;
        }
        Ok(status)
    }
}

impl Behavior for MockLeaf {
    fn tick(&mut self, cx: &mut TickContext<'_>) -> Status {
        match self.running.take() {
            None => {
                let outcome = self.script.lock().unwrap_or_else(|p| p.into_inner()).take();
                self.finish(outcome, cx)
            }
            Some((None, then)) => {
                self.running = Some((None, then));
                Status::Running
            }
            Some((Some(0), then)) => self.finish(then, cx),
            Some((Some(left), then)) => {
                self.running = Some((Some(left - 1), then));
                Status::Running
            }
        }
    }

    fn halt(&mut self, _cx: &mut TickContext<'_>) {
        self.running = None;
    }
}

/// The status a `status_script` result names: a status name or its
/// BehaviorTree.CPP enum number; never `IDLE`.
fn scripted_status(value: &Value) -> Option<Status> {
    match value {
        Value::String(text) => crate::bt::param::returned_status("status_script", text).ok(),
        Value::Number(n) => match n.as_i64()? {
            1 => Some(Status::Running),
            2 => Some(Status::Success),
            3 => Some(Status::Failure),
            4 => Some(Status::Skipped),
            _ => None,
        },
        _ => None,
    }
}

/// Reads the command-line form: outcomes separated by commas, each
/// `success`, `failure[:Code]`, `skipped` or `running[:N[:OUTCOME]]`,
/// e.g. `failure:GripperSlipped,running:3:success`.
pub fn parse_outcome_list(text: &str) -> Result<Vec<MockOutcome>, String> {
    fn one(item: &str) -> Result<MockOutcome, String> {
        let mut parts = item.trim().splitn(3, ':');
        match (parts.next(), parts.next(), parts.next()) {
            (Some("success"), None, _) => Ok(MockOutcome::success()),
            (Some("skipped"), None, _) => Ok(MockOutcome::Skipped),
            (Some("failure"), None, _) => Ok(MockOutcome::Failure(Failure::new(
                "MockFailure",
                "mocked failure",
            ))),
            (Some("failure"), Some(code), None) if !code.is_empty() => {
                Ok(MockOutcome::failure(code))
            }
            (Some("running"), None, _) => Ok(MockOutcome::running_until_halted()),
            (Some("running"), Some(n), rest) => {
                let ticks = n
                    .parse::<u32>()
                    .map_err(|_| format!("'{item}': running:N needs a number of ticks"))?;
                let then = match rest {
                    Some(r) => one(r)?,
                    None => MockOutcome::success(),
                };
                Ok(MockOutcome::running_then(ticks, then))
            }
            _ => Err(format!(
                "'{item}' is not an outcome (success, failure[:Code], skipped, running[:N[:then]])"
            )),
        }
    }
    let items: Vec<&str> = text.split(',').filter(|s| !s.trim().is_empty()).collect();
    if items.is_empty() {
        return Err("no outcomes given".into());
    }
    items.into_iter().map(one).collect()
}

/// Makes a mock key usable in a tree: its failure codes become script enums,
/// and a key that is not a registered kind is declared as a leaf accepting
/// any port (so tree logic can be tested before its skills exist).
pub fn declare_mock(registry: &mut crate::bt::Registry, key: &str, outcomes: &[MockOutcome]) {
    for outcome in outcomes {
        outcome.visit_failures(&mut |code| registry.add_enum(code));
    }
    if !registry.contains(key) {
        let mut spec = crate::bt::NodeSpec::new(key, crate::bt::Category::Leaf, "mocked leaf");
        spec.open_ports = true;
        registry.register(
            spec,
            Arc::new(|_| Err("a mock is built by its leaf override".to_string())),
        );
    }
}

/// The leaf override that replaces every leaf whose instance name (first) or
/// kind has a script by a [`MockLeaf`] playing it; a subtree call is replaced
/// when its instance name or the tree it calls has one (the call's ports are
/// the mock's, in the caller's scope; the subtree is not built).
pub fn mock_override(
    scripts: std::collections::HashMap<String, Arc<Mutex<MockScript>>>,
) -> impl Fn(crate::bt::loader::OverrideArgs<'_>) -> Option<Box<dyn Behavior>> + Send + Sync {
    move |args| {
        let script = scripts
            .get(&args.info.name)
            .or_else(|| args.subtree.and_then(|tree| scripts.get(tree)))
            .or_else(|| scripts.get(&args.info.kind))?;
        Some(Box::new(MockLeaf::new(
            script.clone(),
            args.ports.clone(),
            args.blackboard.clone(),
            args.enums.clone(),
        )))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn command_line_outcomes() {
        let list = parse_outcome_list("failure:GripperSlipped,running:2:success,success").unwrap();
        assert_eq!(list[0], MockOutcome::failure("GripperSlipped"));
        assert_eq!(
            list[1],
            MockOutcome::running_then(2, MockOutcome::success())
        );
        assert!(parse_outcome_list("sucess").is_err());
        assert!(parse_outcome_list("running:x").is_err());
    }
}
