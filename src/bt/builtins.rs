//! Registration of the built-in node kinds (BehaviorTree.CPP v4's names and
//! parameters).

use std::sync::Arc;

use super::control::{
    Fallback, IfThenElse, Parallel, ParallelAll, ReactiveFallback, ReactiveSequence, Sequence,
    Switch, TryCatch, WhileDoElse, YieldingChain,
};
use super::decorator::{
    Delay, Element, EntryUpdated, ForceFailure, ForceSuccess, Inverter, KeepRunningUntilFailure,
    Loop, Precondition, QueueSource, Repeat, RetryUntilSuccessful, RunOnce, Timeout,
};
use super::leaf::{
    AlwaysFailure, AlwaysSuccess, Fail, PortBindings, ScriptCondition, ScriptLeaf, SetBlackboard,
    Sleep, UnsetBlackboard, WasEntryUpdated,
};
use super::node::{Behavior, TreeNode};
use super::param::{Param, StatusParam};
use super::ports::{entry_reference, PortSpec, PortType, PortValue, Value};
use super::registry::{BuildArgs, Builder, Category, NodeSpec, Registry};
use super::script::Script;
use super::status::{Failure, Status};

fn param<T: serde::de::DeserializeOwned + Clone>(
    ports: &PortBindings,
    name: &str,
) -> Result<Param<T>, String> {
    let value = ports
        .values
        .get(name)
        .ok_or_else(|| format!("parameter '{name}' is missing"))?;
    Param::from_port(name, value)
}

fn only_child(mut args: BuildArgs) -> Result<(TreeNode, BuildArgs), String> {
    if args.children.len() != 1 {
        return Err(format!(
            "needs exactly one child, has {}",
            args.children.len()
        ));
    }
    let child = args.children.remove(0);
    Ok((child, args))
}

/// What makes one node kind's behaviour.
type Build = fn(BuildArgs) -> Result<Box<dyn Behavior>, String>;

fn boxed<B: Behavior + 'static>(b: B) -> Result<Box<dyn Behavior>, String> {
    Ok(Box::new(b))
}

fn control(
    registry: &mut Registry,
    kind: &str,
    max: Option<usize>,
    description: &str,
    ports: Vec<PortSpec>,
    build: fn(BuildArgs) -> Result<Box<dyn Behavior>, String>,
) {
    let min = if max.is_some() { 2 } else { 1 };
    counted_control(registry, kind, (min, max), description, ports, build);
}

/// A control whose child count is `min..=max` (`max` None: no limit).
fn counted_control(
    registry: &mut Registry,
    kind: &str,
    (min, max): (usize, Option<usize>),
    description: &str,
    ports: Vec<PortSpec>,
    build: fn(BuildArgs) -> Result<Box<dyn Behavior>, String>,
) {
    let mut spec = NodeSpec::new(kind, Category::Control { min, max }, description);
    spec.ports = ports;
    registry.register(spec, Arc::new(build) as Builder);
}

fn decorator(
    registry: &mut Registry,
    kind: &str,
    description: &str,
    ports: Vec<PortSpec>,
    build: fn(BuildArgs) -> Result<Box<dyn Behavior>, String>,
) {
    let mut spec = NodeSpec::new(kind, Category::Decorator, description);
    spec.ports = ports;
    registry.register(spec, Arc::new(build) as Builder);
}

fn leaf(
    registry: &mut Registry,
    kind: &str,
    description: &str,
    ports: Vec<PortSpec>,
    build: fn(BuildArgs) -> Result<Box<dyn Behavior>, String>,
) {
    let mut spec = NodeSpec::new(kind, Category::Leaf, description);
    spec.ports = ports;
    registry.register(spec, Arc::new(build) as Builder);
}

fn int(name: &str, description: &str) -> PortSpec {
    PortSpec::input(name, PortType::Int).describe(description)
}

/// A script port's script (`code`, `if`; checked for syntax at load time).
fn literal_script(ports: &PortBindings, name: &str) -> Result<Script, String> {
    match ports.values.get(name) {
        Some(PortValue::Literal(Value::String(code))) => {
            Script::parse(code).map_err(|e| e.to_string())
        }
        _ => Err(format!("{name} must be a literal script")),
    }
}

/// The entry a port names, written `{key}` or `key` (`output_key`, `entry`).
fn entry_key(ports: &PortBindings, name: &str) -> Result<String, String> {
    match ports.values.get(name) {
        Some(PortValue::Entry(k)) => Ok(k.clone()),
        Some(PortValue::Literal(Value::String(s))) if !s.trim().is_empty() => {
            Ok(entry_reference(s, name).unwrap_or(s.trim()).to_string())
        }
        Some(PortValue::Literal(v @ (Value::Number(_) | Value::Bool(_)))) => Ok(v.to_string()),
        _ => Err(format!("{name} must name a blackboard entry")),
    }
}

