//! The HTTP side of `swath view` (axum on a tokio runtime):
//!
//! | route | answer |
//! | --- | --- |
//! | `GET /` | the page |
//! | `GET /view.js` | the viewer bundle |
//! | `GET /api/scene` | `{"items": [ItemSummary…]}` ([`crate::scene::ItemSummary`]) |
//! | `GET /api/items/{i}/lod` | a cloud's [`crate::lod::LodMeta`] (JSON) |
//! | `GET /api/items/{i}/nodes/{k}` | chunk `k` of a cloud's octree (binary, [`crate::lod`]) |
//! | `GET /api/items/{i}/mesh` | a mesh ([`crate::mesh_blob`], binary) |
//! | `GET /api/items/{i}/overlay` | seams, boxes or path ([`crate::overlays`], JSON) |

use std::net::SocketAddr;
use std::sync::Arc;

use axum::extract::{Path, State};
use axum::http::{header, StatusCode};
use axum::response::{IntoResponse, Response};
use axum::routing::get;
use axum::{Json, Router};
use serde_json::json;

use crate::error::{Error, Result};
use crate::scene::{Item, Payload};

type Items = Arc<Vec<Item>>;

/// A bound server, not yet answering: [`Server::addr`] says where, [`Server::run`] serves.
pub struct Server {
    listener: std::net::TcpListener,
    items: Items,
}

/// Binds `addr` (port 0: any free port) for `items`.
///
/// # Errors
/// The address cannot be bound (taken, not local, no permission).
pub fn serve(items: Vec<Item>, addr: SocketAddr) -> Result<Server> {
    let listener = std::net::TcpListener::bind(addr).map_err(|source| Error::Serve { addr: addr.to_string(), source })?;
    Ok(Server { listener, items: Arc::new(items) })
}

impl Server {
    /// The address bound.
    ///
    /// # Errors
    /// The socket's address cannot be read.
    pub fn addr(&self) -> Result<SocketAddr> {
        self.listener.local_addr().map_err(|source| Error::Serve { addr: "the bound socket".into(), source })
    }

    /// Serves until the process is stopped.
    ///
    /// # Errors
    /// The runtime cannot start or the listener fails.
    pub fn run(self) -> Result<()> {
        let addr = self.addr()?.to_string();
        let err = |source| Error::Serve { addr: addr.clone(), source };
        self.listener.set_nonblocking(true).map_err(err)?;
        let runtime = tokio::runtime::Builder::new_multi_thread().worker_threads(2).enable_all().build().map_err(err)?;
        runtime.block_on(async {
            let listener = tokio::net::TcpListener::from_std(self.listener).map_err(err)?;
            axum::serve(listener, router(self.items)).await.map_err(err)
        })
    }
}

fn router(items: Items) -> Router {
    Router::new()
        .route("/", get(|| async { ([(header::CONTENT_TYPE, "text/html; charset=utf-8")], crate::assets::INDEX_HTML) }))
        .route("/view.js", get(|| async { ([(header::CONTENT_TYPE, "text/javascript; charset=utf-8")], crate::assets::VIEW_JS) }))
        .route("/api/scene", get(scene))
        .route("/api/items/:i/lod", get(lod))
        .route("/api/items/:i/nodes/:k", get(node))
        .route("/api/items/:i/mesh", get(mesh))
        .route("/api/items/:i/overlay", get(overlay))
        .with_state(items)
}

fn not_found(what: &str) -> Response {
    (StatusCode::NOT_FOUND, what.to_string()).into_response()
}

fn binary(bytes: Vec<u8>) -> Response {
    ([(header::CONTENT_TYPE, "application/octet-stream")], bytes).into_response()
}

async fn scene(State(items): State<Items>) -> Response {
    let list: Vec<_> = items.iter().map(|i| &i.summary).collect();
    Json(json!({ "items": list })).into_response()
}

async fn lod(State(items): State<Items>, Path(i): Path<usize>) -> Response {
    match items.get(i).map(|i| &i.payload) {
        Some(Payload::Cloud(lod)) => Json(&lod.meta).into_response(),
        _ => not_found("no cloud with that index"),
    }
}

async fn node(State(items): State<Items>, Path((i, k)): Path<(usize, usize)>) -> Response {
    let Some(Payload::Cloud(lod)) = items.get(i).map(|i| &i.payload) else { return not_found("no cloud with that index") };
    match lod.chunk(k) {
        Ok(Some(bytes)) => binary(bytes),
        Ok(None) => not_found("no node with that index"),
        Err(e) => (StatusCode::INTERNAL_SERVER_ERROR, e.to_string()).into_response(),
    }
}

async fn mesh(State(items): State<Items>, Path(i): Path<usize>) -> Response {
    match items.get(i).map(|i| &i.payload) {
        Some(Payload::Mesh(bytes)) => binary(bytes.clone()),
        _ => not_found("no mesh with that index"),
    }
}

async fn overlay(State(items): State<Items>, Path(i): Path<usize>) -> Response {
    match items.get(i).map(|i| &i.payload) {
        Some(Payload::Overlay(value)) => Json(value).into_response(),
        _ => not_found("no overlay with that index"),
    }
}
