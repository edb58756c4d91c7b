//! Every format written then read back: all columns bit-exact, grids and meshes preserved;
//! plus hand-written inputs whose expected content is worked out by hand.

mod common;

use common::{assert_same_cloud, corners, full_cloud, tetrahedron};
use swath_cloud::{Grid, PointCloud, Scalar};
use swath_geom::{Iso3, UnitQuat, Vector3};
use swath_io::model::{self, Model};
use swath_io::pcd::{self, PcdEncoding};
use swath_io::ply::{self, PlyEncoding};
use swath_io::{obj, stl, xyz, Format, WriteOptions};
use swath_mesh::TriMesh;

#[test]
fn ply_every_encoding_round_trips_every_column_and_the_grid() {
    let cloud = full_cloud(6, 9, 1);
    for enc in [PlyEncoding::Ascii, PlyEncoding::BinaryLittleEndian, PlyEncoding::BinaryBigEndian] {
        let bytes = ply::ply_bytes(&cloud, None, enc).unwrap();
        let back = ply::read_ply(&bytes, "t.ply").unwrap();
        assert_eq!(back.encoding, enc);
        assert!(back.triangles.is_none());
        assert_same_cloud(&cloud, &back.cloud);
    }
}

#[test]
fn ply_binary_body_is_exactly_the_records_worked_out_by_hand() {
    // 2 points, xyz + intensity: header then 2 × (3·4 + 2) bytes, little-endian.
    let mut c = PointCloud::from_positions(vec![[1.0, 2.0, 3.0], [-0.5, 0.25, 1e-3]]);
    c.intensity = Some(vec![7, 65535]);
    let bytes = ply::ply_bytes(&c, None, PlyEncoding::BinaryLittleEndian).unwrap();
    let end = bytes.windows(11).position(|w| w == b"end_header\n").unwrap() + 11;
    let header = std::str::from_utf8(&bytes[..end]).unwrap();
    assert!(header.contains("element vertex 2\nproperty float x\nproperty float y\nproperty float z\nproperty ushort intensity\n"));
    let mut want = Vec::new();
    for (p, i) in [([1.0f32, 2.0, 3.0], 7u16), ([-0.5, 0.25, 1e-3], 65535)] {
        p.iter().for_each(|v| want.extend_from_slice(&v.to_le_bytes()));
        want.extend_from_slice(&i.to_le_bytes());
    }
    assert_eq!(&bytes[end..], &want[..]);
}

#[test]
fn ply_big_endian_file_built_by_hand_reads_correctly() {
    let mut f = b"ply\nformat binary_big_endian 1.0\nelement vertex 2\nproperty double x\nproperty float y\nproperty float z\nproperty short intensity\nproperty uchar flag\nend_header\n".to_vec();
    for (x, y, z, i, flag) in [(1.5f64, -2.0f32, 3.25f32, 300i16, 9u8), (-1e-3, 0.0, 1e6, 0, 255)] {
        f.extend_from_slice(&x.to_be_bytes());
        f.extend_from_slice(&y.to_be_bytes());
        f.extend_from_slice(&z.to_be_bytes());
        f.extend_from_slice(&i.to_be_bytes());
        f.push(flag);
    }
    let d = ply::read_ply(&f, "be.ply").unwrap();
    assert_eq!(d.cloud.positions, vec![[1.5, -2.0, 3.25], [-1e-3f64 as f32, 0.0, 1e6]]);
    assert_eq!(d.cloud.intensity, Some(vec![300, 0]));
    assert_eq!(d.cloud.scalars, vec![Scalar { name: "flag".into(), values: vec![9.0, 255.0] }]);
    assert_eq!(d.detail(), "binary_big_endian 1.0");
}

