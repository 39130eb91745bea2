//! The DDS participant and ROS 2 node: domain from the config (or `ROS_DOMAIN_ID`), and,
//! when asked, discovery and traffic restricted to 127.0.0.1.

use ros2_client::dds::rustdds::DomainParticipantBuilder;
use ros2_client::{Context, Node, NodeName, NodeOptions};

/// Why the node could not be created.
#[derive(Debug, thiserror::Error)]
pub enum NodeError {
    #[error("DDS participant: {0}")]
    Participant(String),
    #[error("node name: {0}")]
    Name(String),
}

/// A ROS 2 node on `domain_id`; `localhost_only` keeps it on the loopback interface.
pub fn create_node(
    domain_id: u16,
    localhost_only: bool,
    namespace: &str,
    name: &str,
) -> Result<Node, NodeError> {
    let mut builder = DomainParticipantBuilder::new(domain_id);
    if localhost_only {
        builder = builder.with_only_networks([std::net::Ipv4Addr::LOCALHOST]);
    }
    let participant = builder
        .build()
        .map_err(|e| NodeError::Participant(e.to_string()))?;
    let context = Context::from_domain_participant(participant)
        .map_err(|e| NodeError::Participant(e.to_string()))?;
    let node_name =
        NodeName::new(namespace, name).map_err(|e| NodeError::Name(format!("{e:?}")))?;
    context
        .new_node(node_name, NodeOptions::new().enable_rosout(false))
        .map_err(|e| NodeError::Participant(e.to_string()))
}

/// A ROS name (`/a/b`) as ros2-client's [`ros2_client::Name`].
pub fn ros_name(full: &str) -> Result<ros2_client::Name, NodeError> {
    let trimmed = full.trim_end_matches('/');
    let (ns, base) = match trimmed.rfind('/') {
        Some(0) => ("/", &trimmed[1..]),
        Some(i) => (&trimmed[..i], &trimmed[i + 1..]),
        None => ("/", trimmed),
    };
    ros2_client::Name::new(ns, base).map_err(|e| NodeError::Name(format!("`{full}`: {e:?}")))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn names_split_into_namespace_and_base() {
        let n = ros_name("/arm_trajectory_controller/follow_joint_trajectory").unwrap();
        assert_eq!(
            n.to_string(),
            "/arm_trajectory_controller/follow_joint_trajectory"
        );
        assert_eq!(ros_name("/tf").unwrap().to_string(), "/tf");
        assert!(ros_name("/bad name").is_err());
    }
}
