//! The specular lobe's logarithm and exponential, written once for one lane or many.
//!
//! The lobe (1 − x)^shininess is exp(shininess · ln(1 − x)) ([`super::phong::lobe`]). The maths
//! library's `log1pf` and `expf` are one call a lane, and glibc picks their code by CPU (an FMA
//! variant here, an SSE2 one elsewhere), so the same bits on every CPU was a matter of testing.
//! These follow musl's (FreeBSD's) single-precision `log1pf` and `expf` — their reductions,
//! polynomials and constants, not bit for bit (one reduction for every x, k rounded half to even,
//! none of musl's shortcuts for small arguments) — written against [`Lane`] with plain IEEE
//! operations in a fixed order and no fused multiply-add: one lane and eight give the same
//! bits on any CPU by construction, and a group of lanes takes them in a few dozen vector
//! instructions. Both are within one unit in the last place of the exact value over the lobe's
//! domain (tested against `f64` below).

use super::lanes::Lane;

/// ln 2 split in two: the high part has trailing zero bits, so k·LN2_HI is exact for the
/// |k| ≤ 127 that occur here.
const LN2_HI: f32 = f32::from_bits(0x3F31_7180); // 0.693138122559
const LN2_LO: f32 = f32::from_bits(0x3717_F7D1); // 9.05800061445e-6
/// musl's minimax polynomial of (ln(1 + s) − ln(1 − s))/s − 2 in z = s², |s| ≤ 0.1716.
const LG1: f32 = f32::from_bits(0x3F2A_AAAA); // 0.666666627
const LG2: f32 = f32::from_bits(0x3ECC_CE13); // 0.400009722
const LG3: f32 = f32::from_bits(0x3E91_E9EE); // 0.284987867
const LG4: f32 = f32::from_bits(0x3E78_9E26); // 0.242790788

/// ln(1 − x) for x in [0, 1], keeping x's relative precision near 0 (where 1 − x itself has
/// lost it), −∞ at x = 1.
///
/// After musl's `log1pf(−x)`: u = 1 − x rounded, its rounding error carried as the correction
/// c ≈ ln(1 − x) − ln(u) = ((1 − u) − x)/u (1 − u is exact, by Sterbenz's lemma), u split as
/// (1 + f)·2^k with 1 + f in [√½, √2), and ln(1 + f) = 2·atanh(s) with s = f/(2 + f) by a
/// degree-8 polynomial in s. For x ≤ 2⁻²⁵, u rounds to 1 and the result is c = −x exactly (it
/// is −x for every x < 2⁻²⁴).
#[inline(always)]
pub fn ln_one_minus<L: Lane>(x: L) -> L {
    let one = x.splat(1.0);
    let u = one - x;
    let c = ((one - u) - x) / u;
    // u = 0 only at x = 1 (u is 0 or at least 2⁻²⁴ for x in [0, 1]).
    x.select(
        u.greater_than(x.splat(0.0)),
        ln_plus(u, c),
        x.splat(f32::NEG_INFINITY),
    )
}

/// ln(u) for a positive normal u (for sRGB's power curve, [`super::linear_to_srgb`]); other
/// values give some float, never a panic.
#[inline(always)]
pub fn ln<L: Lane>(u: L) -> L {
    ln_plus(u, u.splat(0.0))
}

/// ln(u) + c for a positive normal u and a small correction c, summed as musl sums them (c
/// joins the low-order terms before the large ones).
#[inline(always)]
fn ln_plus<L: Lane>(u: L, c: L) -> L {
    let (f, k) = u.split_log();
    let s = f / (u.splat(2.0) + f);
    let z = s * s;
    let w = z * z;
    let t1 = w * (u.splat(LG2) + w * u.splat(LG4));
    let t2 = z * (u.splat(LG1) + w * u.splat(LG3));
    let r = t2 + t1;
    let half_f_squared = u.splat(0.5) * f * f;
    s * (half_f_squared + r) + (k * u.splat(LN2_LO) + c) - half_f_squared + f + k * u.splat(LN2_HI)
}

/// ln 2 split for the exponential's reduction (k·EXP_LN2_HI exact for |k| < 2⁹), and 1/ln 2.
const EXP_LN2_HI: f32 = f32::from_bits(0x3F31_7200); // 0.693145751953
const EXP_LN2_LO: f32 = f32::from_bits(0x35BF_BE8E); // 1.42860676533e-6
const INV_LN2: f32 = f32::from_bits(0x3FB8_AA3B); // 1.44269502163
/// musl's minimax polynomial for r·(e^r + 1)/(e^r − 1), |r| ≤ 0.3457.
const P1: f32 = f32::from_bits(0x3E2A_AA8F); // 0.166666254
const P2: f32 = f32::from_bits(0xBB35_5215); // -0.00276673329
/// Below this (e^y < 2⁻¹²⁶ ≈ 1.2·10⁻³⁸, the smallest normal float) the result is taken as 0.
const EXP_UNDERFLOW: f32 = f32::from_bits(0xC2AE_AC50); // -87.3365479
/// 1.5·2²³: adding and subtracting it rounds a float of magnitude < 2²² to an integer (ties to
/// even), without a rounding instruction (x86-64's baseline has none).
const ROUND: f32 = 12_582_912.0;

