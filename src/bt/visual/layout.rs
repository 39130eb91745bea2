//! A tidy top-down layout: leaves take consecutive columns, each parent is
//! centred over its children, depth gives the row.

use crate::bt::tree::OutlineNode;

/// Where a node is drawn, in grid units (column, row).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Placement {
    pub x: f64,
    pub y: f64,
}

/// Places every node of an outline (indexed like the outline).
pub fn layout(nodes: &[OutlineNode]) -> Vec<Placement> {
    let index: std::collections::HashMap<usize, usize> =
        nodes.iter().enumerate().map(|(i, n)| (n.id, i)).collect();
    let mut children: Vec<Vec<usize>> = vec![Vec::new(); nodes.len()];
    let mut roots = Vec::new();
    for (i, n) in nodes.iter().enumerate() {
        match n.parent.and_then(|p| index.get(&p)) {
            Some(&p) => children[p].push(i),
            None => roots.push(i),
        }
    }
    let mut places = vec![Placement { x: 0.0, y: 0.0 }; nodes.len()];
    let mut next_column = 0.0;
    fn place(
        i: usize,
        depth: usize,
        children: &[Vec<usize>],
        places: &mut [Placement],
        next: &mut f64,
    ) {
        if children[i].is_empty() {
            places[i] = Placement {
                x: *next,
                y: depth as f64,
            };
            *next += 1.0;
            return;
        }
        for &c in &children[i] {
            place(c, depth + 1, children, places, next);
        }
        let first = places[children[i][0]].x;
        let last = places[*children[i].last().unwrap_or(&children[i][0])].x;
        places[i] = Placement {
            x: (first + last) / 2.0,
            y: depth as f64,
        };
    }
    for r in roots {
        place(r, 0, &children, &mut places, &mut next_column);
    }
    places
}

#[cfg(test)]
mod tests {
    use super::*;

    fn node(id: usize, parent: Option<usize>) -> OutlineNode {
        OutlineNode {
            id,
            parent,
            path: format!("n{id}"),
            kind: "K".into(),
            name: "K".into(),
            is_leaf: false,
            role: None,
        }
    }

    #[test]
    fn parents_are_centred_over_children() {
        let nodes = vec![
            node(0, None),
            node(1, Some(0)),
            node(2, Some(1)),
            node(3, Some(1)),
            node(4, Some(0)),
        ];
        let p = layout(&nodes);
        assert_eq!(p[2].x, 0.0);
        assert_eq!(p[3].x, 1.0);
        assert_eq!(p[1].x, 0.5);
        assert_eq!(p[4].x, 2.0);
        assert_eq!(p[0].x, 1.25);
        assert_eq!(p[3].y, 2.0);
    }
}
