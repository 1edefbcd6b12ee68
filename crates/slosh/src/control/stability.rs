//! Closed-loop stability at one frozen time ([`analyse`]) and over a flown mission ([`sweep`]).
//!
//! Per output time:
//! - closed-loop poles: the eigenvalues of A + BK (Francis QR via nalgebra's real Schur form, iterations capped);
//! - each slosh mode's closed-loop damping: every closed-loop pole is given the slosh coordinate that holds the largest
//!   share of its energy m_i(|u̇_i|² + ω_i²|u_i|²) (against the rigid I|θ̇|²), one pole per coordinate, largest
//!   shares first, among the n oscillatory poles with the largest slosh share in all; ζ = −Re λ/|λ|. The eigenvectors come from inverse iteration on the computed eigenvalue. Two
//!   identical tanks at the same height have one in-phase mode that the loop moves and one out-of-phase mode it
//!   cannot (its damping stays the passive ζ); which tank's name each gets is arbitrary, the pair of values is not;
//! - gain and phase margins with the loop broken at the actuator input: L(jω) = Π(jω − μ_i)/Π(jω − λ_i) − 1 by the
//!   return-difference identity (μ closed-loop, λ open-loop eigenvalues; the open loop's are those of the core of
//!   [`super::plant`] and exact zeros for θ and ∫θ, so the integrators' Jordan block never meets the QR iteration). A
//!   logarithmic grid from 0.01× the smallest to 100× the largest pole magnitude, plus points within a few
//!   |Re λ| of every lightly damped pole, brackets every crossover; each is refined by the Illinois method on ln ω.
//!   Gain crossovers (|L| = 1) give phase margins 180° + arg L, in (−180°, 180°]; phase crossovers (L real and
//!   negative) give gain margins −20 log₁₀|L| dB (negative where the loop tolerates a gain reduction only). The
//!   smallest margins are those closest to 0.
//!
//! The sweep flies the mission, builds the pitch plane at every output time and analyses the points on all cores;
//! one point allocates its matrices once, and the frequency loop allocates nothing.

use nalgebra::DMatrix;
use nalgebra::linalg::Schur;
use num_complex::Complex64;
use serde::Serialize;

use crate::mission::{FlyOptions, Mission, OutsideModel, Timeline, fly};

use super::ControlError;
use super::config::Autopilot;
use super::plant::{LoopModel, StateKind};
use super::vehicle::{PitchPlane, VehicleGeometry, attached_items, pitch_plane};

/// How to sweep.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct StabilityOptions {
    /// The flight: modes per tank and output step. One mode per tank by default (the higher modes' masses are a few
    /// per cent of the first's).
    pub fly: FlyOptions,
    /// Points per decade of the margin search's base grid.
    pub points_per_decade: usize,
}

impl Default for StabilityOptions {
    fn default() -> Self {
        StabilityOptions {
            fly: FlyOptions {
                n_modes: 1,
                step_s: 1.0,
            },
            points_per_decade: 20,
        }
    }
}

/// A complex pole, 1/s.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Pole {
    pub re: f64,
    pub im: f64,
}

impl Pole {
    fn of(z: Complex64) -> Pole {
        Pole { re: z.re, im: z.im }
    }

    /// |λ|, rad/s.
    pub fn magnitude(&self) -> f64 {
        self.re.hypot(self.im)
    }

    /// ζ = −Re λ / |λ| (1 for a pole at 0).
    pub fn damping_ratio(&self) -> f64 {
        let m = self.magnitude();
        if m > 0.0 { -self.re / m } else { 1.0 }
    }
}

/// One crossover of the loop: where, and the margin there (degrees of phase at a gain crossover, dB of gain at a
/// phase crossover).
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Crossover {
    pub omega_rad_s: f64,
    pub margin: f64,
}

/// The closed-loop pole of one slosh coordinate.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct SloshPole {
    /// Index into [`Mission::tanks`].
    pub tank: usize,
    /// Mode n of that tank.
    pub n: usize,
    /// ω_n of the tank's model, rad/s.
    pub model_omega_rad_s: f64,
    pub pole: Pole,
    /// |λ|, rad/s.
    pub omega_rad_s: f64,
    pub damping_ratio: f64,
    /// The coordinate's share of the pole's energy, 0–1.
    pub participation: f64,
}

/// The closed loop at one frozen time.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Analysis {
    pub n_states: usize,
    /// Closed-loop poles, ordered by imaginary part magnitude then real part.
    pub poles: Vec<Pole>,
    /// Open-loop poles (loop broken at the actuator input).
    pub open_loop_poles: Vec<Pole>,
    /// The largest real part of a closed-loop pole, 1/s.
    pub max_real_part_1_s: f64,
    /// No closed-loop pole has a real part above 1e-9 (1 + |λ|max).
    pub stable: bool,
    pub slosh: Vec<SloshPole>,
    /// Phase margins, degrees.
    pub gain_crossovers: Vec<Crossover>,
    /// Gain margins, dB.
    pub phase_crossovers: Vec<Crossover>,
    pub min_phase_margin_deg: Option<Crossover>,
    pub min_gain_margin_db: Option<Crossover>,
}

