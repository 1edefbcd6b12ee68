//! The cylinder model over many states at once: structure-of-arrays slices in and out, evaluated on SIMD lanes.
//!
//! [`CylinderModes::model_batch`] gives, for every state i of the input slices, what
//! [`CylinderModes::model_into`] gives for `CylinderState { radius_m: radius_m[i], .. }`: the same formulas (memo
//! Eqs. 22–26 and the pitch inertia I₀ of [`super::pitch`]), in the same order of operations, with the exponential
//! of every mode from [`super::vector_exp`] instead of the C library's (both within about an ulp), so the results
//! agree to round-off (the test below holds every output to 1e-13 relative). No allocation; no Python-side or
//! per-element work for a caller that already has contiguous arrays.
//!
//! The lanes are chosen at run time by [`pulp::Arch`]: AVX-512 (8 doubles, pulp's `x86-v4` feature) or AVX2+FMA (4)
//! on x86-64 processors that have them, NEON (2) on aarch64, one double at a time otherwise; the same code, generic
//! over [`pulp::Simd`], serves them all, and the build needs no `target-cpu` flag.
//! The last `len % lanes` states go through the same lane code on a padded copy.
//!
//! Per-mode outputs are mode-major: mode n (0-based k = n − 1) of state i is at `k * len + i`, so each mode is one
//! contiguous row, an array of shape (N, len) in C order.

use pulp::Simd;

use super::{CylinderModes, CylinderState, pitch_fast, vector_exp};
use crate::error::InputError;

/// The states of a batch: element i of every slice is state i. All four slices have the same length.
#[derive(Debug, Clone, Copy)]
pub struct CylinderBatch<'a> {
    /// Tank radius a, m.
    pub radius_m: &'a [f64],
    /// Liquid depth h, m.
    pub depth_m: &'a [f64],
    /// Settling acceleration g, m/s².
    pub accel_m_s2: &'a [f64],
    /// Liquid density ρ, kg/m³.
    pub density_kg_m3: &'a [f64],
}

/// Where a batch's model is written. Per-mode slices hold N × len values, mode-major (module docs); the fixed-mass
/// slices hold len values.
#[derive(Debug)]
pub struct CylinderBatchOut<'a> {
    /// ω_n, rad/s (Eqs. 11, 22).
    pub omega_rad_s: &'a mut [f64],
    /// m_n, kg (Eq. 23).
    pub mass_kg: &'a mut [f64],
    /// d_n, m, from the undisturbed free surface, positive up (Eq. 25).
    pub height_from_surface_m: &'a mut [f64],
    /// m₀, kg (Eq. 24).
    pub fixed_mass_kg: &'a mut [f64],
    /// d₀, m, the memo's fixed-mass height from the free surface, positive up (Eq. 26).
    pub fixed_height_memo_from_surface_m: &'a mut [f64],
    /// I₀, kg·m², the fixed mass's own pitch inertia ([`crate::MechanicalModel::fixed_inertia_kg_m2`]).
    pub fixed_inertia_kg_m2: &'a mut [f64],
}

/// Why a batch was refused.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[non_exhaustive]
pub enum BatchError {
    /// A slice's length does not fit the batch.
    #[error("{name} has {len} elements, expected {expected}")]
    Length {
        name: &'static str,
        len: usize,
        expected: usize,
    },
    /// State `index` is refused, with the error the single-state path gives for it.
    #[error("element {index}: {source}")]
    Element {
        index: usize,
        #[source]
        source: InputError,
    },
}

impl CylinderModes {
    /// The N-mode model of every state of `states`, written into `out`, on the widest SIMD lanes the processor has.
    ///
    /// On an error nothing is promised about `out` beyond the states before the refused one (those are written).
    /// ```
    /// use slosh::analytic::{CylinderBatch, CylinderBatchOut, CylinderModes};
    /// let modes = CylinderModes::new(2)?;
    /// let (radius, depth, accel, density) = ([0.6, 1.0], [0.9, 0.2], [9.8, 0.5], [1000.0, 1440.0]);
    /// let (mut omega, mut mass, mut height) = ([0.0; 4], [0.0; 4], [0.0; 4]);
    /// let (mut m0, mut d0, mut i0) = ([0.0; 2], [0.0; 2], [0.0; 2]);
    /// modes.model_batch(
    ///     CylinderBatch { radius_m: &radius, depth_m: &depth, accel_m_s2: &accel, density_kg_m3: &density },
    ///     CylinderBatchOut {
    ///         omega_rad_s: &mut omega, mass_kg: &mut mass, height_from_surface_m: &mut height,
    ///         fixed_mass_kg: &mut m0, fixed_height_memo_from_surface_m: &mut d0, fixed_inertia_kg_m2: &mut i0,
    ///     },
    /// )?;
    /// // Mode 1 of state 1 is omega[1]; mode 2 of state 0 is omega[2].
    /// assert!(omega[2] > omega[0]);
    /// # Ok::<(), Box<dyn std::error::Error>>(())
    /// ```
    pub fn model_batch(
        &self,
        states: CylinderBatch<'_>,
        out: CylinderBatchOut<'_>,
    ) -> Result<(), BatchError> {
        self.check_lengths(&states, &out)?;
        pulp::Arch::new().dispatch(Kernel {
            modes: self,
            states,
            out,
        })
    }

