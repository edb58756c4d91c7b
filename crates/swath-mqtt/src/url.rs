//! Broker URLs: `mqtt://[user[:pass]@]host[:port][?ca=PATH]` and `mqtts://…` (TLS).
//!
//! Default ports 1883 (`mqtt`) and 8883 (`mqtts`); an IPv6 host goes in brackets
//! (`mqtt://[::1]:1883`); user and password may be percent-encoded (`p%40ss` for `p@ss`).
//! `?ca=PATH` (mqtts only) names a PEM file of the CA certificates to trust instead of the
//! system's roots.

use crate::error::{Error, Result};
use percent_encoding::percent_decode_str;
use std::fmt;
use std::path::PathBuf;

/// The transport.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Scheme {
    /// Plain TCP (`mqtt://`, default port 1883).
    Mqtt,
    /// TLS (`mqtts://`, default port 8883; rustls with the ring provider).
    Mqtts,
}

impl Scheme {
    /// The default port.
    pub fn default_port(self) -> u16 {
        match self {
            Scheme::Mqtt => 1883,
            Scheme::Mqtts => 8883,
        }
    }
}

/// A parsed broker URL.
#[derive(Clone, PartialEq, Eq)]
pub struct BrokerUrl {
    /// Plain or TLS.
    pub scheme: Scheme,
    /// Host name or IP address (an IPv6 address without its brackets).
    pub host: String,
    /// TCP port.
    pub port: u16,
    /// User name, decoded.
    pub username: Option<String>,
    /// Password, decoded (never printed: `Debug` and `Display` hide it).
    pub password: Option<String>,
    /// CA certificates (PEM) to trust, from `?ca=PATH`.
    pub ca: Option<PathBuf>,
}

impl BrokerUrl {
    /// Parses a broker URL.
    ///
    /// # Errors
    /// [`Error::BadUrl`] saying what is wrong: an unknown scheme, no host, a bad port, an
    /// unclosed IPv6 bracket, a password without a user, a path, an unknown query key, or
    /// `?ca=` with `mqtt://`.
    pub fn parse(text: &str) -> Result<BrokerUrl> {
        let bad = |reason: &str| Error::BadUrl { url: redact(text), reason: reason.to_string() };
        let trimmed = text.trim();
        let (scheme, rest) = if let Some(rest) = trimmed.strip_prefix("mqtt://") {
            (Scheme::Mqtt, rest)
        } else if let Some(rest) = trimmed.strip_prefix("mqtts://") {
            (Scheme::Mqtts, rest)
        } else {
            return Err(bad("the scheme must be mqtt:// or mqtts:// (e.g. mqtt://127.0.0.1:1883)"));
        };
        let (rest, query) = match rest.split_once('?') {
            Some((r, q)) => (r, Some(q)),
            None => (rest, None),
        };
        let rest = rest.strip_suffix('/').unwrap_or(rest);
        if rest.contains('/') {
            return Err(bad("a broker URL has no path"));
        }
        let (userinfo, hostport) = match rest.rsplit_once('@') {
            Some((u, h)) => (Some(u), h),
            None => (None, rest),
        };
        let (username, password) = match userinfo {
            None => (None, None),
            Some(info) => {
                let (user, pass) = match info.split_once(':') {
                    Some((u, p)) => (u, Some(p)),
                    None => (info, None),
                };
                if user.is_empty() {
                    return Err(bad("a password needs a user name (user:pass@host)"));
                }
                let decode = |s: &str| percent_decode_str(s).decode_utf8().map(|c| c.into_owned());
                let user = decode(user).map_err(|_| bad("the user name is not valid UTF-8 once decoded"))?;
                let pass = pass.map(decode).transpose().map_err(|_| bad("the password is not valid UTF-8 once decoded"))?;
                (Some(user), pass)
            }
        };
        let (host, port_text) = if let Some(v6) = hostport.strip_prefix('[') {
            let (host, after) = v6.split_once(']').ok_or_else(|| bad("an IPv6 host needs its closing bracket: [::1]:1883"))?;
            if host.parse::<std::net::Ipv6Addr>().is_err() {
                return Err(bad("the bracketed host is not an IPv6 address"));
            }
            match after {
                "" => (host, None),
                _ => (host, Some(after.strip_prefix(':').ok_or_else(|| bad("expected :PORT after the IPv6 host"))?)),
            }
        } else {
            if hostport.matches(':').count() > 1 {
                return Err(bad("an IPv6 host goes in brackets: mqtt://[::1]:1883"));
            }
            match hostport.split_once(':') {
                Some((h, p)) => (h, Some(p)),
                None => (hostport, None),
            }
        };
        if host.is_empty() {
            return Err(bad("no host"));
        }
        let port = match port_text {
            None => scheme.default_port(),
            Some(p) => match p.parse::<u16>() {
                Ok(0) | Err(_) => return Err(bad(&format!("the port \"{p}\" is not a number from 1 to 65535"))),
                Ok(port) => port,
            },
        };
        let mut ca = None;
        for pair in query.into_iter().flat_map(|q| q.split('&')).filter(|p| !p.is_empty()) {
            match pair.split_once('=') {
                Some(("ca", path)) if !path.is_empty() => {
                    let path = percent_decode_str(path).decode_utf8().map_err(|_| bad("the ca path is not valid UTF-8"))?;
                    ca = Some(PathBuf::from(path.into_owned()));
                }
                _ => return Err(bad(&format!("unknown query \"{pair}\" (only ?ca=PATH)"))),
            }
        }
        if ca.is_some() && scheme == Scheme::Mqtt {
            return Err(bad("?ca= needs TLS: use mqtts://"));
        }
        Ok(BrokerUrl { scheme, host: host.to_string(), port, username, password, ca })
    }

