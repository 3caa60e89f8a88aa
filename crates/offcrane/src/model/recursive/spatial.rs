//! Spatial algebra of the recursive algorithms (Featherstone, *Rigid Body
//! Dynamics Algorithms*, 2008, ch. 2): motion vectors m = (ω, v) and force
//! vectors f = (n, f) in body coordinates with their cross products and
//! their transforms across a joint, rigid-body inertias and the transform
//! Xᵀ I X of articulated inertias by 3×3 blocks, joint transforms and motion
//! subspaces, and rotations about a body axis kept as cosine and sine
//! ([`Turn`]). The conventions are those of [the module](super).

use nalgebra::{Matrix3, Matrix4, Matrix6, Vector3, Vector6};

use crate::kinematics::{rotation3, rotation3_cs, sin_cos, Axis};
use crate::model::bodies::JointKind;

/// A spatial motion vector (ω, v), body coordinates.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Motion {
    /// Angular part, rad/s (or rad/s²).
    pub w: Vector3<f64>,
    /// Linear part, m/s (or m/s²).
    pub v: Vector3<f64>,
}

/// A spatial force vector (n, f), body coordinates, moment about the origin.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Force {
    /// Moment, N·m.
    pub n: Vector3<f64>,
    /// Force, N.
    pub f: Vector3<f64>,
}

impl Motion {
    pub(super) fn scale(&self, s: f64) -> Motion {
        Motion { w: self.w * s, v: self.v * s }
    }
    pub(super) fn add(&self, o: &Motion) -> Motion {
        Motion { w: self.w + o.w, v: self.v + o.v }
    }
    /// Motion cross product m × m'.
    pub(super) fn cross(&self, o: &Motion) -> Motion {
        Motion { w: self.w.cross(&o.w), v: self.w.cross(&o.v) + self.v.cross(&o.w) }
    }
    /// Force cross product m ×* f.
    pub(super) fn cross_force(&self, f: &Force) -> Force {
        Force { n: self.w.cross(&f.n) + self.v.cross(&f.f), f: self.w.cross(&f.f) }
    }
    pub(super) fn dot(&self, f: &Force) -> f64 {
        self.w.dot(&f.n) + self.v.dot(&f.f)
    }
}

impl Force {
    pub(super) fn add(&self, o: &Force) -> Force {
        Force { n: self.n + o.n, f: self.f + o.f }
    }
    pub(super) fn sub(&self, o: &Force) -> Force {
        Force { n: self.n - o.n, f: self.f - o.f }
    }
}

/// Motion from parent to child coordinates for a joint with rotation `r`
/// (child → parent) and child origin `p` in parent coordinates.
#[inline(always)]
pub(super) fn motion_to_child(r: &Matrix3<f64>, p: &Vector3<f64>, m: &Motion) -> Motion {
    Motion { w: r.tr_mul(&m.w), v: r.tr_mul(&(m.v - p.cross(&m.w))) }
}

/// Force from child to parent coordinates.
#[inline(always)]
pub(super) fn force_to_parent(r: &Matrix3<f64>, p: &Vector3<f64>, f: &Force) -> Force {
    let ff = r * f.f;
    Force { n: r * f.n + p.cross(&ff), f: ff }
}

/// A rigid body's inertia in compact form: mass m, first moment h = m·c and
/// rotational inertia about the frame origin Ī.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(super) struct Inertia {
    m: f64,
    h: Vector3<f64>,
    i: Matrix3<f64>,
}

impl Inertia {
    pub(super) fn from_pseudo(h4: &Matrix4<f64>) -> Self {
        let j = h4.fixed_view::<3, 3>(0, 0).into_owned();
        Inertia {
            m: h4[(3, 3)],
            h: Vector3::new(h4[(0, 3)], h4[(1, 3)], h4[(2, 3)]),
            i: Matrix3::identity() * j.trace() - j,
        }
    }
    /// I·m.
    pub(super) fn apply(&self, a: &Motion) -> Force {
        Force { n: self.i * a.w + self.h.cross(&a.v), f: a.v * self.m - self.h.cross(&a.w) }
    }
}

