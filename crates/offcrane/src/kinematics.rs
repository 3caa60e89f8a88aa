//! Homogeneous transformations and their time derivatives.
//!
//! A point with local coordinates r̃ = [x, y, z, 1]ᵀ in a frame whose pose is
//! the 4×4 matrix T has coordinates T·r̃ in the reference frame (3.4). A
//! [`Motion4`] carries T together with Ṫ and T̈, and composes by the product
//! rule, so that the pose of the crane base, of the slewing part and of every
//! body comes with exact first and second time derivatives.

use nalgebra::{Matrix3, Matrix4, Vector3, Vector4};

/// A coordinate axis of a frame.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Axis {
    /// The x axis.
    X,
    /// The y axis.
    Y,
    /// The z axis.
    Z,
}

impl Axis {
    /// Index 0, 1 or 2.
    pub fn index(self) -> usize {
        match self {
            Axis::X => 0,
            Axis::Y => 1,
            Axis::Z => 2,
        }
    }
}

/// Pure translation Trans(v).
pub fn translation(v: &Vector3<f64>) -> Matrix4<f64> {
    let mut m = Matrix4::identity();
    m[(0, 3)] = v.x;
    m[(1, 3)] = v.y;
    m[(2, 3)] = v.z;
    m
}

/// Rotation about `axis` by `angle` (rad) and its first and second
/// derivatives with respect to the angle, as homogeneous matrices.
pub fn rotation_with_derivatives(axis: Axis, angle: f64) -> [Matrix4<f64>; 3] {
    // dR/dθ = R(θ + π/2) restricted to the rotation plane; d²R/dθ² = −R in it.
    let (s, c) = angle.sin_cos();
    let (i, j) = plane(axis);
    let mut d1 = Matrix4::zeros();
    let mut d2 = Matrix4::zeros();
    d1[(i, i)] = -s;
    d1[(i, j)] = -c;
    d1[(j, i)] = c;
    d1[(j, j)] = -s;
    d2[(i, i)] = -c;
    d2[(i, j)] = s;
    d2[(j, i)] = -s;
    d2[(j, j)] = -c;
    [rotation(axis, angle), d1, d2]
}

/// The plane (i, j) a rotation about `axis` turns: R = [[c, −s], [s, c]] there.
fn plane(axis: Axis) -> (usize, usize) {
    match axis {
        Axis::X => (1, 2),
        Axis::Y => (2, 0),
        Axis::Z => (0, 1),
    }
}

/// (sin x, cos x). For |x| ≤ 0.025 rad — the relative rotations of the
/// spring-damping elements, about 10⁻³ rad — by their Taylor series,
/// inlined: the first omitted terms, x⁹/9! and x¹⁰/10!, are below 1.1·10⁻²⁰,
/// under a thousandth of the last bit of the result. Larger angles go to
/// the library's `sin_cos`. The flexible crane's right-hand side takes 38
/// of these per evaluation; the library call was a quarter of its forward
/// pass.
#[inline(always)]
pub fn sin_cos(x: f64) -> (f64, f64) {
    if x.abs() > 0.025 {
        return x.sin_cos();
    }
    let x2 = x * x;
    // Horner in x² with the coefficients ±1/n! as multiplications.
    let s = x * (1.0 + x2 * (-1.0 / 6.0 + x2 * (1.0 / 120.0 + x2 * (-1.0 / 5040.0))));
    let c = 1.0 + x2 * (-0.5 + x2 * (1.0 / 24.0 + x2 * (-1.0 / 720.0 + x2 * (1.0 / 40_320.0))));
    (s, c)
}

/// The 3×3 rotation about `axis` by `angle` (rad).
pub fn rotation3(axis: Axis, angle: f64) -> Matrix3<f64> {
    let (s, c) = sin_cos(angle);
    rotation3_cs(axis, c, s)
}

/// The 3×3 rotation about `axis` by the angle with cosine `c` and sine `s`.
#[inline(always)]
pub fn rotation3_cs(axis: Axis, c: f64, s: f64) -> Matrix3<f64> {
    // Written out per axis: stores to run-time indices would stall the
    // vector loads that follow.
    match axis {
        Axis::X => Matrix3::new(1.0, 0.0, 0.0, 0.0, c, -s, 0.0, s, c),
        Axis::Y => Matrix3::new(c, 0.0, s, 0.0, 1.0, 0.0, -s, 0.0, c),
        Axis::Z => Matrix3::new(c, -s, 0.0, s, c, 0.0, 0.0, 0.0, 1.0),
    }
}

/// Rotation about `axis` by `angle` (rad).
pub fn rotation(axis: Axis, angle: f64) -> Matrix4<f64> {
    let (s, c) = angle.sin_cos();
    let (i, j) = plane(axis);
    let mut r = Matrix4::identity();
    r[(i, i)] = c;
    r[(i, j)] = -s;
    r[(j, i)] = s;
    r[(j, j)] = c;
    r
}

