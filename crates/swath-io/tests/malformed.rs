//! Malformed input for every reader: each gives an error with the right location, never a
//! panic — including every truncation of valid files and seeded random garbage.

mod common;

use common::{full_cloud, location, tetrahedron};
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;
use swath_cloud::PointCloud;
use swath_geom::Iso3;
use swath_io::model;
use swath_io::ply::{self, PlyEncoding};
use swath_io::{obj, pcd, stl, xyz, Location};

const PLY_HEAD: &str =
    "ply\nformat binary_little_endian 1.0\nelement vertex 3\nproperty float x\nproperty float y\nproperty float z\nend_header\n";

#[test]
fn ply_empty_truncated_header_and_garbage() {
    assert_eq!(location(ply::read_ply(b"", "e.ply")), Location::Header);
    assert_eq!(location(ply::read_ply(b"ply\nformat ascii 1.0\nelement vertex 3\n", "t.ply")), Location::Header);
    assert_eq!(location(ply::read_ply(b"\x89PNG\r\n\x1a\n\0\0\0", "g.ply")), Location::Header);
    assert_eq!(
        location(ply::read_ply(b"ply\nformat ascii 1.0\nelement vertex 1\nproperty flot x\nend_header\n", "u.ply")),
        Location::Header
    );
    assert_eq!(
        location(ply::read_ply(b"ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\nend_header\n0\n", "noxyz.ply")),
        Location::Header
    );
    assert_eq!(location(ply::read_ply(b"ply\nformat ascii 2.0 extra\nelement vertex x\nend_header\n", "c.ply")), Location::Header);
    assert_eq!(location(ply::read_ply(b"ply\nformat ebcdic 1.0\nend_header\n", "f.ply")), Location::Header);
}

#[test]
fn ply_truncated_binary_body_reports_where_data_ran_out() {
    let mut f = PLY_HEAD.as_bytes().to_vec();
    f.extend_from_slice(&[0u8; 30]); // 3 vertices need 36 bytes
    let end = f.len() as u64;
    match ply::read_ply(&f, "t.ply") {
        Err(swath_io::Error::Malformed { at, expected, found, .. }) => {
            assert_eq!(at, Location::Byte(end));
            assert!(expected.contains("36 bytes"), "{expected}");
            assert_eq!(found, "30 bytes");
        }
        other => panic!("{other:?}"),
    }
    // The streaming file reader says the same.
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("t.ply");
    std::fs::write(&path, &f).unwrap();
    assert_eq!(location(swath_io::read_any_file(&path)), Location::Byte(end));
}

#[test]
fn ply_huge_declared_count_is_an_error_not_an_allocation() {
    let text = "ply\nformat binary_little_endian 1.0\nelement vertex 999999999999999\nproperty float x\nproperty float y\nproperty float z\nend_header\n";
    assert!(matches!(location(ply::read_ply(text.as_bytes(), "h.ply")), Location::Byte(_)));
    let ascii = text.replace("binary_little_endian", "ascii");
    assert!(matches!(location(ply::read_ply(ascii.as_bytes(), "h.ply")), Location::Line(_)));
}

#[test]
fn ply_ascii_bad_number_and_wrong_counts_name_the_line() {
    let head = "ply\nformat ascii 1.0\nelement vertex 2\nproperty float x\nproperty float y\nproperty float z\nproperty ushort intensity\nend_header\n";
    // header is 8 lines: body lines are 9 and 10
    assert_eq!(location(ply::read_ply(format!("{head}1 2 3 4\n1 2 x3 4\n").as_bytes(), "b.ply")), Location::Line(10));
    assert_eq!(location(ply::read_ply(format!("{head}1 2 3 4\n1 2 3\n").as_bytes(), "c.ply")), Location::Line(10));
    assert_eq!(location(ply::read_ply(format!("{head}1 2 3 4 5\n1 2 3 4\n").as_bytes(), "d.ply")), Location::Line(9));
    assert_eq!(location(ply::read_ply(format!("{head}1 2 3 70000\n1 2 3 4\n").as_bytes(), "r.ply")), Location::Line(9));
    assert_eq!(location(ply::read_ply(format!("{head}1 2 3 4\n").as_bytes(), "short.ply")), Location::Line(10));
}

#[test]
fn ply_face_index_out_of_range() {
    let ascii = "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\nproperty float z\nelement face 1\nproperty list uchar int vertex_indices\nend_header\n0 0 0\n1 0 0\n0 1 0\n3 0 1 3\n";
    assert_eq!(location(ply::read_ply(ascii.as_bytes(), "f.ply")), Location::Line(13));
    let mut bin = PLY_HEAD.replace("end_header", "element face 1\nproperty list uchar uint vertex_indices\nend_header").into_bytes();
    bin.extend_from_slice(&[0u8; 36]);
    let face_at = bin.len() as u64;
    bin.push(3);
    for i in [0u32, 1, 7] {
        bin.extend_from_slice(&i.to_le_bytes());
    }
    assert_eq!(location(ply::read_ply(&bin, "f.ply")), Location::Byte(face_at + 1 + 8));
    bin.truncate(bin.len() - 2);
    assert_eq!(location(ply::read_ply(&bin, "f.ply")), Location::Byte(bin.len() as u64));
}