    /// `host:port` (IPv6 in brackets), for messages.
    pub fn authority(&self) -> String {
        if self.host.contains(':') {
            format!("[{}]:{}", self.host, self.port)
        } else {
            format!("{}:{}", self.host, self.port)
        }
    }
}

impl std::str::FromStr for BrokerUrl {
    type Err = Error;

    fn from_str(s: &str) -> Result<BrokerUrl> {
        BrokerUrl::parse(s)
    }
}

/// The URL without its password, for error messages.
fn redact(text: &str) -> String {
    let Some((head, tail)) = text.split_once("://") else { return text.to_string() };
    match tail.rsplit_once('@') {
        Some((info, host)) => match info.split_once(':') {
            Some((user, _)) => format!("{head}://{user}:***@{host}"),
            None => text.to_string(),
        },
        None => text.to_string(),
    }
}

impl fmt::Display for BrokerUrl {
    /// The URL with the password as `***`.
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let scheme = match self.scheme {
            Scheme::Mqtt => "mqtt",
            Scheme::Mqtts => "mqtts",
        };
        write!(f, "{scheme}://")?;
        if let Some(user) = &self.username {
            write!(f, "{user}{}@", if self.password.is_some() { ":***" } else { "" })?;
        }
        write!(f, "{}", self.authority())?;
        if let Some(ca) = &self.ca {
            write!(f, "?ca={}", ca.display())?;
        }
        Ok(())
    }
}

impl fmt::Debug for BrokerUrl {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "BrokerUrl({self})")
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn url(s: &str) -> BrokerUrl {
        BrokerUrl::parse(s).unwrap()
    }

    fn reason(s: &str) -> String {
        match BrokerUrl::parse(s) {
            Err(Error::BadUrl { reason, .. }) => reason,
            other => panic!("{s}: {other:?}"),
        }
    }

    #[test]
    fn default_ports_and_explicit_ones() {
        assert_eq!((url("mqtt://broker.local").port, url("mqtts://broker.local").port), (1883, 8883));
        let u = url("mqtt://127.0.0.1:18830/");
        assert_eq!((u.scheme, u.host.as_str(), u.port, u.username, u.password), (Scheme::Mqtt, "127.0.0.1", 18830, None, None));
    }

    #[test]
    fn credentials_are_decoded_and_never_printed() {
        let u = url("mqtts://scanner%2D1:p%40ss:w@host:8884?ca=/etc/ca%20files/ca.pem");
        assert_eq!((u.username.as_deref(), u.password.as_deref()), (Some("scanner-1"), Some("p@ss:w")));
        assert_eq!(u.ca, Some(PathBuf::from("/etc/ca files/ca.pem")));
        assert_eq!(u.port, 8884);
        let shown = format!("{u} {u:?}");
        assert!(!shown.contains("p@ss") && shown.contains("scanner-1:***@host:8884"), "{shown}");
        assert_eq!(url("mqtt://user@h").username.as_deref(), Some("user"));
        let e = BrokerUrl::parse("mqtt://u:secret@h:99999").unwrap_err().to_string();
        assert!(!e.contains("secret") && e.contains("99999"), "{e}");
    }

    #[test]
    fn ipv6_hosts() {
        let u = url("mqtt://[::1]:1884");
        assert_eq!((u.host.as_str(), u.port, u.authority()), ("::1", 1884, "[::1]:1884".to_string()));
        assert_eq!(url("mqtts://u:p@[fe80::1]").port, 8883);
        assert!(reason("mqtt://::1:1883").contains("brackets"));
        assert!(reason("mqtt://[::1:1883").contains("closing bracket"));
        assert!(reason("mqtt://[nothost]:1").contains("IPv6"));
        assert!(reason("mqtt://[::1]1883").contains(":PORT"));
    }

    #[test]
    fn clear_errors() {
        assert!(reason("tcp://h:1883").contains("mqtt://"));
        assert!(reason("h:1883").contains("scheme"));
        assert!(reason("mqtt://").contains("no host"));
        assert!(reason("mqtt://:1883").contains("no host"));
        assert!(reason("mqtt://h:0").contains("1 to 65535"));
        assert!(reason("mqtt://h:x").contains("\"x\""));
        assert!(reason("mqtt://h:1883/topic").contains("no path"));
        assert!(reason("mqtt://:p@h").contains("user name"));
        assert!(reason("mqtt://h?ca=/x.pem").contains("mqtts"));
        assert!(reason("mqtts://h?cert=/x.pem").contains("unknown query"));
        assert_eq!("mqtt://h".parse::<BrokerUrl>().unwrap().host, "h");
    }
}
