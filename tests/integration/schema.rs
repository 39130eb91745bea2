//! The JSON Schema accepts every shipped tree and rejects broken ones.

use std::path::PathBuf;

use jamb::bt::schema::tree_schema;
use jamb::bt::yaml::parse_documents;

fn validator() -> jsonschema::Validator {
    let root = PathBuf::from(env!("CARGO_MANIFEST_DIR"));
    let registry = jamb::cli::palette::registry(Some(&root.join("skills")), None).unwrap();
    let schema = tree_schema(&registry);
    jsonschema::draft7::new(&schema).expect("the schema is valid draft-07")
}

fn as_json(yaml: &str) -> serde_json::Value {
    parse_documents(yaml).unwrap().remove(0).to_value()
}

#[test]
fn every_tree_file_matches_the_schema() {
    let root = PathBuf::from(env!("CARGO_MANIFEST_DIR"));
    let validator = validator();
    let mut files = vec![root.join("trees/lib/idioms.yaml")];
    for entry in std::fs::read_dir(root.join("trees")).unwrap() {
        let path = entry.unwrap().path();
        if path.extension().is_some_and(|e| e == "yaml") {
            files.push(path);
        }
    }
    for path in files {
        let doc = as_json(&std::fs::read_to_string(&path).unwrap());
        let errors: Vec<String> = validator
            .iter_errors(&doc)
            .map(|e| format!("{e} at {}", e.instance_path()))
            .collect();
        assert!(
            errors.is_empty(),
            "{}: {}",
            path.display(),
            errors.join("\n")
        );
    }
}

#[test]
fn broken_trees_are_rejected() {
    let validator = validator();
    let broken = [
        "trees: { M: { root: { DetectDoor: { door_clas: door } } } }",
        "trees: { M: { root: { RetryUntilSuccessful: { num_attempts: many, child: AlwaysSuccess } } } }",
        "trees: { M: { root: { Sequence: { name: x } } } }",
        "trees: { M: { rot: AlwaysSuccess } }",
        "trees: { M: { root: { ReachIK: {} } } }",
        "mian: M\ntrees: { M: { root: AlwaysSuccess } }",
    ];
    for yaml in broken {
        assert!(!validator.is_valid(&as_json(yaml)), "accepted: {yaml}");
    }
    let fine = "trees: { M: { root: { RetryUntilSuccessful: { num_attempts: \"{n}\", _skipIf: \"done\", child: { Inner: { x: 1 } } } } } }";
    assert!(validator.is_valid(&as_json(fine)));
}

#[test]
fn the_btcpp_nodes_are_in_the_schema() {
    let validator = validator();
    let fine = [
        "trees: { M: { root: { Switch2: { variable: \"{x}\", case_1: a, children: [AlwaysSuccess, AlwaysSuccess, AlwaysSuccess] } } } }",
        "trees: { M: { root: { LoopInt: { queue: [1, 2], value: \"{v}\", child: AlwaysSuccess } } } }",
        "trees: { M: { root: { LoopString: { queue: \"a;b\", if_empty: SKIPPED, child: AlwaysSuccess } } } }",
        "trees: { M: { root: { Precondition: { if: \"x > 1\", else: SUCCESS, child: AlwaysSuccess } } } }",
        "trees: { M: { root: { TryCatch: { catch_on_halt: true, children: [AlwaysSuccess, AlwaysFailure] } } } }",
    ];
    for yaml in fine {
        assert!(validator.is_valid(&as_json(yaml)), "rejected: {yaml}");
    }
    let broken = [
        "trees: { M: { root: { Switch2: { variable: \"{x}\", case_9: a, children: [AlwaysSuccess] } } } }",
        "trees: { M: { root: { LoopInt: { queue: [1], value: 3, child: AlwaysSuccess } } } }",
        "trees: { M: { root: { Precondition: { else: SUCCESS, child: AlwaysSuccess } } } }",
        "trees: { M: { root: { TryCatch: { catch_on_halt: maybe, children: [AlwaysSuccess] } } } }",
    ];
    for yaml in broken {
        assert!(!validator.is_valid(&as_json(yaml)), "accepted: {yaml}");
    }
}
