//! Lanes: the arithmetic the lighting needs, for one pixel at a time (`f32`, glam's [`Vec3`]) or
//! for several pixels of a span at once (a SIMD vector of the `pulp` crate, [`Wide`]), so that
//! the lecture's formulas ([`phong`](super::phong)) are written once, generic over the lane type.
//!
//! Both kinds do the same IEEE operations in the same order — `max`/`min` as x86's `maxps`/`minps`
//! and glam's `max`/`min` (`a > b ? a : b`), no fused multiply-add anywhere, and the specular
//! lobe's and sRGB's `exp` and `ln` our own ([`exp_ln`](super::exp_ln), written against this
//! trait), not the C library's — so a SIMD render and a scalar render give the same bytes on any
//! CPU.
//!
//! Which instruction set runs is chosen at run time ([`arch`]): AVX-512 (16 lanes) where the CPU
//! has it, else AVX2 (8 lanes), otherwise `pulp`'s one-lane scalar backend. `PHONG_FIGURES_SIMD`
//! forces any of them, or (`off`) the plain per-pixel path, for comparing them on one machine.

use std::ops::{Add, Div, Mul, Sub};
use std::sync::OnceLock;

use glam::Vec3;
use pulp::Simd;
use pulp::bytemuck;

/// The most lanes any backend has (AVX-512's 16).
pub const MAX_LANES: usize = 16;

/// One value per lane: `f32` for one pixel, [`Wide`] for several.
pub trait Lane:
    Copy + Add<Output = Self> + Sub<Output = Self> + Mul<Output = Self> + Div<Output = Self>
{
    /// One truth value per lane.
    type Mask: Copy;
    /// How many pixels one value holds.
    const LANES: usize;
    /// `v` in every lane (`self` only says which instruction set).
    fn splat(self, v: f32) -> Self;
    /// Per lane, `self > other ? self : other` (so NaN in `self` gives `other`).
    fn max(self, other: Self) -> Self;
    /// Per lane, `self < other ? self : other`.
    fn min(self, other: Self) -> Self;
    /// The correctly rounded square root.
    fn sqrt(self) -> Self;
    /// Per lane, `self < other`.
    fn less_than(self, other: Self) -> Self::Mask;
    /// Per lane, `self > other`.
    fn greater_than(self, other: Self) -> Self::Mask;
    /// Per lane, both.
    fn and(self, a: Self::Mask, b: Self::Mask) -> Self::Mask;
    /// Per lane, `yes` where `mask` holds, else `no`.
    fn select(self, mask: Self::Mask, yes: Self, no: Self) -> Self;
    /// Whether `mask` holds in any lane.
    fn any(self, mask: Self::Mask) -> bool;
    /// 2^k for an integer-valued `self` = k in [−126, 127], exactly, from its exponent bits: the
    /// low bits of k + 127 + 2²³ are k + 127, shifted into the exponent field. (Other values give
    /// some finite or infinite float, never a panic.)
    fn exp2_integer(self) -> Self;
    /// For a positive normal `self` = u: (f, k) with u = (1 + f)·2^k, 1 + f in [√½, √2) and k an
    /// integer, from u's bits as musl's `log1pf` splits them (other values give some float, never
    /// a panic).
    fn split_log(self) -> (Self, Self);
    /// Lane k's value.
    fn get(self, k: usize) -> f32;
    /// The 8-bit levels round(v) of values v in [0, 255] (ties away from zero, as `f32::round`),
    /// one per lane, into `out` (up to its length).
    fn levels(self, out: &mut [u8]);
    /// The opaque RGBA bytes [round(r), round(g), round(b), 255] of values in [0, 255], `self`
    /// being r, one pixel per lane, into the start of `out`, which holds a whole group (4 bytes a
    /// lane; a shorter `out` panics). The passes write a span's covered pixels by
    /// [`Wide::rgba_where`].
    fn rgba(self, g: Self, b: Self, out: &mut [u8]);
}

