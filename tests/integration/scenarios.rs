//! Runs every scenario file under tests/scenarios/ (as `jamb test` does).

use std::path::PathBuf;

use jamb::bt::testing::run_scenarios;

#[test]
fn all_scenarios_pass() {
    let root = PathBuf::from(env!("CARGO_MANIFEST_DIR"));
    let registry = jamb::cli::palette::registry(Some(&root.join("skills")), None)
        .expect("skill manifests load");
    let reports = run_scenarios(&[root.join("tests/scenarios")], &registry);
    assert!(
        reports.len() >= 30,
        "expected the engine scenarios, found {}",
        reports.len()
    );
    let failed: Vec<String> = reports
        .iter()
        .filter(|r| !r.passed)
        .map(|r| {
            format!(
                "{}:\n  {}\n  trace:\n    {}",
                r.file,
                r.problems.join("\n  "),
                r.trace.join("\n    ")
            )
        })
        .collect();
    assert!(
        failed.is_empty(),
        "{} of {} scenarios failed:\n{}",
        failed.len(),
        reports.len(),
        failed.join("\n")
    );
}