#[test]
fn ply_ascii_from_another_tool_maps_types_and_triangulates_polygons() {
    let text = "ply\r\nformat ascii 1.0\r\ncomment made by hand\r\nobj_info organized 2 2\r\nelement vertex 4\r\n\
        property double x\r\nproperty double y\r\nproperty double z\r\nproperty float intensity\r\nproperty uint row\r\nproperty int col\r\n\
        element face 1\r\nproperty uchar red\r\nproperty list ushort uint vertex_index\r\nend_header\r\n\
        0 0 0 0.5 0 0\r\n1 0 0 0.25 0 1\r\n1 1 0 1 1 1\r\n0 1 0 2 1 0\r\n200 4 0 1 2 3\r\n";
    let d = ply::read_ply(text.as_bytes(), "a.ply").unwrap();
    let c = &d.cloud;
    assert_eq!(c.positions, vec![[0.0, 0.0, 0.0], [1.0, 0.0, 0.0], [1.0, 1.0, 0.0], [0.0, 1.0, 0.0]]);
    // A float intensity cannot become the u16 column without loss: it stays a scalar.
    assert_eq!(c.intensity, None);
    assert_eq!(c.scalars, vec![Scalar { name: "intensity".into(), values: vec![0.5, 0.25, 1.0, 2.0] }]);
    assert_eq!(c.row, Some(vec![0, 0, 1, 1]));
    assert_eq!(c.col, Some(vec![0, 1, 1, 0]));
    assert_eq!(c.grid, Some(Grid { rows: 2, cols: 2 }));
    // quad 0 1 2 3 → fan (0 1 2) (0 2 3)
    assert_eq!(d.triangles, Some(vec![[0, 1, 2], [0, 2, 3]]));
    assert_eq!(d.comments[0], "made by hand");
}

#[test]
fn ply_mesh_file_round_trip_keeps_triangles_and_normals() {
    let dir = tempfile::tempdir().unwrap();
    let mut mesh = tetrahedron();
    mesh.vertex_normals = Some(vec![[0.0, 0.0, -1.0], [1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]]);
    for ascii in [false, true] {
        let path = dir.path().join(format!("m{ascii}.ply"));
        swath_io::write_mesh_file(&path, &mesh, &WriteOptions { ascii }).unwrap();
        assert_eq!(swath_io::read_mesh_file(&path).unwrap(), mesh);
    }
}

#[test]
fn ply_streamed_file_read_equals_in_memory_read_across_blocks() {
    // 400 k points × 24 bytes = 9.6 MB: several streaming blocks.
    let n = 400_000;
    let mut cloud = PointCloud::from_positions((0..n).map(|i| [i as f32, -(i as f32) * 0.5, 1.0 / (i as f32 + 1.0)]).collect());
    cloud.normals = Some((0..n).map(|i| [0.0, (i % 3) as f32, 1.0]).collect());
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("big.ply");
    let mut calls = 0;
    swath_io::write_cloud_file_with_progress(&path, &cloud, &WriteOptions::default(), &mut |_, _| calls += 1).unwrap();
    assert!(calls > 0 && calls <= 400, "{calls} progress calls");
    let mut reports = Vec::new();
    let loaded = swath_io::read_any_file_with_progress(&path, &mut |d, t| reports.push((d, t))).unwrap();
    let total = std::fs::metadata(&path).unwrap().len();
    assert!(reports.len() <= 400, "{} progress calls", reports.len());
    assert_eq!(reports.last(), Some(&(total, total)));
    assert!(reports.windows(2).all(|w| w[0].0 <= w[1].0), "progress never goes back");
    assert_eq!(loaded.detail, "binary_little_endian 1.0");
    assert_same_cloud(&cloud, &loaded.cloud);
    let in_memory = ply::read_ply(&std::fs::read(&path).unwrap(), "big.ply").unwrap();
    assert_same_cloud(&in_memory.cloud, &loaded.cloud);
}

#[test]
fn pcd_ascii_and_binary_round_trip_every_column_grid_and_viewpoint() {
    let cloud = full_cloud(5, 4, 2);
    let viewpoint = Iso3::from_parts(Vector3::new(1.0, -2.0, 300.5).into(), UnitQuat::from_euler_angles(0.1, -0.2, 0.3));
    for ascii in [true, false] {
        let bytes = pcd::pcd_bytes(&cloud, &viewpoint, ascii).unwrap();
        let back = pcd::read_pcd(&bytes, "t.pcd").unwrap();
        assert_eq!(back.encoding, if ascii { PcdEncoding::Ascii } else { PcdEncoding::Binary });
        assert_same_cloud(&cloud, &back.cloud);
        approx::assert_relative_eq!(back.viewpoint.to_homogeneous(), viewpoint.to_homogeneous(), epsilon = 1e-12);
        // mm / unitless
    }
}

