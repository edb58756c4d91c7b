//! A throw-away certificate authority for TLS tests, made with the `openssl` CLI: a CA
//! certificate and a server certificate (ECDSA P-256, valid two days) for `localhost` and
//! 127.0.0.1, signed by it.

use std::fs;
use std::path::{Path, PathBuf};
use std::process::Command;

use crate::mosquitto::find_program;
use crate::SupportError;

/// The files of a test CA, all in one directory the caller owns.
#[derive(Debug, Clone)]
pub struct TestCa {
    /// The CA certificate (PEM): what a client trusts.
    pub ca_cert: PathBuf,
    /// The server certificate (PEM), SAN `DNS:localhost, IP:127.0.0.1`.
    pub server_cert: PathBuf,
    /// The server's private key (PEM, unencrypted).
    pub server_key: PathBuf,
}

impl TestCa {
    /// Generates the CA and the server certificate into `dir` (which must exist).
    ///
    /// # Errors
    /// `openssl` missing (with the apt command) or failing (with its output).
    pub fn generate(dir: &Path) -> Result<TestCa, SupportError> {
        let openssl = find_program("openssl", &["/usr/bin/openssl"]).ok_or_else(|| {
            SupportError::new(
                "the openssl CLI is not installed: the TLS tests make their certificates with it (apt-get install -y openssl)",
            )
        })?;
        let ca = TestCa { ca_cert: dir.join("ca.crt"), server_cert: dir.join("server.crt"), server_key: dir.join("server.key") };
        let ca_key = dir.join("ca.key");
        let csr = dir.join("server.csr");
        let ext = dir.join("server.ext");
        fs::write(
            &ext,
            "basicConstraints=critical,CA:FALSE\nkeyUsage=critical,digitalSignature\n\
             extendedKeyUsage=serverAuth\nsubjectAltName=DNS:localhost,IP:127.0.0.1\n",
        )
        .map_err(|e| SupportError::new(format!("cannot write {}: {e}", ext.display())))?;
        let ec = ["-newkey", "ec", "-pkeyopt", "ec_paramgen_curve:prime256v1", "-nodes"];
        run(
            &openssl,
            &[
                &["req", "-x509"][..],
                &ec,
                &[
                    "-days",
                    "2",
                    "-subj",
                    "/CN=Swath test CA",
                    "-addext",
                    "basicConstraints=critical,CA:TRUE",
                    "-addext",
                    "keyUsage=critical,keyCertSign,cRLSign",
                ],
            ]
            .concat(),
            &[("-keyout", &ca_key), ("-out", &ca.ca_cert)],
        )?;
        run(&openssl, &[&["req"][..], &ec, &["-subj", "/CN=localhost"]].concat(), &[("-keyout", &ca.server_key), ("-out", &csr)])?;
        run(
            &openssl,
            &["x509", "-req", "-days", "2", "-set_serial", "2"],
            &[("-in", &csr), ("-CA", &ca.ca_cert), ("-CAkey", &ca_key), ("-extfile", &ext), ("-out", &ca.server_cert)],
        )?;
        Ok(ca)
    }
}

/// Runs `openssl ARGS (FLAG PATH)…`, failing with its stderr.
fn run(openssl: &Path, args: &[&str], paths: &[(&str, &Path)]) -> Result<(), SupportError> {
    let mut cmd = Command::new(openssl);
    cmd.args(args);
    for (flag, path) in paths {
        cmd.arg(flag).arg(path);
    }
    let out = cmd.output().map_err(|e| SupportError::new(format!("cannot run {}: {e}", openssl.display())))?;
    if out.status.success() {
        Ok(())
    } else {
        Err(SupportError::new(format!("openssl {} failed: {}", args.join(" "), String::from_utf8_lossy(&out.stderr))))
    }
}
