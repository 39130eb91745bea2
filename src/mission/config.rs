//! `config/default.yaml`: which backend, world, robot model, detector, data directory and
//! tree directories a mission uses. Relative paths are relative to the config file; what
//! a file leaves out comes from the defaults built into the binary ([`crate::files`]).
//!
//! Without `--config`, the first of these is used: `JAMB_CONFIG`, `config/default.yaml`
//! in the working directory (a checkout), the user's `jamb/config.yaml` (on Linux
//! `~/.config/jamb/config.yaml`), the built-in defaults.

use crate::robot::interface::Recovery;
use std::net::SocketAddr;
use std::path::{Path, PathBuf};

use serde::Deserialize;

use crate::files;

/// The environment variable naming the configuration file.
pub const CONFIG_ENV: &str = "JAMB_CONFIG";

/// The configuration a checkout keeps, looked for in the working directory.
pub const CHECKOUT_CONFIG: &str = "config/default.yaml";

/// The user's configuration file (`~/.config/jamb/config.yaml` on Linux), if the
/// platform has a configuration directory.
pub fn user_config_file() -> Option<PathBuf> {
    dirs::config_dir().map(|d| d.join("jamb").join("config.yaml"))
}

/// Where the semantic map lives when a configuration names none on disk: the user's
/// data directory (`~/.local/share/jamb` on Linux).
pub fn user_data_dir() -> Option<PathBuf> {
    dirs::data_dir().map(|d| d.join("jamb"))
}

/// The configuration file a command uses: `explicit`, else [`CONFIG_ENV`], else
/// [`CHECKOUT_CONFIG`] in the working directory, else [`user_config_file`], else the
/// built-in one.
pub fn config_file(explicit: Option<&Path>) -> PathBuf {
    if let Some(path) = explicit {
        return path.to_path_buf();
    }
    if let Some(path) = std::env::var_os(CONFIG_ENV).filter(|p| !p.is_empty()) {
        return PathBuf::from(path);
    }
    if Path::new(CHECKOUT_CONFIG).is_file() {
        return PathBuf::from(CHECKOUT_CONFIG);
    }
    if let Some(user) = user_config_file().filter(|p| p.is_file()) {
        return user;
    }
    files::builtin(CHECKOUT_CONFIG)
}

/// Which door detector the skills use.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum DetectorChoice {
    /// The ONNX model when its file exists, else the geometric detector.
    Auto,
    /// The ONNX model; an error when it is missing.
    Onnx,
    /// The model-free geometric detector.
    Geometric,
}

/// The robot backend.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum BackendChoice {
    /// The built-in door world.
    Sim,
    /// The HSR over ROS 2 (`jamb serve`); names and timeouts in the `ros2` file.
    Ros2,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
