//! Running `jamb sim-node` and `jamb serve` as child processes on a private DDS domain,
//! restricted to 127.0.0.1, and calling `/jamb/run_tree` from the test.

use std::path::{Path, PathBuf};
use std::process::{Child, Command, Stdio};
use std::time::Duration;

use jamb::backends::ros2::context::create_node;
use jamb::backends::ros2::msg::jamb::RunTreeGoal;
use jamb::frontends::ros2_action::client::{
    call_run_tree, create_run_tree_client, CallError, CallOptions, CallOutcome,
};

/// The ROS 2 tests run one at a time: each starts two processes that want a core.
static ONE_AT_A_TIME: std::sync::Mutex<()> = std::sync::Mutex::new(());

/// Holds the ROS 2 tests' turn; take it first in each test.
pub fn turn() -> std::sync::MutexGuard<'static, ()> {
    ONE_AT_A_TIME.lock().unwrap_or_else(|e| e.into_inner())
}

/// A child process killed (and reaped) when dropped.
pub struct Running {
    child: Child,
    pub stderr: PathBuf,
}

impl Drop for Running {
    fn drop(&mut self) {
        let _ = self.child.kill();
        let _ = self.child.wait();
    }
}

impl Running {
    pub fn stderr_text(&self) -> String {
        std::fs::read_to_string(&self.stderr).unwrap_or_default()
    }
}

/// A DDS domain no other test of this run uses (`offset` tells the tests apart), in
/// 1..=101: the UDP ports of higher domains fall in Linux's ephemeral port range, where
/// another socket of the machine can hold one and discovery then fails.
pub fn private_domain(offset: u16) -> u16 {
    1 + ((std::process::id() as u16)
        .wrapping_mul(7)
        .wrapping_add(offset * 13))
        % 101
}

/// Topic ages for these tests: the simulator node is a debug build running at 5x real time
/// on a machine that runs other tests too, and can fall silent for over a second, which the
/// defaults for a real robot (1 s) would report as a lost sensor.
const LOADED_MACHINE_MAX_AGE: &str =
    "max_age: {joint_states: 3.0, odometry: 3.0, wrist_wrench: 3.0, tf: 3.0, clock: 4.0}\n";

/// A fresh directory with a ROS 2 config (simulated time, loopback only) and a mission
/// config on the ROS 2 backend with the geometric detector.
pub fn setup(name: &str) -> PathBuf {
    setup_with(name, "")
}

