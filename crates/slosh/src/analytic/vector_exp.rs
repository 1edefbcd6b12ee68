//! e^{−x} and e^{−x} − 1 on SIMD lanes, for the batch path of the cylinder model ([`super::batch`]): the one
//! transcendental of every mode, written with [`pulp`]'s portable operations so that it runs on whatever lanes the
//! processor has.
//!
//! ## Method
//! Cody–Waite range reduction and a truncated Taylor polynomial (W. J. Cody and W. Waite, *Software Manual for the
//! Elementary Functions*, 1980, ch. 6; the same reduction as fdlibm's `e_exp.c`). For y = −x ≤ 0:
//!
//! 1. k = round(y / ln 2) by the 1.5·2⁵² shifter: adding it rounds to an integer and leaves k in the low bits of
//!    the sum, from which 2^k is assembled in the exponent field.
//! 2. r = (y − k ln2_hi) − k ln2_lo with fdlibm's split of ln 2: ln2_hi has 21 trailing zero bits, so k ln2_hi is
//!    exact for |k| < 2²¹, and y − k ln2_hi is exact (Sterbenz); |r| ≤ ln(2)/2 + 1 ulp.
//! 3. p = e^r − 1 = r + r² Σ_{j=2}^{13} r^{j−2}/j!. On |r| ≤ 0.3466 the first neglected term, r¹⁴/14!, is below
//!    4.3e-18, 0.07 ulp of p; Horner's rounding adds about one ulp at most.
//! 4. e^y = 2^k (1 + p); e^y − 1 = 2^k p + (2^k − 1), exact in its last step when k ∈ {0, −1}, which is where
//!    the caller uses it (x < 0.5), so that the result keeps full relative precision as x → 0.
//!
//! The caller's range is x ∈ (0, 40] (past 40 it takes e^{−x} = 0, as the scalar path does); x is clamped to 41
//! here so that no lane's 2^k leaves the normal range whatever it holds. `accuracy_against_std` below measures the
//! error against the standard library's `exp` and `exp_m1` over that whole range: at most 2 ulp.

use pulp::Simd;

/// fdlibm's ln 2 split: ln2_hi = 0x3FE62E42FEE00000 (21 trailing zero bits), ln2_lo ≈ ln 2 − ln2_hi.
const LN2_HI: f64 = f64::from_bits(0x3FE6_2E42_FEE0_0000);
const LN2_LO: f64 = f64::from_bits(0x3DEA_39EF_3579_3C76);
const LOG2_E: f64 = std::f64::consts::LOG2_E;
/// 1.5·2⁵²: in [2⁵², 2⁵³) the spacing of doubles is 1, so `v + SHIFTER` is v rounded to an integer k, stored as
/// SHIFTER's bit pattern plus k.
const SHIFTER: f64 = 6_755_399_441_055_744.0;
/// 1/j! for j = 13 down to 2 (Horner order).
const TAYLOR: [f64; 12] = [
    1.0 / 6_227_020_800.0,
    1.0 / 479_001_600.0,
    1.0 / 39_916_800.0,
    1.0 / 3_628_800.0,
    1.0 / 362_880.0,
    1.0 / 40_320.0,
    1.0 / 5_040.0,
    1.0 / 720.0,
    1.0 / 120.0,
    1.0 / 24.0,
    1.0 / 6.0,
    0.5,
];

/// (2^k, e^r − 1) with e^{−x} = 2^k e^r, for x ∈ [0, ∞) (clamped to 41).
#[inline(always)]
pub(crate) fn reduced<S: Simd>(simd: S, x: S::f64s) -> (S::f64s, S::f64s) {
    let y = simd.neg_f64s(simd.min_f64s(x, simd.splat_f64s(41.0)));
    let shifted = simd.add_f64s(
        simd.mul_f64s(y, simd.splat_f64s(LOG2_E)),
        simd.splat_f64s(SHIFTER),
    );
    let k = simd.sub_f64s(shifted, simd.splat_f64s(SHIFTER));
    let r = simd.sub_f64s(
        simd.sub_f64s(y, simd.mul_f64s(k, simd.splat_f64s(LN2_HI))),
        simd.mul_f64s(k, simd.splat_f64s(LN2_LO)),
    );
    let mut poly = simd.splat_f64s(TAYLOR[0]);
    for &c in &TAYLOR[1..] {
        poly = simd.mul_add_e_f64s(poly, r, simd.splat_f64s(c));
    }
    let p = simd.mul_add_e_f64s(simd.mul_f64s(r, r), poly, r);
    (pow2(simd, shifted), p)
}

/// 2^k from `shifted` = SHIFTER + k (k ∈ [−60, 0]): the low 12 bits of its pattern plus the bias 1023 are the
/// biased exponent, moved to bit 52.
#[inline(always)]
fn pow2<S: Simd>(simd: S, shifted: S::f64s) -> S::f64s {
    let mut bits = simd.add_u64s(simd.transmute_u64s_f64s(shifted), simd.splat_u64s(1023));
    // The trait has no 64-bit shift; a loop over the lanes of a known count compiles to one vector shift.
    let lanes: &mut [u64] = pulp::bytemuck::cast_slice_mut(core::slice::from_mut(&mut bits));
    for lane in lanes {
        *lane <<= 52;
    }
    simd.transmute_f64s_u64s(bits)
}

