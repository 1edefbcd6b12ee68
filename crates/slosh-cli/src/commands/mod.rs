//! One room per subcommand: each file (or folder, when the command has its own plots or report) holds the command's
//! `run` and what only it uses. Shared parsing lives in `crate::input`, staged output and progress in
//! `crate::output`, figures in `crate::plot`, the HTML page in `crate::report`.

pub mod compare;
pub mod dispersions;
pub mod export;
pub mod fly;
pub mod pitch;
pub mod plant;
pub mod response;
pub mod shape;
pub mod stability;
pub mod tank;
pub mod tf;
