//! The routes: one table (method, path, handler) that builds the router and that the
//! OpenAPI document is checked against.

use axum::body::Bytes;
use axum::extract::rejection::BytesRejection;
use axum::extract::{Path, State};
use axum::http::{header, Method, StatusCode};
use axum::response::{IntoResponse, Response};
use axum::routing::{get, post, MethodRouter};
use axum::Json;
use serde::Deserialize;

use super::catalogue;
use super::error::ApiError;
use super::metrics;
use super::openapi;
use super::persistence;
use super::runner;
use super::sse;
use super::state::{AppState, MissionEntry, MissionView};
use crate::mission::Params;

/// One route of the API.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Route {
    pub method: Method,
    /// The path as axum and OpenAPI both write it (`/v1/missions/{id}`).
    pub path: &'static str,
    /// Served without a token (`/healthz` only).
    pub public: bool,
}

/// The routes with their handlers.
pub(super) fn table() -> Vec<(Route, MethodRouter<AppState>)> {
    let route = |method: Method, path, public| Route {
        method,
        path,
        public,
    };
    vec![
        (route(Method::GET, "/healthz", true), get(healthz)),
        (route(Method::GET, "/metrics", false), get(metrics_text)),
        (
            route(Method::GET, "/openapi.json", false),
            get(openapi_document),
        ),
        (route(Method::GET, "/v1/trees", false), get(list_trees)),
        (
            route(Method::POST, "/v1/missions", false),
            post(start_mission),
        ),
        (
            route(Method::GET, "/v1/missions", false),
            get(list_missions),
        ),
        (
            route(Method::GET, "/v1/missions/{id}", false),
            get(get_mission),
        ),
        (
            route(Method::GET, "/v1/missions/{id}/events", false),
            get(mission_events),
        ),
        (
            route(Method::POST, "/v1/missions/{id}/cancel", false),
            post(cancel_mission),
        ),
        (route(Method::GET, "/v1/doors", false), get(list_doors)),
    ]
}

/// Every route the router serves.
pub fn routes() -> Vec<Route> {
    table().into_iter().map(|(r, _)| r).collect()
}

/// Runs blocking work (files, SQLite) off the HTTP workers.
async fn blocking<T: Send + 'static>(
    f: impl FnOnce() -> Result<T, ApiError> + Send + 'static,
) -> Result<T, ApiError> {
    tokio::task::spawn_blocking(f)
        .await
        .map_err(|e| ApiError::internal(format!("worker stopped: {e}")))?
}

async fn healthz() -> Json<serde_json::Value> {
    Json(serde_json::json!({ "status": "ok" }))
}

async fn metrics_text(State(state): State<AppState>) -> Response {
    (
        [(header::CONTENT_TYPE, metrics::CONTENT_TYPE)],
        state.metrics.render(),
    )
        .into_response()
}

async fn openapi_document() -> Json<serde_json::Value> {
    Json(openapi::document())
}

async fn list_trees(State(state): State<AppState>) -> Result<Json<serde_json::Value>, ApiError> {
    let executive = state.executive.clone();
    let trees = blocking(move || Ok(catalogue::list(&executive))).await?;
    Ok(Json(serde_json::json!({ "trees": trees })))
}

/// The body of `POST /v1/missions`.
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
struct StartRequest {
    tree: String,
    #[serde(default)]
    main: Option<String>,
    #[serde(default)]
    params: Option<Params>,
    #[serde(default)]
    preempt: bool,
}

fn parse_body<T: serde::de::DeserializeOwned>(
    body: Result<Bytes, BytesRejection>,
) -> Result<T, ApiError> {
    let bytes = body.map_err(|e| ApiError::new(e.status(), e.body_text()))?;
    serde_json::from_slice(&bytes)
        .map_err(|e| ApiError::bad_request(format!("malformed JSON: {e}")))
}

async fn start_mission(
    State(state): State<AppState>,
    body: Result<Bytes, BytesRejection>,
) -> Result<Response, ApiError> {
    let request: StartRequest = parse_body(body)?;
    let params = request.params.unwrap_or_default();
    let executive = state.executive.clone();
    let (tree, main, checked) = (request.tree.clone(), request.main.clone(), params.clone());
    blocking(move || catalogue::check(&executive, &tree, main.as_deref(), &checked)).await?;
    let entry = runner::start(&state, &request.tree, request.main, params, request.preempt).await?;
    let location = format!("/v1/missions/{}", entry.id);
    Ok((
        StatusCode::ACCEPTED,
        [(header::LOCATION, location)],
        Json(serde_json::json!({ "id": entry.id, "status": "running" })),
    )
        .into_response())
}

