//! Reading a mission file: the TOML structures as written (every quantity a spanned string), and the checks that
//! turn them into a [`Mission`], each failure a one-line `FILE:LINE:COLUMN: field: problem`.

use std::ops::Range;
use std::path::Path;

use serde::Deserialize;
use toml::Spanned;

use crate::damping::{DEFAULT_WAVE_AMPLITUDE_OVER_RADIUS, DampingSpec, RingBaffle};
use crate::fluid::{find_fluid, fluid_names};
use crate::model::WallCorrelation;
use crate::numeric::{AxisymmetricTank, contour};
use crate::units::{Dimension, parse_quantity};

use super::MissionError;
use super::config::{
    Burn, Coast, EndCondition, Engine, Maneuver, ManeuverKind, MassItem, Mission, Role, Tank,
    TankShape, read_text,
};
use super::location::{Location, line_column};

mod tank;

/// The physical range of a mission quantity, SI, and why nothing outside it is a tank, a propellant or a vehicle:
/// a value outside is refused where it is written (a thrust of 1e308 N would give an infinite Bond number, a position
/// of 1e308 m infinite inertias).
pub(super) struct Limits {
    min: f64,
    max: f64,
    /// Whether `min` itself is allowed (a mass of 0 is; a thrust of 0 is not).
    min_allowed: bool,
    unit: &'static str,
    why: &'static str,
}

const fn limits(
    min: f64,
    min_allowed: bool,
    max: f64,
    unit: &'static str,
    why: &'static str,
) -> Limits {
    Limits {
        min,
        max,
        min_allowed,
        unit,
        why,
    }
}

pub(super) const POSITION: Limits = limits(
    -1e4,
    true,
    1e4,
    "m",
    "a point of a vehicle, within 10 km of its origin",
);
pub(super) const ITEM_MASS: Limits = limits(
    0.0,
    true,
    1e8,
    "kg",
    "up to 100,000 t, above any vehicle built",
);
pub(super) const ITEM_INERTIA: Limits = limits(0.0, true, 1e12, "kg*m2", "up to 1e12 kg*m2");
pub(super) const THRUST: Limits = limits(
    1e-3,
    true,
    1e8,
    "N",
    "from a 1-mN thruster to 100 MN, above any engine built",
);
pub(super) const ISP: Limits = limits(
    1.0,
    true,
    1e5,
    "s",
    "from 1 s to 100,000 s, above electric propulsion",
);
pub(super) const MIXTURE_RATIO: Limits = limits(0.0, true, 100.0, "", "an O/F from 0 to 100");
pub(super) const DELTA_V: Limits = limits(0.0, false, 1e5, "m/s", "up to 100 km/s");
pub(super) const BURN_TIME: Limits = limits(0.0, false, 1e8, "s", "up to 1e8 s, about three years");
pub(super) const COAST: Limits = limits(0.0, false, 1e10, "s", "up to 1e10 s, about 300 years");
pub(super) const TANK_DIAMETER: Limits =
    limits(1e-3, true, 100.0, "m", "a tank from 1 mm to 100 m across");
pub(super) const TANK_LENGTH: Limits = limits(0.0, false, 1e3, "m", "up to 1 km");
pub(super) const TANK_VOLUME: Limits = limits(0.0, false, 1e6, "m3", "up to 1e6 m3");
pub(super) const LOAD_MASS: Limits = limits(0.0, false, 1e9, "kg", "up to 1e9 kg");
pub(super) const DENSITY: Limits = limits(
    10.0,
    true,
    3e4,
    "kg/m3",
    "a liquid, from liquid hydrogen (71 kg/m3) to mercury (13,534 kg/m3) with margin",
);
pub(super) const SURFACE_TENSION: Limits = limits(
    1e-5,
    true,
    10.0,
    "N/m",
    "a liquid's, from liquid helium (3.7e-4 N/m) to molten metals (about 2 N/m) with margin",
);
pub(super) const VISCOSITY: Limits = limits(
    1e-9,
    true,
    1.0,
    "m2/s",
    "a liquid's kinematic viscosity, from liquid helium (2e-8 m2/s) to heavy oils with margin",
);
pub(super) const BAFFLE_HEIGHT: Limits = limits(0.0, false, 1e3, "m", "up to 1 km");
pub(super) const WAVE_AMPLITUDE: Limits = limits(0.0, false, 100.0, "m", "up to 100 m");