/// The `entry` port of the nodes that watch an entry's updates.
fn watched_entry() -> PortSpec {
    PortSpec::input("entry", PortType::Any).describe("the entry to watch: key or {key}")
}

/// `SkipUnlessUpdated` and `WaitValueUpdate`: one behaviour, told what to
/// return while the entry is not updated.
fn entry_updated(a: BuildArgs, if_not_updated: Status) -> Result<Box<dyn Behavior>, String> {
    let key = entry_key(&a.ports, "entry")?;
    let (c, a) = only_child(a)?;
    boxed(EntryUpdated::new(c, key, if_not_updated, a.blackboard))
}

/// A status port (`else`, `if_empty`) and its default.
fn status_port(name: &str, default: &str, description: &str) -> PortSpec {
    PortSpec::input(name, PortType::String)
        .with_default(default)
        .describe(description)
}

fn status_param(ports: &PortBindings, name: &str) -> Result<StatusParam, String> {
    let value = ports
        .values
        .get(name)
        .ok_or_else(|| format!("parameter '{name}' is missing"))?;
    StatusParam::from_port(name, value)
}

/// `SwitchN`: N cases and a default, so exactly N + 1 children.
fn switch<const N: usize>(a: BuildArgs) -> Result<Box<dyn Behavior>, String> {
    if a.children.len() != N + 1 {
        return Err(format!(
            "needs {} children (one per case and a default), has {}",
            N + 1,
            a.children.len()
        ));
    }
    let variable = a
        .ports
        .values
        .get("variable")
        .cloned()
        .ok_or("variable is missing")?;
    let cases = (1..=N)
        .map(|i| match a.ports.values.get(&format!("case_{i}")) {
            None | Some(PortValue::Literal(Value::Null)) => None,
            Some(v) => Some(v.clone()),
        })
        .collect();
    boxed(Switch::new(a.children, variable, cases, a.blackboard))
}

fn switch_ports(n: usize) -> Vec<PortSpec> {
    let mut ports = vec![PortSpec::input("variable", PortType::Any)
        .describe("the value to match: an entry {key} (text, number or boolean)")];
    for i in 1..=n {
        ports.push(
            PortSpec::input(&format!("case_{i}"), PortType::String)
                .with_default(Value::Null)
                .describe(&format!(
                    "the value that selects child {i} (same text, or the same number)"
                )),
        );
    }
    ports
}

/// A loop over elements of one type, from a literal queue or an entry.
fn queue_loop(a: BuildArgs, element: Element) -> Result<Box<dyn Behavior>, String> {
    let source = match a.ports.values.get("queue") {
        Some(PortValue::Entry(key)) => QueueSource::Entry(key.clone()),
        Some(PortValue::Literal(v)) => QueueSource::Literal(element.queue(v)?),
        None => return Err("queue is missing".into()),
    };
    let if_empty = status_param(&a.ports, "if_empty")?;
    let value = a.ports.values.get("value").cloned();
    let (c, a) = only_child(a)?;
    boxed(Loop::new(
        c,
        element,
        source,
        value.as_ref(),
        if_empty,
        a.blackboard,
    ))
}

fn loop_ports(ty: PortType) -> Vec<PortSpec> {
    vec![
        PortSpec::input("queue", PortType::Any)
            .describe("the elements: a list, text like '1;2;3', or an entry {key} holding either"),
        status_port(
            "if_empty",
            "SUCCESS",
            "status when no element is left: SUCCESS, FAILURE or SKIPPED",
        ),
        PortSpec::output("value", ty).describe("the element the child is ticked with"),
    ]
}

