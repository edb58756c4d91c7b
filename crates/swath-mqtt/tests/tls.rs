//! TLS toward a broker: a rustls (ring) terminating proxy with a test certificate in front of the
//! embedded broker. The link must connect and round-trip with the right CA, and refuse a server
//! whose certificate another CA signed.
#![allow(clippy::unwrap_used)] // test set-up outside #[test] functions

mod common;

use common::{broker, next_message, wait_for};
use rustls::pki_types::pem::PemObject;
use rustls::pki_types::{CertificateDer, PrivateKeyDer};
use std::net::SocketAddr;
use std::path::PathBuf;
use std::sync::Arc;
use std::time::Duration;
use swath_mqtt::{BrokerUrl, Link, LinkConfig, LinkEvent, QoS};

fn data(name: &str) -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("tests/data").join(name)
}

/// A TLS server on a free port that forwards the plain bytes to `upstream`.
fn tls_proxy(upstream: SocketAddr) -> SocketAddr {
    let certs: Vec<_> = CertificateDer::pem_file_iter(data("server.pem")).unwrap().collect::<Result<_, _>>().unwrap();
    let key = PrivateKeyDer::from_pem_file(data("server.key")).unwrap();
    #[allow(deprecated)]
    let provider = Arc::new(rustls::crypto::ring::default_provider());
    let config = rustls::ServerConfig::builder_with_provider(provider)
        .with_safe_default_protocol_versions()
        .unwrap()
        .with_no_client_auth()
        .with_single_cert(certs, key)
        .unwrap();
    let acceptor = tokio_rustls::TlsAcceptor::from(Arc::new(config));
    let listener = std::net::TcpListener::bind("127.0.0.1:0").unwrap();
    listener.set_nonblocking(true).unwrap();
    let addr = listener.local_addr().unwrap();
    std::thread::spawn(move || {
        let runtime = tokio::runtime::Builder::new_current_thread().enable_all().build().unwrap();
        runtime.block_on(async move {
            let listener = tokio::net::TcpListener::from_std(listener).unwrap();
            while let Ok((tcp, _)) = listener.accept().await {
                let acceptor = acceptor.clone();
                tokio::spawn(async move {
                    let Ok(mut tls) = acceptor.accept(tcp).await else { return };
                    let Ok(mut plain) = tokio::net::TcpStream::connect(upstream).await else { return };
                    let _ = tokio::io::copy_bidirectional(&mut tls, &mut plain).await;
                });
            }
        });
    });
    addr
}

#[test]
fn mqtts_with_the_right_ca_round_trips() {
    let broker = broker();
    let proxy = tls_proxy(broker.addr());
    let url = BrokerUrl::parse(&format!("mqtts://localhost:{}?ca={}", proxy.port(), data("ca.pem").display())).unwrap();
    let (link, events) = Link::connect(LinkConfig::new(url, "tls-client").subscribe("tls/echo", QoS::AtLeastOnce)).unwrap();
    assert!(link.wait_connected(Duration::from_secs(5)), "{:?}", link.stats());
    link.publish("tls/echo", b"over TLS".to_vec(), QoS::AtLeastOnce, false).unwrap();
    let (topic, payload, _) = next_message(&events, Duration::from_secs(5)).expect("the echo");
    assert_eq!((topic.as_str(), payload.as_slice()), ("tls/echo", &b"over TLS"[..]));
}

#[test]
fn mqtts_refuses_a_certificate_of_another_ca() {
    let broker = broker();
    let proxy = tls_proxy(broker.addr());
    let url = BrokerUrl::parse(&format!("mqtts://localhost:{}", proxy.port())).unwrap();
    let config = LinkConfig { tls_ca: Some(data("other-ca.pem")), ..LinkConfig::new(url, "tls-wrong-ca") };
    let (link, events) = Link::connect(config).unwrap();
    let (event, _) = wait_for(&events, Duration::from_secs(5), |e| matches!(e, LinkEvent::Disconnected { .. })).expect("a refusal");
    let LinkEvent::Disconnected { reason } = event else { unreachable!() };
    assert!(reason.to_lowercase().contains("certificate"), "{reason}");
    assert!(!link.wait_connected(Duration::from_millis(500)));
    // An untrusted certificate is a refusal for good: the start wait ends at once.
    let ready = link.wait_ready(Duration::from_secs(5));
    assert!(matches!(&ready, swath_mqtt::Ready::Refused(why) if why.to_lowercase().contains("certificate")), "{ready:?}");
}
