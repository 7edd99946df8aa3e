//! The generic FMI 3.0 layer, under construction: so far its state machine ([`state`]),
//! the standard's "Allowed Function Calls" as one table of masks.

pub mod state;
