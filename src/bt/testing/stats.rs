//! Counters over a run: starts, ticks and halts per node, starts in order,
//! and the root status after each tick.

use std::sync::Arc;

use crate::bt::node::NodeInfo;
use crate::bt::status::Status;
use crate::bt::trace::{Observer, TraceEvent};

#[derive(Default)]
pub struct RunStats {
    /// Every node that was ticked at least once, by id.
    pub nodes: Vec<Option<Arc<NodeInfo>>>,
    pub starts: Vec<usize>,
    pub ticks: Vec<usize>,
    pub halts: Vec<usize>,
    /// Node ids in the order they were started.
    pub start_order: Vec<usize>,
    pub root_statuses: Vec<Status>,
    pub events: Vec<TraceEvent>,
}

impl RunStats {
    fn slot(&mut self, node: &Arc<NodeInfo>) -> usize {
        let id = node.id;
        if id >= self.nodes.len() {
            self.nodes.resize(id + 1, None);
            self.starts.resize(id + 1, 0);
            self.ticks.resize(id + 1, 0);
            self.halts.resize(id + 1, 0);
        }
        self.nodes[id] = Some(node.clone());
        id
    }

    /// The nodes a key names: instances named so explicitly if there are any,
    /// else every node of that kind or instance name.
    pub fn matching(&self, key: &str) -> Vec<usize> {
        let known = || {
            self.nodes
                .iter()
                .enumerate()
                .filter_map(|(i, n)| n.as_ref().map(|n| (i, n)))
        };
        let named: Vec<usize> = known()
            .filter(|(_, n)| n.named && n.name == key)
            .map(|(i, _)| i)
            .collect();
        if !named.is_empty() {
            return named;
        }
        known()
            .filter(|(_, n)| n.kind == key || n.name == key)
            .map(|(i, _)| i)
            .collect()
    }

    fn matches(&self, key: &str, id: usize) -> bool {
        self.matching(key).contains(&id)
    }

    fn sum(&self, counts: &[usize], key: &str) -> usize {
        self.matching(key).iter().map(|&i| counts[i]).sum()
    }

    pub fn calls(&self, key: &str) -> usize {
        self.sum(&self.starts, key)
    }

    pub fn ticked(&self, key: &str) -> usize {
        self.sum(&self.ticks, key)
    }

    pub fn halted(&self, key: &str) -> usize {
        self.sum(&self.halts, key)
    }

    /// Whether `keys` occur in this relative order among all starts.
    pub fn started_in_order(&self, keys: &[String]) -> bool {
        let mut want = keys.iter().peekable();
        for &id in &self.start_order {
            if let Some(k) = want.peek() {
                if self.matches(k, id) {
                    want.next();
                }
            }
        }
        want.peek().is_none()
    }

    /// Names of started leaves in order, for messages.
    pub fn leaf_start_names(&self) -> Vec<String> {
        self.start_order
            .iter()
            .filter_map(|&i| self.nodes[i].as_ref())
            .filter(|n| n.is_leaf)
            .map(|n| n.name.clone())
            .collect()
    }
}

impl Observer for RunStats {
    fn on_event(&mut self, event: &TraceEvent) {
        let id = self.slot(&event.node);
        if event.halted {
            self.halts[id] += 1;
        }
        self.events.push(event.clone());
    }

    fn on_node_tick(&mut self, node: &Arc<NodeInfo>, before: Status) {
        let id = self.slot(node);
        self.ticks[id] += 1;
        if before != Status::Running {
            self.starts[id] += 1;
            self.start_order.push(id);
        }
    }

    fn on_root_tick(&mut self, _tick: u64, status: Status) {
        self.root_statuses.push(status);
    }
}
