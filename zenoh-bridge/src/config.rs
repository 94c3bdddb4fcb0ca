//! `[hosts.<name>]`: how one host of a deployment reaches the others over Zenoh.
//!
//! ```toml
//! [hosts.vehicle]
//! listen = ["tcp/192.168.2.2:7448"]    # the vehicle computer's tether address
//! lease_ms = 1000                       # a lost link is noticed within this time
//!
//! [hosts.topside]
//! connect = ["tcp/192.168.2.2:7448"]
//! ```
//!
//! Multicast scouting is off unless asked for: explicit endpoints work on every network,
//! including the ones (tethers, radios, VPNs) where multicast does not.

use std::time::Duration;

use aquachat_runtime::ConfigSection;
use aquachat_runtime::config::{ConfigError, ConfigErrors, RelativePathBuf};
use serde::Deserialize;
use serde_json::{Value, json};

/// One host's Zenoh settings.
#[derive(Debug, Clone, PartialEq, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct HostConfig {
    /// Zenoh mode: `peer` (default), `client` (through a router), or `router`.
    #[serde(default)]
    pub mode: Mode,
    /// Endpoints this host listens on, e.g. `tcp/0.0.0.0:7448`, `tls/10.0.0.2:7449`.
    #[serde(default)]
    pub listen: Vec<String>,
    /// Endpoints this host connects to.
    #[serde(default)]
    pub connect: Vec<String>,
    /// Find other hosts by UDP multicast as well (off: endpoints are explicit).
    #[serde(default)]
    pub multicast_scouting: bool,
    /// Link lease, ms: the other hosts declare this one lost after this long without a word
    /// from it (each side goes by the lease the other advertises: a vehicle notices a silent
    /// topside after topside's lease). Zenoh's default of 10 s is far too slow for a tether
    /// failsafe.
    #[serde(default = "default_lease_ms")]
    pub lease_ms: u64,
    /// Keep-alive messages per lease.
    #[serde(default = "default_keep_alive")]
    pub keep_alive: u32,
    /// Give up starting when the `connect` endpoints cannot be reached within this time, s;
    /// absent: keep trying for ever (a host that waits for the others).
    #[serde(default)]
    pub connect_timeout_s: Option<f64>,
    /// Answer of a late joiner's query for the last state of a topic, s.
    #[serde(default = "default_query_timeout_s")]
    pub query_timeout_s: f64,
    /// TLS: certificates for `tls/` endpoints.
    #[serde(default)]
    pub tls: Option<TlsConfig>,
    /// User/password authentication of the Zenoh link.
    #[serde(default)]
    pub auth: Option<AuthConfig>,
    /// Who may send commands to this host.
    #[serde(default)]
    pub access: Option<AccessConfig>,
}

/// Zenoh's node roles.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Mode {
    /// Talks to other peers directly.
    #[default]
    Peer,
    /// Talks through a router only.
    Client,
    /// Routes for others.
    Router,
}

impl Mode {
    fn as_str(self) -> &'static str {
        match self {
            Mode::Peer => "peer",
            Mode::Client => "client",
            Mode::Router => "router",
        }
    }
}

/// `[hosts.<name>.tls]`. Paths are relative to the file that names them.
#[derive(Debug, Clone, PartialEq, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct TlsConfig {
    /// The certificate authority that signed the other hosts' certificates.
    pub root_ca: RelativePathBuf,
    /// This host's certificate (PEM): its identity when it listens, and when it connects
    /// under mutual TLS.
    pub certificate: RelativePathBuf,
    /// Its private key (PEM).
    pub private_key: RelativePathBuf,
    /// Both sides show certificates (default): a host without one signed by `root_ca` is
    /// refused.
    #[serde(default = "yes")]
    pub mutual: bool,
    /// Check that the host connected to is the one its certificate names.
    #[serde(default = "yes")]
    pub verify_name: bool,
}

/// `[hosts.<name>.auth]`: Zenoh's user/password authentication.
#[derive(Debug, Clone, PartialEq, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct AuthConfig {
    /// The user this host logs in as.
    #[serde(default)]
    pub user: Option<String>,
    /// Name of the environment variable that holds its password (never the password).
    #[serde(default)]
    pub password_env: Option<String>,
    /// A listening host's accepted `user:password` lines (keep it readable by its owner only).
    #[serde(default)]
    pub dictionary_file: Option<RelativePathBuf>,
}

