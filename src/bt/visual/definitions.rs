//! The picture of a tree file: the main tree first, then every subtree it
//! uses drawn once as a section of its own, each place that uses one drawn
//! as a reference box (`→ GraspHandle`). A tree used many times is read
//! once, and the picture grows with the file, not with the instances.
//! `expand` draws each instance inline instead, as a run builds it.

use std::collections::{BTreeMap, HashMap};

use crate::bt::loader::ResolvedNode;
use crate::bt::registry::Role;
use crate::bt::TreeSet;

use super::figure::{label, Figure, Item, Section};

/// Draws `set` from its main tree.
pub fn from_tree_set(set: &TreeSet, expand: bool) -> Figure {
    let mut b = Builder {
        set,
        expand,
        next_id: 0,
        queued: vec![set.main.clone()],
        uses: BTreeMap::new(),
        expanding: Vec::new(),
    };
    let mut sections = Vec::new();
    let mut next = 0;
    while let Some(tree) = b.queued.get(next).cloned() {
        next += 1;
        if let Some(section) = b.section(&tree) {
            sections.push((tree, section));
        }
    }
    for (i, (tree, section)) in sections.iter_mut().enumerate() {
        let what = if i == 0 {
            "main tree".to_string()
        } else {
            match b.uses.get(tree).copied().unwrap_or(0) {
                1 => "subtree, used once".to_string(),
                n => format!("subtree, used {n} times"),
            }
        };
        section.heading = Some(format!("{tree} — {what}"));
    }
    Figure {
        sections: sections.into_iter().map(|(_, s)| s).collect(),
        foldable: false,
    }
}

struct Builder<'a> {
    set: &'a TreeSet,
    expand: bool,
    next_id: usize,
    /// Trees to draw as sections, in the order they are first referenced.
    queued: Vec<String>,
    /// How many reference boxes name each tree.
    uses: BTreeMap<String, usize>,
    /// The trees being expanded inline (a tree inside itself is not expanded again).
    expanding: Vec<String>,
}

impl Builder<'_> {
    fn section(&mut self, tree: &str) -> Option<Section> {
        let root = &self.set.trees.get(tree)?.root;
        let mut items = Vec::new();
        self.expanding.push(tree.to_string());
        self.node(root, 0, tree, 1, &mut items);
        self.expanding.pop();
        Some(Section {
            heading: None,
            anchor: Some(format!("tree-{tree}")),
            items,
        })
    }

    /// Adds `n` and what is under it; `nth` > 1 marks the nth sibling of the
    /// same name, whose path gets a `#nth` suffix as in a built tree.
    fn node(
        &mut self,
        n: &ResolvedNode,
        depth: usize,
        parent: &str,
        nth: usize,
        items: &mut Vec<Item>,
    ) {
        let name = n.instance_name();
        let path = if nth > 1 {
            format!("{parent}/{name}#{nth}")
        } else {
            format!("{parent}/{name}")
        };
        let condition = self
            .set
            .registry()
            .spec(&n.kind)
            .is_some_and(|s| s.condition);
        let role = Role::of(n.category, condition);
        let ports = written_ports(n);
        let box_label = match (&n.subtree, &n.name) {
            (Some((tree, _)), Some(name)) if self.expand => format!("{tree} \"{name}\""),
            (Some((tree, _)), None) if self.expand => tree.clone(),
            (Some((tree, _)), Some(name)) => format!("→ {tree} \"{name}\""),
            (Some((tree, _)), None) => format!("→ {tree}"),
            (None, _) => label(&n.kind, n.name.as_deref().unwrap_or("")),
        };
        let mut title = format!("{path}\n{} ({}) at {}", n.kind, role.name(), n.location);
        if let Some((tree, _)) = &n.subtree {
            if !self.expand {
                title.push_str(&format!("\ndrawn once, as the section {tree}"));
            }
        }
        for p in &ports {
            title.push_str(&format!("\n{p}"));
        }
        items.push(Item {
            id: format!("n{}", self.next_id),
            depth,
            role,
            label: box_label,
            detail: ports.join(", "),
            title,
            class: String::new(),
        });
        self.next_id += 1;
        if let Some((tree, _)) = &n.subtree {
            self.reference(tree, depth, &path, items);
        }
        let mut seen: HashMap<&str, usize> = HashMap::new();
        for child in &n.children {
            let count = seen.entry(child.instance_name()).or_insert(0);
            *count += 1;
            self.node(child, depth + 1, &path, *count, items);
        }
    }

    /// A subtree instance: drawn inline when expanding, else queued as a section.
    fn reference(&mut self, tree: &str, depth: usize, path: &str, items: &mut Vec<Item>) {
        *self.uses.entry(tree.to_string()).or_insert(0) += 1;
        if !self.expand {
            if !self.queued.iter().any(|t| t == tree) {
                self.queued.push(tree.to_string());
            }
            return;
        }
        let Some(body) = self.set.trees.get(tree) else {
            return;
        };
        if self.expanding.iter().any(|t| t == tree) {
            return;
        }
        self.expanding.push(tree.to_string());
        self.node(&body.root, depth + 1, path, 1, items);
        self.expanding.pop();
    }
}

