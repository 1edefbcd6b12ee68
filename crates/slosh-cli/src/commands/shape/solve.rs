//! The fills of one `slosh shape` run, solved on all cores with a progress bar.

use std::sync::Mutex;
use std::sync::atomic::{AtomicUsize, Ordering};

use rayon::prelude::*;
use slosh::InputError;
use slosh::numeric::{AxisymmetricSolver, AxisymmetricTank, NumericModel, TankState};

use crate::output::progress::Progress;

/// Every state's model, in the states' order. Each fill is an independent, deterministic solve, so the results are
/// the same bit for bit whatever the number of threads (RAYON_NUM_THREADS; tested). The bar (on a terminal only)
/// counts finished fills with the time left at the rate so far.
pub fn models(
    solver: &AxisymmetricSolver,
    tank: &AxisymmetricTank,
    states: &[TankState],
) -> Vec<Result<NumericModel, InputError>> {
    let progress = Mutex::new(Progress::new(states.len()));
    let done = AtomicUsize::new(0);
    states
        .par_iter()
        .with_max_len(1)
        .map(|&state| {
            let result = solver.model(tank, state);
            let finished = done.fetch_add(1, Ordering::Relaxed) + 1;
            if states.len() > 1
                && let Ok(mut bar) = progress.lock()
            {
                bar.at(finished, "fills");
            }
            result
        })
        .collect()
}