/// Missions `GET /v1/missions` lists at most.
pub const LISTED_MISSIONS: usize = 50;

/// The missions started last, newest first: this server's (live) ones, then those read
/// back from the database (finished, or interrupted by a server that stopped).
async fn list_missions(State(state): State<AppState>) -> Result<Json<serde_json::Value>, ApiError> {
    let live: Vec<MissionView> = state.registry().recent().iter().map(|m| m.view()).collect();
    let executive = state.executive.clone();
    let stored = blocking(move || {
        persistence::recent(&executive, LISTED_MISSIONS)
            .map_err(|e| ApiError::internal(e.to_string()))
    })
    .await?;
    let mut missions = live;
    for view in stored {
        if !missions.iter().any(|m| m.id == view.id) {
            missions.push(view);
        }
    }
    missions.sort_by_key(|m| std::cmp::Reverse(m.started_unix));
    missions.truncate(LISTED_MISSIONS);
    Ok(Json(serde_json::json!({ "missions": missions })))
}

/// A mission this process ran, or one read back from the database.
enum Found {
    Live(std::sync::Arc<MissionEntry>),
    Stored(Box<MissionView>),
}

async fn find(state: &AppState, id: String) -> Result<Found, ApiError> {
    let live = {
        let registry = state.registry();
        if id == "latest" {
            registry.latest()
        } else {
            registry.get(&id)
        }
    };
    if let Some(entry) = live {
        return Ok(Found::Live(entry));
    }
    let executive = state.executive.clone();
    let lookup = id.clone();
    let stored = blocking(move || {
        persistence::load(&executive, &lookup).map_err(|e| ApiError::internal(e.to_string()))
    })
    .await?;
    stored
        .map(|view| Found::Stored(Box::new(view)))
        .ok_or_else(|| ApiError::not_found(format!("no mission '{}'", id.escape_debug())))
}

async fn get_mission(
    State(state): State<AppState>,
    Path(id): Path<String>,
) -> Result<Json<MissionView>, ApiError> {
    Ok(Json(match find(&state, id).await? {
        Found::Live(entry) => entry.view(),
        Found::Stored(view) => *view,
    }))
}

async fn mission_events(
    State(state): State<AppState>,
    Path(id): Path<String>,
) -> Result<Response, ApiError> {
    Ok(match find(&state, id).await? {
        Found::Live(entry) => sse::of_entry(&entry),
        Found::Stored(view) => sse::of_finished(view.status),
    })
}

async fn cancel_mission(
    State(state): State<AppState>,
    Path(id): Path<String>,
) -> Result<Response, ApiError> {
    let entry = match find(&state, id).await? {
        Found::Live(entry) if entry.status() == super::state::MissionStatus::Running => entry,
        Found::Live(entry) => {
            return Err(ApiError::conflict(format!(
                "mission {} is not running ({})",
                entry.id,
                entry.status().name()
            )))
        }
        Found::Stored(view) => {
            return Err(ApiError::conflict(format!(
                "mission {} is not running ({})",
                view.id,
                view.status.name()
            )))
        }
    };
    let stopped = runner::stop(&entry).await;
    let status = if stopped {
        StatusCode::OK
    } else {
        StatusCode::ACCEPTED
    };
    Ok((status, Json(entry.view())).into_response())
}

async fn list_doors(State(state): State<AppState>) -> Result<Json<serde_json::Value>, ApiError> {
    let executive = state.executive.clone();
    let doors = blocking(move || match executive.services().with_map(|m| m.doors()) {
        Some(Ok(doors)) => Ok(doors),
        Some(Err(e)) => Err(ApiError::internal(e.to_string())),
        None => Err(ApiError::new(
            StatusCode::SERVICE_UNAVAILABLE,
            "no semantic map: the configuration has no data directory",
        )),
    })
    .await?;
    Ok(Json(serde_json::json!({ "doors": doors })))
}
