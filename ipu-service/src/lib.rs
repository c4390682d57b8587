//! The emulated HERA Image Processing Unit.
