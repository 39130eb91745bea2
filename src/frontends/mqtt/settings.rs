//! The broker connection as the configuration describes it: address, credentials, TLS,
//! topics and the progress rate, checked before anything connects.

use std::path::Path;
use std::sync::Arc;
use std::time::Duration;

use rumqttc::{LastWill, MqttOptions, QoS, Transport};
use rustls::pki_types::pem::PemObject;
use rustls::pki_types::{CertificateDer, PrivateKeyDer};

use super::topics::Topics;
use crate::mission::MqttConfig;

/// A configuration the bridge cannot connect with.
#[derive(Debug, thiserror::Error)]
#[error("mqtt: {0}")]
pub struct SettingsError(pub String);

fn error(message: impl Into<String>) -> SettingsError {
    SettingsError(message.into())
}

/// Everything the bridge needs to connect and publish.
#[derive(Clone)]
pub struct MqttSettings {
    pub host: String,
    pub port: u16,
    /// TLS when the URL is `mqtts://`.
    pub tls: Option<Arc<rustls::ClientConfig>>,
    pub username: Option<String>,
    pub password: Option<String>,
    pub topics: Topics,
    pub device_name: String,
    /// The shortest time between two progress messages of a running mission.
    pub progress_period: Duration,
    pub client_id: String,
}

impl std::fmt::Debug for MqttSettings {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("MqttSettings")
            .field("host", &self.host)
            .field("port", &self.port)
            .field("tls", &self.tls.is_some())
            .field("username", &self.username)
            .field("password", &self.password.as_ref().map(|_| "***"))
            .field("topics", &self.topics)
            .finish()
    }
}

impl MqttSettings {
    /// The settings of `config`, its broker URL replaced by `url` when given.
    pub fn from_config(config: &MqttConfig, url: Option<&str>) -> Result<Self, SettingsError> {
        let text = url
            .filter(|u| !u.is_empty())
            .or(config.url.as_deref())
            .ok_or_else(|| error("no broker: pass --mqtt mqtt://HOST:PORT or set mqtt.url"))?;
        let parsed = url::Url::parse(text)
            .map_err(|e| error(format!("broker URL '{}': {e}", redacted(text))))?;
        let text = &redacted(text);
        let tls = match parsed.scheme() {
            "mqtt" | "tcp" => false,
            "mqtts" | "ssl" => true,
            other => {
                return Err(error(format!(
                    "broker URL '{text}': scheme '{other}' (use mqtt:// or mqtts://)"
                )))
            }
        };
        let host = parsed
            .host_str()
            .filter(|h| !h.is_empty())
            .ok_or_else(|| error(format!("broker URL '{text}' names no host")))?
            .trim_start_matches('[')
            .trim_end_matches(']')
            .to_string();
        let port = parsed.port().unwrap_or(if tls { 8883 } else { 1883 });
        let decode = |part: &str| {
            percent_encoding::percent_decode_str(part)
                .decode_utf8()
                .map(|p| p.into_owned())
                .map_err(|_| error("the broker URL's user or password is not UTF-8"))
        };
        let url_user = match parsed.username() {
            "" => None,
            user => Some(decode(user)?),
        };
        let url_password = parsed.password().map(decode).transpose()?;
        let username = config.username.clone().or(url_user);
        let password = match (&config.password_file, &config.password_env) {
            (Some(file), _) => Some(read_secret(file)?),
            (None, Some(var)) => std::env::var(var).ok().filter(|p| !p.is_empty()),
            (None, None) => None,
        }
        .or(url_password);
        if password.is_some() && username.is_none() {
            return Err(error("a password is configured but no mqtt.username"));
        }
        if !(MIN_PROGRESS_HZ..=MAX_PROGRESS_HZ).contains(&config.progress_hz) {
            return Err(error(format!(
                "mqtt.progress_hz must be within {MIN_PROGRESS_HZ}..={MAX_PROGRESS_HZ}, got {}",
                config.progress_hz
            )));
        }
        let topics = Topics::new(
            &config.base_topic,
            &config.discovery_prefix,
            &config.device_id,
        )
        .map_err(error)?;
        let tls = if tls {
            Some(Arc::new(tls_config(config)?))
        } else if config.ca_file.is_some() || config.client_cert_file.is_some() {
            return Err(error(
                "TLS files are configured but the broker URL is not mqtts://",
            ));
        } else {
            None
        };
        Ok(MqttSettings {
            host,
            port,
            tls,
            username,
            password,
            topics,
            device_name: config.device_name.clone(),
            progress_period: Duration::from_secs_f64(1.0 / config.progress_hz),
            client_id: config.device_id.clone(),
        })
    }

    /// The client options: the last will marks the robot unavailable when jamb drops off.
    pub fn options(&self) -> MqttOptions {
        let mut options = MqttOptions::new(&self.client_id, &self.host, self.port);
        options.set_keep_alive(Duration::from_secs(10));
        options.set_clean_session(true);
        options.set_last_will(LastWill::new(
            self.topics.availability(),
            "offline",
            QoS::AtLeastOnce,
            true,
        ));
        if let Some(user) = &self.username {
            options.set_credentials(user, self.password.clone().unwrap_or_default());
        }
        if let Some(tls) = &self.tls {
            options.set_transport(Transport::tls_with_config(
                rumqttc::TlsConfiguration::Rustls(tls.clone()),
            ));
        }
        options
    }
}

/// The slowest and fastest progress rates accepted (messages per second).
const MIN_PROGRESS_HZ: f64 = 0.01;
const MAX_PROGRESS_HZ: f64 = 20.0;

