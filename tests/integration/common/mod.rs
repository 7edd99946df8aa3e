pub mod artifact;
pub mod calls;
pub mod host;
pub mod subject;
