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

#[test]
fn script_errors_are_load_errors_with_positions() {
    let r = registry();
    let text = errors(
        "trees:\n  M:\n    root:\n      Say: { _skipIf: \"done ==\" }\n",
        &r,
    );
    assert!(
        text.starts_with("test.yaml:4:31: _skipIf: script syntax error at character 8"),
        "{text}"
    );
    let text = errors(
        "trees:\n  M:\n    root:\n      Script: { code: \"x := (1\" }\n",
        &r,
    );
    assert!(
        text.starts_with("test.yaml:4:31: Script: script syntax error"),
        "{text}"
    );
    assert!(
        errors("trees: { M: { root: { Say: { _skipif: \"true\" } } } }", &r)
            .contains("did you mean '_skipIf'")
    );
}

// From BehaviorTree.CPP 4.10, tests/gtest_subtree.cpp, TEST(SubTree, RecursiveSubtree).
#[test]
fn a_tree_calling_itself_is_a_cycle() {
    let yaml = "\
main: MainTree
trees:
  MainTree:
    root:
      Sequence:
        - AlwaysSuccess
        - SubTree: { id: MainTree }
";
    assert_eq!(
        errors(yaml, &registry()),
        "test.yaml:7:11: trees use each other in a cycle: MainTree -> MainTree"
    );
}

// From BehaviorTree.CPP 4.10, tests/gtest_subtree.cpp, TEST(SubTree, RecursiveCycle).
#[test]
fn a_cycle_through_three_trees_is_reported_where_it_closes() {
    let yaml = "\
main: MainTree
trees:
  MainTree:
    root: { Sequence: [AlwaysSuccess, { SubTree: { id: TreeA } }] }
  TreeA:
    root: { Sequence: [AlwaysSuccess, { SubTree: { id: TreeB } }] }
  TreeB:
    root: { Sequence: [AlwaysSuccess, { SubTree: { id: MainTree } }] }
";
    assert_eq!(
        errors(yaml, &registry()),
        "test.yaml:8:41: trees use each other in a cycle: MainTree -> TreeA -> TreeB -> MainTree"
    );
}

// From BehaviorTree.CPP 4.10, tests/gtest_subtree.cpp,
// TEST(SubTree, SubstringTreeIDsAreNotRecursive): `Tree` calling `TreeABC`
// is no cycle, the names only share a prefix.
#[test]
fn tree_names_sharing_a_prefix_are_no_cycle() {
    let yaml = "\
main: Tree
trees:
  Tree: { root: { SubTree: { id: TreeABC } } }
  TreeABC: { root: AlwaysSuccess }
";
    let set = crate::bt::TreeSet::load_str(yaml, "test.yaml", &registry(), None).unwrap();
    let mut tree = set.instantiate(&set.main, Default::default()).unwrap();
    assert_eq!(tree.tick_once(), crate::bt::Status::Success);
}

// From BehaviorTree.CPP 4.10, tests/gtest_subtree.cpp,
// TEST(SubTree, SubtreeNameNotRegistered): a tree may not take the name of
// a node kind (here the leaf `Say`), or `Say:` would mean two things.
#[test]
fn a_tree_named_like_a_node_kind_is_refused() {
    let yaml = "\
main: MainTree
trees:
  Say:
    root: { Sequence: [{ Say: { text: world } }] }
  MainTree:
    root: { Sequence: [{ Say: { text: hello } }, { SubTree: { id: Say } }] }
";
    assert_eq!(
        errors(yaml, &registry()),
        "test.yaml:3:3: tree 'Say' has the name of a node kind; give the tree another name"
    );
}

