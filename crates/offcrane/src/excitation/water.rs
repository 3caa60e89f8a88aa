//! The water's motion at a point: the surface elevation and the water
//! particles' velocity and acceleration of the case's sea state, by linear
//! (Airy) wave theory in deep water, with Wheeler's stretching up to the
//! instantaneous surface. A load lowered through the splash zone meets the
//! same wave components that move the vessels ([`crate::description::SeaState::waves`],
//! phases referred to the origin of {0}, each travelling towards its own
//! direction β).
//!
//! For a component of amplitude a, frequency ω and phase φ, with the
//! deep-water wave number k = ω²/g and the phase at the horizontal point
//! (x, y) θ = ωt + φ − k(x cos β + y sin β), the elevation above still
//! water and its rate are
//!
//! η = Σ a cos θ,  η̇ = −Σ a ω sin θ.
//!
//! The velocity potential Φ = Σ (a g/ω) e^{kζ} sin θ (ζ the height above
//! still water; ∇²Φ = 0 since k² = k_x² + k_y²) gives the particle velocity
//! and, linearised, its acceleration ∂v/∂t:
//!
//! u = Σ a ω e^{kζ} cos θ (cos β, sin β),  w = −Σ a ω e^{kζ} sin θ,
//!
//! u̇ = −Σ a ω² e^{kζ} sin θ (cos β, sin β),  ẇ = −Σ a ω² e^{kζ} cos θ.
//!
//! At ζ = 0, w = η̇: the linear kinematic surface condition (tested).
//! Linear theory holds up to still water; Wheeler's stretching carries it
//! to the instantaneous surface by evaluating the exponential at the
//! stretched height ζ' = ζ − η (deep water's limit of d(ζ − η)/(d + η)), so
//! that the surface particles move with the surface (w = η̇ at ζ = η) and
//! no velocity grows above a crest. Above the surface there is no water:
//! [`WaterKinematics::at`] is asked for points below it.
//!
//! Deep water (k = ω²/g, as the RAOs' dispersion) holds where the depth
//! exceeds half the longest component's wave length, λ/2 = πg/ω²: 56 m at
//! ω = 0.52 rad/s (T = 12 s).
//!
//! # Evaluation cost
//!
//! The load's forces ask for the water at the load on every evaluation of
//! the model, about 200 components each time. Each component's phase and
//! decay are therefore taken from nodes: the phases' (sin θ, cos θ) are
//! evaluated exactly (`sin_cos`) at nodes of a grid in (t, x, y), spacing
//! h_t = 0.2/ω_max in time and h_s = 0.1·√2/k_max horizontally, and
//! carried to the point from its nearest node by angle addition,
//! sin(θ_n + δ) = sin θ_n cos δ + cos θ_n sin δ, with the offset's
//! δ = ω τ − k_x ξ − k_y υ (|τ| ≤ h_t/2, |ξ|, |υ| ≤ h_s/2, so |δ| ≤ 0.2 rad)
//! sine and cosine from their Taylor polynomials to δ¹¹ and δ¹⁰ (their
//! remainders below 0.2¹³/13! = 1.3·10⁻¹⁹ and 0.2¹²/12! = 8.6·10⁻¹⁸).
//! Likewise e^{kζ'} = e^{kζ_n}·e^{k(ζ' − ζ_n)} from the nearest node of a
//! grid of spacing h_z = 0.2/k_max in ζ', the second factor's argument at
//! most 0.1 and its Taylor polynomial to the 9th power (remainder below
//! 0.1¹⁰·e^{0.1}/10! = 3.1·10⁻¹⁷). What is left is rounding: the fast sums
//! agree with the direct ones within a few units of 10⁻¹⁶ of the bounds
//! Σa, Σaω, Σaω² per component, plus the rounding of the phase itself
//! (|θ|·10⁻¹⁶, as in the direct sum); tested to 10⁻¹² of the bounds over
//! random points, across the nodes' boundaries.
//!
//! The nodes are cached (eight of the grid in (t, x, y), one per parity
//! of its three indices, so the neighbours of the point's cell do not
//! evict each other, and two in ζ'): a run computes each node once while
//! the load stays near it. The result is a function of the point alone,
//! not of the order of the evaluations (which node serves a point is fixed
//! by the grid; tested bit for bit).

use nalgebra::Vector3;

use super::Wave;