/// A limit as written in a message: plain for ordinary magnitudes, exponent form for the extreme ones.
fn readable(value: f64) -> String {
    if value != 0.0 && !(1e-3..1e6).contains(&value.abs()) {
        format!("{value:e}")
    } else {
        format!("{value}")
    }
}

/// The longest name, characters: names become file names (plots/NAME-*.svg) and table cells.
pub const MAX_NAME_CHARS: usize = 64;

impl Mission {
    /// Reads and checks a mission file.
    pub fn load(path: &Path) -> Result<Mission, MissionError> {
        let source = path.display().to_string();
        let text = read_text(path)?;
        parse(&text, &source, path.parent())
    }

    /// Parses and checks mission TOML; `source` names it in messages. A contour `file` is read relative to the
    /// current directory.
    pub fn from_toml_str(text: &str, source: &str) -> Result<Mission, MissionError> {
        parse(text, source, None)
    }
}

/// Parses and checks mission TOML; `source` names it in messages.
fn parse(text: &str, source: &str, base_dir: Option<&Path>) -> Result<Mission, MissionError> {
    let file: MissionFile = toml::from_str(text).map_err(|error| {
        let span = error.span().unwrap_or(0..0);
        let field = field_at(text, &span);
        let problem = crate::error::with_suggestion(&error.message().trim().replace('\n', " "));
        at(text, source, &span, field, problem)
    })?;
    Checker {
        text,
        source,
        base_dir,
    }
    .mission(file)
}

// ---------------------------------------------------------------------------------------------------------------
// The file as written
// ---------------------------------------------------------------------------------------------------------------

