//! The study's figures: a fan chart of ω₁ against burn time per burn with the autopilot bandwidth marked, histograms
//! of the margins and slosh damping, and a scatter of the most influential input against its outcome.

use slosh::dispersions::stats::PERCENTILES;

use super::StudyResult;
use super::tables::outcome_columns;
use crate::plot::{Figure, PALETTE, REFERENCE, Series, Style};

/// One figure as written: `plots/{stem}.svg` and `.png`, and in the report under its caption.
pub struct StudyFigure {
    pub stem: String,
    pub caption: String,
    pub figure: Figure,
}

pub fn figures(result: &StudyResult) -> Vec<StudyFigure> {
    let mut out = fan_charts(result);
    out.extend(histograms(result));
    out.extend(scatter(result));
    out
}

fn burn_names(result: &StudyResult) -> Vec<(usize, String)> {
    result
        .nominal
        .maneuvers
        .iter()
        .enumerate()
        .filter(|(_, m)| m.burn().is_some())
        .map(|(k, m)| (k, m.name.clone()))
        .collect()
}

fn fan_charts(result: &StudyResult) -> Vec<StudyFigure> {
    let step_s = result.options.fly.step_s;
    let (low, high) = (PERCENTILES[0], PERCENTILES[4]);
    burn_names(result)
        .into_iter()
        .enumerate()
        .map(|(b, (k, name))| {
            let mut figure = Figure::new(
                format!("ω₁ of each tank over {name}: median and {low}–{high} % of the cases"),
                "time from ignition (s)",
                "ω₁ (rad/s)",
            );
            for (t, tank) in result.nominal.tanks.iter().enumerate() {
                let color = PALETTE[t % PALETTE.len()];
                let band = |which: usize| -> Vec<(f64, f64)> {
                    result
                        .envelopes
                        .iter()
                        .filter(|(key, ..)| key.burn == b && key.tank == t && key.mode == 0)
                        .filter_map(|(key, omega, _)| {
                            omega.map(|o| (key.time as f64 * step_s, o.percentiles[which]))
                        })
                        .collect()
                };
                // The two outer percentiles as one series, broken between them by a non-finite point.
                let mut outer = band(0);
                outer.push((f64::NAN, f64::NAN));
                outer.extend(band(4).into_iter().rev());
                figure = figure
                    .with_series(Series::new(format!("{} median", tank.name), band(2), Style::Line).with_color(color))
                    .with_series(
                        Series::new(format!("{} {low} % and {high} %", tank.name), outer, Style::Dotted)
                            .with_color(color),
                    );
            }
            // The autopilot's bandwidth: the nominal loop's lowest gain-crossover frequency at each analysed time.
            if let Some(sweep) = &result.nominal_sweep {
                let crossover: Vec<(f64, f64)> = sweep
                    .points
                    .iter()
                    .filter(|p| p.maneuver == k)
                    .filter_map(|p| {
                        p.analysis
                            .gain_crossovers
                            .iter()
                            .map(|c| c.omega_rad_s)
                            .min_by(f64::total_cmp)
                            .map(|w| (p.t_s, w))
                    })
                    .collect();
                if !crossover.is_empty() {
                    figure = figure.with_series(
                        Series::new("autopilot bandwidth (nominal gain crossover)", crossover, Style::Dashed)
                            .with_color(REFERENCE),
                    );
                }
            }
            StudyFigure {
                stem: format!("{:02}-fan-omega-1-{name}", b + 1),
                caption: format!(
                    "ω₁ of each tank against time from ignition of {name}: the median (solid) and the {low} % and \
                     {high} % points (dotted) of the cases, against the nominal loop's gain-crossover frequency"
                ),
                figure,
            }
        })
        .collect()
}

/// (left edge, count) steps of a histogram of `values` in `bins` equal bins, closed as a staircase.
fn staircase(values: &[f64], bins: usize, lo: f64, hi: f64) -> Vec<(f64, f64)> {
    let width = if hi > lo {
        (hi - lo) / bins as f64
    } else {
        1.0
    };
    let mut counts = vec![0usize; bins];
    for v in values {
        let i = (((v - lo) / width) as usize).min(bins - 1);
        counts[i] += 1;
    }
    let mut out = vec![(lo, 0.0)];
    for (i, c) in counts.iter().enumerate() {
        let x0 = lo + i as f64 * width;
        out.push((x0, *c as f64));
        out.push((x0 + width, *c as f64));
    }
    out.push((lo + bins as f64 * width, 0.0));
    out
}

