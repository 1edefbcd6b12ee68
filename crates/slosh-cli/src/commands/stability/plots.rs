//! The figures of `slosh stability`: closed-loop pole tracks, slosh damping and frequency, margins and the largest
//! real part, against mission time (burn times added end to end; coasts are not modelled), with a marker at each
//! maneuver's ignition.

use slosh::control::{SloshPole, StabilityPoint, StabilitySweep};
use slosh::mission::Mission;

use crate::plot::{ALARM, Figure, MAX_POINTS, REFERENCE, Series, Style, decimate};

/// One figure as written: `plots/{stem}.svg` and `.png`, and in the report under its caption.
#[derive(Debug, Clone, PartialEq)]
pub struct StabilityFigure {
    pub stem: String,
    pub caption: String,
    pub figure: Figure,
}

const TIME: &str = "burn time, burns end to end, coasts left out (s)";

pub fn figures(mission: &Mission, result: &StabilitySweep) -> Vec<StabilityFigure> {
    let axis = TimeAxis::new(mission, result);
    let mut out = pole_figures(mission, result);
    out.push(damping_figure(&axis));
    out.push(frequency_figure(&axis));
    out.push(gain_margin_figure(&axis));
    out.push(phase_margin_figure(&axis));
    out.push(real_part_figure(&axis));
    out
}

/// The time axis the figures after the poles share, and the curves they draw on it.
struct TimeAxis<'a> {
    mission: &'a Mission,
    result: &'a StabilitySweep,
    /// The coast time before each maneuver, s.
    coast_before: Vec<f64>,
    /// Every slosh mode met in the sweep, as (tank, n), sorted.
    coordinates: Vec<(usize, usize)>,
}

impl<'a> TimeAxis<'a> {
    fn new(mission: &'a Mission, result: &'a StabilitySweep) -> Self {
        // The time axis lays the burns end to end: a coast (months of cruise) is left out, so that the burns keep
        // their width.
        let coast_before: Vec<f64> = result
            .timeline
            .maneuvers
            .iter()
            .scan(0.0, |coasted, summary| {
                let before = *coasted;
                if summary.kind == "coast" {
                    *coasted += summary.duration_s;
                }
                Some(before)
            })
            .collect();
        let mut coordinates: Vec<(usize, usize)> = result
            .points
            .iter()
            .flat_map(|p| p.analysis.slosh.iter().map(|s| (s.tank, s.n)))
            .collect();
        coordinates.sort_unstable();
        coordinates.dedup();
        TimeAxis {
            mission,
            result,
            coast_before,
            coordinates,
        }
    }

    fn powered(&self, p: &StabilityPoint) -> f64 {
        p.mission_time_s - self.coast_before[p.maneuver]
    }

    /// A figure on this axis, with a marker at each burn's ignition.
    fn figure(&self, title: &str, y_label: &str) -> Figure {
        let mut figure = Figure::new(title, TIME, y_label);
        for (k, summary) in self.result.timeline.maneuvers.iter().enumerate() {
            if summary.kind != "coast" {
                figure = figure.with_marker(
                    summary.start_mission_time_s - self.coast_before[k],
                    summary.name.clone(),
                );
            }
        }
        figure
    }

    /// One series per slosh mode of `value` at every point, as markers.
    fn slosh_series(&self, value: &dyn Fn(&SloshPole) -> f64) -> Vec<Series> {
        let label = |tank: usize, n: usize| format!("{} mode {n}", self.mission.tanks[tank].name);
        self.coordinates
            .iter()
            .map(|&(tank, n)| {
                let curve: Vec<(f64, f64)> = self
                    .result
                    .points
                    .iter()
                    .filter_map(|p| {
                        p.analysis
                            .slosh
                            .iter()
                            .find(|s| s.tank == tank && s.n == n)
                            .map(|s| (self.powered(p), value(s)))
                    })
                    .collect();
                Series::new(label(tank, n), decimate(curve, MAX_POINTS), Style::Markers)
            })
            .collect()
    }

    /// One curve over the mission, broken (a non-finite point) between maneuvers: a margin does not run on from one
    /// burn's cut-off to the next one's ignition.
    fn curve(&self, value: &dyn Fn(&StabilityPoint) -> Option<f64>) -> Vec<(f64, f64)> {
        let mut out = Vec::new();
        let mut previous = None;
        for p in &self.result.points {
            if let Some(v) = value(p) {
                if previous.is_some_and(|k| k != p.maneuver) {
                    out.push((self.powered(p), f64::NAN));
                }
                out.push((self.powered(p), v));
                previous = Some(p.maneuver);
            }
        }
        decimate(out, MAX_POINTS)
    }

    /// A dotted reference line at `y` over the whole axis; `None` with no points.
    fn level(&self, label: String, y: f64) -> Option<Series> {
        let points = &self.result.points;
        let (first, last) = (points.first()?, points.last()?);
        Some(
            Series::new(
                label,
                vec![(self.powered(first), y), (self.powered(last), y)],
                Style::Dotted,
            )
            .with_color(REFERENCE),
        )
    }
}