/// The ports, parameters and conditions written on a node, `name: value`,
/// in the order written (defaults are left out: they are not in the file).
fn written_ports(n: &ResolvedNode) -> Vec<String> {
    n.written
        .iter()
        .filter(|a| !(n.subtree.is_some() && a.name == "id"))
        .map(|a| {
            let value = match (a.value.as_str(), n.ports.values.get(&a.name)) {
                (Some(text), _) => text.to_string(),
                (None, Some(crate::bt::PortValue::Literal(v))) => v.to_string(),
                _ => a.value.shape().to_string(),
            };
            format!("{}: {value}", a.name)
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::bt::Registry;

    const FILE: &str = "main: Main
trees:
  Main:
    root:
      Sequence:
        - Inner: { x: \"{a}\" }
        - Inverter:
            Inner: { x: \"{b}\" }
        - AlwaysSuccess
  Inner:
    ports:
      x: { type: string, default: '' }
    root:
      Fallback:
        - AlwaysFailure
        - Script: { code: \"y := 1\" }
";

    fn set() -> TreeSet {
        TreeSet::load_str(FILE, "test.yaml", &Registry::with_builtins(), None).unwrap()
    }

    #[test]
    fn a_subtree_is_drawn_once_and_referenced_twice() {
        let f = from_tree_set(&set(), false);
        let headings: Vec<_> = f.sections.iter().map(|s| s.heading.clone()).collect();
        assert_eq!(
            headings,
            [
                Some("Main — main tree".to_string()),
                Some("Inner — subtree, used 2 times".to_string())
            ]
        );
        let labels: Vec<_> = f.sections[0].items.iter().map(|i| &i.label).collect();
        assert_eq!(
            labels,
            [
                "Sequence",
                "→ Inner",
                "Inverter",
                "→ Inner",
                "AlwaysSuccess"
            ]
        );
        assert_eq!(f.sections[0].items[1].detail, "x: {a}");
        assert_eq!(f.sections[0].items[1].role, Role::SubTree);
        assert_eq!(f.sections[1].items[2].detail, "code: y := 1");
        assert_eq!(f.sections[1].items[0].depth, 0);
    }

    #[test]
    fn expanded_every_instance_is_drawn_inline() {
        let f = from_tree_set(&set(), true);
        assert_eq!(f.sections.len(), 1);
        let labels: Vec<_> = f.items().map(|i| (i.label.as_str(), i.depth)).collect();
        assert_eq!(
            labels,
            [
                ("Sequence", 0),
                ("Inner", 1),
                ("Fallback", 2),
                ("AlwaysFailure", 3),
                ("Script", 3),
                ("Inverter", 1),
                ("Inner", 2),
                ("Fallback", 3),
                ("AlwaysFailure", 4),
                ("Script", 4),
                ("AlwaysSuccess", 1),
            ]
        );
        assert!(f
            .items()
            .nth(4)
            .unwrap()
            .title
            .starts_with("Main/Sequence/Inner/Fallback/Script\n"));
    }
}
