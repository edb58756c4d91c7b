//! Joining the broker: a [`Link`] with the device's subscriptions and credentials, and a clear
//! error naming the URL when the broker cannot be reached at start.

use std::sync::mpsc::Receiver;
use std::time::Duration;

use swath_mqtt::{BrokerUrl, Link, LinkConfig, LinkEvent, QoS, Ready};

use super::{Credentials, ProcessError};

/// How long a process waits for the broker at start before it gives up.
pub const START_WAIT: Duration = Duration::from_secs(5);

/// Connects to `url` as `client_id` with `subscriptions`, waiting up to [`START_WAIT`]; a
/// broker that refuses the login (or a certificate not trusted) fails at once.
pub fn join(
    url: &str,
    client_id: &str,
    subscriptions: &[(String, QoS)],
    credentials: &Credentials,
) -> Result<(Link, Receiver<LinkEvent>), ProcessError> {
    let broker_error = |reason: String| ProcessError::Broker { url: url.to_string(), reason };
    let parsed = BrokerUrl::parse(url).map_err(|e| broker_error(e.to_string()))?;
    let mut config = LinkConfig::new(parsed, client_id);
    config.subscriptions = subscriptions.to_vec();
    if credentials.username.is_some() {
        config.username = credentials.username.clone();
    }
    if credentials.password.is_some() {
        config.password = credentials.password.clone();
    }
    if credentials.ca.is_some() {
        config.tls_ca = credentials.ca.clone();
    }
    let (link, events) = Link::connect(config).map_err(|e| broker_error(e.to_string()))?;
    match link.wait_ready(START_WAIT) {
        Ready::Connected => Ok((link, events)),
        Ready::Refused(why) => Err(broker_error(why)),
        Ready::TimedOut => {
            let why = link.stats().last_error.unwrap_or_else(|| "no answer".to_string());
            Err(broker_error(format!("not connected after {} s: {why}", START_WAIT.as_secs())))
        }
    }
}
