//! The OpenAPI 3 document served at `/openapi.json`. Written by hand next to the route
//! table; a test checks that both list the same operations.

use serde_json::{json, Value};

fn error_response(description: &str) -> Value {
    json!({
        "description": description,
        "content": { "application/json": { "schema": { "$ref": "#/components/schemas/Error" } } }
    })
}

fn id_parameter() -> Value {
    json!({
        "name": "id", "in": "path", "required": true,
        "description": "A mission id, or `latest` for the mission started last",
        "schema": { "type": "string" }
    })
}

fn schemas() -> Value {
    json!({
        "Error": {
            "type": "object",
            "required": ["error"],
            "properties": {
                "error": { "type": "string" },
                "port": { "type": "string", "description": "The tree port a parameter error is about" }
            }
        },
        "Port": {
            "type": "object",
            "required": ["name", "type", "default", "description"],
            "properties": {
                "name": { "type": "string" },
                "type": { "type": "string", "description": "any, bool, int, float, string, list, map or a named type" },
                "default": { "description": "The value used when the request gives none (null: none)" },
                "description": { "type": "string" }
            }
        },
        "Tree": {
            "type": "object",
            "required": ["name", "main", "ports"],
            "properties": {
                "name": { "type": "string", "description": "The name a mission starts it by" },
                "main": { "type": "string" },
                "ports": { "type": "array", "items": { "$ref": "#/components/schemas/Port" } },
                "error": { "type": "string", "description": "Why the tree file does not load" }
            }
        },
        "StartRequest": {
            "type": "object",
            "required": ["tree"],
            "additionalProperties": false,
            "properties": {
                "tree": { "type": "string", "pattern": "^[A-Za-z0-9_-]+$" },
                "main": { "type": ["string", "null"], "description": "The tree of the file to run (default: its main)" },
                "params": { "type": ["object", "null"], "description": "Values for the main tree's ports" },
                "preempt": { "type": "boolean", "default": false, "description": "Cancel a running mission first (when the server allows it)" }
            }
        },
        "Started": {
            "type": "object",
            "required": ["id", "status"],
            "properties": {
                "id": { "type": "string" },
                "status": { "type": "string", "enum": ["running"] }
            }
        },
        "Mission": {
            "type": "object",
            "required": ["id", "tree", "status", "active_path", "last_event", "recoveries", "ticks", "started_unix", "finished_unix", "report"],
            "properties": {
                "id": { "type": "string" },
                "tree": { "type": "string" },
                "status": { "type": "string", "enum": ["running", "success", "failure", "cancelled", "error", "interrupted"], "description": "`interrupted`: the server stopped (was killed) while the mission ran; the server started next found it so" },
                "active_path": { "type": "string", "description": "The node path running now (or last active)" },
                "last_event": { "type": "string" },
                "recoveries": { "type": "integer", "description": "Skill faults the tree carried on from so far" },
                "ticks": { "type": "integer" },
                "started_unix": { "type": "integer" },
                "finished_unix": { "type": ["integer", "null"], "description": "When it ended; for an interrupted mission, when it was last seen running" },
                "error": { "type": "string", "description": "Why the run did not complete (error, interrupted)" },
                "report": { "type": ["object", "null"], "description": "The mission report as `jamb run --json` prints it, once finished (none for an interrupted mission)" },
                "tick_period": { "$ref": "#/components/schemas/TickPeriod" }
            }
        },
        "TickPeriod": {
            "type": "object",
            "description": "Wall time between the tree's root ticks, for a mission this server ran to its end",
            "required": ["ticks", "p50_ms", "p99_ms", "max_ms"],
            "properties": {
                "ticks": { "type": "integer" },
                "p50_ms": { "type": "number" },
                "p99_ms": { "type": "number" },
                "max_ms": { "type": "number" }
            }
        }
    })
}