/// Registers every built-in kind.
pub fn register(r: &mut Registry) {
    register_btcpp_extras(r);
    control(
        r,
        "Sequence",
        None,
        "Ticks children in order; fails at the first failure, resumes at the running child.",
        vec![],
        |a| boxed(Sequence::new(a.children)),
    );
    control(
        r,
        "SequenceWithMemory",
        None,
        "A Sequence that resumes at the failed child instead of starting over; yields between children.",
        vec![],
        |a| boxed(YieldingChain::sequence_with_memory(a.children)),
    );
    control(
        r,
        "AsyncSequence",
        None,
        "A Sequence that yields (Running, woken at once) after each child that succeeds at once.",
        vec![],
        |a| boxed(YieldingChain::async_sequence(a.children)),
    );
    control(
        r,
        "ReactiveSequence",
        None,
        "Re-ticks all children from the first on every tick; earlier children guard later ones.",
        vec![],
        |a| {
            // The first would yield again on every tick and halt the second,
            // which could never finish; BehaviorTree.CPP refuses such a tree too.
            let asyncs = a
                .children
                .iter()
                .filter(|c| c.info().kind == "AsyncSequence")
                .count();
            if asyncs > 1 {
                return Err(
                    "a ReactiveSequence cannot have more than one AsyncSequence child".into(),
                );
            }
            boxed(ReactiveSequence::new(a.children))
        },
    );
    control(
        r,
        "Fallback",
        None,
        "Tries children in order until one succeeds, resuming at the running child.",
        vec![],
        |a| boxed(Fallback::new(a.children)),
    );
    control(
        r,
        "AsyncFallback",
        None,
        "A Fallback that yields (Running, woken at once) after each child that fails at once.",
        vec![],
        |a| boxed(YieldingChain::async_fallback(a.children)),
    );
    control(
        r,
        "ReactiveFallback",
        None,
        "Re-ticks all children from the first on every tick until one does not fail.",
        vec![],
        |a| boxed(ReactiveFallback::new(a.children)),
    );
    control(
        r,
        "Parallel",
        None,
        "Ticks all children; succeeds at success_count successes, fails at failure_count failures.",
        vec![
            int("success_count", "successes needed; negative: all but n-1").with_default(-1),
            int(
                "failure_count",
                "failures that fail the node; negative: all but n-1",
            )
            .with_default(1),
        ],
        |a| {
            let s = param(&a.ports, "success_count")?;
            let f = param(&a.ports, "failure_count")?;
            boxed(Parallel::new(a.children, s, f, a.blackboard))
        },
    );
    control(
        r,
        "ParallelAll",
        None,
        "Ticks all children until all finish; fails if at least max_failures failed.",
        vec![int(
            "max_failures",
            "failures that fail the node; negative: all but n-1",
        )
        .with_default(1)],
        |a| {
            let m = param(&a.ports, "max_failures")?;
            boxed(ParallelAll::new(a.children, m, a.blackboard))
        },
    );
    control(
        r,
        "IfThenElse",
        Some(3),
        "[condition, then, else?]: runs then or else by the condition's result.",
        vec![],
        |a| boxed(IfThenElse::new(a.children)),
    );
    control(
        r,
        "WhileDoElse",
        Some(3),
        "[condition, do, else?]: re-checks the condition every tick and switches branch.",
        vec![],
        |a| boxed(WhileDoElse::new(a.children)),
    );

    decorator(r, "Inverter", "Swaps Success and Failure.", vec![], |a| {
        let (c, _) = only_child(a)?;
        boxed(Inverter::new(c))
    });
    decorator(
        r,
        "ForceSuccess",
        "Succeeds whenever the child finishes.",
        vec![],
        |a| {
            let (c, _) = only_child(a)?;
            boxed(ForceSuccess::new(c))
        },
    );
    decorator(
        r,
        "ForceFailure",
        "Fails whenever the child finishes.",
        vec![],
        |a| {
            let (c, _) = only_child(a)?;
            boxed(ForceFailure::new(c))
        },
    );
    decorator(
        r,
        "RetryUntilSuccessful",
        "Retries a failing child up to num_attempts times (-1: forever).",
        vec![int("num_attempts", "attempts in all; -1 for no limit")],
        |a| {
            let n = param(&a.ports, "num_attempts")?;
            let (c, a) = only_child(a)?;
            boxed(RetryUntilSuccessful::new(c, n, a.blackboard))
        },
    );
    decorator(
        r,
        "Repeat",
        "Repeats a succeeding child num_cycles times (-1: forever).",
        vec![int("num_cycles", "successful cycles; -1 for no limit")],
        |a| {
            let n = param(&a.ports, "num_cycles")?;
            let (c, a) = only_child(a)?;
            boxed(Repeat::new(c, n, a.blackboard))
        },
    );
    decorator(
        r,
        "Timeout",
        "Halts the child and fails with Timeout after msec milliseconds.",
        vec![int("msec", "time limit in milliseconds")],
        |a| {
            let n = param(&a.ports, "msec")?;
            let (c, a) = only_child(a)?;
            boxed(Timeout::new(c, n, a.blackboard))
        },
    );
    decorator(
        r,
        "Delay",
        "Waits delay_msec milliseconds before ticking the child.",
        vec![int("delay_msec", "delay in milliseconds")],
        |a| {
            let n = param(&a.ports, "delay_msec")?;
            let (c, a) = only_child(a)?;
            boxed(Delay::new(c, n, a.blackboard))
        },
    );
    decorator(
        r,
        "RunOnce",
        "Runs the child to completion once; then skips (or repeats its result).",
        vec![PortSpec::input("then_skip", PortType::Bool)
            .with_default(true)
            .describe("skip after the first run instead of returning its result")],
        |a| {
            let then_skip = match a.ports.values.get("then_skip") {
                Some(PortValue::Literal(Value::Bool(b))) => *b,
                _ => return Err("then_skip must be a literal true or false".into()),
            };
            let (c, _) = only_child(a)?;
            boxed(RunOnce::new(c, then_skip))
        },
    );
    decorator(
        r,
        "KeepRunningUntilFailure",
        "Keeps restarting a succeeding child; fails when it fails.",
        vec![],
        |a| {
            let (c, _) = only_child(a)?;
            boxed(KeepRunningUntilFailure::new(c))
        },
    );

    leaf(r, "AlwaysSuccess", "Succeeds.", vec![], |_| {
        boxed(AlwaysSuccess)
    });
    leaf(
        r,
        "AlwaysFailure",
        "Fails with reason AlwaysFailure.",
        vec![],
        |_| boxed(AlwaysFailure),
    );
    leaf(
        r,
        "Fail",
        "Fails with the reason `reason` (a code such as DoorClosesByItself) and `message`.",
        vec![
            PortSpec::input("reason", PortType::String).describe("the failure reason code"),
            PortSpec::input("message", PortType::String)
                .describe("what happened, for people (default: the reason)")
                .with_default(Value::String(String::new())),
        ],
        |a| {
            let literal = |name: &str| match a.ports.values.get(name) {
                Some(PortValue::Literal(Value::String(s))) => Ok(s.clone()),
                None => Ok(String::new()),
                Some(_) => Err(format!("{name} must be a literal string")),
            };
            let reason = literal("reason")?;
            let message = literal("message")?;
            if reason.is_empty() || reason.chars().any(char::is_whitespace) {
                return Err("reason must be one word, a code such as DoorClosesByItself".into());
            }
            let failure = if message.is_empty() {
                Failure::code(reason)
            } else {
                Failure::new(reason, message)
            };
            boxed(Fail { failure })
        },
    );
    leaf(
        r,
        "Sleep",
        "Runs for msec milliseconds, then succeeds.",
        vec![int("msec", "duration in milliseconds")],
        |a| {
            let n = param(&a.ports, "msec")?;
            boxed(Sleep::new(n, a.blackboard))
        },
    );
    leaf(
        r,
        "SetBlackboard",
        "Writes value to the entry output_key.",
        vec![
            // Any: the port names an entry whose type the value decides.
            PortSpec::input("output_key", PortType::Any)
                .describe("the entry to write: {key} or key"),
            PortSpec::input("value", PortType::Any)
                .describe("a literal, or {key} to copy another entry"),
        ],
        |a| {
            let key = entry_key(&a.ports, "output_key")?;
            let value = a
                .ports
                .values
                .get("value")
                .cloned()
                .ok_or("value is missing")?;
            boxed(SetBlackboard::new(key, value, a.blackboard))
        },
    );
    leaf(
        r,
        "UnsetBlackboard",
        "Removes the entry key (it may not exist), then succeeds.",
        vec![PortSpec::input("key", PortType::Any).describe("the entry to remove: {key} or key")],
        |a| {
            let key = entry_key(&a.ports, "key")?;
            boxed(UnsetBlackboard::new(key, a.blackboard))
        },
    );

    leaf(r, "Script", "Runs a script over the blackboard, then succeeds (fails with ScriptError on a run-time error).",
        vec![PortSpec::input("code", PortType::Named("script".into())).describe("statements separated by ';'")],
        |a| {
            let script = literal_script(&a.ports, "code")?;
            boxed(ScriptLeaf::new(script, a.blackboard, a.enums))
        });
    leaf(
        r,
        "ScriptCondition",
        "Succeeds when the expression is true; fails with ConditionFalse when false.",
        vec![PortSpec::input("code", PortType::Named("script".into()))
            .describe("a boolean expression")],
        |a| {
            let script = literal_script(&a.ports, "code")?;
            boxed(ScriptCondition::new(script, a.blackboard, a.enums))
        },
    );

    let mut subtree = NodeSpec::new("SubTree", Category::SubTree,
        "An instance of another tree with its own blackboard scope; its ports remap to this tree's entries.");
    subtree.ports = vec![
        PortSpec::input("id", PortType::String).describe("the tree to instantiate"),
        PortSpec::input("_autoremap", PortType::Bool)
            .with_default(false)
            .describe("share every entry of the same name with the parent"),
    ];
    r.register(
        subtree,
        Arc::new(|_| Err("SubTree nodes are built by the loader".to_string())) as Builder,
    );
}