/// [`setup`] with more lines for the ROS 2 config (shorter timeouts, ...).
pub fn setup_with(name: &str, ros2_extra: &str) -> PathBuf {
    let root = Path::new(env!("CARGO_MANIFEST_DIR"));
    let dir = std::env::temp_dir().join(format!("jamb-ros2-{name}-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap();
    std::fs::write(
        dir.join("hsr_ros2.yaml"),
        format!("use_sim_time: true\nlocalhost_only: true\n{LOADED_MACHINE_MAX_AGE}{ros2_extra}"),
    )
    .unwrap();
    let r = |p: &str| root.join(p).display().to_string();
    std::fs::write(
        dir.join("mission.yaml"),
        format!(
            "backend: ros2\ndetector: geometric\ndata_dir: {}\ntrees: [{}]\nskills: {}\n\
             urdf: {}\nlearning: {}\nros2: {}\n",
            dir.join("data").display(),
            r("trees"),
            r("skills"),
            r("urdf/hsrb.urdf"),
            r("config/learning.yaml"),
            dir.join("hsr_ros2.yaml").display()
        ),
    )
    .unwrap();
    dir
}

fn spawn(dir: &Path, log: &str, domain: u16, args: &[&str]) -> Running {
    let stderr = dir.join(log);
    let child = Command::new(env!("CARGO_BIN_EXE_jamb"))
        .args(args)
        .env("ROS_DOMAIN_ID", domain.to_string())
        .env("ROS_LOCALHOST_ONLY", "1")
        .stdout(Stdio::null())
        .stderr(std::fs::File::create(&stderr).unwrap())
        .spawn()
        .unwrap();
    Running { child, stderr }
}

/// The simulator node on the single-door world at `rate`× real time.
pub fn sim_node(dir: &Path, domain: u16, rate: f64) -> Running {
    let world = Path::new(env!("CARGO_MANIFEST_DIR")).join("config/worlds/single_door.yaml");
    let config = dir.join("hsr_ros2.yaml");
    spawn(
        dir,
        "sim-node.log",
        domain,
        &[
            "sim-node",
            "--world",
            world.to_str().unwrap(),
            "--ros2-config",
            config.to_str().unwrap(),
            "--rate",
            &rate.to_string(),
            "--camera-hz",
            "1",
            "--duration",
            "300",
        ],
    )
}

/// `jamb serve` on the mission config of [`setup`].
pub fn serve(dir: &Path, domain: u16) -> Running {
    let config = dir.join("mission.yaml");
    spawn(
        dir,
        "serve.log",
        domain,
        &["serve", "--config", config.to_str().unwrap()],
    )
}

/// Calls `/jamb/run_tree` on `domain` from this process. A call that ends without a result
/// panics with the logs of the processes the test started in `dir`.
pub fn call(dir: &Path, domain: u16, goal: RunTreeGoal, options: CallOptions) -> CallOutcome {
    try_call(domain, goal, options)
        .unwrap_or_else(|e| panic!("run_tree call: {e}\n{}", process_logs(dir)))
}

/// Calls `/jamb/run_tree` on `domain` from this process, handing back a call that ends
/// without a result (a server killed mid-goal) as its error.
pub fn try_call(
    domain: u16,
    goal: RunTreeGoal,
    options: CallOptions,
) -> Result<CallOutcome, CallError> {
    let runtime = tokio::runtime::Builder::new_multi_thread()
        .worker_threads(1)
        .enable_all()
        .build()
        .unwrap();
    runtime.block_on(async {
        let mut node = create_node(domain, true, "/", "jamb_test_client").unwrap();
        let client = create_run_tree_client(
            &mut node,
            ros2_client::ServiceMapping::Enhanced,
            "/jamb/run_tree",
        )
        .unwrap();
        let spinner = node.spinner().unwrap();
        tokio::spawn(async move {
            let _ = spinner.spin().await;
        });
        call_run_tree(&node, &client, goal, options).await
    })
}

/// The logs of every process started in `dir`, for failure messages.
fn process_logs(dir: &Path) -> String {
    let mut logs: Vec<_> = std::fs::read_dir(dir)
        .into_iter()
        .flatten()
        .flatten()
        .map(|e| e.path())
        .filter(|p| p.extension().is_some_and(|x| x == "log"))
        .collect();
    logs.sort();
    logs.iter()
        .map(|p| {
            let text = std::fs::read_to_string(p).unwrap_or_default();
            format!("--- {}:\n{text}", p.display())
        })
        .collect()
}

/// Options bounding every wait of a test call.
pub fn options(result_timeout: f64) -> CallOptions {
    CallOptions {
        discovery_timeout: 60.0,
        result_timeout,
        cancel_when: None,
        on_feedback: None,
    }
}

/// Samples the arm joints from `/joint_states` twice, `gap` apart.
pub fn arm_samples(domain: u16, gap: Duration) -> (Vec<f64>, Vec<f64>) {
    use jamb::backends::ros2::msg::sensor::JointState;
    use jamb::backends::ros2::msg::RosType;
    use jamb::backends::ros2::{context::ros_name, qos};
    let arm = [
        "arm_lift_joint",
        "arm_flex_joint",
        "arm_roll_joint",
        "wrist_flex_joint",
        "wrist_roll_joint",
    ];
    let runtime = tokio::runtime::Builder::new_multi_thread()
        .worker_threads(1)
        .enable_all()
        .build()
        .unwrap();
    runtime.block_on(async {
        let mut node = create_node(domain, true, "/", "jamb_test_joints").unwrap();
        let topic = node
            .create_topic(
                &ros_name("/joint_states").unwrap(),
                JointState::type_name(),
                &qos::sensor_data(),
            )
            .unwrap();
        let sub = node
            .create_subscription::<JointState>(&topic, Some(qos::sensor_data()))
            .unwrap();
        let sample = || async {
            let (m, _) = tokio::time::timeout(Duration::from_secs(20), sub.async_take())
                .await
                .expect("joint states within 20 s")
                .unwrap();
            arm.iter()
                .map(|j| {
                    let i = m.name.iter().position(|n| n == j).expect("arm joint");
                    m.position[i]
                })
                .collect::<Vec<f64>>()
        };
        let a = sample().await;
        tokio::time::sleep(gap).await;
        // Drain what queued meanwhile so the second sample is current.
        while let Ok(Some(_)) = sub.take() {}
        let b = sample().await;
        (a, b)
    })
}
