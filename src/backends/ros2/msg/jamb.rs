//! `jamb_interfaces`: the RunTree action the mission layer calls and the SetCompliance
//! service (see `interfaces/jamb_interfaces/`).

use serde::{Deserialize, Serialize};

use super::ros_message;

/// The goal of `jamb_interfaces/action/RunTree`.
#[derive(Debug, Clone, PartialEq, Default, Serialize, Deserialize)]
pub struct RunTreeGoal {
    pub tree: String,
    pub main: String,
    pub params_yaml: String,
}
ros_message!(RunTreeGoal, "jamb_interfaces", "RunTree_Goal");

/// The result of `RunTree`.
#[derive(Debug, Clone, PartialEq, Default, Serialize, Deserialize)]
pub struct RunTreeResult {
    pub success: bool,
    pub failure_reason: String,
    pub report_yaml: String,
}
ros_message!(RunTreeResult, "jamb_interfaces", "RunTree_Result");

/// The feedback of `RunTree`.
#[derive(Debug, Clone, PartialEq, Default, Serialize, Deserialize)]
pub struct RunTreeFeedback {
    pub active_path: String,
    pub last_event: String,
    pub recoveries: u32,
}
ros_message!(RunTreeFeedback, "jamb_interfaces", "RunTree_Feedback");

/// The request of `jamb_interfaces/srv/SetCompliance`: hand impedance stiffness in
/// `hand_palm_link` (N/m for x, y, z, then N·m/rad), or stiff position control when
/// `enabled` is false.
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize, Deserialize)]
pub struct SetComplianceRequest {
    pub enabled: bool,
    pub linear: [f64; 3],
    pub angular: [f64; 3],
}
ros_message!(
    SetComplianceRequest,
    "jamb_interfaces",
    "SetCompliance_Request"
);

/// The response of `SetCompliance`.
#[derive(Debug, Clone, PartialEq, Default, Serialize, Deserialize)]
pub struct SetComplianceResponse {
    pub accepted: bool,
    pub message: String,
}
ros_message!(
    SetComplianceResponse,
    "jamb_interfaces",
    "SetCompliance_Response"
);
