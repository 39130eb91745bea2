//! YAML scenario files: a tree, mocks, initial entries and expectations.
//! See README.md "Tree tests" for the format.

use std::path::{Path, PathBuf};

use crate::bt::ports::Value;
use crate::bt::registry::Registry;
use crate::bt::status::Status;
use crate::bt::yaml::{parse_documents, YamlNode};

use super::harness::{TreeConvert, TreeTest};
use super::mock::MockOutcome;

/// The result of one scenario.
#[derive(Debug, Clone)]
pub struct ScenarioReport {
    pub file: String,
    pub passed: bool,
    /// Unmet expectations (or the error that stopped the scenario).
    pub problems: Vec<String>,
    /// The run's trace, one line per event.
    pub trace: Vec<String>,
}

const KEYS: [&str; 12] = [
    "tree",
    "inline",
    "main",
    "tick_ms",
    "tick_mode",
    "blackboard",
    "mocks",
    "max_ticks",
    "run_ticks",
    "enums",
    "expect",
    "description",
];
const EXPECT_KEYS: [&str; 10] = [
    "status",
    "statuses",
    "step_statuses",
    "ticks",
    "steps",
    "calls",
    "ticked",
    "halted",
    "order",
    "blackboard",
];

/// Every `*.yaml`/`*.yml` file under the paths (files are taken as given).
pub fn scenario_files(paths: &[PathBuf]) -> Vec<PathBuf> {
    fn walk(dir: &Path, out: &mut Vec<PathBuf>) {
        let Ok(entries) = std::fs::read_dir(dir) else {
            return;
        };
        let mut entries: Vec<PathBuf> = entries.filter_map(|e| e.ok().map(|e| e.path())).collect();
        entries.sort();
        for p in entries {
            if p.is_dir() {
                walk(&p, out);
            } else if p.extension().is_some_and(|e| e == "yaml" || e == "yml") {
                out.push(p);
            }
        }
    }
    let mut out = Vec::new();
    for p in paths {
        if p.is_dir() {
            walk(p, &mut out);
        } else {
            out.push(p.clone());
        }
    }
    out
}

/// Runs every scenario file under the paths.
pub fn run_scenarios(paths: &[PathBuf], registry: &Registry) -> Vec<ScenarioReport> {
    scenario_files(paths)
        .iter()
        .map(|f| run_scenario_file(f, registry))
        .collect()
}

/// Runs every scenario file under the paths on the tree `convert` makes of
/// each scenario's tree (for example its XML round trip).
pub fn run_scenarios_converted(
    paths: &[PathBuf],
    registry: &Registry,
    convert: TreeConvert,
) -> Vec<ScenarioReport> {
    scenario_files(paths)
        .iter()
        .map(|f| run_scenario_file_with(f, registry, Some(convert.clone())))
        .collect()
}

fn fail(file: &str, problem: String) -> ScenarioReport {
    ScenarioReport {
        file: file.to_string(),
        passed: false,
        problems: vec![problem],
        trace: Vec::new(),
    }
}

/// Runs one scenario file.
pub fn run_scenario_file(path: &Path, registry: &Registry) -> ScenarioReport {
    run_scenario_file_with(path, registry, None)
}

fn run_scenario_file_with(
    path: &Path,
    registry: &Registry,
    convert: Option<TreeConvert>,
) -> ScenarioReport {
    let label = path.display().to_string();
    let text = match std::fs::read_to_string(path) {
        Ok(t) => t,
        Err(e) => return fail(&label, format!("cannot read: {e}")),
    };
    let doc = match parse_documents(&text) {
        Ok(mut docs) if !docs.is_empty() => docs.remove(0),
        Ok(_) => return fail(&label, "the file is empty".into()),
        Err(e) => return fail(&label, format!("{label}:{e}")),
    };
    match Scenario::read(&doc, &label, convert) {
        Ok(s) => s.run(path, &label, registry),
        Err(e) => fail(&label, e),
    }
}

