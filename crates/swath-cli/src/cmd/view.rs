//! `swath view FILE… [--port P] [--bind ADDR] [--open]`: the files in a browser. Glue only:
//! each file becomes a [`swath_view::Item`] (clouds get a level-of-detail octree cached beside
//! them), then the page is served until Ctrl-C. Prints the URL on the first line of stdout
//! (with `--json`: `{"url", "items"}` on one line).

use std::net::{IpAddr, SocketAddr};
use std::path::PathBuf;

use anyhow::{Context, Result};
use swath_view::scene::LoadOptions;

use crate::output::emit;

/// Arguments of `swath view`.
#[derive(Debug, clap::Args)]
#[command(after_help = "Shows clouds (.ply .pcd .xyz .txt .csv .xml), meshes (.stl .obj, .ply with faces) and the JSON of \
`swath seams --json` (polylines), `swath obstacles --json` (boxes) and PLAN.json (arrows). A cloud's level of detail is \
built once and cached beside it in FILE.swathlod/ (rebuilt when the file changes). GET /api/scene lists what is shown. \
The page and its controls: crates/swath-view/web/README.md.")]
pub struct Args {
    /// Files to show.
    #[arg(required = true)]
    files: Vec<PathBuf>,
    /// Port (0: any free port; the URL printed says which).
    #[arg(long, default_value_t = 8765)]
    port: u16,
    /// Address to listen on: localhost unless told otherwise.
    #[arg(long, default_value = "127.0.0.1")]
    bind: IpAddr,
    /// Open the page in the desktop's browser (xdg-open).
    #[arg(long)]
    open: bool,
    /// Neither read nor write the level-of-detail cache beside clouds.
    #[arg(long)]
    no_cache: bool,
}

/// Runs `swath view`.
pub fn run(args: &Args, json: bool) -> Result<()> {
    let options = LoadOptions { cache: !args.no_cache };
    let mut items = Vec::new();
    for path in &args.files {
        let item = swath_view::load_item(path, options, &mut |note| eprintln!("{note}"))
            .with_context(|| format!("swath view cannot show {}", path.display()))?;
        items.push(item);
    }
    let summaries: Vec<_> = items.iter().map(|i| i.summary.clone()).collect();
    let server = swath_view::serve(items, SocketAddr::new(args.bind, args.port))?;
    let addr = server.addr()?;
    let host = if addr.ip().is_unspecified() { "127.0.0.1".to_string() } else { addr.ip().to_string() };
    let url = format!("http://{host}:{}/", addr.port());
    if json {
        emit(&format!("{}\n", serde_json::json!({ "url": url, "items": summaries })));
    } else {
        emit(&format!("{url}\n"));
        for s in &summaries {
            eprintln!("  {} ({:?}, {} {})", s.name, s.kind, s.count, count_word(s.kind));
        }
        eprintln!("serving; Ctrl-C stops");
    }
    if args.open {
        if let Err(e) = std::process::Command::new("xdg-open").arg(&url).spawn() {
            eprintln!("could not open a browser ({e}); open {url} yourself");
        }
    }
    server.run()?;
    Ok(())
}

fn count_word(kind: swath_view::Kind) -> &'static str {
    match kind {
        swath_view::Kind::Cloud => "points",
        swath_view::Kind::Mesh => "vertices",
        swath_view::Kind::Seams => "seams",
        swath_view::Kind::Boxes => "boxes",
        swath_view::Kind::Path => "targets",
    }
}
