pub mod vars;