struct ConfigFile {
    #[serde(default)]
    backend: Option<BackendChoice>,
    #[serde(default)]
    world: Option<PathBuf>,
    #[serde(default)]
    urdf: Option<PathBuf>,
    #[serde(default)]
    detector: Option<DetectorChoice>,
    #[serde(default)]
    model: Option<PathBuf>,
    #[serde(default)]
    data_dir: Option<PathBuf>,
    #[serde(default)]
    trees: Option<Vec<PathBuf>>,
    #[serde(default)]
    skills: Option<PathBuf>,
    #[serde(default)]
    learning: Option<PathBuf>,
    #[serde(default)]
    learn_from: Option<crate::learning::config::LearnFrom>,
    #[serde(default)]
    ros2: Option<PathBuf>,
    #[serde(default)]
    http: Option<HttpFile>,
    #[serde(default)]
    mqtt: Option<MqttFile>,
    #[serde(default)]
    recovery: Option<Recovery>,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
struct MqttFile {
    #[serde(default)]
    url: Option<String>,
    #[serde(default)]
    username: Option<String>,
    #[serde(default)]
    password_file: Option<PathBuf>,
    #[serde(default)]
    password_env: Option<String>,
    #[serde(default)]
    ca_file: Option<PathBuf>,
    #[serde(default)]
    client_cert_file: Option<PathBuf>,
    #[serde(default)]
    client_key_file: Option<PathBuf>,
    #[serde(default)]
    discovery_prefix: Option<String>,
    #[serde(default)]
    base_topic: Option<String>,
    #[serde(default)]
    device_id: Option<String>,
    #[serde(default)]
    device_name: Option<String>,
    #[serde(default)]
    progress_hz: Option<f64>,
}

/// The MQTT link to Home Assistant (`jamb serve --mqtt URL`).
#[derive(Debug, Clone, PartialEq)]
pub struct MqttConfig {
    /// The broker: `mqtt://HOST:PORT`, or `mqtts://HOST:PORT` for TLS; `None` until given.
    pub url: Option<String>,
    pub username: Option<String>,
    /// A file holding the password (surrounding whitespace ignored).
    pub password_file: Option<PathBuf>,
    /// The environment variable holding the password, when no file is given.
    pub password_env: Option<String>,
    /// TLS: the broker's CA certificates (PEM); the system's roots when `None`.
    pub ca_file: Option<PathBuf>,
    /// TLS: a client certificate chain and its key (PEM), for brokers that ask for one.
    pub client_cert_file: Option<PathBuf>,
    pub client_key_file: Option<PathBuf>,
    /// Where Home Assistant listens for discovery configurations.
    pub discovery_prefix: String,
    /// The prefix of jamb's own topics (`jamb/mission`, `jamb/start`, ...).
    pub base_topic: String,
    /// The device's id in Home Assistant (unique per robot).
    pub device_id: String,
    /// The device's name as Home Assistant shows it.
    pub device_name: String,
    /// How often a running mission's progress is published at most (per second).
    pub progress_hz: f64,
}

impl Default for MqttConfig {
    fn default() -> Self {
        MqttConfig {
            url: None,
            username: None,
            password_file: None,
            password_env: Some("JAMB_MQTT_PASSWORD".into()),
            ca_file: None,
            client_cert_file: None,
            client_key_file: None,
            discovery_prefix: "homeassistant".into(),
            base_topic: "jamb".into(),
            device_id: "jamb_hsr".into(),
            device_name: "HSR".into(),
            progress_hz: 2.0,
        }
    }
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
struct HttpFile {
    #[serde(default)]
    bind: Option<SocketAddr>,
    #[serde(default)]
    token_file: Option<PathBuf>,
    #[serde(default)]
    token_env: Option<String>,
    #[serde(default)]
    allow_preempt: Option<bool>,
    #[serde(default)]
    body_limit_bytes: Option<usize>,
}

/// The HTTP mission API's settings (`jamb serve --http`).
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct HttpConfig {
    /// Where the server listens; anything but loopback needs a token.
    pub bind: SocketAddr,
    /// A file holding the bearer token (surrounding whitespace ignored).
    pub token_file: Option<PathBuf>,
    /// The environment variable holding the bearer token, when no file is given.
    pub token_env: Option<String>,
    /// Whether `"preempt": true` may cancel a running mission to start another.
    pub allow_preempt: bool,
    /// The largest request body accepted (bytes).
    pub body_limit_bytes: usize,
}

impl Default for HttpConfig {
    fn default() -> Self {
        HttpConfig {
            bind: SocketAddr::from(([127, 0, 0, 1], 8470)),
            token_file: None,
            token_env: Some("JAMB_HTTP_TOKEN".into()),
            allow_preempt: false,
            body_limit_bytes: 16 * 1024,
        }
    }
}

/// True for a name a tree may be started by: letters, digits, `_` and `-`, never a path.
pub fn is_plain_tree_name(name: &str) -> bool {
    !name.is_empty()
        && name
            .chars()
            .all(|c| c.is_ascii_alphanumeric() || c == '_' || c == '-')
}

/// A resolved mission configuration (all paths absolute or relative to the working
/// directory).
#[derive(Debug, Clone, PartialEq)]
pub struct MissionConfig {
    pub backend: BackendChoice,
    /// The sim world file; `None` is the built-in default home.
    pub world: Option<PathBuf>,
    pub urdf: PathBuf,
    pub detector: DetectorChoice,
    pub model: PathBuf,
    /// The semantic map's directory; `None` runs without a map.
    pub data_dir: Option<PathBuf>,
    pub trees: Vec<PathBuf>,
    pub skills: PathBuf,
    /// Learning settings file, if any.
    pub learning: Option<PathBuf>,
    /// Whether `UpdateModel` learns from the handle's poses or positions only.
    pub learn_from: crate::learning::config::LearnFrom,
    /// The ROS 2 backend's names and timeouts (`config/hsr_ros2.yaml`).
    pub ros2: PathBuf,
    /// The HTTP mission API.
    pub http: HttpConfig,
    /// The MQTT link to Home Assistant.
    pub mqtt: MqttConfig,
    /// The robot interface's low-level recovery: max data ages, retry and reconnect
    /// timeouts, resends after a contact.
    pub recovery: Recovery,
}

impl MissionConfig {
    /// Defaults relative to a project root (`config/`, `urdf/`, `models/`, ...).
    pub fn defaults_in(root: &Path) -> Self {
        MissionConfig {
            backend: BackendChoice::Sim,
            world: None,
            urdf: root.join("urdf/hsrb.urdf"),
            detector: DetectorChoice::Auto,
            model: root.join("models/door_detector.onnx"),
            data_dir: Some(root.join("data")),
            trees: vec![root.join("trees")],
            skills: root.join("skills"),
            learning: None,
            learn_from: Default::default(),
            ros2: root.join("config/hsr_ros2.yaml"),
            http: HttpConfig::default(),
            mqtt: MqttConfig::default(),
            recovery: Recovery::default(),
        }
    }

