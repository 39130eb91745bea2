//! The topics jamb uses on the broker: its own under a base topic, and the Home Assistant
//! discovery topics under the discovery prefix.

/// Every topic of one robot.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Topics {
    base: String,
    discovery_prefix: String,
    device_id: String,
}

/// Why a topic setting is refused.
pub fn check_topic_part(what: &str, value: &str, allow_slash: bool) -> Result<(), String> {
    if value.is_empty() {
        return Err(format!("mqtt.{what} is empty"));
    }
    if let Some(c) = value
        .chars()
        .find(|c| matches!(c, '+' | '#' | '\0') || (!allow_slash && *c == '/'))
    {
        return Err(format!("mqtt.{what} '{value}' may not contain '{c}'"));
    }
    if value.starts_with('/') || value.ends_with('/') {
        return Err(format!(
            "mqtt.{what} '{value}' may not start or end with '/'"
        ));
    }
    Ok(())
}

impl Topics {
    /// Topics under `base` (`jamb`) and `discovery_prefix` (`homeassistant`) for the device
    /// `device_id`; refused when a part holds MQTT wildcards.
    pub fn new(base: &str, discovery_prefix: &str, device_id: &str) -> Result<Self, String> {
        check_topic_part("base_topic", base, true)?;
        check_topic_part("discovery_prefix", discovery_prefix, true)?;
        check_topic_part("device_id", device_id, false)?;
        Ok(Topics {
            base: base.to_string(),
            discovery_prefix: discovery_prefix.to_string(),
            device_id: device_id.to_string(),
        })
    }

    /// `online` while jamb is connected; the broker publishes `offline` (the last will)
    /// when the connection drops.
    pub fn availability(&self) -> String {
        format!("{}/availability", self.base)
    }

    /// The mission's state and attributes (JSON, retained).
    pub fn mission(&self) -> String {
        format!("{}/mission", self.base)
    }

    /// The last mission's full report (JSON, retained).
    pub fn report(&self) -> String {
        format!("{}/report", self.base)
    }

    /// Start a tree: `{"tree": NAME, "params": {...}}`.
    pub fn start(&self) -> String {
        format!("{}/start", self.base)
    }

    /// Cancel the running mission (any payload).
    pub fn cancel(&self) -> String {
        format!("{}/cancel", self.base)
    }

    /// The answer to each command: accepted with the mission's id, or why not.
    pub fn response(&self) -> String {
        format!("{}/response", self.base)
    }

    /// A discovery configuration's topic: `PREFIX/COMPONENT/DEVICE/OBJECT/config`.
    pub fn discovery(&self, component: &str, object: &str) -> String {
        format!(
            "{}/{component}/{}/{object}/config",
            self.discovery_prefix, self.device_id
        )
    }

    /// The prefix of jamb's own topics.
    pub fn base(&self) -> &str {
        &self.base
    }

    pub fn device_id(&self) -> &str {
        &self.device_id
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn topics_are_built_under_the_base_and_the_prefix() {
        let t = Topics::new("home/jamb", "homeassistant", "jamb_hsr").unwrap();
        assert_eq!(t.mission(), "home/jamb/mission");
        assert_eq!(
            t.discovery("button", "open_fridge"),
            "homeassistant/button/jamb_hsr/open_fridge/config"
        );
    }

    #[test]
    fn wildcards_and_empty_parts_are_refused() {
        assert!(Topics::new("jamb/#", "homeassistant", "x").is_err());
        assert!(Topics::new("jamb", "", "x").is_err());
        assert!(Topics::new("jamb", "homeassistant", "a/b").is_err());
        assert!(Topics::new("/jamb", "homeassistant", "x").is_err());
        assert!(Topics::new("jamb", "home+assistant", "x").is_err());
    }
}