/// One wave component as evaluated at a point: amplitude a (m), frequency
/// ω (rad/s), phase φ at the origin (rad), wave number vector (k cos β,
/// k sin β) (rad/m) and k.
#[derive(Debug, Clone, Copy, PartialEq)]
struct Term {
    amplitude: f64,
    omega: f64,
    phase: f64,
    kx: f64,
    ky: f64,
    k: f64,
}

/// The water's surface and particle motion at one point and instant ({0}).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct WaterAt {
    /// Height of the surface above the point's (x, y) in {0}, m: the still
    /// water level plus η.
    pub surface: f64,
    /// Its rate η̇, m/s.
    pub surface_rate: f64,
    /// Particle velocity, m/s.
    pub velocity: Vector3<f64>,
    /// Particle acceleration ∂v/∂t, m/s².
    pub acceleration: Vector3<f64>,
}

/// Components whose factor e^{kζ'} is below this are left out at a point
/// (their velocity is below 10⁻⁹ of their surface value).
const FADED: f64 = -20.7;

/// Lanes of the fast sums: the components' arrays are padded to a
/// multiple of this many (with components of zero amplitude), and each
/// sum is taken in this many partial sums, so that the loops vectorise.
const LANES: usize = 4;

/// The largest phase offset from a node in time, |ω τ| (rad): the node
/// spacing in time is 2·TIME_OFFSET/ω_max.
const TIME_OFFSET: f64 = 0.1;

/// The largest phase offset from a node horizontally, |k_x ξ + k_y υ|
/// (rad): the node spacing is √2·SPACE_OFFSET/k_max.
const SPACE_OFFSET: f64 = 0.1;

/// The largest exponent offset from a node in height, |k (ζ' − ζ_n)|: the
/// node spacing is 2·DEPTH_OFFSET/k_max.
const DEPTH_OFFSET: f64 = 0.1;

/// Nodes of the grid in (t, x, y) kept: one per parity of the three
/// indices.
const PHASE_SLOTS: usize = 8;

/// Nodes of the grid in ζ' kept: one per parity of the index.
const DECAY_SLOTS: usize = 2;

/// The components as the fast sums use them, each quantity in its own
/// array (a in m, ω in rad/s, k in rad/m, β the direction), padded to a
/// multiple of [`LANES`] with components of zero amplitude and frequency.
#[derive(Debug, Clone, PartialEq, Default)]
struct Components {
    /// ω, rad/s.
    omega: Vec<f64>,
    /// k cos β, rad/m.
    kx: Vec<f64>,
    /// k sin β, rad/m.
    ky: Vec<f64>,
    /// k, rad/m.
    k: Vec<f64>,
    /// a, m.
    amplitude: Vec<f64>,
    /// a ω, m/s.
    a_omega: Vec<f64>,
    /// a ω cos β, m/s.
    a_omega_x: Vec<f64>,
    /// a ω sin β, m/s.
    a_omega_y: Vec<f64>,
    /// a ω², m/s².
    a_omega2: Vec<f64>,
    /// a ω² cos β, m/s².
    a_omega2_x: Vec<f64>,
    /// a ω² sin β, m/s².
    a_omega2_y: Vec<f64>,
}

/// The nodes of the fast path and the components' values at the last
/// point, all sized once ([the module](self)'s evaluation cost); n is the
/// padded number of components.
#[derive(Debug, Clone, PartialEq)]
struct Cache {
    /// The grid indices (t, x, y) of each slot's node; `None`: empty.
    phase_keys: [Option<[i64; 3]>; PHASE_SLOTS],
    /// The nodes' sin θ_n, n per slot.
    sin_nodes: Vec<f64>,
    /// The nodes' cos θ_n, n per slot.
    cos_nodes: Vec<f64>,
    /// The grid index in ζ' of each slot's node; `None`: empty.
    decay_keys: [Option<i64>; DECAY_SLOTS],
    /// The nodes' e^{kζ_n}, n per slot.
    decay_nodes: Vec<f64>,
    /// sin θ at the last point.
    sin: Vec<f64>,
    /// cos θ at the last point.
    cos: Vec<f64>,
    /// e^{kζ'} sin θ at the last point.
    decayed_sin: Vec<f64>,
    /// e^{kζ'} cos θ at the last point.
    decayed_cos: Vec<f64>,
}

