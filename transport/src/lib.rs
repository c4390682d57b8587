//! SpaceWire over TCP: the only crate that touches sockets and frames.
