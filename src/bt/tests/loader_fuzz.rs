//! Random, truncated and mutated YAML never makes the loader panic.

use proptest::prelude::*;

use crate::bt::{Registry, TreeSet};

const SAMPLE: &str = "\
main: OpenDoor
include: []
trees:
  OpenDoor:
    ports: { door_class: door, attempts: { type: int, default: 3 } }
    root:
      Sequence:
        - SetBlackboard: { output_key: \"{x}\", value: 1 }
        - RetryUntilSuccessful:
            num_attempts: \"{attempts}\"
            child:
              Fallback:
                - Inverter: AlwaysFailure
                - Grasp: { tries: 2 }
        - Parallel: { success_count: -1, children: [AlwaysSuccess, { Sleep: { msec: 1 } }] }
        - &anchor Timeout: { msec: 10, child: AlwaysSuccess }
  Grasp:
    ports: { tries: 1 }
    root: { WhileDoElse: [AlwaysSuccess, AlwaysSuccess, AlwaysFailure] }
";

fn load(text: &str) {
    let registry = Registry::with_builtins();
    if let Ok(set) = TreeSet::load_str(text, "fuzz.yaml", &registry, None) {
        if let Ok(mut tree) = set.instantiate(&set.main, Default::default()) {
            for _ in 0..5 {
                tree.tick_once();
            }
        }
    }
}

#[test]
fn the_sample_loads() {
    let registry = Registry::with_builtins();
    TreeSet::load_str(SAMPLE, "fuzz.yaml", &registry, None).unwrap();
}

#[test]
fn every_truncation_loads_or_fails_cleanly() {
    for end in 0..SAMPLE.len() {
        if SAMPLE.is_char_boundary(end) {
            load(&SAMPLE[..end]);
        }
    }
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 400, .. ProptestConfig::default() })]

    #[test]
    fn random_text_never_panics(text in "\\PC{0,200}") {
        load(&text);
    }

    #[test]
    fn yaml_like_text_never_panics(text in "[a-zA-Z{}\\[\\]:,\\- \n\"'&*!#|>0-9.]{0,300}") {
        load(&text);
    }

    #[test]
    fn mutated_samples_never_panic(pos in 0usize..SAMPLE.len(), len in 0usize..20, insert in "[{}\\[\\]:,\\- \n\"a-z0-9*&]{0,8}") {
        let mut text = SAMPLE.as_bytes().to_vec();
        let end = (pos + len).min(text.len());
        text.splice(pos..end, insert.bytes());
        if let Ok(text) = String::from_utf8(text) {
            load(&text);
        }
    }
}
