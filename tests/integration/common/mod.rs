pub mod artifact;
pub mod calls;
pub mod calls3;
pub mod host;
pub mod host3;
pub mod rng;
pub mod subject;