/// The water of a case: its still level and its wave components
/// ([the module](self)).
///
/// It keeps the nodes of its fast path and the components' phases of its
/// last evaluation in a cell (one evaluation of the phases serves the
/// surface and the field), so it is `Send` but not `Sync`: each run holds
/// its own, as each [`crate::model::CraneModel`] does.
#[derive(Debug, Clone)]
pub struct WaterKinematics {
    level: f64,
    terms: Vec<Term>,
    /// The components for the fast sums, padded.
    fast: Components,
    /// Node spacing in time h_t, s.
    time_step: f64,
    /// Node spacing horizontally h_s, m.
    space_step: f64,
    /// Node spacing in the stretched height h_z, m.
    depth_step: f64,
    /// The nodes and the last point's phases.
    cache: std::cell::RefCell<Cache>,
}

impl PartialEq for WaterKinematics {
    /// The same water: the cell of nodes and phases is not compared.
    fn eq(&self, other: &Self) -> bool {
        self.level == other.level && self.terms == other.terms
    }
}

/// sin δ and cos δ for |δ| ≤ 0.2 rad by their Taylor polynomials to δ¹¹
/// and δ¹⁰ (remainders below 1.3·10⁻¹⁹ and 8.6·10⁻¹⁸).
#[inline(always)]
fn small_sin_cos(d: f64) -> (f64, f64) {
    const S3: f64 = -1.0 / 6.0;
    const S5: f64 = 1.0 / 120.0;
    const S7: f64 = -1.0 / 5040.0;
    const S9: f64 = 1.0 / 362_880.0;
    const S11: f64 = -1.0 / 39_916_800.0;
    const C2: f64 = -0.5;
    const C4: f64 = 1.0 / 24.0;
    const C6: f64 = -1.0 / 720.0;
    const C8: f64 = 1.0 / 40_320.0;
    const C10: f64 = -1.0 / 3_628_800.0;
    let d2 = d * d;
    let s = d + d * d2 * (S3 + d2 * (S5 + d2 * (S7 + d2 * (S9 + d2 * S11))));
    let c = 1.0 + d2 * (C2 + d2 * (C4 + d2 * (C6 + d2 * (C8 + d2 * C10))));
    (s, c)
}

/// e^u for |u| ≤ 0.1 by its Taylor polynomial to u⁹ (remainder below
/// 3.1·10⁻¹⁷ relative).
#[inline(always)]
fn small_exp(u: f64) -> f64 {
    const E2: f64 = 1.0 / 2.0;
    const E3: f64 = 1.0 / 6.0;
    const E4: f64 = 1.0 / 24.0;
    const E5: f64 = 1.0 / 120.0;
    const E6: f64 = 1.0 / 720.0;
    const E7: f64 = 1.0 / 5040.0;
    const E8: f64 = 1.0 / 40_320.0;
    const E9: f64 = 1.0 / 362_880.0;
    1.0 + u * (1.0 + u * (E2 + u * (E3 + u * (E4 + u * (E5 + u * (E6 + u * (E7 + u * (E8 + u * E9))))))))
}

/// The node spacing h = 2·`offset`/(`reach`·`rate`): a point at most h/2
/// from its node along each axis is then at most `offset` (rad) from it in
/// phase, `rate` being the phase's largest rate along an axis (ω_max in
/// rad/s, k_max in rad/m) and `reach` the largest sum of the axes' weights
/// (1 in time, √2 horizontally, |cos β| + |sin β| ≤ √2); 1 where nothing
/// varies.
fn spacing(offset: f64, reach: f64, rate: f64) -> f64 {
    if rate > 0.0 {
        2.0 * offset / (reach * rate)
    } else {
        1.0
    }
}

impl WaterKinematics {
    /// Still water at height `level` (m, z in {0}).
    pub fn still(level: f64) -> Self {
        Self::of_terms(level, Vec::new())
    }

    /// The sea of `waves` (phases referred to the origin of {0}), each
    /// travelling towards `directions[k]` (rad, from x of {0}
    /// counter-clockwise), about the still level `level` (m, z in {0}),
    /// with gravity `gravity` (m/s²) for the dispersion.
    pub fn new(level: f64, waves: &[Wave], directions: &[f64], gravity: f64) -> Self {
        let terms = waves
            .iter()
            .zip(directions)
            .map(|(w, &beta)| {
                let k = w.omega * w.omega / gravity;
                let (s, c) = beta.sin_cos();
                Term { amplitude: w.amplitude, omega: w.omega, phase: w.phase, kx: k * c, ky: k * s, k }
            })
            .collect::<Vec<_>>();
        Self::of_terms(level, terms)
    }

