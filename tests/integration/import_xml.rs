//! BehaviorTree.CPP XML trees convert to YAML that loads and behaves as the
//! XML does in BehaviorTree.CPP v4 (statuses worked out from its semantics).

use std::path::PathBuf;

use jamb::bt::import_xml::import_xml;
use jamb::bt::testing::{MockOutcome, TreeTest};
use jamb::bt::{Registry, Status, Value};

fn fixture(name: &str) -> String {
    let path = PathBuf::from(env!("CARGO_MANIFEST_DIR"))
        .join("tests/fixtures/btcpp")
        .join(name);
    std::fs::read_to_string(path).unwrap()
}

#[test]
fn crossdoor_with_a_locked_door() {
    let imported = import_xml(&fixture("crossdoor.xml")).unwrap();
    assert!(imported.issues.is_empty(), "{:?}", imported.issues);
    let mut test = TreeTest::builder(Registry::with_builtins())
        .mock("IsDoorClosed", vec![MockOutcome::success()])
        .mock("OpenDoor", vec![MockOutcome::failure("Locked")])
        .mock(
            "PickLock",
            vec![
                MockOutcome::failure("Jammed"),
                MockOutcome::failure("Jammed"),
                MockOutcome::success(),
            ],
        )
        .mock("SmashDoor", vec![MockOutcome::success()])
        .mock("PassThroughDoor", vec![MockOutcome::success()])
        .load_str(&imported.yaml)
        .unwrap();
    assert_eq!(test.run(20), Status::Success);
    assert_eq!(
        test.stats().root_statuses,
        vec![Status::Running, Status::Running, Status::Success]
    );
    assert_eq!(test.calls("PickLock"), 3);
    assert_eq!(test.calls("SmashDoor"), 0);
    assert_eq!(
        test.blackboard().get("door_open"),
        Some(Value::Bool(true)),
        "_onSuccess through _autoremap"
    );
}

#[test]
fn crossdoor_with_an_open_door() {
    let imported = import_xml(&fixture("crossdoor.xml")).unwrap();
    let mut test = TreeTest::builder(Registry::with_builtins())
        .mock("IsDoorClosed", vec![MockOutcome::failure("Open")])
        .mock("OpenDoor", vec![MockOutcome::success()])
        .mock("PickLock", vec![MockOutcome::success()])
        .mock("SmashDoor", vec![MockOutcome::success()])
        .mock("PassThroughDoor", vec![MockOutcome::success()])
        .load_str(&imported.yaml)
        .unwrap();
    assert_eq!(test.run(20), Status::Success);
    assert_eq!(test.ticks(), 1);
    assert_eq!(test.calls("OpenDoor"), 0);
    assert_eq!(test.blackboard().get("door_open"), None);
}

#[test]
fn remapping_scripts_v3_names_and_entry_updates() {
    let imported = import_xml(&fixture("remap.xml")).unwrap();
    assert!(imported.issues.is_empty(), "{:?}", imported.issues);
    assert!(imported.yaml.contains("Switch2:"), "{}", imported.yaml);
    assert!(
        imported.yaml.contains("SkipUnlessUpdated:"),
        "{}",
        imported.yaml
    );
    let mut test = TreeTest::builder(Registry::with_builtins())
        .mock(
            "CloseGripper",
            vec![MockOutcome::failure("GraspMissed"), MockOutcome::success()],
        )
        .mock("Report", vec![MockOutcome::success()])
        .load_str(&imported.yaml)
        .unwrap();
    // x is unset, so the Switch2 takes its default, which fails the tree
    // after everything before it ran.
    assert_eq!(test.run(20), Status::Failure);
    assert_eq!(test.calls("CloseGripper"), 2);
    assert_eq!(test.calls("report_done"), 1);
    assert_eq!(test.blackboard().get("grasped"), Some(Value::from("yes")));
    assert_eq!(
        test.blackboard().get("result"),
        None,
        "subtree entries stay in its scope"
    );
}

