//! The sweep: the closed loop at every output time of a flown mission, on all cores.

use crate::mission::{Mission, OutsideModel, Timeline, TimelineRow, fly};

use super::{SkippedTime, StabilityOptions, StabilityPoint, StabilitySweep, analyse};
use crate::control::ControlError;
use crate::control::config::Autopilot;
use crate::control::vehicle::{VehicleGeometry, attached_items, pitch_plane};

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
    let times: Vec<&[TimelineRow]> = timeline.rows.chunks(n_tanks).collect();
    let point = |rows: &[TimelineRow]| -> Result<Point, ControlError> {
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