pub(super) fn skew(v: &Vector3<f64>) -> Matrix3<f64> {
    Matrix3::new(0.0, -v.z, v.y, v.z, 0.0, -v.x, -v.y, v.x, 0.0)
}

impl Inertia {
    /// The 6×6 spatial inertia [[Ī, h̃], [h̃ᵀ, m·1]].
    pub(super) fn matrix(&self) -> Matrix6<f64> {
        let mut m = Matrix6::zeros();
        let h = skew(&self.h);
        m.fixed_view_mut::<3, 3>(0, 0).copy_from(&self.i);
        m.fixed_view_mut::<3, 3>(0, 3).copy_from(&h);
        m.fixed_view_mut::<3, 3>(3, 0).copy_from(&h.transpose());
        m.fixed_view_mut::<3, 3>(3, 3).copy_from(&(Matrix3::identity() * self.m));
        m
    }
}

pub(super) fn six(m: &Motion) -> Vector6<f64> {
    Vector6::new(m.w.x, m.w.y, m.w.z, m.v.x, m.v.y, m.v.z)
}

pub(super) fn force_of(v: &Vector6<f64>) -> Force {
    Force { n: Vector3::new(v[0], v[1], v[2]), f: Vector3::new(v[3], v[4], v[5]) }
}

pub(super) fn six_f(f: &Force) -> Vector6<f64> {
    Vector6::new(f.n.x, f.n.y, f.n.z, f.f.x, f.f.y, f.f.z)
}

/// The motion transform parent → child as a 6×6 matrix [[Rᵀ, 0], [−Rᵀ r̃, Rᵀ]]
/// (the reference for the block-wise [`inertia_to_parent`]).
#[cfg(test)]
pub(super) fn motion_matrix(r: &Matrix3<f64>, p: &Vector3<f64>) -> Matrix6<f64> {
    let e = r.transpose();
    let mut x = Matrix6::zeros();
    x.fixed_view_mut::<3, 3>(0, 0).copy_from(&e);
    x.fixed_view_mut::<3, 3>(3, 3).copy_from(&e);
    x.fixed_view_mut::<3, 3>(3, 0).copy_from(&(-e * skew(p)));
    x
}

/// p̃ M (p̃ x = p × x), column by column.
#[inline(always)]
pub(super) fn skew_mul(p: &Vector3<f64>, m: &Matrix3<f64>) -> Matrix3<f64> {
    Matrix3::from_columns(&[p.cross(&m.column(0)), p.cross(&m.column(1)), p.cross(&m.column(2))])
}

/// M p̃, row by row: a row mᵀ gives mᵀp̃ = −(p × m)ᵀ.
#[inline(always)]
pub(super) fn mul_skew(m: &Matrix3<f64>, p: &Vector3<f64>) -> Matrix3<f64> {
    let row = |k: usize| -p.cross(&m.row(k).transpose());
    Matrix3::from_rows(&[row(0).transpose(), row(1).transpose(), row(2).transpose()])
}

/// A joint rotation for the inertia transforms: a [`Turn`] where it is one.
#[derive(Debug, Clone, Copy)]
pub(super) enum Rotation<'a> {
    Turn(Turn),
    Matrix(&'a Matrix3<f64>),
    /// The identity, known beforehand: a joint whose placement does not
    /// rotate and that does not rotate itself (prismatic or rigid).
    Identity,
}

/// Whether all entries of `v` are zero, as `*v == Vector3::zeros()` (entry by
/// entry, so −0.0 counts as zero) without the iterator.
#[inline(always)]
pub(super) fn is_zero3(v: &Vector3<f64>) -> bool {
    v.x == 0.0 && v.y == 0.0 && v.z == 0.0
}

