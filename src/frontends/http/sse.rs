//! `GET /v1/missions/{id}/events`: the mission's trace as server-sent events. A subscriber
//! first gets the events so far, then each new one (`event: trace`, data: one trace line
//! as `--trace` writes it), and finally `event: end` with the status, after which the
//! stream closes.

use std::convert::Infallible;
use std::sync::Arc;

use axum::response::sse::{Event, KeepAlive, Sse};
use axum::response::{IntoResponse, Response};
use futures::stream::{self, BoxStream, StreamExt};
use tokio::sync::broadcast::error::RecvError;

use super::state::{MissionEntry, MissionStatus, StreamMessage};

type EventStream = BoxStream<'static, Result<Event, Infallible>>;

fn trace(line: &str) -> Event {
    Event::default().event("trace").data(line)
}

fn end(status: MissionStatus) -> Event {
    Event::default()
        .event("end")
        .data(serde_json::json!({ "status": status }).to_string())
}

/// The stream of a mission this server started.
pub fn of_entry(entry: &MissionEntry) -> Response {
    let (backlog, receiver, ended) = entry.subscribe();
    let first = stream::iter(backlog.into_iter().map(|l: Arc<str>| Ok(trace(&l))));
    let rest: EventStream = match ended {
        Some(status) => stream::once(async move { Ok(end(status)) }).boxed(),
        None => stream::unfold(Some(receiver), |state| async move {
            let mut rx = state?;
            match rx.recv().await {
                Ok(StreamMessage::Trace(line)) => Some((Ok(trace(&line)), Some(rx))),
                Ok(StreamMessage::End(status)) => Some((Ok(end(status)), None)),
                Err(RecvError::Lagged(n)) => Some((
                    Ok(Event::default().event("lagged").data(n.to_string())),
                    Some(rx),
                )),
                Err(RecvError::Closed) => None,
            }
        })
        .boxed(),
    };
    Sse::new(first.chain(rest))
        .keep_alive(KeepAlive::default())
        .into_response()
}

/// The stream of a mission known only from the database: its end.
pub fn of_finished(status: MissionStatus) -> Response {
    let once: EventStream = stream::once(async move { Ok(end(status)) }).boxed();
    Sse::new(once).into_response()
}
