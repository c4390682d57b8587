//! The emulated HERA Image Processing Unit.

pub mod store;
pub mod worker;
