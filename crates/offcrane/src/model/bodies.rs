//! Bodies and joints: the crane as a kinematic tree rooted in the base {A}.
//!
//! Every body hangs from its parent (or from the base) by one joint:
//! T_body = T_parent · P · J(s), with P a constant placement and J(s) the
//! joint motion — a rotation or translation along a body axis by the joint
//! variable s. The variable is either a generalized coordinate qₖ or a
//! prescribed input (slew angle, a load slaved to the deck …). Joints with
//! several degrees of freedom (the three rotations Rx·Ry·Rz of a
//! spring-damping element) are chains of one-variable joints through
//! massless bodies (the articulated-body algorithm of `crate::model::recursive`
//! takes each such triple as one spherical step). The tree is plain data;
//! the algorithms that evaluate it live in `crate::model::trace` and
//! `crate::model::recursive`.

use nalgebra::{Matrix3, Matrix4, Vector3};

use crate::kinematics::{rotation_with_derivatives, Axis};

/// The pseudo-inertia matrix H = ∫ r̃ r̃ᵀ dm of a body in its own frame
/// (r̃ = [x, y, z, 1]ᵀ): the upper-left 3×3 block holds the second moments
/// ∫ r rᵀ dm (kg·m²), the last column m·r_C (kg·m), the corner m (kg).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PseudoInertia {
    /// The 4×4 matrix H.
    pub h: Matrix4<f64>,
}

impl PseudoInertia {
    /// A body with no mass (a frame in a chain of joints).
    pub fn massless() -> Self {
        PseudoInertia { h: Matrix4::zeros() }
    }

    /// From mass m (kg), centre of mass c (m) and the inertia tensor about
    /// the centre of mass I_C (kg·m²), using ∫ρρᵀdm = ½tr(I_C)·1 − I_C for
    /// the central second moments and the parallel-axis shift m·c·cᵀ.
    pub fn from_central(mass: f64, com: &Vector3<f64>, central: &Matrix3<f64>) -> Self {
        let second = Matrix3::identity() * (0.5 * central.trace()) - central + com * com.transpose() * mass;
        Self::from_moments(mass, com, &second)
    }

    /// From mass, centre of mass and the second moments ∫ r rᵀ dm about the
    /// frame origin.
    pub fn from_moments(mass: f64, com: &Vector3<f64>, second: &Matrix3<f64>) -> Self {
        let mut h = Matrix4::zeros();
        h.fixed_view_mut::<3, 3>(0, 0).copy_from(second);
        for i in 0..3 {
            h[(i, 3)] = mass * com[i];
            h[(3, i)] = mass * com[i];
        }
        h[(3, 3)] = mass;
        PseudoInertia { h }
    }

    /// A material point of mass m at `at`.
    pub fn point_mass(mass: f64, at: &Vector3<f64>) -> Self {
        Self::from_moments(mass, at, &(at * at.transpose() * mass))
    }

    /// A uniform straight member of mass m from `from` to `from + length·axis`
    /// whose cross-section has radius of gyration `r_g` about both
    /// transverse axes (∫ y'² dm = ∫ z'² dm = m·r_g² about the centre line).
    pub fn uniform_member(mass: f64, from: &Vector3<f64>, axis: Axis, length: f64, r_g: f64) -> Self {
        let mut e = Vector3::zeros();
        e[axis.index()] = 1.0;
        let mid = from + e * (0.5 * length);
        // Central second moments: m L²/12 along the axis, m r_g² across.
        let mut local = Matrix3::identity() * (mass * r_g * r_g);
        local[(axis.index(), axis.index())] = mass * length * length / 12.0;
        let second = local + mid * mid.transpose() * mass;
        Self::from_moments(mass, &mid, &second)
    }

    /// Mass, kg.
    pub fn mass(&self) -> f64 {
        self.h[(3, 3)]
    }

    /// Centre of mass in the body frame, m (origin for a massless body).
    pub fn centre_of_mass(&self) -> Vector3<f64> {
        let m = self.mass();
        if m == 0.0 {
            return Vector3::zeros();
        }
        Vector3::new(self.h[(0, 3)], self.h[(1, 3)], self.h[(2, 3)]) / m
    }