fn damping_figure(axis: &TimeAxis) -> StabilityFigure {
    let mut damping = axis.figure(
        "Closed-loop damping ratio of each slosh mode",
        "damping ratio ζ",
    );
    for series in axis.slosh_series(&|s| s.damping_ratio) {
        damping = damping.with_series(series);
    }
    let threshold = axis.result.autopilot.damping_threshold;
    if let Some(level) = axis.level(format!("threshold {threshold}"), threshold) {
        damping = damping.with_series(level);
    }
    StabilityFigure {
        stem: "02-slosh-damping".into(),
        caption: "Closed-loop damping ratio of each slosh mode (ζ = −Re λ/|λ|) against the flag threshold".into(),
        figure: damping,
    }
}

fn frequency_figure(axis: &TimeAxis) -> StabilityFigure {
    let mut frequency = axis.figure("Closed-loop frequency of each slosh mode", "|λ| (rad/s)");
    for series in axis.slosh_series(&|s| s.omega_rad_s) {
        frequency = frequency.with_series(series);
    }
    StabilityFigure {
        stem: "03-slosh-frequency".into(),
        caption: "Closed-loop slosh frequencies |λ|: the in-phase mode of tanks at one height is moved by the loop, \
                  the others stay at the tank's ω_n"
            .into(),
        figure: frequency,
    }
}

fn gain_margin_figure(axis: &TimeAxis) -> StabilityFigure {
    let gain = axis
        .figure(
            "Smallest gain margin (loop broken at the actuator)",
            "gain margin (dB)",
        )
        .with_series(Series::new(
            "closest to 0 dB",
            axis.curve(&|p| p.analysis.min_gain_margin_db.map(|c| c.margin)),
            Style::Line,
        ));
    StabilityFigure {
        stem: "04-gain-margin".into(),
        caption: "Smallest gain margin over all phase crossovers at each output time".into(),
        figure: gain,
    }
}

fn phase_margin_figure(axis: &TimeAxis) -> StabilityFigure {
    let phase = axis
        .figure(
            "Smallest phase margin (loop broken at the actuator)",
            "phase margin (deg)",
        )
        .with_series(Series::new(
            "closest to 0 deg",
            axis.curve(&|p| p.analysis.min_phase_margin_deg.map(|c| c.margin)),
            Style::Line,
        ));
    StabilityFigure {
        stem: "05-phase-margin".into(),
        caption: "Smallest phase margin over all gain crossovers at each output time".into(),
        figure: phase,
    }
}

fn real_part_figure(axis: &TimeAxis) -> StabilityFigure {
    let mut real = axis
        .figure("Largest real part of a closed-loop pole", "max Re λ (1/s)")
        .with_series(Series::new(
            "max Re λ",
            axis.curve(&|p| Some(p.analysis.max_real_part_1_s)),
            Style::Line,
        ))
        .with_y_include(0.0);
    // The stability boundary, drawn so that a curve above it reads as unstable at a glance.
    if let Some(level) = axis.level("Re λ = 0: above, unstable".into(), 0.0) {
        real = real.with_series(level);
    }
    StabilityFigure {
        stem: "06-max-real-part".into(),
        caption: "The largest real part of any closed-loop pole (above 0: unstable)".into(),
        figure: real,
    }
}

