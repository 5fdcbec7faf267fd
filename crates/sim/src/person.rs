//! People who follow their itineraries: at each new stay they pick a spot in the stay's region
//! (next to an object of the kind the stay names, else a random safe spot), route to it over the
//! waypoint graph, and walk the route by the social force model.

use std::collections::VecDeque;

use mllm_search_map::bundle::GraphDocument;
use rand::RngExt;
use rand::rngs::ChaCha8Rng;
use serde::{Deserialize, Serialize};

use crate::itinerary::Itinerary;
use crate::social_force::Pedestrian;

/// What a camera can see of a person (never their identity).
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Appearance {
    /// Role as it shows ("doctor", "nurse", "visitor").
    pub role: String,
    /// Clothing ("green scrubs", "white lab coat").
    pub clothing: String,
    /// Accessories ("glasses", "stethoscope").
    #[serde(default)]
    pub accessories: Vec<String>,
}

/// A simulated person.
#[derive(Clone, Debug, PartialEq)]
pub struct Person {
    /// Name (ground truth for metrics, not visible to the robot).
    pub name: String,
    /// What the camera sees.
    pub appearance: Appearance,
    /// What they really do.
    pub itinerary: Itinerary,
    /// Their body in the social force model.
    pub body: Pedestrian,
    /// Points still to walk through.
    pub route: VecDeque<(f64, f64)>,
    /// Stay being carried out.
    pub stay: Option<usize>,
    /// When they next shift to another spot of the region they stay in (seconds since
    /// midnight): people at a stay do not stand still for an hour.
    pub next_shift_s: f64,
}

impl Person {
    /// A person standing at `pos`.
    pub fn new(
        name: &str,
        appearance: Appearance,
        itinerary: Itinerary,
        pos: (f64, f64),
    ) -> Person {
        Person {
            name: name.into(),
            appearance,
            itinerary,
            body: Pedestrian::new(pos),
            route: VecDeque::new(),
            stay: None,
            next_shift_s: f64::INFINITY,
        }
    }

    /// Region id of the current stay.
    pub fn region(&self) -> Option<&str> {
        self.stay.map(|i| self.itinerary.0[i].region.as_str())
    }
}

/// Where to stand for a stay: next to a random object of the named kind in the region (0.8 m in
/// front of it, towards the region's nearest waypoint), else at a random waypoint of the region.
pub fn pick_spot(
    doc: &GraphDocument,
    region: &str,
    near: Option<&str>,
    rng: &mut ChaCha8Rng,
) -> Option<(f64, f64)> {
    let r = doc.regions.iter().find(|r| r.id == region)?;
    let wps: Vec<(f64, f64)> = r
        .waypoints
        .iter()
        .map(|&id| (doc.waypoints[id - 1].x, doc.waypoints[id - 1].y))
        .collect();
    if wps.is_empty() {
        return None;
    }
    if let Some(label) = near {
        let objs: Vec<(f64, f64)> = doc
            .objects
            .iter()
            .filter(|o| o.region.as_deref() == Some(region) && o.object.label == label)
            .map(|o| (o.object.x, o.object.y))
            .collect();
        if !objs.is_empty() {
            let (ox, oy) = objs[rng.random_range(0..objs.len())];
            let (wx, wy) = wps
                .iter()
                .copied()
                .min_by(|a, b| {
                    (a.0 - ox)
                        .hypot(a.1 - oy)
                        .total_cmp(&(b.0 - ox).hypot(b.1 - oy))
                })
                .expect("non-empty");
            let d = (wx - ox).hypot(wy - oy);
            let t = if d > 1e-9 { (0.8 / d).min(1.0) } else { 0.0 };
            return Some((ox + (wx - ox) * t, oy + (wy - oy) * t));
        }
    }
    Some(wps[rng.random_range(0..wps.len())])
}
