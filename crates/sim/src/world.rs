//! The simulated world: a waypoint map, its wall field, and people following itineraries, stepped
//! in fixed time steps. The same seed and inputs give the same episode, bit for bit.

use mllm_search_map::bundle::GraphDocument;
use mllm_search_map::grid::OccupancyGrid;
use rand::rngs::ChaCha8Rng;
use rand::{RngExt, SeedableRng};

use crate::person::{Person, pick_spot};
use crate::social_force::{Body, SocialForceParams, step};
use crate::wall_field::WallField;

/// A building with people in it.
pub struct World {
    /// The waypoint map (graph, regions, objects).
    pub doc: GraphDocument,
    /// Wall distances for the social force model.
    pub walls: WallField,
    /// Everyone in the building.
    pub people: Vec<Person>,
    /// Simulated time, seconds since midnight.
    pub time_s: f64,
    /// Model parameters.
    pub params: SocialForceParams,
    /// Every person's positions, one every half second, for traces and pictures.
    pub trails: Vec<Vec<(f64, f64)>>,
    steps: u64,
    rng: ChaCha8Rng,
    adjacency: Vec<Vec<(usize, u64)>>,
    nav: NavGrid,
    /// Range of seconds between a staying person's moves to another spot of the same region
    /// (near the same kind of object when the stay names one); (0, 0) keeps them still.
    pub shift_every_s: (f64, f64),
}

/// A grid of where a body fits, for routing people along the floor: the waypoint graph's edges
/// only promise a clear line between two points, not room for shoulders, and a person standing
/// next to furniture may see no waypoint at all.
struct NavGrid {
    x0: f64,
    y0: f64,
    cell: f64,
    cols: usize,
    rows: usize,
    free: Vec<bool>,
    scratch: std::cell::RefCell<crate::grid_astar::Scratch>,
}

/// Side of a routing cell, m.
const NAV_CELL: f64 = 0.1;
/// Least wall clearance of a routing cell, m: a little under a body radius, so that the
/// narrowest doors stay open; the social force keeps people off the walls.
const NAV_CLEARANCE: f64 = 0.25;

impl NavGrid {
    fn new(grid: &OccupancyGrid, walls: &WallField) -> NavGrid {
        let g = grid.geometry;
        let (w, h) = g.extent();
        let (cols, rows) = (
            (w / NAV_CELL).ceil() as usize,
            (h / NAV_CELL).ceil() as usize,
        );
        let (x0, y0) = (g.origin.x, g.origin.y);
        let mut free = vec![false; cols * rows];
        for r in 0..rows {
            for c in 0..cols {
                let (x, y) = (
                    x0 + (c as f64 + 0.5) * NAV_CELL,
                    y0 + (r as f64 + 0.5) * NAV_CELL,
                );
                free[r * cols + c] = walls.distance(x, y) >= NAV_CLEARANCE;
            }
        }
        NavGrid {
            x0,
            y0,
            cell: NAV_CELL,
            cols,
            rows,
            free,
            scratch: Default::default(),
        }
    }

    fn centre(&self, i: usize) -> (f64, f64) {
        (
            self.x0 + ((i % self.cols) as f64 + 0.5) * self.cell,
            self.y0 + ((i / self.cols) as f64 + 0.5) * self.cell,
        )
    }

    fn nearest_free(&self, p: (f64, f64)) -> Option<usize> {
        let fx = (p.0 - self.x0) / self.cell;
        let fy = (p.1 - self.y0) / self.cell;
        mllm_search_map::nearest_cell::nearest_cell(self.cols, self.rows, (fx, fy), |x, y| {
            self.free[y * self.cols + x]
        })
        .map(|(x, y)| y * self.cols + x)
    }

    /// Corner cells of a shortest 8-connected walkable path (A*), then `to`; `None` when the two
    /// ends are not connected.
    fn route(&self, from: (f64, f64), to: (f64, f64)) -> Option<Vec<(f64, f64)>> {
        let (a, b) = (self.nearest_free(from)?, self.nearest_free(to)?);
        let cells = {
            let mut scratch = self.scratch.borrow_mut();
            crate::grid_astar::astar(&self.free, self.cols, self.rows, a, b, &mut scratch)?
        };
        // Keep the corners of the path (where its direction changes) and its last cell, so that
        // the straight walks between kept points stay on walkable cells.
        let mut out: Vec<(f64, f64)> = Vec::new();
        for k in 1..cells.len() {
            let last = k + 1 == cells.len();
            let turn = !last && {
                let (p, q, r) = (cells[k - 1] as i64, cells[k] as i64, cells[k + 1] as i64);
                q - p != r - q
            };
            if turn || last {
                out.push(self.centre(cells[k]));
            }
        }
        out.push(to);
        Some(out)
    }
}

