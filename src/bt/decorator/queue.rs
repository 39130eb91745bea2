//! The queue of a `LoopInt`/`LoopDouble`/`LoopString`/`LoopBool`: a list,
//! or BehaviorTree.CPP's text form `1;2;3`, read into values of the loop's
//! element type.

use std::collections::VecDeque;

use crate::bt::ports::Value;

/// The type of a loop's elements (and of its `value` output).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Element {
    Int,
    Double,
    String,
    Bool,
}

impl Element {
    pub fn name(self) -> &'static str {
        match self {
            Element::Int => "an integer",
            Element::Double => "a number",
            Element::String => "a text",
            Element::Bool => "true or false",
        }
    }

    /// One element from a list item: numbers, booleans and text as they
    /// are, or text that reads as the element type (values from the
    /// command line arrive as text).
    fn item(self, value: &Value) -> Option<Value> {
        match (self, value) {
            (Element::Int, Value::Number(n)) => n.as_i64().map(Value::from),
            (Element::Double, Value::Number(n)) => n.as_f64().map(Value::from),
            (Element::Bool, Value::Bool(b)) => Some(Value::Bool(*b)),
            (Element::Bool, Value::Number(n)) => match n.as_i64() {
                Some(0) => Some(Value::Bool(false)),
                Some(1) => Some(Value::Bool(true)),
                _ => None,
            },
            (Element::String, Value::String(s)) => Some(Value::String(s.clone())),
            (Element::String, Value::Number(_) | Value::Bool(_)) => {
                Some(Value::String(value.to_string()))
            }
            (_, Value::String(s)) => self.parse(s),
            _ => None,
        }
    }

    /// One element of the text form, as BehaviorTree.CPP converts it.
    fn parse(self, text: &str) -> Option<Value> {
        let trimmed = text.trim();
        match self {
            Element::Int => trimmed.parse::<i64>().ok().map(Value::from),
            Element::Double => trimmed
                .parse::<f64>()
                .ok()
                .filter(|f| f.is_finite())
                .map(Value::from),
            Element::String => Some(Value::String(text.to_string())),
            Element::Bool => match trimmed {
                "1" | "true" | "True" | "TRUE" => Some(Value::Bool(true)),
                "0" | "false" | "False" | "FALSE" => Some(Value::Bool(false)),
                _ => None,
            },
        }
    }

    /// The queue a port value gives: a list, or text split at `;` (an
    /// empty text is an empty queue, a final `;` ends the last element).
    /// `null` is an empty queue.
    pub fn queue(self, value: &Value) -> Result<VecDeque<Value>, String> {
        let wrong = |what: &str| format!("queue element {what} is not {}", self.name());
        match value {
            Value::Null => Ok(VecDeque::new()),
            Value::Array(items) => items
                .iter()
                .map(|v| self.item(v).ok_or_else(|| wrong(&v.to_string())))
                .collect(),
            Value::String(text) => {
                let body = text.strip_suffix(';').unwrap_or(text);
                if text.is_empty() {
                    return Ok(VecDeque::new());
                }
                body.split(';')
                    .map(|part| self.parse(part).ok_or_else(|| wrong(&format!("'{part}'"))))
                    .collect()
            }
            other => Err(format!(
                "queue must be a list or text like '1;2;3', found {other}"
            )),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use serde_json::json;

    fn queue(e: Element, v: Value) -> Result<Vec<Value>, String> {
        e.queue(&v).map(Vec::from)
    }

    #[test]
    fn btcpp_text_form() {
        // BehaviorTree.CPP tests/gtest_loop.cpp, LoopNode.ConvertFromString_*
        assert_eq!(
            queue(Element::Int, json!("1;2;3;4;5")),
            Ok(vec![json!(1), json!(2), json!(3), json!(4), json!(5)])
        );
        assert_eq!(
            queue(Element::Double, json!("1.1;2.2;3.3")),
            Ok(vec![json!(1.1), json!(2.2), json!(3.3)])
        );
        assert_eq!(
            queue(Element::Bool, json!("true;false;true;false")),
            Ok(vec![json!(true), json!(false), json!(true), json!(false)])
        );
        assert_eq!(
            queue(Element::String, json!("foo;bar;baz")),
            Ok(vec![json!("foo"), json!("bar"), json!("baz")])
        );
    }

    #[test]
    fn empty_and_trailing_separators() {
        assert_eq!(queue(Element::Int, json!("")), Ok(vec![]));
        assert_eq!(queue(Element::Int, json!(null)), Ok(vec![]));
        assert_eq!(queue(Element::Int, json!("7;")), Ok(vec![json!(7)]));
        assert_eq!(
            queue(Element::String, json!("a;;b")),
            Ok(vec![json!("a"), json!(""), json!("b")])
        );
        assert!(queue(Element::Int, json!("1;;2")).is_err());
    }

    #[test]
    fn lists_and_bad_elements() {
        assert_eq!(
            queue(Element::Int, json!([10, "20", 30])),
            Ok(vec![json!(10), json!(20), json!(30)])
        );
        assert_eq!(
            queue(Element::String, json!(["a", 1, true])),
            Ok(vec![json!("a"), json!("1"), json!("true")])
        );
        assert_eq!(
            queue(Element::Bool, json!([1, 0, "False"])),
            Ok(vec![json!(true), json!(false), json!(false)])
        );
        let e = queue(Element::Int, json!([1.5])).unwrap_err();
        assert!(e.contains("1.5 is not an integer"), "{e}");
        assert!(queue(Element::Double, json!("1;x")).is_err());
        assert!(queue(Element::Bool, json!("yes")).is_err());
        assert!(queue(Element::Int, json!({"a": 1})).is_err());
        assert!(queue(Element::Double, json!([[1]])).is_err());
    }
}