    /// As [`CylinderModes::model_batch`] on the lanes of `simd` (the tests run every arch).
    #[cfg(test)]
    pub(crate) fn model_batch_on<S: Simd>(
        &self,
        simd: S,
        states: CylinderBatch<'_>,
        out: CylinderBatchOut<'_>,
    ) -> Result<(), BatchError> {
        self.check_lengths(&states, &out)?;
        pulp::WithSimd::with_simd(
            Kernel {
                modes: self,
                states,
                out,
            },
            simd,
        )
    }

    fn check_lengths(
        &self,
        states: &CylinderBatch<'_>,
        out: &CylinderBatchOut<'_>,
    ) -> Result<(), BatchError> {
        let len = states.radius_m.len();
        let per_mode = len.saturating_mul(self.len());
        let slices = [
            ("depth_m", states.depth_m.len(), len),
            ("accel_m_s2", states.accel_m_s2.len(), len),
            ("density_kg_m3", states.density_kg_m3.len(), len),
            ("omega_rad_s", out.omega_rad_s.len(), per_mode),
            ("mass_kg", out.mass_kg.len(), per_mode),
            (
                "height_from_surface_m",
                out.height_from_surface_m.len(),
                per_mode,
            ),
            ("fixed_mass_kg", out.fixed_mass_kg.len(), len),
            (
                "fixed_height_memo_from_surface_m",
                out.fixed_height_memo_from_surface_m.len(),
                len,
            ),
            ("fixed_inertia_kg_m2", out.fixed_inertia_kg_m2.len(), len),
        ];
        match slices.into_iter().find(|&(_, got, want)| got != want) {
            Some((name, len, expected)) => Err(BatchError::Length {
                name,
                len,
                expected,
            }),
            None => Ok(()),
        }
    }
}

/// The widest lane count of any arch pulp dispatches to (AVX-512: 8 doubles), for the padded last chunk.
const MAX_LANES: usize = 8;

struct Kernel<'a, 'o> {
    modes: &'a CylinderModes,
    states: CylinderBatch<'a>,
    out: CylinderBatchOut<'o>,
}

impl pulp::WithSimd for Kernel<'_, '_> {
    type Output = Result<(), BatchError>;

    #[inline(always)]
    fn with_simd<S: Simd>(self, simd: S) -> Self::Output {
        let Self {
            modes,
            states,
            mut out,
        } = self;
        let lanes = S::F64_LANES;
        assert!(lanes <= MAX_LANES, "{lanes} lanes");
        let len = states.radius_m.len();
        let full = len - len % lanes;
        for start in (0..full).step_by(lanes) {
            let load = |s: &[f64]| S::as_simd_f64s(&s[start..start + lanes]).0[0];
            let chunk = [
                load(states.radius_m),
                load(states.depth_m),
                load(states.accel_m_s2),
                load(states.density_kg_m3),
            ];
            model_chunk(simd, modes, chunk, &mut out, len, start, lanes)?;
        }
        if full < len {
            // A padded copy: the spare lanes hold a valid state and their results are dropped.
            let pad = |s: &[f64]| {
                let mut lanes_buf = [1.0; MAX_LANES];
                lanes_buf[..len - full].copy_from_slice(&s[full..]);
                S::as_simd_f64s(&lanes_buf[..lanes]).0[0]
            };
            let chunk = [
                pad(states.radius_m),
                pad(states.depth_m),
                pad(states.accel_m_s2),
                pad(states.density_kg_m3),
            ];
            model_chunk(simd, modes, chunk, &mut out, len, full, len - full)?;
        }
        Ok(())
    }
}

/// Lanes as a slice.
#[inline(always)]
fn lanes<S: Simd>(v: &S::f64s) -> &[f64] {
    pulp::bytemuck::cast_slice(core::slice::from_ref(v))
}

