//! `jamb bench`: engine benchmarks (tick rates, load time) and the tick rate
//! of any tree file, for comparison with other engines.

use std::fmt::Write as _;
use std::path::PathBuf;
use std::process::ExitCode;
use std::time::{Duration, Instant};

use anyhow::anyhow;

use crate::bt::testing::tick_rate;
use crate::bt::{BuildOptions, Registry, Tree, TreeSet};
use crate::mission::episodes::DoorSet;

use super::palette;

/// Measure the engine.
#[derive(Debug, clap::Args)]
pub struct BenchArgs {
    #[command(subcommand)]
    pub what: BenchWhat,
}

#[derive(Debug, clap::Subcommand)]
pub enum BenchWhat {
    /// Root ticks per second of reference trees, and the load time of a 1,000-node file.
    Engine {
        /// Seconds to tick each tree.
        #[arg(long, default_value_t = 2.0)]
        seconds: f64,
    },
    /// Randomised door-world episodes through a door tree on the simulator, scored with
    /// the simulator's truth; prints the success rate last (`success: K/N (P%)`).
    Mission {
        /// Number of episodes.
        #[arg(long, default_value_t = 100)]
        episodes: usize,
        /// Seed of the first episode (episode i uses seed + i).
        #[arg(long, default_value_t = 1)]
        seed: u64,
        /// Worker threads.
        #[arg(long, default_value_t = 2)]
        jobs: usize,
        /// The tree file to run.
        #[arg(long, default_value = "trees/open_door.yaml")]
        tree: PathBuf,
        /// Also run the same episodes through this tree (e.g. the no-recovery variant).
        #[arg(long)]
        compare: Option<PathBuf>,
        /// The mission configuration (default: config/default.yaml when it exists).
        #[arg(long)]
        config: Option<PathBuf>,
        /// Print every episode's result as a JSON line on stderr.
        #[arg(long)]
        verbose: bool,
        /// Print the world file of episode SEED and exit (to replay it with `jamb run --world`).
        #[arg(long, value_name = "SEED")]
        print_world: Option<u64>,
        /// Which doors to draw: `homes` (push doors and closers among them), `thesis` (the
        /// same episodes, every door pulled and none self-closing), `short` (the homes'
        /// episodes opened 10°–20° or 5 cm, where positions alone barely tell a hinge from a
        /// slide) or `doorways` (room doors in walls, scored by the arrival beyond them).
        /// Default: `doorways` for a
        /// `go_through` tree, `homes` otherwise.
        #[arg(long, value_enum)]
        doors: Option<DoorSet>,
        /// Inject faults, one kind at a time over the same episodes, and print a line per
        /// kind (success, clean failures, unsafe outcomes), then `success:` and `unsafe:`:
        /// NAME[,NAME] from dropped_frames, late_frames, nan_depth, wrist_drift,
        /// wrist_spikes, joint_delay, rejected_goal, dropped_goal, disconnect, contact; or
        /// `all`.
        #[arg(long, value_name = "KINDS")]
        faults: Option<String>,
        /// What the learner is given: the handle's poses (default) or positions only, to
        /// compare both on the same episodes.
        #[arg(long, value_enum)]
        learn_from: Option<crate::learning::config::LearnFrom>,
    },
    /// ROS 2: PointCloud2 640x480 decode time, discovery time and action round trips over
    /// 127.0.0.1 (two nodes in this process).
    Ros2 {
        /// Decodes to time.
        #[arg(long, default_value_t = 50)]
        repeats: usize,
        /// Action goals to time.
        #[arg(long, default_value_t = 100)]
        round_trips: usize,
        /// The DDS domain to use (ROS_DOMAIN_ID is not read).
        #[arg(long, default_value_t = 203)]
        domain: u16,
    },
    /// Tick a tree file's main tree over and over from Idle, no observers;
    /// prints `ticks_per_second: N` last.
    Tree {
        tree: PathBuf,
        #[arg(long)]
        main: Option<String>,
        #[arg(long, default_value_t = 2.0)]
        seconds: f64,
        #[arg(long)]
        skills: Option<PathBuf>,
    },
}

