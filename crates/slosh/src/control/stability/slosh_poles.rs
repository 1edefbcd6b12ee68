//! Which closed-loop pole belongs to which slosh coordinate: the energy shares of each pole's eigenvector.

use nalgebra::DMatrix;
use num_complex::Complex64;

use super::{Pole, SloshPole};
use crate::control::plant::{LoopModel, StateKind};
use crate::control::vehicle::PitchPlane;

/// An eigenvector of `a` for the computed eigenvalue `mu`: two steps of inverse iteration.
fn eigenvector(a: &DMatrix<f64>, mu: Complex64) -> Option<Vec<Complex64>> {
    let n = a.nrows();
    // A shift a hair off the eigenvalue keeps the factorisation regular; the solution is then dominated by the
    // wanted eigenvector.
    let shift = mu + Complex64::new(1e-10 * (1.0 + mu.norm()), 0.0);
    let shifted = DMatrix::<Complex64>::from_fn(n, n, |i, j| {
        let diagonal = if i == j {
            shift
        } else {
            Complex64::new(0.0, 0.0)
        };
        Complex64::new(a[(i, j)], 0.0) - diagonal
    });
    let lu = shifted.lu();
    let mut v = nalgebra::DVector::<Complex64>::from_element(n, Complex64::new(1.0, 0.0));
    for _ in 0..2 {
        v = lu.solve(&v)?;
        let norm = v.norm();
        if !(norm.is_finite() && norm > 0.0) {
            return None;
        }
        v /= Complex64::new(norm, 0.0);
    }
    Some(v.iter().copied().collect())
}

/// The candidates among `closed`: the oscillatory poles (Im > 0), and the real ones too if there are fewer
/// oscillatory poles than the `n` slosh coordinates (an overdamped slosh mode).
pub(super) fn candidates(closed: &[Complex64], n: usize) -> impl Iterator<Item = Complex64> + '_ {
    let oscillatory = closed.iter().filter(|z| z.im > 0.0).count();
    closed
        .iter()
        .copied()
        .filter(move |z| z.im > 0.0 || (z.im == 0.0 && oscillatory < n))
}

/// The energy shares of the closed-loop pole `mu` from an eigenvector of the dense `a_closed` (the reference route).
pub(super) fn dense_shares(
    plane: &PitchPlane,
    model: &LoopModel,
    a_closed: &DMatrix<f64>,
    mu: Complex64,
) -> Option<Vec<f64>> {
    let n = plane.slosh.len();
    let rate = 0;
    let v = eigenvector(a_closed, mu)?;
    let mut energy = vec![0.0; n];
    let rigid = plane.pitch_inertia_kg_m2 * v[rate].norm_sqr();
    for (index, kind) in model.states.iter().enumerate() {
        match *kind {
            StateKind::SloshDisplacement { coordinate } => {
                let s = &plane.slosh[coordinate];
                energy[coordinate] += s.mass_kg * s.omega_rad_s.powi(2) * v[index].norm_sqr();
            }
            StateKind::SloshRate { coordinate } => {
                energy[coordinate] += plane.slosh[coordinate].mass_kg * v[index].norm_sqr();
            }
            _ => {}
        }
    }
    let total: f64 = energy.iter().sum::<f64>() + rigid;
    if total > 0.0 {
        energy.iter_mut().for_each(|e| *e /= total);
    }
    Some(energy)
}

/// Each slosh coordinate's closed-loop pole, from the candidates' energy `shares` (pole, share per coordinate).
pub(super) fn assign(plane: &PitchPlane, mut shares: Vec<(Complex64, Vec<f64>)>) -> Vec<SloshPole> {
    let n = plane.slosh.len();
    if n == 0 {
        return Vec::new();
    }
    // The slosh poles are the n oscillatory poles with the largest slosh share of their mechanical energy (real
    // poles only if there are too few oscillatory ones); the actuator, filter and rigid-body poles are the rest.
    let slosh_share = |energy: &[f64]| energy.iter().sum::<f64>();
    shares.sort_by(|(p, e), (q, f)| {
        (q.im > 0.0)
            .cmp(&(p.im > 0.0))
            .then(slosh_share(f).total_cmp(&slosh_share(e)))
    });
    shares.truncate(n);
    let mut taken_pole = vec![false; shares.len()];
    let mut result: Vec<Option<SloshPole>> = vec![None; n];
    for _ in 0..n.min(shares.len()) {
        let mut best: Option<(usize, usize, f64)> = None;
        for (p, (_, energy)) in shares.iter().enumerate() {
            if taken_pole[p] {
                continue;
            }
            for (c, &e) in energy.iter().enumerate() {
                if result[c].is_none() && best.is_none_or(|(_, _, b)| e > b) {
                    best = Some((p, c, e));
                }
            }
        }
        let Some((p, c, e)) = best else { break };
        taken_pole[p] = true;
        let pole = Pole::of(shares[p].0);
        let s = &plane.slosh[c];
        result[c] = Some(SloshPole {
            tank: s.tank,
            n: s.n,
            model_omega_rad_s: s.omega_rad_s,
            omega_rad_s: pole.magnitude(),
            damping_ratio: pole.damping_ratio(),
            pole,
            participation: e,
        });
    }
    result
        .into_iter()
        .zip(&plane.slosh)
        .map(|(found, s)| {
            found.unwrap_or(SloshPole {
                tank: s.tank,
                n: s.n,
                model_omega_rad_s: s.omega_rad_s,
                pole: Pole {
                    re: f64::NAN,
                    im: f64::NAN,
                },
                omega_rad_s: f64::NAN,
                damping_ratio: f64::NAN,
                participation: 0.0,
            })
        })
        .collect()
}
