//! The runnable trees (`GET /v1/trees`) and a mission request's check, answered as the
//! API answers: `422` for a name that is not plain, `404` for an unknown tree, `422` for a
//! tree that does not load or a parameter its port refuses.

use super::error::ApiError;
use crate::mission::catalogue::{self, RequestError};
use crate::mission::{Executive, Params};

pub use crate::mission::catalogue::{list, PortInfo, TreeInfo};

/// [`catalogue::check`] with the API's status codes.
pub fn check(
    executive: &Executive,
    tree: &str,
    main: Option<&str>,
    params: &Params,
) -> Result<(), ApiError> {
    catalogue::check(executive, tree, main, params).map_err(|e| match e {
        RequestError::UnknownTree(_) => ApiError::not_found(e.to_string()),
        RequestError::Setup(message) => ApiError::internal(message),
        RequestError::BadParam { port, message } => ApiError::bad_param(&port, message),
        RequestError::BadName(_) | RequestError::TreeInvalid(_) => {
            ApiError::unprocessable(e.to_string())
        }
    })
}
