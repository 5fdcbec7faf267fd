//! Headless simulator of MLLM-Search (the paper's Gazebo stand-in, section V-A). So far: people
//! walking by the social force model around each other and the walls of an occupancy grid.

#![warn(missing_docs)]

pub mod social_force;
pub mod wall_field;