/// Ticks from Idle for about `seconds`, after a warm-up; returns root ticks per second.
fn warm_tick_rate(tree: &mut Tree, seconds: f64) -> f64 {
    // Warm up caches and branch predictors.
    for _ in 0..100 {
        tree.tick_once();
        tree.halt();
    }
    tick_rate(tree, Duration::from_secs_f64(seconds.max(0.05)))
}

/// A realistic 1,000-node file: retry/fallback blocks of leaves with ports.
fn thousand_node_yaml() -> (String, usize) {
    let mut s = String::from(
        "main: Big\ntrees:\n  Big:\n    ports: { attempts: 3 }\n    root:\n      Sequence:\n",
    );
    let mut nodes = 1;
    let mut i = 0;
    while nodes + 6 <= 1000 {
        let _ = writeln!(s, "        - RetryUntilSuccessful:\n            name: block{i}\n            num_attempts: 3\n            child:\n              Fallback:\n                - Sequence:\n                    - SetBlackboard: {{ output_key: \"{{k{i}}}\", value: \"{i}\" }}\n                    - Sleep: {{ msec: 0 }}\n                - AlwaysSuccess");
        nodes += 6;
        i += 1;
    }
    while nodes < 1000 {
        s.push_str("        - AlwaysSuccess\n");
        nodes += 1;
    }
    (s, nodes)
}

fn load(yaml: &str, registry: &Registry) -> anyhow::Result<TreeSet> {
    TreeSet::load_str(yaml, "<bench>", registry, None).map_err(|e| anyhow!("{e}"))
}

pub fn run(args: BenchArgs) -> anyhow::Result<ExitCode> {
    match args.what {
        BenchWhat::Engine { seconds } => engine(seconds),
        BenchWhat::Ros2 {
            repeats,
            round_trips,
            domain,
        } => super::bench_ros2::run(repeats, round_trips, domain).map(|()| ExitCode::SUCCESS),
        BenchWhat::Mission {
            episodes,
            seed,
            jobs,
            tree,
            compare,
            config,
            verbose,
            print_world,
            doors,
            faults,
            learn_from,
        } => {
            let kinds = match faults.as_deref() {
                Some(arg) => {
                    Some(crate::mission::fault_bench::parse_kinds(arg).map_err(|e| anyhow!(e))?)
                }
                None => None,
            };
            let doors = doors.unwrap_or_else(|| {
                let stem = tree.file_stem().and_then(|s| s.to_str()).unwrap_or("");
                if stem == "go_through" {
                    DoorSet::Doorways
                } else {
                    DoorSet::Homes
                }
            });
            if let Some(s) = print_world {
                let e = crate::mission::episodes::episode(s, doors);
                println!("# class: {}, target: {}\n{}", e.class, e.target, e.world);
                for kind in kinds.iter().flatten() {
                    println!(
                        "# with --faults {kind}:\n{}",
                        crate::mission::fault_bench::fault_section(kind, s)
                    );
                }
                return Ok(ExitCode::SUCCESS);
            }
            let mut config = crate::mission::MissionConfig::find(config.as_deref())?;
            if let Some(l) = learn_from {
                config.learn_from = l;
            }
            let detector = std::sync::Arc::new(crate::mission::executive::load_detector(&config)?);
            eprintln!("detector: {}", detector.name());
            // The comparison first, so the primary tree's `success:` line ends the output.
            let mut trees: Vec<PathBuf> = compare.into_iter().collect();
            trees.push(tree);
            if let Some(kinds) = kinds {
                for t in &trees {
                    let mut table = Vec::new();
                    for kind in &kinds {
                        let range = crate::mission::bench::EpisodeRange {
                            count: episodes,
                            first_seed: seed,
                            set: doors,
                            fault: Some(*kind),
                        };
                        let results = crate::mission::bench::run_episodes(
                            range,
                            jobs,
                            &config,
                            &detector,
                            t,
                            |r| {
                                if verbose {
                                    eprintln!("{}", serde_json::to_string(r).unwrap_or_default());
                                }
                            },
                        )?;
                        table.push((*kind, crate::mission::fault_bench::summarize_kind(&results)));
                    }
                    print!(
                        "{}",
                        crate::mission::fault_bench::table(&t.display().to_string(), &table)
                    );
                }
                return Ok(ExitCode::SUCCESS);
            }
            for t in &trees {
                let range = crate::mission::bench::EpisodeRange {
                    count: episodes,
                    first_seed: seed,
                    set: doors,
                    fault: None,
                };
                let results =
                    crate::mission::bench::run_episodes(range, jobs, &config, &detector, t, |r| {
                        if verbose {
                            eprintln!("{}", serde_json::to_string(r).unwrap_or_default());
                        }
                    })?;
                let summary = crate::mission::bench::summarize(&results);
                print!("{}", summary.text(&t.display().to_string()));
            }
            Ok(ExitCode::SUCCESS)
        }
        BenchWhat::Tree {
            tree,
            main,
            seconds,
            skills,
        } => {
            let registry = palette::registry(skills.as_deref(), Some(&tree))?;
            let set = match TreeSet::load_file(&tree, &registry, main.as_deref()) {
                Ok(s) => s,
                Err(e) => {
                    eprintln!("{e}");
                    return Ok(ExitCode::FAILURE);
                }
            };
            let mut t = set.instantiate(&set.main, BuildOptions::default())?;
            let rate = warm_tick_rate(&mut t, seconds);
            println!("tree: {} (main {})", tree.display(), set.main);
            println!("ticks_per_second: {rate:.0}");
            Ok(ExitCode::SUCCESS)
        }
    }
}

