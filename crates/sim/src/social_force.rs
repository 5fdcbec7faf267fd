//! The social force model of Helbing & Molnar (1995), "Social force model for pedestrian
//! dynamics", with the parameter values common simulators use: relaxation time 0.5 s, desired
//! speed about 1.3 m/s (capped at 1.3 times), pedestrian repulsion V0 = 2.1 m^2/s^2 with range
//! sigma = 0.3 m over an elliptical potential with step time 2 s, a 200 degree field of view with
//! weight 0.5 behind, body radius 0.3 m.
//!
//! Walls: the 1995 wall term (U0 = 10 m^2/s^2, R = 0.2 m on the centre's distance) pushes back
//! 5.3 m/s^2 at the middle of a 0.9 m door, twice the driving force, so nobody could enter a
//! hospital room. We use the body-edge form of Helbing, Farkas & Vicsek (2000),
//! A exp((r - d) / B), with A = 5 m/s^2 and B = 0.1 m: people stop about 0.37 m from a wall they
//! walk at, pass 0.9 m doors, and the force stays soft enough for 0.05 s steps.
//!
//! Each step: f = (v0 e - v) / tau + sum_b w(f_ab) f_ab + f_wall, v += f dt (speed capped),
//! x += v dt (semi-implicit Euler). To keep walkers from stalling where the driving and wall
//! forces cancel (the model's known local minima, worst in doorways), the wall force loses its
//! component against the walking direction when the walker follows a route planned on the floor
//! grid with room for a body (`walkable_route`), where that component is never needed to keep
//! people out of walls.

use serde::{Deserialize, Serialize};

use crate::wall_field::WallField;

/// Model parameters.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct SocialForceParams {
    /// Relaxation time tau, s.
    pub tau: f64,
    /// Pedestrian repulsion strength V0, m^2/s^2.
    pub v0: f64,
    /// Pedestrian repulsion range sigma, m.
    pub sigma: f64,
    /// Step time of the elliptical potential, s.
    pub step_time: f64,
    /// Wall repulsion at contact A, m/s^2.
    pub u0: f64,
    /// Wall repulsion range B, m.
    pub r: f64,
    /// Field of view, degrees.
    pub fov_deg: f64,
    /// Weight of forces from outside the field of view.
    pub out_of_view: f64,
    /// Cap on speed as a multiple of the desired speed.
    pub max_speed_factor: f64,
    /// Integration step, s.
    pub dt: f64,
}

impl Default for SocialForceParams {
    fn default() -> SocialForceParams {
        SocialForceParams {
            tau: 0.5,
            v0: 2.1,
            sigma: 0.3,
            step_time: 2.0,
            u0: 5.0,
            r: 0.1,
            fov_deg: 200.0,
            out_of_view: 0.5,
            max_speed_factor: 1.3,
            dt: 0.05,
        }
    }
}

/// One walking person.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Pedestrian {
    /// Position, m.
    pub pos: (f64, f64),
    /// Velocity, m/s.
    pub vel: (f64, f64),
    /// Where they walk to (the next point of their route); `None` stands still.
    pub goal: Option<(f64, f64)>,
    /// Desired speed v0, m/s.
    pub desired_speed: f64,
    /// Body radius, m.
    pub radius: f64,
    /// Whether `goal` is the end of the walk (slow down there) or a point on the way.
    pub goal_is_final: bool,
    /// Whether the straight line to `goal` is known to have room for the body (a route planned
    /// on the floor grid); only then may walls not push the walker back.
    pub walkable_route: bool,
}

impl Pedestrian {
    /// A person standing at `pos` with the model's usual desired speed and radius.
    pub fn new(pos: (f64, f64)) -> Pedestrian {
        Pedestrian {
            pos,
            vel: (0.0, 0.0),
            goal: None,
            desired_speed: 1.3,
            radius: 0.3,
            goal_is_final: true,
            walkable_route: false,
        }
    }
}

fn potential(p: &SocialForceParams, r: (f64, f64), vb: (f64, f64)) -> f64 {
    // Semi-minor axis b of the ellipse through a's position around b's next step.
    let speed = vb.0.hypot(vb.1);
    let step = speed * p.step_time;
    let (ex, ey) = if speed > 1e-9 {
        (vb.0 / speed, vb.1 / speed)
    } else {
        (0.0, 0.0)
    };
    let d1 = r.0.hypot(r.1);
    let d2 = (r.0 - step * ex).hypot(r.1 - step * ey);
    let b2 = ((d1 + d2).powi(2) - step * step).max(0.0);
    let b = b2.sqrt() / 2.0;
    p.v0 * (-b / p.sigma).exp()
}

/// The pedestrian potential V_ab(r) = V0 exp(-b / sigma), for checking [`pedestrian_force`].
pub fn pedestrian_potential(p: &SocialForceParams, r: (f64, f64), vb: (f64, f64)) -> f64 {
    potential(p, r, vb)
}

