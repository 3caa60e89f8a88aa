//! The library's integration tests, one module per part, in one test
//! binary (one link instead of seventeen). `no_alloc.rs` and
//! `rao_memory.rs` stay binaries of their own: each installs a global
//! allocator that measures the allocations of the test's thread.

mod api;
mod bounded_reads;
mod capacity;
mod compensation;
mod design;
mod drawing;
mod flexible;
mod keys;
mod layout;
mod lift_off;
mod lifts;
mod physics;
mod robustness;
mod rope_chain;
mod scenario_files;
mod sea;
mod short_messages;
mod standards;
mod sweep;
mod vessel_raos;
mod water;
mod working_radius;