fn engine(seconds: f64) -> anyhow::Result<ExitCode> {
    let registry = Registry::with_builtins();
    for (name, shape) in [
        ("bt_a", "a Sequence of 1000 AlwaysSuccess"),
        (
            "bt_b_full",
            "depth 6, fan-out 4, Fallback/Sequence, a fifth of the leaves fail",
        ),
        ("bt_b_mod3", "the same shape, two leaves in three fail"),
    ] {
        let yaml = crate::bt::testing::shapes::btcpp_benchmark(name)
            .ok_or_else(|| anyhow!("no benchmark tree {name}"))?;
        let set = load(&yaml, &registry)?;
        let ticked = {
            let stats = std::sync::Arc::new(std::sync::Mutex::new(
                crate::bt::testing::RunStats::default(),
            ));
            let mut probe = set.instantiate(&set.main, BuildOptions::default())?;
            probe.add_observer(Box::new(stats.clone()));
            probe.tick_once();
            let n: usize = stats.lock().map(|s| s.ticks.iter().sum()).unwrap_or(0);
            n
        };
        let mut tree = set.instantiate(&set.main, BuildOptions::default())?;
        let rate = warm_tick_rate(&mut tree, seconds);
        println!(
            "{name}: {rate:.0} ticks/s, {:.1} us/tick ({shape}; {ticked} nodes ticked per root tick, {:.1} ns each)",
            1e6 / rate,
            1e9 / rate / ticked.max(1) as f64
        );
    }

    let (yaml, n) = thousand_node_yaml();
    let dir = std::env::temp_dir().join(format!("jamb-bench-{}", std::process::id()));
    std::fs::create_dir_all(&dir)?;
    let path = dir.join("thousand.yaml");
    std::fs::write(&path, &yaml)?;
    let mut samples = Vec::new();
    let budget = Instant::now();
    while samples.len() < 20 || (budget.elapsed().as_secs_f64() < seconds && samples.len() < 1000) {
        let t = Instant::now();
        let set = TreeSet::load_file(&path, &registry, None).map_err(|e| anyhow!("{e}"))?;
        samples.push(t.elapsed().as_secs_f64());
        std::hint::black_box(set);
    }
    samples.sort_by(f64::total_cmp);
    let median = samples[samples.len() / 2];
    println!(
        "load_validate_{n}_nodes: median {:.3} ms over {} loads",
        median * 1e3,
        samples.len()
    );
    let _ = std::fs::remove_dir_all(&dir);
    Ok(ExitCode::SUCCESS)
}