impl Lane for f32 {
    type Mask = bool;
    const LANES: usize = 1;
    #[inline(always)]
    fn splat(self, v: f32) -> f32 {
        v
    }
    #[inline(always)]
    fn max(self, other: f32) -> f32 {
        if self > other { self } else { other }
    }
    #[inline(always)]
    fn min(self, other: f32) -> f32 {
        if self < other { self } else { other }
    }
    #[inline(always)]
    fn sqrt(self) -> f32 {
        f32::sqrt(self)
    }
    #[inline(always)]
    fn less_than(self, other: f32) -> bool {
        self < other
    }
    #[inline(always)]
    fn greater_than(self, other: f32) -> bool {
        self > other
    }
    #[inline(always)]
    fn and(self, a: bool, b: bool) -> bool {
        a && b
    }
    #[inline(always)]
    fn select(self, mask: bool, yes: f32, no: f32) -> f32 {
        if mask { yes } else { no }
    }
    #[inline(always)]
    fn any(self, mask: bool) -> bool {
        mask
    }
    #[inline(always)]
    fn exp2_integer(self) -> f32 {
        let biased = (self + SHIFTED_BIAS).to_bits() & MANTISSA;
        f32::from_bits(biased.wrapping_mul(1 << 23))
    }
    #[inline(always)]
    fn split_log(self) -> (f32, f32) {
        let shifted = self.to_bits().wrapping_add(ONE_BITS - HALF_SQRT2_BITS);
        let k = f32::from_bits((shifted >> 23) | INTEGER_BITS) - SHIFTED_BIAS;
        let reduced = f32::from_bits((shifted & MANTISSA).wrapping_add(HALF_SQRT2_BITS));
        (reduced - 1.0, k)
    }
    #[inline(always)]
    fn get(self, _: usize) -> f32 {
        self
    }
    #[inline(always)]
    fn levels(self, out: &mut [u8]) {
        if let Some(first) = out.first_mut() {
            *first = round_to_level(self);
        }
    }
    #[inline(always)]
    fn rgba(self, g: f32, b: f32, out: &mut [u8]) {
        out[..4].copy_from_slice(&[
            round_to_level(self),
            round_to_level(g),
            round_to_level(b),
            255,
        ]);
    }
}

/// round(v) for v in [0, 255], exactly as `f32::round` (halves away from zero), without its
/// library call or a float-to-integer conversion (Rust's saturating `as` costs about ten
/// instructions a channel): adding 2²³ rounds v to an integer (ties to even) held in the low
/// mantissa bits, and a tie that went down, v − r = ½ exactly, is taken up. Checked against
/// `f32::round` for every one of the 1.13·10⁹ floats in [0, 255] (once, by hand; the test in
/// `shading` checks each half-step and a sweep between). [`Wide::levels`] does the same
/// operations lane by lane.
#[inline(always)]
pub fn round_to_level(v: f32) -> u8 {
    let shifted = v + SHIFT;
    let rounded = shifted - SHIFT; // exact
    let level = (shifted.to_bits() & 0xFF) as u8;
    if v - rounded == 0.5 {
        level.wrapping_add(1)
    } else {
        level
    }
}

/// 2²³: at this size one unit in the last place is 1.
const SHIFT: f32 = 8_388_608.0;

/// 2²³ + 127, the exponent bias in the units of 2²³: for an integer k, k + this holds k + 127 in
/// its low mantissa bits ([`Lane::exp2_integer`]); from the float 2²³ + a biased exponent, minus
/// this leaves the exponent ([`Lane::split_log`]).
const SHIFTED_BIAS: f32 = 8_388_735.0;
/// The 23 mantissa bits of an f32.
const MANTISSA: u32 = 0x007F_FFFF;
/// The bits of 1.0 and of √½ (0x3f3504f3 = 0.70710677): [`Lane::split_log`] adds their
/// difference so that the exponent field turns over at √½ instead of 1.
const ONE_BITS: u32 = 0x3F80_0000;
const HALF_SQRT2_BITS: u32 = 0x3F35_04F3;
/// The bits of 2²³: or-ed with an integer n < 2²³ they give the float 2²³ + n.
const INTEGER_BITS: u32 = 0x4B00_0000;

/// Several pixels' values at once, in the registers of the instruction set `S`.
#[derive(Clone, Copy, Debug)]
pub struct Wide<S: Simd> {
    simd: S,
    v: S::f32s,
}

impl<S: Simd> Wide<S> {
    /// `v` in every lane.
    #[inline(always)]
    pub fn splat_in(simd: S, v: f32) -> Self {
        Wide {
            simd,
            v: simd.splat_f32s(v),
        }
    }