// From BehaviorTree.CPP 4.10, tests/gtest_subtree.cpp,
// TEST(SubTree, DuplicateSubTreeName_Groot2Issue56),
// TEST(SubTree, DuplicateSubTreeName_ErrorMessage) and
// TEST(SubTree, NestedDuplicateNames_ShouldFail): two calls in one tree with
// the same `name:` are refused, naming both places.
#[test]
fn two_subtree_calls_with_one_name_are_refused() {
    for control in ["ParallelAll", "Sequence"] {
        let yaml = format!(
            "\
main: MainTree
trees:
  MainTree:
    root:
      {control}:
        - SubTree: {{ id: Worker, name: my_worker }}
        - SubTree: {{ id: Worker, name: my_worker }}
  Worker: {{ root: {{ AlwaysSuccess: {{ name: do_work }} }} }}
"
        );
        assert_eq!(
            errors(&yaml, &registry()),
            "test.yaml:7:11: duplicate subtree name 'my_worker' in tree 'MainTree' \
             (also at test.yaml:6:11); give each subtree call its own `name:`"
        );
    }
    // Not siblings, still one tree: the paths would collide all the same.
    let nested = "\
main: MainTree
trees:
  MainTree:
    root:
      Sequence:
        - Inverter: { SubTree: { id: Task, name: task } }
        - Task: { name: task }
  Task: { root: AlwaysFailure }
";
    assert!(
        errors(nested, &registry()).contains("duplicate subtree name 'task' in tree 'MainTree'"),
        "{}",
        errors(nested, &registry())
    );
}

// From BehaviorTree.CPP 4.10, tests/gtest_subtree.cpp,
// TEST(SubTree, UniqueSubTreeNames_WorksCorrectly) and
// TEST(SubTree, NoNameAttribute_AutoGeneratesUniquePaths): distinct names,
// or none, load, every node has its own path, and the tree runs.
#[test]
fn subtree_calls_with_distinct_names_or_none_have_distinct_paths() {
    for calls in [
        "[{ SubTree: { id: Worker, name: worker_1 } }, { SubTree: { id: Worker, name: worker_2 } }]",
        "[{ SubTree: { id: Worker } }, { SubTree: { id: Worker } }]",
    ] {
        let yaml = format!(
            "main: MainTree\ntrees:\n  MainTree: {{ root: {{ ParallelAll: {calls} }} }}\n  Worker: {{ root: {{ AlwaysSuccess: {{ name: do_work }} }} }}\n"
        );
        let set = crate::bt::TreeSet::load_str(&yaml, "test.yaml", &registry(), None).unwrap();
        let mut tree = set.instantiate(&set.main, Default::default()).unwrap();
        let mut paths: Vec<String> = tree.outline().into_iter().map(|n| n.path).collect();
        let count = paths.len();
        paths.sort();
        paths.dedup();
        assert_eq!(paths.len(), count, "{paths:?}");
        // ParallelAll, two calls, two leaves.
        assert_eq!(count, 5, "{paths:?}");
        assert_eq!(tree.tick_once(), crate::bt::Status::Success);
    }
}