    /// The water of the components `terms`: their padded arrays, the node
    /// spacings from the highest frequency and wave number, the cache.
    fn of_terms(level: f64, terms: Vec<Term>) -> Self {
        let n = terms.len().div_ceil(LANES) * LANES;
        let column = |f: &dyn Fn(&Term) -> f64| {
            let mut v: Vec<f64> = terms.iter().map(f).collect();
            v.resize(n, 0.0);
            v
        };
        let cos = |c: &Term| if c.k > 0.0 { c.kx / c.k } else { 1.0 };
        let sin = |c: &Term| if c.k > 0.0 { c.ky / c.k } else { 0.0 };
        let fast = Components {
            omega: column(&|c| c.omega),
            kx: column(&|c| c.kx),
            ky: column(&|c| c.ky),
            k: column(&|c| c.k),
            amplitude: column(&|c| c.amplitude),
            a_omega: column(&|c| c.amplitude * c.omega),
            a_omega_x: column(&|c| c.amplitude * c.omega * cos(c)),
            a_omega_y: column(&|c| c.amplitude * c.omega * sin(c)),
            a_omega2: column(&|c| c.amplitude * c.omega * c.omega),
            a_omega2_x: column(&|c| c.amplitude * c.omega * c.omega * cos(c)),
            a_omega2_y: column(&|c| c.amplitude * c.omega * c.omega * sin(c)),
        };
        let omega_max = terms.iter().map(|c| c.omega.abs()).fold(0.0, f64::max);
        let k_max = terms.iter().map(|c| c.k.abs()).fold(0.0, f64::max);
        let cache = Cache {
            phase_keys: [None; PHASE_SLOTS],
            sin_nodes: vec![0.0; PHASE_SLOTS * n],
            cos_nodes: vec![1.0; PHASE_SLOTS * n],
            decay_keys: [None; DECAY_SLOTS],
            decay_nodes: vec![0.0; DECAY_SLOTS * n],
            sin: vec![0.0; n],
            cos: vec![0.0; n],
            decayed_sin: vec![0.0; n],
            decayed_cos: vec![0.0; n],
        };
        WaterKinematics {
            level,
            terms,
            fast,
            time_step: spacing(TIME_OFFSET, 1.0, omega_max),
            space_step: spacing(SPACE_OFFSET, std::f64::consts::SQRT_2, k_max),
            depth_step: spacing(DEPTH_OFFSET, 1.0, k_max),
            cache: std::cell::RefCell::new(cache),
        }
    }

    /// The still water level, m (z in {0}).
    pub fn level(&self) -> f64 {
        self.level
    }

    /// Whether the water is still (no wave components).
    pub fn is_still(&self) -> bool {
        self.terms.is_empty()
    }

    /// The sum of the components' amplitudes, m: no crest rises higher
    /// above still water, nor trough falls lower.
    pub fn amplitude_bound(&self) -> f64 {
        self.terms.iter().map(|t| t.amplitude).sum()
    }

    /// The node spacings of the fast path ([the module](self)): in time
    /// (s), horizontally (m) and in the stretched height (m).
    pub fn node_spacings(&self) -> (f64, f64, f64) {
        (self.time_step, self.space_step, self.depth_step)
    }

    /// The surface height above (`x`, `y`) (m, z in {0}) and its rate η̇
    /// (m/s) at time `t` (s).
    pub fn surface(&self, t: f64, x: f64, y: f64) -> (f64, f64) {
        let at = self.at_height(t, x, y, |_| None);
        (at.surface, at.surface_rate)
    }

    /// The surface and the particle motion at the point `p` ({0}) at time
    /// `t` (s), Wheeler-stretched ([the module](self)); a point above the
    /// surface is given the motion at the surface.
    pub fn at(&self, t: f64, p: &Vector3<f64>) -> WaterAt {
        self.at_height(t, p.x, p.y, |_| Some(p.z))
    }

