//! Ticks per second of a tree ticked from Idle, for `jamb bench engine` and
//! `cargo bench --bench engine` alike.

use std::time::{Duration, Instant};

use crate::bt::tree::Tree;

/// Ticks the tree from Idle (a `tick_once`, then a halt) for `budget`, in
/// doubling batches so the clock is read rarely; returns root ticks per second.
pub fn tick_rate(tree: &mut Tree, budget: Duration) -> f64 {
    let start = Instant::now();
    let mut ticks = 0u64;
    let mut batch = 16u64;
    while start.elapsed() < budget {
        for _ in 0..batch {
            tree.tick_once();
            tree.halt();
        }
        ticks += batch;
        batch = (batch * 2).min(4096);
    }
    ticks as f64 / start.elapsed().as_secs_f64()
}