    /// Inertia tensor about the frame origin, kg·m²: tr(J)·1 − J with
    /// J = ∫ r rᵀ dm.
    pub fn inertia_about_origin(&self) -> Matrix3<f64> {
        let j = self.h.fixed_view::<3, 3>(0, 0).into_owned();
        Matrix3::identity() * j.trace() - j
    }

    /// Sum of two bodies in the same frame.
    pub fn add(&self, other: &PseudoInertia) -> PseudoInertia {
        PseudoInertia { h: self.h + other.h }
    }
}

/// What moves a joint.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Variable {
    /// The joint does not move.
    None,
    /// Generalized coordinate qₖ with this index.
    Coordinate(usize),
    /// Prescribed input with this index (value, rate and acceleration given
    /// at every instant).
    Input(usize),
}

/// The motion a joint allows.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum JointKind {
    /// No relative motion.
    Fixed,
    /// Rotation about a body axis by `sign`·s (rad).
    Revolute {
        /// Axis of rotation in the joint frame.
        axis: Axis,
        /// +1 or −1: the rotation angle is sign·s.
        sign: f64,
    },
    /// Translation along a body axis by `sign`·s (m).
    Prismatic {
        /// Direction of translation in the joint frame.
        axis: Axis,
        /// +1 or −1: the displacement is sign·s.
        sign: f64,
    },
}

/// A joint: constant placement P in the parent frame, then the joint motion.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Joint {
    /// Placement P of the joint frame in the parent's frame.
    pub placement: Matrix4<f64>,
    /// The motion.
    pub kind: JointKind,
    /// What drives the motion.
    pub variable: Variable,
}

impl Joint {
    /// A rigid connection at `placement`.
    pub fn fixed(placement: Matrix4<f64>) -> Self {
        Joint { placement, kind: JointKind::Fixed, variable: Variable::None }
    }

    /// J(s) = P·M(s) alone.
    pub fn pose(&self, s: f64) -> Matrix4<f64> {
        match self.kind {
            JointKind::Fixed => self.placement,
            JointKind::Revolute { axis, sign } => self.placement * crate::kinematics::rotation(axis, sign * s),
            JointKind::Prismatic { axis, sign } => {
                let mut m = self.placement;
                for i in 0..3 {
                    m[(i, 3)] += self.placement[(i, axis.index())] * sign * s;
                }
                m
            }
        }
    }

    /// J(s) = P·M(s) with dJ/ds and d²J/ds².
    pub fn transform(&self, s: f64) -> [Matrix4<f64>; 3] {
        match self.kind {
            JointKind::Fixed => [self.placement, Matrix4::zeros(), Matrix4::zeros()],
            JointKind::Revolute { axis, sign } => {
                let [r, d1, d2] = rotation_with_derivatives(axis, sign * s);
                [self.placement * r, self.placement * d1 * sign, self.placement * d2]
            }
            JointKind::Prismatic { axis, sign } => {
                let mut m = Matrix4::identity();
                let mut d1 = Matrix4::zeros();
                m[(axis.index(), 3)] = sign * s;
                d1[(axis.index(), 3)] = sign;
                [self.placement * m, self.placement * d1, Matrix4::zeros()]
            }
        }
    }
}

/// One body of the tree.
#[derive(Debug, Clone, PartialEq)]
pub struct Body {
    /// Name for messages and outputs.
    pub name: String,
    /// Parent body, or `None` for the base {A}.
    pub parent: Option<usize>,
    /// The joint to the parent.
    pub joint: Joint,
    /// Pseudo-inertia in the body frame.
    pub inertia: PseudoInertia,
}

/// A kinematic tree of bodies in topological order (parents before
/// children), rooted in the base frame {A}.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct Tree {
    bodies: Vec<Body>,
    coordinates: usize,
    inputs: usize,
    /// For each body, the coordinates its pose depends on, ascending.
    dependencies: Vec<Vec<usize>>,
}

/// Why a body cannot be added to a tree.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum TreeError {
    /// The parent index does not name an earlier body.
    #[error("body `{body}`: parent {parent} is not an earlier body")]
    BadParent {
        /// The body being added.
        body: String,
        /// The parent index given.
        parent: usize,
    },
    /// A coordinate index used twice.
    #[error("body `{body}`: coordinate {index} already drives another joint")]
    CoordinateReused {
        /// The body being added.
        body: String,
        /// The coordinate index.
        index: usize,
    },
}

