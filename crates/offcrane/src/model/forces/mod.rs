//! Force elements: ropes, the shock absorber, deck contact.

pub mod contact;
pub mod rope;
pub mod shock_absorber;
