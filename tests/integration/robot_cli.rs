//! `jamb fk` and `jamb ik` end to end through the binary.

use std::process::Command;

use jamb::geometry::isometry_to_row_major;
use jamb::robot::{KinematicChain, RobotModel};
use rand::SeedableRng;
use rand_chacha::ChaCha8Rng;

const ARM7: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/urdf/arm7.urdf");
const HSR: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/urdf/hsrb.urdf");

#[test]
fn fk_prints_the_pose() {
    let out = Command::new(env!("CARGO_BIN_EXE_jamb"))
        .args([
            "fk",
            "--urdf",
            HSR,
            "--tip",
            "hand_palm_link",
            "--base",
            "base_footprint",
            "--q",
            "0.2,-0.5,0.3,-1.0,0.4",
            "--json",
        ])
        .output()
        .unwrap();
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let m: [[f64; 4]; 4] = serde_json::from_slice(&out.stdout).unwrap();
    let model = RobotModel::from_urdf_file(HSR).unwrap();
    let chain = KinematicChain::new(&model, "base_footprint", "hand_palm_link").unwrap();
    let expected = isometry_to_row_major(&chain.forward(&[0.2, -0.5, 0.3, -1.0, 0.4]).unwrap());
    for r in 0..4 {
        for c in 0..4 {
            assert!((m[r][c] - expected[r][c]).abs() < 1e-12);
        }
    }
    let bad = Command::new(env!("CARGO_BIN_EXE_jamb"))
        .args(["fk", "--urdf", HSR, "--tip", "hand_palm_link", "--q", "1,2"])
        .output()
        .unwrap();
    assert!(!bad.status.success());
    assert!(String::from_utf8_lossy(&bad.stderr).contains("odom_x"));
}

#[test]
fn ik_solves_cases_from_json() {
    let model = RobotModel::from_urdf_file(ARM7).unwrap();
    let chain = KinematicChain::new(&model, "arm7_link0", "arm7_hand_tcp").unwrap();
    let mut rng = ChaCha8Rng::seed_from_u64(4);
    let mut qc = vec![0.0; 7];
    let mut cases = Vec::new();
    for i in 0..10 {
        let q = model.random_configuration(&mut rng);
        chain.extract(&q, &mut qc).unwrap();
        let target = isometry_to_row_major(&chain.forward(&qc).unwrap());
        if i % 2 == 0 {
            cases.push(serde_json::json!({ "target": target }));
        } else {
            cases.push(serde_json::json!({ "target": target, "seed": vec![0.1; 7] }));
        }
    }
    // One unreachable target, 3 m away.
    cases.push(serde_json::json!({ "target": [[1,0,0,3],[0,1,0,0],[0,0,1,0],[0,0,0,1]] }));
    let path = std::env::temp_dir().join(format!("jamb_ik_cases_{}.json", std::process::id()));
    std::fs::write(&path, serde_json::to_string(&cases).unwrap()).unwrap();
    let out = Command::new(env!("CARGO_BIN_EXE_jamb"))
        .args([
            "ik",
            "--urdf",
            ARM7,
            "--base",
            "arm7_link0",
            "--tip",
            "arm7_hand_tcp",
            "--cases",
        ])
        .arg(&path)
        .output()
        .unwrap();
    std::fs::remove_file(&path).ok();
    let stdout = String::from_utf8(out.stdout).unwrap();
    let lines: Vec<serde_json::Value> = stdout
        .lines()
        .map(|l| serde_json::from_str(l).unwrap())
        .collect();
    assert_eq!(lines.len(), 12, "{stdout}");
    for case in &lines[..10] {
        assert_eq!(case["ok"], true, "{case}");
        assert!(case["pos_err_m"].as_f64().unwrap() < 1e-3);
        assert!(case["rot_err_rad"].as_f64().unwrap() < 1e-2);
        assert_eq!(case["q"].as_array().unwrap().len(), 7);
    }
    assert_eq!(lines[10]["ok"], false);
    assert!(lines[10]["pos_err_m"].as_f64().unwrap() > 1.0);
    let summary = &lines[11]["summary"];
    assert_eq!(summary["solved"], 10);
    assert_eq!(summary["cases"], 11);
    assert_eq!(out.status.code(), Some(1));
}
