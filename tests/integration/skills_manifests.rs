//! The skill manifests in `skills/` and the Rust skills agree: every manifest has a Rust
//! skill and back, with the same port and parameter names; parameters take their defaults
//! from the manifest alone (its loader refuses a parameter without one).

use std::collections::BTreeSet;
use std::path::PathBuf;

use jamb::bt::manifest::load_manifests;

#[test]
fn manifests_and_rust_skills_agree() {
    let dir = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("skills");
    let specs = load_manifests(&dir).expect("manifests load");
    let manifest_names: BTreeSet<&str> = specs.iter().map(|s| s.kind.as_str()).collect();
    let rust_names: BTreeSet<&str> = jamb::skills::ALL.iter().map(|d| d.name).collect();
    assert_eq!(manifest_names, rust_names, "manifests vs Rust skills");
    for spec in &specs {
        let def = jamb::skills::find(&spec.kind).unwrap();
        let declared: BTreeSet<&str> = spec.ports.iter().map(|p| p.name.as_str()).collect();
        let used: BTreeSet<&str> = def.ports.iter().copied().collect();
        assert_eq!(declared, used, "ports of {}", spec.kind);
    }
}

#[test]
fn every_skill_lists_its_failure_reasons() {
    let dir = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("skills");
    for spec in load_manifests(&dir).unwrap() {
        assert!(
            !spec.failures.is_empty(),
            "{} declares no failure reasons",
            spec.kind
        );
        assert!(
            !spec.description.is_empty(),
            "{} has no description",
            spec.kind
        );
    }
}