    /// The surface above the horizontal point (`x`, `y`) at time `t` (s),
    /// and the particle motion there at the height `height(surface)`
    /// gives (m, z in {0}; `None`: no motion asked, left zero), each
    /// component's phase evaluated once for both: as [`WaterKinematics::at`]
    /// at (x, y, height(surface)). The phases and decays come from the
    /// nodes of [the module](self)'s evaluation cost.
    pub fn at_height(&self, t: f64, x: f64, y: f64, height: impl FnOnce(f64) -> Option<f64>) -> WaterAt {
        let mut at = WaterAt {
            surface: self.level,
            surface_rate: 0.0,
            velocity: Vector3::zeros(),
            acceleration: Vector3::zeros(),
        };
        if self.terms.is_empty() {
            return at;
        }
        let mut cache = self.cache.borrow_mut();
        let cache = &mut *cache;
        let f = &self.fast;
        let n = f.omega.len();
        let (it, ix, iy) = ((t / self.time_step).round(), (x / self.space_step).round(), (y / self.space_step).round());
        let (tn, xn, yn) = (it * self.time_step, ix * self.space_step, iy * self.space_step);
        let slot = self.phase_node(cache, [it as i64, ix as i64, iy as i64], tn, xn, yn);
        let (tau, xi, upsilon) = (t - tn, x - xn, y - yn);
        let (s0, c0) = (&cache.sin_nodes[slot * n..(slot + 1) * n], &cache.cos_nodes[slot * n..(slot + 1) * n]);
        let (sin, cos) = (&mut cache.sin[..n], &mut cache.cos[..n]);
        let (omega, kx, ky) = (&f.omega[..n], &f.kx[..n], &f.ky[..n]);
        for i in 0..n {
            let d = omega[i] * tau - kx[i] * xi - ky[i] * upsilon;
            let (sd, cd) = small_sin_cos(d);
            sin[i] = s0[i] * cd + c0[i] * sd;
            cos[i] = c0[i] * cd - s0[i] * sd;
        }
        let [eta, rate] = sums([&f.amplitude, &f.a_omega], [&cache.cos, &cache.sin]);
        at.surface = self.level + eta;
        at.surface_rate = -rate;
        if let Some(z) = height(at.surface) {
            let zeta = (z - at.surface).min(0.0);
            let iz = (zeta / self.depth_step).round();
            let zn = iz * self.depth_step;
            let slot = self.decay_node(cache, iz as i64, zn);
            let e0 = &cache.decay_nodes[slot * n..(slot + 1) * n];
            let (sin, cos) = (&cache.sin[..n], &cache.cos[..n]);
            let (es, ec) = (&mut cache.decayed_sin[..n], &mut cache.decayed_cos[..n]);
            let (k, offset) = (&f.k[..n], zeta - zn);
            for i in 0..n {
                let e = e0[i] * small_exp(k[i] * offset);
                let e = if k[i] * zeta < FADED { 0.0 } else { e };
                es[i] = e * sin[i];
                ec[i] = e * cos[i];
            }
            let [vx, vy, wz, ax, ay, az] = sums(
                [&f.a_omega_x, &f.a_omega_y, &f.a_omega, &f.a_omega2_x, &f.a_omega2_y, &f.a_omega2],
                [
                    &cache.decayed_cos,
                    &cache.decayed_cos,
                    &cache.decayed_sin,
                    &cache.decayed_sin,
                    &cache.decayed_sin,
                    &cache.decayed_cos,
                ],
            );
            at.velocity = Vector3::new(vx, vy, -wz);
            at.acceleration = Vector3::new(-ax, -ay, -az);
        }
        at
    }

    /// The slot of the phase node `key` (grid indices in t, x, y) at
    /// (`t`, `x`, `y`) in `cache`, its sin θ_n and cos θ_n evaluated there
    /// now unless cached.
    fn phase_node(&self, cache: &mut Cache, key: [i64; 3], t: f64, x: f64, y: f64) -> usize {
        let slot = (((key[0] & 1) << 2) | ((key[1] & 1) << 1) | (key[2] & 1)) as usize;
        if cache.phase_keys[slot] != Some(key) {
            let n = self.fast.omega.len();
            let nodes = cache.sin_nodes[slot * n..].iter_mut().zip(&mut cache.cos_nodes[slot * n..]);
            for (c, (s, co)) in self.terms.iter().zip(nodes) {
                (*s, *co) = (c.omega * t + c.phase - c.kx * x - c.ky * y).sin_cos();
            }
            cache.phase_keys[slot] = Some(key);
        }
        slot
    }

    /// The slot of the decay node `key` (grid index in ζ') at the
    /// stretched height `zeta` (m) in `cache`, each component's e^{kζ}
    /// evaluated there now unless cached.
    fn decay_node(&self, cache: &mut Cache, key: i64, zeta: f64) -> usize {
        let slot = (key & 1) as usize;
        if cache.decay_keys[slot] != Some(key) {
            let n = self.fast.k.len();
            for (e, k) in cache.decay_nodes[slot * n..(slot + 1) * n].iter_mut().zip(&self.fast.k) {
                *e = (k * zeta).exp();
            }
            cache.decay_keys[slot] = Some(key);
        }
        slot
    }

