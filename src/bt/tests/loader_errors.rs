use crate::bt::{Category, NodeSpec, PortSpec, PortType, Registry};

use super::errors;

fn registry() -> Registry {
    let mut r = Registry::with_builtins();
    r.register_declared(
        NodeSpec::new("OpenWithTSR", Category::Leaf, "opens")
            .port(PortSpec::input("step", PortType::Float).with_default(0.05))
            .port(PortSpec::input("model", PortType::Named("Model".into())))
            .port(PortSpec::output("angle", PortType::Float)),
    );
    r.register_declared(
        NodeSpec::new("Say", Category::Leaf, "speaks")
            .port(PortSpec::input("text", PortType::String).with_default("hi")),
    );
    r
}

#[test]
fn unknown_kinds_are_reported_with_position_and_suggestion() {
    let yaml = "main: OpenDoor\ntrees:\n  OpenDoor:\n    root:\n      Sequence:\n        - OpenTheDoorPlease: {}\n";
    assert_eq!(
        errors(yaml, &registry()),
        "test.yaml:6:11: unknown node kind 'OpenTheDoorPlease' (did you mean 'OpenWithTSR'?)"
    );
}

#[test]
fn several_errors_are_reported_together_in_file_order() {
    let yaml = "\
trees:
  M:
    root:
      Sequence:
        - Sequense: [AlwaysSuccess]
        - RetryUntilSuccessful: { num_attemps: 3, child: AlwaysSuccess }
        - Timeout: { msec: soon, child: AlwaysSuccess }
        - OpenWithTSR: { model: \"{m}\", stpe: 0.1 }
";
    let text = errors(yaml, &registry());
    let lines: Vec<&str> = text.lines().collect();
    assert_eq!(lines.len(), 5, "{text}");
    assert!(
        lines[0]
            .starts_with("test.yaml:5:11: unknown node kind 'Sequense' (did you mean 'Sequence'?)"),
        "{text}"
    );
    assert!(
        lines[1].starts_with(
            "test.yaml:6:11: 'RetryUntilSuccessful' is missing its required port 'num_attempts'"
        ),
        "{text}"
    );
    assert!(lines[2].starts_with("test.yaml:6:35: unknown port 'num_attemps' of 'RetryUntilSuccessful' (did you mean 'num_attempts'?)"), "{text}");
    assert!(
        lines[3].starts_with(
            "test.yaml:7:28: port 'msec' of 'Timeout': expected an integer, found 'soon'"
        ),
        "{text}"
    );
    assert!(
        lines[4].starts_with(
            "test.yaml:8:40: unknown port 'stpe' of 'OpenWithTSR' (did you mean 'step'?)"
        ),
        "{text}"
    );
}

#[test]
fn shapes_are_checked() {
    let r = registry();
    assert!(
        errors("trees: { M: { root: { Sequence: {} } } }", &r).contains("needs `children: [...]`")
    );
    assert!(errors("trees: { M: { root: { Inverter: } } }", &r).contains("needs a child"));
    assert!(
        errors("trees: { M: { root: { Say: [AlwaysSuccess] } } }", &r)
            .contains("takes ports, not children")
    );
    assert!(errors(
        "trees: { M: { root: { IfThenElse: [AlwaysSuccess] } } }",
        &r
    )
    .contains("needs 2 to 3 children, has 1"));
    assert!(
        errors("trees: { M: { root: { Sequence: [ {A: 1, B: 2} ] } } }", &r)
            .contains("one-key mapping")
    );
    assert!(errors("trees: { M: { rot: AlwaysSuccess } }", &r).contains("did you mean 'root'"));
    assert!(errors("tress: {}", &r).contains("did you mean 'trees'"));
}

#[test]
fn values_and_types_are_checked() {
    let r = registry();
    assert!(errors(
        "trees: { M: { root: { OpenWithTSR: { model: \"{m}\", step: fast } } } }",
        &r
    )
    .contains("expected a number, found 'fast'"));
    assert!(errors(
        "trees: { M: { root: { OpenWithTSR: { model: \"{m}\", angle: 3 } } } }",
        &r
    )
    .contains("must name a blackboard entry"));
    assert!(errors("trees: { M: { root: OpenWithTSR } }", &r)
        .contains("missing its required port 'model' (Model)"));
    assert!(errors(
        "trees: { M: { root: { Say: { text: \"{bad key}\" } } } }",
        &r
    )
    .contains("not a valid entry reference"));
    let conflict = errors(
        "trees: { M: { root: { Sequence: [ { OpenWithTSR: { model: \"{m}\", angle: \"{x}\" } }, { Say: { text: \"{x}\" } } ] } } }",
        &r,
    );
    assert!(
        conflict.contains("blackboard entry 'x' is string for port 'text' of Say, but float"),
        "{conflict}"
    );
}

#[test]
fn trees_main_and_cycles_are_checked() {
    let r = registry();
    assert!(errors(
        "trees: { A: { root: AlwaysSuccess }, B: { root: AlwaysSuccess } }",
        &r
    )
    .contains("missing `main:`"));
    assert!(errors("main: C\ntrees: { A: { root: AlwaysSuccess } }", &r)
        .contains("main tree 'C' is not defined"));
    let cycle = errors(
        "main: A\ntrees:\n  A: { root: B }\n  B: { root: { Inverter: A } }\n",
        &r,
    );
    assert!(
        cycle.contains("cycle: A -> B -> A") || cycle.contains("cycle: B -> A -> B"),
        "{cycle}"
    );
    assert!(errors(
        "main: A\ntrees:\n  A: { root: { B: { x: 1 } } }\n  B: { root: AlwaysSuccess }\n",
        &r
    )
    .contains("tree 'B' has no port 'x'"));
    assert!(
        errors("trees: { A: { root: { SubTree: { id: Nope } } } }", &r)
            .contains("unknown tree 'Nope'")
    );
}

#[test]
fn yaml_syntax_errors_have_positions() {
    let text = errors("trees:\n  M:\n    root: [AlwaysSuccess\n", &registry());
    assert!(text.starts_with("test.yaml:"), "{text}");
    assert!(text.contains("YAML syntax error"), "{text}");
}

#[test]
fn includes_are_resolved_relative_to_the_including_file() {
    let dir = std::env::temp_dir().join(format!("jamb-include-{}", std::process::id()));
    std::fs::create_dir_all(dir.join("lib")).unwrap();
    std::fs::write(dir.join("lib/grasp.yaml"), "trees:\n  Grasp:\n    ports: { tries: 2 }\n    root: { RetryUntilSuccessful: { num_attempts: \"{tries}\", child: AlwaysSuccess } }\n").unwrap();
    std::fs::write(
        dir.join("main.yaml"),
        "include: [lib/grasp.yaml]\nmain: M\ntrees:\n  M:\n    root: { Grasp: { tries: 3 } }\n",
    )
    .unwrap();
    std::fs::write(
        dir.join("bad.yaml"),
        "include: [lib/missing.yaml]\nmain: M\ntrees:\n  M:\n    root: AlwaysSuccess\n",
    )
    .unwrap();
    let r = registry();
    let set = crate::bt::TreeSet::load_file(&dir.join("main.yaml"), &r, None).unwrap();
    assert_eq!(set.trees.len(), 2);
    let err = crate::bt::TreeSet::load_file(&dir.join("bad.yaml"), &r, None)
        .err()
        .unwrap()
        .to_string();
    assert!(err.contains("bad.yaml:1:11: included file"), "{err}");
    std::fs::remove_dir_all(&dir).unwrap();
}
