//! The command-line tool through the real binary (`env!("CARGO_BIN_EXE_slosh")`), one test binary with a module per
//! command: outputs against independent checks, and bad input exits 2 with one line, never 101 (a panic).

mod common;
#[macro_use]
mod fixtures;

mod annular_wave;
mod coast;
mod compare;
mod consistency;
mod cost_rule;
mod dispersions;
mod docs;
mod edges;
mod export;
mod fly;
mod fly_inner_wave;
mod low_gravity;
mod low_gravity_annular;
mod low_gravity_burn;
mod low_gravity_mission;
mod memory;
mod model_table;
mod outdir;
mod pitch;
mod plant;
mod progress;
mod report_browser;
mod schema;
mod shape;
mod stability;
mod stepped;
mod tank;
mod tf;
mod torus;
mod trajectory;
