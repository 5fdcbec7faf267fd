//! The waypoint map as text, for models that cannot see images: the same facts as the picture
//! (regions with their objects and waypoints, waypoints with coordinates, edges), in a compact
//! line-per-item form that costs few tokens.

use std::fmt::Write;

use crate::bundle::GraphDocument;

/// Renders the waypoint map of `doc` as text.
pub fn render_text(doc: &GraphDocument) -> String {
    let mut s = String::new();
    let g = &doc.map.geometry;
    let (w, h) = (
        g.width as f64 * g.resolution,
        g.height as f64 * g.resolution,
    );
    writeln!(s, "Waypoint map ({w:.0} m x {h:.0} m, x east, y north, metres). Waypoints are numbered; edges are direct paths with no obstacle.").unwrap();
    writeln!(s, "Regions:").unwrap();
    for r in &doc.regions {
        let mut objects: Vec<&str> = doc
            .objects
            .iter()
            .filter(|o| o.region.as_deref() == Some(&r.id))
            .map(|o| o.object.label.as_str())
            .collect();
        objects.sort();
        let mut counted: Vec<String> = Vec::new();
        let mut i = 0;
        while i < objects.len() {
            let j = objects[i..]
                .iter()
                .take_while(|o| **o == objects[i])
                .count();
            counted.push(if j > 1 {
                format!("{} x{j}", objects[i])
            } else {
                objects[i].to_string()
            });
            i += j;
        }
        let wps: Vec<String> = r.waypoints.iter().map(|i| i.to_string()).collect();
        write!(
            s,
            "- {}: {}",
            r.name,
            if r.description.is_empty() {
                "(no description)"
            } else {
                &r.description
            }
        )
        .unwrap();
        write!(
            s,
            "; waypoints {}",
            if wps.is_empty() {
                "none".into()
            } else {
                wps.join(" ")
            }
        )
        .unwrap();
        if !counted.is_empty() {
            write!(s, "; objects: {}", counted.join(", ")).unwrap();
        }
        writeln!(s).unwrap();
    }
    writeln!(s, "Waypoints (id: x, y, region):").unwrap();
    let names: std::collections::HashMap<&str, &str> = doc
        .regions
        .iter()
        .map(|r| (r.id.as_str(), r.name.as_str()))
        .collect();
    for wp in &doc.waypoints {
        let region = wp
            .region
            .as_deref()
            .and_then(|r| names.get(r).copied())
            .unwrap_or("corridor");
        writeln!(s, "{}: {:.1}, {:.1}, {}", wp.id, wp.x, wp.y, region).unwrap();
    }
    writeln!(s, "Edges (id-id):").unwrap();
    let edges: Vec<String> = doc
        .edges
        .iter()
        .map(|e| format!("{}-{}", e.a, e.b))
        .collect();
    for line in edges.chunks(16) {
        writeln!(s, "{}", line.join(" ")).unwrap();
    }
    s
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::floorplan::Environment;
    use crate::tmg::{TmgParams, build_waypoint_graph};

    #[test]
    fn text_map_names_every_region_waypoint_and_edge() {
        let env = Environment::builtin("hospital").unwrap();
        let grid = env.rasterise(0.1);
        let graph = build_waypoint_graph(&grid, &env.regions, &TmgParams::default()).unwrap();
        let doc = GraphDocument::new("test", &graph, &env.objects);
        let t = render_text(&doc);
        for r in &doc.regions {
            assert!(t.contains(&format!("- {}:", r.name)));
        }
        assert!(t.contains(&format!("\n{}: ", doc.waypoints.len())));
        let e = &doc.edges[0];
        assert!(t.contains(&format!("{}-{}", e.a, e.b)));
        assert!(t.contains("bed"), "objects are listed");
    }
}