    /// The surface and the particle motion at the point `p` at time `t`
    /// by the direct sums (each component's `sin_cos` and `exp` at the
    /// point): the fast path's reference.
    #[cfg(test)]
    fn direct(&self, t: f64, p: &Vector3<f64>) -> WaterAt {
        let phases: Vec<[f64; 2]> = self.phases(t, p.x, p.y).map(|(_, s, c)| [s, c]).collect();
        let (mut eta, mut rate) = (0.0, 0.0);
        for (c, &[s, co]) in self.terms.iter().zip(&phases) {
            eta += c.amplitude * co;
            rate -= c.amplitude * c.omega * s;
        }
        let surface = self.level + eta;
        let (velocity, acceleration) = field_of(&self.terms, &phases, (p.z - surface).min(0.0));
        WaterAt { surface, surface_rate: rate, velocity, acceleration }
    }

    /// The phase of each component at the horizontal point (`x`, `y`) and
    /// time `t`, with its sine and cosine.
    #[cfg(test)]
    fn phases(&self, t: f64, x: f64, y: f64) -> impl Iterator<Item = (&Term, f64, f64)> + '_ {
        self.terms.iter().map(move |c| {
            let (s, co) = (c.omega * t + c.phase - c.kx * x - c.ky * y).sin_cos();
            (c, s, co)
        })
    }

    /// The particle velocity and acceleration of the linear field at the
    /// horizontal point (`x`, `y`), height `zeta` (m) above still water,
    /// at time `t`: Wheeler's stretching is [`WaterKinematics::at`]'s
    /// choice of `zeta`.
    #[cfg(test)]
    fn field(&self, t: f64, x: f64, y: f64, zeta: f64) -> (Vector3<f64>, Vector3<f64>) {
        let phases: Vec<[f64; 2]> = self.phases(t, x, y).map(|(_, s, c)| [s, c]).collect();
        field_of(&self.terms, &phases, zeta)
    }
}

/// The sums Σᵢ `weights[j][i]`·`values[j][i]` for each j, over arrays of
/// a length that is a multiple of [`LANES`], in [`LANES`] partial sums.
#[inline(always)]
fn sums<const M: usize>(weights: [&[f64]; M], values: [&[f64]; M]) -> [f64; M] {
    let mut out = [0.0; M];
    for ((o, w), v) in out.iter_mut().zip(weights).zip(values) {
        let mut acc = [0.0; LANES];
        for (w, v) in w.chunks_exact(LANES).zip(v.chunks_exact(LANES)) {
            for l in 0..LANES {
                acc[l] += w[l] * v[l];
            }
        }
        *o = acc.iter().sum();
    }
    out
}

/// The particle velocity and acceleration of the components `terms` whose
/// phases' (sin θ, cos θ) are `phases`, at the height `zeta` (m) above
/// still water (the module's sums, directly).
#[cfg(test)]
fn field_of(terms: &[Term], phases: &[[f64; 2]], zeta: f64) -> (Vector3<f64>, Vector3<f64>) {
    let (mut velocity, mut acceleration) = (Vector3::zeros(), Vector3::zeros());
    for (c, &[s, co]) in terms.iter().zip(phases) {
        let kz = c.k * zeta;
        if kz < FADED {
            continue;
        }
        let decay = kz.exp();
        let (v, a) = (c.amplitude * c.omega * decay, c.amplitude * c.omega * c.omega * decay);
        let (horizontal, horizontal_rate) = (v * co / c.k, -a * s / c.k);
        velocity.x += horizontal * c.kx;
        velocity.y += horizontal * c.ky;
        velocity.z -= v * s;
        acceleration.x += horizontal_rate * c.kx;
        acceleration.y += horizontal_rate * c.ky;
        acceleration.z -= a * co;
    }
    (velocity, acceleration)
}

#[cfg(test)]
mod tests {
    use super::*;

    const G: f64 = 9.81;

    /// Two components in different directions.
    fn sea() -> WaterKinematics {
        let waves = [Wave { amplitude: 1.2, omega: 0.6, phase: 0.3 }, Wave { amplitude: 0.5, omega: 1.1, phase: 2.0 }];
        WaterKinematics::new(-22.5, &waves, &[0.4, 2.5], G)
    }

