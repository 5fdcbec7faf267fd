//! Map Generation Subsystem (MGS) of MLLM-Search, section IV-A of the paper.
//!
//! From an occupancy grid (a ROS map or a rasterised floor plan) it builds the topological
//! waypoint graph M_top (TMG, eq. 3-4) and renders the waypoint map M_wp that is the MLLM's
//! visual prompt (WVPG). One algorithm per module.

#![warn(missing_docs)]

pub mod bresenham;
pub mod bridge;
pub mod bundle;
pub mod components;
pub mod edt;
pub mod error;
pub mod floorplan;
pub mod grid;
pub mod kmeans;
pub mod nearest_cell;
pub mod polygon;
pub mod regions;
pub mod ros;
pub mod tmg;
pub mod union_find;
pub mod wvpg;
pub mod wvpg_text;

pub use error::MapError;
pub use grid::{Cell, GridGeometry, OccupancyGrid, Origin};