#[test]
fn ply_out_of_range_integer_in_binary_names_the_byte() {
    let mut f = b"ply\nformat binary_little_endian 1.0\nelement vertex 2\nproperty float x\nproperty float y\nproperty float z\nproperty int intensity\nend_header\n".to_vec();
    let body = f.len() as u64;
    for i in [5i32, -1] {
        f.extend_from_slice(&[0u8; 12]);
        f.extend_from_slice(&i.to_le_bytes());
    }
    // second record (16 bytes each), intensity at offset 12
    assert_eq!(location(ply::read_ply(&f, "i.ply")), Location::Byte(body + 16 + 12));
}

#[test]
fn pcd_errors() {
    assert_eq!(location(pcd::read_pcd(b"", "e.pcd")), Location::Header);
    assert_eq!(location(pcd::read_pcd(b"VERSION 0.7\nFIELDS x y z\n", "t.pcd")), Location::Header);
    assert_eq!(
        location(pcd::read_pcd(b"VERSION 0.7\nFIELDS x y z\nSIZE 4 4\nTYPE F F F\nWIDTH 1\nDATA ascii\n1 2 3\n", "s.pcd")),
        Location::Header
    );
    assert_eq!(
        location(pcd::read_pcd(b"VERSION 0.7\nFIELDS x y z\nSIZE 4 4 3\nTYPE F F F\nWIDTH 1\nDATA ascii\n1 2 3\n", "u.pcd")),
        Location::Header
    );
    assert_eq!(
        location(pcd::read_pcd(b"FIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nWIDTH 2\nHEIGHT 1\nPOINTS 3\nDATA ascii\n", "p.pcd")),
        Location::Header
    );
    let head = "FIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nWIDTH 2\nPOINTS 2\n";
    assert_eq!(location(pcd::read_pcd(format!("{head}DATA ascii\n1 2 3\n1 2 zz\n").as_bytes(), "b.pcd")), Location::Line(8));
    assert_eq!(location(pcd::read_pcd(format!("{head}DATA ascii\n1 2 3\n1 2\n").as_bytes(), "c.pcd")), Location::Line(8));
    assert_eq!(location(pcd::read_pcd(format!("{head}DATA ascii\n1 2 3\n1 2 3\n4 5 6\n").as_bytes(), "x.pcd")), Location::Line(9));
    let mut bin = format!("{head}DATA binary\n").into_bytes();
    bin.extend_from_slice(&[0u8; 20]);
    assert_eq!(location(pcd::read_pcd(&bin, "t.pcd")), Location::Byte(bin.len() as u64));
    let compressed = pcd::read_pcd(format!("{head}DATA binary_compressed\n").as_bytes(), "z.pcd");
    assert!(matches!(compressed, Err(swath_io::Error::Unsupported { .. })), "{compressed:?}");
}

#[test]
fn xyz_errors() {
    assert_eq!(location(xyz::read_xyz(b"1 2 3\n4 5\n", "c.xyz")), Location::Line(2));
    assert_eq!(location(xyz::read_xyz(b"x y z\n1 2 3\n4 5 q\n", "b.xyz")), Location::Line(3));
    assert_eq!(location(xyz::read_xyz(b"# only\n1 2\n", "2.xyz")), Location::Line(2));
    assert_eq!(location(xyz::read_xyz(b"a b c\n1 2 3\n", "h.xyz")), Location::Header);
    assert_eq!(location(xyz::read_xyz(b"\xff\xfe1 2 3\n", "g.xyz")), Location::Byte(0));
    for empty in [&b""[..], b"# only a comment\n", b"x y z\n", b"\n\n"] {
        let e = xyz::read_xyz(empty, "e.xyz").unwrap_err();
        assert_eq!(e.to_string(), "input: expected at least one point line, found no points (in e.xyz)");
    }
}

#[test]
fn stl_errors() {
    assert_eq!(location(stl::read_stl(b"", "e.stl")), Location::Whole);
    let mut bin = stl::stl_bytes(&tetrahedron(), false).unwrap();
    bin.truncate(bin.len() - 7);
    assert_eq!(location(stl::read_stl(&bin, "t.stl")), Location::Byte(bin.len() as u64));
    assert_eq!(location(stl::read_stl(&bin[..50], "h.stl")), Location::Byte(50));
    let bad = "solid x\n facet normal 0 0 1\n  outer loop\n   vertex 0 0 0\n   vertex 1 0 oops\n   vertex 0 1 0\n  endloop\n endfacet\nendsolid x\n";
    assert_eq!(location(stl::read_stl(bad.as_bytes(), "b.stl")), Location::Line(5));
    let cut = "solid x\n facet normal 0 0 1\n  outer loop\n   vertex 0 0 0\n";
    assert_eq!(location(stl::read_stl(cut.as_bytes(), "c.stl")), Location::Line(4));
}

