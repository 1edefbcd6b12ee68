//! Reproducible draws: a counter-based generator (case k's numbers are a pure function of the seed, k and the
//! input's stream, so no thread order or earlier case can change them), and the normal distribution's CDF and
//! inverse for sampling by inversion.

/// The SplitMix64 output function (Steele, Lea and Flood, "Fast splittable pseudorandom number generators",
/// OOPSLA 2014; the constants of its `mix64` variant 13 from D. Stafford's "Better bit mixing", 2011): a bijection
/// of 64-bit words whose output passes BigCrush when fed a counter.
fn mix64(z: u64) -> u64 {
    let mut z = z.wrapping_add(0x9E37_79B9_7F4A_7C15);
    z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
    z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
    z ^ (z >> 31)
}

/// A uniform variate in the open interval (0, 1) for (seed, case, stream): the 53 top bits of the mixed counter,
/// centred in their cell, so neither 0 nor 1 is ever returned (the inverse normal CDF is infinite there).
pub fn uniform(seed: u64, case: u64, stream: u64) -> f64 {
    let x = mix64(mix64(mix64(seed) ^ case) ^ stream);
    ((x >> 11) as f64 + 0.5) * (1.0 / (1u64 << 53) as f64)
}

/// A stable 64-bit key of a text (FNV-1a, Fowler–Noll–Vo): an input's stream is the key of its group's name or of
/// its path, so adding or reordering inputs does not change the draws of the others.
pub fn stream_key(text: &str) -> u64 {
    text.bytes().fold(0xcbf2_9ce4_8422_2325, |hash, byte| {
        (hash ^ u64::from(byte)).wrapping_mul(0x0000_0100_0000_01B3)
    })
}

/// The standard normal CDF Φ(x) = erfc(−x/√2)/2 (Abramowitz and Stegun 26.2.29), through libm's erfc, accurate in
/// both tails.
pub fn normal_cdf(x: f64) -> f64 {
    0.5 * libm::erfc(-x / std::f64::consts::SQRT_2)
}

/// The standard normal quantile Φ⁻¹(p), 0 < p < 1: Wichura's algorithm AS 241 (PPND16, Applied Statistics 37(3),
/// 1988, 477–484), rational approximations with a relative error below 1e-16. Coefficients lowest power first.
#[allow(clippy::excessive_precision)]
pub fn normal_quantile(p: f64) -> f64 {
    const A: [f64; 8] = [
        3.387132872796366608,
        133.14166789178437745,
        1971.5909503065514427,
        13731.693765509461125,
        45921.953931549871457,
        67265.770927008700853,
        33430.575583588128105,
        2509.0809287301226727,
    ];
    const B: [f64; 8] = [
        1.0,
        42.313330701600911252,
        687.1870074920579083,
        5394.1960214247511077,
        21213.794301586595867,
        39307.89580009271061,
        28729.085735721942674,
        5226.495278852545925,
    ];
    const C: [f64; 8] = [
        1.42343711074968357734,
        4.6303378461565452959,
        5.7694972214606914055,
        3.64784832476320460504,
        1.27045825245236838258,
        0.24178072517745061177,
        0.0227238449892691845833,
        7.7454501427834140764e-4,
    ];
    const D: [f64; 8] = [
        1.0,
        2.05319162663775882187,
        1.6763848301838038494,
        0.68976733498510000455,
        0.14810397642748007459,
        0.0151986665636164571966,
        5.475938084995344946e-4,
        1.05075007164441684324e-9,
    ];
    const E: [f64; 8] = [
        6.6579046435011037772,
        5.4637849111641143699,
        1.7848265399172913358,
        0.29656057182850489123,
        0.026532189526576123093,
        0.0012426609473880784386,
        2.71155556874348757815e-5,
        2.01033439929228813265e-7,
    ];
    const F: [f64; 8] = [
        1.0,
        0.59983220655588793769,
        0.13692988092273580531,
        0.0148753612908506148525,
        7.868691311456132591e-4,
        1.8463183175100546818e-5,
        1.4215117583164458887e-7,
        2.04426310338993978564e-15,
    ];
    let horner = |c: &[f64; 8], x: f64| c.iter().rev().fold(0.0, |acc, &k| acc * x + k);
    let q = p - 0.5;
    if q.abs() <= 0.425 {
        let r = 0.180625 - q * q;
        return q * horner(&A, r) / horner(&B, r);
    }
    let tail = if q < 0.0 { p } else { 1.0 - p };
    let r = (-tail.ln()).sqrt();
    let value = if r <= 5.0 {
        horner(&C, r - 1.6) / horner(&D, r - 1.6)
    } else {
        horner(&E, r - 5.0) / horner(&F, r - 5.0)
    };
    if q < 0.0 { -value } else { value }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn quantile_inverts_the_cdf() {
        // Φ(Φ⁻¹(p)) = p through erfc, an independent function: to 1e-14 relative in the body, 1e-12 in the tails.
        for i in 1..2000 {
            let p = i as f64 / 2000.0;
            let back = normal_cdf(normal_quantile(p));
            assert!((back - p).abs() <= 1e-14 * p.max(1e-3), "p = {p}: {back}");
        }
        for p in [1e-300, 1e-100, 1e-20, 1e-10, 1e-5] {
            let back = normal_cdf(normal_quantile(p));
            assert!((back - p).abs() <= 1e-12 * p, "p = {p}: {back}");
        }
    }

    #[test]
    fn quantile_matches_published_values() {
        // Φ⁻¹(0.975) = 1.959963984540054 and Φ⁻¹(0.99865010196837) = 3 (Abramowitz and Stegun table 26.1).
        assert!((normal_quantile(0.975) - 1.959_963_984_540_054).abs() < 1e-15);
        assert!((normal_quantile(0.998_650_101_968_37) - 3.0).abs() < 1e-11);
        assert_eq!(normal_quantile(0.5), 0.0);
    }

    #[test]
    fn uniform_is_inside_the_unit_interval_and_depends_on_each_argument() {
        let u = uniform(1, 2, 3);
        assert!(u > 0.0 && u < 1.0);
        assert_ne!(u, uniform(2, 2, 3));
        assert_ne!(u, uniform(1, 3, 3));
        assert_ne!(u, uniform(1, 2, 4));
        assert_eq!(u, uniform(1, 2, 3));
    }

    #[test]
    fn uniform_passes_a_kolmogorov_smirnov_test() {
        // n = 20,000 draws of consecutive cases; the KS statistic's 1 % critical value is 1.628/√n (Smirnov 1948).
        let n = 20_000;
        let mut u: Vec<f64> = (0..n).map(|k| uniform(7, k, stream_key("x"))).collect();
        u.sort_by(f64::total_cmp);
        let d = u
            .iter()
            .enumerate()
            .map(|(i, &x)| (x - i as f64 / n as f64).max((i + 1) as f64 / n as f64 - x))
            .fold(0.0, f64::max);
        assert!(d < 1.628 / (n as f64).sqrt(), "D = {d}");
    }
}
