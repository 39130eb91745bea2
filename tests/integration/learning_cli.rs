//! `jamb learn` end to end: JSON lines with the promised fields.

use std::path::PathBuf;
use std::process::Command;

use jamb::learning::synthetic::{observe, Mechanism, Observation};
use jamb::learning::trajectory::format_trajectory;
use nalgebra::Isometry3;
use rand::SeedableRng;
use rand_chacha::ChaCha8Rng;

fn write_door(dir: &std::path::Path, name: &str, mech: Mechanism, q_end: f64) -> PathBuf {
    let obs = Observation {
        count: 30,
        sigma: 0.004,
        outlier_ratio: 0.0,
        outlier_extent: 0.0,
    };
    let pts = observe(
        &mech.model(&Isometry3::identity()),
        q_end,
        &obs,
        &mut ChaCha8Rng::seed_from_u64(4),
    );
    let path = dir.join(name);
    std::fs::write(&path, format!("# synthetic\n{}", format_trajectory(&pts))).unwrap();
    path
}

fn scratch(name: &str) -> PathBuf {
    let dir = PathBuf::from(env!("CARGO_TARGET_TMPDIR"))
        .join(format!("learning_cli_{name}_{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap();
    dir
}

fn jamb(args: &[&str]) -> (bool, String) {
    let out = Command::new(env!("CARGO_BIN_EXE_jamb"))
        .args(args)
        .output()
        .unwrap();
    (out.status.success(), String::from_utf8(out.stdout).unwrap())
}

#[test]
fn learn_prints_one_json_object_per_file() {
    let dir = scratch("files");
    let door = write_door(
        &dir,
        "door.txt",
        Mechanism::Revolute {
            radius: 0.7,
            hinge_left: true,
        },
        1.2,
    );
    let drawer = write_door(&dir, "drawer.txt", Mechanism::Prismatic, 0.35);
    let (ok, out) = jamb(&["learn", door.to_str().unwrap(), drawer.to_str().unwrap()]);
    assert!(ok);
    let lines: Vec<serde_json::Value> = out
        .lines()
        .map(|l| serde_json::from_str(l).unwrap())
        .collect();
    assert_eq!(lines.len(), 2);
    assert_eq!(lines[0]["model"], "revolute");
    assert_eq!(lines[1]["model"], "prismatic");
    for l in &lines {
        for key in [
            "file",
            "model",
            "posterior",
            "params",
            "gamma",
            "micros",
            "outlier_ratio",
        ] {
            assert!(!l[key].is_null(), "missing {key}");
        }
        let total: f64 = ["rigid", "prismatic", "revolute"]
            .iter()
            .map(|k| l["posterior"][k].as_f64().unwrap())
            .sum();
        assert!((total - 1.0).abs() < 1e-9);
    }
    let r = lines[0]["params"]["revolute"]["radius"].as_f64().unwrap();
    assert!((r - 0.7).abs() < 0.02, "radius {r}");
    assert_eq!(
        lines[1]["params"]["prismatic"]["direction"]
            .as_array()
            .unwrap()
            .len(),
        3
    );
    assert!(lines[0]["params"]["revolute"]["center"].is_array());
    assert!(lines[0]["params"]["revolute"]["axis"].is_array());
    assert!(lines[1]["params"]["prismatic"]["origin"].is_array());
}

#[test]
fn incremental_and_prior_modes() {
    let dir = scratch("modes");
    let door = write_door(
        &dir,
        "door.txt",
        Mechanism::Revolute {
            radius: 0.7,
            hinge_left: true,
        },
        1.2,
    );
    let (ok, out) = jamb(&["learn", "--incremental", door.to_str().unwrap()]);
    assert!(ok);
    let lines: Vec<serde_json::Value> = out
        .lines()
        .map(|l| serde_json::from_str(l).unwrap())
        .collect();
    assert_eq!(
        lines.len(),
        31,
        "one line per observation plus the final report"
    );
    assert_eq!(lines[0]["step"], 1);
    assert_eq!(lines[29]["step"], 30);
    // Priors from a directory of earlier openings of the same kind of door.
    let prior_dir = dir.join("prior");
    std::fs::create_dir_all(&prior_dir).unwrap();
    write_door(
        &prior_dir,
        "earlier.txt",
        Mechanism::Revolute {
            radius: 0.7,
            hinge_left: true,
        },
        1.4,
    );
    let (ok, out) = jamb(&[
        "learn",
        "--prior",
        prior_dir.to_str().unwrap(),
        door.to_str().unwrap(),
    ]);
    assert!(ok);
    let v: serde_json::Value = serde_json::from_str(out.trim()).unwrap();
    assert_eq!(v["prior"]["merged_with"], 0);
    assert_eq!(v["model"], "revolute");
    // Unreadable input is an error exit, not a panic.
    let bad = dir.join("bad.txt");
    std::fs::write(&bad, "1 2\n").unwrap();
    let (ok, _) = jamb(&["learn", bad.to_str().unwrap()]);
    assert!(!ok);
}