/// (e^{−x}, e^{−x} − 1), both to full relative precision, by the same split as the scalar path's
/// `Hyperbolic::exponentials`: e^{−x} − 1 from the expm1 form below x = 0.5 (where 1 − e cancels) and e from it;
/// e from the exp form above, and e − 1 from it; past x = 40, (0, −1).
#[inline(always)]
pub(crate) fn exponentials<S: Simd>(simd: S, x: S::f64s) -> (S::f64s, S::f64s) {
    let one = simd.splat_f64s(1.0);
    let (two_k, p) = reduced(simd, x);
    let u_small = simd.add_f64s(simd.mul_f64s(two_k, p), simd.sub_f64s(two_k, one));
    let e_small = simd.add_f64s(one, u_small);
    let e_mid = simd.mul_f64s(two_k, simd.add_f64s(one, p));
    let u_mid = simd.sub_f64s(e_mid, one);
    let small = simd.less_than_f64s(x, simd.splat_f64s(0.5));
    let large = simd.greater_than_f64s(x, simd.splat_f64s(40.0));
    let e = simd.select_f64s(small, e_small, e_mid);
    let u = simd.select_f64s(small, u_small, u_mid);
    (
        simd.select_f64s(large, simd.splat_f64s(0.0), e),
        simd.select_f64s(large, simd.splat_f64s(-1.0), u),
    )
}

#[cfg(test)]
pub(crate) mod tests {
    use super::*;
    use pulp::{Scalar, Scalar256b};

    /// Distance in units in the last place of `want`.
    pub(crate) fn ulps(got: f64, want: f64) -> f64 {
        if got == want {
            return 0.0;
        }
        let ulp = f64::from_bits(want.abs().to_bits() + 1) - want.abs();
        (got - want).abs() / ulp
    }

    /// Every lane of `f` applied to the chunks of `xs`, on the arch `simd`.
    fn on_lanes<S: Simd>(simd: S, xs: &[f64]) -> Vec<(f64, f64)> {
        let lanes = S::F64_LANES;
        let mut out = Vec::new();
        for chunk in xs.chunks(lanes) {
            let mut buf = vec![1.0; lanes];
            buf[..chunk.len()].copy_from_slice(chunk);
            let x = S::as_simd_f64s(&buf).0[0];
            let (e, u) = exponentials(simd, x);
            let e: &[f64] = pulp::bytemuck::cast_slice(core::slice::from_ref(&e));
            let u: &[f64] = pulp::bytemuck::cast_slice(core::slice::from_ref(&u));
            out.extend(e.iter().zip(u).take(chunk.len()).map(|(&e, &u)| (e, u)));
        }
        out
    }

    /// The sweep: a log grid over 1e-13..41 (the batch reaches x = ξ₁·1e-12 for the thinnest layer it accepts),
    /// a fine linear grid over the reduction's switch points (x = k ln 2 ± ln(2)/2), 0.5 and 40 on either side.
    fn sweep() -> Vec<f64> {
        let mut xs: Vec<f64> = (0..=20_000)
            .map(|i| 10f64.powf(-13.0 + 14.6 * f64::from(i) / 20_000.0))
            .collect();
        xs.extend((0..=41_000).map(|i| f64::from(i) * 1e-3));
        for k in 0..60 {
            let edge = (f64::from(k) + 0.5) * std::f64::consts::LN_2;
            xs.extend([edge * (1.0 - 1e-16), edge, edge * (1.0 + 1e-16)]);
        }
        xs.extend([
            0.5f64.next_down(),
            0.5,
            40.0,
            40.0f64.next_up(),
            1e-300,
            f64::MIN_POSITIVE,
        ]);
        xs
    }

    /// e^{−x} within 2 ulp of std's exp over the whole range; e^{−x} − 1 within 2 ulp of std's exp_m1 where the
    /// batch takes it from the expm1 form (x < 0.5), and within 2 ulp of (std exp) − 1 above; (0, −1) past 40.
    fn check<S: Simd>(simd: S) {
        let xs = sweep();
        let mut worst = (0.0f64, 0.0f64);
        for (&x, (e, u)) in xs.iter().zip(on_lanes(simd, &xs)) {
            if x > 40.0 {
                assert_eq!((e, u), (0.0, -1.0), "x = {x}");
                continue;
            }
            let want_u = if x < 0.5 {
                (-x).exp_m1()
            } else {
                (-x).exp() - 1.0
            };
            let (de, du) = (ulps(e, (-x).exp()), ulps(u, want_u));
            worst = (worst.0.max(de), worst.1.max(du));
            assert!(
                de <= 2.0 && du <= 2.0,
                "x = {x}: e {e} ({de} ulp), u {u} ({du} ulp)"
            );
        }
        println!(
            "{simd:?}: worst e^-x {} ulp, e^-x - 1 {} ulp",
            worst.0, worst.1
        );
    }

    /// fdlibm's split: ln2_hi + ln2_lo is ln 2 to 2^-83 (the closest double to ln 2 is their rounded sum), and
    /// ln2_hi has 21 trailing zero bits.
    #[test]
    fn ln2_split() {
        assert_eq!(LN2_HI + LN2_LO, std::f64::consts::LN_2);
        assert_eq!(LN2_HI.to_bits().trailing_zeros(), 21);
    }

    #[test]
    fn accuracy_against_std() {
        check(Scalar);
        check(Scalar256b);
        pulp::Arch::new().dispatch(Dispatched);
    }

    struct Dispatched;
    impl pulp::WithSimd for Dispatched {
        type Output = ();
        fn with_simd<S: Simd>(self, simd: S) {
            check(simd)
        }
    }
}
