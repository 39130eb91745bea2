//! Home Assistant MQTT discovery: the configurations that make the robot appear as a
//! device with a button per runnable tree, a mission sensor and a cancel button, all
//! available while jamb is connected.

use serde_json::{json, Value};

use super::topics::Topics;
use crate::mission::catalogue::TreeInfo;

/// One retained discovery message.
#[derive(Debug, Clone, PartialEq)]
pub struct Discovery {
    pub topic: String,
    pub payload: Value,
}

/// A tree's name as people read it: `open_fridge` is "Open fridge".
pub fn display_name(tree: &str) -> String {
    let words = tree.replace(['_', '-'], " ");
    let mut chars = words.trim().chars();
    match chars.next() {
        Some(first) => first.to_uppercase().chain(chars).collect(),
        None => String::new(),
    }
}

/// The start command a tree's button sends.
pub fn start_payload(tree: &str) -> String {
    json!({ "tree": tree }).to_string()
}

/// Every discovery configuration: a button per tree that loads (a tree that does not is
/// left out: pressing it could only fail), the mission sensor and the cancel button.
pub fn configurations(topics: &Topics, device_name: &str, trees: &[TreeInfo]) -> Vec<Discovery> {
    let device = json!({
        "identifiers": [topics.device_id()],
        "name": device_name,
        "manufacturer": "jamb",
        "model": "behaviour-tree task executive",
        "sw_version": env!("CARGO_PKG_VERSION"),
    });
    let origin = json!({ "name": "jamb", "sw_version": env!("CARGO_PKG_VERSION") });
    let common = |mut payload: Value, object: &str| {
        payload["unique_id"] = json!(format!("{}_{object}", topics.device_id()));
        payload["availability_topic"] = json!(topics.availability());
        payload["device"] = device.clone();
        payload["origin"] = origin.clone();
        payload
    };
    let mut out = Vec::new();
    for tree in trees.iter().filter(|t| t.error.is_none()) {
        out.push(Discovery {
            topic: topics.discovery("button", &tree.name),
            payload: common(
                json!({
                    "name": display_name(&tree.name),
                    "command_topic": topics.start(),
                    "payload_press": start_payload(&tree.name),
                    "icon": "mdi:robot",
                }),
                &tree.name,
            ),
        });
    }
    out.push(Discovery {
        topic: topics.discovery("button", "cancel"),
        payload: common(
            json!({
                "name": "Cancel mission",
                "command_topic": topics.cancel(),
                "payload_press": "cancel",
                "icon": "mdi:stop",
            }),
            "cancel",
        ),
    });
    out.push(Discovery {
        topic: topics.discovery("sensor", "mission"),
        payload: common(
            json!({
                "name": "Mission",
                "state_topic": topics.mission(),
                "value_template": "{{ value_json.state }}",
                "json_attributes_topic": topics.mission(),
                "icon": "mdi:state-machine",
            }),
            "mission",
        ),
    });
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    fn tree(name: &str, error: Option<&str>) -> TreeInfo {
        TreeInfo {
            name: name.into(),
            main: String::new(),
            ports: Vec::new(),
            error: error.map(String::from),
        }
    }

    #[test]
    fn names_read_as_people_say_them() {
        assert_eq!(display_name("open_fridge"), "Open fridge");
        assert_eq!(display_name("go-through"), "Go through");
        assert_eq!(display_name(""), "");
    }

    #[test]
    fn a_button_per_loading_tree_a_sensor_and_a_cancel_button() {
        let topics = Topics::new("jamb", "homeassistant", "hsr1").unwrap();
        let configs = configurations(
            &topics,
            "HSR",
            &[tree("open_fridge", None), tree("broken", Some("bad"))],
        );
        let names: Vec<&str> = configs.iter().map(|c| c.topic.as_str()).collect();
        assert_eq!(
            names,
            [
                "homeassistant/button/hsr1/open_fridge/config",
                "homeassistant/button/hsr1/cancel/config",
                "homeassistant/sensor/hsr1/mission/config"
            ]
        );
        let fridge = &configs[0].payload;
        assert_eq!(fridge["name"], "Open fridge");
        assert_eq!(fridge["command_topic"], "jamb/start");
        assert_eq!(fridge["payload_press"], r#"{"tree":"open_fridge"}"#);
        assert_eq!(fridge["availability_topic"], "jamb/availability");
        assert_eq!(fridge["unique_id"], "hsr1_open_fridge");
        assert_eq!(fridge["device"]["identifiers"][0], "hsr1");
        let sensor = &configs[2].payload;
        assert_eq!(sensor["state_topic"], "jamb/mission");
        assert_eq!(sensor["json_attributes_topic"], "jamb/mission");
    }
}