#[test]
fn pcd_one_row_grid_survives_through_the_swath_comment() {
    let mut cloud = PointCloud::from_positions(vec![[1.0, 2.0, 3.0], [f32::NAN; 3], [4.0, 5.0, 6.0]]);
    cloud.grid = Some(Grid { rows: 1, cols: 3 });
    let back = pcd::read_pcd(&pcd::pcd_bytes(&cloud, &Iso3::identity(), false).unwrap(), "g.pcd").unwrap();
    assert_same_cloud(&cloud, &back.cloud);
}

#[test]
fn pcd_written_by_pcl_style_header_reads_counts_padding_and_organisation() {
    let text =
        "# .PCD v0.7 - Point Cloud Data file format\nVERSION 0.7\nFIELDS x y z normal_x normal_y normal_z curvature hist _ intensity\n\
        SIZE 4 4 4 4 4 4 4 4 1 1\nTYPE F F F F F F F F U U\nCOUNT 1 1 1 1 1 1 1 2 1 1\nWIDTH 2\nHEIGHT 2\n\
        VIEWPOINT 0 0 0 1 0 0 0\nPOINTS 4\nDATA ascii\n\
        1 2 3 0 0 1 0.5 7 8 0 200\nnan nan nan 0 0 1 0 0 0 0 0\n-1 -2 -3 1 0 0 0.25 1 2 0 17\n4 5 6 0 1 0 0 3 4 0 255\n";
    let d = pcd::read_pcd(text.as_bytes(), "pcl.pcd").unwrap();
    let c = &d.cloud;
    assert_eq!(c.grid, Some(Grid { rows: 2, cols: 2 }));
    assert_eq!(c.positions[0], [1.0, 2.0, 3.0]);
    assert!(c.positions[1].iter().all(|v| v.is_nan()));
    assert_eq!(c.normals.as_ref().unwrap()[2], [1.0, 0.0, 0.0]);
    assert_eq!(c.intensity, Some(vec![200, 0, 17, 255]));
    let names: Vec<&str> = c.scalars.iter().map(|s| s.name.as_str()).collect();
    assert_eq!(names, ["curvature", "hist_0", "hist_1"]);
    assert_eq!(c.scalars[2].values, vec![8.0, 0.0, 2.0, 4.0]);
    assert_eq!(d.detail(), "ascii 0.7");
}

#[test]
fn xyz_space_and_comma_round_trip_every_column() {
    let cloud = full_cloud(3, 5, 3);
    for delimiter in [b' ', b','] {
        let bytes = xyz::xyz_bytes(&cloud, delimiter).unwrap();
        let back = xyz::read_xyz(&bytes, "t.xyz").unwrap();
        assert_same_cloud(&cloud, &back);
    }
}

#[test]
fn xyz_without_header_maps_columns_by_count() {
    let three = xyz::read_xyz(b"# comment\n1 2 3\n4\t5\t6\n", "3.xyz").unwrap();
    assert_eq!(three.positions, vec![[1.0, 2.0, 3.0], [4.0, 5.0, 6.0]]);
    assert!(three.normals.is_none() && three.scalars.is_empty());
    let six = xyz::read_xyz(b"1,2,3,0,0,1\n", "6.csv").unwrap();
    assert_eq!(six.normals, Some(vec![[0.0, 0.0, 1.0]]));
    let five = xyz::read_xyz(b"1 2 3 0.5 9\n", "5.txt").unwrap();
    assert_eq!(five.scalars, vec![Scalar { name: "s3".into(), values: vec![0.5] }, Scalar { name: "s4".into(), values: vec![9.0] }]);
}

