//! QoS profiles matching ROS 2's defaults: sensor data best effort with a shallow queue,
//! `/tf_static` transient-local (late joiners get the static frames), everything else
//! reliable, volatile, keep-last 10.

use ros2_client::qos::{Durability, History, Reliability};
use ros2_client::QosProfile;

/// `rmw_qos_profile_sensor_data`: best effort, keep last 5.
pub fn sensor_data() -> QosProfile {
    QosProfile::subscription_default()
        .reliability(Reliability::BestEffort)
        .durability(Durability::Volatile)
        .history(History::KeepLast { depth: 5 })
}

/// `rmw_qos_profile_default`: reliable, volatile, keep last 10.
pub fn reliable() -> QosProfile {
    QosProfile::publisher_default()
        .durability(Durability::Volatile)
        .history(History::KeepLast { depth: 10 })
}

/// `/tf_static`: reliable and transient-local, keep last 1 (tf2's static broadcaster).
pub fn tf_static() -> QosProfile {
    QosProfile::publisher_default()
        .durability(Durability::TransientLocal)
        .history(History::KeepLast { depth: 1 })
}

/// Action services and feedback are volatile; the status topic is transient-local.
pub fn action_server() -> ros2_client::action::ActionServerQosPolicies {
    let service = reliable();
    ros2_client::action::ActionServerQosPolicies {
        goal_service: service.clone(),
        result_service: service.clone(),
        cancel_service: service.clone(),
        feedback_publisher: service,
        status_publisher: tf_static(),
    }
}

/// The client side of [`action_server`].
pub fn action_client() -> ros2_client::action::ActionClientQosPolicies {
    let service = reliable();
    ros2_client::action::ActionClientQosPolicies {
        goal_service: service.clone(),
        result_service: service.clone(),
        cancel_service: service.clone(),
        feedback_subscription: service,
        status_subscription: tf_static(),
    }
}