/// Inverse of a rigid homogeneous transformation (rotation part orthonormal).
pub fn rigid_inverse(t: &Matrix4<f64>) -> Matrix4<f64> {
    let r = t.fixed_view::<3, 3>(0, 0).transpose();
    let p = -(r * t.fixed_view::<3, 1>(0, 3));
    let mut m = Matrix4::identity();
    m.fixed_view_mut::<3, 3>(0, 0).copy_from(&r);
    m.fixed_view_mut::<3, 1>(0, 3).copy_from(&p);
    m
}

/// Homogeneous coordinates [x, y, z, 1] of a point.
pub fn point(v: &Vector3<f64>) -> Vector4<f64> {
    Vector4::new(v.x, v.y, v.z, 1.0)
}

/// Applies a homogeneous matrix (or a derivative of one) to a point given
/// in local coordinates, returning the first three components.
pub fn apply(m: &Matrix4<f64>, r: &Vector3<f64>) -> Vector3<f64> {
    let v = m * point(r);
    Vector3::new(v.x, v.y, v.z)
}

/// A time-dependent homogeneous transformation with its first and second
/// time derivatives: (T, Ṫ, T̈).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Motion4 {
    /// The pose T.
    pub pose: Matrix4<f64>,
    /// Ṫ, 1/s (translation column in m/s).
    pub velocity: Matrix4<f64>,
    /// T̈, 1/s² (translation column in m/s²).
    pub acceleration: Matrix4<f64>,
}

impl Motion4 {
    /// A frame at rest in the pose `pose`.
    pub fn fixed(pose: Matrix4<f64>) -> Self {
        Motion4 { pose, velocity: Matrix4::zeros(), acceleration: Matrix4::zeros() }
    }

    /// The identity at rest.
    pub fn identity() -> Self {
        Self::fixed(Matrix4::identity())
    }

    /// A translation p(t) with velocity ṗ and acceleration p̈.
    pub fn translation(p: &Vector3<f64>, v: &Vector3<f64>, a: &Vector3<f64>) -> Self {
        let mut vel = Matrix4::zeros();
        let mut acc = Matrix4::zeros();
        for i in 0..3 {
            vel[(i, 3)] = v[i];
            acc[(i, 3)] = a[i];
        }
        Motion4 { pose: translation(p), velocity: vel, acceleration: acc }
    }

    /// A rotation about `axis` by θ(t) with rate θ̇ and acceleration θ̈.
    pub fn rotation(axis: Axis, angle: f64, rate: f64, accel: f64) -> Self {
        let [r, d1, d2] = rotation_with_derivatives(axis, angle);
        Motion4 { pose: r, velocity: d1 * rate, acceleration: d2 * (rate * rate) + d1 * accel }
    }

    /// The product self·other with the product rule:
    /// (AB)˙ = ȦB + AḂ, (AB)¨ = ÄB + 2ȦḂ + AB̈.
    pub fn then(&self, other: &Motion4) -> Motion4 {
        Motion4 {
            pose: self.pose * other.pose,
            velocity: self.velocity * other.pose + self.pose * other.velocity,
            acceleration: self.acceleration * other.pose
                + 2.0 * self.velocity * other.velocity
                + self.pose * other.acceleration,
        }
    }

    /// Position, velocity and acceleration of a point fixed in the moving
    /// frame at local coordinates `r`, m, m/s, m/s².
    pub fn point(&self, r: &Vector3<f64>) -> (Vector3<f64>, Vector3<f64>, Vector3<f64>) {
        (apply(&self.pose, r), apply(&self.velocity, r), apply(&self.acceleration, r))
    }

    /// The same motion frozen at its current pose (rates zeroed).
    pub fn frozen(&self) -> Motion4 {
        Motion4::fixed(self.pose)
    }
}

/// Serde for a point or vector as an array `[x, y, z]`.
pub(crate) mod vec3 {
    use nalgebra::Vector3;
    use serde::{Deserialize, Deserializer, Serialize, Serializer};

    /// `v` as `[x, y, z]`.
    pub fn serialize<S: Serializer>(v: &Vector3<f64>, s: S) -> Result<S::Ok, S::Error> {
        [v.x, v.y, v.z].serialize(s)
    }

