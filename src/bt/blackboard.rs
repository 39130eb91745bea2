//! The blackboard: named entries shared by the nodes of a tree, one scope per
//! subtree instance with explicit remapping to the parent scope.

use std::collections::{BTreeMap, HashMap};
use std::sync::{Arc, Mutex, MutexGuard};

use super::ports::Value;

/// One scope of entries. A subtree's scope forwards remapped keys (and, with
/// auto-remapping, every key it does not hold itself) to its parent.
#[derive(Debug, Default)]
pub struct Blackboard {
    entries: Mutex<HashMap<String, Value>>,
    parent: Option<Arc<Blackboard>>,
    remap: HashMap<String, String>,
    auto_remap: bool,
}

impl Blackboard {
    /// A root scope with no parent.
    pub fn new() -> Arc<Self> {
        Arc::new(Blackboard::default())
    }

    /// A child scope: `remap` maps a local key to the parent's key.
    pub fn child(
        parent: &Arc<Blackboard>,
        remap: HashMap<String, String>,
        auto_remap: bool,
    ) -> Arc<Self> {
        Arc::new(Blackboard {
            entries: Mutex::new(HashMap::new()),
            parent: Some(parent.clone()),
            remap,
            auto_remap,
        })
    }

    fn lock(&self) -> MutexGuard<'_, HashMap<String, Value>> {
        // A panicking skill cannot leave the map half-written: every write is
        // a single insert, so a poisoned lock is still consistent.
        self.entries.lock().unwrap_or_else(|p| p.into_inner())
    }

    /// Where a key lives: in a parent (with the parent's key) or here.
    fn forward(&self, key: &str) -> Option<(&Arc<Blackboard>, String)> {
        let parent = self.parent.as_ref()?;
        if let Some(target) = self.remap.get(key) {
            return Some((parent, target.clone()));
        }
        if self.auto_remap && !self.lock().contains_key(key) {
            return Some((parent, key.to_string()));
        }
        None
    }

    pub fn get(&self, key: &str) -> Option<Value> {
        match self.forward(key) {
            Some((parent, target)) => parent.get(&target),
            None => self.lock().get(key).cloned(),
        }
    }

    pub fn contains(&self, key: &str) -> bool {
        self.get(key).is_some()
    }

    pub fn set(&self, key: &str, value: Value) {
        match self.forward(key) {
            Some((parent, target)) => parent.set(&target, value),
            None => {
                self.lock().insert(key.to_string(), value);
            }
        }
    }

    /// Sets an entry in this scope itself, never forwarding (used for a
    /// subtree's port defaults and literal port values).
    pub fn set_local(&self, key: &str, value: Value) {
        self.lock().insert(key.to_string(), value);
    }

    pub fn remove(&self, key: &str) -> Option<Value> {
        match self.forward(key) {
            Some((parent, target)) => parent.remove(&target),
            None => self.lock().remove(key),
        }
    }

    /// The entries held in this scope (not its parents'), sorted by key.
    pub fn snapshot(&self) -> BTreeMap<String, Value> {
        self.lock()
            .iter()
            .map(|(k, v)| (k.clone(), v.clone()))
            .collect()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn remapped_keys_reach_the_parent() {
        let root = Blackboard::new();
        let child = Blackboard::child(&root, [("out".into(), "result".into())].into(), false);
        child.set("out", Value::from(1));
        child.set("local", Value::from(2));
        assert_eq!(root.get("result"), Some(Value::from(1)));
        assert_eq!(root.get("local"), None);
        assert_eq!(child.get("local"), Some(Value::from(2)));
        root.set("result", Value::from(5));
        assert_eq!(child.get("out"), Some(Value::from(5)));
    }

    #[test]
    fn auto_remap_forwards_unknown_keys() {
        let root = Blackboard::new();
        root.set("a", Value::from(1));
        let child = Blackboard::child(&root, HashMap::new(), true);
        assert_eq!(child.get("a"), Some(Value::from(1)));
        child.set("b", Value::from(2));
        assert_eq!(root.get("b"), Some(Value::from(2)));
        child.set_local("c", Value::from(3));
        assert_eq!(root.get("c"), None);
        assert_eq!(child.get("c"), Some(Value::from(3)));
    }
}
