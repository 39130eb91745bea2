//! The blackboard: named entries shared by the nodes of a tree, one scope per
//! subtree instance with explicit remapping to the parent scope.
//!
//! Keys follow BehaviorTree.CPP 4.10: `@key` names the root scope's entry
//! from any depth, and `_key` stays in its scope even when auto-remapping.

mod entry;

pub use entry::{EntryKind, EntryTypeError};

use std::collections::{BTreeMap, HashMap};
use std::sync::{Arc, Mutex, MutexGuard};

use super::ports::{PortType, Value};
use entry::Entry;

type Entries = HashMap<String, Entry>;

/// One scope of entries. A subtree's scope forwards remapped keys (and, with
/// auto-remapping, every public key it does not hold itself) to its parent.
#[derive(Debug, Default)]
pub struct Blackboard {
    entries: Mutex<Entries>,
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

    fn lock(&self) -> MutexGuard<'_, Entries> {
        // A panicking skill cannot leave the map half-written: every write is
        // a single insert, so a poisoned lock is still consistent.
        self.entries.lock().unwrap_or_else(|p| p.into_inner())
    }

    fn root(&self) -> &Blackboard {
        let mut scope = self;
        while let Some(parent) = &scope.parent {
            scope = parent;
        }
        scope
    }

    /// Runs `f` on the map that holds `key` (following `@`, remaps and
    /// auto-remapping) with the key as that map names it. Borrows only: no
    /// key is copied on the way.
    fn with<R>(&self, key: &str, f: impl FnOnce(&mut Entries, &str) -> R) -> R {
        if let Some(rooted) = key.strip_prefix('@') {
            return self.root().with_here(rooted, f);
        }
        if let Some(parent) = &self.parent {
            if let Some(target) = self.remap.get(key) {
                return parent.with(target, f);
            }
            if self.auto_remap && !key.starts_with('_') && !self.lock().contains_key(key) {
                return parent.with(key, f);
            }
        }
        f(&mut self.lock(), key)
    }

    fn with_here<R>(&self, key: &str, f: impl FnOnce(&mut Entries, &str) -> R) -> R {
        f(&mut self.lock(), key)
    }

    /// The entry's value; `None` when it is not set (absent, or created
    /// empty by a port that names it).
    pub fn get(&self, key: &str) -> Option<Value> {
        self.with(key, |m, k| m.get(k).and_then(|e| e.value.clone()))
    }

    /// Whether the entry holds a value.
    pub fn contains(&self, key: &str) -> bool {
        self.with(key, |m, k| m.get(k).is_some_and(|e| e.value.is_some()))
    }

    /// Whether the entry exists, even empty: a script may assign it with `=`.
    pub fn exists(&self, key: &str) -> bool {
        self.with(key, |m, k| m.contains_key(k))
    }

    /// Writes an entry, creating it if needed. Refused when the entry's type
    /// is fixed to another kind (see [`EntryKind`]).
    pub fn set(&self, key: &str, value: Value) -> Result<(), EntryTypeError> {
        self.with(key, |m, k| write(m, k, value))
    }

    /// [`set`](Self::set) of a text, without allocating when the entry already holds a
    /// text (the engine writes each failing node's reason code this way).
    pub fn set_text(&self, key: &str, text: &str) -> Result<(), EntryTypeError> {
        self.with(key, |m, k| match m.get_mut(k) {
            Some(e) => e.write_text(k, text),
            None => write(m, k, Value::String(text.to_string())),
        })
    }

    /// Sets an entry in this scope itself, never forwarding (used for a
    /// subtree's port defaults and literal port values).
    pub fn set_local(&self, key: &str, value: Value) -> Result<(), EntryTypeError> {
        write(&mut self.lock(), key, value)
    }

    /// Creates the entry empty if it does not exist, as BehaviorTree.CPP does
    /// for every entry a port names when the tree is built, and fixes its
    /// kind by the port's type.
    pub fn declare(&self, key: &str, ty: &PortType) {
        let kind = EntryKind::of_port(ty);
        self.with(key, |m, k| match m.get_mut(k) {
            Some(e) => e.declare(kind),
            None => {
                m.insert(k.to_string(), Entry::empty(kind));
            }
        });
    }

    /// The entry's fixed kind, when it exists.
    pub fn kind(&self, key: &str) -> Option<EntryKind> {
        self.with(key, |m, k| m.get(k).map(|e| e.kind))
    }

    /// How many times the entry was written (0 while empty); `None` when it
    /// does not exist. Nodes compare it to see whether an entry was updated.
    pub fn sequence(&self, key: &str) -> Option<u64> {
        self.with(key, |m, k| m.get(k).map(|e| e.sequence))
    }

    pub fn remove(&self, key: &str) -> Option<Value> {
        self.with(key, |m, k| m.remove(k).and_then(|e| e.value))
    }

    /// The entries held in this scope (not its parents') that are set,
    /// sorted by key.
    pub fn snapshot(&self) -> BTreeMap<String, Value> {
        self.lock()
            .iter()
            .filter_map(|(k, e)| Some((k.clone(), e.value.clone()?)))
            .collect()
    }
}

