//! The social force model on small floor plans: people reach their goals at about their desired
//! speed, keep off the walls, and pass each other in a corridor without overlapping.

use std::path::Path;

use mllm_search_map::floorplan::Environment;
use mllm_search_sim::social_force::{
    Pedestrian, SocialForceParams, pedestrian_force, pedestrian_potential, step,
};
use mllm_search_sim::wall_field::WallField;

fn corridor(width: f64) -> WallField {
    let text = format!(
        "schema_version: 1\nname: corridor\noutline: [[0,0],[20,0],[20,{width}],[0,{width}]]\nwalls:\n  - points: [[0,0],[20,0],[20,{width}],[0,{width}],[0,0]]\nregions: []\n"
    );
    WallField::new(
        &Environment::parse(Path::new("corridor.yaml"), &text)
            .unwrap()
            .rasterise(0.05),
    )
}

#[test]
fn a_person_walks_to_the_goal_at_about_desired_speed() {
    let walls = corridor(3.0);
    let p = SocialForceParams::default();
    let mut people = vec![Pedestrian {
        goal: Some((18.0, 1.5)),
        ..Pedestrian::new((2.0, 1.5))
    }];
    let mut t = 0.0;
    while (people[0].pos.0 - 18.0).abs() > 0.1 && t < 30.0 {
        step(&mut people, &[], &walls, &p);
        t += p.dt;
    }
    assert!(
        (people[0].pos.0 - 18.0).abs() <= 0.1,
        "did not arrive: {:?}",
        people[0].pos
    );
    // 16 m at 1.3 m/s is 12.3 s; acceleration and slowing down at the end add a little.
    assert!((12.0..15.0).contains(&t), "took {t:.1} s");
}

#[test]
fn people_keep_off_the_walls() {
    let walls = corridor(2.0);
    let p = SocialForceParams::default();
    // Aimed diagonally at the wall.
    let mut people = vec![Pedestrian {
        goal: Some((18.0, 0.0)),
        ..Pedestrian::new((2.0, 1.0))
    }];
    let mut closest = f64::INFINITY;
    for _ in 0..400 {
        step(&mut people, &[], &walls, &p);
        closest = closest.min(walls.distance(people[0].pos.0, people[0].pos.1));
    }
    assert!(
        closest > 0.2,
        "came within {closest:.2} m of a wall centre line"
    );
    // Without the wall term the same walk runs into the wall: the check above can fail.
    let off = SocialForceParams { u0: 0.0, ..p };
    let mut people = vec![Pedestrian {
        goal: Some((18.0, 0.0)),
        ..Pedestrian::new((2.0, 1.0))
    }];
    let mut closest = f64::INFINITY;
    for _ in 0..400 {
        step(&mut people, &[], &walls, &off);
        closest = closest.min(walls.distance(people[0].pos.0, people[0].pos.1));
    }
    assert!(
        closest < 0.2,
        "without walls the person should reach the wall, got {closest:.2} m"
    );
}

#[test]
fn two_people_pass_each_other_in_a_corridor() {
    let walls = corridor(3.0);
    let p = SocialForceParams::default();
    let mut people = vec![
        Pedestrian {
            goal: Some((18.0, 1.55)),
            ..Pedestrian::new((2.0, 1.5))
        },
        Pedestrian {
            goal: Some((2.0, 1.45)),
            ..Pedestrian::new((18.0, 1.5))
        },
    ];
    let mut min_gap = f64::INFINITY;
    for _ in 0..600 {
        step(&mut people, &[], &walls, &p);
        let d = (people[0].pos.0 - people[1].pos.0).hypot(people[0].pos.1 - people[1].pos.1);
        min_gap = min_gap.min(d);
    }
    assert!(min_gap > 0.4, "bodies came within {min_gap:.2} m");
    // Without repulsion they would walk through each other.
    let off = SocialForceParams { v0: 0.0, ..p };
    let mut ghosts = vec![
        Pedestrian {
            goal: Some((18.0, 1.55)),
            ..Pedestrian::new((2.0, 1.5))
        },
        Pedestrian {
            goal: Some((2.0, 1.45)),
            ..Pedestrian::new((18.0, 1.5))
        },
    ];
    let mut ghost_gap = f64::INFINITY;
    for _ in 0..600 {
        step(&mut ghosts, &[], &walls, &off);
        ghost_gap = ghost_gap
            .min((ghosts[0].pos.0 - ghosts[1].pos.0).hypot(ghosts[0].pos.1 - ghosts[1].pos.1));
    }
    assert!(
        ghost_gap < 0.4,
        "the repulsion test must be able to fail ({ghost_gap:.2})"
    );
    assert!(
        people[0].pos.0 > 17.0 && people[1].pos.0 < 3.0,
        "both arrive: {:?}",
        (people[0].pos, people[1].pos)
    );
}

#[test]
fn repulsion_points_away_and_fades_with_distance() {
    let p = SocialForceParams::default();
    let near = pedestrian_force(&p, (0.5, 0.0), (0.0, 0.0));
    let far = pedestrian_force(&p, (2.0, 0.0), (0.0, 0.0));
    assert!(near.0 > 0.0 && near.1.abs() < 1e-6);
    assert!(near.0 > 10.0 * far.0);
}

#[test]
fn closed_form_force_is_minus_the_potential_gradient() {
    let p = SocialForceParams::default();
    let h = 1e-5;
    for (r, vb) in [
        ((0.8, 0.3), (0.0, 0.0)),
        ((1.2, -0.4), (1.1, 0.2)),
        ((-0.6, 0.9), (-0.3, 1.2)),
        ((2.0, 0.1), (-1.3, 0.0)),
    ] {
        let f = pedestrian_force(&p, r, vb);
        let gx = (pedestrian_potential(&p, (r.0 + h, r.1), vb)
            - pedestrian_potential(&p, (r.0 - h, r.1), vb))
            / (2.0 * h);
        let gy = (pedestrian_potential(&p, (r.0, r.1 + h), vb)
            - pedestrian_potential(&p, (r.0, r.1 - h), vb))
            / (2.0 * h);
        assert!(
            (f.0 + gx).abs() < 1e-5 && (f.1 + gy).abs() < 1e-5,
            "r {r:?} vb {vb:?}: {f:?} vs {:?}",
            (-gx, -gy)
        );
    }
}

#[test]
fn same_start_same_walk() {
    let walls = corridor(3.0);
    let p = SocialForceParams::default();
    let make = || {
        vec![
            Pedestrian {
                goal: Some((18.0, 1.5)),
                ..Pedestrian::new((2.0, 1.0))
            },
            Pedestrian {
                goal: Some((2.0, 1.0)),
                ..Pedestrian::new((18.0, 2.0))
            },
        ]
    };
    let (mut a, mut b) = (make(), make());
    for _ in 0..300 {
        step(&mut a, &[], &walls, &p);
        step(&mut b, &[], &walls, &p);
    }
    assert_eq!(a, b);
}
