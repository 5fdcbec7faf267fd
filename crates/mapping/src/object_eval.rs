//! Scoring a semantic map's object instances against the true objects, as the tests and the
//! mapping tour report it.

use crate::scene::Scene;
use crate::semantic_map::{MIN_INSTANCE_CELLS, ObjectInstance, SemanticMap};

/// Smallest instance kept, cells (the map's default).
const MIN_CELLS: usize = MIN_INSTANCE_CELLS;

/// What the camera could know about the ground-truth objects after a tour.
///
/// An object is *in view* if the camera saw it, with its own label, in at least [`MIN_CELLS`]
/// of the scene cells it owns: `raw` is a map of the same frames without free-space clearing,
/// so its evidence counts every labelled return. Objects hidden inside taller ones (beds inside
/// their curtains) own no cells; a painting behind a bed or an elevator door behind a wall
/// cell gets only wall returns.
///
/// Three reference points are kept per object for matching: its centre (strict); the centroid
/// of its observed cells (a camera sees the faces of a box, never its inside: a 2.8 m x 2.6 m
/// curtain seen from the corridor is a strip 1.3 m from its centre); and the centroid of the
/// observed cells of its *group*, the objects of the same label whose cells come within two
/// cells of each other (a 2D label map cannot split touching chairs of one row or the five
/// counters of the nurses' station; the rows of lobby chairs are 0.06 m apart).
pub struct Truth {
    /// Whether each object was in view.
    pub in_view: Vec<bool>,
    /// Each object's centre, if seen.
    pub centre: Vec<Point>,
    /// The centroid of each object's visible cells.
    pub visible: Vec<Point>,
    /// The centroid of each object's group's visible cells.
    pub group: Vec<Point>,
}

/// A reference point of an object, if the camera saw any of it.
pub type Point = Option<(f64, f64)>;

fn mean(cells: &[usize], g: &mllm_search_map::GridGeometry) -> Option<(f64, f64)> {
    if cells.is_empty() {
        return None;
    }
    let (mut sx, mut sy) = (0.0, 0.0);
    for &k in cells {
        let (x, y) = g.cell_to_world(k % g.width, k / g.width);
        sx += x;
        sy += y;
    }
    Some((sx / cells.len() as f64, sy / cells.len() as f64))
}

fn find(uf: &mut [usize], mut i: usize) -> usize {
    while uf[i] != i {
        uf[i] = uf[uf[i]];
        i = uf[i];
    }
    i
}

/// What the camera could know about each true object, from the map without clearing.
pub fn truth(scene: &Scene, raw: &SemanticMap) -> Truth {
    let g = scene.geometry;
    let n = scene.objects.len();
    let layers: Vec<Vec<f32>> = (0..scene.labels.len() as u16)
        .map(|l| raw.layer(l))
        .collect();
    let mut observed: Vec<Vec<usize>> = vec![Vec::new(); n];
    let mut uf: Vec<usize> = (0..n).collect();
    for (k, c) in scene.cells.iter().enumerate() {
        let Some(c) = *c else { continue };
        let Some(i) = c.object else { continue };
        if layers[c.label as usize][k] > 0.0 {
            observed[i].push(k);
        }
        let (cx, cy) = ((k % g.width) as i64, (k / g.width) as i64);
        for ny in cy - 2..=cy + 2 {
            for nx in cx - 2..=cx + 2 {
                if nx < 0 || ny < 0 || nx as usize >= g.width || ny as usize >= g.height {
                    continue;
                }
                if let Some(j) =
                    scene.cells[g.index(nx as usize, ny as usize)].and_then(|c| c.object)
                    && j != i
                    && scene.object_labels[j] == scene.object_labels[i]
                {
                    let (a, b) = (find(&mut uf, i), find(&mut uf, j));
                    uf[a] = b;
                }
            }
        }
    }
    let mut group_cells: Vec<Vec<usize>> = vec![Vec::new(); n];
    for (i, cells) in observed.iter().enumerate() {
        let r = find(&mut uf, i);
        group_cells[r].extend_from_slice(cells);
    }
    Truth {
        in_view: observed.iter().map(|o| o.len() >= MIN_CELLS).collect(),
        centre: (0..n)
            .map(|i| (!observed[i].is_empty()).then(|| (scene.objects[i].x, scene.objects[i].y)))
            .collect(),
        visible: observed.iter().map(|o| mean(o, &g)).collect(),
        group: (0..n)
            .map(|i| {
                if observed[i].is_empty() {
                    None
                } else {
                    mean(&group_cells[find(&mut uf, i)], &g)
                }
            })
            .collect(),
    }
}

/// Precision (instances within 0.5 m of one of a same-label object's reference points) and
/// recall (objects in view with a same-label instance within 0.5 m of one of its reference
/// points). Many instances may match one object and one instance many objects.
pub fn score(
    instances: &[ObjectInstance],
    scene: &Scene,
    in_view: &[bool],
    refs: &[&[Point]],
    match_m: f64,
) -> (f64, f64, Vec<usize>, Vec<usize>) {
    let n = scene.objects.len();
    let near = |i: &ObjectInstance, o: usize| {
        i.label == scene.objects[o].label
            && refs.iter().any(|r| {
                r[o].is_some_and(|(x, y)| (i.centroid.0 - x).hypot(i.centroid.1 - y) <= match_m)
            })
    };
    let unmatched: Vec<usize> = (0..instances.len())
        .filter(|&i| !(0..n).any(|o| near(&instances[i], o)))
        .collect();
    let visible: Vec<usize> = (0..n).filter(|&o| in_view[o]).collect();
    let missed: Vec<usize> = visible
        .iter()
        .copied()
        .filter(|&o| !instances.iter().any(|i| near(i, o)))
        .collect();
    let precision = 1.0 - unmatched.len() as f64 / instances.len().max(1) as f64;
    let recall = 1.0 - missed.len() as f64 / visible.len().max(1) as f64;
    (precision, recall, unmatched, missed)
}

/// Precision and recall of a map's instances against the true objects in view, with three
/// reference points per object: its centre (strict), the centroid of its visible part, and that
/// or its group's (see [`Truth`]).
#[derive(Clone, Copy, Debug, PartialEq, serde::Serialize)]
pub struct ObjectScores {
    /// True objects in view.
    pub in_view: usize,
    /// Instances found.
    pub instances: usize,
    /// (precision, recall) against object centres.
    pub strict: (f64, f64),
    /// Against the centroids of the visible parts.
    pub visible: (f64, f64),
    /// Against the visible parts or their groups.
    pub grouped: (f64, f64),
}

/// Scores `instances` of a map against the truth; `raw` is a map of the same frames without
/// free-space clearing (what the camera saw at all).
pub fn evaluate(
    instances: &[ObjectInstance],
    scene: &Scene,
    raw: &SemanticMap,
    match_m: f64,
) -> ObjectScores {
    let t = truth(scene, raw);
    let pr = |refs: &[&[Point]]| {
        let (p, r, _, _) = score(instances, scene, &t.in_view, refs, match_m);
        (p, r)
    };
    ObjectScores {
        in_view: t.in_view.iter().filter(|&&v| v).count(),
        instances: instances.len(),
        strict: pr(&[&t.centre]),
        visible: pr(&[&t.visible]),
        grouped: pr(&[&t.visible, &t.group]),
    }
}