    /// The first lanes from `values` (at least [`Lane::LANES`] of them).
    #[inline(always)]
    pub fn load(simd: S, values: &[f32]) -> Self {
        let bytes = bytemuck::cast_slice::<f32, u8>(&values[..S::F32_LANES]);
        Wide {
            simd,
            v: bytemuck::pod_read_unaligned(bytes),
        }
    }

    /// Stores the lanes into the first [`Lane::LANES`] of `out`: one vector store, as [`Wide::load`]
    /// is one load. Not `pulp`'s `partial_store_f32s`, which calls through a table of masked-store
    /// functions even for a whole group. The span buffer ([`crate::raster`]'s rows pass) writes a
    /// span as whole groups, its last group overlapping the one before, and a span shorter than a
    /// group as one group blended into the values already there (on AVX2 in session 13 the
    /// blend measured slower than two overlapping pieces of constant size, stalling on the store
    /// just before it; with AVX-512's 16 lanes, where a short span took two pieces of a whole
    /// group's evaluation each, the blend measured faster: docs/speed-accuracy.md, "thirteenth
    /// pass").
    #[inline(always)]
    pub fn store(self, out: &mut [f32]) {
        out[..S::F32_LANES].copy_from_slice(self.lanes());
    }

    #[inline(always)]
    fn with(self, v: S::f32s) -> Self {
        Wide { simd: self.simd, v }
    }

    #[inline(always)]
    fn lanes(&self) -> &[f32] {
        bytemuck::cast_slice(std::slice::from_ref(&self.v))
    }
}

macro_rules! wide_binop {
    ($trait:ident, $method:ident, $simd_op:ident) => {
        impl<S: Simd> $trait for Wide<S> {
            type Output = Self;
            #[inline(always)]
            fn $method(self, other: Self) -> Self {
                self.with(self.simd.$simd_op(self.v, other.v))
            }
        }
    };
}
wide_binop!(Add, add, add_f32s);
wide_binop!(Sub, sub, sub_f32s);
wide_binop!(Mul, mul, mul_f32s);
wide_binop!(Div, div, div_f32s);

impl<S: Simd> Lane for Wide<S> {
    type Mask = S::m32s;
    const LANES: usize = S::F32_LANES;
    #[inline(always)]
    fn splat(self, v: f32) -> Self {
        Wide::splat_in(self.simd, v)
    }
    #[inline(always)]
    fn max(self, other: Self) -> Self {
        self.with(self.simd.max_f32s(self.v, other.v))
    }
    #[inline(always)]
    fn min(self, other: Self) -> Self {
        self.with(self.simd.min_f32s(self.v, other.v))
    }
    #[inline(always)]
    fn sqrt(self) -> Self {
        self.with(self.simd.sqrt_f32s(self.v))
    }
    #[inline(always)]
    fn less_than(self, other: Self) -> S::m32s {
        self.simd.less_than_f32s(self.v, other.v)
    }
    #[inline(always)]
    fn greater_than(self, other: Self) -> S::m32s {
        self.simd.greater_than_f32s(self.v, other.v)
    }
    #[inline(always)]
    fn and(self, a: S::m32s, b: S::m32s) -> S::m32s {
        self.simd.and_m32s(a, b)
    }
    #[inline(always)]
    fn select(self, mask: S::m32s, yes: Self, no: Self) -> Self {
        self.with(self.simd.select_f32s(mask, yes.v, no.v))
    }
    #[inline(always)]
    fn any(self, mask: S::m32s) -> bool {
        let simd = self.simd;
        let flags = simd.select_f32s(mask, simd.splat_f32s(1.0), simd.splat_f32s(0.0));
        simd.reduce_max_f32s(flags) != 0.0
    }
    #[inline(always)]
    fn exp2_integer(self) -> Self {
        let simd = self.simd;
        let biased = simd.and_u32s(
            simd.transmute_u32s_f32s(simd.add_f32s(self.v, simd.splat_f32s(SHIFTED_BIAS))),
            simd.splat_u32s(MANTISSA),
        );
        let bits = simd.mul_u32s(biased, simd.splat_u32s(1 << 23));
        self.with(simd.transmute_f32s_u32s(bits))
    }
    #[inline(always)]
    fn split_log(self) -> (Self, Self) {
        let simd = self.simd;
        let shifted = simd.add_u32s(
            simd.transmute_u32s_f32s(self.v),
            simd.splat_u32s(ONE_BITS - HALF_SQRT2_BITS),
        );
        let exponent = simd.or_u32s(
            simd.wrapping_dyn_shr_u32s(shifted, simd.splat_u32s(23)),
            simd.splat_u32s(INTEGER_BITS),
        );
        let k = simd.sub_f32s(
            simd.transmute_f32s_u32s(exponent),
            simd.splat_f32s(SHIFTED_BIAS),
        );
        let reduced = simd.add_u32s(
            simd.and_u32s(shifted, simd.splat_u32s(MANTISSA)),
            simd.splat_u32s(HALF_SQRT2_BITS),
        );
        let f = simd.sub_f32s(simd.transmute_f32s_u32s(reduced), simd.splat_f32s(1.0));
        (self.with(f), self.with(k))
    }
    #[inline(always)]
    fn get(self, k: usize) -> f32 {
        self.lanes()[k]
    }
    #[inline(always)]
    fn levels(self, out: &mut [u8]) {
        let level = self.level_words();
        let level: &[u32] = bytemuck::cast_slice(std::slice::from_ref(&level));
        for (o, &l) in out.iter_mut().zip(level) {
            *o = l as u8;
        }
    }
    #[inline(always)]
    fn rgba(self, g: Self, b: Self, out: &mut [u8]) {
        let pixels = self.rgba_words(g, b);
        let bytes: &[u8] = bytemuck::cast_slice(std::slice::from_ref(&pixels));
        out[..bytes.len()].copy_from_slice(bytes);
    }
}