/// The built-ins BehaviorTree.CPP added beyond the classic set: switches,
/// loops over queues, `Precondition` and `TryCatch`.
fn register_btcpp_extras(r: &mut Registry) {
    let switches: [(usize, Build); 5] = [
        (2, switch::<2>),
        (3, switch::<3>),
        (4, switch::<4>),
        (5, switch::<5>),
        (6, switch::<6>),
    ];
    for (n, build) in switches {
        counted_control(
            r,
            &format!("Switch{n}"),
            (n + 1, Some(n + 1)),
            &format!(
                "[case_1 .. case_{n}, default]: ticks the child of the first case equal to variable, \
                 else the last; a running child is halted when the match changes."
            ),
            switch_ports(n),
            build,
        );
    }
    counted_control(
        r,
        "TryCatch",
        (2, None),
        "[try..., catch]: runs the try children as a Sequence; when one fails, runs the last \
         child as cleanup and fails.",
        vec![PortSpec::input("catch_on_halt", PortType::Bool)
            .with_default(false)
            .describe("also run the catch child when halted during the try block")],
        |a| {
            if a.children.len() < 2 {
                return Err("needs at least 2 children (try and catch)".into());
            }
            let catch_on_halt = param(&a.ports, "catch_on_halt")?;
            boxed(TryCatch::new(a.children, catch_on_halt, a.blackboard))
        },
    );
    decorator(
        r,
        "Precondition",
        "Ticks the child if the script `if` is true, else returns `else`; not checked again \
         while the child runs.",
        vec![
            PortSpec::input("if", PortType::Named("script".into()))
                .describe("a boolean expression"),
            status_port(
                "else",
                "FAILURE",
                "status when the condition is false: FAILURE, SUCCESS, SKIPPED or RUNNING",
            ),
        ],
        |a| {
            let condition = literal_script(&a.ports, "if")?;
            let otherwise = status_param(&a.ports, "else")?;
            let (c, a) = only_child(a)?;
            boxed(Precondition::new(
                c,
                condition,
                otherwise,
                a.blackboard,
                a.enums,
            ))
        },
    );
    register_update_watchers(r);
    let loops: [(&str, PortType, Build); 4] = [
        ("LoopInt", PortType::Int, |a| queue_loop(a, Element::Int)),
        ("LoopDouble", PortType::Float, |a| {
            queue_loop(a, Element::Double)
        }),
        ("LoopString", PortType::String, |a| {
            queue_loop(a, Element::String)
        }),
        ("LoopBool", PortType::Bool, |a| queue_loop(a, Element::Bool)),
    ];
    for (kind, ty, build) in loops {
        decorator(
            r,
            kind,
            &format!(
                "Ticks the child once per element of queue ({ty}), written to value first; \
                 then returns if_empty. Fails when the child fails."
            ),
            loop_ports(ty),
            build,
        );
    }
}

/// The nodes that react to an entry's writes (its sequence number).
fn register_update_watchers(r: &mut Registry) {
    let mut was_updated = NodeSpec::new(
        "WasEntryUpdated",
        Category::Leaf,
        "Succeeds when the entry was written since this node last looked; fails with \
         ConditionFalse otherwise (or when it does not exist).",
    );
    was_updated.ports = vec![watched_entry()];
    was_updated.condition = true;
    r.register(
        was_updated,
        Arc::new(|a: BuildArgs| {
            let key = entry_key(&a.ports, "entry")?;
            boxed(WasEntryUpdated::new(key, a.blackboard))
        }) as Builder,
    );
    decorator(
        r,
        "SkipUnlessUpdated",
        "Ticks the child when the entry was written since the node last looked, else returns \
         SKIPPED; a running child is ticked on.",
        vec![watched_entry()],
        |a| entry_updated(a, Status::Skipped),
    );
    decorator(
        r,
        "WaitValueUpdate",
        "Returns RUNNING until the entry is written (since the node last looked), then ticks \
         the child; a running child is ticked on.",
        vec![watched_entry()],
        |a| entry_updated(a, Status::Running),
    );
}