/// Whether `r` is the identity, as `*r == Matrix3::identity()` (entry by
/// entry) without the iterator.
#[inline(always)]
fn is_identity3(r: &Matrix3<f64>) -> bool {
    let m = r.as_slice();
    m[0] == 1.0
        && m[1] == 0.0
        && m[2] == 0.0
        && m[3] == 0.0
        && m[4] == 1.0
        && m[5] == 0.0
        && m[6] == 0.0
        && m[7] == 0.0
        && m[8] == 1.0
}

/// R M Rᵀ, skipped when R is the identity.
#[inline(always)]
pub(super) fn rotate_block(r: Rotation, m: &Matrix3<f64>) -> Matrix3<f64> {
    match r {
        Rotation::Turn(t) => t.similar(m),
        Rotation::Identity => *m,
        Rotation::Matrix(r) if is_identity3(r) => *m,
        Rotation::Matrix(r) => r * m * r.transpose(),
    }
}

/// Xᵀ I X for the motion transform X parent → child of a joint with
/// rotation `r` (child → parent) and translation `p`, by 3×3 blocks: with
/// I = [[A, B], [Bᵀ, C]] rotated to A' = RARᵀ, B' = RBRᵀ, C' = RCRᵀ,
/// the shift by p gives [[A' − B'p̃ − (B'p̃)ᵀ − p̃C'p̃, B' + p̃C'], [·ᵀ, C']].
#[inline]
pub(super) fn inertia_to_parent(r: Rotation, p: &Vector3<f64>, i: &Matrix6<f64>) -> Matrix6<f64> {
    let a = rotate_block(r, &i.fixed_view::<3, 3>(0, 0).into_owned());
    let b = rotate_block(r, &i.fixed_view::<3, 3>(0, 3).into_owned());
    let c = rotate_block(r, &i.fixed_view::<3, 3>(3, 3).into_owned());
    let (a, b) = if is_zero3(p) {
        (a, b)
    } else {
        let bp = mul_skew(&b, p);
        (a - bp - bp.transpose() - skew_mul(p, &mul_skew(&c, p)), b + skew_mul(p, &c))
    };
    let mut out = Matrix6::zeros();
    out.fixed_view_mut::<3, 3>(0, 0).copy_from(&a);
    out.fixed_view_mut::<3, 3>(0, 3).copy_from(&b);
    out.fixed_view_mut::<3, 3>(3, 0).copy_from(&b.transpose());
    out.fixed_view_mut::<3, 3>(3, 3).copy_from(&c);
    out
}

/// The component (0..6) of S = ±eⱼ and its sign, for a joint along a body axis.
pub(super) fn axis_component(kind: &JointKind) -> Option<(usize, f64)> {
    match *kind {
        JointKind::Fixed => None,
        JointKind::Revolute { axis, sign } => Some((axis.index(), sign)),
        JointKind::Prismatic { axis, sign } => Some((3 + axis.index(), sign)),
    }
}

/// The joint transform P·M(s) as rotation (child → parent) and child origin
/// in parent coordinates, from the placement split into rotation `pr`
/// (`None`: identity) and translation `pp`. Equals [`crate::model::bodies::Joint::pose`]
/// without the 4×4 products.
#[inline]
pub(super) fn joint_transform(
    pr: Option<&Matrix3<f64>>,
    pp: &Vector3<f64>,
    kind: &JointKind,
    s: f64,
) -> (Matrix3<f64>, Vector3<f64>) {
    let rotate = |m: Matrix3<f64>| pr.map_or(m, |p| p * m);
    match *kind {
        JointKind::Fixed => (pr.copied().unwrap_or_else(Matrix3::identity), *pp),
        JointKind::Revolute { axis, sign } => (rotate(rotation3(axis, sign * s)), *pp),
        JointKind::Prismatic { axis, sign } => {
            let mut d = Vector3::zeros();
            d[axis.index()] = sign * s;
            (pr.copied().unwrap_or_else(Matrix3::identity), pp + rotate(Matrix3::identity()) * d)
        }
    }
}

