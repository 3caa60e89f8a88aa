//! The crane as a picture: the centre lines of its members and the paths
//! of its ropes in {0} at one state, for views and animations (the GUI's
//! crane view, mode shapes). Plain data: points as `[x, y, z]` in metres.

use nalgebra::Vector3;

use crate::kinematics::{apply, rigid_inverse};
use crate::model::forces::rope::{Rope, RopeState};

use super::CraneModel;

/// A point in {0}, m.
pub type Point = [f64; 3];

fn point(v: &Vector3<f64>) -> Point {
    [v.x, v.y, v.z]
}

/// The structure's points at one state: what a deformation scale factor
/// scales. Rope paths end at the hook (the same in the deformed and the
/// undeformed structure).
#[derive(Debug, Clone, PartialEq, Default)]
pub struct Structure {
    /// Pedestal centre line, from its foot (the base {A}) to the slew
    /// bearing, through the joints of its elements.
    pub pedestal: Vec<Point>,
    /// The king (slewing part) as a closed outline: slew bearing centre,
    /// boom foot pin, A-frame foot.
    pub king: [Point; 3],
    /// A-frame centre line, from its foot on the king to its apex.
    pub a_frame: Vec<Point>,
    /// Boom centre line, from the foot pin to its far end.
    pub boom: Vec<Point>,
    /// Boom tip sheave.
    pub tip: Point,
    /// Shock absorber sheave, at its stroke.
    pub sheave: Point,
    /// Hoist rope path: drum, guide sheave, shock absorber sheave, guide
    /// sheave, tip sheave, hook.
    pub hoist_path: Vec<Point>,
    /// Luffing rope path: drum, A-frame apex, boom bridle.
    pub luffing_path: Vec<Point>,
}

impl Structure {
    /// `self` with its displacement from `rest` multiplied by `scale`:
    /// rest + scale·(self − rest), point by point (the usual deformation
    /// scale of a structural view; exact for the small rotations of the
    /// elastic members).
    pub fn scaled_from(&self, rest: &Structure, scale: f64) -> Structure {
        let p = |a: &Point, b: &Point| -> Point { std::array::from_fn(|i| b[i] + scale * (a[i] - b[i])) };
        let line = |a: &[Point], b: &[Point]| a.iter().zip(b).map(|(a, b)| p(a, b)).collect::<Vec<_>>();
        Structure {
            pedestal: line(&self.pedestal, &rest.pedestal),
            king: std::array::from_fn(|i| p(&self.king[i], &rest.king[i])),
            a_frame: line(&self.a_frame, &rest.a_frame),
            boom: line(&self.boom, &rest.boom),
            tip: p(&self.tip, &rest.tip),
            sheave: p(&self.sheave, &rest.sheave),
            hoist_path: line(&self.hoist_path, &rest.hoist_path),
            luffing_path: line(&self.luffing_path, &rest.luffing_path),
        }
    }
}

/// A rope's state as drawn.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct RopeDrawing {
    /// Number of falls of each span of the path.
    pub falls: Vec<f64>,
    /// Tension of one line, N.
    pub tension: f64,
    /// Slack: unstretched length in excess of the path length, m (0 when
    /// the rope is taut). A view draws a slack rope sagging by about this.
    pub slack: f64,
}

impl RopeDrawing {
    fn new(rope: &Rope, s: &RopeState) -> Self {
        RopeDrawing {
            falls: rope.falls.clone(),
            tension: s.tension,
            slack: if s.tension > 0.0 { 0.0 } else { (s.unstretched - s.length).max(0.0) },
        }
    }

    /// Whether the rope carries tension.
    pub fn is_taut(&self) -> bool {
        self.tension > 0.0
    }
}

/// The crane, its load and the deck under it at one instant, in {0}, m:
/// the structure as it is (flexible members deformed) and as it would be
/// undeformed at the same luffing angle, slewing angle and base position,
/// so that a view can draw the deformation to any scale
/// ([`Drawing::structure_scaled`]).
#[derive(Debug, Clone, PartialEq, Default)]
pub struct Drawing {
    /// Time, s.
    pub t: f64,
    /// The structure as it is.
    pub structure: Structure,
    /// The structure with every element joint's deformation set to zero.
    pub undeformed: Structure,
    /// Hoist rope.
    pub hoist: RopeDrawing,
    /// Luffing rope.
    pub luffing: RopeDrawing,
    /// Shock absorber stroke, m (0 when locked).
    pub stroke: f64,
    /// Hook and load (the load is a material point at the hook).
    pub hook: Point,
    /// Deck point under the hook, in the load's resting plane (where the
    /// load rests, while it rests).
    pub deck_point: Point,
    /// Axes of the supply vessel's frame {D} in {0} (unit vectors).
    pub deck_axes: [Point; 3],
    /// Origin of {D} in {0}.
    pub deck_origin: Point,
    /// The load's resting point in {D}, m (its z is the deck's level).
    pub resting_point: Point,
}

impl Drawing {
    /// The structure with its deformation multiplied by `scale` (1: as it
    /// is, 0: undeformed).
    pub fn structure_scaled(&self, scale: f64) -> Structure {
        if scale == 1.0 {
            self.structure.clone()
        } else {
            self.structure.scaled_from(&self.undeformed, scale)
        }
    }