#[test]
fn obj_errors() {
    assert_eq!(location(obj::read_obj(b"v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 4\n", "r.obj")), Location::Line(4));
    assert_eq!(location(obj::read_obj(b"v 0 0 0\nv 1 0 0\nf 1 2 0\n", "z.obj")), Location::Line(3));
    assert_eq!(location(obj::read_obj(b"v 0 0 0\nv 1 x 0\n", "b.obj")), Location::Line(2));
    assert_eq!(location(obj::read_obj(b"v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2\n", "f.obj")), Location::Line(4));
    assert_eq!(location(obj::read_obj(b"v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1//2 2//1 3//1\n", "n.obj")), Location::Line(4));
    for empty in [&b""[..], b"# no vertices\nvn 0 0 1\n"] {
        let e = obj::read_obj(empty, "e.obj").unwrap_err();
        assert_eq!(e.to_string(), "input: expected at least one vertex ('v x y z' line), found none (in e.obj)");
    }
}

#[test]
fn model_errors() {
    assert_eq!(location(model::read_model(b"", "e.xml")), Location::Line(1));
    assert_eq!(location(model::read_model(b"<?xml version='1.0'?>\n<Model>\n  <Metadata>\n", "t.xml")), Location::Line(4));
    assert_eq!(location(model::read_model(b"<Model>\n<Vertices count='2'>\n</Indices>\n</Model>", "m.xml")), Location::Line(3));
    assert_eq!(location(model::read_model(b"<Scan/>", "r.xml")), Location::Line(1));
    // 1 vertex declared, 2 vertices of data
    let two = "AACAPwAAAEAAAEBAAACAQAAAoEAAAMBA";
    assert_eq!(
        location(model::read_model(format!("<Model>\n\n<Vertices count='1'>{two}</Vertices></Model>").as_bytes(), "c.xml")),
        Location::Line(3)
    );
    assert_eq!(location(model::read_model(b"<Model>\n<Vertices count='1'>@@@@</Vertices></Model>", "b.xml")), Location::Line(2));
    assert_eq!(
        location(model::read_model(b"<Model>\n<Trajectory count='1'>\n0 1 2 3 1 0 0\n</Trajectory></Model>", "j.xml")),
        Location::Line(3)
    );
    assert_eq!(
        location(model::read_model(b"<Model>\n<Trajectory count='2'>\n0 1 2 3 1 0 0 0\n</Trajectory></Model>", "k.xml")),
        Location::Line(2)
    );
    let idx = "AAAAAAEAAAAFAAAA"; // indices 0 1 5 with 2 vertices
    let xml = format!("<Model><Vertices count='2'>{two}</Vertices>\n<Indices count='1'>{idx}</Indices></Model>");
    assert_eq!(location(model::read_model(xml.as_bytes(), "i.xml")), Location::Line(2));
    assert_eq!(location(model::read_model(b"<Model><Entry key='a' key2=x/></Model>", "q.xml")), Location::Line(1));
    assert_eq!(location(model::read_model(b"<Model>&bogus;</Model>", "n.xml")), Location::Line(1));
}

/// Every reader on one input; returns nothing, just must not panic.
fn read_all(bytes: &[u8]) {
    let _ = ply::read_ply(bytes, "g");
    let _ = pcd::read_pcd(bytes, "g");
    let _ = xyz::read_xyz(bytes, "g");
    let _ = stl::read_stl(bytes, "g");
    let _ = obj::read_obj(bytes, "g");
    let _ = model::read_model(bytes, "g");
}