#[test]
fn xyz_header_names_columns_and_integer_columns_need_whole_numbers() {
    let c = xyz::read_xyz(b"X;Y;Z;Intensity;row;temp\n1;2;3;40;5;0.5\n4;5;6;41;6;-0.5\n", "h.csv").unwrap();
    assert_eq!(c.positions, vec![[1.0, 2.0, 3.0], [4.0, 5.0, 6.0]]);
    assert_eq!(c.intensity, Some(vec![40, 41]));
    assert_eq!(c.row, Some(vec![5, 6]));
    assert_eq!(c.scalars, vec![Scalar { name: "temp".into(), values: vec![0.5, -0.5] }]);
    // a fractional intensity stays a scalar instead of being truncated
    let f = xyz::read_xyz(b"x y z intensity\n0 0 0 0.5\n", "f.xyz").unwrap();
    assert_eq!(f.intensity, None);
    assert_eq!(f.scalars[0].values, vec![0.5]);
}

#[test]
fn stl_binary_and_ascii_round_trip_and_merge_shared_vertices() {
    let mesh = tetrahedron();
    for ascii in [false, true] {
        let bytes = stl::stl_bytes(&mesh, ascii).unwrap();
        if !ascii {
            assert_eq!(bytes.len(), 84 + 50 * 4);
        }
        let back = stl::read_stl(&bytes, "t.stl").unwrap();
        assert_eq!(back.ascii, ascii);
        // 12 corners in the file, 4 distinct vertices after merging (numbered as first met)
        assert_eq!(back.mesh.vertices.len(), 4);
        assert_eq!(corners(&back.mesh), corners(&mesh));
    }
}

#[test]
fn stl_binary_whose_header_starts_with_solid_is_read_as_binary() {
    let mut f = vec![b' '; 80];
    f[..12].copy_from_slice(b"solid part A");
    f.extend_from_slice(&1u32.to_le_bytes());
    for v in [[0.0f32, 0.0, 1.0], [0.0, 0.0, 0.0], [-0.0, 2.0, 0.0], [0.0, 0.0, 0.0]] {
        v.iter().for_each(|x| f.extend_from_slice(&x.to_le_bytes()));
    }
    f.extend_from_slice(&[0, 0]);
    let d = stl::read_stl(&f, "solid.stl").unwrap();
    assert!(!d.ascii);
    // corners 0 and 2 are the same point (origin); -0.0 folds onto +0.0
    assert_eq!(d.mesh.vertices, vec![[0.0, 0.0, 0.0], [-0.0, 2.0, 0.0]]);
    assert_eq!(d.mesh.triangles, vec![[0, 1, 0]]);
}

#[test]
fn obj_mesh_round_trip_and_hand_written_faces() {
    let mut mesh = tetrahedron();
    assert_eq!(obj::read_obj(&obj::obj_mesh_bytes(&mesh).unwrap(), "t.obj").unwrap(), mesh);
    mesh.vertex_normals = Some(vec![[0.0, 0.0, 1.0]; 4]);
    assert_eq!(obj::read_obj(&obj::obj_mesh_bytes(&mesh).unwrap(), "n.obj").unwrap(), mesh);
    let text = "o quad\nv 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nvt 0 0\nvn 0 0 1\ng g1\ns off\nf 1/1/1 2/1/1 3/1/1 -1/1/1\n";
    let m = obj::read_obj(text.as_bytes(), "q.obj").unwrap();
    assert_eq!(m.triangles, vec![[0, 1, 2], [0, 2, 3]]);
    assert_eq!(m.vertex_normals, Some(vec![[0.0, 0.0, 1.0]; 4]));
}

fn full_model() -> Model {
    let mesh = tetrahedron();
    let mut cloud = full_cloud(2, 2, 9);
    cloud.positions = mesh.vertices.clone();
    Model {
        version: "1".into(),
        metadata: vec![("scanner".into(), "LPS <36> & \"friends\"".into()), ("part".into(), "node 7".into())],
        cloud,
        triangles: mesh.triangles.clone(),
        trajectory: vec![
            (1_000_000_000, Iso3::from_parts(Vector3::new(100.0, 0.1, -3.0).into(), UnitQuat::from_euler_angles(0.3, 0.2, 0.1))),
            (-5, Iso3::identity()),
        ],
    }
}