struct Scenario<'a> {
    doc: &'a YamlNode,
    tick_ms: u64,
    max_ticks: u64,
    /// Tick exactly this many times, whatever the root returns (a finished
    /// tree starts again), as a test calling BehaviorTree.CPP's `tickOnce`
    /// in turn does; `None` runs until the root stops running.
    run_ticks: Option<u64>,
    /// Each step is one root tick only (`tick_mode: exactly_once`), not a
    /// root tick re-ticked at once while woken (`once`, the default).
    exactly_once: bool,
    convert: Option<TreeConvert>,
}

fn at(label: &str, node: &YamlNode, message: impl std::fmt::Display) -> String {
    format!("{label}:{}: {message}", node.mark)
}

fn number(label: &str, node: &YamlNode, what: &str) -> Result<u64, String> {
    node.as_str()
        .and_then(|t| t.parse::<u64>().ok())
        .ok_or_else(|| at(label, node, format!("`{what}` must be a whole number")))
}

impl<'a> Scenario<'a> {
    fn read(doc: &'a YamlNode, label: &str, convert: Option<TreeConvert>) -> Result<Self, String> {
        let entries = doc
            .as_map()
            .ok_or_else(|| at(label, doc, "a scenario is a mapping"))?;
        for (k, _) in entries {
            let key = k.as_str().unwrap_or_default();
            if !KEYS.contains(&key) {
                return Err(at(
                    label,
                    k,
                    format!(
                        "unknown scenario key '{key}'{}",
                        crate::bt::loader::did_you_mean(key, KEYS)
                    ),
                ));
            }
        }
        let tick_ms = match doc.get("tick_ms") {
            Some(n) => number(label, n, "tick_ms")?,
            None => 10,
        };
        let max_ticks = match doc.get("max_ticks") {
            Some(n) => number(label, n, "max_ticks")?,
            None => 1000,
        };
        let run_ticks = doc
            .get("run_ticks")
            .map(|n| number(label, n, "run_ticks"))
            .transpose()?;
        let exactly_once = match doc.get("tick_mode") {
            None => false,
            Some(m) => match m.as_str() {
                Some("once") => false,
                Some("exactly_once") => true,
                _ => return Err(at(label, m, "`tick_mode` is once or exactly_once")),
            },
        };
        Ok(Scenario {
            doc,
            tick_ms,
            max_ticks,
            run_ticks,
            exactly_once,
            convert,
        })
    }

    fn run(&self, path: &Path, label: &str, registry: &Registry) -> ScenarioReport {
        match self.try_run(path, label, registry) {
            Ok(report) => report,
            Err(e) => fail(label, e),
        }
    }