type Text = Spanned<String>;

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct MissionFile {
    mission: Header,
    #[serde(default)]
    vehicle: VehicleFile,
    #[serde(default, rename = "tank")]
    tanks: Vec<TankFile>,
    #[serde(default, rename = "engine")]
    engines: Vec<EngineFile>,
    #[serde(default, rename = "maneuver")]
    maneuvers: Vec<ManeuverFile>,
    /// Read and checked by `control::config` from the same text.
    #[serde(default)]
    #[allow(dead_code)]
    autopilot: Option<serde::de::IgnoredAny>,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct Header {
    name: Text,
    #[serde(default)]
    description: String,
}

#[derive(Deserialize, Default)]
#[serde(deny_unknown_fields)]
struct VehicleFile {
    #[serde(default, rename = "mass_item")]
    mass_items: Vec<MassItemFile>,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct MassItemFile {
    name: Text,
    mass: Text,
    position: Option<Spanned<PositionFile>>,
    pitch_inertia: Option<Text>,
}

/// A point in the body frame B, `{ x = "..", y = "..", z = ".." }`, every coordinate a length with a unit.
#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct PositionFile {
    x: Text,
    y: Text,
    z: Text,
}

// Shapes and end conditions are flat structs checked by hand, not serde enums: serde buffers the content of
// internally tagged or untagged enums, which loses the spans that `Spanned` needs for line:column.
#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct TankFile {
    name: Text,
    role: Spanned<Role>,
    fluid: Text,
    density: Option<Text>,
    surface_tension: Option<Text>,
    viscosity: Option<Text>,
    shape: Spanned<ShapeFile>,
    load_mass: Option<Text>,
    load_volume: Option<Text>,
    draw_fraction: Option<Spanned<f64>>,
    position: Option<Spanned<PositionFile>>,
    damping: Option<Text>,
    wave_amplitude: Option<Text>,
    #[serde(default)]
    baffle: Vec<BaffleFile>,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct BaffleFile {
    height: Text,
    width: Text,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct ShapeFile {
    kind: Text,
    diameter: Option<Text>,
    volume: Option<Text>,
    cylinder_length: Option<Text>,
    model: Option<Text>,
    file: Option<Text>,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct EngineFile {
    name: Text,
    thrust: Text,
    isp: Text,
    mixture_ratio: Spanned<f64>,
    gimbal: Option<Spanned<PositionFile>>,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct ManeuverFile {
    name: Text,
    kind: Option<Text>,
    engine: Option<Text>,
    thrust: Option<Text>,
    end: Option<Spanned<EndFile>>,
    duration: Option<Text>,
    #[serde(default)]
    jettison_before: Vec<Text>,
    #[serde(default)]
    jettison_after: Vec<Text>,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct EndFile {
    delta_v: Option<Text>,
    burn_time: Option<Text>,
    depleted: Option<Spanned<bool>>,
}

// ---------------------------------------------------------------------------------------------------------------
// Checking
// ---------------------------------------------------------------------------------------------------------------

fn at(
    text: &str,
    source: &str,
    span: &Range<usize>,
    field: impl Into<String>,
    problem: impl Into<String>,
) -> MissionError {
    let location = line_column(text, span.start);
    MissionError::At {
        file: source.to_string(),
        line: location.line,
        column: location.column,
        field: field.into(),
        problem: problem.into(),
    }
}

/// For a serde error, the name to blame: the key being assigned at the span (`mass` in `mass = 500`), else the key
/// at the span (an unknown key), else the header of the enclosing table.
fn field_at(text: &str, span: &Range<usize>) -> String {
    let is_key = |s: &str| {
        !s.is_empty()
            && s.chars()
                .all(|c| c.is_ascii_alphanumeric() || matches!(c, '_' | '-' | '.'))
    };
    let start = span.start.min(text.len());
    let before = text.get(..start).unwrap_or("");
    let line_prefix = &before[before.rfind('\n').map_or(0, |i| i + 1)..];
    if let Some(eq) = line_prefix.rfind('=') {
        let key_part = &line_prefix[..eq];
        let key = key_part[key_part.rfind(['{', ',']).map_or(0, |i| i + 1)..].trim();
        if is_key(key) && line_prefix[eq + 1..].trim().is_empty() {
            return key.to_string();
        }
    }
    let here = text.get(span.clone()).unwrap_or("").trim();
    if is_key(here)
        && !here
            .chars()
            .all(|c| c.is_ascii_digit() || c == '.' || c == '-')
    {
        return here.to_string();
    }
    let line_end = text[start..].find('\n').map_or(text.len(), |i| start + i);
    text[..line_end]
        .lines()
        .rev()
        .map(str::trim)
        .find(|line| line.starts_with('['))
        .map_or_else(|| "mission file".to_string(), str::to_string)
}

struct Checker<'a> {
    text: &'a str,
    source: &'a str,
    /// Where a contour `file` is relative to (the mission file's directory); the current directory if `None`.
    base_dir: Option<&'a Path>,
}

impl Checker<'_> {
    fn error<T>(
        &self,
        span: &Range<usize>,
        field: &str,
        problem: impl Into<String>,
    ) -> Result<T, MissionError> {
        Err(at(self.text, self.source, span, field, problem))
    }

    fn quantity(
        &self,
        field: &str,
        value: &Text,
        dimension: Dimension,
    ) -> Result<f64, MissionError> {
        parse_quantity(value.get_ref(), dimension).or_else(|error| {
            self.error(
                &value.span(),
                field,
                format!("'{}' {error}", value.get_ref()),
            )
        })
    }

    fn positive(
        &self,
        field: &str,
        value: &Text,
        dimension: Dimension,
    ) -> Result<f64, MissionError> {
        let si = self.quantity(field, value, dimension)?;
        if si <= 0.0 {
            return self.error(
                &value.span(),
                field,
                format!("'{}' must be positive", value.get_ref()),
            );
        }
        Ok(si)
    }

    /// A quantity within its physical [`Limits`].
    fn ranged(
        &self,
        field: &str,
        value: &Text,
        dimension: Dimension,
        limits: &Limits,
    ) -> Result<f64, MissionError> {
        let si = self.quantity(field, value, dimension)?;
        let text = value.get_ref();
        let (unit, why) = (limits.unit, limits.why);
        let problem = if !si.is_finite() {
            format!("'{text}' is not a finite number")
        } else if si < limits.min || (si == limits.min && !limits.min_allowed) {
            match (limits.min == 0.0, limits.min_allowed) {
                (true, false) => format!("'{text}' must be positive"),
                (true, true) => format!("'{text}' is negative; it must be zero or more"),
                _ => format!("'{text}' is below {} {unit} ({why})", readable(limits.min)),
            }
        } else if si > limits.max {
            format!("'{text}' is above {} {unit} ({why})", readable(limits.max))
        } else {
            return Ok(si);
        };
        self.error(&value.span(), field, problem)
    }

    /// A body-frame position; `field` is e.g. `tank.position`, and each coordinate is blamed as `tank.position.x`.
    fn position(
        &self,
        field: &str,
        position: &Option<Spanned<PositionFile>>,
    ) -> Result<Option<[f64; 3]>, MissionError> {
        let Some(position) = position else {
            return Ok(None);
        };
        let p = position.get_ref();
        let coordinate = |axis: &str, value: &Text| {
            self.ranged(
                &format!("{field}.{axis}"),
                value,
                Dimension::Length,
                &POSITION,
            )
        };
        Ok(Some([
            coordinate("x", &p.x)?,
            coordinate("y", &p.y)?,
            coordinate("z", &p.z)?,
        ]))
    }

    fn location(&self, span: &Range<usize>) -> Location {
        line_column(self.text, span.start)
    }

    fn name(&self, field: &str, name: &Text, taken: &[&str]) -> Result<String, MissionError> {
        let value = name.get_ref().trim();
        if value.is_empty() {
            return self.error(&name.span(), field, "must not be empty");
        }
        if value.chars().count() > MAX_NAME_CHARS {
            return self.error(
                &name.span(),
                field,
                format!(
                    "has {} characters; at most {MAX_NAME_CHARS} (names become file names)",
                    value.chars().count()
                ),
            );
        }
        if let Some(c) = value.chars().find(|c| c.is_control()) {
            return self.error(
                &name.span(),
                field,
                format!("contains the control character {c:?}; a name is one line of text"),
            );
        }
        if taken.contains(&value) {
            return self.error(&name.span(), field, format!("'{value}' is used twice"));
        }
        Ok(value.to_string())
    }

    fn mission(&self, file: MissionFile) -> Result<Mission, MissionError> {
        let mut mass_items: Vec<MassItem> = Vec::new();
        for item in &file.vehicle.mass_items {
            let names: Vec<&str> = mass_items.iter().map(|m| m.name.as_str()).collect();
            let name = self.name("vehicle.mass_item.name", &item.name, &names)?;
            let mass_kg = self.ranged(
                "vehicle.mass_item.mass",
                &item.mass,
                Dimension::Mass,
                &ITEM_MASS,
            )?;
            let pitch_inertia_kg_m2 = match &item.pitch_inertia {
                Some(value) => self.ranged(
                    "vehicle.mass_item.pitch_inertia",
                    value,
                    Dimension::MomentOfInertia,
                    &ITEM_INERTIA,
                )?,
                None => 0.0,
            };
            mass_items.push(MassItem {
                name,
                mass_kg,
                position_b_m: self.position("vehicle.mass_item.position", &item.position)?,
                pitch_inertia_kg_m2,
                location: self.location(&item.name.span()),
            });
        }

        if file.tanks.is_empty() {
            return self.error(&(0..0), "tank", "the mission has no [[tank]]");
        }
        let mut tanks: Vec<Tank> = Vec::new();
        for tank in &file.tanks {
            let names: Vec<&str> = tanks.iter().map(|t| t.name.as_str()).collect();
            let name = self.name("tank.name", &tank.name, &names)?;
            tanks.push(self.tank(tank, name)?);
        }
        self.draw_fractions(&file.tanks, &mut tanks)?;

        let mut engines: Vec<Engine> = Vec::new();
        for engine in &file.engines {
            let names: Vec<&str> = engines.iter().map(|e| e.name.as_str()).collect();
            let name = self.name("engine.name", &engine.name, &names)?;
            engines.push(self.engine(engine, name, &tanks)?);
        }

        if file.maneuvers.is_empty() {
            return self.error(&(0..0), "maneuver", "the mission has no [[maneuver]]");
        }
        let mut maneuvers: Vec<Maneuver> = Vec::new();
        let mut jettisoned: Vec<Option<String>> = vec![None; mass_items.len()];
        for maneuver in &file.maneuvers {
            let names: Vec<&str> = maneuvers.iter().map(|m| m.name.as_str()).collect();
            let name = self.name("maneuver.name", &maneuver.name, &names)?;
            maneuvers.push(self.maneuver(
                maneuver,
                name,
                &engines,
                &mass_items,
                &mut jettisoned,
            )?);
        }

        Ok(Mission {
            source: self.source.to_string(),
            name: self.name("mission.name", &file.mission.name, &[])?,
            description: file.mission.description,
            mass_items,
            tanks,
            engines,
            maneuvers,
        })
    }

    fn engine(
        &self,
        engine: &EngineFile,
        name: String,
        tanks: &[Tank],
    ) -> Result<Engine, MissionError> {
        let thrust_n = self.ranged("engine.thrust", &engine.thrust, Dimension::Force, &THRUST)?;
        let isp_s = self.ranged("engine.isp", &engine.isp, Dimension::Time, &ISP)?;
        let ratio = *engine.mixture_ratio.get_ref();
        let span = engine.mixture_ratio.span();
        if !(ratio.is_finite() && ratio >= 0.0) {
            return self.error(
                &span,
                "engine.mixture_ratio",
                format!("{ratio} must be a finite O/F of zero or more"),
            );
        }
        if ratio > MIXTURE_RATIO.max {
            return self.error(
                &span,
                "engine.mixture_ratio",
                format!("{ratio} is above 100 ({})", MIXTURE_RATIO.why),
            );
        }
        for role in [Role::Fuel, Role::Oxidizer] {
            let share = role.flow_share(ratio);
            let supply: f64 = tanks
                .iter()
                .filter(|t| t.role == role)
                .map(|t| t.draw_fraction)
                .sum();
            if share > 0.0 && supply <= 0.0 {
                return self.error(
                    &span,
                    "engine.mixture_ratio",
                    format!(
                        "O/F {ratio} needs {} ({:.1} % of the flow) but no {} tank supplies any",
                        role.as_str(),
                        100.0 * share,
                        role.as_str()
                    ),
                );
            }
        }
        Ok(Engine {
            name,
            thrust_n,
            isp_s,
            mixture_ratio: ratio,
            gimbal_position_b_m: self.position("engine.gimbal", &engine.gimbal)?,
            location: self.location(&engine.name.span()),
        })
    }

    fn maneuver(
        &self,
        maneuver: &ManeuverFile,
        name: String,
        engines: &[Engine],
        items: &[MassItem],
        jettisoned: &mut [Option<String>],
    ) -> Result<Maneuver, MissionError> {
        let kind = match &maneuver.kind {
            None => ManeuverKind::Burn(self.burn(maneuver, engines)?),
            Some(kind) => match kind.get_ref().as_str() {
                "burn" => ManeuverKind::Burn(self.burn(maneuver, engines)?),
                "coast" => ManeuverKind::Coast(self.coast(maneuver)?),
                other => {
                    return self.error(
                        &kind.span(),
                        "maneuver.kind",
                        format!("unknown kind '{other}' (known: burn, coast)"),
                    );
                }
            },
        };
        let mut lists = [Vec::new(), Vec::new()];
        for (list, (field, names)) in lists.iter_mut().zip([
            ("maneuver.jettison_before", &maneuver.jettison_before),
            ("maneuver.jettison_after", &maneuver.jettison_after),
        ]) {
            for item in names {
                let wanted = item.get_ref();
                let Some(index) = items.iter().position(|m| &m.name == wanted) else {
                    let known: Vec<&str> = items.iter().map(|m| m.name.as_str()).collect();
                    return self.error(
                        &item.span(),
                        field,
                        format!("unknown mass item '{wanted}' (known: {})", known.join(", ")),
                    );
                };
                if let Some(when) = &jettisoned[index] {
                    return self.error(
                        &item.span(),
                        field,
                        format!("mass item '{wanted}' is already jettisoned {when}"),
                    );
                }
                let when = if field.ends_with("before") {
                    "before"
                } else {
                    "after"
                };
                jettisoned[index] = Some(format!("{when} maneuver '{name}'"));
                list.push(index);
            }
        }
        let [jettison_before, jettison_after] = lists;
        Ok(Maneuver {
            name,
            kind,
            jettison_before,
            jettison_after,
        })
    }

    /// A burn: `engine` and `end` required, `thrust` optional, no `duration`.
    fn burn(&self, maneuver: &ManeuverFile, engines: &[Engine]) -> Result<Burn, MissionError> {
        if let Some(duration) = &maneuver.duration {
            return self.error(
                &duration.span(),
                "maneuver.duration",
                "only a coast (kind = \"coast\") has a duration; a burn stops at its `end`",
            );
        }
        let Some(engine_text) = &maneuver.engine else {
            return self.error(
                &maneuver.name.span(),
                "maneuver.engine",
                "missing: a burn needs an engine (or kind = \"coast\" for a zero-thrust phase)",
            );
        };
        let Some(end_file) = &maneuver.end else {
            return self.error(
                &maneuver.name.span(),
                "maneuver.end",
                "missing: give end = { delta_v = \"200m/s\" }, { burn_time = \"300s\" } or { depleted = true }",
            );
        };
        let engine_name = engine_text.get_ref();
        let engine = engines
            .iter()
            .position(|e| &e.name == engine_name)
            .ok_or_else(|| {
                let known: Vec<&str> = engines.iter().map(|e| e.name.as_str()).collect();
                at(
                    self.text,
                    self.source,
                    &engine_text.span(),
                    "maneuver.engine",
                    format!(
                        "unknown engine '{engine_name}' (known: {})",
                        known.join(", ")
                    ),
                )
            })?;
        let thrust_n = match &maneuver.thrust {
            Some(thrust) => self.ranged("maneuver.thrust", thrust, Dimension::Force, &THRUST)?,
            None => engines[engine].thrust_n,
        };
        let end_span = end_file.span();
        let end = end_file.get_ref();
        let given = usize::from(end.delta_v.is_some())
            + usize::from(end.burn_time.is_some())
            + usize::from(end.depleted.is_some());
        if given != 1 {
            return self.error(
                &end_span,
                "maneuver.end",
                "give exactly one of delta_v = \"200m/s\", burn_time = \"300s\", depleted = true",
            );
        }
        let end_condition = if let Some(dv) = &end.delta_v {
            EndCondition::DeltaV {
                delta_v_m_s: self.ranged(
                    "maneuver.end.delta_v",
                    dv,
                    Dimension::Velocity,
                    &DELTA_V,
                )?,
            }
        } else if let Some(time) = &end.burn_time {
            EndCondition::BurnTime {
                burn_time_s: self.ranged(
                    "maneuver.end.burn_time",
                    time,
                    Dimension::Time,
                    &BURN_TIME,
                )?,
            }
        } else {
            let depleted = end.depleted.as_ref().expect("one end condition is present");
            if !depleted.get_ref() {
                return self.error(
                    &depleted.span(),
                    "maneuver.end.depleted",
                    "only `depleted = true` is meaningful",
                );
            }
            EndCondition::Depleted
        };
        Ok(Burn {
            engine,
            thrust_n,
            end: end_condition,
            end_location: line_column(self.text, end_span.start),
        })
    }

    /// A coast: a positive `duration`; no engine, thrust or end.
    fn coast(&self, maneuver: &ManeuverFile) -> Result<Coast, MissionError> {
        let burn_only = [
            (
                "maneuver.engine",
                maneuver.engine.as_ref().map(|e| e.span()),
            ),
            (
                "maneuver.thrust",
                maneuver.thrust.as_ref().map(|t| t.span()),
            ),
            ("maneuver.end", maneuver.end.as_ref().map(|e| e.span())),
        ];
        for (field, span) in burn_only {
            if let Some(span) = span {
                return self.error(
                    &span,
                    field,
                    "a coast has no engine, thrust or end (it lasts `duration` at zero thrust)",
                );
            }
        }
        let Some(duration) = &maneuver.duration else {
            return self.error(
                &maneuver.name.span(),
                "maneuver.duration",
                "missing: a coast needs a duration, e.g. duration = \"3h\"",
            );
        };
        Ok(Coast {
            duration_s: self.ranged("maneuver.duration", duration, Dimension::Time, &COAST)?,
        })
    }
}
