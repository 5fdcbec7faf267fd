//! The comparison baselines of section V-E: each chooses the next region from a user model (the
//! location probabilities of [`crate::probabilities`]); the robot then drives the shortest path.

pub mod hmm;
pub mod mdp;
pub mod random_walk;
