//! Nearest-neighbour search over a growing set of joint-space points (an RRT's nodes): a
//! bucket k-d tree that splits a bucket of more than [`BUCKET`] points at the midpoint of its
//! widest coordinate, so coordinates that never vary (a pinned base) are never split on and
//! points arriving in any order need no rebuild. A query descends to the nearer side first and
//! skips the farther side of a split at `value` when `(q[dim] − value)² ≥ d²_best`.
//!
//! The points themselves stay in the caller's flat storage (`dof` values each); the index
//! holds their numbers.

/// Points a leaf holds before it splits.
const BUCKET: usize = 16;

#[derive(Debug, Clone)]
enum Node {
    Leaf(Vec<u32>),
    Split {
        dim: usize,
        value: f64,
        below: usize,
        above: usize,
    },
}

/// The index over points `0..len` of a flat point array.
#[derive(Debug, Clone)]
pub(crate) struct NearestIndex {
    dof: usize,
    nodes: Vec<Node>,
    stack: Vec<(usize, f64)>,
}

impl NearestIndex {
    pub(crate) fn new(dof: usize) -> Self {
        Self {
            dof,
            nodes: vec![Node::Leaf(Vec::new())],
            stack: Vec::new(),
        }
    }

    fn point(points: &[f64], dof: usize, i: u32) -> &[f64] {
        let i = i as usize;
        &points[i * dof..(i + 1) * dof]
    }

    /// Adds point `i` of `points` (which must already hold it).
    pub(crate) fn insert(&mut self, points: &[f64], i: u32) {
        let dof = self.dof;
        let p = Self::point(points, dof, i);
        let mut n = 0;
        loop {
            match &mut self.nodes[n] {
                Node::Split {
                    dim,
                    value,
                    below,
                    above,
                } => n = if p[*dim] < *value { *below } else { *above },
                Node::Leaf(members) => {
                    members.push(i);
                    if members.len() > BUCKET {
                        self.split(points, n);
                    }
                    return;
                }
            }
        }
    }

    /// Splits leaf `n` at the midpoint of its widest coordinate (not when all its points
    /// coincide).
    fn split(&mut self, points: &[f64], n: usize) {
        let dof = self.dof;
        let Node::Leaf(members) = &self.nodes[n] else {
            return;
        };
        let (mut dim, mut lo, mut hi) = (0, 0.0, 0.0);
        for d in 0..dof {
            let (mut min, mut max) = (f64::INFINITY, f64::NEG_INFINITY);
            for &m in members {
                let v = Self::point(points, dof, m)[d];
                min = min.min(v);
                max = max.max(v);
            }
            if max - min > hi - lo {
                (dim, lo, hi) = (d, min, max);
            }
        }
        if hi <= lo {
            return;
        }
        let value = 0.5 * (lo + hi);
        // The midpoint of a positive spread leaves the minimum below and the maximum above.
        let (below, above): (Vec<u32>, Vec<u32>) = members
            .iter()
            .partition(|&&m| Self::point(points, dof, m)[dim] < value);
        let b = self.nodes.len();
        self.nodes.push(Node::Leaf(below));
        self.nodes.push(Node::Leaf(above));
        self.nodes[n] = Node::Split {
            dim,
            value,
            below: b,
            above: b + 1,
        };
    }

    /// The indexed point nearest to `q` and its squared distance (`None` when empty).
    pub(crate) fn nearest(&mut self, points: &[f64], q: &[f64]) -> Option<(u32, f64)> {
        let dof = self.dof;
        let mut best: Option<(u32, f64)> = None;
        let mut best_d = f64::INFINITY;
        self.stack.clear();
        self.stack.push((0, 0.0));
        while let Some((n, bound)) = self.stack.pop() {
            if bound >= best_d {
                continue;
            }
            match &self.nodes[n] {
                Node::Leaf(members) => {
                    for &m in members {
                        let p = Self::point(points, dof, m);
                        let mut d = 0.0;
                        for (a, b) in p.iter().zip(q) {
                            d += (a - b) * (a - b);
                            if d >= best_d {
                                break;
                            }
                        }
                        if d < best_d {
                            best_d = d;
                            best = Some((m, d));
                        }
                    }
                }
                Node::Split {
                    dim,
                    value,
                    below,
                    above,
                } => {
                    let off = q[*dim] - value;
                    let (near, far) = if off < 0.0 {
                        (*below, *above)
                    } else {
                        (*above, *below)
                    };
                    // Far side first on the stack, so the near side is searched first.
                    self.stack.push((far, bound.max(off * off)));
                    self.stack.push((near, bound));
                }
            }
        }
        best
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use rand::{Rng, SeedableRng};
    use rand_chacha::ChaCha8Rng;

    #[test]
    fn agrees_with_a_linear_scan() {
        let dof = 6;
        let mut rng = ChaCha8Rng::seed_from_u64(5);
        let mut points = Vec::new();
        let mut index = NearestIndex::new(dof);
        for i in 0..3000u32 {
            // Two pinned coordinates and a clustered one, as an RRT's nodes have.
            for d in 0..dof {
                points.push(match d {
                    0 => 0.3,
                    1 => -1.0,
                    2 => (i / 300) as f64 * 0.01,
                    _ => rng.random_range(-2.0..2.0),
                });
            }
            index.insert(&points, i);
            if i % 97 == 0 || i < 40 {
                let q: Vec<f64> = (0..dof).map(|_| rng.random_range(-2.5..2.5)).collect();
                let (_, d) = index.nearest(&points, &q).unwrap();
                let brute = points
                    .chunks_exact(dof)
                    .map(|p| {
                        p.iter()
                            .zip(&q)
                            .map(|(a, b)| (a - b) * (a - b))
                            .sum::<f64>()
                    })
                    .fold(f64::INFINITY, f64::min);
                assert_eq!(d, brute, "after {} points", i + 1);
            }
        }
        // Many copies of one point do not split forever.
        let mut same = NearestIndex::new(2);
        let pts = vec![1.0; 2 * 100];
        for i in 0..100 {
            same.insert(&pts, i);
        }
        assert_eq!(same.nearest(&pts, &[0.0, 0.0]).unwrap().1, 2.0);
        assert!(NearestIndex::new(3).nearest(&[], &[0.0; 3]).is_none());
    }
}
