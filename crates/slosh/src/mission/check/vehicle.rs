//! The checks of the vehicle: its mass items and its engines (thrust, Isp, and a mixture ratio some tank supplies).

use super::*;

impl Checker<'_> {
    /// The vehicle's `[[vehicle.mass_item]]`s, each named once.
    pub(super) fn mass_items(&self, items: &[MassItemFile]) -> Result<Vec<MassItem>, MissionError> {
        let mut mass_items: Vec<MassItem> = Vec::new();
        for item in items {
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
        Ok(mass_items)
    }

    pub(super) fn engine(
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
}