impl<S: Simd> Wide<S> {
    /// Per lane, `self == other`.
    #[inline(always)]
    pub fn equal(self, other: Self) -> S::m32s {
        self.simd.equal_f32s(self.v, other.v)
    }

    /// [`Lane::rgba`]'s pixels, written only in the lanes where `mask` holds, into `out`, which
    /// holds a whole group (4 bytes a lane); the other pixels keep their bytes. One load, one
    /// blend and one store of the group, not a branch and a copy a pixel.
    #[inline(always)]
    pub fn rgba_where(self, g: Self, b: Self, mask: S::m32s, out: &mut [u8]) {
        let out = &mut out[..std::mem::size_of::<S::u32s>()];
        let before: S::u32s = bytemuck::pod_read_unaligned(out);
        let pixels = self.simd.select_u32s(mask, self.rgba_words(g, b), before);
        out.copy_from_slice(bytemuck::bytes_of(&pixels));
    }

    /// The opaque RGBA pixels of levels `self` (r), `g`, `b`, one little-endian word a lane.
    #[inline(always)]
    fn rgba_words(self, g: Self, b: Self) -> S::u32s {
        let simd = self.simd;
        let word = |level: S::u32s, shift: u32| simd.mul_u32s(level, simd.splat_u32s(1 << shift));
        simd.add_u32s(
            simd.add_u32s(self.level_words(), word(g.level_words(), 8)),
            simd.add_u32s(word(b.level_words(), 16), simd.splat_u32s(0xFF00_0000)),
        )
    }

    /// round_to_level's operations, lane by lane: each lane's level in [0, 255] as a u32.
    #[inline(always)]
    fn level_words(self) -> S::u32s {
        let simd = self.simd;
        let shift = simd.splat_f32s(SHIFT);
        let shifted = simd.add_f32s(self.v, shift);
        let rounded = simd.sub_f32s(shifted, shift);
        let tie = simd.equal_f32s(simd.sub_f32s(self.v, rounded), simd.splat_f32s(0.5));
        let bits = simd.and_u32s(simd.transmute_u32s_f32s(shifted), simd.splat_u32s(0xFF));
        let up = simd.add_u32s(bits, simd.splat_u32s(1));
        simd.select_u32s(tie, up, bits) // a tie at 255.5 cannot occur: v ≤ 255
    }
}

/// Three lanes of values: x, y and z of a vector, or r, g and b of a colour, for several pixels
/// (a structure of arrays).
#[derive(Clone, Copy, Debug)]
pub struct V3<L> {
    /// x, or red.
    pub x: L,
    /// y, or green.
    pub y: L,
    /// z, or blue.
    pub z: L,
}

