//! Conversions between every pair of formats: what the target can hold survives bit for bit
//! (columns, grid, triangles, trajectory, metadata, viewpoint); what it cannot hold is refused
//! by name, and dropped only on request. The expected losses are written out here from the
//! format descriptions, not taken from swath-io's own table.

mod common;

use common::{assert_same_cloud, corners, full_cloud, tetrahedron};
use swath_cloud::PointCloud;
use swath_geom::{Iso3, UnitQuat, Vector3};
use swath_io::{Format, Loaded, WriteOptions};

const ALL: [Format; 6] = [Format::Ply, Format::Pcd, Format::Xyz, Format::Stl, Format::Obj, Format::Model];

fn extension(f: Format) -> &'static str {
    match f {
        Format::Ply => "ply",
        Format::Pcd => "pcd",
        Format::Xyz => "xyz",
        Format::Stl => "stl",
        Format::Obj => "obj",
        _ => "xml",
    }
}

/// Every column, organised 2 × 2, on the tetrahedron's four corners (mm).
fn rich_cloud() -> PointCloud {
    PointCloud { positions: tetrahedron().vertices, ..full_cloud(2, 2, 21) }
}

fn loaded(cloud: PointCloud, triangles: bool, format: Format) -> Loaded {
    let mesh = triangles.then(|| swath_mesh::TriMesh {
        vertices: cloud.positions.clone(),
        triangles: tetrahedron().triangles,
        vertex_normals: cloud.normals.clone(),
    });
    Loaded { cloud, mesh, format, detail: String::new(), metadata: Vec::new(), trajectory: Vec::new(), viewpoint: None }
}

/// What a source holds in its own format, as each format's description allows.
fn sources() -> Vec<Loaded> {
    let rich = rich_cloud();
    let mut model = loaded(rich.clone(), true, Format::Model);
    model.metadata = vec![("scanner".into(), "LJ-X8400".into())];
    model.trajectory = vec![(5, Iso3::from_parts(Vector3::new(1.0, 2.0, 3.0).into(), UnitQuat::from_euler_angles(0.1, 0.2, 0.3)))];
    let mut pcd = loaded(rich.clone(), false, Format::Pcd);
    pcd.viewpoint = Some(Iso3::from_parts(Vector3::new(0.0, 0.0, 380.0).into(), UnitQuat::from_euler_angles(0.0, 0.5, 0.0)));
    let normals_only = PointCloud { normals: rich.normals.clone(), ..PointCloud::from_positions(rich.positions.clone()) };
    vec![
        loaded(rich.clone(), false, Format::Ply),
        loaded(rich.clone(), true, Format::Ply),
        pcd,
        loaded(rich.clone(), false, Format::Xyz),
        model,
        loaded(normals_only, true, Format::Obj),
        loaded(PointCloud::from_positions(rich.positions.clone()), true, Format::Stl),
    ]
}

/// The losses, phrased as swath-io phrases them, of writing `source` as `target`, from the
/// format descriptions: OBJ keeps positions, normals and faces; STL triangles only; PCD and
/// XYZ every column and the grid but no faces; PLY adds faces; the model file holds everything
/// but a viewpoint, which only PCD holds.
fn expected_losses(source: &Loaded, target: Format) -> Vec<String> {
    let mut lost = Vec::new();
    for name in source.cloud.attribute_names() {
        let kept = match target {
            Format::Obj => name == "normal",
            Format::Stl => false,
            _ => true,
        };
        if !kept {
            lost.push(format!("attribute '{name}'"));
        }
    }
    if let Some(g) = source.cloud.grid.filter(|_| matches!(target, Format::Obj | Format::Stl)) {
        lost.push(format!("the organised grid ({} rows × {} cols)", g.rows, g.cols));
    }
    if source.mesh.is_some() && matches!(target, Format::Pcd | Format::Xyz) {
        lost.push("4 triangles".into());
    }
    if target != Format::Model && !source.trajectory.is_empty() {
        lost.push("the trajectory (1 poses)".into());
        lost.push("the metadata (1 entries)".into());
    }
    if target != Format::Pcd && source.viewpoint.is_some() {
        lost.push("the viewpoint".into());
    }
    lost
}

