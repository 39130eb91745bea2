//! A writer process killed in the middle of a transaction loses nothing it had
//! committed and leaves no corruption; readers meanwhile see whole transactions.
//!
//! The test re-runs its own binary as the writer child (selected by an
//! environment variable), kills it with SIGKILL right after it announces the
//! start of a transaction, and reopens the database.

use std::io::{BufRead, BufReader, Write};
use std::path::{Path, PathBuf};
use std::process::{Command, Stdio};

use jamb::learning::{ArticulationModel, DoorClass};
use jamb::semantic_map::{DoorRecord, HandlePose, SemanticMap};
use nalgebra::Vector3;

const WRITER_ENV: &str = "JAMB_TEST_MAP_WRITER_DB";
const BATCH: u64 = 5;
const TEST_NAME: &str = "semantic_map_crash::writer_killed_mid_transaction_loses_nothing_committed";

/// The door the writer stores as number `i`: a pure function of `i`.
fn door_for(i: u64) -> DoorRecord {
    let f = i as f64;
    let class = DoorClass::ALL[(i % 4) as usize];
    let mut door = DoorRecord::new(
        format!("door-{i:06}"),
        class,
        HandlePose {
            position: Vector3::new(f * 0.01, -f * 0.02, 0.9),
            orientation: [0.0, 0.0, (f * 0.1).sin(), (f * 0.1).cos()],
        },
    );
    door.model = Some(ArticulationModel::Revolute {
        center: Vector3::new(f, 1.0, 0.9),
        axis: Vector3::z(),
        radius: 0.5 + f * 1e-3,
        reference: Vector3::x(),
    });
    door.trajectory = (0..400)
        .map(|k| Vector3::new(f + k as f64 * 1e-3, (k as f64).sin(), 0.9))
        .collect();
    door.opening = Some(1.0 + f * 1e-4);
    door.last_opened_unix = Some(1_700_000_000 + i as i64);
    door.failures = (i % 7) as u32;
    door
}

/// The child: writes batches of doors forever, one transaction each. Before
/// transaction K it prints `@@begin K` and waits for a line on stdin; after it, it
/// prints `@@committed K`.
fn writer_loop(db: &Path) -> ! {
    let mut map = SemanticMap::open(db).expect("writer opens the map");
    let mut k: u64 = map
        .meta("batches")
        .expect("meta")
        .map_or(0, |v| v.parse().expect("counter"));
    let stdout = std::io::stdout();
    let mut go = BufReader::new(std::io::stdin()).lines();
    loop {
        k += 1;
        let doors: Vec<DoorRecord> = ((k - 1) * BATCH..k * BATCH).map(door_for).collect();
        {
            let mut out = stdout.lock();
            writeln!(out, "@@begin {k}").unwrap();
            out.flush().unwrap();
        }
        if go.next().is_none() {
            std::process::exit(0);
        }
        map.upsert_doors_atomically(&doors, Some(("batches", &k.to_string())))
            .expect("write");
        let mut out = stdout.lock();
        writeln!(out, "@@committed {k}").unwrap();
        out.flush().unwrap();
    }
}

fn scratch_db() -> PathBuf {
    let dir = PathBuf::from(env!("CARGO_TARGET_TMPDIR"))
        .join(format!("semantic_map_crash_{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap();
    dir.join("map.sqlite")
}

#[test]
fn writer_killed_mid_transaction_loses_nothing_committed() {
    if let Some(db) = std::env::var_os(WRITER_ENV) {
        writer_loop(Path::new(&db));
    }
    let db = scratch_db();
    let mut last_committed = 0u64;
    for round in 0..3u64 {
        let mut child = Command::new(std::env::current_exe().unwrap())
            .args(["--exact", TEST_NAME, "--nocapture", "--test-threads=1"])
            .env(WRITER_ENV, &db)
            .stdout(Stdio::piped())
            .stdin(Stdio::piped())
            .stderr(Stdio::null())
            .spawn()
            .expect("spawn writer");
        let reader_map = SemanticMap::open(&db).expect("reader opens while the writer runs");
        let target = last_committed + 4 + 3 * round;
        let mut lines = BufReader::new(child.stdout.take().unwrap()).lines();
        let mut stdin = child.stdin.take().unwrap();
        let mut began = 0;
        let mut reads = 0;
        for line in lines.by_ref() {
            let line = line.unwrap();
            // libtest may print `test NAME ... ` before the first line.
            let word = |w: &str| line.find(w).map(|i| line[i + w.len()..].trim().to_string());
            if let Some(k) = word("@@committed ") {
                last_committed = k.parse().unwrap();
                // A concurrent reader sees whole transactions only.
                let n = reader_map.doors().unwrap().len() as u64;
                assert_eq!(n % BATCH, 0, "reader saw a partial transaction ({n} doors)");
                assert!(n >= last_committed * BATCH);
                reads += 1;
            } else if let Some(k) = word("@@begin ") {
                began = k.parse().unwrap();
                writeln!(stdin, "go").unwrap();
                stdin.flush().unwrap();
                if began > target {
                    // Let the writer get into the transaction, then kill it.
                    std::thread::sleep(std::time::Duration::from_micros(300 * (round + 1)));
                    break;
                }
            }
        }
        // The child is inside transaction `began` now.
        child.kill().expect("kill writer");
        child.wait().unwrap();
        assert!(reads > 0);
        drop(reader_map);

        let map = SemanticMap::open(&db).expect("reopen after the crash");
        map.integrity_check().expect("no corruption");
        let stored: u64 = map.meta("batches").unwrap().unwrap().parse().unwrap();
        assert!(
            stored == began - 1 || stored == began,
            "counter {stored}, killed in transaction {began}"
        );
        assert!(stored >= last_committed, "a committed transaction was lost");
        eprintln!(
            "round {round}: killed in transaction {began}; {}",
            if stored < began {
                "it was rolled back"
            } else {
                "it had committed"
            }
        );
        let doors = map.doors().unwrap();
        assert_eq!(
            doors.len() as u64,
            stored * BATCH,
            "doors and counter disagree"
        );
        for (i, door) in doors.iter().enumerate() {
            assert!(
                door == &door_for(i as u64),
                "door {i} differs after the crash"
            );
        }
        last_committed = stored;
    }
    let _ = std::fs::remove_dir_all(db.parent().unwrap());
}