#[test]
fn broken_xml_is_reported_with_its_line() {
    let err =
        import_xml("<root>\n  <BehaviorTree ID=\"A\">\n    <Sequence>\n  </BehaviorTree>\n</root>")
            .unwrap_err();
    assert_eq!(err.line, 4, "{}", err.message);
    assert!(import_xml("<tree/>").is_err());
}

#[test]
fn switch_loop_precondition_and_try_catch_import_as_themselves() {
    let xml = r#"<root BTCPP_format="4" main_tree_to_execute="Main">
  <BehaviorTree ID="Main">
    <Sequence>
      <Script code="sum := 0; mode := 'b'"/>
      <LoopInt queue="1;2;3" value="{v}"><Script code="sum := sum + v"/></LoopInt>
      <Switch2 variable="{mode}" case_1="a" case_2="b">
        <AlwaysFailure/><SetBlackboard output_key="picked" value="b"/><AlwaysFailure/>
      </Switch2>
      <Precondition if="sum == 6" else="FAILURE"><AlwaysSuccess/></Precondition>
      <ForceSuccess>
        <TryCatch catch_on_halt="false"><AlwaysFailure/><Script code="caught := 1"/></TryCatch>
      </ForceSuccess>
    </Sequence>
  </BehaviorTree>
</root>"#;
    let imported = import_xml(xml).unwrap();
    assert!(imported.issues.is_empty(), "{:?}", imported.issues);
    for kind in ["LoopInt:", "Switch2:", "Precondition:", "TryCatch:"] {
        assert!(imported.yaml.contains(kind), "{kind}\n{}", imported.yaml);
    }
    let mut test = TreeTest::builder(Registry::with_builtins())
        .load_str(&imported.yaml)
        .unwrap();
    assert_eq!(test.run(20), Status::Success);
    assert_eq!(test.ticks(), 4, "one element a tick, then the empty queue");
    assert_eq!(test.blackboard().get("sum"), Some(Value::from(6)));
    assert_eq!(test.blackboard().get("picked"), Some(Value::from("b")));
    assert_eq!(test.blackboard().get("caught"), Some(Value::from(1)));
}

#[test]
fn async_controls_import_as_themselves_and_still_yield() {
    let xml = r#"<root BTCPP_format="4">
  <BehaviorTree ID="Main">
    <AsyncFallback>
      <AsyncSequence><Script code="a := 1"/><AlwaysFailure/></AsyncSequence>
      <Script code="b := 1"/>
    </AsyncFallback>
  </BehaviorTree>
</root>"#;
    let imported = import_xml(xml).unwrap();
    assert!(imported.issues.is_empty(), "{:?}", imported.issues);
    assert!(
        imported.yaml.contains("AsyncFallback:"),
        "{}",
        imported.yaml
    );
    assert!(
        imported.yaml.contains("AsyncSequence:"),
        "{}",
        imported.yaml
    );
    let mut test = TreeTest::builder(Registry::with_builtins())
        .load_str(&imported.yaml)
        .unwrap();
    assert_eq!(test.tick_exactly_once(), Status::Running);
    assert_eq!(test.blackboard().get("a"), Some(Value::from(1)));
    assert_eq!(test.blackboard().get("b"), None);
    // The sequence was running when it failed, so the fallback goes on in the same tick.
    assert_eq!(test.tick_exactly_once(), Status::Success);
    assert_eq!(test.blackboard().get("b"), Some(Value::from(1)));
    assert_eq!(test.ticks(), 2);
}