/// One output time of a sweep.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct StabilityPoint {
    /// Index into [`Mission::maneuvers`].
    pub maneuver: usize,
    pub t_s: f64,
    pub mission_time_s: f64,
    pub plane: PitchPlane,
    #[serde(flatten)]
    pub analysis: Analysis,
    /// Some slosh mode's closed-loop ζ is below the threshold.
    pub low_slosh_damping: bool,
}

/// A whole mission.
#[derive(Debug, Clone, PartialEq)]
pub struct StabilitySweep {
    pub timeline: Timeline,
    pub autopilot: Autopilot,
    pub points: Vec<StabilityPoint>,
    /// Output times outside the model (coasts, Bo <= 10), not analysed.
    pub skipped: Vec<SkippedTime>,
}

/// An output time with no frozen-time model: a coast, or a tank outside the gravity-dominated model.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct SkippedTime {
    /// Index into [`Mission::maneuvers`].
    pub maneuver: usize,
    pub t_s: f64,
    pub mission_time_s: f64,
    /// Why, in one line (the timeline's `reason`).
    pub reason: String,
}

enum Point {
    Analysed(Box<StabilityPoint>),
    Skipped(SkippedTime),
}

/// Flies `mission` and analyses the closed loop at every output time the model covers; the others (coasts, tanks
/// at Bo <= 10) are listed in [`StabilitySweep::skipped`].
pub fn sweep(
    mission: &Mission,
    geometry: &VehicleGeometry,
    autopilot: &Autopilot,
    options: &StabilityOptions,
) -> Result<StabilitySweep, ControlError> {
    let timeline = fly(mission, &options.fly)?;
    sweep_flown(
        mission,
        geometry,
        autopilot,
        timeline,
        options.points_per_decade,
    )
}

/// [`sweep`] of a mission already flown (`timeline` from [`fly`] of this `mission`), so that a caller that needs the
/// flight anyway (`slosh fly`'s report) does not fly it twice.
pub fn sweep_flown(
    mission: &Mission,
    geometry: &VehicleGeometry,
    autopilot: &Autopilot,
    timeline: Timeline,
    points_per_decade: usize,
) -> Result<StabilitySweep, ControlError> {
    let n_tanks = mission.tanks.len();
    let attached: Vec<Vec<bool>> = (0..mission.maneuvers.len())
        .map(|k| attached_items(mission, k))
        .collect();
    let times: Vec<&[crate::mission::TimelineRow]> = timeline.rows.chunks(n_tanks).collect();
    let point = |rows: &[crate::mission::TimelineRow]| -> Result<Point, ControlError> {
        let first = &rows[0];
        // A coast, or a tank outside the gravity-dominated model (Bo <= 10), has no frozen-time model at this time;
        // a dry tank only carries no liquid.
        if let Some(why) = rows
            .iter()
            .filter_map(|row| row.outside())
            .find(|why| *why != OutsideModel::Dry)
        {
            return Ok(Point::Skipped(SkippedTime {
                maneuver: first.maneuver,
                t_s: first.t_s,
                mission_time_s: first.mission_time_s,
                reason: why.reason(),
            }));
        }
        let plane = pitch_plane(
            mission,
            geometry,
            &attached[first.maneuver],
            rows,
            autopilot.slosh_damping_ratio,
        )?;
        let analysis = analyse(&plane, autopilot, points_per_decade).map_err(|e| match e {
            ControlError::Plant { problem, .. } => ControlError::Plant {
                context: format!(
                    "maneuver '{}', t = {:.3} s",
                    mission.maneuvers[first.maneuver].name, first.t_s
                ),
                problem,
            },
            other => other,
        })?;
        let low_slosh_damping = analysis
            .slosh
            .iter()
            .any(|s| s.damping_ratio < autopilot.damping_threshold);
        Ok(Point::Analysed(Box::new(StabilityPoint {
            maneuver: first.maneuver,
            t_s: first.t_s,
            mission_time_s: first.mission_time_s,
            plane,
            analysis,
            low_slosh_damping,
        })))
    };
    let threads = std::thread::available_parallelism()
        .map_or(1, |n| n.get())
        .clamp(1, 8);
    let per_thread = times.len().div_ceil(threads).max(1);
    let results: Vec<Result<Vec<Point>, ControlError>> = std::thread::scope(|scope| {
        let handles: Vec<_> = times
            .chunks(per_thread)
            .map(|chunk| scope.spawn(|| chunk.iter().map(|rows| point(rows)).collect()))
            .collect();
        handles
            .into_iter()
            .map(|h| h.join().expect("a stability worker panicked"))
            .collect()
    });
    let mut points = Vec::with_capacity(times.len());
    let mut skipped = Vec::new();
    for result in results {
        for point in result? {
            match point {
                Point::Analysed(point) => points.push(*point),
                Point::Skipped(time) => skipped.push(time),
            }
        }
    }
    Ok(StabilitySweep {
        timeline,
        autopilot: *autopilot,
        points,
        skipped,
    })
}

