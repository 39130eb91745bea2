//! What jamb's YAML and BehaviorTree.CPP v4 XML agree on, shared by the
//! XML import and export so the two directions cannot drift apart: the node
//! kinds both have, port type names, and how a YAML value is written as
//! attribute text.
//!
//! BehaviorTree.CPP attributes are text, converted by the port's C++ type.
//! jamb values are typed where they are written (`80` is a number, `"80"`
//! text), which matters for ports that do not fix a type (`any`, named and
//! structured types). Structured values and `null` use BehaviorTree.CPP's
//! own `json:` prefix; text that would read back as a number or a boolean
//! on such a port is written as a `json:` string.

use super::ports::{PortType, Value};

/// A boolean as BehaviorTree.CPP's `convertFromString<bool>` reads it:
/// `1`, `true`, `True`, `TRUE` and `0`, `false`, `False`, `FALSE`, exactly.
pub fn bool_from_text(text: &str) -> Option<bool> {
    match text {
        "1" | "true" | "True" | "TRUE" => Some(true),
        "0" | "false" | "False" | "FALSE" => Some(false),
        _ => None,
    }
}

/// BehaviorTree.CPP's prefix for values given as JSON.
pub const JSON_PREFIX: &str = "json:";

/// Built-in kinds that BehaviorTree.CPP v4 has under the same name, with the
/// same ports: written without a `TreeNodesModel` entry.
pub const SHARED_BUILTINS: [&str; 42] = [
    "Sequence",
    "SequenceWithMemory",
    "AsyncSequence",
    "AsyncFallback",
    "ReactiveSequence",
    "Fallback",
    "ReactiveFallback",
    "Parallel",
    "ParallelAll",
    "IfThenElse",
    "WhileDoElse",
    "Switch2",
    "Switch3",
    "Switch4",
    "Switch5",
    "Switch6",
    "TryCatch",
    "Inverter",
    "ForceSuccess",
    "ForceFailure",
    "RetryUntilSuccessful",
    "Repeat",
    "Timeout",
    "Delay",
    "RunOnce",
    "KeepRunningUntilFailure",
    "Precondition",
    "SkipUnlessUpdated",
    "WaitValueUpdate",
    "LoopInt",
    "LoopDouble",
    "LoopString",
    "LoopBool",
    "AlwaysSuccess",
    "AlwaysFailure",
    "Sleep",
    "SetBlackboard",
    "UnsetBlackboard",
    "Script",
    "ScriptCondition",
    "WasEntryUpdated",
    "SubTree",
];

/// The loops whose `queue` BehaviorTree.CPP reads from text only as
/// `1;2;3` (its `SharedQueue` conversion knows no `json:`).
pub const QUEUE_LOOPS: [&str; 4] = ["LoopInt", "LoopDouble", "LoopString", "LoopBool"];

/// A literal queue as BehaviorTree.CPP's `;`-separated text; `None` when an
/// element is not a scalar or holds a `;`, which that text cannot say.
pub fn queue_text(value: &Value) -> Option<String> {
    let items = value.as_array()?;
    let parts: Option<Vec<String>> = items
        .iter()
        .map(|item| match item {
            Value::String(s) if !s.contains(';') => Some(s.clone()),
            Value::Number(_) | Value::Bool(_) => Some(item.to_string()),
            _ => None,
        })
        .collect();
    let parts = parts?;
    // One empty text element would read back as no element at all.
    if parts.len() == 1 && parts[0].is_empty() {
        return None;
    }
    Some(parts.join(";"))
}

/// Built-in kinds only jamb has, and what BehaviorTree.CPP needs to run them.
pub const JAMB_ONLY_BUILTINS: [(&str, &str); 1] = [(
    "Fail",
    "jamb's Fail (a failure with a reason code) is written as a custom action with a model; \
     BehaviorTree.CPP needs an action registered as Fail to run it",
)];

/// The C++ type name BehaviorTree.CPP and Groot2 show for a port type;
/// `None` for `any` (BehaviorTree.CPP writes no type then). Named types keep
/// their jamb names.
pub fn type_to_btcpp(ty: &PortType) -> Option<&str> {
    match ty {
        PortType::Any => None,
        PortType::Bool => Some("bool"),
        PortType::Int => Some("int"),
        PortType::Float => Some("double"),
        PortType::String => Some("std::string"),
        other => Some(other.name()),
    }
}

/// A port type read from a model's `type` attribute (C++ or jamb names).
pub fn type_from_btcpp(name: &str) -> PortType {
    let trimmed = name.trim();
    match trimmed {
        "std::string"
        | "std::__cxx11::basic_string<char, std::char_traits<char>, std::allocator<char> >"
        | "BT::StringView"
        | "std::string_view" => PortType::String,
        "int" | "long" | "unsigned" | "unsigned int" | "long long" | "int64_t" | "int32_t"
        | "uint64_t" | "uint32_t" | "std::size_t" | "size_t" => PortType::Int,
        "double" | "float" => PortType::Float,
        "BT::AnyTypeAllowed" | "BT::Any" => PortType::Any,
        other => PortType::parse(other),
    }
}

