//! BehaviorTree.CPP's benchmark shapes as YAML tree files, for `jamb bench engine` and
//! `cargo bench --bench engine` (the same trees as `../shared/bench/`, generated so that the
//! benchmarks stand alone).

use std::fmt::Write as _;

/// One `Sequence` of `leaves` `AlwaysSuccess` leaves (BehaviorTree.CPP's `bt_a` at 1000).
pub fn sequence_of_successes(name: &str, leaves: usize) -> String {
    let mut s = format!("main: {name}\ntrees:\n  {name}:\n    root:\n      Sequence:\n");
    for _ in 0..leaves {
        s.push_str("        - AlwaysSuccess\n");
    }
    s
}

/// A tree of `depth` levels of `fan_out` children, `Fallback` at the root and at every even
/// level, `Sequence` at odd ones; leaf `i` (depth-first order) is `AlwaysSuccess` when
/// `succeeds(i)`, else `AlwaysFailure`. BehaviorTree.CPP's `bt_b_mod3` is depth 6, fan-out
/// 4, `i % 3 == 0`.
pub fn alternating(
    name: &str,
    depth: usize,
    fan_out: usize,
    succeeds: &dyn Fn(usize) -> bool,
) -> String {
    struct Writer<'a> {
        depth: usize,
        fan_out: usize,
        succeeds: &'a dyn Fn(usize) -> bool,
        next_leaf: usize,
        out: String,
    }
    impl Writer<'_> {
        fn node(&mut self, level: usize, indent: usize) {
            let pad = " ".repeat(indent);
            if level == self.depth {
                let kind = if (self.succeeds)(self.next_leaf) {
                    "AlwaysSuccess"
                } else {
                    "AlwaysFailure"
                };
                self.next_leaf += 1;
                let _ = writeln!(self.out, "{pad}- {kind}");
                return;
            }
            let kind = if level.is_multiple_of(2) {
                "Fallback"
            } else {
                "Sequence"
            };
            let _ = writeln!(self.out, "{pad}- {kind}:");
            for _ in 0..self.fan_out {
                self.node(level + 1, indent + 4);
            }
        }
    }
    let mut w = Writer {
        depth,
        fan_out,
        succeeds,
        next_leaf: 0,
        out: format!("main: {name}\ntrees:\n  {name}:\n    root:\n      Fallback:\n"),
    };
    for _ in 0..fan_out {
        w.node(1, 8);
    }
    w.out
}

/// BehaviorTree.CPP's three benchmark trees by their file names: `bt_a`, `bt_b_full` and
/// `bt_b_mod3`. In `bt_b_full` a leaf fails when its index, written in base 4, ends in an odd
/// number of 3s: the last child of a Sequence fails unless that Sequence is the last option of
/// its Fallback, and so on up, so every Fallback tries its options and the root succeeds.
pub fn btcpp_benchmark(name: &str) -> Option<String> {
    let trailing_threes = |mut i: usize| {
        let mut n = 0;
        while i % 4 == 3 {
            n += 1;
            i /= 4;
        }
        n
    };
    match name {
        "bt_a" => Some(sequence_of_successes("bench_a", 1000)),
        "bt_b_full" => Some(alternating("bench_b_full", 6, 4, &|i| {
            trailing_threes(i) % 2 == 0
        })),
        "bt_b_mod3" => Some(alternating("bench_b_mod3", 6, 4, &|i| i % 3 == 0)),
        _ => None,
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::bt::{Registry, TreeSet};

    #[test]
    fn the_shapes_load_with_their_leaf_counts() {
        let registry = Registry::with_builtins();
        for (name, leaves, successes) in [
            ("bt_a", 1000, 1000),
            ("bt_b_full", 4096, 3277),
            ("bt_b_mod3", 4096, 1366),
        ] {
            let yaml = btcpp_benchmark(name).unwrap();
            assert_eq!(yaml.matches("- Always").count(), leaves, "{name}");
            assert_eq!(yaml.matches("AlwaysSuccess").count(), successes, "{name}");
            TreeSet::load_str(&yaml, name, &registry, None).unwrap();
        }
    }
}
