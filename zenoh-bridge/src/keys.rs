//! The key space: `aquachat/<deployment>/<vehicle>/<topic>`, so one Zenoh network can carry
//! several deployments and several vehicles of one deployment; `.../hosts/<host>` holds each
//! host's liveliness token.

/// Keys of one deployment and vehicle.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Keys {
    prefix: String,
}

/// Why a name cannot be part of a Zenoh key.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
#[error("`{name}` cannot be part of a Zenoh key: use letters, digits, `-`, `_` and `.` only")]
pub struct BadName {
    /// The name.
    pub name: String,
}

fn check(name: &str) -> Result<(), BadName> {
    let ok = !name.is_empty()
        && name
            .chars()
            .all(|c| c.is_ascii_alphanumeric() || matches!(c, '-' | '_' | '.'));
    if ok {
        Ok(())
    } else {
        Err(BadName { name: name.into() })
    }
}

impl Keys {
    /// Keys for `deployment` and `vehicle`.
    pub fn new(deployment: &str, vehicle: &str) -> Result<Self, BadName> {
        check(deployment)?;
        check(vehicle)?;
        Ok(Self {
            prefix: format!("aquachat/{deployment}/{vehicle}"),
        })
    }

    /// `aquachat/<deployment>/<vehicle>`.
    pub fn prefix(&self) -> &str {
        &self.prefix
    }

    /// The key of a topic (`nav/state` -> `aquachat/sim/rov1/nav/state`).
    pub fn topic(&self, topic: &str) -> String {
        format!("{}/{topic}", self.prefix)
    }

    /// The key of a host's liveliness token.
    pub fn host(&self, host: &str) -> String {
        format!("{}/hosts/{host}", self.prefix)
    }

    /// Matches every host's liveliness token.
    pub fn hosts(&self) -> String {
        format!("{}/hosts/*", self.prefix)
    }

    /// The host a liveliness key names.
    pub fn host_of<'a>(&self, key: &'a str) -> Option<&'a str> {
        key.strip_prefix(self.prefix.as_str())?
            .strip_prefix("/hosts/")
            .filter(|h| !h.contains('/'))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn layout() {
        let k = Keys::new("farm-a", "rov1").unwrap();
        assert_eq!(k.topic("nav/state"), "aquachat/farm-a/rov1/nav/state");
        assert_eq!(k.host("topside"), "aquachat/farm-a/rov1/hosts/topside");
        assert_eq!(
            k.host_of("aquachat/farm-a/rov1/hosts/topside"),
            Some("topside")
        );
        assert_eq!(k.host_of("aquachat/farm-a/rov2/hosts/topside"), None);
        assert!(k.hosts().ends_with("/hosts/*"));
    }

    #[test]
    fn names_that_would_be_wildcards_are_refused() {
        assert!(Keys::new("farm/a", "rov1").is_err());
        assert!(Keys::new("farm", "*").is_err());
        assert!(Keys::new("", "rov1").is_err());
    }
}
