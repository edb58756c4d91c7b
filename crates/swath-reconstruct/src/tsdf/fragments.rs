//! Dropping small disconnected pieces of a mesh (connected through shared vertices).

use swath_mesh::TriMesh;

fn root(parent: &mut [u32], mut i: u32) -> u32 {
    while parent[i as usize] != i {
        let up = parent[parent[i as usize] as usize];
        parent[i as usize] = up;
        i = up;
    }
    i
}

/// `mesh` without the connected pieces of fewer than `min_triangles` triangles, and without
/// vertices no triangle uses. Returns the mesh and the number of pieces dropped.
pub fn drop_small_fragments(mesh: &TriMesh, min_triangles: usize) -> (TriMesh, usize) {
    let mut parent: Vec<u32> = (0..mesh.vertices.len() as u32).collect();
    for t in &mesh.triangles {
        for e in [(t[0], t[1]), (t[1], t[2])] {
            let (a, b) = (root(&mut parent, e.0), root(&mut parent, e.1));
            if a != b {
                parent[a.max(b) as usize] = a.min(b);
            }
        }
    }
    let mut size = vec![0usize; mesh.vertices.len()];
    let roots: Vec<u32> = mesh.triangles.iter().map(|t| root(&mut parent, t[0])).collect();
    for &r in &roots {
        size[r as usize] += 1;
    }
    let dropped = size.iter().filter(|&&n| n > 0 && n < min_triangles).count();
    let kept = TriMesh {
        vertices: mesh.vertices.clone(),
        triangles: mesh.triangles.iter().zip(&roots).filter(|(_, &r)| size[r as usize] >= min_triangles).map(|(t, _)| *t).collect(),
        vertex_normals: None,
    };
    (kept.without_unused_vertices().0, dropped)
}