impl Tree {
    /// An empty tree.
    pub fn new() -> Self {
        Self::default()
    }

    /// Adds a body and returns its index. Coordinates and inputs are
    /// numbered by the caller; the tree counts the highest index used.
    pub fn add(&mut self, body: Body) -> Result<usize, TreeError> {
        let index = self.bodies.len();
        let mut deps = match body.parent {
            None => Vec::new(),
            Some(p) if p < index => self.dependencies[p].clone(),
            Some(p) => return Err(TreeError::BadParent { body: body.name, parent: p }),
        };
        match body.joint.variable {
            Variable::Coordinate(k) => {
                if self.bodies.iter().any(|b| b.joint.variable == Variable::Coordinate(k)) {
                    return Err(TreeError::CoordinateReused { body: body.name, index: k });
                }
                deps.push(k);
                deps.sort_unstable();
                self.coordinates = self.coordinates.max(k + 1);
            }
            Variable::Input(i) => self.inputs = self.inputs.max(i + 1),
            Variable::None => {}
        }
        self.dependencies.push(deps);
        self.bodies.push(body);
        Ok(index)
    }

    /// The bodies in topological order.
    pub fn bodies(&self) -> &[Body] {
        &self.bodies
    }

    /// Number of generalized coordinates the tree uses.
    pub fn coordinate_count(&self) -> usize {
        self.coordinates
    }

    /// Number of prescribed inputs the tree uses.
    pub fn input_count(&self) -> usize {
        self.inputs
    }

    /// The coordinates body `b`'s pose depends on.
    pub fn dependencies(&self, b: usize) -> &[usize] {
        &self.dependencies[b]
    }

    /// Adds mass to body `b` (e.g. a locked sheave riding on its element).
    pub fn add_inertia(&mut self, b: usize, extra: &PseudoInertia) {
        let body = &mut self.bodies[b];
        body.inertia = body.inertia.add(extra);
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn pseudo_inertia_round_trips_the_inertia_tensor() {
        let com = Vector3::new(-2.5, 0.0, 3.0);
        let central = Matrix3::from_diagonal(&Vector3::new(4.0e5, 6.0e5, 6.0e5));
        let h = PseudoInertia::from_central(60_000.0, &com, &central);
        // Steiner: I_O = I_C + m(|c|² 1 − c cᵀ).
        let steiner = central + (Matrix3::identity() * com.norm_squared() - com * com.transpose()) * 60_000.0;
        assert!((h.inertia_about_origin() - steiner).abs().max() < 1e-6);
        assert_eq!(h.mass(), 60_000.0);
        assert!((h.centre_of_mass() - com).norm() < 1e-12);
    }

    #[test]
    fn uniform_rod_has_m_l_squared_over_three_about_its_end() {
        let h = PseudoInertia::uniform_member(22_000.0, &Vector3::zeros(), Axis::X, 40.0, 0.8);
        let i = h.inertia_about_origin();
        // About y at the foot: m L²/3 + m r_g².
        assert!((i[(1, 1)] - (22_000.0 * 1600.0 / 3.0 + 22_000.0 * 0.64)).abs() < 1e-6);
        // About the member's own axis: 2 m r_g².
        assert!((i[(0, 0)] - 2.0 * 22_000.0 * 0.64).abs() < 1e-6);
    }

    #[test]
    fn rejects_bad_parent_and_reused_coordinate() {
        let mut t = Tree::new();
        let j = Joint {
            placement: Matrix4::identity(),
            kind: JointKind::Revolute { axis: Axis::Y, sign: 1.0 },
            variable: Variable::Coordinate(0),
        };
        let body = |parent| Body { name: "b".into(), parent, joint: j, inertia: PseudoInertia::massless() };
        t.add(body(None)).unwrap();
        assert!(matches!(t.add(body(Some(5))), Err(TreeError::BadParent { .. })));
        assert!(matches!(t.add(body(Some(0))), Err(TreeError::CoordinateReused { .. })));
    }
}
