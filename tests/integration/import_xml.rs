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
