//! `jamb serve`: serve missions to a mission layer. With `--http ADDR`, the HTTP mission
//! API (see `jamb::frontends::http`); with `--mqtt URL`, Home Assistant over MQTT (see
//! `jamb::frontends::mqtt`), both on one robot when both are given; with neither, the ROS 2
//! node with the `/jamb/run_tree` action server driving the HSR (see `serve_ros2`).

use std::net::SocketAddr;
use std::path::PathBuf;
use std::process::ExitCode;
use std::sync::Arc;

use anyhow::Context;

use super::serve_ros2;
use crate::frontends::http::auth::check_bind;
use crate::frontends::http::{HttpServer, Settings, Token};
use crate::frontends::mqtt::{MqttBridge, MqttSettings};
use crate::mission::executive::load_detector;
use crate::mission::{simulator_for, Executive};

/// Serve missions to a mission layer: the HTTP API with --http and/or Home Assistant over
/// MQTT with --mqtt (both on the built-in simulator), else the ROS 2 node.
#[derive(Debug, clap::Args)]
pub struct ServeArgs {
    /// The mission configuration (default: $JAMB_CONFIG, ./config/default.yaml,
    /// ~/.config/jamb/config.yaml, the built-in defaults); for the ROS 2 node its `ros2`
    /// file names the topics, actions and timeouts.
    #[arg(long)]
    pub config: Option<PathBuf>,
    /// Serve the HTTP mission API on this address (e.g. 127.0.0.1:8470); overrides the
    /// configuration's http.bind.
    #[arg(long, value_name = "ADDR")]
    pub http: Option<SocketAddr>,
    /// Link to Home Assistant through an MQTT broker: this URL (mqtt://HOST:PORT,
    /// mqtts:// for TLS), or the configuration's mqtt.url when given without one.
    /// Credentials and TLS files come from the configuration's `mqtt` section; put
    /// passwords there rather than in the URL, which other users can see in `ps`.
    #[arg(long, value_name = "URL", num_args = 0..=1, default_missing_value = "")]
    pub mqtt: Option<String>,
    /// Read the bearer token from this file (overrides http.token_file / http.token_env).
    #[arg(long, value_name = "FILE")]
    pub token_file: Option<PathBuf>,
    /// With the built-in simulator (--http, --mqtt): pace it at wall-clock speed, for people
    /// watching. The ROS 2 simulator node paces itself (`jamb sim-node --rate`).
    #[arg(long)]
    pub realtime: bool,
}

/// Resolves on Ctrl-C or, on Unix, SIGTERM (a service manager stopping the server): either
/// way the running mission is cancelled and the robot stopped before the process ends.
async fn stop_requested() -> anyhow::Result<()> {
    #[cfg(unix)]
    {
        use tokio::signal::unix::{signal, SignalKind};
        let mut term = signal(SignalKind::terminate()).context("installing SIGTERM handler")?;
        tokio::select! {
            r = tokio::signal::ctrl_c() => r.context("waiting for Ctrl-C"),
            _ = term.recv() => Ok(()),
        }
    }
    #[cfg(not(unix))]
    {
        tokio::signal::ctrl_c().await.context("waiting for Ctrl-C")
    }
}

pub fn run(args: ServeArgs) -> anyhow::Result<ExitCode> {
    if args.http.is_none() && args.mqtt.is_none() {
        if args.token_file.is_some() {
            anyhow::bail!("--token-file belongs to the HTTP API: add --http ADDR");
        }
        if args.realtime {
            anyhow::bail!(
                "--realtime paces the built-in simulator behind --http or --mqtt; the ROS 2 robot runs on its own time (`jamb sim-node --rate 1` paces the simulator node)"
            );
        }
        return serve_ros2::run(args.config);
    }
    let config = crate::mission::MissionConfig::find(args.config.as_deref())?;
    // Both front-ends' settings are checked before the robot is set up.
    let http = match args.http {
        Some(addr) => {
            let mut settings = Settings::from_config(&config.http)?;
            settings.bind = addr;
            if let Some(path) = &args.token_file {
                settings.token = Some(Token::from_file(path)?);
            }
            check_bind(settings.bind, settings.token.as_ref())?;
            if settings.token.is_none() {
                eprintln!("no token configured: serving loopback only, without authentication");
            }
            Some(settings)
        }
        None if args.token_file.is_some() => {
            anyhow::bail!("--token-file belongs to the HTTP API: add --http ADDR")
        }
        None => None,
    };
    let mqtt = match &args.mqtt {
        Some(url) => Some(MqttSettings::from_config(&config.mqtt, Some(url))?),
        None => None,
    };
    let sim = simulator_for(&config)?;
    if args.realtime {
        sim.pace_at_wall_speed();
    }
    let detector = Arc::new(load_detector(&config)?);
    let executive = Arc::new(Executive::with_robot(config, sim.robot(), detector)?);
    let runtime = tokio::runtime::Builder::new_multi_thread()
        .enable_all()
        .build()?;
    runtime.block_on(async move {
        let server = match http {
            Some(settings) => {
                let server = HttpServer::start(executive.clone(), settings).await?;
                eprintln!("mission API on http://{}/", server.addr());
                Some(server)
            }
            None => None,
        };
        let bridge = match mqtt {
            Some(settings) => {
                eprintln!(
                    "Home Assistant over MQTT: broker {}:{}, topics under {}/",
                    settings.host,
                    settings.port,
                    settings.topics.base()
                );
                Some(MqttBridge::start(executive.clone(), settings).await)
            }
            None => None,
        };
        eprintln!("serving (Ctrl-C or SIGTERM stops)");
        stop_requested().await?;
        eprintln!("stopping: cancelling any running mission");
        if let Some(bridge) = bridge {
            bridge.shutdown().await;
        }
        if let Some(server) = server {
            server.shutdown().await;
        }
        anyhow::Ok(())
    })?;
    Ok(ExitCode::SUCCESS)
}
