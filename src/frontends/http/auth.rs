//! Who may call the API: a bearer token compared in constant time on every route but
//! `/healthz`, and the bind policy (loopback unless a token is configured).
//!
//! Without a token the server is loopback-only, and requests a web browser could forge are
//! refused: a request with an `Origin` header (browsers send one on cross-site posts), or
//! whose `Host` is not a loopback name (DNS rebinding).

use std::net::SocketAddr;
use std::path::Path;
use std::sync::Arc;

use axum::extract::{Request, State};
use axum::http::{header, HeaderMap, StatusCode};
use axum::middleware::Next;
use axum::response::{IntoResponse, Response};
use subtle::ConstantTimeEq;

use super::error::ApiError;
use crate::mission::HttpConfig;

/// A bearer token (never printed).
#[derive(Clone)]
pub struct Token(Arc<[u8]>);

impl std::fmt::Debug for Token {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str("Token(..)")
    }
}

/// Why a token or a bind address is refused.
#[derive(Debug, thiserror::Error)]
pub enum AuthError {
    #[error("token file {path}: {source}")]
    TokenFile {
        path: String,
        source: std::io::Error,
    },
    #[error("token file {0} is empty")]
    EmptyTokenFile(String),
    #[error("refusing to listen on {0} without a token: configure http.token_file or http.token_env (or bind a loopback address)")]
    NonLoopbackWithoutToken(SocketAddr),
}

impl Token {
    /// A token from its text; `None` when it is empty after trimming.
    pub fn new(text: &str) -> Option<Self> {
        let t = text.trim();
        (!t.is_empty()).then(|| Token(Arc::from(t.as_bytes())))
    }

    /// Reads a token file (surrounding whitespace ignored).
    pub fn from_file(path: &Path) -> Result<Self, AuthError> {
        let text = std::fs::read_to_string(path).map_err(|source| AuthError::TokenFile {
            path: path.display().to_string(),
            source,
        })?;
        Self::new(&text).ok_or_else(|| AuthError::EmptyTokenFile(path.display().to_string()))
    }

    /// The configured token: the file when one is named, else the environment variable.
    pub fn from_config(config: &HttpConfig) -> Result<Option<Self>, AuthError> {
        if let Some(path) = &config.token_file {
            return Self::from_file(path).map(Some);
        }
        Ok(config
            .token_env
            .as_deref()
            .and_then(|name| std::env::var(name).ok())
            .and_then(|v| Self::new(&v)))
    }

    /// Constant-time comparison (only the length may show in the timing).
    pub fn matches(&self, presented: &[u8]) -> bool {
        self.0.as_ref().ct_eq(presented).into()
    }
}

/// Refuses a non-loopback address unless a token protects it.
pub fn check_bind(addr: SocketAddr, token: Option<&Token>) -> Result<(), AuthError> {
    if addr.ip().is_loopback() || token.is_some() {
        Ok(())
    } else {
        Err(AuthError::NonLoopbackWithoutToken(addr))
    }
}

/// The credentials check's settings.
#[derive(Debug, Clone)]
pub struct Auth {
    pub token: Option<Token>,
}

fn bearer(headers: &HeaderMap) -> Option<&[u8]> {
    let value = headers.get(header::AUTHORIZATION)?.as_bytes();
    let (scheme, token) = (value.get(..7)?, value.get(7..)?);
    scheme
        .eq_ignore_ascii_case(b"bearer ")
        .then(|| token.trim_ascii())
}

/// True when `Host` names a loopback host (`localhost`, `127.x.x.x`, `[::1]`).
fn loopback_host(headers: &HeaderMap) -> bool {
    let Some(host) = headers.get(header::HOST).and_then(|h| h.to_str().ok()) else {
        return false;
    };
    let name = if let Some(rest) = host.strip_prefix('[') {
        rest.split(']').next().unwrap_or("")
    } else {
        host.rsplit_once(':').map_or(host, |(h, _)| h)
    };
    name.eq_ignore_ascii_case("localhost")
        || name
            .parse::<std::net::IpAddr>()
            .is_ok_and(|ip| ip.is_loopback())
}

/// Middleware: lets a request through only with the right credentials.
pub async fn require_token(State(auth): State<Auth>, request: Request, next: Next) -> Response {
    let headers = request.headers();
    match &auth.token {
        Some(token) => {
            if !bearer(headers).is_some_and(|b| token.matches(b)) {
                let mut response =
                    ApiError::new(StatusCode::UNAUTHORIZED, "missing or wrong bearer token")
                        .into_response();
                response.headers_mut().insert(
                    header::WWW_AUTHENTICATE,
                    header::HeaderValue::from_static("Bearer"),
                );
                return response;
            }
        }
        None => {
            if headers.contains_key(header::ORIGIN) || !loopback_host(headers) {
                return ApiError::new(
                    StatusCode::FORBIDDEN,
                    "without a token only local non-browser clients are served",
                )
                .into_response();
            }
        }
    }
    next.run(request).await
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn tokens_match_only_exactly() {
        let t = Token::new(" s3cret\n").unwrap();
        assert!(t.matches(b"s3cret"));
        assert!(!t.matches(b"s3cre"));
        assert!(!t.matches(b"s3cret2"));
        assert!(!t.matches(b""));
        assert!(Token::new("  \n").is_none());
    }

    #[test]
    fn bearer_headers_parse_case_insensitively() {
        let mut h = HeaderMap::new();
        h.insert(header::AUTHORIZATION, "bearer abc ".parse().unwrap());
        assert_eq!(bearer(&h), Some(&b"abc"[..]));
        h.insert(header::AUTHORIZATION, "Basic abc".parse().unwrap());
        assert_eq!(bearer(&h), None);
        h.insert(header::AUTHORIZATION, "Bear".parse().unwrap());
        assert_eq!(bearer(&h), None);
    }

    #[test]
    fn only_loopback_host_names_count_as_local() {
        let host = |v: &str| {
            let mut h = HeaderMap::new();
            h.insert(header::HOST, v.parse().unwrap());
            loopback_host(&h)
        };
        assert!(host("127.0.0.1:8470"));
        assert!(host("localhost:8470"));
        assert!(host("[::1]:8470"));
        assert!(host("localhost"));
        assert!(!host("evil.example:8470"));
        assert!(!host("192.168.1.5:8470"));
        assert!(!loopback_host(&HeaderMap::new()));
    }

    #[test]
    fn another_address_needs_a_token() {
        let lan: SocketAddr = "0.0.0.0:8470".parse().unwrap();
        let local: SocketAddr = "127.0.0.1:0".parse().unwrap();
        assert!(check_bind(lan, None).is_err());
        assert!(check_bind(lan, Token::new("x").as_ref()).is_ok());
        assert!(check_bind(local, None).is_ok());
    }
}
