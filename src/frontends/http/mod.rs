//! The HTTP mission API (`jamb serve --http`): home-automation mission layers (Home
//! Assistant's `rest_command` and RESTful sensors, Node-RED, scripts) start trees by name,
//! watch their progress and trace, cancel them, and read the semantic map's doors, over the
//! same [`Executive`] the CLI and the library use.
//!
//! ```no_run
//! # async fn demo() -> anyhow::Result<()> {
//! use std::sync::Arc;
//! use jamb::frontends::http::{HttpServer, Settings};
//! use jamb::mission::{Executive, MissionConfig};
//! let config = MissionConfig::load("config/default.yaml")?;
//! let settings = Settings::from_config(&config.http)?;
//! let server = HttpServer::start(Arc::new(Executive::from_mission_config(config)?), settings).await?;
//! println!("listening on http://{}", server.addr());
//! # Ok(()) }
//! ```
//!
//! Routes: see [`routes::routes`] and the OpenAPI document at `/openapi.json`.

pub mod auth;
pub mod catalogue;
pub mod error;
pub mod metrics;
pub mod openapi;
pub mod persistence;
pub mod routes;
pub mod runner;
pub mod sse;
pub mod state;
pub mod tick_periods;

use std::net::SocketAddr;
use std::sync::{Arc, Mutex};
use std::time::Duration;

use axum::extract::DefaultBodyLimit;
use axum::Router;
use tokio::sync::oneshot;
use tokio::task::JoinHandle;

pub use auth::{AuthError, Token};
pub use error::ApiError;

use crate::mission::{Executive, HttpConfig};
use state::{AppState, Registry};

/// How the server listens and whom it serves.
#[derive(Debug, Clone)]
pub struct Settings {
    pub bind: SocketAddr,
    /// The bearer token; `None` serves loopback only, without authentication.
    pub token: Option<Token>,
    pub allow_preempt: bool,
    pub body_limit_bytes: usize,
}

impl Settings {
    /// The configuration's settings, with the token read from its file or variable.
    pub fn from_config(config: &HttpConfig) -> Result<Self, AuthError> {
        Ok(Settings {
            bind: config.bind,
            token: Token::from_config(config)?,
            allow_preempt: config.allow_preempt,
            body_limit_bytes: config.body_limit_bytes,
        })
    }
}

/// Why the server did not start.
#[derive(Debug, thiserror::Error)]
pub enum HttpError {
    #[error(transparent)]
    Auth(#[from] AuthError),
    #[error("the semantic map's mission records: {0}")]
    Journal(String),
    #[error("cannot listen on {addr}: {source}")]
    Bind {
        addr: SocketAddr,
        source: std::io::Error,
    },
}

/// The router over a state: token-protected routes, `/healthz`, a JSON 404, a body limit.
pub fn router(state: AppState, body_limit_bytes: usize) -> Router {
    let mut public = Router::new();
    let mut protected = Router::new();
    for (route, handler) in routes::table() {
        if route.public {
            public = public.route(route.path, handler);
        } else {
            protected = protected.route(route.path, handler);
        }
    }
    let protected = protected.route_layer(axum::middleware::from_fn_with_state(
        state.auth.clone(),
        auth::require_token,
    ));
    public
        .merge(protected)
        .fallback(|| async { ApiError::not_found("no such route") })
        .layer(DefaultBodyLimit::max(body_limit_bytes))
        .with_state(state)
}

/// A running server.
pub struct HttpServer {
    addr: SocketAddr,
    state: AppState,
    shutdown: Option<oneshot::Sender<()>>,
    task: JoinHandle<()>,
}

impl HttpServer {
    /// Binds (port 0 picks a free one) and serves in the background of the current
    /// tokio runtime. Refuses a non-loopback address without a token. First marks the
    /// missions a previous server on the same data directory left running as interrupted.
    pub async fn start(executive: Arc<Executive>, settings: Settings) -> Result<Self, HttpError> {
        auth::check_bind(settings.bind, settings.token.as_ref())?;
        let exec = executive.clone();
        tokio::task::spawn_blocking(move || {
            crate::frontends::mission_log::interrupt_and_log(&exec, "jamb serve")
        })
        .await
        .map_err(|e| HttpError::Journal(e.to_string()))?
        .map_err(|e| HttpError::Journal(e.to_string()))?;
        let state = AppState {
            executive,
            registry: Arc::new(Mutex::new(Registry::default())),
            metrics: Arc::new(metrics::Metrics::new()),
            auth: auth::Auth {
                token: settings.token.clone(),
            },
            allow_preempt: settings.allow_preempt,
        };
        let app = router(state.clone(), settings.body_limit_bytes);
        let bind_error = |source| HttpError::Bind {
            addr: settings.bind,
            source,
        };
        let listener = tokio::net::TcpListener::bind(settings.bind)
            .await
            .map_err(bind_error)?;
        let addr = listener.local_addr().map_err(bind_error)?;
        let (tx, rx) = oneshot::channel::<()>();
        let task = tokio::spawn(async move {
            let served = axum::serve(listener, app)
                .with_graceful_shutdown(async {
                    let _ = rx.await;
                })
                .await;
            if let Err(e) = served {
                eprintln!("http server on {addr}: {e}");
            }
        });
        Ok(HttpServer {
            addr,
            state,
            shutdown: Some(tx),
            task,
        })
    }

    /// The address the server listens on.
    pub fn addr(&self) -> SocketAddr {
        self.addr
    }

    pub fn executive(&self) -> &Arc<Executive> {
        &self.state.executive
    }

    /// Stops: cancels a running mission (the robot stops), then closes the listener and
    /// gives open connections (event streams) a moment to finish.
    pub async fn shutdown(mut self) {
        let running = self.state.registry().running();
        if let Some(entry) = running {
            runner::stop(&entry).await;
        }
        if let Some(tx) = self.shutdown.take() {
            let _ = tx.send(());
        }
        if tokio::time::timeout(Duration::from_secs(2), &mut self.task)
            .await
            .is_err()
        {
            self.task.abort();
        }
    }
}