/// Writes the first `count` lanes of `v` at `row[start..]`.
#[inline(always)]
fn put<S: Simd>(row: &mut [f64], start: usize, count: usize, v: S::f64s) {
    if count == S::F64_LANES {
        S::as_mut_simd_f64s(&mut row[start..start + count]).0[0] = v;
    } else {
        row[start..start + count].copy_from_slice(&lanes::<S>(&v)[..count]);
    }
}

/// The model of `count` states (radius, depth, acceleration, density lanes) starting at state `start`:
/// [`CylinderModes::model_into`] lane by lane.
#[inline(always)]
fn model_chunk<S: Simd>(
    simd: S,
    modes: &CylinderModes,
    [a, h, g, rho]: [S::f64s; 4],
    out: &mut CylinderBatchOut<'_>,
    len: usize,
    start: usize,
    count: usize,
) -> Result<(), BatchError> {
    let splat = |x: f64| simd.splat_f64s(x);
    let (mul, add, sub) = (
        |x, y| simd.mul_f64s(x, y),
        |x, y| simd.add_f64s(x, y),
        |x, y| simd.sub_f64s(x, y),
    );
    let m = mul(mul(mul(mul(rho, splat(std::f64::consts::PI)), a), a), h);
    let inv_a = simd.div_f64s(splat(1.0), a);
    let a_over_h = simd.div_f64s(a, h);
    if !surely_valid(simd, [a, h, g, rho], m, mul(h, inv_a), mul(a, a_over_h)) {
        validate_lanes::<S>([a, h, g, rho], start, count)?;
    }

    let zero = splat(0.0);
    let (mut sum_a, mut sum_b, mut sum_al, mut sum_al2) = (zero, zero, zero, zero);
    let mut tanh_half_1 = zero;
    let half_h = mul(splat(0.5), h);
    let parts = modes
        .xi
        .iter()
        .zip(&modes.inv_xi2_minus_1)
        .zip(&modes.inv_xi);
    for (k, ((&xi, &inv), &inv_xi)) in parts.enumerate() {
        let (xi, inv, inv_xi) = (splat(xi), splat(inv), splat(inv_xi));
        let lambda = mul(xi, inv_a);
        let t = hyperbolic(simd, mul(lambda, h), mul(inv_xi, a_over_h));
        let a_n = mul(mul(splat(2.0), t.tanh_over_x), inv); // Eq. (23)
        // Eq. (A-137), multiplied left to right as model_into does.
        let b_n = [inv, inv_xi, inv_xi, a, a_over_h].into_iter().fold(
            mul(splat(2.0), sub(mul(splat(2.0), t.sech), splat(1.0))),
            mul,
        );
        sum_a = add(sum_a, a_n);
        sum_b = add(sum_b, b_n);
        if k == 0 {
            tanh_half_1 = t.tanh_half;
        }
        let height = mul(mul(mul(splat(-2.0), t.tanh_half), a), inv_xi); // Eq. (25)
        let l = add(height, half_h);
        let a_l = mul(a_n, l);
        sum_al = add(sum_al, a_l);
        sum_al2 = add(sum_al2, mul(a_l, l));
        let row = k * len;
        put::<S>(
            out.omega_rad_s,
            row + start,
            count,
            simd.sqrt_f64s(mul(mul(g, lambda), t.tanh)),
        ); // Eqs. (11), (22)
        put::<S>(out.mass_kg, row + start, count, mul(m, a_n));
        put::<S>(out.height_from_surface_m, row + start, count, height);
    }
    let b = sub(mul(mul(splat(0.25), a), a_over_h), half_h); // Eq. (A-138)
    let fixed_fraction = sub(splat(1.0), sum_a);
    put::<S>(out.fixed_mass_kg, start, count, mul(m, fixed_fraction)); // Eq. (24)
    put::<S>(
        out.fixed_height_memo_from_surface_m,
        start,
        count,
        simd.div_f64s(sub(b, sum_b), fixed_fraction),
    ); // Eq. (26)
    // I₀ as in model_into; the liquid's I/(m a²) is a table look-up per lane (pitch_fast), done lane by lane.
    let depth_ratio = mul(h, inv_a);
    let mut liquid = [0.0; MAX_LANES];
    for ((slot, &t), &tanh) in liquid
        .iter_mut()
        .zip(lanes::<S>(&depth_ratio))
        .zip(lanes::<S>(&tanh_half_1))
    {
        *slot = pitch_fast::inertia_per_mass_a2(t, Some(tanh));
    }
    let liquid = mul(mul(a, a), S::as_simd_f64s(&liquid[..S::F64_LANES]).0[0]);
    let inertia = mul(
        m,
        sub(
            sub(liquid, sum_al2),
            simd.div_f64s(mul(sum_al, sum_al), fixed_fraction),
        ),
    );
    put::<S>(out.fixed_inertia_kg_m2, start, count, inertia);
    Ok(())
}

