//! The desktop application's tests in one test binary (one link of the
//! GPU stack instead of seven).

mod common;
mod design;
mod export;
mod gui;
mod sea;
mod snapshots;
mod sweep;
mod views;
mod water;