    /// A regular wave's particles below still water against the closed
    /// form: orbits of radius a·e^{kz}, velocity a·ω·e^{kz} leading the
    /// elevation by a quarter period vertically, acceleration ω times it.
    #[test]
    fn a_regular_wave_is_airys() {
        let (a, w) = (1.5, 0.8);
        let k = w * w / G;
        let water = WaterKinematics::new(0.0, &[Wave { amplitude: a, omega: w, phase: 0.0 }], &[0.0], G);
        for (t, x, z) in [(0.0, 0.0, -3.0), (1.7, 12.0, -10.0), (4.1, -30.0, -25.0)] {
            let at = water.at(t, &Vector3::new(x, 5.0, z));
            let th: f64 = w * t - k * x;
            let eta = a * th.cos();
            // Wheeler: the exponential at z − η.
            let e = (k * (z - eta)).exp();
            assert!((at.surface - eta).abs() < 1e-12);
            assert!((at.velocity.x - a * w * e * th.cos()).abs() < 1e-12);
            assert!(at.velocity.y.abs() < 1e-12);
            assert!((at.velocity.z + a * w * e * th.sin()).abs() < 1e-12);
            assert!((at.acceleration.x + a * w * w * e * th.sin()).abs() < 1e-12);
            assert!((at.acceleration.z + a * w * w * e * th.cos()).abs() < 1e-12);
        }
    }

    /// The surface particles move with the surface (w = η̇ at ζ = η), and
    /// η̇ is η's derivative (central difference, error O(h²)).
    #[test]
    fn the_surface_moves_with_its_particles() {
        let water = sea();
        let (x, y) = (7.0, -3.0);
        for t in [0.0, 3.3, 11.9] {
            let (eta, rate) = water.surface(t, x, y);
            let h = 1e-5;
            let d = (water.surface(t + h, x, y).0 - water.surface(t - h, x, y).0) / (2.0 * h);
            assert!((rate - d).abs() < 1e-8, "{rate} vs {d}");
            let at = water.at(t, &Vector3::new(x, y, eta));
            assert!((at.velocity.z - rate).abs() < 1e-12);
        }
    }

    /// The linear field is a potential flow: its acceleration is its
    /// velocity's time derivative at a fixed point, and it has no
    /// divergence, both by central differences (error O(h²)).
    #[test]
    fn the_field_is_a_potential_flow() {
        let water = sea();
        let (x, y, zeta, h) = (3.0, 4.0, -8.0, 1e-4);
        for t in [0.0, 5.0] {
            let v = |t: f64, x: f64, y: f64, z: f64| water.field(t, x, y, z).0;
            let (vel, acc) = water.field(t, x, y, zeta);
            let dvdt = (v(t + h, x, y, zeta) - v(t - h, x, y, zeta)) / (2.0 * h);
            assert!((dvdt - acc).norm() < 1e-7 * vel.norm().max(1.0), "{dvdt} vs {acc}");
            let div = (v(t, x + h, y, zeta).x - v(t, x - h, y, zeta).x + v(t, x, y + h, zeta).y
                - v(t, x, y - h, zeta).y
                + v(t, x, y, zeta + h).z
                - v(t, x, y, zeta - h).z)
                / (2.0 * h);
            assert!(div.abs() < 1e-7, "divergence {div}");
        }
    }

    /// A sea of 200 components of random amplitude (0.01 … 0.1 m),
    /// frequency (0.3 … 3.2 rad/s), phase and direction, from a fixed
    /// linear congruential sequence.
    fn random_sea() -> WaterKinematics {
        let mut next = lcg(7);
        let (mut waves, mut directions) = (Vec::new(), Vec::new());
        for _ in 0..200 {
            waves.push(Wave { amplitude: 0.01 + 0.09 * next(), omega: 0.3 + 2.9 * next(), phase: 6.3 * next() });
            directions.push(6.3 * next());
        }
        WaterKinematics::new(-22.5, &waves, &directions, G)
    }

    /// Uniform numbers in [0, 1) from a linear congruential sequence.
    fn lcg(seed: u64) -> impl FnMut() -> f64 {
        let mut x = seed;
        move || {
            x = x.wrapping_mul(6_364_136_223_846_793_005).wrapping_add(1_442_695_040_888_963_407);
            (x >> 11) as f64 / (1u64 << 53) as f64
        }
    }

    /// The fast path's tolerance against the direct sums, relative to the
    /// bounds Σa, Σaω, Σaω²: its truncations are below 4·10⁻¹⁷, the
    /// rounding of angle addition and polynomials a few 10⁻¹⁶ per
    /// component, and the phases' own rounding (in both sums) |θ|·1.1·10⁻¹⁶
    /// ≤ 10⁻¹³ for |θ| ≤ 900 rad (t ≤ 200 s, ω ≤ 3.2 rad/s, |x|, |y| ≤ 60 m):
    /// 10⁻¹² leaves a margin of ten.
    const FAST: f64 = 1e-12;

