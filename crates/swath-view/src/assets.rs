//! The page, embedded in the binary: `assets/index.html` and the bundle `assets/view.js` that
//! `web/build.sh` rebuilds from `web/src` (three.js + the viewer), so `cargo build` needs no Node.

/// The page.
pub const INDEX_HTML: &str = include_str!("../assets/index.html");
/// The viewer's JavaScript bundle (three.js included).
pub const VIEW_JS: &str = include_str!("../assets/view.js");