/// Repulsive force f_ab = -grad V_ab(b(r)) on a pedestrian at offset `r = x_a - x_b` from one
/// moving with `vb`, in closed form: with d1 = |r|, d2 = |r - s e| and s the step length,
/// 2b = sqrt((d1 + d2)^2 - s^2) and grad b = (d1 + d2) / (4 b) (r / d1 + (r - s e) / d2).
pub fn pedestrian_force(p: &SocialForceParams, r: (f64, f64), vb: (f64, f64)) -> (f64, f64) {
    let speed = vb.0.hypot(vb.1);
    let step = speed * p.step_time;
    let (ex, ey) = if speed > 1e-9 {
        (vb.0 / speed, vb.1 / speed)
    } else {
        (0.0, 0.0)
    };
    let d1 = r.0.hypot(r.1);
    let q = (r.0 - step * ex, r.1 - step * ey);
    let d2 = q.0.hypot(q.1);
    if d1 < 1e-9 || d2 < 1e-9 {
        return (0.0, 0.0);
    }
    let sum = d1 + d2;
    let b = ((sum * sum - step * step).max(0.0)).sqrt() / 2.0;
    if b < 1e-9 {
        return (0.0, 0.0);
    }
    let k = p.v0 / p.sigma * (-b / p.sigma).exp() * sum / (4.0 * b);
    (k * (r.0 / d1 + q.0 / d2), k * (r.1 / d1 + q.1 / d2))
}

/// A body that pushes people but is not moved by them (the robot): position and velocity.
pub type Body = ((f64, f64), (f64, f64));

/// Advances all pedestrians by one step `p.dt`. The robot and other non-walking bodies can be
/// passed as `obstacles` (position, velocity) that push people but are not moved.
pub fn step(
    people: &mut [Pedestrian],
    obstacles: &[Body],
    walls: &WallField,
    p: &SocialForceParams,
) {
    let cos_half = (p.fov_deg.to_radians() / 2.0).cos();
    let forces: Vec<(f64, f64)> = (0..people.len())
        .map(|a| {
            let me = &people[a];
            let mut f = (0.0, 0.0);
            let mut heading = (0.0, 0.0);
            if let Some(g) = me.goal {
                let (dx, dy) = (g.0 - me.pos.0, g.1 - me.pos.1);
                let d = dx.hypot(dy);
                let e = if d > 1e-9 {
                    (dx / d, dy / d)
                } else {
                    (0.0, 0.0)
                };
                heading = e;
                // Slow down on arrival at the last point instead of orbiting it.
                let v0 = if me.goal_is_final {
                    me.desired_speed * (d / 0.5).min(1.0)
                } else {
                    me.desired_speed
                };
                f.0 += (v0 * e.0 - me.vel.0) / p.tau;
                f.1 += (v0 * e.1 - me.vel.1) / p.tau;
            } else {
                f.0 -= me.vel.0 / p.tau;
                f.1 -= me.vel.1 / p.tau;
            }
            let others = people
                .iter()
                .enumerate()
                .filter(|(b, _)| *b != a)
                .map(|(_, o)| (o.pos, o.vel))
                .chain(obstacles.iter().copied());
            for (pos, vel) in others {
                let r = (me.pos.0 - pos.0, me.pos.1 - pos.1);
                // Beyond 3 m the potential is below 1e-4 of its peak: skip the pair.
                if r.0.hypot(r.1) > 3.0 {
                    continue;
                }
                let fab = pedestrian_force(p, r, vel);
                // In view when the source lies ahead of the walking direction.
                let to_source = (-r.0, -r.1);
                let n = to_source.0.hypot(to_source.1).max(1e-9);
                let in_view = heading == (0.0, 0.0)
                    || (heading.0 * to_source.0 + heading.1 * to_source.1) / n >= cos_half;
                let w = if in_view { 1.0 } else { p.out_of_view };
                f.0 += w * fab.0;
                f.1 += w * fab.1;
            }
            // Wall repulsion A exp((r - d) / B) on the centre's distance d from the nearest wall.
            // On a walkable route the part that would push the walker back is dropped: such routes
            // run over cells with room for a body, and at a door the nearest wall points are the
            // jambs ahead, whose push would otherwise stop everyone in the doorway. Walls still
            // push sideways, which centres people in doors and corridors.
            let d = walls.distance(me.pos.0, me.pos.1);
            let away = walls.away(me.pos.0, me.pos.1);
            let mag = p.u0 * ((me.radius - d) / p.r).exp();
            let mut fw = (mag * away.0, mag * away.1);
            let back = fw.0 * heading.0 + fw.1 * heading.1;
            if me.walkable_route && back < 0.0 {
                fw = (fw.0 - back * heading.0, fw.1 - back * heading.1);
            }
            f.0 += fw.0;
            f.1 += fw.1;
            f
        })
        .collect();
    for (me, f) in people.iter_mut().zip(forces) {
        me.vel.0 += f.0 * p.dt;
        me.vel.1 += f.1 * p.dt;
        let vmax = me.desired_speed * p.max_speed_factor;
        let s = me.vel.0.hypot(me.vel.1);
        if s > vmax {
            me.vel = (me.vel.0 * vmax / s, me.vel.1 * vmax / s);
        }
        me.pos.0 += me.vel.0 * p.dt;
        me.pos.1 += me.vel.1 * p.dt;
    }
}
