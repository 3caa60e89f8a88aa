//! Flexible members by the modified rigid finite element method (§3.2–3.4,
//! Wittbrodt, Adamiec-Wójcik & Wojciech 2006).
//!
//! A straight member of length L along a local axis is divided into n
//! segments of length l = L/n. Each segment carries one massless
//! spring-damping element (sde) at its middle; between them lie n + 1 rigid
//! finite elements (rfe): rfe 0 and rfe n are l/2 long, the others l. rfe 0
//! is fixed to the member's predecessor (or hinged to it, for the boom) and
//! has no coordinates of its own. rfe i ≥ 1 hangs from rfe i − 1 at the
//! i-th sde by the relative rotations Rx(φx)·Ry(φy)·Rz(φz) about its own
//! axes (3.5), (3.23), (3.25) — those of them the member bends or twists
//! about. Each rotation is one revolute joint of the tree; the first two of
//! a triple end in massless frames and the last carries the element.
//!
//! Each sde stores V = ½ Σⱼ cⱼ φⱼ² (3.12)–(3.14) and dissipates
//! D = ½ Σⱼ bⱼ φ̇ⱼ² (3.15)–(3.17), with cⱼ = EIⱼ/l for bending and GJ/l for
//! torsion, and bⱼ = τ cⱼ. Every rfe carries the mass and inertia of its
//! share of the member. n = 0 is the rigid member: one rfe of length L.

use nalgebra::{Matrix4, Vector3};

use crate::kinematics::{translation, Axis};
use crate::model::bodies::{Body, Joint, JointKind, PseudoInertia, Tree, TreeError, Variable};

/// Distribution of a member's mass across its section.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Section {
    /// Thin-walled tube of this radius, m: ∫(transverse)² dm = m R²/2 per axis.
    Tube(f64),
    /// Radius of gyration about both transverse axes, m.
    Gyration(f64),
}

/// One rotational spring-damper of an sde acting on one coordinate.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Spring {
    /// The coordinate (a relative rotation), index in q.
    pub coordinate: usize,
    /// Rotational stiffness c, N·m/rad.
    pub stiffness: f64,
    /// Rotational damping b, N·m·s/rad.
    pub damping: f64,
}

/// A member to be built.
#[derive(Debug, Clone, PartialEq)]
pub struct MemberSpec {
    /// Name, for the bodies.
    pub name: String,
    /// Parent body (None: the base {A}).
    pub parent: Option<usize>,
    /// Placement of the member frame in the parent's frame.
    pub placement: Matrix4<f64>,
    /// Joint of rfe 0 to the parent: rigid, or e.g. the boom's luffing hinge.
    pub root: (JointKind, Variable),
    /// The member's axis in its frame.
    pub axis: Axis,
    /// Length L, m.
    pub length: f64,
    /// Mass, kg, uniform along the length.
    pub mass: f64,
    /// Section.
    pub section: Section,
    /// Number of segments n (0: rigid).
    pub elements: usize,
    /// Rotational stiffness × length (EI or GJ, N·m²) about the local x, y
    /// and z axes; `None` about axes the member does not deform about.
    pub rigidity: [Option<f64>; 3],
    /// Damping time τ, s (b = τ c).
    pub damping_time: f64,
}

/// A built member: the rfe bodies and their springs.
#[derive(Debug, Clone, PartialEq)]
pub struct Member {
    /// Body index of rfe i (the body that carries its mass).
    pub elements: Vec<usize>,
    /// Position of rfe i's frame origin along the member axis, m.
    pub starts: Vec<f64>,
    /// The member axis.
    pub axis: Axis,
    /// The springs of the sdes.
    pub springs: Vec<Spring>,
}

impl Member {
    /// The rfe holding the point at member coordinates `p` (by its position
    /// along the axis) and the point in that rfe's frame.
    pub fn locate(&self, p: &Vector3<f64>) -> (usize, Vector3<f64>) {
        let s = p[self.axis.index()];
        let i = self.starts.iter().rposition(|&start| s >= start).unwrap_or(0);
        let mut local = *p;
        local[self.axis.index()] -= self.starts[i];
        (self.elements[i], local)
    }

    /// Body of the last rfe (the member's far end).
    pub fn last(&self) -> usize {
        *self.elements.last().expect("a member has at least one element")
    }
}

fn piece(mass: f64, axis: Axis, length: f64, section: Section) -> PseudoInertia {
    let r_g = match section {
        Section::Tube(r) => r / std::f64::consts::SQRT_2,
        Section::Gyration(r) => r,
    };
    PseudoInertia::uniform_member(mass, &Vector3::zeros(), axis, length, r_g)
}

/// Builds `spec` into `tree`, numbering its sde coordinates from
/// `*next_coordinate` (which it advances). A root joint with a coordinate
/// uses the index the caller put in `spec.root`.
pub fn build(tree: &mut Tree, spec: &MemberSpec, next_coordinate: &mut usize) -> Result<Member, TreeError> {
    let n = spec.elements;
    let l = if n == 0 { spec.length } else { spec.length / n as f64 };
    let lengths: Vec<f64> = (0..=n)
        .map(|i| {
            if n == 0 {
                spec.length
            } else if i == 0 || i == n {
                0.5 * l
            } else {
                l
            }
        })
        .collect();
    let per_length = spec.mass / spec.length;
    let mut unit = Vector3::zeros();
    unit[spec.axis.index()] = 1.0;

    let rfe0 = tree.add(Body {
        name: format!("{}[0]", spec.name),
        parent: spec.parent,
        joint: Joint { placement: spec.placement, kind: spec.root.0, variable: spec.root.1 },
        inertia: piece(per_length * lengths[0], spec.axis, lengths[0], spec.section),
    })?;
    let mut elements = vec![rfe0];
    let mut starts = vec![0.0];
    let mut springs = Vec::new();
    let axes: Vec<(Axis, f64)> =
        [Axis::X, Axis::Y, Axis::Z].into_iter().zip(spec.rigidity).filter_map(|(a, r)| r.map(|r| (a, r / l))).collect();
    for i in 1..=n {
        let start = starts[i - 1] + lengths[i - 1];
        let mut parent = elements[i - 1];
        let mut placement = translation(&(unit * lengths[i - 1]));
        for (j, &(axis, stiffness)) in axes.iter().enumerate() {
            let k = *next_coordinate;
            *next_coordinate += 1;
            let last = j + 1 == axes.len();
            let body = tree.add(Body {
                name: format!("{}[{i}].{:?}", spec.name, axis),
                parent: Some(parent),
                joint: Joint {
                    placement,
                    kind: JointKind::Revolute { axis, sign: 1.0 },
                    variable: Variable::Coordinate(k),
                },
                inertia: if last {
                    piece(per_length * lengths[i], spec.axis, lengths[i], spec.section)
                } else {
                    PseudoInertia::massless()
                },
            })?;
            springs.push(Spring { coordinate: k, stiffness, damping: spec.damping_time * stiffness });
            parent = body;
            placement = Matrix4::identity();
        }
        if axes.is_empty() {
            // A member that does not deform: its pieces are welded.
            parent = tree.add(Body {
                name: format!("{}[{i}]", spec.name),
                parent: Some(parent),
                joint: Joint::fixed(placement),
                inertia: piece(per_length * lengths[i], spec.axis, lengths[i], spec.section),
            })?;
        }
        elements.push(parent);
        starts.push(start);
    }
    Ok(Member { elements, starts, axis: spec.axis, springs })
}

#[cfg(test)]
mod cantilever_tests;
