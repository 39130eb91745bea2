//! Home Assistant over MQTT: `jamb serve --mqtt mqtt://HOST:PORT` publishes discovery
//! configurations (the robot as a device with a button per runnable tree, a mission sensor
//! and a cancel button), keeps an availability topic (`online`, and `offline` as the last
//! will), accepts start and cancel commands, and publishes each mission's progress and
//! report. Start commands pass the same checks as the HTTP API's, and their missions are
//! recorded in the semantic map as HTTP's are; one a killed jamb left running is published
//! `interrupted` by the next.
//!
//! Topics (base `jamb`): `jamb/availability`, `jamb/mission` (state and attributes),
//! `jamb/report` (the last report), `jamb/start` (`{"tree": NAME, "params": {...}}`),
//! `jamb/cancel`, `jamb/response` (each command's answer).

mod bridge;
pub mod discovery;
pub mod messages;
mod settings;
pub mod topics;

pub use bridge::MqttBridge;
pub use settings::{MqttSettings, SettingsError};
