//! The waypoint-map bundle a build writes and every later stage reads: `map.yaml` + `map.pgm`
//! (the grid, in ROS map_server format), `graph.json` (waypoints, edges, regions, objects,
//! build summary; schema in `docs/graph-schema.md`) and `waypoint_map.png` (the visual prompt).

use std::path::Path;

use serde::{Deserialize, Serialize};

use crate::error::MapError;
use crate::floorplan::EnvObject;
use crate::grid::{GridGeometry, OccupancyGrid};
use crate::polygon::Polygon;
use crate::regions::{Region, closest_region};
use crate::ros::{load_map, save_map};
use crate::tmg::{BuildSummary, Edge, TmgParams, Waypoint, WaypointGraph};
use crate::wvpg::{RenderOptions, render_waypoint_map};

/// Identifier of the current `graph.json` layout; bumped only with a migration.
pub const GRAPH_SCHEMA: &str = "mllm-search.waypoint-graph/1";

/// Where the grid of a bundle lives.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct MapRef {
    /// ROS map YAML, relative to the bundle folder.
    pub yaml: String,
    /// Grid geometry (also in the YAML; repeated so graph.json stands alone).
    pub geometry: GridGeometry,
}

/// A region as written to graph.json: the region plus the waypoints inside it.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct RegionDoc {
    /// Identifier.
    pub id: String,
    /// Label L_r.
    pub name: String,
    /// One line on what is there.
    pub description: String,
    /// Polygons in map metres.
    pub polygons: Vec<Polygon>,
    /// Area, m^2.
    pub area_m2: f64,
    /// Ids of the waypoints inside.
    pub waypoints: Vec<usize>,
}

/// An object as written to graph.json, with the region that contains it.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct ObjectDoc {
    /// The object.
    #[serde(flatten)]
    pub object: EnvObject,
    /// Region containing its centre, if any.
    pub region: Option<String>,
}

/// The whole graph.json document.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct GraphDocument {
    /// Always [`GRAPH_SCHEMA`].
    pub schema: String,
    /// What the map was built from (built-in name or input paths).
    pub source: String,
    /// The grid.
    pub map: MapRef,
    /// Build parameters.
    pub params: TmgParams,
    /// Regions.
    pub regions: Vec<RegionDoc>,
    /// Waypoints, `waypoints[i].id == i + 1`.
    pub waypoints: Vec<Waypoint>,
    /// Edges.
    pub edges: Vec<Edge>,
    /// Objects (empty for maps without a floor plan).
    pub objects: Vec<ObjectDoc>,
    /// What the build did.
    pub summary: BuildSummary,
}

impl GraphDocument {
    /// Assembles the document of a built graph.
    pub fn new(source: &str, graph: &WaypointGraph, objects: &[EnvObject]) -> GraphDocument {
        let regions = graph
            .regions
            .iter()
            .map(|r| RegionDoc {
                id: r.id.clone(),
                name: r.name.clone(),
                description: r.description.clone(),
                polygons: r.polygons.clone(),
                area_m2: r.area(),
                waypoints: graph
                    .waypoints
                    .iter()
                    .filter(|w| w.region.as_deref() == Some(&r.id))
                    .map(|w| w.id)
                    .collect(),
            })
            .collect();
        let objects = objects
            .iter()
            .map(|o| ObjectDoc {
                object: o.clone(),
                region: closest_region(&graph.regions, o.x, o.y)
                    .map(|i| graph.regions[i].id.clone()),
            })
            .collect();
        GraphDocument {
            schema: GRAPH_SCHEMA.to_string(),
            source: source.to_string(),
            map: MapRef {
                yaml: "map.yaml".into(),
                geometry: graph.geometry,
            },
            params: graph.params.clone(),
            regions,
            waypoints: graph.waypoints.clone(),
            edges: graph.edges.clone(),
            objects,
            summary: graph.summary.clone(),
        }
    }

    /// The graph back from the document.
    pub fn graph(&self) -> WaypointGraph {
        WaypointGraph {
            geometry: self.map.geometry,
            params: self.params.clone(),
            regions: self
                .regions
                .iter()
                .map(|r| Region {
                    id: r.id.clone(),
                    name: r.name.clone(),
                    description: r.description.clone(),
                    polygons: r.polygons.clone(),
                })
                .collect(),
            waypoints: self.waypoints.clone(),
            edges: self.edges.clone(),
            summary: self.summary.clone(),
        }
    }
}

/// Writes the bundle into `dir` (created if needed).
pub fn write_bundle(
    dir: &Path,
    source: &str,
    grid: &OccupancyGrid,
    graph: &WaypointGraph,
    objects: &[EnvObject],
    render: &RenderOptions,
) -> Result<GraphDocument, MapError> {
    std::fs::create_dir_all(dir).map_err(|e| MapError::write(dir, e))?;
    save_map(grid, &dir.join("map.yaml"))?;
    let doc = GraphDocument::new(source, graph, objects);
    let json = serde_json::to_string_pretty(&doc).expect("graph document serialises");
    let gp = dir.join("graph.json");
    std::fs::write(&gp, json).map_err(|e| MapError::write(&gp, e))?;
    let img = render_waypoint_map(grid, graph, render);
    let ip = dir.join("waypoint_map.png");
    img.save(&ip).map_err(|e| MapError::Image {
        path: ip.clone(),
        message: format!("cannot write: {e}"),
    })?;
    Ok(doc)
}

/// Reads a bundle written by [`write_bundle`].
pub fn read_bundle(dir: &Path) -> Result<(OccupancyGrid, GraphDocument), MapError> {
    let gp = dir.join("graph.json");
    let text = std::fs::read_to_string(&gp).map_err(|e| MapError::read(&gp, e))?;
    let doc: GraphDocument = serde_json::from_str(&text).map_err(|e| MapError::Syntax {
        path: gp.clone(),
        message: format!("{e} (expected a graph.json written by `mllm-search map build`)"),
    })?;
    if doc.schema != GRAPH_SCHEMA {
        return Err(MapError::field(
            &gp,
            "schema",
            format!("expected {GRAPH_SCHEMA:?}, got {:?}", doc.schema),
        ));
    }
    for (i, w) in doc.waypoints.iter().enumerate() {
        if w.id != i + 1 {
            return Err(MapError::field(
                &gp,
                format!("waypoints[{i}].id"),
                format!("expected {}, got {}", i + 1, w.id),
            ));
        }
    }
    let n = doc.waypoints.len();
    for (i, e) in doc.edges.iter().enumerate() {
        if e.a == 0 || e.b == 0 || e.a > n || e.b > n {
            return Err(MapError::field(
                &gp,
                format!("edges[{i}]"),
                format!("names waypoint {} or {}, but ids run 1..={n}", e.a, e.b),
            ));
        }
    }
    let grid = load_map(&dir.join(&doc.map.yaml))?;
    Ok((grid, doc))
}