fn assert_same_trajectory(a: &[(i64, Iso3)], b: &[(i64, Iso3)]) {
    assert_eq!(a.len(), b.len(), "trajectory length");
    for ((ta, a), (tb, b)) in a.iter().zip(b) {
        assert_eq!(ta, tb);
        approx::assert_relative_eq!(a.to_homogeneous(), b.to_homogeneous(), epsilon = 1e-15);
        // mm / unitless
    }
}

#[test]
fn model_round_trips_every_block_and_every_attribute() {
    let m = full_model();
    assert_eq!(m.cloud.attribute_names().len(), 9, "every built-in column and two scalars");
    let back = model::read_model(&model::model_bytes(&m).unwrap(), "m.xml").unwrap();
    assert_eq!(back.metadata, m.metadata);
    assert_same_cloud(&m.cloud, &back.cloud);
    assert_eq!(back.triangles, m.triangles);
    assert_same_trajectory(&back.trajectory, &m.trajectory);
}

#[test]
fn model_attribute_buffers_of_the_wrong_length_are_errors_at_their_line() {
    // One vertex, two normals: the Normals block names its line.
    let one: Vec<u8> = [1.0f32, 2.0, 3.0].iter().flat_map(|v| v.to_le_bytes()).collect();
    let two: Vec<u8> = [0.0f32, 0.0, 1.0, 0.0, 1.0, 0.0].iter().flat_map(|v| v.to_le_bytes()).collect();
    let b64 = |b: &[u8]| base64::Engine::encode(&base64::engine::general_purpose::STANDARD, b);
    let xml = format!("<Model>\n<Vertices>{}</Vertices>\n\n<Normals>{}</Normals>\n</Model>", b64(&one), b64(&two));
    assert_eq!(common::location(model::read_model(xml.as_bytes(), "n.xml")), swath_io::Location::Line(4));
    let xml = format!("<Model>\n<Vertices>{}</Vertices>\n<Organised rows='2' cols='1'/>\n</Model>", b64(&one));
    assert_eq!(common::location(model::read_model(xml.as_bytes(), "g.xml")), swath_io::Location::Line(3));
    let xml = format!("<Model>\n<Vertices>{}</Vertices>\n<Scalar>{}</Scalar>\n</Model>", b64(&one), b64(&[0u8; 4]));
    assert_eq!(common::location(model::read_model(xml.as_bytes(), "s.xml")), swath_io::Location::Line(3));
}

#[test]
fn model_hand_written_with_comments_reordered_attributes_and_wrapped_base64() {
    // Two vertices (1,2,3) (4,5,6) as float32 LE, Base64 by hand from the byte values.
    let bytes: Vec<u8> = [1.0f32, 2.0, 3.0, 4.0, 5.0, 6.0].iter().flat_map(|v| v.to_le_bytes()).collect();
    let b64 = base64::Engine::encode(&base64::engine::general_purpose::STANDARD, &bytes);
    let wrapped = format!("\n    {}\n    {}\n  ", &b64[..16], &b64[16..]);
    let xml = format!(
        "<?xml version='1.0'?>\n<!-- a comment -->\n<Model version='1'>\n  <Metadata>\n    <Entry key=\"a&amp;b\">x &lt; y</Entry>\n  </Metadata>\n  <Unknown foo=\"1\"/>\n  \
         <Vertices encoding=\"base64\" components=\"3\" type=\"float32\" count=\"2\">{wrapped}</Vertices>\n  <ReflectionWidth type='uint16' count='2'>AQACAA==</ReflectionWidth>\n</Model>\n"
    );
    let m = model::read_model(xml.as_bytes(), "h.xml").unwrap();
    assert_eq!(m.metadata, vec![("a&b".to_string(), "x < y".to_string())]);
    assert_eq!(m.cloud.positions, vec![[1.0, 2.0, 3.0], [4.0, 5.0, 6.0]]);
    assert_eq!(m.cloud.width, Some(vec![1, 2])); // AQACAA== is bytes 01 00 02 00
    assert!(m.triangles.is_empty() && m.trajectory.is_empty() && m.cloud.intensity.is_none());
    assert_eq!(m.cloud.attribute_names(), ["width"]);
}

