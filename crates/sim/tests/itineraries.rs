//! People follow their itineraries through the built-in hospital: at a time inside a stay they
//! are in that stay's region, and the same seed gives the same walk.

use mllm_search_map::bundle::GraphDocument;
use mllm_search_map::floorplan::Environment;
use mllm_search_map::tmg::{TmgParams, build_waypoint_graph};
use mllm_search_sim::itinerary::{Itinerary, Stay};
use mllm_search_sim::person::{Appearance, Person};
use mllm_search_sim::world::World;

fn world(seed: u64) -> World {
    let env = Environment::builtin("hospital").unwrap();
    let grid = env.rasterise(0.05);
    let graph = build_waypoint_graph(&grid, &env.regions, &TmgParams::default()).unwrap();
    let doc = GraphDocument::new("hospital", &graph, &env.objects);
    let stay = |region: &str, from: u32, to: u32, near: Option<&str>| Stay {
        region: region.into(),
        from,
        to,
        activity: String::new(),
        near: near.map(String::from),
    };
    let lobby = doc
        .regions
        .iter()
        .find(|r| r.id == "main_lobby")
        .unwrap()
        .waypoints[0];
    let start = (doc.waypoints[lobby - 1].x, doc.waypoints[lobby - 1].y);
    let surgeon = Person::new(
        "Dr. Rivera",
        Appearance {
            role: "doctor".into(),
            clothing: "green scrubs".into(),
            accessories: vec!["glasses".into()],
        },
        Itinerary(vec![
            stay("main_lobby", 480, 482, None),
            stay("operating_room", 482, 540, None),
            stay("staff_lounge", 540, 600, Some("sofa")),
        ]),
        start,
    );
    let nurse = Person::new(
        "Nurse Ito",
        Appearance {
            role: "nurse".into(),
            clothing: "blue scrubs".into(),
            accessories: vec![],
        },
        Itinerary(vec![stay("patient_ward", 480, 600, Some("bed"))]),
        start,
    );
    World::new(&grid, doc, vec![surgeon, nurse], 480.0 * 60.0, seed)
}

fn region_of(w: &World, i: usize) -> Option<String> {
    let p = w.people[i].body.pos;
    w.doc
        .regions
        .iter()
        .find(|r| r.polygons.iter().any(|poly| poly.contains(p.0, p.1)))
        .map(|r| r.id.clone())
}

#[test]
fn people_are_where_their_itineraries_say() {
    let mut w = world(7);
    w.people
        .iter()
        .for_each(|p| p.itinerary.validate().unwrap());
    w.run_until(500.0 * 60.0);
    assert_eq!(
        region_of(&w, 0).as_deref(),
        Some("operating_room"),
        "surgeon at 08:20 is at {:?}",
        w.people[0].body.pos
    );
    assert_eq!(
        region_of(&w, 1).as_deref(),
        Some("patient_ward"),
        "nurse at 08:20 is at {:?}",
        w.people[1].body.pos
    );
    w.run_until(560.0 * 60.0);
    assert_eq!(
        region_of(&w, 0).as_deref(),
        Some("staff_lounge"),
        "surgeon at 09:20 is at {:?}",
        w.people[0].body.pos
    );
    // Standing people stay put.
    let before = w.people[1].body.pos;
    w.run_until(570.0 * 60.0);
    let after = w.people[1].body.pos;
    assert!((before.0 - after.0).hypot(before.1 - after.1) < 0.2);
}

#[test]
fn the_same_seed_gives_the_same_episode() {
    let (mut a, mut b) = (world(3), world(3));
    a.run_until(490.0 * 60.0);
    b.run_until(490.0 * 60.0);
    for (p, q) in a.people.iter().zip(&b.people) {
        assert_eq!(p.body, q.body);
    }
}

#[test]
fn bad_itineraries_are_named() {
    let it = Itinerary(vec![
        Stay {
            region: "a".into(),
            from: 600,
            to: 660,
            activity: String::new(),
            near: None,
        },
        Stay {
            region: "b".into(),
            from: 630,
            to: 700,
            activity: String::new(),
            near: None,
        },
    ]);
    let e = it.validate().unwrap_err();
    assert!(e.contains("10:30") && e.contains("11:00"), "{e}");
}