/// The motion subspace S of a joint along a body axis (zero when rigid).
#[inline]
pub(super) fn joint_axis(kind: &JointKind) -> Motion {
    let unit = |axis: Axis, sign: f64| {
        let mut e = Vector3::zeros();
        e[axis.index()] = sign;
        e
    };
    match *kind {
        JointKind::Fixed => Motion::default(),
        JointKind::Revolute { axis, sign } => Motion { w: unit(axis, sign), v: Vector3::zeros() },
        JointKind::Prismatic { axis, sign } => Motion { w: Vector3::zeros(), v: unit(axis, sign) },
    }
}

/// A rotation about a coordinate axis, kept as the axis and the angle's
/// cosine and sine. Products with it mix two rows or columns instead of
/// all three; each axis is written out, since stores to run-time indices
/// would stall the vector loads that follow.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(super) struct Turn {
    axis: Axis,
    c: f64,
    s: f64,
}

impl Turn {
    pub(super) fn new(axis: Axis, angle: f64) -> Self {
        let (s, c) = sin_cos(angle);
        Turn { axis, c, s }
    }
    pub(super) fn matrix(&self) -> Matrix3<f64> {
        rotation3_cs(self.axis, self.c, self.s)
    }
    /// M R: with R = [[c, −s], [s, c]] in the plane (i, j), column i
    /// becomes c·mᵢ + s·mⱼ and column j becomes c·mⱼ − s·mᵢ.
    #[inline(always)]
    pub(super) fn right_of(&self, m: &Matrix3<f64>) -> Matrix3<f64> {
        let (c, s) = (self.c, self.s);
        let (m0, m1, m2) = (m.column(0).into_owned(), m.column(1).into_owned(), m.column(2).into_owned());
        let cols = match self.axis {
            Axis::X => [m0, m1 * c + m2 * s, m2 * c - m1 * s],
            Axis::Y => [m0 * c - m2 * s, m1, m2 * c + m0 * s],
            Axis::Z => [m0 * c + m1 * s, m1 * c - m0 * s, m2],
        };
        Matrix3::from_columns(&cols)
    }
    /// R M Rᵀ.
    #[inline(always)]
    pub(super) fn similar(&self, m: &Matrix3<f64>) -> Matrix3<f64> {
        match self.axis {
            Axis::X => similar_in_plane::<1, 2, 0>(self.c, self.s, m),
            Axis::Y => similar_in_plane::<2, 0, 1>(self.c, self.s, m),
            Axis::Z => similar_in_plane::<0, 1, 2>(self.c, self.s, m),
        }
    }
    /// Rᵀ x.
    #[inline(always)]
    pub(super) fn tr_apply(&self, x: &Vector3<f64>) -> Vector3<f64> {
        let (c, s) = (self.c, self.s);
        match self.axis {
            Axis::X => Vector3::new(x.x, c * x.y + s * x.z, c * x.z - s * x.y),
            Axis::Y => Vector3::new(c * x.x - s * x.z, x.y, c * x.z + s * x.x),
            Axis::Z => Vector3::new(c * x.x + s * x.y, c * x.y - s * x.x, x.z),
        }
    }
}

/// R M Rᵀ for the rotation R by (c, s) in the plane (I, J) about axis K:
/// row and column K keep their K entry and turn their I, J entries, the
/// (I, J) block becomes R₂ M₂ R₂ᵀ. 24 products instead of 54.
#[inline(always)]
pub(super) fn similar_in_plane<const I: usize, const J: usize, const K: usize>(
    c: f64,
    s: f64,
    m: &Matrix3<f64>,
) -> Matrix3<f64> {
    let mut out = [[0.0; 3]; 3];
    out[K][K] = m[(K, K)];
    out[I][K] = c * m[(I, K)] - s * m[(J, K)];
    out[J][K] = s * m[(I, K)] + c * m[(J, K)];
    out[K][I] = c * m[(K, I)] - s * m[(K, J)];
    out[K][J] = s * m[(K, I)] + c * m[(K, J)];
    // R₂ M₂ first, then times R₂ᵀ.
    let (ii, ij) = (c * m[(I, I)] - s * m[(J, I)], c * m[(I, J)] - s * m[(J, J)]);
    let (ji, jj) = (s * m[(I, I)] + c * m[(J, I)], s * m[(I, J)] + c * m[(J, J)]);
    out[I][I] = c * ii - s * ij;
    out[I][J] = s * ii + c * ij;
    out[J][I] = c * ji - s * jj;
    out[J][J] = s * ji + c * jj;
    Matrix3::new(out[0][0], out[0][1], out[0][2], out[1][0], out[1][1], out[1][2], out[2][0], out[2][1], out[2][2])
}

