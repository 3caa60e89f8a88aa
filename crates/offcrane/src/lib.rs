//! # offcrane
//!
//! Dynamics of offshore pedestal cranes with a boom shock absorber, after
//! Krukowski, Maczyński and Szczotka, *The influence of a shock absorber on
//! dynamics of an offshore pedestal crane* (JTAM 2012): joint coordinates and
//! homogeneous transformations, Lagrange's equations of the second kind,
//! elastic ropes that go slack, the shock absorber's nonlinear
//! characteristic, a load resting on a moving deck, winch drives, static
//! equilibrium by Newton's method and time integration with event location.
//!
//! Data flows one way: scenario file ([`scenario`]) → validated description
//! ([`description`]) → model ([`model`]) → solver ([`integrators`],
//! [`statics`]) → results ([`results`]), written whole through a temporary
//! name and a rename ([`output`]).
//! The model's equations of motion come from Featherstone's recursive
//! algorithms ([`recursive`], the default) or from the paper's formulation,
//! Lagrange's equations by traces of pseudo-inertia products ([`trace`]).
#![warn(missing_docs)]
// Numerical kernels index several arrays in step; index loops read clearer.
#![allow(clippy::needless_range_loop)]

pub mod bodies;
pub mod description;
pub mod drives;
pub mod error;
pub mod excitation;
pub mod forces;
pub mod integrators;
pub mod kinematics;
pub mod message;
pub mod model;
pub mod modes;
pub mod mrfem;
pub mod output;
pub mod recursive;
pub mod results;
pub mod scenario;
pub mod simulate;
pub mod statics;
pub mod trace;

pub use error::Error;
