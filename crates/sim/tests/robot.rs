//! The simulated robot: drives through the hospital along floor routes at up to 1 m/s, sees
//! people in its 90 degree, 6 m view but not through walls, and lets time pass while it thinks.

use mllm_search_map::bundle::GraphDocument;
use mllm_search_map::floorplan::Environment;
use mllm_search_map::grid::OccupancyGrid;
use mllm_search_map::tmg::{TmgParams, build_waypoint_graph};
use mllm_search_sim::itinerary::{Itinerary, Stay};
use mllm_search_sim::person::{Appearance, Person};
use mllm_search_sim::robot::{DriveOutcome, Pose, Robot, SimRobot};
use mllm_search_sim::world::World;

fn setup(person_at: (f64, f64)) -> (SimRobot, GraphDocument, OccupancyGrid) {
    let env = Environment::builtin("hospital").unwrap();
    let grid = env.rasterise(0.05);
    let graph = build_waypoint_graph(&grid, &env.regions, &TmgParams::default()).unwrap();
    let doc = GraphDocument::new("hospital", &graph, &env.objects);
    let nurse = Person::new(
        "Nurse Ito",
        Appearance {
            role: "nurse".into(),
            clothing: "blue scrubs".into(),
            accessories: vec!["glasses".into()],
        },
        Itinerary(vec![]),
        person_at,
    );
    let _ = Stay {
        region: String::new(),
        from: 0,
        to: 1,
        activity: String::new(),
        near: None,
    };
    let world = World::new(&grid, doc.clone(), vec![nurse], 600.0 * 60.0, 5);
    let start = doc
        .regions
        .iter()
        .find(|r| r.id == "main_lobby")
        .unwrap()
        .waypoints[0];
    let w = &doc.waypoints[start - 1];
    let robot = SimRobot::new(
        world,
        &grid,
        Pose {
            x: w.x,
            y: w.y,
            theta: 0.0,
        },
        600.0 * 60.0 + 1800.0,
        9,
    );
    (robot, doc, grid)
}

#[test]
fn drives_to_a_room_and_time_passes() {
    let (mut robot, doc, _) = setup((11.0, 19.0));
    let or = doc
        .regions
        .iter()
        .find(|r| r.id == "operating_room")
        .unwrap();
    let target = &doc.waypoints[or.waypoints[0] - 1];
    let t0 = robot.time_s();
    let start = robot.pose();
    let out = robot.drive_to(target.x, target.y, false);
    assert_eq!(out, DriveOutcome::Arrived);
    let p = robot.pose();
    assert!((p.x - target.x).hypot(p.y - target.y) < 0.2);
    let straight = (target.x - start.x).hypot(target.y - start.y);
    let driven = robot.odometry_m();
    assert!(
        driven >= straight * 0.99,
        "drove {driven:.1} m for a {straight:.1} m gap"
    );
    let elapsed = robot.time_s() - t0;
    assert!(
        elapsed >= driven / robot.max_speed - 0.1,
        "{elapsed:.1} s for {driven:.1} m"
    );
    robot.wait(12.0);
    assert!((robot.time_s() - t0 - elapsed - 12.0).abs() < 0.1);
    assert!(robot.trail.len() > 100);
}

#[test]
fn sees_people_ahead_but_not_behind_or_through_walls() {
    let (mut robot, _, _) = setup((0.0, 0.0));
    let p = robot.pose();
    // Put the person 3 m ahead, then 3 m behind.
    robot.world.people[0].body.pos = (p.x + 3.0 * p.theta.cos(), p.y + 3.0 * p.theta.sin());
    let seen = robot.observe();
    assert_eq!(seen.len(), 1, "ahead");
    assert!(!seen[0].appearance.role.is_empty());
    robot.world.people[0].body.pos = (p.x - 3.0 * p.theta.cos(), p.y - 3.0 * p.theta.sin());
    assert!(robot.observe().is_empty(), "behind");
    robot.world.people[0].body.pos = (p.x + 9.0 * p.theta.cos(), p.y + 9.0 * p.theta.sin());
    assert!(robot.observe().is_empty(), "out of range");
}

#[test]
fn stops_when_someone_comes_into_view() {
    let (mut robot, doc, _) = setup((0.0, 0.0));
    let or = doc
        .regions
        .iter()
        .find(|r| r.id == "operating_room")
        .unwrap();
    let target = &doc.waypoints[or.waypoints[0] - 1];
    robot.world.people[0].body.pos = (target.x, target.y - 0.5);
    match robot.drive_to(target.x, target.y, true) {
        DriveOutcome::PersonSeen(d) => assert_eq!(d[0].track, 0),
        other => panic!("expected to see the person, got {other:?}"),
    }
}

#[test]
fn walls_hide_people() {
    let (mut robot, doc, grid) = setup((0.0, 0.0));
    let p0 = robot.pose();
    let g = grid.geometry;
    let furniture = |x: f64, y: f64| {
        doc.objects
            .iter()
            .any(|o| o.object.blocks && o.object.footprint().contains(x, y))
    };
    let occupied = |x: f64, y: f64| {
        g.world_to_cell(x, y)
            .is_none_or(|(cx, cy)| !grid.is_free(cx, cy))
    };
    // Find a heading with a wall within 4 m and free floor behind it within the camera's range.
    let mut tested = 0;
    for k in 0..24 {
        let th = k as f64 * std::f64::consts::PI / 12.0;
        let (c, s) = (th.cos(), th.sin());
        let Some(wall) = (1..80)
            .map(|i| i as f64 * 0.05)
            .find(|&d| occupied(p0.x + d * c, p0.y + d * s))
        else {
            continue;
        };
        // Keep to pure walls: no furniture anywhere near the line (people leaning on furniture
        // are meant to be seen).
        let near_furniture = (0..=40).any(|i| {
            let d = wall + 0.8 * (i as f64 / 40.0 * 2.0 - 1.0);
            furniture(p0.x + d * c, p0.y + d * s)
        }) || doc.objects.iter().any(|o| {
            o.object.blocks
                && (o.object.x - (p0.x + wall * c)).hypot(o.object.y - (p0.y + wall * s)) < 1.5
        });
        if near_furniture {
            continue;
        }
        // Only a wall face, not the tip of a wall the ray clips: rays 3 degrees either side must
        // hit it too.
        let side = |dth: f64| {
            let (c2, s2) = ((th + dth).cos(), (th + dth).sin());
            (0..8).any(|i| {
                occupied(
                    p0.x + (wall - 0.1 + i as f64 * 0.05) * c2,
                    p0.y + (wall - 0.1 + i as f64 * 0.05) * s2,
                )
            })
        };
        if !side(0.05) || !side(-0.05) {
            continue;
        }
        let Some(behind) = (1..40)
            .map(|i| wall + 0.3 + i as f64 * 0.05)
            .find(|&d| d < 5.5 && !occupied(p0.x + d * c, p0.y + d * s))
        else {
            continue;
        };
        robot.set_heading(th);
        robot.world.people[0].body.pos = (p0.x + behind * c, p0.y + behind * s);
        assert!(
            robot.observe().is_empty(),
            "seen through the wall at heading {k}"
        );
        tested += 1;
    }
    assert!(tested > 0, "no wall found around the start");
}
