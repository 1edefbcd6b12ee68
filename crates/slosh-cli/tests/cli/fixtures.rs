//! The small mission the flight tests vary: a 1000-kg bus, a fuel tank `fuel` (A-50, 500 kg) and an oxidizer tank
//! `ox` (N2O4) of 1 m diameter, and a 4-kN engine `main` (Isp 300 s, O/F 1.6); each test adds its maneuvers and
//! changes what it tests. Macros of string literals, so that a test's mission is still one `const` text, a whole
//! mission file as a user writes it (tests edit it with `replacen`).

/// `[mission]` named `$name`, and the bus.
macro_rules! mission_header {
    ($name:literal) => {
        concat!(
            "[mission]\nname = \"",
            $name,
            "\"\n\n[[vehicle.mass_item]]\nname = \"bus\"\nmass = \"1000kg\"\n"
        )
    };
}

/// A 1-m equivalent cylinder of 1 m³, as a `shape` value.
macro_rules! cylinder_shape {
    () => {
        r#"{ kind = "equivalent_cylinder", diameter = "1m", volume = "1m3" }"#
    };
}

/// A 1-m capsule with a 0.5-m straight part, as a `shape` value.
macro_rules! capsule_shape {
    () => {
        r#"{ kind = "capsule", diameter = "1m", cylinder_length = "0.5m" }"#
    };
}

/// The fuel tank: A-50 in the 1-m cylinder, 500 kg (its last line is `load_mass`, so a test may add keys).
macro_rules! fuel_tank {
    () => {
        concat!(
            "\n[[tank]]\nname = \"fuel\"\nrole = \"fuel\"\nfluid = \"a50\"\nshape = ",
            cylinder_shape!(),
            "\nload_mass = \"500kg\"\n"
        )
    };
}

/// The oxidizer tank: N2O4 in the 1-m `cylinder` or `capsule`, `$load` (a mass with its unit).
macro_rules! ox_tank {
    (cylinder, $load:literal) => {
        concat!(
            "\n[[tank]]\nname = \"ox\"\nrole = \"oxidizer\"\nfluid = \"n2o4\"\nshape = ",
            cylinder_shape!(),
            "\nload_mass = \"",
            $load,
            "\"\n"
        )
    };
    (capsule, $load:literal) => {
        concat!(
            "\n[[tank]]\nname = \"ox\"\nrole = \"oxidizer\"\nfluid = \"n2o4\"\nshape = ",
            capsule_shape!(),
            "\nload_mass = \"",
            $load,
            "\"\n"
        )
    };
}

/// The 4-kN engine `main`.
macro_rules! main_engine {
    () => {
        "\n[[engine]]\nname = \"main\"\nthrust = \"4000N\"\nisp = \"300s\"\nmixture_ratio = 1.6\n"
    };
}