/// A vector of three lanes: glam's [`Vec3`] for one pixel, [`V3`] for several. The lecture's
/// formulas are written once against this.
pub trait Vector:
    Copy
    + Add<Output = Self>
    + Sub<Output = Self>
    + Mul<Output = Self>
    + Mul<<Self as Vector>::Lane, Output = Self>
{
    /// One component's type.
    type Lane: Lane;
    /// The dot product, as glam sums it: (x·x′ + y·y′) + z·z′.
    fn dot(self, other: Self) -> Self::Lane;
    /// `v` in every pixel's lanes (`self` only says which instruction set).
    fn splat(self, v: Vec3) -> Self;
    /// Any component (to reach the lane's instruction set).
    fn any_lane(self) -> Self::Lane;
    /// Per lane, `yes` where `mask` holds, else `no`.
    fn select(self, mask: <Self::Lane as Lane>::Mask, yes: Self, no: Self) -> Self;
    /// Each component by `f`.
    fn map(self, f: impl Fn(Self::Lane) -> Self::Lane) -> Self;
    /// Pixel k's vector.
    fn get(self, k: usize) -> Vec3;
    /// The vector of these components.
    fn from_lanes(x: Self::Lane, y: Self::Lane, z: Self::Lane) -> Self;
}

impl Vector for Vec3 {
    type Lane = f32;
    #[inline(always)]
    fn dot(self, other: Vec3) -> f32 {
        Vec3::dot(self, other)
    }
    #[inline(always)]
    fn splat(self, v: Vec3) -> Vec3 {
        v
    }
    #[inline(always)]
    fn any_lane(self) -> f32 {
        self.x
    }
    #[inline(always)]
    fn select(self, mask: bool, yes: Vec3, no: Vec3) -> Vec3 {
        if mask { yes } else { no }
    }
    #[inline(always)]
    fn map(self, f: impl Fn(f32) -> f32) -> Vec3 {
        Vec3::new(f(self.x), f(self.y), f(self.z))
    }
    #[inline(always)]
    fn get(self, _: usize) -> Vec3 {
        self
    }
    #[inline(always)]
    fn from_lanes(x: f32, y: f32, z: f32) -> Vec3 {
        Vec3::new(x, y, z)
    }
}

impl<L: Lane> Add for V3<L> {
    type Output = Self;
    #[inline(always)]
    fn add(self, o: Self) -> Self {
        V3 {
            x: self.x + o.x,
            y: self.y + o.y,
            z: self.z + o.z,
        }
    }
}

impl<L: Lane> Sub for V3<L> {
    type Output = Self;
    #[inline(always)]
    fn sub(self, o: Self) -> Self {
        V3 {
            x: self.x - o.x,
            y: self.y - o.y,
            z: self.z - o.z,
        }
    }
}

impl<L: Lane> Mul for V3<L> {
    type Output = Self;
    #[inline(always)]
    fn mul(self, o: Self) -> Self {
        V3 {
            x: self.x * o.x,
            y: self.y * o.y,
            z: self.z * o.z,
        }
    }
}

impl<L: Lane> Mul<L> for V3<L> {
    type Output = Self;
    #[inline(always)]
    fn mul(self, s: L) -> Self {
        V3 {
            x: self.x * s,
            y: self.y * s,
            z: self.z * s,
        }
    }
}

impl<L: Lane> Vector for V3<L> {
    type Lane = L;
    #[inline(always)]
    fn dot(self, o: Self) -> L {
        self.x * o.x + self.y * o.y + self.z * o.z
    }
    #[inline(always)]
    fn splat(self, v: Vec3) -> Self {
        V3 {
            x: self.x.splat(v.x),
            y: self.x.splat(v.y),
            z: self.x.splat(v.z),
        }
    }
    #[inline(always)]
    fn any_lane(self) -> L {
        self.x
    }
    #[inline(always)]
    fn select(self, mask: L::Mask, yes: Self, no: Self) -> Self {
        let l = self.x;
        V3 {
            x: l.select(mask, yes.x, no.x),
            y: l.select(mask, yes.y, no.y),
            z: l.select(mask, yes.z, no.z),
        }
    }
    #[inline(always)]
    fn map(self, f: impl Fn(L) -> L) -> Self {
        V3 {
            x: f(self.x),
            y: f(self.y),
            z: f(self.z),
        }
    }
    #[inline(always)]
    fn get(self, k: usize) -> Vec3 {
        Vec3::new(self.x.get(k), self.y.get(k), self.z.get(k))
    }
    #[inline(always)]
    fn from_lanes(x: L, y: L, z: L) -> Self {
        V3 { x, y, z }
    }
}