#[test]
fn format_dispatch_by_extension() {
    use std::path::Path;
    let cases = [
        ("a.ply", Format::Ply),
        ("a.PCD", Format::Pcd),
        ("a.xyz", Format::Xyz),
        ("a.txt", Format::Xyz),
        ("a.csv", Format::Xyz),
        ("a.pts", Format::Xyz),
        ("a.stl", Format::Stl),
        ("a.obj", Format::Obj),
        ("a.xml", Format::Model),
        ("a.swm", Format::Model),
    ];
    for (p, f) in cases {
        assert_eq!(Format::from_path(Path::new(p)).unwrap(), f, "{p}");
    }
    assert!(matches!(Format::from_path(Path::new("a.las")), Err(swath_io::Error::UnknownFormat { .. })));
    assert!(matches!(Format::from_path(Path::new("noext")), Err(swath_io::Error::UnknownFormat { .. })));
}

#[test]
fn file_helpers_round_trip_clouds_and_meshes_in_every_format() {
    let dir = tempfile::tempdir().unwrap();
    let cloud = full_cloud(4, 3, 4);
    for (name, ascii) in
        [("c.ply", false), ("c_ascii.ply", true), ("c.pcd", false), ("c_ascii.pcd", true), ("c.xyz", false), ("c.csv", false)]
    {
        let path = dir.path().join(name);
        swath_io::write_cloud_file(&path, &cloud, &WriteOptions { ascii }).unwrap();
        assert_same_cloud(&cloud, &swath_io::read_cloud_file(&path).unwrap());
    }
    let mesh = tetrahedron();
    for (name, ascii) in [("m.ply", false), ("m.stl", false), ("m_ascii.stl", true), ("m.obj", false), ("m.xml", false)] {
        let path = dir.path().join(name);
        swath_io::write_mesh_file(&path, &mesh, &WriteOptions { ascii }).unwrap();
        let loaded = swath_io::read_any_file(&path).unwrap();
        let back = loaded.mesh.expect("a mesh");
        assert_eq!(corners(&back), corners(&mesh), "{name}");
        assert_eq!(loaded.cloud.positions, back.vertices, "{name}");
        if !name.ends_with(".stl") {
            assert_eq!(back, mesh, "{name}");
        }
    }
    let path = dir.path().join("m.swm");
    let m = full_model();
    std::fs::write(&path, model::model_bytes(&m).unwrap()).unwrap();
    let loaded = swath_io::read_any_file(&path).unwrap();
    assert_same_cloud(&m.cloud, &loaded.cloud);
    assert_eq!(loaded.mesh.as_ref().map(|mesh| &mesh.triangles), Some(&m.triangles));
    assert_eq!(loaded.metadata, m.metadata);
    assert_same_trajectory(&loaded.trajectory, &m.trajectory);
    assert_eq!(loaded.detail, "model v1, 2 metadata entries, 2 trajectory poses");
}

#[test]
fn writers_refuse_to_drop_columns_a_format_cannot_hold() {
    let dir = tempfile::tempdir().unwrap();
    let cloud = full_cloud(2, 2, 5);
    let obj = dir.path().join("c.obj");
    let r = swath_io::write_cloud_file(&obj, &cloud, &WriteOptions::default());
    let Err(e @ swath_io::Error::WouldLose { .. }) = r else { panic!("{r:?}") };
    assert_eq!(
        e.to_string(),
        format!(
            "{}: OBJ cannot hold attribute 'intensity', attribute 'width', attribute 'scan_id', attribute 'row', attribute 'col', \
             attribute 'sensor_position', attribute 'distance_mm', attribute 'quality' and the organised grid (2 rows × 2 cols)",
            obj.display()
        )
    );
    assert!(!obj.exists(), "no file is left behind");
    let stl = dir.path().join("c.stl");
    let r = swath_io::write_cloud_file(&stl, &cloud, &WriteOptions::default());
    assert!(matches!(r, Err(swath_io::Error::Unsupported { .. })), "{r:?}");
    assert!(!stl.exists());
    let r = swath_io::write_mesh_file(&dir.path().join("m.pcd"), &tetrahedron(), &WriteOptions::default());
    assert!(matches!(&r, Err(swath_io::Error::WouldLose { lost, .. }) if lost == "4 triangles"), "{r:?}");
    let mut bad = PointCloud::from_positions(vec![[0.0; 3]]);
    bad.scalars.push(Scalar { name: "has space".into(), values: vec![1.0] });
    assert!(matches!(ply::ply_bytes(&bad, None, PlyEncoding::Ascii), Err(swath_io::Error::Unsupported { .. })));
    bad.scalars[0].name = "intensity".into();
    assert!(matches!(ply::ply_bytes(&bad, None, PlyEncoding::Ascii), Err(swath_io::Error::Unsupported { .. })));
}