/// The document.
pub fn document() -> Value {
    let unauthorized = error_response("Missing or wrong bearer token");
    json!({
        "openapi": "3.1.0",
        "info": {
            "title": "jamb mission API",
            "version": env!("CARGO_PKG_VERSION"),
            "description": "Start behaviour-tree missions on the robot, watch them, cancel them. One mission at a time. Every route but /healthz requires `Authorization: Bearer TOKEN` when a token is configured."
        },
        "components": {
            "securitySchemes": { "bearer": { "type": "http", "scheme": "bearer" } },
            "schemas": schemas()
        },
        "security": [{ "bearer": [] }],
        "paths": {
            "/healthz": { "get": {
                "operationId": "healthz", "summary": "Liveness", "security": [],
                "responses": { "200": { "description": "The server is up" } }
            }},
            "/metrics": { "get": {
                "operationId": "metrics", "summary": "Prometheus/OpenMetrics text: missions by outcome, recoveries by reason, skill durations",
                "responses": {
                    "200": { "description": "Metrics", "content": { "application/openmetrics-text": { "schema": { "type": "string" } } } },
                    "401": unauthorized
                }
            }},
            "/openapi.json": { "get": {
                "operationId": "openapi", "summary": "This document",
                "responses": { "200": { "description": "OpenAPI 3 document" }, "401": unauthorized }
            }},
            "/v1/trees": { "get": {
                "operationId": "listTrees", "summary": "The runnable trees with their ports",
                "responses": {
                    "200": { "description": "Trees", "content": { "application/json": { "schema": {
                        "type": "object", "properties": { "trees": { "type": "array", "items": { "$ref": "#/components/schemas/Tree" } } }
                    } } } },
                    "401": unauthorized
                }
            }},
            "/v1/missions": { "get": {
                "operationId": "listMissions", "summary": "The 50 missions started last, newest first: running, finished and interrupted ones",
                "responses": {
                    "200": { "description": "Missions", "content": { "application/json": { "schema": {
                        "type": "object", "properties": { "missions": { "type": "array", "items": { "$ref": "#/components/schemas/Mission" } } }
                    } } } },
                    "401": unauthorized
                }
            }, "post": {
                "operationId": "startMission", "summary": "Start a mission",
                "requestBody": { "required": true, "content": { "application/json": { "schema": { "$ref": "#/components/schemas/StartRequest" } } } },
                "responses": {
                    "202": { "description": "Started", "content": { "application/json": { "schema": { "$ref": "#/components/schemas/Started" } } } },
                    "400": error_response("Malformed JSON or request"),
                    "401": unauthorized,
                    "404": error_response("No such tree"),
                    "409": error_response("Another mission is running"),
                    "413": error_response("Request body too large"),
                    "422": error_response("Tree name not plain, tree does not load, or a parameter refused by its port"),
                    "503": error_response("The preempted mission did not stop in time")
                }
            }},
            "/v1/missions/{id}": { "get": {
                "operationId": "getMission", "summary": "A mission's status, progress and (when done) report",
                "parameters": [id_parameter()],
                "responses": {
                    "200": { "description": "The mission", "content": { "application/json": { "schema": { "$ref": "#/components/schemas/Mission" } } } },
                    "401": unauthorized,
                    "404": error_response("No such mission")
                }
            }},
            "/v1/missions/{id}/events": { "get": {
                "operationId": "missionEvents", "summary": "Server-sent events: `trace` (one trace line as JSON) for every event so far and to come, then `end` with the status",
                "parameters": [id_parameter()],
                "responses": {
                    "200": { "description": "Event stream", "content": { "text/event-stream": { "schema": { "type": "string" } } } },
                    "401": unauthorized,
                    "404": error_response("No such mission")
                }
            }},
            "/v1/missions/{id}/cancel": { "post": {
                "operationId": "cancelMission", "summary": "Halt the mission's tree and stop the robot",
                "parameters": [id_parameter()],
                "responses": {
                    "200": { "description": "Stopped", "content": { "application/json": { "schema": { "$ref": "#/components/schemas/Mission" } } } },
                    "202": { "description": "Cancel requested; not stopped yet", "content": { "application/json": { "schema": { "$ref": "#/components/schemas/Mission" } } } },
                    "401": unauthorized,
                    "404": error_response("No such mission"),
                    "409": error_response("The mission is not running")
                }
            }},
            "/v1/doors": { "get": {
                "operationId": "listDoors", "summary": "The semantic map's doors",
                "responses": {
                    "200": { "description": "Doors", "content": { "application/json": { "schema": {
                        "type": "object", "properties": { "doors": { "type": "array", "items": { "type": "object" } } }
                    } } } },
                    "401": unauthorized,
                    "503": error_response("No semantic map configured")
                }
            }}
        }
    })
}

/// Every operation of the document as (METHOD, path).
pub fn operations(document: &Value) -> Vec<(String, String)> {
    let mut out = Vec::new();
    if let Some(paths) = document.get("paths").and_then(|p| p.as_object()) {
        for (path, item) in paths {
            if let Some(item) = item.as_object() {
                for method in item.keys() {
                    out.push((method.to_ascii_uppercase(), path.clone()));
                }
            }
        }
    }
    out.sort();
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_document_lists_exactly_the_routers_routes() {
        let mut routes: Vec<(String, String)> = super::super::routes::routes()
            .into_iter()
            .map(|r| (r.method.to_string(), r.path.to_string()))
            .collect();
        routes.sort();
        assert_eq!(operations(&document()), routes);
    }

    #[test]
    fn only_healthz_is_public_in_both() {
        let doc = document();
        for r in super::super::routes::routes() {
            let op = &doc["paths"][r.path][r.method.as_str().to_ascii_lowercase()];
            let public = op.get("security").is_some_and(|s| s == &json!([]));
            assert_eq!(public, r.public, "{} {}", r.method, r.path);
        }
    }
}