impl World {
    /// A world at `start_s` seconds since midnight; `seed` drives every random choice.
    pub fn new(
        grid: &OccupancyGrid,
        doc: GraphDocument,
        people: Vec<Person>,
        start_s: f64,
        seed: u64,
    ) -> World {
        let mut adjacency = vec![Vec::new(); doc.waypoints.len()];
        for e in &doc.edges {
            let mm = (e.length * 1000.0) as u64;
            adjacency[e.a - 1].push((e.b - 1, mm));
            adjacency[e.b - 1].push((e.a - 1, mm));
        }
        let walls = WallField::new(grid);
        let nav = NavGrid::new(grid, &walls);
        let trails = people.iter().map(|p| vec![p.body.pos]).collect();
        World {
            walls,
            doc,
            people,
            time_s: start_s,
            params: SocialForceParams::default(),
            trails,
            steps: 0,
            rng: ChaCha8Rng::seed_from_u64(seed),
            adjacency,
            nav,
            shift_every_s: (240.0, 600.0),
        }
    }

    fn nearest_waypoint(&self, p: (f64, f64)) -> usize {
        self.doc
            .waypoints
            .iter()
            .enumerate()
            .min_by(|a, b| {
                (a.1.x - p.0)
                    .hypot(a.1.y - p.1)
                    .total_cmp(&(b.1.x - p.0).hypot(b.1.y - p.1))
            })
            .map_or(0, |(i, _)| i)
    }

    /// A walking route: on the floor grid when it connects the two points, else over the
    /// waypoint graph (which the map build makes connected through every door).
    pub(crate) fn route(&self, from: (f64, f64), to: (f64, f64)) -> (Vec<(f64, f64)>, bool) {
        match self.nav.route(from, to) {
            Some(r) => (r, true),
            None => (self.graph_route(from, to), false),
        }
    }

    /// Waypoint positions from near `from` to near `to` over the waypoint graph, then `to`.
    fn graph_route(&self, from: (f64, f64), to: (f64, f64)) -> Vec<(f64, f64)> {
        let (a, b) = (self.nearest_waypoint(from), self.nearest_waypoint(to));
        let path = pathfinding::prelude::dijkstra(&a, |&n| self.adjacency[n].clone(), |&n| n == b)
            .map(|(p, _)| p)
            .unwrap_or_default();
        let mut out: Vec<(f64, f64)> = path
            .iter()
            .map(|&i| (self.doc.waypoints[i].x, self.doc.waypoints[i].y))
            .collect();
        out.push(to);
        out
    }

    /// Length of the shortest walkable route between two points on the floor grid, metres
    /// (straight-line distance when they are not connected).
    pub fn geodesic_m(&self, from: (f64, f64), to: (f64, f64)) -> f64 {
        match self.nav.route(from, to) {
            Some(route) => {
                let mut last = from;
                let mut len = 0.0;
                for p in route {
                    len += (p.0 - last.0).hypot(p.1 - last.1);
                    last = p;
                }
                len
            }
            None => (to.0 - from.0).hypot(to.1 - from.1),
        }
    }

    /// Advances the world by one step of `params.dt` seconds; `robot` pushes people.
    pub fn step(&mut self, robot: Option<Body>) {
        self.time_s += self.params.dt;
        let minute = self.time_s / 60.0;
        for i in 0..self.people.len() {
            let stay = self.people[i].itinerary.stay_at(minute);
            let settled = self.people[i].route.len() <= 1;
            let shift = stay.is_some()
                && stay == self.people[i].stay
                && settled
                && self.time_s >= self.people[i].next_shift_s;
            if stay != self.people[i].stay || shift {
                self.people[i].stay = stay;
                let (lo, hi) = self.shift_every_s;
                self.people[i].next_shift_s = if hi > 0.0 {
                    self.time_s + self.rng.random_range(lo..hi.max(lo + 1.0))
                } else {
                    f64::INFINITY
                };
                if let Some(s) = stay {
                    let st = self.people[i].itinerary.0[s].clone();
                    if let Some(spot) =
                        pick_spot(&self.doc, &st.region, st.near.as_deref(), &mut self.rng)
                    {
                        let (route, walkable) = self.route(self.people[i].body.pos, spot);
                        self.people[i].route = route.into();
                        self.people[i].body.walkable_route = walkable;
                    }
                }
            }
            let p = &mut self.people[i];
            while p.route.len() > 1 {
                let g = p.route[0];
                if (g.0 - p.body.pos.0).hypot(g.1 - p.body.pos.1) < 0.5 {
                    p.route.pop_front();
                } else {
                    break;
                }
            }
            p.body.goal = p.route.front().copied();
            p.body.goal_is_final = p.route.len() <= 1;
        }
        let mut bodies: Vec<_> = self.people.iter().map(|p| p.body.clone()).collect();
        let obstacles: Vec<Body> = robot.into_iter().collect();
        step(&mut bodies, &obstacles, &self.walls, &self.params);
        for (p, b) in self.people.iter_mut().zip(bodies) {
            p.body = b;
        }
        self.steps += 1;
        if self.steps.is_multiple_of(10) {
            for (t, p) in self.trails.iter_mut().zip(&self.people) {
                t.push(p.body.pos);
            }
        }
    }

    /// Runs until `time_s` reaches `until_s`.
    pub fn run_until(&mut self, until_s: f64) {
        while self.time_s + 1e-9 < until_s {
            self.step(None);
        }
    }
}
