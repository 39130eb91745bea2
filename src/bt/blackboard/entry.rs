//! One blackboard entry and the rule that fixes its type: BehaviorTree.CPP's
//! strongly typed entries, over jamb's JSON-like values.

use std::fmt;

use crate::bt::ports::{PortType, Value};
use crate::bt::yaml::plain_scalar_value;

/// The kind of value an entry keeps once it is fixed. `Open` takes anything;
/// text leaves an entry open (BehaviorTree.CPP's generic string entries), any
/// other value, or a typed port bound to the entry, fixes it.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum EntryKind {
    Open,
    Bool,
    Int,
    Float,
    String,
    List,
    Map,
}

impl EntryKind {
    /// The kind a port of type `ty` fixes; `any` and named types (checked by
    /// name at load time) leave it to the first value written.
    pub fn of_port(ty: &PortType) -> EntryKind {
        match ty {
            PortType::Any | PortType::Named(_) => EntryKind::Open,
            PortType::Bool => EntryKind::Bool,
            PortType::Int => EntryKind::Int,
            PortType::Float => EntryKind::Float,
            PortType::String => EntryKind::String,
            PortType::List => EntryKind::List,
            PortType::Map => EntryKind::Map,
        }
    }

    /// The kind a value fixes when written to an open entry.
    fn of_value(value: &Value) -> EntryKind {
        match value {
            Value::Null | Value::String(_) => EntryKind::Open,
            Value::Bool(_) => EntryKind::Bool,
            Value::Number(n) if n.is_f64() => EntryKind::Float,
            Value::Number(_) => EntryKind::Int,
            Value::Array(_) => EntryKind::List,
            Value::Object(_) => EntryKind::Map,
        }
    }

    /// Whether `value` is of this kind as it stands.
    fn holds(self, value: &Value) -> bool {
        match (self, value) {
            (EntryKind::Open, _) | (_, Value::Null) => true,
            (EntryKind::String, Value::String(_)) => true,
            // An integer may feed a float entry, as it may feed a float port.
            (EntryKind::Float, Value::Number(_)) => true,
            (kind, v) => kind == EntryKind::of_value(v),
        }
    }

    pub fn name(self) -> &'static str {
        match self {
            EntryKind::Open => "any",
            EntryKind::Bool => "bool",
            EntryKind::Int => "int",
            EntryKind::Float => "float",
            EntryKind::String => "string",
            EntryKind::List => "list",
            EntryKind::Map => "map",
        }
    }
}

impl fmt::Display for EntryKind {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.name())
    }
}

/// A write refused because the entry's type is fixed to another kind.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[error("blackboard entry '{key}' holds {kind} values; it cannot take {value}")]
pub struct EntryTypeError {
    pub key: String,
    pub kind: EntryKind,
    pub value: Value,
}

/// An entry: its value (`None` while it only exists, created empty when a
/// tree that uses it is built), its fixed kind, and a sequence number bumped
/// on every write (BehaviorTree.CPP's `Entry::sequence_id`).
#[derive(Debug, Clone)]
pub struct Entry {
    pub value: Option<Value>,
    pub kind: EntryKind,
    pub sequence: u64,
}

impl Entry {
    pub fn empty(kind: EntryKind) -> Entry {
        Entry {
            value: None,
            kind,
            sequence: 0,
        }
    }

    /// Writes `value`, fixing an open entry's kind by it. A text written to
    /// an entry of another kind is read as that kind (`"42"` into an int);
    /// a whole float fits an int entry.
    pub fn write(&mut self, key: &str, value: Value) -> Result<(), EntryTypeError> {
        let value = if self.kind.holds(&value) {
            value
        } else {
            match self.convert(&value) {
                Some(v) => v,
                None => {
                    return Err(EntryTypeError {
                        key: key.to_string(),
                        kind: self.kind,
                        value,
                    })
                }
            }
        };
        if self.kind == EntryKind::Open {
            self.kind = EntryKind::of_value(&value);
        }
        self.value = Some(value);
        self.sequence += 1;
        Ok(())
    }

    /// Writes a text as [`write`](Self::write) would, reusing the text already held: a
    /// reason code written on every tick allocates nothing once it is there.
    pub fn write_text(&mut self, key: &str, text: &str) -> Result<(), EntryTypeError> {
        if !matches!(self.kind, EntryKind::Open | EntryKind::String) {
            return self.write(key, Value::String(text.to_string()));
        }
        match &mut self.value {
            Some(Value::String(held)) => {
                if held != text {
                    held.clear();
                    held.push_str(text);
                }
            }
            other => *other = Some(Value::String(text.to_string())),
        }
        self.sequence += 1;
        Ok(())
    }