    fn try_run(
        &self,
        path: &Path,
        label: &str,
        registry: &Registry,
    ) -> Result<ScenarioReport, String> {
        let dir = path.parent().unwrap_or(Path::new("."));
        let mut registry = registry.clone();
        // Names scripts may use as enums, as BehaviorTree.CPP's
        // `registerScriptingEnums` adds them; a tree run gets its enums from
        // the failure reasons the palette declares.
        if let Some(enums) = self.doc.get("enums") {
            let names = enums
                .as_seq()
                .ok_or_else(|| at(label, enums, "`enums` is a list of names"))?;
            for n in names {
                let name = n
                    .as_str()
                    .filter(|t| is_name(t))
                    .ok_or_else(|| at(label, n, "an enum is a name"))?;
                registry.add_enum(name);
            }
        }
        let mut builder = TreeTest::builder(registry.clone())
            .tick_duration(std::time::Duration::from_millis(self.tick_ms));
        if let Some(convert) = &self.convert {
            builder = builder.convert(convert.clone());
        }
        if let Some(main) = self.doc.get("main") {
            builder = builder.main(
                main.as_str()
                    .ok_or_else(|| at(label, main, "`main` is a tree name"))?,
            );
        }
        if let Some(bb) = self.doc.get("blackboard") {
            let entries = bb
                .as_map()
                .ok_or_else(|| at(label, bb, "`blackboard` maps entry names to values"))?;
            for (k, v) in entries {
                builder = builder.entry(k.as_str().unwrap_or_default(), v.to_value());
            }
        }
        if let Some(mocks) = self.doc.get("mocks") {
            let entries = mocks.as_map().ok_or_else(|| {
                at(
                    label,
                    mocks,
                    "`mocks` maps leaf names or kinds to outcome lists",
                )
            })?;
            for (k, v) in entries {
                let key = k
                    .as_str()
                    .ok_or_else(|| at(label, k, "a mock key is a name"))?;
                let items: Vec<&YamlNode> = match v.as_seq() {
                    Some(items) => items.iter().collect(),
                    None => vec![v],
                };
                if items.is_empty() {
                    return Err(at(
                        label,
                        v,
                        format!("mock '{key}' needs at least one outcome"),
                    ));
                }
                let outcomes = items
                    .iter()
                    .map(|o| MockOutcome::from_yaml(o).map_err(|e| at(label, o, e)))
                    .collect::<Result<Vec<_>, _>>()?;
                builder = builder.mock(key, outcomes);
            }
        }
        let mut test = match (self.doc.get("tree"), self.doc.get("inline")) {
            (Some(t), None) => {
                let rel = t.as_str().ok_or_else(|| at(label, t, "`tree` is a path"))?;
                builder.load_file(&dir.join(rel))?
            }
            (None, Some(doc)) => builder.load_document(doc, &format!("{label} (inline)"), dir)?,
            _ => {
                return Err(format!(
                    "{label}: give exactly one of `tree:` (a path) or `inline:` (a tree document)"
                ))
            }
        };
        let step: fn(&mut TreeTest) -> Status = if self.exactly_once {
            TreeTest::tick_exactly_once
        } else {
            TreeTest::tick
        };
        let status = match self.run_ticks {
            Some(n) => (0..n).fold(test.tree().status(), |_, _| step(&mut test)),
            None if self.exactly_once => test.run_exactly_once(self.max_ticks),
            None => test.run(self.max_ticks),
        };
        let problems = match self.doc.get("expect") {
            Some(expect) => self.check(expect, &test, status, label)?,
            None => Vec::new(),
        };
        let trace = test.trace_lines();
        Ok(ScenarioReport {
            file: label.to_string(),
            passed: problems.is_empty(),
            problems,
            trace,
        })
    }