/// Asserts `back` (read from the target file) holds exactly what `want` holds.
fn assert_same(want: &Loaded, back: &Loaded, what: &str) {
    match (&want.mesh, &back.mesh) {
        (Some(a), Some(b)) => assert_eq!(corners(a), corners(b), "{what}: triangles"),
        (None, None) => {}
        (a, b) => panic!("{what}: mesh {} vs {}", a.is_some(), b.is_some()),
    }
    if back.format == Format::Stl {
        // STL numbers vertices as first met; the tetrahedron's are all used, in this order.
        assert_eq!(back.cloud.len(), want.cloud.len(), "{what}: vertex count");
        assert!(back.cloud.attribute_names().is_empty() && back.cloud.grid.is_none(), "{what}");
    } else {
        assert_same_cloud(&want.cloud, &back.cloud);
    }
    assert_eq!(want.metadata, back.metadata, "{what}: metadata");
    assert_eq!(want.trajectory.len(), back.trajectory.len(), "{what}: trajectory length");
    for ((ta, a), (tb, b)) in want.trajectory.iter().zip(&back.trajectory) {
        assert_eq!(ta, tb, "{what}: stamp ns");
        approx::assert_relative_eq!(a.to_homogeneous(), b.to_homogeneous(), epsilon = 1e-12);
        // mm / unitless
    }
    assert_eq!(want.viewpoint.is_some(), back.viewpoint.is_some(), "{what}: viewpoint");
    if let (Some(a), Some(b)) = (want.viewpoint, back.viewpoint) {
        approx::assert_relative_eq!(a.to_homogeneous(), b.to_homogeneous(), epsilon = 1e-12);
        // mm / unitless
    }
}

#[test]
fn every_format_pair_keeps_what_the_target_holds_and_names_what_it_cannot() {
    let dir = tempfile::tempdir().unwrap();
    let mut lossless = 0;
    for (k, source) in sources().into_iter().enumerate() {
        let src_path = dir.path().join(format!("s{k}.{}", extension(source.format)));
        swath_io::write_loaded_file(&src_path, &source, &WriteOptions::default()).unwrap();
        let read = swath_io::read_any_file(&src_path).unwrap();
        assert_same(&source, &read, &format!("source {k} {:?}", source.format));
        for target in ALL {
            let what = format!("source {k} {:?} → {target:?}", source.format);
            let path = dir.path().join(format!("t{k}.{}", extension(target)));
            if target == Format::Stl && read.mesh.is_none() {
                let r = swath_io::write_loaded_file(&path, &read, &WriteOptions::default());
                assert!(matches!(r, Err(swath_io::Error::Unsupported { .. })), "{what}: {r:?}");
                continue;
            }
            let want_lost = expected_losses(&read, target);
            let got_lost: Vec<String> = read.losses(target).iter().map(ToString::to_string).collect();
            assert_eq!(got_lost, want_lost, "{what}");
            let mut kept = read.clone();
            if want_lost.is_empty() {
                lossless += 1;
            } else {
                let r = swath_io::write_loaded_file(&path, &read, &WriteOptions::default());
                assert!(
                    matches!(&r, Err(swath_io::Error::WouldLose { lost, .. }) if *lost == swath_io::describe_losses(&read.losses(target))),
                    "{what}: {r:?}"
                );
                assert!(!path.exists(), "{what}: nothing written");
                let dropped: Vec<String> = kept.drop_unheld(target).iter().map(ToString::to_string).collect();
                assert_eq!(dropped, want_lost, "{what}: dropped");
                assert!(kept.losses(target).is_empty(), "{what}: nothing left to lose");
            }
            swath_io::write_loaded_file(&path, &kept, &WriteOptions::default()).unwrap_or_else(|e| panic!("{what}: {e}"));
            let back = swath_io::read_any_file(&path).unwrap();
            assert_same(&kept, &back, &what);
        }
    }
    // Counted from the table above (4 + 2 + 1 + 4 + 1 + 3 + 4), so a loosened table cannot
    // pass unnoticed.
    assert_eq!(lossless, 19);
}

#[test]
fn stl_and_xml_of_a_mesh_keep_its_triangles() {
    // `swath convert scene.stl scene.xml` must keep the triangles.
    let dir = tempfile::tempdir().unwrap();
    let stl = dir.path().join("scene.stl");
    swath_io::write_mesh_file(&stl, &tetrahedron(), &WriteOptions::default()).unwrap();
    let read = swath_io::read_any_file(&stl).unwrap();
    assert!(read.losses(Format::Model).is_empty());
    let xml = dir.path().join("scene.xml");
    swath_io::write_loaded_file(&xml, &read, &WriteOptions::default()).unwrap();
    let back = swath_io::read_mesh_file(&xml).unwrap();
    assert_eq!(back.triangles.len(), 4);
    assert_eq!(corners(&back), corners(&tetrahedron()));
}

#[test]
fn missing_file_error_names_the_file_once_and_keeps_the_os_error_as_its_source() {
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("missing.ply");
    let e = swath_io::read_any_file(&path).unwrap_err();
    assert_eq!(e.to_string(), format!("cannot open {}", path.display()));
    let source = std::error::Error::source(&e).expect("the OS error is the source");
    assert_eq!(source.downcast_ref::<std::io::Error>().map(std::io::Error::kind), Some(std::io::ErrorKind::NotFound));
}