/// True when every lane passes [`CylinderState::validated`] for certain: the same tests, with margins where the
/// scalar path's quotients (h/a, a²/h) are here products of reciprocals (a few ulp apart). Anything else goes to
/// the scalar test, which decides.
#[inline(always)]
fn surely_valid<S: Simd>(
    simd: S,
    fields: [S::f64s; 4],
    mass: S::f64s,
    depth_ratio: S::f64s,
    a2_over_h: S::f64s,
) -> bool {
    let within = |x, lo: f64, hi: f64| {
        simd.and_m64s(
            simd.greater_than_or_equal_f64s(x, simd.splat_f64s(lo)),
            simd.less_than_or_equal_f64s(x, simd.splat_f64s(hi)),
        )
    };
    let mut ok = within(mass, f64::MIN_POSITIVE, f64::MAX);
    for field in fields {
        ok = simd.and_m64s(ok, simd.greater_than_f64s(field, simd.splat_f64s(0.0)));
        ok = simd.and_m64s(
            ok,
            simd.less_than_or_equal_f64s(field, simd.splat_f64s(f64::MAX)),
        );
    }
    ok = simd.and_m64s(
        ok,
        within(depth_ratio, 1e-12 * (1.0 + 1e-14), 1e12 * (1.0 - 1e-14)),
    );
    ok = simd.and_m64s(
        ok,
        within(a2_over_h, 4.0 * f64::MIN_POSITIVE, 0.25 * f64::MAX),
    );
    let ok = simd.select_f64s(ok, simd.splat_f64s(1.0), simd.splat_f64s(0.0));
    simd.reduce_min_f64s(ok) == 1.0
}

/// The scalar path's validation of each of the first `count` lanes, naming the first refused state.
#[cold]
#[inline(never)]
fn validate_lanes<S: Simd>(
    [a, h, g, rho]: [S::f64s; 4],
    start: usize,
    count: usize,
) -> Result<(), BatchError> {
    let (a, h, g, rho) = (
        lanes::<S>(&a),
        lanes::<S>(&h),
        lanes::<S>(&g),
        lanes::<S>(&rho),
    );
    for lane in 0..count {
        CylinderState {
            radius_m: a[lane],
            depth_m: h[lane],
            accel_m_s2: g[lane],
            density_kg_m3: rho[lane],
        }
        .validated()
        .map_err(|source| BatchError::Element {
            index: start + lane,
            source,
        })?;
    }
    Ok(())
}

/// `super::Hyperbolic` on lanes.
struct Hyperbolic<V> {
    tanh: V,
    tanh_over_x: V,
    tanh_half: V,
    sech: V,
}

/// tanh x, tanh(x)/x, tanh(x/2) and sech x from e = e^{−x}, u = e − 1, exactly as `Hyperbolic::from_exponentials`.
#[inline(always)]
fn hyperbolic<S: Simd>(simd: S, x: S::f64s, inv_x: S::f64s) -> Hyperbolic<S::f64s> {
    let (e, u) = vector_exp::exponentials(simd, x);
    let one_plus_e2 = simd.add_f64s(simd.splat_f64s(1.0), simd.mul_f64s(e, e));
    let two_plus_u = simd.add_f64s(simd.splat_f64s(2.0), u);
    let r = simd.div_f64s(simd.splat_f64s(1.0), simd.mul_f64s(one_plus_e2, two_plus_u));
    let neg_u = simd.neg_f64s(u);
    let tanh = simd.mul_f64s(
        simd.mul_f64s(simd.mul_f64s(neg_u, two_plus_u), two_plus_u),
        r,
    );
    Hyperbolic {
        tanh,
        tanh_over_x: simd.mul_f64s(tanh, inv_x),
        tanh_half: simd.mul_f64s(simd.mul_f64s(neg_u, one_plus_e2), r),
        sech: simd.mul_f64s(
            simd.mul_f64s(simd.mul_f64s(simd.splat_f64s(2.0), e), two_plus_u),
            r,
        ),
    }
}

#[cfg(test)]
mod tests;