    fn check(
        &self,
        expect: &YamlNode,
        test: &TreeTest,
        status: Status,
        label: &str,
    ) -> Result<Vec<String>, String> {
        let mut problems = Vec::new();
        let entries = expect
            .as_map()
            .ok_or_else(|| at(label, expect, "`expect` is a mapping"))?;
        let stats = test.stats();
        for (k, v) in entries {
            let key = k.as_str().unwrap_or_default();
            match key {
                "status" => {
                    let want = v.as_str().and_then(Status::parse).ok_or_else(|| {
                        at(label, v, "a status: success, failure, running, skipped")
                    })?;
                    if want != status {
                        problems.push(format!(
                            "status: expected {want}, got {status}{}",
                            reason_suffix(test)
                        ));
                    }
                }
                "statuses" | "step_statuses" => {
                    let want = v
                        .as_seq()
                        .ok_or_else(|| at(label, v, format!("`{key}` is a list")))?
                        .iter()
                        .map(|s| {
                            s.as_str()
                                .and_then(Status::parse)
                                .ok_or_else(|| at(label, s, "not a status"))
                        })
                        .collect::<Result<Vec<_>, _>>()?;
                    let got: &[Status] = if key == "statuses" {
                        &stats.root_statuses
                    } else {
                        test.step_statuses()
                    };
                    if want != got {
                        let fmt = |l: &[Status]| {
                            l.iter().map(|s| s.as_str()).collect::<Vec<_>>().join(", ")
                        };
                        problems.push(format!(
                            "{key}: expected [{}], got [{}]",
                            fmt(&want),
                            fmt(got)
                        ));
                    }
                }
                "ticks" | "steps" => {
                    let got = if key == "ticks" {
                        test.ticks()
                    } else {
                        test.step_statuses().len() as u64
                    };
                    let (min, max) = match (v.as_str(), v.get("min"), v.get("max")) {
                        (Some(_), _, _) => {
                            let n = number(label, v, key)?;
                            (n, n)
                        }
                        (None, min, max) => (
                            min.map(|m| number(label, m, "min"))
                                .transpose()?
                                .unwrap_or(0),
                            max.map(|m| number(label, m, "max"))
                                .transpose()?
                                .unwrap_or(u64::MAX),
                        ),
                    };
                    if got < min || got > max {
                        let want = if min == max {
                            format!("{min}")
                        } else {
                            format!("{min}..{max}")
                        };
                        problems.push(format!("{key}: expected {want}, got {got}"));
                    }
                }
                "calls" | "ticked" | "halted" => {
                    let counts = v
                        .as_map()
                        .ok_or_else(|| at(label, v, format!("`{key}` maps names to counts")))?;
                    for (name, count) in counts {
                        let name = name.as_str().unwrap_or_default();
                        let want = number(label, count, key)? as usize;
                        let got = match key {
                            "calls" => stats.calls(name),
                            "ticked" => stats.ticked(name),
                            _ => stats.halted(name),
                        };
                        if want != got {
                            problems.push(format!("{key}.{name}: expected {want}, got {got}"));
                        }
                    }
                }
                "order" => {
                    let want: Vec<String> = v
                        .as_seq()
                        .ok_or_else(|| at(label, v, "`order` is a list of names"))?
                        .iter()
                        .map(|n| n.as_str().unwrap_or_default().to_string())
                        .collect();
                    if !stats.started_in_order(&want) {
                        problems.push(format!(
                            "order: expected starts in the order [{}], leaves started: [{}]",
                            want.join(", "),
                            stats.leaf_start_names().join(", ")
                        ));
                    }
                }
                "blackboard" => {
                    let want = v
                        .as_map()
                        .ok_or_else(|| at(label, v, "`blackboard` maps entries to values"))?;
                    for (name, value) in want {
                        let name = name.as_str().unwrap_or_default();
                        let want_value = value.to_value();
                        let got = test.blackboard().get(name);
                        if !values_equal(got.as_ref(), &want_value) {
                            let got = got
                                .map(|g| g.to_string())
                                .unwrap_or_else(|| "nothing".into());
                            problems.push(format!(
                                "blackboard.{name}: expected {want_value}, got {got}"
                            ));
                        }
                    }
                }
                other => {
                    return Err(at(
                        label,
                        k,
                        format!(
                            "unknown expectation '{other}'{}",
                            crate::bt::loader::did_you_mean(other, EXPECT_KEYS)
                        ),
                    ));
                }
            }
        }
        Ok(problems)
    }
}

/// A word a script reads as a name: a letter or `_`, then letters, digits, `_`.
fn is_name(text: &str) -> bool {
    let mut chars = text.chars();
    chars.next().is_some_and(|c| c.is_alphabetic() || c == '_')
        && chars.all(|c| c.is_alphanumeric() || c == '_')
}

fn reason_suffix(test: &TreeTest) -> String {
    test.tree()
        .failure()
        .map(|f| format!(" ({f})"))
        .unwrap_or_default()
}

/// Numbers compare by value (1 equals 1.0); everything else structurally.
fn values_equal(got: Option<&Value>, want: &Value) -> bool {
    match (got, want) {
        (Some(Value::Number(a)), Value::Number(b)) => a.as_f64() == b.as_f64(),
        (Some(g), w) => g == w,
        (None, Value::Null) => true,
        (None, _) => false,
    }
}