/// The closed-loop poles in the upper half plane: the whole cloud, and the strip along the imaginary axis where the
/// slosh poles sit, scaled so that a pole right of it (unstable, a red cross) is clear of the frame and of the
/// `Re = 0` line.
fn pole_figures(mission: &Mission, result: &StabilitySweep) -> Vec<StabilityFigure> {
    let points = &result.points;
    let upper = |k: usize| {
        points
            .iter()
            .filter(move |p| p.maneuver == k)
            .flat_map(|p| p.analysis.poles.iter().filter(|z| z.im >= 0.0))
    };
    let unstable: Vec<(f64, f64)> = (0..mission.maneuvers.len())
        .flat_map(upper)
        .filter(|z| z.re > 0.0)
        .map(|z| (z.re, z.im))
        .collect();
    let max_re = unstable.iter().map(|p| p.0).fold(0.0, f64::max);
    // The strip: as wide as the most damped slosh pole reaches left, and twice the most unstable pole's real part
    // to the right, so that pole sits well inside the frame.
    let slosh_reach = points
        .iter()
        .flat_map(|p| p.analysis.slosh.iter().map(|s| -s.pole.re))
        .filter(|r| r.is_finite())
        .fold(0.0, f64::max);
    let strip = 1.2 * slosh_reach.max(2.0 * max_re).max(1e-3);
    let figure = |title: &str, keep: &dyn Fn(f64) -> bool, right: f64| {
        let mut figure = Figure::new(title, "real part (1/s)", "imaginary part (rad/s)")
            .with_marker(0.0, "Re = 0")
            .with_x_include(right);
        for (k, maneuver) in mission.maneuvers.iter().enumerate() {
            let cloud: Vec<(f64, f64)> = upper(k)
                .filter(|z| z.re <= 0.0 && keep(z.re))
                .map(|z| (z.re, z.im))
                .collect();
            if !cloud.is_empty() {
                figure = figure.with_series(Series::new(
                    maneuver.name.clone(),
                    decimate(cloud, 4 * MAX_POINTS),
                    Style::Markers,
                ));
            }
        }
        if !unstable.is_empty() {
            figure = figure.with_series(
                Series::new(
                    format!("Re > 0: unstable ({} poles)", unstable.len()),
                    decimate(unstable.clone(), 4 * MAX_POINTS),
                    Style::Crosses,
                )
                .with_color(ALARM),
            );
        }
        figure
    };
    // Right of Re = 0: room for the unstable poles, and at least a twentieth of the plot so the line is off the frame.
    let min_re = (0..mission.maneuvers.len())
        .flat_map(upper)
        .map(|z| z.re)
        .filter(|r| r.is_finite())
        .fold(0.0, f64::min);
    let right = (1.5 * max_re).max(-0.05 * min_re);
    vec![
        StabilityFigure {
            stem: "01-poles".into(),
            caption: "Closed-loop pole tracks: every pole with Im ≥ 0 at every output time, one colour per \
                      maneuver; unstable poles (Re > 0) as red crosses"
                .into(),
            figure: figure(
                "Closed-loop poles over the mission (upper half plane)",
                &|_| true,
                right,
            ),
        },
        StabilityFigure {
            stem: "01-poles-near-axis".into(),
            caption: format!(
                "The same poles near the imaginary axis (Re from {:.3} 1/s), where the slosh poles sit: an unstable \
                 one shows right of the Re = 0 line",
                -strip
            ),
            figure: figure(
                "Closed-loop poles near the imaginary axis",
                &|re| re >= -strip,
                (1.5 * max_re).max(0.05 * strip),
            )
            .with_x_include(-strip),
        },
    ]
}

#[cfg(test)]
mod tests {
    use super::*;
    use slosh::control::{Autopilot, StabilityOptions, VehicleGeometry, sweep};
    use slosh::mission::{FlyOptions, presets};

    fn sweep_of(name: &str) -> (Mission, StabilitySweep) {
        let preset = presets().iter().find(|p| p.name == name).unwrap();
        let mission = Mission::from_toml_str(preset.toml, name).unwrap();
        let autopilot = Autopilot::from_toml_str(preset.toml, name)
            .unwrap()
            .unwrap();
        let geometry = VehicleGeometry::from_mission(&mission).unwrap();
        let options = StabilityOptions {
            fly: FlyOptions {
                step_s: 20.0,
                n_modes: 1,
            },
            ..StabilityOptions::default()
        };
        let result = sweep(&mission, &geometry, &autopilot, &options).unwrap();
        (mission, result)
    }

    /// voyager-maximum's orbit trim: every right-half-plane pole is drawn as a red cross, and both pole figures
    /// reach right of the largest real part by half of it, so no unstable pole sits on the frame; the near-axis
    /// figure is at most a few times wider than the slosh poles' reach, so they are not squeezed onto Re = 0.
    #[test]
    fn unstable_poles_are_red_and_inside_the_frame() {
        let (mission, result) = sweep_of("voyager-maximum");
        let max_re = result
            .points
            .iter()
            .map(|p| p.analysis.max_real_part_1_s)
            .fold(f64::NEG_INFINITY, f64::max);
        assert!(max_re > 0.05, "{max_re}");
        let figures = pole_figures(&mission, &result);
        assert_eq!(figures[1].stem, "01-poles-near-axis");
        for f in &figures {
            let unstable = f
                .figure
                .series
                .iter()
                .find(|s| s.style == Style::Crosses)
                .unwrap();
            assert_eq!(unstable.color, Some(ALARM));
            assert!(unstable.points.iter().all(|p| p.0 > 0.0));
            let right = f.figure.x_include.iter().copied().fold(f64::MIN, f64::max);
            assert!(right >= 1.5 * max_re - 1e-12, "{}: {right}", f.stem);
            assert!(f.figure.markers.iter().any(|m| m.x == 0.0));
        }
        let left = figures[1]
            .figure
            .x_include
            .iter()
            .copied()
            .fold(0.0, f64::min);
        assert!((-10.0 * max_re.max(0.3)..-0.05).contains(&left), "{left}");
    }

    /// A stable mission has no unstable series, and Re = 0 still stands off the frame.
    #[test]
    fn a_stable_mission_has_no_unstable_series() {
        let (mission, result) = sweep_of("voyager-1973");
        for f in pole_figures(&mission, &result) {
            assert!(f.figure.series.iter().all(|s| s.style != Style::Crosses));
            assert!(f.figure.x_include.iter().any(|&x| x > 0.0), "{}", f.stem);
        }
    }
}