fn eigenvalues(m: DMatrix<f64>, context: &str) -> Result<Vec<Complex64>, ControlError> {
    let n = m.nrows();
    if n == 0 {
        return Ok(Vec::new());
    }
    let schur =
        Schur::try_new(m, f64::EPSILON, 1000 * n.max(10)).ok_or_else(|| ControlError::Eigen {
            context: context.to_string(),
        })?;
    Ok(schur.complex_eigenvalues().iter().copied().collect())
}

/// Poles, slosh damping and margins of `plane` under `autopilot`; `points_per_decade` sets the margin grid.
pub fn analyse(
    plane: &PitchPlane,
    autopilot: &Autopilot,
    points_per_decade: usize,
) -> Result<Analysis, ControlError> {
    let model = LoopModel::new(plane, autopilot)?;
    let a_closed = model.a_closed();
    let mut closed = eigenvalues(a_closed.clone(), "closed loop")?;
    // A verdict needs finite poles: with none, or an overflowed one, "max Re = -inf" would read as stable.
    if closed.is_empty()
        || closed
            .iter()
            .any(|z| !(z.re.is_finite() && z.im.is_finite()))
    {
        return Err(ControlError::Plant {
            context: "closed loop".into(),
            problem:
                "the plant gives no finite closed-loop poles (an input far outside any vehicle?)"
                    .into(),
        });
    }
    let core = model
        .a_open
        .view((0, 0), (model.n_core, model.n_core))
        .into_owned();
    let mut open = eigenvalues(core, "open loop")?;
    open.extend(std::iter::repeat_n(
        Complex64::new(0.0, 0.0),
        model.open_loop_integrators(),
    ));
    let order = |p: &Complex64, q: &Complex64| {
        p.im.abs()
            .total_cmp(&q.im.abs())
            .then(p.re.total_cmp(&q.re))
            .then(p.im.total_cmp(&q.im))
    };
    closed.sort_by(order);
    open.sort_by(order);

    let scale = closed.iter().map(|z| z.norm()).fold(0.0, f64::max);
    let max_real_part_1_s = closed
        .iter()
        .map(|z| z.re)
        .fold(f64::NEG_INFINITY, f64::max);
    let stable = max_real_part_1_s <= 1e-9 * (1.0 + scale);
    let slosh = slosh_poles(plane, &model, &a_closed, &closed);
    let (gain_crossovers, phase_crossovers) = crossovers(&closed, &open, points_per_decade.max(2));
    let smallest = |list: &[Crossover]| {
        list.iter()
            .copied()
            .min_by(|a, b| a.margin.abs().total_cmp(&b.margin.abs()))
    };
    Ok(Analysis {
        n_states: model.states.len(),
        poles: closed.iter().copied().map(Pole::of).collect(),
        open_loop_poles: open.iter().copied().map(Pole::of).collect(),
        max_real_part_1_s,
        stable,
        slosh,
        min_phase_margin_deg: smallest(&gain_crossovers),
        min_gain_margin_db: smallest(&phase_crossovers),
        gain_crossovers,
        phase_crossovers,
    })
}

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

