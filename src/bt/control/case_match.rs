//! When a `Switch` case matches its variable, by BehaviorTree.CPP's rules:
//! the same text, or two texts that both read whole as numbers and are
//! equal within a float's epsilon (`"5"` matches `"5.0"`, `"5abc"` and
//! `"5 "` match nothing but themselves).
//!
//! BehaviorTree.CPP reads an entry as text before comparing; jamb's entries
//! are typed, so a number is compared by value and a boolean matches both
//! `true`/`false` and `1`/`0` (BehaviorTree.CPP's booleans are integers and
//! would match only `1`/`0`). Script enums are names in jamb, so an enum
//! matches by its name, which is the text rule.

use crate::bt::ports::Value;

/// What a switch variable or a case holds, ready to compare.
#[derive(Debug, Clone, PartialEq)]
pub struct CaseValue {
    text: String,
    number: Option<f64>,
}

impl CaseValue {
    /// A text as written (a case literal, or a text entry).
    pub fn text(text: &str) -> Self {
        CaseValue {
            text: text.to_string(),
            number: whole_number(text),
        }
    }

    /// An entry's value; `None` for values a case cannot name (lists, maps,
    /// `null`), which BehaviorTree.CPP cannot read as text either.
    pub fn of(value: &Value) -> Option<Self> {
        match value {
            Value::String(s) => Some(CaseValue::text(s)),
            Value::Number(n) => Some(CaseValue {
                text: n.to_string(),
                number: n.as_f64(),
            }),
            Value::Bool(b) => Some(CaseValue {
                text: b.to_string(),
                number: Some(if *b { 1.0 } else { 0.0 }),
            }),
            Value::Null | Value::Array(_) | Value::Object(_) => None,
        }
    }

    pub fn matches(&self, other: &CaseValue) -> bool {
        if self.text == other.text {
            return true;
        }
        match (self.number, other.number) {
            (Some(a), Some(b)) => (a - b).abs() <= f64::from(f32::EPSILON),
            _ => false,
        }
    }
}

/// The number a text is, when all of it is one (no sign `+`, no spaces, as
/// C++'s `from_chars` reads numbers).
fn whole_number(text: &str) -> Option<f64> {
    if text.starts_with('+') {
        return None;
    }
    text.parse::<f64>().ok()
}

#[cfg(test)]
mod tests {
    use super::*;
    use serde_json::json;

    fn texts(a: &str, b: &str) -> bool {
        CaseValue::text(a).matches(&CaseValue::text(b))
    }

    #[test]
    fn btcpp_string_equality() {
        // BehaviorTree.CPP tests/gtest_switch.cpp, SwitchStringEquality.RejectsTrailingCharacters
        assert!(texts("5", "5"));
        assert!(texts("5", "5.0"));
        assert!(texts("42", "42"));
        assert!(texts("-7", "-7"));
        assert!(!texts("5abc", "5"));
        assert!(!texts("42xxxx", "42"));
        assert!(!texts("1.0junk", "1.0"));
        assert!(!texts("5 ", "5"));
        assert!(!texts("none", "1"));
    }

    #[test]
    fn texts_that_are_not_plain_numbers() {
        assert!(texts("hello", "hello"));
        assert!(!texts("Hello", "hello"));
        assert!(!texts("+5", "5"), "from_chars reads no '+'");
        assert!(!texts("nan", "NaN"));
        assert!(
            !texts("inf", "infinity"),
            "infinite values are never within epsilon"
        );
        assert!(texts("", ""));
    }

    #[test]
    fn typed_entries() {
        let case = |t: &str| CaseValue::text(t);
        let entry = |v: Value| CaseValue::of(&v).unwrap();
        assert!(entry(json!(42)).matches(&case("42")));
        assert!(entry(json!(42.0)).matches(&case("42")));
        assert!(entry(json!(0.1 + 0.2)).matches(&case("0.3")));
        assert!(!entry(json!(42)).matches(&case("42.5")));
        assert!(entry(json!(true)).matches(&case("true")));
        assert!(entry(json!(true)).matches(&case("1")));
        assert!(!entry(json!(false)).matches(&case("1")));
        assert!(entry(json!("GripperSlipped")).matches(&case("GripperSlipped")));
        assert_eq!(CaseValue::of(&json!([1])), None);
        assert_eq!(CaseValue::of(&Value::Null), None);
    }
}