/// The instruction set the SIMD passes run on, chosen once: the widest the CPU runs — AVX-512
/// (pulp's x86-64-v4 level, 16 lanes), else AVX2 (8 lanes), else `pulp`'s one-lane scalar
/// backend — unless `PHONG_FIGURES_SIMD` asks for one: `off` gives `None`, the plain per-pixel
/// path; `scalar` the one-lane backend, the path of a CPU without AVX2; `avx2` AVX2 and
/// `avx512` AVX-512 (each the one-lane backend on a CPU without it). Any other value is the
/// default. All give the same bytes; the switch is for comparing them on one machine.
pub fn arch() -> Option<pulp::Arch> {
    static ARCH: OnceLock<Option<pulp::Arch>> = OnceLock::new();
    *ARCH.get_or_init(|| requested(std::env::var("PHONG_FIGURES_SIMD").ok().as_deref()))
}

/// [`arch`] where it has several lanes, else `None`: for the span passes (Gouraud, and Phong's
/// buffered rows), which on `pulp`'s one-lane backend measured slower than the plain per-pixel
/// path (1024 px, 6,400 vertices, one thread: Phong 1.2–1.35×, Gouraud 1.14×; docs/design.md).
/// The sphere's analytic rows pass, which gains from walking whole rows even one lane at a time
/// (1.3–1.4× faster than the plain path), takes [`arch`] itself.
pub fn several_lanes() -> Option<pulp::Arch> {
    with_several_lanes(arch())
}

/// `arch` unless it is the one-lane backend.
fn with_several_lanes(arch: Option<pulp::Arch>) -> Option<pulp::Arch> {
    arch.filter(|arch| !matches!(arch, pulp::Arch::Scalar))
}

/// The instruction set the integer loops (the composite, the PNG filter) are compiled for:
/// [`arch`]'s, or the one-lane backend when SIMD is off.
pub fn integer_arch() -> pulp::Arch {
    arch().unwrap_or(pulp::Arch::Scalar)
}

/// What a value of `PHONG_FIGURES_SIMD` selects on this CPU (see [`arch`]).
fn requested(value: Option<&str>) -> Option<pulp::Arch> {
    match value {
        Some("off") => None,
        Some("scalar") => Some(pulp::Arch::Scalar),
        Some("avx2") => Some(avx2().unwrap_or(pulp::Arch::Scalar)),
        Some("avx512") => Some(avx512().unwrap_or(pulp::Arch::Scalar)),
        _ => Some(pulp::Arch::new()),
    }
}

/// AVX2 with FMA (pulp's x86-64-v3 level), where the CPU has it.
fn avx2() -> Option<pulp::Arch> {
    #[cfg(target_arch = "x86_64")]
    return pulp::x86::V3::try_new().map(pulp::Arch::V3);
    #[cfg(not(target_arch = "x86_64"))]
    return None;
}

/// AVX-512 F, BW, CD, DQ and VL (pulp's x86-64-v4 level), where the CPU has it.
fn avx512() -> Option<pulp::Arch> {
    #[cfg(target_arch = "x86_64")]
    return pulp::x86::V4::try_new().map(pulp::Arch::V4);
    #[cfg(not(target_arch = "x86_64"))]
    return None;
}

/// Every instruction set this CPU runs, the one-lane backend of other CPUs first: for tests
/// that compare them all.
#[cfg(test)]
pub fn every_instruction_set() -> Vec<pulp::Arch> {
    let mut arches = vec![pulp::Arch::Scalar];
    arches.extend(avx2());
    arches.extend(avx512());
    arches
}

/// The column coordinates i + 0.5 of the pixel centres `start`, `start` + 1, … in lanes, exactly
/// as `i as f32 + 0.5` gives each (the integers are exact in f32, and so is adding ½ to them).
#[inline(always)]
pub fn centres<S: Simd>(simd: S, start: u32) -> Wide<S> {
    let base = Wide::splat_in(simd, start as f32);
    base + iota(simd) + Wide::splat_in(simd, 0.5)
}