    /// The configuration a command uses ([`config_file`]).
    pub fn find(explicit: Option<&Path>) -> anyhow::Result<Self> {
        Self::load(config_file(explicit))
    }

    /// Reads a config file (on disk or built in). What it leaves out is the built-in
    /// default; a data directory that would lie inside the binary is the user's
    /// ([`user_data_dir`]). `JAMB_DATA_DIR` overrides `data_dir`.
    pub fn load(path: impl AsRef<Path>) -> anyhow::Result<Self> {
        let path = path.as_ref();
        let text =
            files::read_to_string(path).map_err(|e| anyhow::anyhow!("{}: {e}", path.display()))?;
        let file: ConfigFile = serde_saphyr::from_str(&text)
            .map_err(|e| anyhow::anyhow!("{}: {e}", path.display()))?;
        let dir = path.parent().unwrap_or(Path::new("."));
        let at = |p: PathBuf| {
            if p.is_absolute() || files::is_builtin(&p) {
                files::tidy(p)
            } else {
                files::tidy(dir.join(p))
            }
        };
        let d = Self::defaults_in(&files::builtin(""));
        let mut config = MissionConfig {
            backend: file.backend.unwrap_or(d.backend),
            world: file.world.map(at),
            urdf: file.urdf.map(at).unwrap_or(d.urdf),
            detector: file.detector.unwrap_or(d.detector),
            model: file.model.map(at).unwrap_or(d.model),
            data_dir: file.data_dir.map(at).or(d.data_dir),
            trees: file
                .trees
                .map(|t| t.into_iter().map(at).collect())
                .unwrap_or(d.trees),
            skills: file.skills.map(at).unwrap_or(d.skills),
            learning: file.learning.map(at),
            learn_from: file.learn_from.unwrap_or(d.learn_from),
            ros2: file.ros2.map(at).unwrap_or(d.ros2),
            http: match file.http {
                Some(h) => HttpConfig {
                    bind: h.bind.unwrap_or(d.http.bind),
                    token_file: h.token_file.map(at),
                    token_env: h.token_env.or(d.http.token_env),
                    allow_preempt: h.allow_preempt.unwrap_or(d.http.allow_preempt),
                    body_limit_bytes: h.body_limit_bytes.unwrap_or(d.http.body_limit_bytes),
                },
                None => d.http,
            },
            mqtt: match file.mqtt {
                Some(m) => {
                    let d = d.mqtt;
                    MqttConfig {
                        url: m.url.or(d.url),
                        username: m.username.or(d.username),
                        password_file: m.password_file.map(at),
                        password_env: m.password_env.or(d.password_env),
                        ca_file: m.ca_file.map(at),
                        client_cert_file: m.client_cert_file.map(at),
                        client_key_file: m.client_key_file.map(at),
                        discovery_prefix: m.discovery_prefix.unwrap_or(d.discovery_prefix),
                        base_topic: m.base_topic.unwrap_or(d.base_topic),
                        device_id: m.device_id.unwrap_or(d.device_id),
                        device_name: m.device_name.unwrap_or(d.device_name),
                        progress_hz: m.progress_hz.unwrap_or(d.progress_hz),
                    }
                }
                None => d.mqtt,
            },
            recovery: file.recovery.unwrap_or(d.recovery),
        };
        config
            .recovery
            .validate()
            .map_err(|e| anyhow::anyhow!("{}: recovery: {e}", path.display()))?;
        if config.data_dir.as_deref().is_some_and(files::is_builtin) {
            config.data_dir = user_data_dir();
        }
        if let Some(dir) = std::env::var_os("JAMB_DATA_DIR") {
            config.data_dir = Some(PathBuf::from(dir));
        }
        Ok(config)
    }