    /// Corners (in {0}) of a patch of deck in the resting plane, centred
    /// on the resting point: ±`half_length` along {D}'s x and
    /// ±`half_width` along its y, m.
    pub fn deck_corners(&self, half_length: f64, half_width: f64) -> [Point; 4] {
        let [ex, ey, ez] = self.deck_axes;
        let (o, r) = (self.deck_origin, self.resting_point);
        let at = |dx: f64, dy: f64| -> Point {
            let (lx, ly, lz) = (r[0] + dx, r[1] + dy, r[2]);
            std::array::from_fn(|i| o[i] + ex[i] * lx + ey[i] * ly + ez[i] * lz)
        };
        [
            at(-half_length, -half_width),
            at(half_length, -half_width),
            at(half_length, half_width),
            at(-half_length, half_width),
        ]
    }

    /// Every point of the drawing (e.g. for a view's extent).
    pub fn points(&self) -> impl Iterator<Item = &Point> {
        let s = &self.structure;
        s.pedestal
            .iter()
            .chain(&s.king)
            .chain(&s.a_frame)
            .chain(&s.boom)
            .chain(&s.hoist_path)
            .chain(&s.luffing_path)
            .chain([&self.hook, &self.deck_point])
    }
}

impl CraneModel {
    /// The crane drawn at (t, y) ([`Drawing`]): the structure as it is and
    /// undeformed, the ropes' tension and slack, the hook, and the deck
    /// under it. Two evaluations of the model's kinematics (recursive
    /// formulation); afterwards [`CraneModel::last`] is the evaluation at
    /// (t, y), and the next right-hand side evaluates afresh.
    pub fn drawing(&mut self, t: f64, y: &[f64]) -> Drawing {
        let pass = self.pass().recursive();
        self.evaluate_as(pass, t, y);
        let e = self.ws.last;
        let structure = self.structure_points();
        // The same state with every sde rotation (and its rate) zero.
        let lay = self.crane.layout;
        let mut rest = y.to_vec();
        for i in (0..lay.tree).filter(|&i| i != lay.psi && Some(i) != lay.stroke) {
            rest[i] = 0.0;
            rest[lay.n + i] = 0.0;
        }
        self.evaluate_as(pass, t, &rest);
        let undeformed = self.structure_points();
        // `last` is the state's evaluation again; the caches are not.
        self.ws.last = e;
        self.ws.last_valid = false;

        let deck = Self::frame_motion(&self.given.vessel, t, false);
        let local = apply(&rigid_inverse(&deck.pose), &e.load_position);
        let under = apply(&deck.pose, &Vector3::new(local.x, local.y, self.given.resting_point.z));
        let axis = |c: usize| point(&deck.pose.fixed_view::<3, 1>(0, c).into_owned());
        Drawing {
            t,
            structure,
            undeformed,
            hoist: RopeDrawing::new(&self.crane.hoist_rope, &e.hoist),
            luffing: RopeDrawing::new(&self.crane.luffing_rope, &e.luffing),
            stroke: e.stroke,
            hook: point(&e.load_position),
            deck_point: point(&under),
            deck_axes: [axis(0), axis(1), axis(2)],
            deck_origin: point(&apply(&deck.pose, &Vector3::zeros())),
            resting_point: point(&self.given.resting_point),
        }
    }

    /// The lumped rope's nodes below the first (the path's last point) and
    /// the hook, at the last evaluation's state (none without nodes).
    fn rope_nodes_and_hook(&self) -> Vec<Point> {
        let lay = self.crane.layout;
        if lay.rope_nodes == 0 {
            return Vec::new();
        }
        let y = &self.ws.last_y;
        let at = |i: usize| point(&Vector3::new(y[i], y[i + 1], y[i + 2]));
        (1..lay.rope_nodes).map(|s| at(lay.rope + 3 * s)).chain(std::iter::once(at(lay.load))).collect()
    }

    /// The structure's points from the recursive cache and the rope
    /// buffers of the last evaluation.
    fn structure_points(&self) -> Structure {
        let crane = &self.crane;
        let origin = |b: usize| point(&self.ws.recursive.pose(b).1);
        let at = |(b, local): (usize, Vector3<f64>)| point(&self.ws.recursive.point_position(b, &local));
        let member = |i: usize| {
            let mut pts: Vec<Point> = crane.members[i].elements.iter().map(|&b| origin(b)).collect();
            pts.push(at(crane.member_ends[i]));
            pts
        };
        let hoist = &self.ws.hoist.pos;
        Structure {
            pedestal: member(0),
            king: [
                at((crane.king, Vector3::zeros())),
                origin(crane.members[2].elements[0]),
                origin(crane.members[1].elements[0]),
            ],
            a_frame: member(1),
            boom: member(2),
            tip: at(crane.tip),
            sheave: point(&hoist[2]),
            // With a lumped rope, its nodes and the hook after the path.
            hoist_path: hoist.iter().map(point).chain(self.rope_nodes_and_hook()).collect(),
            luffing_path: self.ws.luffing.pos.iter().map(point).collect(),
        }
    }
}