#[test]
fn obj_cloud_keeps_points_and_normals() {
    let mut c = PointCloud::from_positions(vec![[1.5, 2.0, -3.0], [0.0, 0.0, 1e-7]]);
    c.normals = Some(vec![[0.0, 0.0, 1.0], [1.0, 0.0, 0.0]]);
    let mut out = Vec::new();
    obj::write_obj_cloud(&mut out, "c.obj", &c).unwrap();
    let m = obj::read_obj(&out, "c.obj").unwrap();
    assert_eq!(m.vertices, c.positions);
    assert_eq!(m.vertex_normals, c.normals);
    assert!(m.triangles.is_empty());
}

#[test]
fn a_mesh_written_as_ply_is_the_same_mesh_when_read() {
    let mesh: TriMesh = tetrahedron();
    let bytes = ply::ply_bytes(&swath_io::cloud_of_mesh(&mesh), Some(&mesh.triangles), PlyEncoding::BinaryLittleEndian).unwrap();
    let d = ply::read_ply(&bytes, "m.ply").unwrap();
    assert_eq!(d.triangles.as_deref(), Some(&mesh.triangles[..]));
    assert_eq!(d.cloud.positions, mesh.vertices);
}

#[test]
fn ply_with_no_vertices_and_no_final_newline_is_an_empty_cloud() {
    let d = ply::read_ply(
        b"ply\nformat ascii 1.0\nelement vertex 0\nproperty float x\nproperty float y\nproperty float z\nend_header",
        "0.ply",
    )
    .unwrap();
    assert!(d.cloud.is_empty());
    let empty = ply::ply_bytes(&PointCloud::default(), None, PlyEncoding::BinaryLittleEndian).unwrap();
    assert!(ply::read_ply(&empty, "e.ply").unwrap().cloud.is_empty());
}

#[test]
fn colour_channels_of_whole_numbers_are_written_as_bytes_and_read_back() {
    // Viewers expect `uchar red green blue`; a channel with a fraction stays float (no loss).
    let mut c = PointCloud::from_positions(vec![[0.0, 0.0, 0.0], [1.0, 0.0, 0.0], [2.0, 0.0, 0.0]]);
    let channel = |name: &str, values: Vec<f32>| Scalar { name: name.to_string(), values };
    c.scalars = vec![
        channel("red", vec![0.0, 128.0, 255.0]),
        channel("green", vec![255.0, 0.0, 7.0]),
        channel("blue", vec![0.5, 1.0, 2.0]),
        channel("deviation_mm", vec![1.0, 2.0, 3.0]),
    ];
    for enc in [PlyEncoding::Ascii, PlyEncoding::BinaryLittleEndian, PlyEncoding::BinaryBigEndian] {
        let bytes = ply::ply_bytes(&c, None, enc).unwrap();
        let end = bytes.windows(11).position(|w| w == b"end_header\n").unwrap() + 11;
        let header = std::str::from_utf8(&bytes[..end]).unwrap();
        assert!(
            header.contains("property uchar red\nproperty uchar green\nproperty float blue\nproperty float deviation_mm\n"),
            "{header}"
        );
        let back = ply::read_ply(&bytes, "c.ply").unwrap();
        assert_same_cloud(&c, &back.cloud);
    }
    for ascii in [false, true] {
        let bytes = pcd::pcd_bytes(&c, &Iso3::identity(), ascii).unwrap();
        let back = pcd::read_pcd(&bytes, "c.pcd").unwrap();
        assert_same_cloud(&c, &back.cloud);
    }
}
