//! What a picture of a tree shows, before any geometry: sections (a tree
//! each), and in each the nodes depth first with their depth, role, label,
//! detail and hover text. `jamb tree --svg` fills one from a tree file
//! (see `definitions`), the run page from a run's outline.

use crate::bt::registry::Role;
use crate::bt::tree::OutlineNode;

/// One node's box.
#[derive(Debug, Clone, PartialEq)]
pub struct Item {
    /// The element id (`n12`): the run page finds a node's box by it.
    pub id: String,
    /// Nesting depth within its section (0: the section's root).
    pub depth: usize,
    pub role: Role,
    /// In the box: the kind and the written name, or `→ Tree` for a reference.
    pub label: String,
    /// Beside the box: the ports as written, or what a run did.
    pub detail: String,
    /// On hover: the full path, the kind, where it is written, every port.
    pub title: String,
    /// Extra classes for a page's style sheet (`status-success`).
    pub class: String,
}

/// One tree drawn as an indented outline, under an optional heading.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct Section {
    pub heading: Option<String>,
    /// The id of the section's group (`tree-GraspHandle`), when it has one.
    pub anchor: Option<String>,
    pub items: Vec<Item>,
}

/// A whole picture.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct Figure {
    pub sections: Vec<Section>,
    /// Boxes with children carry a fold mark (the run page folds them on a click).
    pub foldable: bool,
}

impl Figure {
    pub fn items(&self) -> impl Iterator<Item = &Item> {
        self.sections.iter().flat_map(|s| s.items.iter())
    }
}

/// The role of an outline node; traces written before roles were recorded
/// only tell leaves, subtrees and the rest apart.
pub fn outline_role(node: &OutlineNode) -> Role {
    match node.role {
        Some(role) => role,
        None if node.kind == "SubTree" => Role::SubTree,
        None if node.is_leaf => Role::Action,
        None => Role::Control,
    }
}

/// The label of a node: its kind, and its name when the file gave one.
pub fn label(kind: &str, name: &str) -> String {
    if name.is_empty() || name == kind {
        kind.to_string()
    } else {
        format!("{kind} \"{name}\"")
    }
}

/// A run's tree (subtrees expanded, as it ran) as one section; `class(i)` and
/// `detail(i)` give the page's status class and counts of node `i`.
pub fn from_outline(
    nodes: &[OutlineNode],
    class: &dyn Fn(usize) -> String,
    detail: &dyn Fn(usize) -> String,
) -> Figure {
    let index: std::collections::HashMap<usize, usize> =
        nodes.iter().enumerate().map(|(i, n)| (n.id, i)).collect();
    let mut children: Vec<Vec<usize>> = vec![Vec::new(); nodes.len()];
    let mut roots = Vec::new();
    for (i, n) in nodes.iter().enumerate() {
        match n.parent.and_then(|p| index.get(&p)).filter(|&&p| p != i) {
            Some(&p) => children[p].push(i),
            None => roots.push(i),
        }
    }
    let mut items = Vec::with_capacity(nodes.len());
    let mut seen = vec![false; nodes.len()];
    // Depth first with an explicit stack: an outline from a damaged trace
    // may be deep or even loop, and must not overflow or hang.
    // Nodes no root reaches (a damaged trace) are drawn as roots of their own.
    let starts = roots.into_iter().chain(0..nodes.len());
    let mut stack: Vec<(usize, usize)> = Vec::new();
    for start in starts {
        stack.push((start, 0));
        while let Some((i, depth)) = stack.pop() {
            if std::mem::replace(&mut seen[i], true) {
                continue;
            }
            let n = &nodes[i];
            let label = match outline_role(n) {
                Role::SubTree => n.name.clone(),
                _ => label(&n.kind, &n.name),
            };
            items.push(Item {
                id: format!("n{}", n.id),
                depth,
                role: outline_role(n),
                label,
                detail: detail(i),
                title: format!("{} ({})", n.path, n.kind),
                class: class(i),
            });
            stack.extend(children[i].iter().rev().map(|&c| (c, depth + 1)));
        }
    }
    Figure {
        sections: vec![Section {
            heading: None,
            anchor: None,
            items,
        }],
        foldable: true,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn node(id: usize, parent: Option<usize>, kind: &str, leaf: bool) -> OutlineNode {
        OutlineNode {
            id,
            parent,
            path: format!("n{id}"),
            kind: kind.into(),
            name: kind.into(),
            is_leaf: leaf,
            role: None,
        }
    }

    #[test]
    fn an_outline_becomes_one_section_depth_first() {
        let nodes = vec![
            node(0, None, "Sequence", false),
            node(1, Some(0), "SubTree", false),
            node(2, Some(1), "Grasp", true),
            node(3, Some(0), "Say", true),
        ];
        let f = from_outline(&nodes, &|_| String::new(), &|_| String::new());
        let depths: Vec<_> = f.items().map(|i| (i.id.as_str(), i.depth)).collect();
        assert_eq!(depths, [("n0", 0), ("n1", 1), ("n2", 2), ("n3", 1)]);
        let roles: Vec<_> = f.items().map(|i| i.role).collect();
        assert_eq!(
            roles,
            [Role::Control, Role::SubTree, Role::Action, Role::Action]
        );
    }

    #[test]
    fn a_looping_outline_ends() {
        let nodes = vec![node(0, Some(1), "A", false), node(1, Some(0), "B", false)];
        let f = from_outline(&nodes, &|_| String::new(), &|_| String::new());
        assert_eq!(f.items().count(), 2, "every node is drawn once");
    }
}
