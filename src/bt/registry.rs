//! The node kinds a tree may use: their declarations (category, ports) and
//! the builders that make their behaviours.

use std::collections::BTreeMap;
use std::sync::Arc;

use super::blackboard::Blackboard;
use super::clock::Clock;
use super::leaf::{LeafContext, LeafFuture, PortBindings, Skill, SkillLeaf};
use super::node::{Behavior, NodeInfo, TreeNode};
use super::ports::PortSpec;
use super::script::Enums;
use super::status::Failure;

/// How a kind is written in a tree file and how many children it takes.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Category {
    /// A list of children, between `min` and `max` of them.
    Control { min: usize, max: Option<usize> },
    /// Exactly one `child`.
    Decorator,
    /// No children; ports only.
    Leaf,
    /// An instance of another tree (`SubTree: {id: Name}` or `Name: {...}`).
    SubTree,
}

impl Category {
    pub fn name(&self) -> &'static str {
        match self {
            Category::Control { .. } => "control",
            Category::Decorator => "decorator",
            Category::Leaf => "leaf",
            Category::SubTree => "subtree",
        }
    }
}

/// The part a node plays in a tree, as a reader tells nodes apart: a
/// category, with leaves split into conditions (questions) and actions.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, serde::Serialize, serde::Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum Role {
    Control,
    Decorator,
    Action,
    Condition,
    SubTree,
}

impl Role {
    pub const ALL: [Role; 5] = [
        Role::Control,
        Role::Decorator,
        Role::Action,
        Role::Condition,
        Role::SubTree,
    ];

    pub fn of(category: Category, condition: bool) -> Role {
        match category {
            Category::Control { .. } => Role::Control,
            Category::Decorator => Role::Decorator,
            Category::Leaf if condition => Role::Condition,
            Category::Leaf => Role::Action,
            Category::SubTree => Role::SubTree,
        }
    }

    /// The lowercase name, as in trace files and CSS classes.
    pub fn name(&self) -> &'static str {
        match self {
            Role::Control => "control",
            Role::Decorator => "decorator",
            Role::Action => "action",
            Role::Condition => "condition",
            Role::SubTree => "subtree",
        }
    }
}

/// The declaration of a node kind.
#[derive(Debug, Clone)]
pub struct NodeSpec {
    pub kind: String,
    pub category: Category,
    pub description: String,
    /// Ports (for built-ins, their parameters), in declaration order.
    pub ports: Vec<PortSpec>,
    /// Failure reasons the kind may report (documentation and schema).
    pub failures: Vec<String>,
    /// Accept any port name (mocks of kinds with no declaration).
    pub open_ports: bool,
    /// A condition leaf: its failure is an answer ("not yet"), not a fault.
    pub condition: bool,
}

impl NodeSpec {
    pub fn new(kind: &str, category: Category, description: &str) -> Self {
        NodeSpec {
            kind: kind.into(),
            category,
            description: description.into(),
            ports: Vec::new(),
            failures: Vec::new(),
            open_ports: false,
            condition: false,
        }
    }

    pub fn port(mut self, port: PortSpec) -> Self {
        self.ports.push(port);
        self
    }

    pub fn find_port(&self, name: &str) -> Option<&PortSpec> {
        self.ports.iter().find(|p| p.name == name)
    }
}

/// What a builder gets: the node's identity, its bound ports (defaults
/// filled in), its built children, and the scope it lives in.
pub struct BuildArgs {
    pub info: Arc<NodeInfo>,
    pub ports: PortBindings,
    pub children: Vec<TreeNode>,
    pub blackboard: Arc<Blackboard>,
    pub clock: Arc<dyn Clock>,
    /// The names scripts may use as enums.
    pub enums: Arc<Enums>,
}

/// Makes the behaviour of one node instance.
pub type Builder = Arc<dyn Fn(BuildArgs) -> Result<Box<dyn Behavior>, String> + Send + Sync>;

struct Entry {
    spec: NodeSpec,
    builder: Builder,
}