    /// A value of another kind as this entry's kind, when it reads as one.
    fn convert(&self, value: &Value) -> Option<Value> {
        match (self.kind, value) {
            (EntryKind::Int, Value::Number(n)) => {
                let f = n.as_f64()?;
                (f.fract() == 0.0 && f.abs() < 9.0e15).then(|| Value::from(f as i64))
            }
            (_, Value::String(text)) => {
                let parsed = plain_scalar_value(text.trim());
                let fits = !parsed.is_string() && !parsed.is_null() && self.kind.holds(&parsed);
                fits.then_some(parsed)
            }
            _ => None,
        }
    }

    /// Fixes an open entry's kind by a port bound to it; an int entry that a
    /// float port uses becomes a float entry.
    pub fn declare(&mut self, kind: EntryKind) {
        match (self.kind, kind) {
            (_, EntryKind::Open) => {}
            (EntryKind::Open, k) if self.value.as_ref().is_none_or(|v| k.holds(v)) => self.kind = k,
            (EntryKind::Int, EntryKind::Float) => self.kind = EntryKind::Float,
            _ => {}
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use serde_json::json;

    fn entry(kind: EntryKind) -> Entry {
        Entry::empty(kind)
    }

    #[test]
    fn a_text_write_counts_and_keeps_the_kind_rules() {
        let mut e = entry(EntryKind::Open);
        e.write_text("k", "Slipped").unwrap();
        e.write_text("k", "Slipped").unwrap();
        e.write_text("k", "Missed").unwrap();
        assert_eq!((e.value.clone(), e.sequence), (Some(json!("Missed")), 3));
        assert_eq!(e.kind, EntryKind::Open);
        let mut typed = entry(EntryKind::Int);
        typed.write_text("k", "42").unwrap();
        assert_eq!(typed.value, Some(json!(42)));
        assert!(typed.write_text("k", "Hello!").is_err());
    }

    #[test]
    fn the_first_typed_write_fixes_the_kind() {
        let mut e = entry(EntryKind::Open);
        e.write("k", json!("42")).unwrap();
        assert_eq!(e.kind, EntryKind::Open, "text leaves an entry open");
        e.write("k", json!(42)).unwrap();
        assert_eq!(e.kind, EntryKind::Int);
        assert!(e.write("k", json!("hello")).is_err());
        assert!(e.write("k", json!(2.5)).is_err());
        assert!(e.write("k", json!([1])).is_err());
        assert_eq!(e.sequence, 2, "a refused write is not a write");
    }

    #[test]
    fn a_map_entry_refuses_text() {
        let mut e = entry(EntryKind::Open);
        e.write("point", json!({"x": 2, "y": 7})).unwrap();
        let err = e.write("point", json!("Hello!")).unwrap_err();
        assert_eq!(
            err.to_string(),
            "blackboard entry 'point' holds map values; it cannot take \"Hello!\""
        );
        assert_eq!(e.value, Some(json!({"x": 2, "y": 7})));
    }

    #[test]
    fn text_converts_into_a_typed_entry() {
        let mut e = entry(EntryKind::Int);
        e.write("k", json!("42")).unwrap();
        assert_eq!(e.value, Some(json!(42)));
        let mut f = entry(EntryKind::Float);
        f.write("k", json!("1.5")).unwrap();
        f.write("k", json!(2)).unwrap();
        assert_eq!(f.value, Some(json!(2)));
        assert_eq!(f.kind, EntryKind::Float);
        let mut b = entry(EntryKind::Bool);
        b.write("k", json!("true")).unwrap();
        assert_eq!(b.value, Some(json!(true)));
        assert!(b.write("k", json!("yes please")).is_err());
        let mut s = entry(EntryKind::String);
        assert!(s.write("k", json!(5)).is_err());
        s.write("k", json!("5")).unwrap();
    }

    #[test]
    fn a_whole_float_fits_an_int_entry() {
        let mut e = entry(EntryKind::Int);
        e.write("k", json!(3.0)).unwrap();
        assert_eq!(e.value, Some(json!(3)));
    }

    #[test]
    fn ports_fix_open_entries_and_widen_ints() {
        let mut e = entry(EntryKind::Open);
        e.declare(EntryKind::Int);
        assert_eq!(e.kind, EntryKind::Int);
        e.declare(EntryKind::Float);
        assert_eq!(e.kind, EntryKind::Float);
        e.declare(EntryKind::String);
        assert_eq!(
            e.kind,
            EntryKind::Float,
            "load-time checks report conflicts"
        );
        let mut held = entry(EntryKind::Open);
        held.write("k", json!("text")).unwrap();
        held.declare(EntryKind::Int);
        assert_eq!(held.kind, EntryKind::Open, "a value it does not hold");
    }
}
