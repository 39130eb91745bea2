//! The semantic map's queries, updates, experience store and YAML round trip.

use std::path::PathBuf;

use jamb::learning::synthetic::{observe, Mechanism, Observation};
use jamb::learning::{learn, DoorClass, ExperienceStore, FitParams, ModelKind};
use jamb::semantic_map::{DoorRecord, HandlePose, MapError, SemanticMap};
use nalgebra::{Isometry3, Vector3};
use rand::SeedableRng;
use rand_chacha::ChaCha8Rng;

fn scratch(name: &str) -> PathBuf {
    let dir = PathBuf::from(env!("CARGO_TARGET_TMPDIR"))
        .join(format!("semantic_map_{name}_{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap();
    dir
}

fn pose(x: f64, y: f64, z: f64) -> HandlePose {
    HandlePose::from_isometry(&Isometry3::new(
        Vector3::new(x, y, z),
        Vector3::new(0.0, 0.0, 0.7),
    ))
}

fn opening(m: Mechanism, q_end: f64, seed: u64) -> Vec<Vector3<f64>> {
    let obs = Observation {
        count: 40,
        sigma: 0.003,
        outlier_ratio: 0.05,
        outlier_extent: 0.2,
    };
    observe(
        &m.model(&Isometry3::identity()),
        q_end,
        &obs,
        &mut ChaCha8Rng::seed_from_u64(seed),
    )
}

/// A small home: a room door with a learned model, a fridge, two drawers.
fn sample_map(map: &mut SemanticMap) {
    let params = FitParams::default();
    let traj = opening(
        Mechanism::Revolute {
            radius: 0.8,
            hinge_left: true,
        },
        1.4,
        1,
    );
    let sel = learn(&traj, &params).unwrap();
    let mut door = DoorRecord::new("hall-door", DoorClass::Door, pose(2.0, 0.5, 1.0));
    door.model = Some(sel.best_candidate().fit.model);
    door.trajectory = traj;
    door.opening = Some(1.4);
    door.last_opened_unix = Some(1_765_000_000);
    map.upsert_door(&door).unwrap();
    map.upsert_door(&DoorRecord::new(
        "fridge",
        DoorClass::RefrigeratorDoor,
        pose(-1.0, 3.0, 1.2),
    ))
    .unwrap();
    map.upsert_door(&DoorRecord::new(
        "drawer-top",
        DoorClass::Drawer,
        pose(0.5, -2.0, 0.8),
    ))
    .unwrap();
    map.upsert_door(&DoorRecord::new(
        "drawer-low",
        DoorClass::Drawer,
        pose(0.5, -2.0, 0.4),
    ))
    .unwrap();
    let mut store = ExperienceStore::new();
    store
        .add(
            DoorClass::Door,
            &opening(
                Mechanism::Revolute {
                    radius: 0.8,
                    hinge_left: true,
                },
                1.2,
                2,
            ),
            &params,
        )
        .unwrap();
    store
        .add(
            DoorClass::Drawer,
            &opening(Mechanism::Prismatic, 0.35, 3),
            &params,
        )
        .unwrap();
    map.save_experiences(&store).unwrap();
}

#[test]
fn queries_find_the_nearest_door_and_doors_of_a_class() {
    let dir = scratch("queries");
    let mut map = SemanticMap::open_in(&dir).unwrap();
    sample_map(&mut map);
    let (near, dist) = map
        .nearest_door(&Vector3::new(0.4, -1.9, 0.5), None)
        .unwrap()
        .unwrap();
    assert_eq!(near.id, "drawer-low");
    assert!((dist - (0.01f64 + 0.01 + 0.01).sqrt()).abs() < 1e-9);
    let (fridge, _) = map
        .nearest_door(
            &Vector3::new(0.4, -1.9, 0.5),
            Some(DoorClass::RefrigeratorDoor),
        )
        .unwrap()
        .unwrap();
    assert_eq!(fridge.id, "fridge");
    let drawers: Vec<String> = map
        .doors_of_class(DoorClass::Drawer)
        .unwrap()
        .into_iter()
        .map(|d| d.id)
        .collect();
    assert_eq!(drawers, ["drawer-low", "drawer-top"]);
    assert!(map
        .doors_of_class(DoorClass::CabinetDoor)
        .unwrap()
        .is_empty());
    assert!(map
        .nearest_door(&Vector3::new(f64::NAN, 0.0, 0.0), None)
        .is_err());
    let hall = map.door("hall-door").unwrap().unwrap();
    assert_eq!(hall.model.unwrap().kind(), ModelKind::Revolute);
}

#[test]
fn openings_and_failures_are_recorded() {
    let dir = scratch("updates");
    let mut map = SemanticMap::open_in(&dir).unwrap();
    sample_map(&mut map);
    assert_eq!(map.record_failure("fridge").unwrap(), 1);
    assert_eq!(map.record_failure("fridge").unwrap(), 2);
    assert!(matches!(
        map.record_failure("attic"),
        Err(MapError::NoSuchDoor(_))
    ));
    let traj = opening(Mechanism::Prismatic, 0.3, 9);
    let sel = learn(&traj, &FitParams::default()).unwrap();
    map.record_opening(
        "drawer-top",
        Some(sel.best_candidate().fit.model),
        &traj,
        Some(0.3),
        42,
    )
    .unwrap();
    let d = map.door("drawer-top").unwrap().unwrap();
    assert_eq!(d.trajectory, traj);
    assert_eq!(d.last_opened_unix, Some(42));
    assert_eq!(d.model.unwrap().kind(), ModelKind::Prismatic);
    // Bad records are refused and leave the map unchanged.
    let mut bad = DoorRecord::new("nan-door", DoorClass::Door, pose(0.0, 0.0, 0.0));
    bad.handle_pose.position.x = f64::NAN;
    assert!(matches!(
        map.upsert_door(&bad),
        Err(MapError::InvalidRecord { .. })
    ));
    assert!(map.door("nan-door").unwrap().is_none());
    assert!(map.remove_door("fridge").unwrap());
    assert!(!map.remove_door("fridge").unwrap());
}

#[test]
fn experiences_persist_and_learn_by_algorithm_6_2() {
    let dir = scratch("experiences");
    let params = FitParams::default();
    {
        let mut map = SemanticMap::open_in(&dir).unwrap();
        sample_map(&mut map);
        let d = map
            .learn_experience(
                DoorClass::Door,
                &opening(
                    Mechanism::Revolute {
                        radius: 0.8,
                        hinge_left: true,
                    },
                    1.0,
                    5,
                ),
                &params,
            )
            .unwrap();
        assert_eq!(d.merged_with, Some(0), "same kind of door merges");
    }
    let map = SemanticMap::open_in(&dir).unwrap();
    let store = map.experiences().unwrap();
    assert_eq!(store.experiences.len(), 2);
    assert_eq!(store.experiences[0].openings, 2);
    let starts = &store.experiences[0].opening_starts;
    assert_eq!(
        starts.len(),
        2,
        "where each merged opening starts: {starts:?}"
    );
    assert_eq!(store.experiences[0].selection.best, ModelKind::Revolute);
    assert_eq!(store.experiences[1].class, DoorClass::Drawer);
}

/// A database written before openings were kept apart gains the column and reads
/// its experiences as single openings.
#[test]
fn an_older_database_gains_the_opening_starts_column() {
    let dir = scratch("old_schema");
    let path = dir.join("old.sqlite");
    {
        let conn = rusqlite::Connection::open(&path).unwrap();
        conn.execute_batch(
            "CREATE TABLE experiences (id INTEGER PRIMARY KEY AUTOINCREMENT, class TEXT NOT NULL, \
             openings INTEGER NOT NULL, points TEXT NOT NULL, selection TEXT NOT NULL);",
        )
        .unwrap();
    }
    let mut map = SemanticMap::open(&path).unwrap();
    assert!(map.experiences().unwrap().experiences.is_empty());
    sample_map(&mut map);
    drop(map);
    let map = SemanticMap::open(&path).unwrap();
    assert!(!map.experiences().unwrap().experiences.is_empty());
}

#[test]
fn an_older_database_keeps_its_doors_and_gains_the_self_closing_column() {
    let dir = scratch("old_doors");
    let path = dir.join("old.sqlite");
    {
        let conn = rusqlite::Connection::open(&path).unwrap();
        conn.execute_batch(
            "CREATE TABLE doors (id TEXT PRIMARY KEY, class TEXT NOT NULL, x REAL NOT NULL, \
             y REAL NOT NULL, z REAL NOT NULL, orientation TEXT NOT NULL, model TEXT, \
             parameters TEXT, trajectory TEXT NOT NULL, opening REAL, last_opened_unix INTEGER, \
             failures INTEGER NOT NULL DEFAULT 0);
             INSERT INTO doors (id, class, x, y, z, orientation, trajectory) \
             VALUES ('pantry', 'cabinet_door', 1.0, 2.0, 0.5, '[0.0,0.0,0.0,1.0]', '[]');",
        )
        .unwrap();
    }
    let mut map = SemanticMap::open(&path).unwrap();
    let mut pantry = map.door("pantry").unwrap().expect("the old door is kept");
    assert_eq!(pantry.self_closing, None);
    pantry.self_closing = Some(true);
    map.upsert_door(&pantry).unwrap();
    let (near, _) = map
        .nearest_door(&Vector3::new(1.0, 2.0, 0.5), None)
        .unwrap()
        .unwrap();
    assert_eq!(near.self_closing, Some(true));
}

#[test]
fn yaml_export_import_round_trips() {
    let dir = scratch("yaml");
    let mut map = SemanticMap::open(dir.join("a.sqlite")).unwrap();
    sample_map(&mut map);
    let file = dir.join("map.yaml");
    map.export_yaml_file(&file).unwrap();
    let mut copy = SemanticMap::open(dir.join("b.sqlite")).unwrap();
    copy.import_yaml_file(&file).unwrap();
    assert_eq!(
        copy.export_document().unwrap(),
        map.export_document().unwrap()
    );
    assert_eq!(
        copy.export_yaml().unwrap(),
        std::fs::read_to_string(&file).unwrap()
    );
    // A hand-written file with only the required fields imports too.
    copy.import_yaml(
        "doors:\n  - id: pantry\n    class: cabinet_door\n    handle_pose:\n      position: [1.0, 2.0, 0.5]\n      orientation: [0.0, 0.0, 0.0, 1.0]\n",
    )
    .unwrap();
    assert_eq!(
        copy.door("pantry").unwrap().unwrap().class,
        DoorClass::CabinetDoor
    );
    assert!(matches!(
        copy.import_yaml("doors: [{id: x}]"),
        Err(MapError::Yaml(_))
    ));
    assert!(matches!(
        copy.import_yaml(
            "doors:\n  - id: x\n    class: window\n    handle_pose: {position: [0, 0, 0], orientation: [0, 0, 0, 1]}\n"
        ),
        Err(MapError::Yaml(_))
    ));
}

/// A version-1 database (models stored as the last fit, experiences without their door
/// geometry) migrates on open: each door gains the posterior of its stored model on its
/// stored trajectory, each experience the geometry its selection decides, and the schema
/// version is updated; the next opening then refines the migrated posterior.
#[test]
fn a_version_1_database_migrates_to_model_posteriors() {
    use jamb::learning::ArticulationModel;
    let dir = scratch("v1_migration");
    let path = dir.join("v1.sqlite");
    let hinge = ArticulationModel::Revolute {
        center: Vector3::new(1.0, 2.0, 0.9),
        axis: Vector3::z(),
        radius: 0.7,
        reference: Vector3::x(),
    };
    let obs = Observation {
        count: 40,
        sigma: 0.003,
        outlier_ratio: 0.0,
        outlier_extent: 0.0,
    };
    let trajectory = observe(&hinge, 1.2, &obs, &mut ChaCha8Rng::seed_from_u64(11));
    let local = opening(
        Mechanism::Revolute {
            radius: 0.7,
            hinge_left: true,
        },
        1.2,
        12,
    );
    let selection = learn(&local, &FitParams::default()).unwrap();
    {
        let conn = rusqlite::Connection::open(&path).unwrap();
        conn.execute_batch(
            "CREATE TABLE meta (key TEXT PRIMARY KEY, value TEXT NOT NULL);
             INSERT INTO meta VALUES ('schema_version', '1');
             CREATE TABLE doors (id TEXT PRIMARY KEY, class TEXT NOT NULL, x REAL NOT NULL, \
             y REAL NOT NULL, z REAL NOT NULL, orientation TEXT NOT NULL, model TEXT, \
             parameters TEXT, trajectory TEXT NOT NULL, opening REAL, last_opened_unix INTEGER, \
             failures INTEGER NOT NULL DEFAULT 0, self_closing INTEGER, opens TEXT);
             CREATE TABLE experiences (id INTEGER PRIMARY KEY AUTOINCREMENT, class TEXT NOT NULL, \
             openings INTEGER NOT NULL, points TEXT NOT NULL, selection TEXT NOT NULL, \
             opening_starts TEXT);",
        )
        .unwrap();
        conn.execute(
            "INSERT INTO doors (id, class, x, y, z, orientation, model, parameters, trajectory) \
             VALUES ('hall', 'door', 1.7, 2.0, 0.9, '[0.0,0.0,0.0,1.0]', 'revolute', ?1, ?2)",
            [
                serde_json::to_string(&hinge).unwrap(),
                serde_json::to_string(&trajectory).unwrap(),
            ],
        )
        .unwrap();
        conn.execute(
            "INSERT INTO experiences (class, openings, points, selection, opening_starts) \
             VALUES ('door', 1, ?1, ?2, '[0]')",
            [
                serde_json::to_string(&local).unwrap(),
                serde_json::to_string(&selection).unwrap(),
            ],
        )
        .unwrap();
    }
    let mut map = SemanticMap::open(&path).unwrap();
    assert_eq!(map.meta("schema_version").unwrap().as_deref(), Some("2"));
    let mut hall = map.door("hall").unwrap().expect("the old door is kept");
    let posterior = hall
        .posterior
        .clone()
        .expect("a posterior from the stored fit");
    assert_eq!(posterior.visits, 1);
    let (r, sd) = posterior.radius().unwrap();
    assert!((r - 0.7).abs() < 1e-9, "the stored model's radius, {r}");
    assert!(sd > 0.0 && sd < 0.02, "{sd}");
    let store = map.experiences().unwrap();
    assert!(
        store.experiences[0].geometry.is_some(),
        "{:?}",
        store.experiences[0]
    );
    // The next visit, grasped 4 cm further out on the lever, refines the same door.
    let further = ArticulationModel::Revolute {
        center: Vector3::new(1.0, 2.0, 0.9),
        axis: Vector3::z(),
        radius: 0.74,
        reference: Vector3::x(),
    };
    let second = observe(&further, 1.0, &obs, &mut ChaCha8Rng::seed_from_u64(13));
    let fitted = learn(&second, &FitParams::default()).unwrap();
    let model = fitted.candidate(ModelKind::Revolute).unwrap().fit.model;
    assert!(
        hall.refine_model(Some(model), &second, 0.003),
        "one door, one model"
    );
    map.upsert_door(&hall).unwrap();
    drop(map);
    let map = SemanticMap::open(&path).unwrap();
    let hall = map.door("hall").unwrap().unwrap();
    let refined = hall.posterior.unwrap();
    assert_eq!(refined.visits, 2);
    assert!(
        refined.sd(0) < posterior.sd(0),
        "the hinge is known better after two visits"
    );
    let Some(ArticulationModel::Revolute { center, .. }) = hall.model else {
        panic!("{:?}", hall.model)
    };
    assert!(
        (center.xy() - Vector3::new(1.0, 2.0, 0.0).xy()).norm() < 0.01,
        "{center}"
    );
}