/// `[hosts.<name>.access]`: access control on this host's Zenoh session.
#[derive(Debug, Clone, PartialEq, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct AccessConfig {
    /// Users (under `auth`) or certificate common names (under `tls`) that may publish
    /// commands (plans, operator commands and orders, controller goals, vehicle commands)
    /// to this host. Everyone admitted may read, and publish everything else.
    pub command_publishers: Vec<String>,
}

fn default_lease_ms() -> u64 {
    1000
}

fn default_keep_alive() -> u32 {
    4
}

fn default_query_timeout_s() -> f64 {
    2.0
}

fn yes() -> bool {
    true
}

/// Topics that change what the vehicle does: only `command_publishers` may send them.
pub const COMMAND_TOPICS: &[&str] = &[
    "mission/command",
    "mission/plan",
    "mission/control",
    "control/goal",
    "vehicle/command",
];

impl HostConfig {
    /// Reads and checks `[hosts.<name>]`.
    pub fn from_section(section: &ConfigSection) -> Result<Self, ConfigErrors> {
        Self::read(section, true)
    }

    /// The same; without `check_files`, certificate and user files need not exist here (checking
    /// on one machine a host that runs on another).
    pub fn read(section: &ConfigSection, check_files: bool) -> Result<Self, ConfigErrors> {
        let cfg: HostConfig = section.try_extract()?;
        let mut errors = Vec::new();
        for (key, list) in [("listen", &cfg.listen), ("connect", &cfg.connect)] {
            for endpoint in list {
                if let Err(e) = endpoint.parse::<zenoh::config::EndPoint>() {
                    errors.push(
                        section.error(key, format!("`{endpoint}` is not a Zenoh endpoint: {e}")),
                    );
                } else if !(endpoint.starts_with("tcp/") || endpoint.starts_with("tls/")) {
                    errors.push(section.error(
                        key,
                        format!("`{endpoint}`: this build speaks `tcp/` and `tls/` only"),
                    ));
                } else if endpoint.starts_with("tls/") && cfg.tls.is_none() {
                    errors.push(section.error(
                        key,
                        format!("`{endpoint}` needs a [{}.tls] section", section.path()),
                    ));
                }
            }
        }
        if !(100..=600_000).contains(&cfg.lease_ms) {
            errors.push(section.error("lease_ms", "must be between 100 ms and 10 minutes"));
        }
        if cfg.keep_alive == 0 {
            errors.push(section.error("keep_alive", "must be at least 1"));
        }
        if let Some(t) = cfg.connect_timeout_s
            && let Err(e) = section.positive("connect_timeout_s", t)
        {
            errors.push(e);
        }
        for (key, value) in [
            ("query_timeout_s", Some(cfg.query_timeout_s)),
            ("connect_timeout_s", cfg.connect_timeout_s),
        ] {
            if let Some(v) = value
                && v > 3600.0
            {
                errors.push(section.error(key, "must be at most an hour"));
            }
        }
        if let Err(e) = section.positive("query_timeout_s", cfg.query_timeout_s) {
            errors.push(e);
        }
        if let Some(auth) = &cfg.auth {
            if auth.user.is_some() != auth.password_env.is_some() {
                errors.push(section.error("auth", "`user` and `password_env` go together"));
            }
            if auth.user.is_none() && auth.dictionary_file.is_none() {
                errors.push(section.error(
                    "auth",
                    "needs `user` and `password_env`, or a `dictionary_file`, or both",
                ));
            }
        }
        let files = cfg
            .tls
            .iter()
            .flat_map(|t| {
                [
                    ("tls.root_ca", &t.root_ca),
                    ("tls.certificate", &t.certificate),
                    ("tls.private_key", &t.private_key),
                ]
            })
            .chain(cfg.auth.iter().filter_map(|a| {
                a.dictionary_file
                    .as_ref()
                    .map(|f| ("auth.dictionary_file", f))
            }));
        for (key, file) in files.filter(|_| check_files) {
            let path = file.relative();
            if !path.is_file() {
                errors.push(section.error(
                    key,
                    format!(
                        "{} does not exist (config/tls/make-certs.sh makes a CA, certificates and users)",
                        path.display()
                    ),
                ));
            }
        }
        if let Some(access) = &cfg.access {
            if access.command_publishers.is_empty() {
                errors.push(section.error(
                    "access.command_publishers",
                    "names nobody: no host could send a command",
                ));
            }
            if cfg.auth.is_none() && cfg.tls.is_none() {
                errors.push(section.error(
                    "access",
                    "needs [auth] or [tls]: without them a host cannot tell who is who",
                ));
            }
            if cfg.auth.is_none() && cfg.tls.as_ref().is_some_and(|t| !t.mutual) {
                errors.push(section.error(
                    "access",
                    "with TLS alone, the other hosts show certificates only under `tls.mutual = true`: without it nobody could be told a commander",
                ));
            }
        }
        if errors.is_empty() {
            Ok(cfg)
        } else {
            Err(ConfigErrors(errors))
        }
    }

