//! ROS 2 message types as serde structs. Fields are in the exact order of the `.msg`
//! definitions because CDR encodes a struct as its fields in sequence; [`RosType`] gives the
//! package and name from which the DDS type name (`sensor_msgs::msg::dds_::PointCloud2_`) is
//! built.

pub mod builtin;
pub mod control;
pub mod geometry;
pub mod jamb;
pub mod nav;
pub mod sensor;
pub mod std_msgs;
pub mod tf2;
pub mod trajectory;

/// A ROS message type: its package and type name.
pub trait RosType {
    const PACKAGE: &'static str;
    const NAME: &'static str;

    /// The DDS type name ROS 2 uses on the wire, e.g. `sensor_msgs::msg::dds_::PointCloud2_`.
    fn dds_type_name() -> String {
        format!("{}::msg::dds_::{}_", Self::PACKAGE, Self::NAME)
    }

    /// The ros2-client type name.
    fn type_name() -> ros2_client::MessageTypeName {
        ros2_client::MessageTypeName::new(Self::PACKAGE, Self::NAME)
    }
}

/// Implements [`RosType`] and ros2-client's `Message` for a struct.
macro_rules! ros_message {
    ($ty:ty, $package:literal, $name:literal) => {
        impl $crate::backends::ros2::msg::RosType for $ty {
            const PACKAGE: &'static str = $package;
            const NAME: &'static str = $name;
        }
        impl ros2_client::Message for $ty {}
    };
}
pub(crate) use ros_message;

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn dds_type_names_follow_the_ros_2_convention() {
        assert_eq!(
            sensor::PointCloud2::dds_type_name(),
            "sensor_msgs::msg::dds_::PointCloud2_"
        );
        assert_eq!(
            tf2::TfMessage::dds_type_name(),
            "tf2_msgs::msg::dds_::TFMessage_"
        );
        assert_eq!(
            sensor::PointCloud2::type_name().dds_msg_type(),
            "sensor_msgs::msg::dds_::PointCloud2_"
        );
    }
}
