//! The live view of `jamb run --live`: the run page served on loopback,
//! updated through server-sent events as the tree runs.

use std::convert::Infallible;
use std::net::SocketAddr;
use std::sync::{Arc, Mutex};

use axum::extract::State;
use axum::response::sse::{Event, KeepAlive, Sse};
use axum::response::Html;
use axum::routing::get;
use axum::Router;
use tokio::sync::broadcast;
use tokio_stream::wrappers::BroadcastStream;
use tokio_stream::{Stream, StreamExt};

use crate::bt::tree::OutlineNode;
use crate::bt::visual::{live_page, TraceFile, TraceLine};
use crate::bt::{Observer, TraceEvent};

/// What the server shares with the observer.
#[derive(Clone)]
pub struct LiveState {
    title: String,
    nodes: Arc<Vec<OutlineNode>>,
    events: Arc<Mutex<Vec<TraceLine>>>,
    sender: broadcast::Sender<String>,
}

impl LiveState {
    pub fn new(title: &str, nodes: Vec<OutlineNode>) -> Self {
        let (sender, _) = broadcast::channel(4096);
        LiveState {
            title: title.to_string(),
            nodes: Arc::new(nodes),
            events: Arc::default(),
            sender,
        }
    }

    pub fn observer(&self) -> LiveObserver {
        LiveObserver {
            state: self.clone(),
        }
    }
}

/// Forwards trace events to the page's subscribers and keeps them for pages
/// opened later.
pub struct LiveObserver {
    state: LiveState,
}

impl Observer for LiveObserver {
    fn on_event(&mut self, event: &TraceEvent) {
        let line = TraceLine::from_event(event);
        if let Ok(json) = serde_json::to_string(&line) {
            // No subscriber is not an error: nobody is watching yet.
            let _ = self.state.sender.send(json);
        }
        if let Ok(mut events) = self.state.events.lock() {
            events.push(line);
        }
    }
}

async fn page(State(state): State<LiveState>) -> Html<String> {
    let events = state.events.lock().map(|e| e.clone()).unwrap_or_default();
    let trace = TraceFile {
        nodes: (*state.nodes).clone(),
        events,
    };
    Html(live_page(&state.title, &trace, "/events"))
}

async fn events(
    State(state): State<LiveState>,
) -> Sse<impl Stream<Item = Result<Event, Infallible>>> {
    let stream = BroadcastStream::new(state.sender.subscribe())
        .filter_map(|item| item.ok())
        .map(|json| Ok(Event::default().data(json)));
    Sse::new(stream).keep_alive(KeepAlive::default())
}

/// Binds the live view on `addr` (loopback) and serves it in the background.
pub async fn serve(state: LiveState, addr: SocketAddr) -> anyhow::Result<SocketAddr> {
    if !addr.ip().is_loopback() {
        anyhow::bail!("the live view only binds to loopback addresses, not {addr}");
    }
    let app = Router::new()
        .route("/", get(page))
        .route("/events", get(events))
        .with_state(state);
    let listener = tokio::net::TcpListener::bind(addr).await?;
    let bound = listener.local_addr()?;
    tokio::spawn(async move {
        // The server lives as long as the run; an I/O error only ends the view.
        let _ = axum::serve(listener, app).await;
    });
    Ok(bound)
}