    /// The fast path's surface and motion at `p`, time `t`, against the
    /// direct sums, each within [`FAST`] of its bound.
    fn assert_fast_is_direct(water: &WaterKinematics, t: f64, p: &Vector3<f64>) {
        let (fast, direct) = (water.at(t, p), water.direct(t, p));
        let bound = |power: i32| water.terms.iter().map(|c| c.amplitude * c.omega.powi(power)).sum::<f64>();
        let at = format!("t = {t}, p = {p:?}");
        assert!((fast.surface - direct.surface).abs() <= FAST * bound(0), "surface at {at}");
        assert!((fast.surface_rate - direct.surface_rate).abs() <= FAST * bound(1), "rate at {at}");
        assert!((fast.velocity - direct.velocity).amax() <= FAST * bound(1), "velocity at {at}");
        assert!((fast.acceleration - direct.acceleration).amax() <= FAST * bound(2), "acceleration at {at}");
    }

    /// The fast path (phases and decays from nodes, [the module](self)'s
    /// evaluation cost) agrees with the direct sums at random points in
    /// (t, x, y, z), above and below the surface, and on both sides of
    /// the nodes' cell boundaries in t, x, y and the stretched height.
    #[test]
    fn the_fast_sums_are_the_direct_ones() {
        let mut next = lcg(11);
        for water in [random_sea(), sea()] {
            let level = water.level();
            for _ in 0..2000 {
                let (t, x, y) = (200.0 * next(), 120.0 * next() - 60.0, 120.0 * next() - 60.0);
                let z = level - 30.0 * next() + 3.0 * next();
                assert_fast_is_direct(&water, t, &Vector3::new(x, y, z));
            }
            // Either side of a boundary between two cells of the grid.
            let (ht, hs, hz) = water.node_spacings();
            for i in 0..200 {
                let side = if i % 2 == 0 { 1.0 + 1e-12 } else { 1.0 - 1e-12 };
                let m = (i / 2) as f64 + 0.5;
                let (t, x, y) = (m * ht * side, 3.0 + 0.01 * m, -2.0 - 0.01 * m);
                assert_fast_is_direct(&water, t, &Vector3::new(x, y, level - 1.0 - 0.05 * m));
                let (t, x, y) = (17.3 + 0.01 * m, m * hs * side - 1.0 * hs * 50.0, m * hs * side);
                assert_fast_is_direct(&water, t, &Vector3::new(x, y, level - 1.0 - 0.05 * m));
                // The stretched height ζ' = z − surface on a boundary.
                let (t, x, y) = (5.1 + 0.07 * m, 2.0, 1.0);
                let surface = water.direct(t, &Vector3::new(x, y, level)).surface;
                assert_fast_is_direct(&water, t, &Vector3::new(x, y, surface - m * hz * side));
            }
        }
    }

    /// The fast path is a function of the point alone: the same point
    /// gives the same bits whatever the water evaluated before (other
    /// cells, other times, evictions from the cache).
    #[test]
    fn the_fast_sums_do_not_depend_on_the_order_of_evaluation() {
        let water = random_sea();
        let p = Vector3::new(4.0, -7.0, -26.0);
        let first = water.at(33.3, &p);
        let mut next = lcg(3);
        for _ in 0..500 {
            let q = Vector3::new(10.0 * next(), 10.0 * next(), -22.5 - 5.0 * next());
            water.at(30.0 + 6.0 * next(), &q);
        }
        assert_eq!(water.at(33.3, &p), first);
        assert_eq!(water.clone().at(33.3, &p), first);
        assert_eq!(WaterKinematics::new(-22.5, &[], &[], G).at(1.0, &p).surface, -22.5);
    }

    /// Still water: the level, nothing moves; the bound of a sea is the
    /// sum of its amplitudes.
    #[test]
    fn still_water_and_the_bound() {
        let still = WaterKinematics::still(-4.0);
        let at = still.at(2.0, &Vector3::new(1.0, 2.0, -10.0));
        assert_eq!((at.surface, at.velocity, at.acceleration), (-4.0, Vector3::zeros(), Vector3::zeros()));
        assert!((sea().amplitude_bound() - 1.7).abs() < 1e-15);
    }
}