#[test]
fn booleans_read_as_btcpp_reads_them() {
    let xml = r#"<root BTCPP_format="4" main_tree_to_execute="Main">
  <BehaviorTree ID="Main">
    <Sequence>
      <Script code="x := 5"/>
      <SubTree ID="Inner" _autoremap="1"/>
      <SubTree ID="Flag" on="0"/>
      <TryCatch catch_on_halt="True"><AlwaysSuccess/><AlwaysSuccess/></TryCatch>
      <RunOnce then_skip="FALSE"><AlwaysSuccess/></RunOnce>
    </Sequence>
  </BehaviorTree>
  <BehaviorTree ID="Inner"><Script code="seen := x"/></BehaviorTree>
  <BehaviorTree ID="Flag"><ScriptCondition code="on == false"/></BehaviorTree>
  <TreeNodesModel>
    <SubTree ID="Flag"><input_port name="on" type="bool"/></SubTree>
  </TreeNodesModel>
</root>"#;
    let imported = import_xml(xml).unwrap();
    assert!(imported.issues.is_empty(), "{:?}", imported.issues);
    for text in [
        "_autoremap: true",
        "on: false",
        "catch_on_halt: true",
        "then_skip: false",
    ] {
        assert!(imported.yaml.contains(text), "{text}\n{}", imported.yaml);
    }
    let mut test = TreeTest::builder(Registry::with_builtins())
        .load_str(&imported.yaml)
        .unwrap();
    assert_eq!(test.run(20), Status::Success);
    assert_eq!(test.blackboard().get("seen"), Some(Value::from(5)));

    let bad = xml.replace(r#"_autoremap="1""#, r#"_autoremap="yes""#);
    let imported = import_xml(&bad).unwrap();
    assert_eq!(imported.issues.len(), 1, "{:?}", imported.issues);
    assert_eq!(imported.issues[0].line, 5);
    assert!(imported.issues[0].message.contains("_autoremap"));
}

#[test]
fn model_defaults_become_the_tree_ports_defaults() {
    let xml = r#"<root BTCPP_format="4" main_tree_to_execute="Main">
  <BehaviorTree ID="Main">
    <Sequence>
      <Script code="src := 3"/>
      <SubTree ID="Count" out="{first}"/>
      <SubTree ID="Count" step="2" out="{total}"/>
    </Sequence>
  </BehaviorTree>
  <BehaviorTree ID="Count"><Script code="out := step * 10 + from; fast := quick"/></BehaviorTree>
  <TreeNodesModel>
    <SubTree ID="Count">
      <input_port name="step" type="int" default="1"/>
      <input_port name="quick" type="bool" default="1"/>
      <input_port name="from" type="int" default="{src}"/>
      <output_port name="out" type="int"/>
    </SubTree>
  </TreeNodesModel>
</root>"#;
    let imported = import_xml(xml).unwrap();
    assert!(imported.issues.is_empty(), "{:?}", imported.issues);
    assert!(imported.yaml.contains("default: 1"), "{}", imported.yaml);
    assert!(imported.yaml.contains("default: true"), "{}", imported.yaml);
    // A `{key}` default is a remapping: written at each call that leaves the port out.
    assert!(
        !imported.yaml.contains("default: \"{src}\""),
        "{}",
        imported.yaml
    );
    assert_eq!(
        imported.yaml.matches("from: \"{src}\"").count(),
        2,
        "{}",
        imported.yaml
    );
    let mut test = TreeTest::builder(Registry::with_builtins())
        .load_str(&imported.yaml)
        .unwrap();
    assert_eq!(test.run(20), Status::Success);
    assert_eq!(test.blackboard().get("first"), Some(Value::from(13)));
    assert_eq!(test.blackboard().get("total"), Some(Value::from(23)));
}

#[test]
fn v3_subtree_plus_imports_as_a_subtree() {
    let xml = r#"<root main_tree_to_execute="Main">
  <BehaviorTree ID="Main">
    <Sequence>
      <Script code="x := 3"/>
      <SubTreePlus ID="Inner" __autoremap="1"/>
    </Sequence>
  </BehaviorTree>
  <BehaviorTree ID="Inner"><Script code="y := x + 1"/></BehaviorTree>
</root>"#;
    let imported = import_xml(xml).unwrap();
    assert!(imported.issues.is_empty(), "{:?}", imported.issues);
    assert!(
        imported.yaml.contains("Inner: { _autoremap: true }"),
        "{}",
        imported.yaml
    );
    let mut test = TreeTest::builder(Registry::with_builtins())
        .load_str(&imported.yaml)
        .unwrap();
    assert_eq!(test.run(20), Status::Success);
    assert_eq!(test.blackboard().get("y"), Some(Value::from(4)));
}