/// Writes into a scope's map; the key is copied only when the entry is new.
fn write(map: &mut Entries, key: &str, value: Value) -> Result<(), EntryTypeError> {
    match map.get_mut(key) {
        Some(e) => e.write(key, value),
        None => {
            let mut e = Entry::empty(EntryKind::Open);
            e.write(key, value)?;
            map.insert(key.to_string(), e);
            Ok(())
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn v(n: i64) -> Value {
        Value::from(n)
    }

    #[test]
    fn remapped_keys_reach_the_parent() {
        let root = Blackboard::new();
        let child = Blackboard::child(&root, [("out".into(), "result".into())].into(), false);
        child.set("out", v(1)).unwrap();
        child.set("local", v(2)).unwrap();
        assert_eq!(root.get("result"), Some(v(1)));
        assert_eq!(root.get("local"), None);
        assert_eq!(child.get("local"), Some(v(2)));
        root.set("result", v(5)).unwrap();
        assert_eq!(child.get("out"), Some(v(5)));
    }

    #[test]
    fn auto_remap_forwards_unknown_keys() {
        let root = Blackboard::new();
        root.set("a", v(1)).unwrap();
        let child = Blackboard::child(&root, HashMap::new(), true);
        assert_eq!(child.get("a"), Some(v(1)));
        child.set("b", v(2)).unwrap();
        assert_eq!(root.get("b"), Some(v(2)));
        child.set_local("c", v(3)).unwrap();
        assert_eq!(root.get("c"), None);
        assert_eq!(child.get("c"), Some(v(3)));
    }

    #[test]
    fn private_keys_stay_in_an_auto_remapped_scope() {
        let root = Blackboard::new();
        root.set("_secret", v(1)).unwrap();
        let child = Blackboard::child(&root, HashMap::new(), true);
        assert_eq!(child.get("_secret"), None);
        child.set("_mine", v(2)).unwrap();
        assert!(!root.exists("_mine"));
        assert_eq!(child.get("_mine"), Some(v(2)));
        assert_eq!(root.get("_secret"), Some(v(1)));
    }

    #[test]
    fn at_names_the_root_from_any_depth() {
        let root = Blackboard::new();
        let mid = Blackboard::child(&root, HashMap::new(), false);
        let leaf = Blackboard::child(&mid, HashMap::new(), false);
        leaf.set("@answer", v(42)).unwrap();
        assert_eq!(root.get("answer"), Some(v(42)));
        assert_eq!(mid.get("answer"), None);
        assert_eq!(leaf.get("@answer"), Some(v(42)));
        // A remap to `@key` reaches the root as well.
        let remapped = Blackboard::child(&mid, [("x".into(), "@answer".into())].into(), false);
        assert_eq!(remapped.get("x"), Some(v(42)));
    }

    #[test]
    fn declared_entries_exist_empty_and_typed() {
        let root = Blackboard::new();
        let child = Blackboard::child(&root, [("out".into(), "result".into())].into(), false);
        child.declare("out", &PortType::Int);
        assert!(root.exists("result"));
        assert!(!root.contains("result"));
        assert_eq!(root.get("result"), None);
        assert_eq!(root.sequence("result"), Some(0));
        assert_eq!(root.kind("result"), Some(EntryKind::Int));
        assert!(child.set("out", Value::from("Hello!")).is_err());
        child.set("out", v(7)).unwrap();
        assert_eq!(root.sequence("result"), Some(1));
        assert!(!root.snapshot().contains_key("missing"));
    }

    #[test]
    fn every_write_bumps_the_sequence() {
        let bb = Blackboard::new();
        assert_eq!(bb.sequence("a"), None);
        bb.set("a", v(1)).unwrap();
        bb.set("a", v(1)).unwrap();
        assert_eq!(bb.sequence("a"), Some(2));
        assert!(bb.set("a", Value::from("one")).is_err());
        assert_eq!(bb.sequence("a"), Some(2));
        assert_eq!(bb.get("a"), Some(v(1)));
    }
}