    /// `[x, y, z]` as a vector.
    pub fn deserialize<'de, D: Deserializer<'de>>(d: D) -> Result<Vector3<f64>, D::Error> {
        <[f64; 3]>::deserialize(d).map(Vector3::from)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn sin_cos_matches_the_library_to_the_last_bit_or_so() {
        // Across the series' range and either side of its edge.
        for i in -2000..=2000 {
            let x = 0.03 * f64::from(i) / 2000.0;
            let (s, c) = sin_cos(x);
            let (s0, c0) = x.sin_cos();
            assert!((s - s0).abs() <= 2.0 * f64::EPSILON * s0.abs(), "sin {x}: {s} against {s0}");
            assert!((c - c0).abs() <= 2.0 * f64::EPSILON, "cos {x}: {c} against {c0}");
        }
    }

    /// Deterministic pseudo-random numbers in [−1, 1) for property tests.
    pub(crate) struct Lcg(pub u64);
    impl Lcg {
        pub fn next(&mut self) -> f64 {
            self.0 = self.0.wrapping_mul(6364136223846793005).wrapping_add(1442695040888963407);
            ((self.0 >> 11) as f64 / (1u64 << 53) as f64) * 2.0 - 1.0
        }
    }

    fn random_rigid(rng: &mut Lcg) -> Matrix4<f64> {
        translation(&Vector3::new(rng.next() * 10.0, rng.next() * 10.0, rng.next() * 10.0))
            * rotation(Axis::Z, rng.next() * 3.0)
            * rotation(Axis::Y, rng.next() * 3.0)
            * rotation(Axis::X, rng.next() * 3.0)
    }

    #[test]
    fn transform_times_inverse_is_identity() {
        let mut rng = Lcg(7);
        for _ in 0..100 {
            let t = random_rigid(&mut rng);
            let e = (t * rigid_inverse(&t) - Matrix4::identity()).abs().max();
            assert!(e < 1e-13, "{e}");
        }
    }

    #[test]
    fn joint_pose_alone_matches_the_pose_with_derivatives() {
        use crate::model::bodies::{Joint, JointKind, Variable};
        for kind in [
            JointKind::Revolute { axis: Axis::Y, sign: -1.0 },
            JointKind::Prismatic { axis: Axis::X, sign: -1.0 },
            JointKind::Fixed,
        ] {
            let placement = translation(&Vector3::new(1.0, 2.0, 3.0)) * rotation(Axis::Z, 0.4);
            let j = Joint { placement, kind, variable: Variable::Coordinate(0) };
            assert!((j.pose(0.7) - j.transform(0.7)[0]).abs().max() < 1e-15);
        }
    }

    #[test]
    fn rotation_derivatives_match_finite_differences() {
        let mut rng = Lcg(11);
        let h = 1e-5;
        for axis in [Axis::X, Axis::Y, Axis::Z] {
            for _ in 0..20 {
                let a = rng.next() * 4.0;
                let [_, d1, d2] = rotation_with_derivatives(axis, a);
                let fd1 = (rotation(axis, a + h) - rotation(axis, a - h)) / (2.0 * h);
                let fd2 = (rotation(axis, a + h) - 2.0 * rotation(axis, a) + rotation(axis, a - h)) / (h * h);
                assert!((d1 - fd1).abs().max() < 1e-9);
                assert!((d2 - fd2).abs().max() < 1e-5);
            }
        }
    }

    #[test]
    fn rotations_follow_the_right_hand_rule() {
        let x = Vector3::x();
        let y = Vector3::y();
        let q = std::f64::consts::FRAC_PI_2;
        assert!((apply(&rotation(Axis::Z, q), &x) - y).norm() < 1e-15);
        assert!((apply(&rotation(Axis::X, q), &y) - Vector3::z()).norm() < 1e-15);
        assert!((apply(&rotation(Axis::Y, q), &Vector3::z()) - x).norm() < 1e-15);
        // Ry(−ψ) puts the boom axis at (cos ψ, 0, sin ψ) (docs/reference-crane.md).
        let psi = 0.3_f64;
        let b = apply(&rotation(Axis::Y, -psi), &x);
        assert!((b - Vector3::new(psi.cos(), 0.0, psi.sin())).norm() < 1e-15);
    }

    #[test]
    fn composed_motion_derivatives_match_finite_differences() {
        // T(t) = Trans(p(t)) · Rz(a(t)) · Ry(b(t)) with smooth p, a, b.
        let motion = |t: f64| {
            let p = Vector3::new(t.sin(), 2.0 * t, t * t);
            let v = Vector3::new(t.cos(), 2.0, 2.0 * t);
            let acc = Vector3::new(-t.sin(), 0.0, 2.0);
            Motion4::translation(&p, &v, &acc)
                .then(&Motion4::rotation(Axis::Z, 0.7 * t, 0.7, 0.0))
                .then(&Motion4::rotation(Axis::Y, (2.0 * t).sin(), 2.0 * (2.0 * t).cos(), -4.0 * (2.0 * t).sin()))
        };
        let h = 1e-4;
        for t in [0.0, 0.4, 1.3] {
            let m = motion(t);
            let fd1 = (motion(t + h).pose - motion(t - h).pose) / (2.0 * h);
            let fd2 = (motion(t + h).pose - 2.0 * m.pose + motion(t - h).pose) / (h * h);
            assert!((m.velocity - fd1).abs().max() < 1e-7);
            assert!((m.acceleration - fd2).abs().max() < 1e-5);
        }
    }
}