/// A broker URL fit for error messages: any `user:password@` is left out.
fn redacted(url: &str) -> String {
    match url.split_once("://") {
        Some((scheme, rest)) => {
            let host = rest.rsplit_once('@').map_or(rest, |(_, host)| host);
            format!("{scheme}://{host}")
        }
        None => url.rsplit_once('@').map_or(url, |(_, h)| h).to_string(),
    }
}

fn read_secret(path: &Path) -> Result<String, SettingsError> {
    let text = std::fs::read_to_string(path)
        .map_err(|e| error(format!("password file {}: {e}", path.display())))?;
    let secret = text.trim().to_string();
    if secret.is_empty() {
        return Err(error(format!("password file {} is empty", path.display())));
    }
    Ok(secret)
}

/// Roots from `ca_file` (else the system's), a client certificate when configured.
fn tls_config(config: &MqttConfig) -> Result<rustls::ClientConfig, SettingsError> {
    let mut roots = rustls::RootCertStore::empty();
    match &config.ca_file {
        Some(path) => {
            let certs = CertificateDer::pem_file_iter(path)
                .map_err(|e| error(format!("ca_file {}: {e}", path.display())))?;
            for cert in certs {
                let cert = cert.map_err(|e| error(format!("ca_file {}: {e}", path.display())))?;
                roots
                    .add(cert)
                    .map_err(|e| error(format!("ca_file {}: {e}", path.display())))?;
            }
            if roots.is_empty() {
                return Err(error(format!(
                    "ca_file {} holds no certificate",
                    path.display()
                )));
            }
        }
        None => {
            for cert in rustls_native_certs::load_native_certs().certs {
                let _ = roots.add(cert);
            }
            if roots.is_empty() {
                return Err(error(
                    "no system root certificates found: set mqtt.ca_file for mqtts://",
                ));
            }
        }
    }
    // ring rather than aws-lc-rs: no C toolchain beyond cc, a short build; classical key
    // exchange is what home brokers (mosquitto, Home Assistant's add-on) offer.
    #[allow(deprecated)]
    let provider = Arc::new(rustls::crypto::ring::default_provider());
    let builder = rustls::ClientConfig::builder_with_provider(provider)
        .with_safe_default_protocol_versions()
        .map_err(|e| error(format!("TLS: {e}")))?
        .with_root_certificates(roots);
    match (&config.client_cert_file, &config.client_key_file) {
        (Some(cert), Some(key)) => {
            let chain = CertificateDer::pem_file_iter(cert)
                .and_then(|certs| certs.collect::<Result<Vec<_>, _>>())
                .map_err(|e| error(format!("client_cert_file {}: {e}", cert.display())))?;
            let key = PrivateKeyDer::from_pem_file(key)
                .map_err(|e| error(format!("client_key_file {}: {e}", key.display())))?;
            builder
                .with_client_auth_cert(chain, key)
                .map_err(|e| error(format!("client certificate: {e}")))
        }
        (None, None) => Ok(builder.with_no_client_auth()),
        _ => Err(error("client_cert_file and client_key_file go together")),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_url_gives_host_port_and_tls() {
        let config = MqttConfig::default();
        let s = MqttSettings::from_config(&config, Some("mqtt://broker.local:1884")).unwrap();
        assert_eq!(
            (s.host.as_str(), s.port, s.tls.is_none()),
            ("broker.local", 1884, true)
        );
        let s = MqttSettings::from_config(&config, Some("mqtt://127.0.0.1")).unwrap();
        assert_eq!(s.port, 1883);
        assert_eq!(s.progress_period, Duration::from_millis(500));
    }

    #[test]
    fn bad_settings_are_refused_with_what_is_wrong() {
        let config = MqttConfig::default();
        for (url, says) in [
            ("http://x:1", "scheme"),
            ("not a url", "broker URL"),
            ("mqtt://:1883", "host"),
        ] {
            let e = MqttSettings::from_config(&config, Some(url)).unwrap_err();
            assert!(e.to_string().contains(says), "{url}: {e}");
        }
        assert!(MqttSettings::from_config(&config, None).is_err());
        let fast = MqttConfig {
            progress_hz: 0.0,
            ..MqttConfig::default()
        };
        assert!(MqttSettings::from_config(&fast, Some("mqtt://h")).is_err());
        let tls_files = MqttConfig {
            ca_file: Some("ca.pem".into()),
            ..MqttConfig::default()
        };
        assert!(MqttSettings::from_config(&tls_files, Some("mqtt://h")).is_err());
        let missing_ca = MqttSettings::from_config(&tls_files, Some("mqtts://h")).unwrap_err();
        assert!(missing_ca.to_string().contains("ca.pem"), "{missing_ca}");
    }

    #[test]
    fn errors_never_show_the_password() {
        let config = MqttConfig::default();
        for url in ["http://ha:hunter2@h:1", "mqtt://ha:hunter2@:1883"] {
            let e = MqttSettings::from_config(&config, Some(url)).unwrap_err();
            assert!(!e.to_string().contains("hunter2"), "{e}");
        }
        let fast = MqttConfig {
            progress_hz: 1e6,
            ..MqttConfig::default()
        };
        assert!(MqttSettings::from_config(&fast, Some("mqtt://h")).is_err());
    }

    #[test]
    fn credentials_come_from_the_config_or_the_url() {
        let config = MqttConfig {
            password_env: None,
            ..MqttConfig::default()
        };
        let s = MqttSettings::from_config(&config, Some("mqtt://ha:p%40ss@h")).unwrap();
        assert_eq!(s.username.as_deref(), Some("ha"));
        assert_eq!(s.password.as_deref(), Some("p@ss"));
        assert!(!format!("{s:?}").contains("p@ss"));
    }
}