/// Trees standing in for the typed C++ nodes of BehaviorTree.CPP's
/// gtest_port_type_rules.cpp, and a main tree calling them.
fn typed_nodes(main: &str) -> String {
    format!(
        "\
main: Main
trees:
  NodeWithIntPorts:
    ports: {{ input: {{ type: int }}, output: {{ type: int, direction: output }} }}
    root: {{ Script: {{ code: \"output := input * 2\" }} }}
  NodeWithStringPorts:
    ports: {{ input: {{ type: string }}, output: {{ type: string, direction: output }} }}
    root: {{ Script: {{ code: \"output := input\" }} }}
  NodeWithPointPorts:
    ports: {{ input: {{ type: TestPoint }}, output: {{ type: TestPoint, direction: output }} }}
    root: AlwaysSuccess
  NodeWithMapPorts:
    ports: {{ input: {{ type: map }} }}
    root: AlwaysSuccess
  Main:
    root:
{main}"
    )
}

// From BehaviorTree.CPP 4.10, tests/gtest_port_type_rules.cpp,
// TEST(PortTypeRules, TypeLock_XMLTreeCreation_TypeMismatch).
#[test]
fn an_int_entry_read_by_a_string_port_is_a_load_error() {
    let yaml = typed_nodes(
        "      Sequence:
        - NodeWithIntPorts: { input: \"42\", output: \"{value}\" }
        - NodeWithStringPorts: { input: \"{value}\", output: \"{result}\" }
",
    );
    assert_eq!(
        errors(&yaml, &registry()),
        "test.yaml:19:41: blackboard entry 'value' is string for port 'input' of tree \
         NodeWithStringPorts, but int for port 'output' of tree NodeWithIntPorts at test.yaml:18:52"
    );
}

// From BehaviorTree.CPP 4.10, tests/gtest_port_type_rules.cpp,
// TEST(PortTypeRules, StringToDifferentTypes): the other way round loads, as
// an entry a string port created first feeds typed ports (they convert the
// text; the scenario port_type_rules_string_to_different_types runs it).
#[test]
fn a_string_entry_may_feed_an_int_port() {
    let yaml = typed_nodes(
        "      Sequence:
        - NodeWithStringPorts: { input: \"42\", output: \"{value}\" }
        - NodeWithIntPorts: { input: \"{value}\", output: \"{result}\" }
",
    );
    assert_eq!(errors(&yaml, &registry()), "<loaded without errors>");
}

// From BehaviorTree.CPP 4.10, tests/gtest_port_type_rules.cpp,
// TEST(PortTypeRules, TypeLock_CustomTypeChange_Fails).
#[test]
fn a_named_type_entry_read_by_an_int_port_is_a_load_error() {
    let yaml = typed_nodes(
        "      Sequence:
        - NodeWithPointPorts: { input: { x: 1, y: 2 }, output: \"{value}\" }
        - NodeWithIntPorts: { input: \"{value}\", output: \"{result}\" }
",
    );
    let text = errors(&yaml, &registry());
    assert!(
        text.starts_with("test.yaml:19:38: blackboard entry 'value' is int for port 'input' of tree NodeWithIntPorts, but TestPoint"),
        "{text}"
    );
}

// From BehaviorTree.CPP 4.10, tests/gtest_port_type_rules.cpp,
// TEST(PortTypeRules, StringLiteralValidation_InvalidFormat).
#[test]
fn a_literal_that_is_not_an_int_is_refused_on_an_int_port() {
    let yaml =
        typed_nodes("      NodeWithIntPorts: { input: not_a_number, output: \"{result}\" }\n");
    assert_eq!(
        errors(&yaml, &registry()),
        "test.yaml:17:34: port 'input' of tree 'NodeWithIntPorts': expected an integer, found 'not_a_number'"
    );
}

// From BehaviorTree.CPP 4.10, tests/gtest_port_type_rules.cpp,
// TEST(PortTypeRules, CustomTypeStringLiteral_InvalidFormat). jamb checks no
// structure of a named type's literal (its fields are the skill's business),
// so the closest check is a `map` port given a number.
#[test]
fn a_literal_of_the_wrong_shape_is_refused_on_a_map_port() {
    let yaml = typed_nodes("      NodeWithMapPorts: { input: \"1.5\" }\n");
    let text = errors(&yaml, &registry());
    assert!(
        text.starts_with(
            "test.yaml:17:34: port 'input' of tree 'NodeWithMapPorts': expected a mapping"
        ),
        "{text}"
    );
}

// From BehaviorTree.CPP 4.10, tests/gtest_ports.cpp,
// TEST(PortTest, DefaultWronglyOverriden): a port with a default is not
// overridden by an empty text that is not of its type; left out, it loads.
#[test]
fn an_empty_text_does_not_stand_for_a_default() {
    let port = "  NodeWithDefaultNull:\n    ports: { input: { type: map, default: null } }\n    root: AlwaysSuccess\n";
    let wrong = format!("main: Main\ntrees:\n{port}  Main:\n    root: {{ NodeWithDefaultNull: {{ input: \"\" }} }}\n");
    let text = errors(&wrong, &registry());
    assert!(
        text.starts_with(
            "test.yaml:7:43: port 'input' of tree 'NodeWithDefaultNull': expected a mapping"
        ),
        "{text}"
    );
    let correct = format!("main: Main\ntrees:\n{port}  Main:\n    root: NodeWithDefaultNull\n");
    assert_eq!(errors(&correct, &registry()), "<loaded without errors>");
}