/// Whether attribute text without the `json:` prefix reads back as a
/// number or a boolean (so as text only on ports of a text type).
pub fn reads_as_scalar(text: &str) -> bool {
    !text.is_empty()
        && (text.parse::<f64>().is_ok_and(|f| f.is_finite()) || matches!(text, "true" | "false"))
        && !text.starts_with(['+', '.'])
}

/// Whether a port of this type reads its literal from the text alone, so
/// the YAML typing of a written value does not matter.
pub fn types_by_text(ty: &PortType) -> bool {
    matches!(
        ty,
        PortType::String | PortType::Int | PortType::Float | PortType::Bool
    )
}

/// The attribute text of a value for a port of type `ty`, and whether it
/// needed the `json:` form for a text value (which BehaviorTree.CPP keeps
/// as the literal text `json:"..."`).
pub fn value_text(value: &Value, ty: &PortType) -> (String, bool) {
    match value {
        Value::String(s) => {
            let keeps = types_by_text(ty) || (!reads_as_scalar(s) && !s.starts_with(JSON_PREFIX));
            if keeps {
                (s.clone(), false)
            } else {
                (format!("{JSON_PREFIX}{}", Value::String(s.clone())), true)
            }
        }
        Value::Bool(_) | Value::Number(_) => (value.to_string(), false),
        Value::Null | Value::Array(_) | Value::Object(_) => {
            (format!("{JSON_PREFIX}{value}"), false)
        }
    }
}

/// Reads attribute text back as a value: `json:` text as JSON (an error
/// names what is wrong with it), numbers and booleans as such, the rest as
/// text.
pub fn text_value(text: &str) -> Result<Value, String> {
    if let Some(json) = text.strip_prefix(JSON_PREFIX) {
        return serde_json::from_str(json).map_err(|e| format!("'{text}' is not JSON: {e}"));
    }
    if reads_as_scalar(text) {
        if let Ok(i) = text.parse::<i64>() {
            return Ok(Value::from(i));
        }
        if let Ok(b) = text.parse::<bool>() {
            return Ok(Value::Bool(b));
        }
        if let Some(n) = text
            .parse::<f64>()
            .ok()
            .and_then(serde_json::Number::from_f64)
        {
            return Ok(Value::Number(n));
        }
    }
    Ok(Value::String(text.to_string()))
}

#[cfg(test)]
mod tests {
    use super::*;
    use serde_json::json;

    #[test]
    fn values_round_trip_through_attribute_text() {
        let cases = [
            (json!("door"), PortType::Any),
            (json!("80"), PortType::Any),
            (json!("80"), PortType::String),
            (json!("true"), PortType::Named("Pose".into())),
            (json!("json:x"), PortType::Any),
            (json!(80), PortType::Any),
            (json!(0.5), PortType::Float),
            (json!(false), PortType::Bool),
            (json!(null), PortType::Named("Point".into())),
            (json!([1, "a", {"b": null}]), PortType::List),
            (
                json!({"x": 1.5, "frame": "odom"}),
                PortType::Named("Pose".into()),
            ),
        ];
        for (value, ty) in cases {
            let (text, _) = value_text(&value, &ty);
            let back = text_value(&text).unwrap();
            if types_by_text(&ty) {
                assert_eq!(
                    text,
                    value.as_str().map_or(value.to_string(), str::to_string)
                );
            } else {
                assert_eq!(back, value, "{text}");
            }
        }
    }

    #[test]
    fn text_that_would_read_as_a_number_is_json_only_where_the_type_does_not_decide() {
        assert_eq!(
            value_text(&json!("80"), &PortType::Any),
            ("json:\"80\"".into(), true)
        );
        assert_eq!(
            value_text(&json!("80"), &PortType::String),
            ("80".into(), false)
        );
        assert_eq!(
            value_text(&json!("{door}"), &PortType::Any),
            ("{door}".into(), false)
        );
        assert!(text_value("json:{oops").is_err());
    }

    #[test]
    fn queues_as_text() {
        assert_eq!(
            queue_text(&json!([1, 2.5, true, "a"])),
            Some("1;2.5;true;a".into())
        );
        assert_eq!(queue_text(&json!([])), Some(String::new()));
        assert_eq!(queue_text(&json!(["a;b"])), None);
        assert_eq!(queue_text(&json!([""])), None);
        assert_eq!(queue_text(&json!([[1]])), None);
        assert_eq!(queue_text(&json!("1;2")), None);
    }

    #[test]
    fn every_builtin_is_shared_or_known_as_jamb_only() {
        for spec in crate::bt::Registry::with_builtins().specs() {
            let kind = spec.kind.as_str();
            assert!(
                SHARED_BUILTINS.contains(&kind)
                    || JAMB_ONLY_BUILTINS.iter().any(|(k, _)| *k == kind),
                "built-in '{kind}': say whether BehaviorTree.CPP has it"
            );
        }
    }

    #[test]
    fn type_names_map_both_ways() {
        for ty in [
            PortType::Bool,
            PortType::Int,
            PortType::Float,
            PortType::String,
            PortType::List,
            PortType::Map,
            PortType::Named("Pose".into()),
        ] {
            assert_eq!(type_from_btcpp(type_to_btcpp(&ty).unwrap()), ty);
        }
        assert_eq!(type_to_btcpp(&PortType::Any), None);
    }
}