    /// Time allowed to reach the `connect` endpoints.
    pub fn connect_timeout(&self) -> Option<Duration> {
        self.connect_timeout_s.map(Duration::from_secs_f64)
    }

    /// The Zenoh configuration. `keys` are the deployment's topic keys (for access control);
    /// `section` names the errors (a password variable that is not set). Without
    /// `require_secrets` (checking a file on a machine that holds no password), a missing
    /// password variable is no error.
    pub fn to_zenoh(
        &self,
        section: &ConfigSection,
        keys: &crate::keys::Keys,
        topics: &[String],
        require_secrets: bool,
    ) -> Result<zenoh::Config, ConfigError> {
        let mut transport = json!({
            "link": { "tx": {
                "lease": self.lease_ms,
                "keep_alive": self.keep_alive,
            }},
        });
        if let Some(tls) = &self.tls {
            let path = |p: &RelativePathBuf| p.relative().display().to_string();
            transport["link"]["tls"] = json!({
                "root_ca_certificate": path(&tls.root_ca),
                "listen_certificate": path(&tls.certificate),
                "listen_private_key": path(&tls.private_key),
                "connect_certificate": path(&tls.certificate),
                "connect_private_key": path(&tls.private_key),
                "enable_mtls": tls.mutual,
                "verify_name_on_connect": tls.verify_name,
            });
        }
        if let Some(auth) = &self.auth {
            let mut usrpwd = json!({});
            if let (Some(user), Some(var)) = (&auth.user, &auth.password_env) {
                let password = match std::env::var(var) {
                    Ok(p) => p,
                    Err(_) if !require_secrets => String::new(),
                    Err(_) => {
                        return Err(section.error(
                            "auth.password_env",
                            format!("the environment variable `{var}` (this host's Zenoh password) is not set"),
                        ));
                    }
                };
                usrpwd["user"] = json!(user);
                usrpwd["password"] = json!(password);
            }
            if let Some(file) = &auth.dictionary_file {
                usrpwd["dictionary_file"] = json!(file.relative().display().to_string());
            }
            transport["auth"] = json!({ "usrpwd": usrpwd });
        }
        let connect_timeout_ms: i64 = match self.connect_timeout_s {
            Some(t) => (t * 1000.0).round() as i64,
            None => -1,
        };
        let mut config = json!({
            "mode": self.mode.as_str(),
            "listen": { "endpoints": self.listen },
            "connect": {
                "endpoints": self.connect,
                "timeout_ms": connect_timeout_ms,
                "exit_on_failure": self.connect_timeout_s.is_some(),
            },
            // Gossip stays on (Zenoh warns without it), but only scouting may add links: a
            // second link between two hosts, to an address learnt second hand, is one more
            // thing that can fail.
            "scouting": {
                "multicast": { "enabled": self.multicast_scouting },
                "gossip": { "autoconnect": if self.multicast_scouting { json!(["router", "peer"]) } else { json!([]) } },
            },
            "transport": transport,
        });
        if let Some(access) = &self.access {
            config["access_control"] = self.access_control(access, keys, topics);
        }
        let text = config.to_string();
        zenoh::Config::from_json5(&text)
            .map_err(|e| section.error("", format!("Zenoh does not accept these settings: {e}")))
    }