/// e^y for y ≤ 0 (the lobe's exponent, shininess · ln(1 − x)): 1 at 0, 0 at −∞ and wherever
/// e^y < 2⁻¹²⁶ (also for NaN).
///
/// After musl's `expf`: y = k·ln 2 + r with k = round(y/ln 2) and |r| ≤ ½ ln 2, e^r from a
/// degree-4 rational form, e^y = e^r·2^k with 2^k built from its exponent bits.
#[inline(always)]
pub fn exp_non_positive<L: Lane>(y: L) -> L {
    let k = (y * y.splat(INV_LN2) + y.splat(ROUND)) - y.splat(ROUND);
    let hi = y - k * y.splat(EXP_LN2_HI);
    let lo = k * y.splat(EXP_LN2_LO);
    let r = hi - lo;
    let r2 = r * r;
    let c = r - r2 * (y.splat(P1) + r2 * y.splat(P2));
    let e_r = y.splat(1.0) + (r * c / (y.splat(2.0) - c) - lo + hi);
    let e_y = e_r * k.exp2_integer();
    y.select(y.greater_than(y.splat(EXP_UNDERFLOW)), e_y, y.splat(0.0))
}

#[cfg(test)]
mod tests {
    use super::*;

    /// How many floats lie between a and b (0 when equal).
    fn ulps(a: f32, b: f32) -> u32 {
        let key = |v: f32| {
            let bits = v.to_bits() as i64;
            if bits < 0x8000_0000 {
                bits
            } else {
                0x8000_0000 - bits
            }
        };
        (key(a) - key(b)).unsigned_abs() as u32
    }

    /// Every 97th float of [0, 1] and the edges of the domain.
    fn xs() -> impl Iterator<Item = f32> {
        (0..=1.0f32.to_bits())
            .step_by(97)
            .map(f32::from_bits)
            .chain([
                0.0,
                f32::MIN_POSITIVE,
                1e-30,
                5.9e-8,
                0.5,
                1.0 - f32::EPSILON / 2.0,
                1.0,
            ])
    }

    #[test]
    fn ln_one_minus_is_within_one_ulp_of_the_exact_logarithm() {
        let mut worst = 0;
        for x in xs() {
            let got = ln_one_minus(x);
            let exact = (-(x as f64)).ln_1p();
            if x == 1.0 {
                assert_eq!(got, f32::NEG_INFINITY);
                continue;
            }
            let u = ulps(got, exact as f32);
            assert!(u <= 1, "ln(1 − {x:e}) = {got:e}, exact {exact:e}: {u} ulps");
            worst = worst.max(u);
        }
        assert_eq!(ln_one_minus(0.0f32).to_bits(), 0, "ln 1 = +0");
        // Near 0 the relative precision of x survives, where 1 − x has none left.
        assert_eq!(ln_one_minus(1e-9f32), -1e-9);
        eprintln!("ln_one_minus: at most {worst} ulp off");
    }

    #[test]
    fn ln_is_within_one_ulp_of_the_exact_logarithm() {
        // Every 97th float of [2⁻¹²⁶, 1] (sRGB's domain), and 1.
        for u in (f32::MIN_POSITIVE.to_bits()..=1.0f32.to_bits())
            .step_by(97)
            .map(f32::from_bits)
            .chain([1.0, 0.5, 0.003_130_8])
        {
            let (got, exact) = (ln(u), (u as f64).ln());
            let off = ulps(got, exact as f32);
            assert!(off <= 1, "ln {u:e} = {got:e}, exact {exact:e}: {off} ulps");
        }
        assert_eq!(ln(1.0f32).to_bits(), 0, "ln 1 = +0");
    }

    #[test]
    fn exp_non_positive_is_within_one_ulp_of_the_exact_exponential() {
        let mut worst = 0;
        let start = (-0.0f32).to_bits();
        let end = 120.0f32.to_bits() | 0x8000_0000; // −120
        for bits in (start..=end).step_by(89) {
            let y = f32::from_bits(bits);
            let got = exp_non_positive(y);
            let exact = (y as f64).exp();
            if exact < f32::MIN_POSITIVE as f64 {
                // Below the smallest normal float the result is +0, never a subnormal.
                assert_eq!(got.to_bits(), 0, "e^{y} = {got:e}");
                continue;
            }
            let u = ulps(got, exact as f32);
            assert!(u <= 1, "e^{y:e} = {got:e}, exact {exact:e}: {u} ulps");
            worst = worst.max(u);
        }
        assert_eq!(exp_non_positive(0.0f32), 1.0);
        assert_eq!(exp_non_positive(-0.0f32), 1.0);
        assert_eq!(exp_non_positive(f32::NEG_INFINITY).to_bits(), 0);
        assert_eq!(exp_non_positive(f32::NAN).to_bits(), 0);
        eprintln!("exp_non_positive: at most {worst} ulp off");
    }
}