    /// The tree file a name stands for: `NAME.yaml` in the first tree directory that has
    /// it. Names are plain identifiers, never paths.
    pub fn tree_file(&self, name: &str) -> anyhow::Result<PathBuf> {
        if !is_plain_tree_name(name) {
            anyhow::bail!("tree name '{name}' must be a plain name (letters, digits, _ and -)");
        }
        for dir in &self.trees {
            let file = dir.join(format!("{name}.yaml"));
            if files::is_file(&file) {
                return Ok(file);
            }
        }
        anyhow::bail!(
            "no tree '{name}' in {}",
            self.trees
                .iter()
                .map(|d| d.display().to_string())
                .collect::<Vec<_>>()
                .join(", ")
        )
    }

    /// Every runnable tree: the names of the `.yaml` files in the tree directories (files
    /// whose names are not plain tree names cannot be started by name and are left out).
    pub fn tree_names(&self) -> Vec<String> {
        let mut names = Vec::new();
        for dir in &self.trees {
            let Ok(entries) = files::list_files(dir) else {
                continue;
            };
            for path in entries {
                if path.extension().is_some_and(|e| e == "yaml") {
                    if let Some(stem) = path
                        .file_stem()
                        .and_then(|s| s.to_str())
                        .filter(|s| is_plain_tree_name(s))
                    {
                        if !names.iter().any(|n| n == stem) {
                            names.push(stem.to_string());
                        }
                    }
                }
            }
        }
        names.sort();
        names
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn write(name: &str, text: &str) -> PathBuf {
        let dir = std::env::temp_dir().join(format!("jamb-config-{name}-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        let path = dir.join("config.yaml");
        std::fs::write(&path, text).unwrap();
        path
    }

    #[test]
    fn the_shipped_config_has_the_default_http_and_mqtt_settings() {
        let path = Path::new(env!("CARGO_MANIFEST_DIR")).join("config/default.yaml");
        let config = MissionConfig::load(path).unwrap();
        assert_eq!(config.http, HttpConfig::default());
        assert_eq!(config.mqtt, MqttConfig::default());
    }

    #[test]
    fn the_http_section_is_read_and_checked() {
        let path = write(
            "http",
            "http:\n  bind: 0.0.0.0:9000\n  token_file: token.txt\n  allow_preempt: true\n",
        );
        let http = MissionConfig::load(&path).unwrap().http;
        assert_eq!(http.bind, "0.0.0.0:9000".parse().unwrap());
        assert_eq!(
            http.token_file,
            Some(path.parent().unwrap().join("token.txt"))
        );
        assert!(http.allow_preempt);
        assert_eq!(
            http.body_limit_bytes,
            HttpConfig::default().body_limit_bytes
        );
        let typo = write("http-typo", "http:\n  allow_preemption: true\n");
        assert!(MissionConfig::load(typo).is_err());
        let bad = write("http-bad", "http:\n  bind: not-an-address\n");
        assert!(MissionConfig::load(bad).is_err());
    }

    #[test]
    fn a_config_on_disk_may_name_built_in_files() {
        let path = write(
            "builtin",
            "urdf: builtin:/urdf/hsrb.urdf\ntrees: [builtin:/trees, mine]\n",
        );
        let config = MissionConfig::load(&path).unwrap();
        assert_eq!(config.urdf, files::builtin("urdf/hsrb.urdf"));
        assert!(files::is_file(&config.urdf));
        assert_eq!(
            config.trees,
            [files::builtin("trees"), path.parent().unwrap().join("mine")]
        );
        assert!(config.tree_file("open_door").is_ok());
    }

    #[test]
    fn only_plain_names_name_trees() {
        assert!(is_plain_tree_name("open_door"));
        assert!(is_plain_tree_name("open-door2"));
        for bad in ["", "..", "../x", "a/b", "a.yaml", "a b", "a\\b"] {
            assert!(!is_plain_tree_name(bad), "{bad}");
        }
    }
}
