pub mod calls;
pub mod host;