#[cfg(test)]
mod tests {
    use super::*;

    use crate::kinematics::{rotation, translation};
    use crate::model::bodies::{Joint, Variable};

    #[test]
    fn joint_transform_equals_the_joint_pose() {
        let placements = [
            translation(&Vector3::new(0.3, -1.0, 2.0)),
            translation(&Vector3::new(0.3, -1.0, 2.0)) * rotation(Axis::Y, 0.7) * rotation(Axis::X, -0.2),
        ];
        for placement in placements {
            for axis in [Axis::X, Axis::Y, Axis::Z] {
                for kind in [
                    JointKind::Fixed,
                    JointKind::Revolute { axis, sign: -1.0 },
                    JointKind::Prismatic { axis, sign: 1.0 },
                ] {
                    let joint = Joint { placement, kind, variable: Variable::None };
                    let r = placement.fixed_view::<3, 3>(0, 0).into_owned();
                    let pr = (r != Matrix3::identity()).then_some(r);
                    let pp = placement.fixed_view::<3, 1>(0, 3).into_owned();
                    for s in [0.01, 1.3] {
                        let (jr, jp) = joint_transform(pr.as_ref(), &pp, &kind, s);
                        let pose = joint.pose(s);
                        assert!((jr - pose.fixed_view::<3, 3>(0, 0)).abs().max() < 1e-15);
                        assert!((jp - pose.fixed_view::<3, 1>(0, 3)).abs().max() < 1e-15);
                    }
                }
            }
        }
    }

    #[test]
    fn block_inertia_transforms_match_the_full_product() {
        let mut seed = 3u64;
        let mut rnd = || {
            seed = seed.wrapping_mul(6364136223846793005).wrapping_add(1442695040888963407);
            ((seed >> 11) as f64 / (1u64 << 53) as f64) * 2.0 - 1.0
        };
        for _ in 0..20 {
            let m = Matrix6::from_fn(|_, _| rnd());
            let i = m * m.transpose();
            let r = crate::kinematics::rotation(crate::kinematics::Axis::Z, rnd())
                * crate::kinematics::rotation(crate::kinematics::Axis::X, rnd());
            let r = r.fixed_view::<3, 3>(0, 0).into_owned();
            let turns = [Axis::X, Axis::Y, Axis::Z].map(|axis| Turn::new(axis, 3.0 * rnd()));
            for p in [Vector3::new(rnd(), rnd(), rnd()), Vector3::zeros()] {
                let x = motion_matrix(&r, &p);
                let full = x.transpose() * i * x;
                assert!((inertia_to_parent(Rotation::Matrix(&r), &p, &i) - full).abs().max() < 1e-12);
                for t in turns {
                    let x = motion_matrix(&t.matrix(), &p);
                    let full = x.transpose() * i * x;
                    assert!((inertia_to_parent(Rotation::Turn(t), &p, &i) - full).abs().max() < 1e-12);
                    // The turn's own products against the matrix it stands for.
                    let m = Matrix3::from_fn(|_, _| rnd());
                    let v = Vector3::new(rnd(), rnd(), rnd());
                    assert!((t.right_of(&m) - m * t.matrix()).abs().max() < 1e-15);
                    assert!((t.tr_apply(&v) - t.matrix().tr_mul(&v)).abs().max() < 1e-15);
                }
            }
        }
    }
}