    /// Zenoh access control: everyone admitted may read everything and publish state; only
    /// `command_publishers` may publish commands to this host. Zenoh denies what no rule
    /// allows.
    fn access_control(
        &self,
        access: &AccessConfig,
        keys: &crate::keys::Keys,
        topics: &[String],
    ) -> Value {
        let (commands, state): (Vec<&String>, Vec<&String>) = topics
            .iter()
            .partition(|t| COMMAND_TOPICS.contains(&t.as_str()));
        let key = |t: &&String| keys.topic(t);
        let mut commanders = json!({ "id": "commanders" });
        if self.auth.is_some() {
            commanders["usernames"] = json!(access.command_publishers);
        } else {
            commanders["cert_common_names"] = json!(access.command_publishers);
        }
        let command_keys: std::collections::BTreeSet<String> = commands
            .iter()
            .map(key)
            .chain(COMMAND_TOPICS.iter().map(|t| keys.topic(t)))
            .collect();
        let everything = format!("{}/**", keys.prefix());
        let mut rules = vec![
            json!({
                "id": "declare_and_query",
                "messages": [
                    "declare_subscriber", "declare_queryable", "query", "reply",
                    "liveliness_query", "declare_liveliness_subscriber",
                ],
                "flows": ["egress", "ingress"],
                "permission": "allow",
                "key_exprs": [everything],
            }),
            json!({
                "id": "publish_out",
                "messages": ["put", "delete"],
                "flows": ["egress"],
                "permission": "allow",
                "key_exprs": [everything],
            }),
            // Presence is safety: this host shows its own token to all, and takes tokens
            // only from commanders (anyone else could fake topside's loss, or its return).
            json!({
                "id": "own_token_out",
                "messages": ["liveliness_token"],
                "flows": ["egress"],
                "permission": "allow",
                "key_exprs": [everything],
            }),
            json!({
                "id": "host_tokens_in",
                "messages": ["liveliness_token"],
                "flows": ["ingress"],
                "permission": "allow",
                "key_exprs": [keys.hosts()],
            }),
            json!({
                "id": "publish_commands_in",
                "messages": ["put"],
                "flows": ["ingress"],
                "permission": "allow",
                "key_exprs": command_keys,
            }),
        ];
        let mut anyone_rules = vec!["declare_and_query", "publish_out", "own_token_out"];
        if !state.is_empty() {
            rules.push(json!({
                "id": "publish_state_in",
                "messages": ["put", "delete"],
                "flows": ["ingress"],
                "permission": "allow",
                "key_exprs": state.iter().map(key).collect::<Vec<_>>(),
            }));
            anyone_rules.push("publish_state_in");
        }
        json!({
            "enabled": true,
            "default_permission": "deny",
            "rules": rules,
            "subjects": [ { "id": "anyone" }, commanders ],
            "policies": [
                { "rules": anyone_rules, "subjects": ["anyone"] },
                { "rules": ["publish_commands_in", "host_tokens_in"], "subjects": ["commanders"] },
            ],
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::keys::Keys;
    use aquachat_runtime::Deployment;

    fn deployment(hosts: &str) -> Deployment {
        let text = format!(
            r#"
[deployment]
name = "t"
[clock]
mode = "wall"
[world]
base = {{ x = 0.0, y = 0.0 }}
[limits]
max_depth_m = 20.0
min_standoff_m = 0.5
[actors]
console = {{ kind = "console" }}
{hosts}
"#
        );
        match Deployment::from_toml_str(&text) {
            Ok(d) => d,
            Err(e) => panic!("{e}"),
        }
    }

    fn host(d: &Deployment, name: &str) -> Result<HostConfig, ConfigErrors> {
        HostConfig::from_section(&d.section("hosts").sub(name))
    }

    fn problems(e: ConfigErrors) -> String {
        e.to_string()
    }

    #[test]
    fn endpoints_and_lease_are_checked_and_name_their_key() {
        let d = deployment(
            "[hosts.vehicle]\nlisten = [\"udp/127.0.0.1:7448\", \"nonsense\"]\nlease_ms = 10\n[hosts.topside]\nconnect = [\"tls/127.0.0.1:7449\"]",
        );
        let e = problems(host(&d, "vehicle").unwrap_err());
        assert!(
            e.contains("hosts.vehicle.listen") && e.contains("`tcp/` and `tls/` only"),
            "{e}"
        );
        assert!(e.contains("nonsense"), "{e}");
        assert!(e.contains("hosts.vehicle.lease_ms"), "{e}");
        let e = problems(host(&d, "topside").unwrap_err());
        assert!(e.contains("needs a [hosts.topside.tls] section"), "{e}");
    }

    #[test]
    fn defaults_suit_a_tether_failsafe() {
        let d = deployment("[hosts.vehicle]\nlisten = [\"tcp/127.0.0.1:7448\"]");
        let cfg = host(&d, "vehicle").unwrap();
        assert_eq!(
            cfg.lease_ms, 1000,
            "Zenoh's 10 s lease is too slow for a failsafe"
        );
        assert!(!cfg.multicast_scouting);
        assert_eq!(cfg.connect_timeout(), None);
        let keys = Keys::new("t", "rov1").unwrap();
        let section = d.section("hosts").sub("vehicle");
        let z = cfg.to_zenoh(&section, &keys, &[], true).unwrap();
        assert_eq!(z.get_json("transport/link/tx/lease").unwrap(), "1000");
        assert_eq!(z.get_json("scouting/multicast/enabled").unwrap(), "false");
        assert_eq!(
            z.get_json("listen/endpoints").unwrap(),
            r#"["tcp/127.0.0.1:7448"]"#
        );
    }

    #[test]
    fn access_control_lets_only_commanders_send_commands_and_zenoh_accepts_it() {
        let dir = std::env::temp_dir().join(format!("aquachat-acl-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        let users = dir.join("users.txt");
        std::fs::write(&users, "topside:x\n").unwrap();
        let d = deployment(&format!(
            "[hosts.vehicle]\nlisten = [\"tcp/127.0.0.1:7448\"]\nauth = {{ dictionary_file = \"{}\" }}\naccess = {{ command_publishers = [\"topside\"] }}",
            users.display()
        ));
        let cfg = host(&d, "vehicle").unwrap();
        let keys = Keys::new("t", "rov1").unwrap();
        let topics = vec!["mission/plan".to_string(), "nav/state".to_string()];
        let section = d.section("hosts").sub("vehicle");
        let z = cfg.to_zenoh(&section, &keys, &topics, true).unwrap();
        let acl: Value = serde_json::from_str(&z.get_json("access_control").unwrap()).unwrap();
        assert_eq!(acl["default_permission"], "deny");
        let rule = |id: &str| {
            acl["rules"]
                .as_array()
                .and_then(|r| r.iter().find(|r| r["id"] == id))
                .cloned()
                .unwrap_or_else(|| panic!("no rule {id}"))
        };
        let commands = rule("publish_commands_in")["key_exprs"].to_string();
        assert!(
            commands.contains("aquachat/t/rov1/mission/plan"),
            "{commands}"
        );
        assert!(!commands.contains("nav/state"), "{commands}");
        assert!(
            rule("publish_state_in")["key_exprs"]
                .to_string()
                .contains("nav/state")
        );
        let subjects = acl["subjects"].to_string();
        assert!(
            subjects.contains(r#""usernames":["topside"]"#),
            "{subjects}"
        );
        let _ = std::fs::remove_dir_all(&dir);
    }

    #[test]
    fn missing_certificates_and_passwords_are_named() {
        let d = deployment(
            "[hosts.topside]\nconnect = [\"tls/127.0.0.1:7449\"]\ntls = { root_ca = \"/nowhere/ca.pem\", certificate = \"/nowhere/t.pem\", private_key = \"/nowhere/t.key\" }",
        );
        let e = problems(host(&d, "topside").unwrap_err());
        assert!(
            e.contains("hosts.topside.tls.root_ca") && e.contains("make-certs.sh"),
            "{e}"
        );
        let d = deployment(
            "[hosts.topside]\nconnect = [\"tcp/127.0.0.1:7448\"]\nauth = { user = \"topside\", password_env = \"AQUACHAT_TEST_UNSET_PASSWORD\" }",
        );
        let cfg = host(&d, "topside").unwrap();
        let keys = Keys::new("t", "rov1").unwrap();
        let section = d.section("hosts").sub("topside");
        let e = cfg
            .to_zenoh(&section, &keys, &[], true)
            .unwrap_err()
            .to_string();
        assert!(
            e.contains("hosts.topside.auth.password_env")
                && e.contains("AQUACHAT_TEST_UNSET_PASSWORD"),
            "{e}"
        );
        assert!(
            cfg.to_zenoh(&section, &keys, &[], false).is_ok(),
            "check needs no password"
        );
    }

    #[test]
    fn files_are_checked_only_on_their_own_host_and_one_way_tls_cannot_name_commanders() {
        let d = deployment(
            "[hosts.vehicle]\nlisten = [\"tls/127.0.0.1:7449\"]\ntls = { root_ca = \"/nowhere/ca.pem\", certificate = \"/nowhere/v.pem\", private_key = \"/nowhere/v.key\", mutual = false }\naccess = { command_publishers = [\"topside\"] }",
        );
        let section = d.section("hosts").sub("vehicle");
        let e = HostConfig::read(&section, false).unwrap_err().to_string();
        assert!(
            !e.contains("does not exist"),
            "files of another machine: {e}"
        );
        assert!(e.contains("tls.mutual = true"), "{e}");
        assert!(
            HostConfig::read(&section, true)
                .unwrap_err()
                .to_string()
                .contains("does not exist")
        );
    }

    #[test]
    fn access_control_needs_a_way_to_tell_who_is_who() {
        let d = deployment(
            "[hosts.vehicle]\nlisten = [\"tcp/127.0.0.1:7448\"]\naccess = { command_publishers = [\"topside\"] }",
        );
        let e = problems(host(&d, "vehicle").unwrap_err());
        assert!(
            e.contains("hosts.vehicle.access") && e.contains("needs [auth] or [tls]"),
            "{e}"
        );
    }
}