#[test]
fn every_truncation_of_valid_files_is_an_error_or_a_clean_read_never_a_panic() {
    let cloud = full_cloud(2, 3, 9);
    let mesh = tetrahedron();
    let mut files = vec![
        ply::ply_bytes(&cloud, None, PlyEncoding::BinaryLittleEndian).unwrap(),
        ply::ply_bytes(&swath_io::cloud_of_mesh(&mesh), Some(&mesh.triangles), PlyEncoding::Ascii).unwrap(),
        ply::ply_bytes(&swath_io::cloud_of_mesh(&mesh), Some(&mesh.triangles), PlyEncoding::BinaryBigEndian).unwrap(),
        pcd::pcd_bytes(&cloud, &Iso3::identity(), false).unwrap(),
        pcd::pcd_bytes(&cloud, &Iso3::identity(), true).unwrap(),
        xyz::xyz_bytes(&cloud, b',').unwrap(),
        stl::stl_bytes(&mesh, false).unwrap(),
        stl::stl_bytes(&mesh, true).unwrap(),
        obj::obj_mesh_bytes(&mesh).unwrap(),
    ];
    let mut cloud = swath_io::cloud_of_mesh(&mesh);
    cloud.intensity = Some(vec![1; 4]);
    cloud.row = Some(vec![0, 1, 2, 3]);
    let m = model::Model::new(cloud, mesh.triangles.clone());
    files.push(model::model_bytes(&m).unwrap());
    for f in &files {
        for cut in 0..f.len() {
            read_all(&f[..cut]);
        }
    }
    // Binary formats with a fixed body size must reject every strict truncation of the body.
    let bin = &files[0];
    let body = bin.windows(11).position(|w| w == b"end_header\n").unwrap() + 11;
    for cut in body..bin.len() {
        assert!(matches!(location(ply::read_ply(&bin[..cut], "t")), Location::Byte(_)), "cut at {cut}");
    }
    let stl_bin = &files[6];
    for cut in 84..stl_bin.len() {
        assert!(stl::read_stl(&stl_bin[..cut], "t").is_err(), "cut at {cut}");
    }
}

#[test]
fn seeded_garbage_never_panics_any_reader() {
    let mut rng = ChaCha8Rng::seed_from_u64(42);
    let prefixes: [&[u8]; 7] = [b"", b"ply\n", b"ply\nformat binary_little_endian 1.0\nelement vertex 4\nproperty float x\nproperty float y\nproperty float z\nelement face 2\nproperty list uchar int vertex_indices\nend_header\n", b"VERSION 0.7\nFIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nWIDTH 3\nDATA binary\n", b"solid ", b"<Model>", b"v 1 2 3\nf "];
    for round in 0..1500 {
        let len = rng.random_range(0..300);
        let mut bytes = prefixes[round % prefixes.len()].to_vec();
        bytes.extend((0..len).map(|_| {
            if rng.random_bool(0.5) {
                rng.random::<u8>()
            } else {
                {
                    let alphabet = b"0123456789 .-\n/<>=\"'&;#abcefgnptvx";
                    alphabet[rng.random_range(0..alphabet.len())]
                }
            }
        }));
        read_all(&bytes);
    }
}

#[test]
fn nan_and_infinite_coordinates_are_kept() {
    let c = PointCloud::from_positions(vec![[f32::NAN, f32::INFINITY, f32::NEG_INFINITY], [1.0, 2.0, 3.0]]);
    for enc in [PlyEncoding::Ascii, PlyEncoding::BinaryLittleEndian] {
        let back = ply::read_ply(&ply::ply_bytes(&c, None, enc).unwrap(), "n").unwrap().cloud;
        assert!(back.positions[0][0].is_nan());
        assert_eq!(back.positions[0][1..], [f32::INFINITY, f32::NEG_INFINITY]);
    }
    let back = xyz::read_xyz(b"nan inf -inf\n", "n").unwrap();
    assert!(back.positions[0][0].is_nan() && back.positions[0][1] == f32::INFINITY);
}

#[test]
fn ply_unknown_element_with_a_huge_list_is_skipped_or_reported_not_a_panic() {
    let head = "ply\nformat binary_little_endian 1.0\nelement vertex 1\nproperty float x\nproperty float y\nproperty float z\nelement blob 1\nproperty list uint uchar data\nend_header\n";
    let mut f = head.as_bytes().to_vec();
    f.extend_from_slice(&[0u8; 12]);
    f.extend_from_slice(&u32::MAX.to_le_bytes());
    f.extend_from_slice(&[1, 2, 3]);
    assert_eq!(location(ply::read_ply(&f, "blob.ply")), Location::Byte(f.len() as u64));
    // a well-formed unknown element is skipped and the vertices still read
    let mut ok = head.as_bytes().to_vec();
    [1.0f32, 2.0, 3.0].iter().for_each(|v| ok.extend_from_slice(&v.to_le_bytes()));
    ok.extend_from_slice(&2u32.to_le_bytes());
    ok.extend_from_slice(&[7, 8]);
    assert_eq!(ply::read_ply(&ok, "blob.ply").unwrap().cloud.positions, vec![[1.0, 2.0, 3.0]]);
}

#[test]
fn ply_organised_note_that_does_not_match_the_vertex_count_is_a_header_error() {
    let text = "ply\nformat ascii 1.0\nobj_info organised 3 3\nelement vertex 2\nproperty float x\nproperty float y\nproperty float z\nend_header\n0 0 0\n1 1 1\n";
    assert_eq!(location(ply::read_ply(text.as_bytes(), "g.ply")), Location::Header);
}
