//! Headless simulator of MLLM-Search (the paper's Gazebo stand-in, section V-A). So far: people
//! who follow their itineraries through a building, walking by the social force model around
//! each other and the walls of an occupancy grid; seeded and deterministic.

#![warn(missing_docs)]

pub mod episode;
pub mod grid_astar;
pub mod itinerary;
pub mod metrics;
pub mod person;
pub mod robot;
pub mod social_force;
pub mod wall_field;
pub mod world;