fn slosh_poles(
    plane: &PitchPlane,
    model: &LoopModel,
    a_closed: &DMatrix<f64>,
    closed: &[Complex64],
) -> Vec<SloshPole> {
    let n = plane.slosh.len();
    if n == 0 {
        return Vec::new();
    }
    let rate = 0;
    // (candidate pole, participation per coordinate)
    let mut shares: Vec<(Complex64, Vec<f64>)> = Vec::new();
    // Oscillatory poles first; real ones only if there are too few (an overdamped slosh mode).
    let oscillatory = closed.iter().filter(|z| z.im > 0.0).count();
    let candidates = closed
        .iter()
        .filter(|z| z.im > 0.0 || (z.im == 0.0 && oscillatory < n));
    for &mu in candidates {
        let Some(v) = eigenvector(a_closed, mu) else {
            continue;
        };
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
        shares.push((mu, energy));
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

/// L(jω) from the closed- and open-loop poles: Π (jω − μ_i)/(jω − λ_i) − 1.
#[inline]
pub fn loop_response(closed: &[Complex64], open: &[Complex64], omega_rad_s: f64) -> Complex64 {
    let s = Complex64::new(0.0, omega_rad_s);
    // Two products and one division: a few dozen factors of size up to 1e4 stay far inside f64's range.
    let mut numerator = Complex64::new(1.0, 0.0);
    let mut denominator = Complex64::new(1.0, 0.0);
    for (mu, lambda) in closed.iter().zip(open) {
        numerator *= s - mu;
        denominator *= s - lambda;
    }
    numerator / denominator - 1.0
}

/// Multiples of |Re λ| around a lightly damped pole's frequency where the grid gets extra points.
const NEAR_POLE: [f64; 8] = [-4.0, -2.0, -1.0, -0.5, 0.5, 1.0, 2.0, 4.0];

fn crossovers(
    closed: &[Complex64],
    open: &[Complex64],
    points_per_decade: usize,
) -> (Vec<Crossover>, Vec<Crossover>) {
    let poles = || closed.iter().chain(open.iter());
    let magnitudes = poles().map(|z| z.norm()).filter(|&m| m > 1e-9);
    let (lo, hi) = magnitudes.fold((f64::INFINITY, 0.0f64), |(lo, hi), m| {
        (lo.min(m), hi.max(m))
    });
    let (lo, hi) = if hi > 0.0 {
        (0.01 * lo, 100.0 * hi)
    } else {
        (1e-3, 1e3)
    };
    let decades = (hi / lo).log10();
    let count = (decades * points_per_decade as f64).ceil() as usize + 1;
    let mut grid: Vec<f64> = Vec::with_capacity(count + NEAR_POLE.len() * closed.len());
    grid.extend((0..count).map(|i| lo * 10f64.powf(decades * i as f64 / (count - 1) as f64)));
    for z in poles() {
        if z.im > 0.0 && z.re.abs() < 0.5 * z.norm() {
            let width = z.re.abs().max(1e-9 * z.im);
            grid.extend(
                NEAR_POLE
                    .iter()
                    .map(|k| z.im + k * width)
                    .filter(|&w| w > lo && w < hi),
            );
        }
    }
    grid.sort_by(f64::total_cmp);
    grid.dedup();
    let at = |w: f64| loop_response(closed, open, w);
    let values: Vec<Complex64> = grid.iter().map(|&w| at(w)).collect();

    let mut gain = Vec::new();
    let mut phase = Vec::new();
    let log_gain = |l: Complex64| l.norm().ln();
    let sine = |l: Complex64| l.im / l.norm();
    for i in 0..grid.len().saturating_sub(1) {
        let (w0, w1) = (grid[i], grid[i + 1]);
        let (l0, l1) = (values[i], values[i + 1]);
        if !(l0.is_finite() && l1.is_finite()) {
            continue;
        }
        let (g0, g1) = (log_gain(l0), log_gain(l1));
        if g0.is_finite() && g1.is_finite() && (g0 > 0.0) != (g1 > 0.0) {
            let w = refine(|x| log_gain(at(x.exp())), w0.ln(), g0, w1.ln(), g1).exp();
            let l = at(w);
            let mut margin = 180.0 + l.arg().to_degrees();
            if margin > 180.0 {
                margin -= 360.0;
            }
            gain.push(Crossover {
                omega_rad_s: w,
                margin,
            });
        }
        let (p0, p1) = (sine(l0), sine(l1));
        if p0.is_finite()
            && p1.is_finite()
            && (p0 > 0.0) != (p1 > 0.0)
            && (l0.re < 0.0 || l1.re < 0.0)
        {
            let w = refine(|x| sine(at(x.exp())), w0.ln(), p0, w1.ln(), p1).exp();
            let l = at(w);
            // A sign change through a pole on the axis, or a crossing of the positive real axis, is not a phase
            // crossover.
            if l.is_finite() && l.re < 0.0 && (l.im / l.norm()).abs() < 1e-6 {
                phase.push(Crossover {
                    omega_rad_s: w,
                    margin: -20.0 * l.norm().log10(),
                });
            }
        }
    }
    (gain, phase)
}

/// A root of `f` in [a, b] (f(a), f(b) of opposite signs) by the Illinois variant of regula falsi.
fn refine(f: impl Fn(f64) -> f64, mut a: f64, mut fa: f64, mut b: f64, mut fb: f64) -> f64 {
    for _ in 0..100 {
        let c = b - fb * (b - a) / (fb - fa);
        if !c.is_finite() {
            return 0.5 * (a + b);
        }
        let fc = f(c);
        if fc == 0.0 || !fc.is_finite() {
            return c;
        }
        if (fc > 0.0) != (fb > 0.0) {
            (a, fa) = (b, fb);
        } else {
            fa *= 0.5;
        }
        (b, fb) = (c, fc);
        if (b - a).abs() <= 1e-13 * (1.0 + b.abs()) {
            break;
        }
    }
    b
}