/// 0, 1, 2, … in the lanes.
#[inline(always)]
pub fn iota<S: Simd>(simd: S) -> Wide<S> {
    const IOTA: [f32; MAX_LANES] = [
        0.0, 1.0, 2.0, 3.0, 4.0, 5.0, 6.0, 7.0, 8.0, 9.0, 10.0, 11.0, 12.0, 13.0, 14.0, 15.0,
    ];
    Wide::load(simd, &IOTA)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::scene::Scene;
    use crate::shading::Shader;
    use crate::shading::exp_ln::{exp_non_positive, ln, ln_one_minus};

    #[test]
    fn this_cpu_gets_its_widest_instruction_set_and_each_can_be_asked_for() {
        #[cfg(target_arch = "x86_64")]
        {
            use std::is_x86_feature_detected as has;
            // pulp's x86-64-v3 and v4 levels, feature by feature.
            let avx2 = has!("sse3")
                && has!("ssse3")
                && has!("sse4.1")
                && has!("sse4.2")
                && has!("popcnt")
                && has!("avx")
                && has!("avx2")
                && has!("bmi1")
                && has!("bmi2")
                && has!("fma")
                && has!("lzcnt");
            let avx512 = avx2
                && has!("avx512f")
                && has!("avx512bw")
                && has!("avx512cd")
                && has!("avx512dq")
                && has!("avx512vl");
            let widest = |arch: Option<pulp::Arch>| match arch {
                Some(pulp::Arch::V4(_)) => "avx512",
                Some(pulp::Arch::V3(_)) => "avx2",
                Some(pulp::Arch::Scalar) => "scalar",
                Some(_) => "another",
                None => "off",
            };
            let want = if avx512 {
                "avx512"
            } else if avx2 {
                "avx2"
            } else {
                "scalar"
            };
            assert_eq!(widest(requested(None)), want);
            assert_eq!(widest(requested(Some("auto"))), want);
            assert_eq!(
                widest(with_several_lanes(requested(None))),
                want.replace("scalar", "off")
            );
            let avx2_or_scalar = if avx2 { "avx2" } else { "scalar" };
            assert_eq!(widest(requested(Some("avx2"))), avx2_or_scalar);
            let avx512_or_scalar = if avx512 { "avx512" } else { "scalar" };
            assert_eq!(widest(requested(Some("avx512"))), avx512_or_scalar);
            assert_eq!(
                every_instruction_set().len(),
                1 + avx2 as usize + avx512 as usize
            );
        }
        assert!(matches!(
            requested(Some("scalar")),
            Some(pulp::Arch::Scalar)
        ));
        assert!(requested(Some("off")).is_none());
        // The span passes take the plain path where only one lane would run.
        assert!(with_several_lanes(requested(Some("scalar"))).is_none());
        assert!(with_several_lanes(requested(Some("off"))).is_none());
    }

    #[test]
    fn lanes_round_and_light_as_one_pixel_does() {
        struct Check;
        impl pulp::WithSimd for Check {
            type Output = ();
            fn with_simd<S: Simd>(self, simd: S) {
                let n = S::F32_LANES;
                // Rounding: every half-step and values between, against the scalar function.
                let values: Vec<f32> = (0..=255 * 64)
                    .flat_map(|k| {
                        let v = k as f32 / 64.0;
                        [v, v.next_up(), v.next_down().max(0.0)]
                    })
                    .collect();
                for chunk in values.chunks_exact(n) {
                    let mut out = [0u8; MAX_LANES];
                    Wide::load(simd, chunk).levels(&mut out);
                    let mut rgba = [0u8; 4 * MAX_LANES];
                    let w = Wide::load(simd, chunk);
                    w.rgba(w, w, &mut rgba);
                    for (k, &v) in chunk.iter().enumerate() {
                        assert_eq!(out[k], round_to_level(v), "{v}");
                        let mut one = [0u8; 4];
                        v.rgba(v, v, &mut one);
                        assert_eq!(rgba[4 * k..4 * k + 4], one, "{v}");
                    }
                }
                // The lobe's logarithm and exponential, bit for bit, over their domains and
                // beyond them (any input gives the same bits in every lane kind).
                let inputs: Vec<f32> = (0..200_000u32)
                    .map(|k| f32::from_bits(k.wrapping_mul(2_654_435_761)))
                    .chain([0.0, -0.0, 1.0, -1.0, 1e-9, f32::INFINITY, f32::NEG_INFINITY])
                    .chain([f32::NAN, f32::MIN_POSITIVE, -87.5, -87.33, -103.0])
                    .chain((0..=1000).map(|k| k as f32 / 1000.0))
                    .chain((0..=1000).map(|k| -0.1 * k as f32))
                    .collect();
                for chunk in inputs.chunks_exact(n) {
                    let w = Wide::load(simd, chunk);
                    let (ln_1m, exp, log) = (ln_one_minus(w), exp_non_positive(w), ln(w));
                    for (k, &v) in chunk.iter().enumerate() {
                        let one = (ln_one_minus(v), exp_non_positive(v), ln(v));
                        assert_eq!(ln_1m.get(k).to_bits(), one.0.to_bits(), "ln(1 − {v:e})");
                        assert_eq!(exp.get(k).to_bits(), one.1.to_bits(), "e^{v:e}");
                        assert_eq!(log.get(k).to_bits(), one.2.to_bits(), "ln {v:e}");
                    }
                }
                // The one light's colour and its encoding, over many normals and scenes.
                for shininess in [0.0, 0.5, 32.0, 1e6, 1e7] {
                    for linear in [false, true] {
                        let mut scene = Scene::default();
                        scene.material.shininess = shininess;
                        scene.linear = linear;
                        let shader = Shader::new(&scene);
                        let normals: Vec<Vec3> = (0..4096)
                            .map(|k| {
                                let (a, b) = (k as f32 * 0.618_034, k as f32 / 4096.0);
                                Vec3::new(a.cos() * b.sqrt(), a.sin() * b.sqrt(), (1.0 - b).sqrt())
                            })
                            .collect();
                        for chunk in normals.chunks_exact(n) {
                            let lane = |f: fn(&Vec3) -> f32| {
                                Wide::load(simd, &chunk.iter().map(f).collect::<Vec<_>>())
                            };
                            let normal = V3 {
                                x: lane(|v| v.x),
                                y: lane(|v| v.y),
                                z: lane(|v| v.z),
                            };
                            let to_viewer = normal.splat(Vec3::Z);
                            let wide = shader.levels(shader.lit_by_one_light(normal, to_viewer));
                            for (k, &one) in chunk.iter().enumerate() {
                                let scalar = shader.levels(shader.lit_by_one_light(one, Vec3::Z));
                                assert_eq!(
                                    wide.get(k).to_array().map(f32::to_bits),
                                    scalar.to_array().map(f32::to_bits),
                                    "{one}"
                                );
                            }
                        }
                    }
                }
            }
        }
        /// [`Wide::rgba_where`] under masks of every prefix of the lanes and of scattered
        /// lanes: the masked lanes' pixels as [`Lane::rgba`] writes them, every other byte kept.
        struct Blend;
        impl pulp::WithSimd for Blend {
            type Output = ();
            fn with_simd<S: Simd>(self, simd: S) {
                let n = S::F32_LANES;
                let level = |k: usize| (37 * k % 256) as f32 + 0.25;
                let [r, g, b] = [0, 1, 2].map(|c| {
                    let values: Vec<f32> = (0..n).map(|k| level(3 * k + c)).collect();
                    Wide::load(simd, &values)
                });
                let mut whole = [0u8; 4 * MAX_LANES];
                r.rgba(g, b, &mut whole);
                for pattern in 0..=2 * n {
                    // Prefixes of 0 to n lanes, then n + 1 scattered patterns.
                    let chosen: Vec<f32> = (0..n)
                        .map(|k| match pattern.checked_sub(n + 1) {
                            None => (k < pattern) as u8 as f32,
                            Some(p) => ((k * 5 + p) % 3 == 0) as u8 as f32,
                        })
                        .collect();
                    let mask = Wide::load(simd, &chosen).equal(Wide::splat_in(simd, 1.0));
                    let mut out = [0xA5u8; 4 * MAX_LANES + 4];
                    r.rgba_where(g, b, mask, &mut out);
                    for (k, &c) in chosen.iter().enumerate() {
                        let want = if c == 1.0 {
                            &whole[4 * k..4 * k + 4]
                        } else {
                            &[0xA5; 4]
                        };
                        assert_eq!(&out[4 * k..4 * k + 4], want, "{n} lanes, {chosen:?}");
                    }
                    assert!(out[4 * n..].iter().all(|&o| o == 0xA5), "past the group");
                }
            }
        }
        // Every instruction set this CPU has, the one-lane backend of other CPUs included.
        for arch in every_instruction_set() {
            arch.dispatch(Check);
            arch.dispatch(Blend);
        }
    }
}