fn histograms(result: &StudyResult) -> Vec<StudyFigure> {
    let columns = outcome_columns(&result.nominal);
    let burns = burn_names(result);
    let quantities = [
        (
            "min_gain_margin_db",
            "gain margin closest to 0 dB over the burn (dB)",
            "gain margin",
        ),
        (
            "min_phase_margin_deg",
            "phase margin closest to 0° over the burn (deg)",
            "phase margin",
        ),
        (
            "min_slosh_damping_ratio",
            "smallest closed-loop slosh damping ratio over the burn",
            "slosh damping",
        ),
    ];
    let mut out = Vec::new();
    for (q, (suffix, x_label, what)) in quantities.iter().enumerate() {
        let per_burn: Vec<(String, Vec<f64>)> = burns
            .iter()
            .enumerate()
            .filter_map(|(b, (_, name))| {
                let column = columns
                    .iter()
                    .find(|c| c.burn == b && c.name.ends_with(suffix))?;
                let values: Vec<f64> = result
                    .runs
                    .iter()
                    .filter_map(|r| (column.read)(&r.outcome))
                    .filter(|v| v.is_finite())
                    .collect();
                (!values.is_empty()).then(|| (name.clone(), values))
            })
            .collect();
        if per_burn.is_empty() {
            continue;
        }
        let lo = per_burn
            .iter()
            .flat_map(|p| p.1.iter())
            .copied()
            .fold(f64::INFINITY, f64::min);
        let hi = per_burn
            .iter()
            .flat_map(|p| p.1.iter())
            .copied()
            .fold(f64::NEG_INFINITY, f64::max);
        let bins = (result.runs.len() as f64).sqrt().clamp(5.0, 60.0) as usize;
        let mut figure = Figure::new(
            format!("Distribution of the {what} over the cases"),
            *x_label,
            "cases",
        );
        // Distinct dashes as well as colours: the burns' histograms may lie on top of each other.
        let styles = [Style::Line, Style::Dashed, Style::Dotted];
        for (b, (name, values)) in per_burn.iter().enumerate() {
            figure = figure.with_series(
                Series::new(
                    name.clone(),
                    staircase(values, bins, lo, hi),
                    styles[b % styles.len()],
                )
                .with_color(PALETTE[b % PALETTE.len()]),
            );
        }
        if *suffix == "min_slosh_damping_ratio"
            && let Some(sweep) = &result.nominal_sweep
        {
            let threshold = sweep.autopilot.damping_threshold;
            figure = figure.with_marker(threshold, format!("threshold {threshold}"));
        }
        out.push(StudyFigure {
            stem: format!("{:02}-histogram-{}", 10 + q, suffix.replace('_', "-")),
            caption: format!(
                "Histogram of each burn's {what} over the cases ({bins} equal bins); the definitions are those of \
                 `slosh stability`"
            ),
            figure: figure.with_y_include(0.0),
        });
    }
    out
}

fn scatter(result: &StudyResult) -> Option<StudyFigure> {
    let columns = outcome_columns(&result.nominal);
    let inputs = &result.study.dispersions.inputs;
    // The outcome nearest to failing: the phase margin of the burn with the smallest median one; then the input
    // most correlated with it.
    let median = |column: &super::tables::OutcomeColumn| {
        let mut v: Vec<f64> = result
            .runs
            .iter()
            .filter_map(|r| (column.read)(&r.outcome))
            .filter(|v| v.is_finite())
            .collect();
        v.sort_by(f64::total_cmp);
        (!v.is_empty()).then(|| slosh::dispersions::stats::percentile(&v, 50.0))
    };
    let o = columns
        .iter()
        .enumerate()
        .filter(|(_, c)| c.name.ends_with(".min_phase_margin_deg"))
        .filter_map(|(o, c)| median(c).map(|m| (o, m)))
        .min_by(|a, b| a.1.total_cmp(&b.1))?
        .0;
    let y: Vec<f64> = result
        .runs
        .iter()
        .map(|r| (columns[o].read)(&r.outcome).unwrap_or(f64::NAN))
        .collect();
    let mut best: Option<(usize, usize, f64)> = None;
    for i in 0..inputs.len() {
        let x: Vec<f64> = result.runs.iter().map(|r| r.inputs_si[i]).collect();
        if let Some((r, _)) = slosh::dispersions::stats::correlation(&x, &y)
            && best.is_none_or(|b| r.abs() > b.2.abs())
        {
            best = Some((i, o, r));
        }
    }
    let (i, o, r) = best?;
    let column = &columns[o];
    let points: Vec<(f64, f64)> = result
        .runs
        .iter()
        .filter_map(|run| (column.read)(&run.outcome).map(|y| (run.inputs_si[i], y)))
        .filter(|(x, y)| x.is_finite() && y.is_finite())
        .collect();
    let points = crate::plot::decimate(points, crate::plot::MAX_POINTS);
    let input = &inputs[i];
    let unit = input.unit();
    let x_label = if unit.is_empty() {
        input.path.clone()
    } else {
        format!("{} ({unit})", input.path)
    };
    let figure = Figure::new(
        format!("The most influential input on {} (r = {r:.3})", column.name),
        x_label,
        column.name.clone(),
    )
    .with_series(Series::new("cases", points, Style::Markers).with_color(PALETTE[0]));
    Some(StudyFigure {
        stem: "20-scatter-most-influential".into(),
        caption: format!(
            "Each case's {} against its {}: the phase margin of the burn with the smallest median one, against the \
             input most correlated with it (Pearson r = {r:.3})",
            column.name, input.path
        ),
        figure,
    })
}
