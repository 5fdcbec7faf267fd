//! Map generation from sensors (section IV-A of the paper): what the robot builds before it
//! searches. Simulated sensors ([`scene`], [`lidar`], [`depth_camera`]) stand in for the
//! robot's; [`og_slam`] turns lidar scans and noisy odometry into an occupancy grid;
//! [`semantic_map`] turns segmented RGB-D frames into a 2D semantic map with object instances
//! (S-SLAM); [`segmentation`] and [`od_vlm`] label the images; [`survey`] drives the mapping
//! tour.

#![warn(missing_docs)]

/// What can go wrong on a mapping tour.
#[derive(Debug, thiserror::Error)]
pub enum MappingError {
    /// The building's map could not be read or built.
    #[error(transparent)]
    Map(#[from] mllm_search_map::MapError),
    /// The object-detection model failed.
    #[error("object detection: {0}")]
    Detection(#[from] mllm_search_mllm::MllmError),
    /// The segmenter failed.
    #[error("segmentation: {0}")]
    Segmentation(#[from] segmentation::SegmentationError),
}

pub mod depth_camera;
pub mod lidar;
pub mod object_eval;
pub mod od_vlm;
pub mod og_slam;
pub mod scene;
pub mod segmentation;
pub mod semantic_map;
pub mod survey;