/// Failure reasons the engine itself reports.
pub const ENGINE_FAILURES: [&str; 16] = [
    "Failed",
    "InvalidStatus",
    "Panicked",
    "NoSkill",
    "MissingInput",
    "PortType",
    "InvalidParameter",
    "Inverted",
    "ForcedFailure",
    "Timeout",
    "AlwaysFailure",
    "ScriptError",
    "ConditionFalse",
    "FailureIf",
    "MockFailure",
    "QueueEmpty",
];

/// Status names as script enums (BehaviorTree.CPP spells them in capitals).
pub const STATUS_ENUMS: [&str; 5] = ["IDLE", "RUNNING", "SUCCESS", "FAILURE", "SKIPPED"];

/// The palette of node kinds.
#[derive(Clone, Default)]
pub struct Registry {
    kinds: BTreeMap<String, Arc<Entry>>,
    extra_enums: std::collections::BTreeSet<String>,
}

impl Registry {
    /// An empty registry (not even the built-in nodes).
    pub fn empty() -> Self {
        Registry::default()
    }

    /// The built-in controls, decorators and leaves.
    pub fn with_builtins() -> Self {
        let mut registry = Registry::empty();
        super::builtins::register(&mut registry);
        registry
    }

    /// Adds or replaces a kind.
    pub fn register(&mut self, spec: NodeSpec, builder: Builder) {
        self.kinds
            .insert(spec.kind.clone(), Arc::new(Entry { spec, builder }));
    }

    /// Adds an async skill: `factory` makes one skill object per leaf instance.
    pub fn register_skill<F>(&mut self, spec: NodeSpec, factory: F)
    where
        F: Fn() -> Box<dyn Skill> + Send + Sync + 'static,
    {
        let builder: Builder = Arc::new(move |args: BuildArgs| {
            Ok(Box::new(SkillLeaf::new(
                factory(),
                args.blackboard,
                args.ports,
                args.clock,
                args.info,
            )) as Box<dyn Behavior>)
        });
        self.register(spec, builder);
    }

    /// Adds a leaf kind known only from its declaration: trees using it load
    /// and validate, and the leaf fails with reason `NoSkill` when ticked.
    pub fn register_declared(&mut self, spec: NodeSpec) {
        let kind = spec.kind.clone();
        self.register_skill(spec, move || {
            let kind = kind.clone();
            Box::new(super::leaf::FnSkill(
                move |_ctx: LeafContext| -> LeafFuture {
                    let failure = Failure::new(
                        "NoSkill",
                        format!("no skill implementation is registered for leaf kind '{kind}'"),
                    );
                    Box::pin(async move { Err(failure) })
                },
            ))
        });
    }

    /// Adds a name scripts may use as an enum (e.g. a reason a mock reports).
    pub fn add_enum(&mut self, name: &str) {
        self.extra_enums.insert(name.to_string());
    }

    /// Every enum name: statuses, the engine's failure reasons, the reasons
    /// every kind declares, and added names.
    pub fn enums(&self) -> Enums {
        let mut enums: Enums = self.extra_enums.clone();
        enums.extend(STATUS_ENUMS.iter().map(|s| s.to_string()));
        enums.extend(ENGINE_FAILURES.iter().map(|s| s.to_string()));
        for entry in self.kinds.values() {
            enums.extend(entry.spec.failures.iter().cloned());
        }
        enums
    }

    pub fn spec(&self, kind: &str) -> Option<&NodeSpec> {
        self.kinds.get(kind).map(|e| &e.spec)
    }

    pub fn builder(&self, kind: &str) -> Option<&Builder> {
        self.kinds.get(kind).map(|e| &e.builder)
    }

    pub fn contains(&self, kind: &str) -> bool {
        self.kinds.contains_key(kind)
    }

    /// Every declaration, sorted by kind.
    pub fn specs(&self) -> impl Iterator<Item = &NodeSpec> {
        self.kinds.values().map(|e| &e.spec)
    }
}
