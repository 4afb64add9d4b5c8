//! From normals to colours: the lecture's lighting ([`phong`]) and how it is applied across a
//! triangle ([`ShadingMode`](crate::ShadingMode)), plus the final encoding to 8-bit values.

pub mod blinn;
pub mod exp_ln;
pub mod lanes;
pub mod lights;
pub mod phong;
pub mod scene_lights;
pub mod sun;
pub mod tone;

use glam::{Vec2, Vec3};

pub use phong::{Lighting, TermColours};
pub use scene_lights::SceneLights;
pub use tone::ToneMap;

use crate::scene::Scene;
use lanes::{Lane, Vector, round_to_level};
use lights::{Light, LightKind};

/// Everything needed to turn a surface point and its normal into an output colour: the frame's
/// [`Lighting`] plus the viewer and the colour space.
#[derive(Clone, Debug, PartialEq)]
pub struct Shader {
    /// The light and material constants, in the space the arithmetic happens in.
    pub lighting: Lighting,
    /// The viewer's position; `None` is a viewer at infinity along +z.
    pub viewer: Option<Vec3>,
    /// V for the viewer at infinity: +z, or the oblique terrain camera's direction
    /// ([`crate::geometry::view::View::to_camera`]).
    pub view_dir: Vec3,
    /// Whether the arithmetic happens in linear light (and the result is sRGB-encoded).
    pub linear: bool,
    /// How values above 1 are brought into range.
    pub tone: ToneMap,
    /// The largest value the frame can produce, for [`ToneMap::Reinhard`].
    pub white: f32,
    /// lightColour times each strength, computed once per frame.
    colours: TermColours,
    /// The highlight can show only where 1 − V·R is below this (see [`Shader::highlight_may_show`]).
    highlight_cutoff: f32,
    /// Several lights or Blinn–Phong: the general path ([`SceneLights`]); `None` for the lecture's
    /// one directional light with Phong's specular term, shaded by the fast path here.
    many: Option<std::sync::Arc<SceneLights>>,
}

/// The largest specular contribution, in 8-bit output levels, the shader may leave out.
///
/// Leaving out less than a quarter level changes an output value only where the full value lies
/// within a quarter level of a rounding boundary, and then by one level.
pub const NEGLIGIBLE_SPECULAR_LEVELS: f64 = 0.25;

impl Shader {
    /// The shader for a scene. In linear mode the scene's sRGB colours are decoded first.
    pub fn new(scene: &Scene) -> Self {
        let decode = |c: Vec3| {
            if scene.linear {
                c.map(srgb_to_linear)
            } else {
                c
            }
        };
        let m = &scene.material;
        let many = SceneLights::of(scene, decode);
        // The lecture's one directional light, however it was given (the fast path shades with
        // it); with several lights or Blinn–Phong, the single-light flags' light, as before.
        let light = scene_lights::single_directional(scene).unwrap_or(Light {
            colour: scene.light.colour,
            ..Light::directional(scene.light.direction)
        });
        let (light_colour, object_colour) = (decode(light.colour), decode(m.colour));
        let to_light = match light.kind {
            LightKind::Directional { direction } => -crate::scene::unit(direction),
            _ => unreachable!("invariant broken: the fast path's light is directional"),
        };
        let white_light = many
            .as_ref()
            .map_or(light_colour, SceneLights::total_colour);
        let lighting = Lighting {
            to_light,
            light_colour,
            object_colour,
            ambient_strength: m.ambient,
            diffuse_strength: m.diffuse,
            specular_strength: m.specular,
            shininess: m.shininess,
        };
        Shader {
            lighting,
            viewer: scene.viewer,
            view_dir: if scene.view().is_top_down() {
                Vec3::Z
            } else {
                scene.view().to_camera()
            },
            linear: scene.linear,
            tone: scene.tone,
            white: tone::white_point(
                object_colour,
                white_light,
                m.ambient + m.diffuse + m.specular,
            ),
            colours: lighting.term_colours(),
            highlight_cutoff: highlight_cutoff(&lighting, scene.linear),
            many: many.map(std::sync::Arc::new),
        }
    }

    /// Whether the colour depends on the surface point itself, not only on its normal: a viewer
    /// at a finite distance, or a light with a position (point, spot, area).
    #[inline]
    pub fn needs_position(&self) -> bool {
        self.viewer.is_some() || self.many.as_ref().is_some_and(|m| m.positioned)
    }

    /// Whether the specular term can add a visible amount at a point: N·L > 0 and
    /// x = 1 − V·R (as |V − R|²/2) is small enough that (1 − x)^shininess could exceed the
    /// [`NEGLIGIBLE_SPECULAR_LEVELS`]. A cheap test that spares the power where it cannot matter.
    /// For one point (`Vec3`, a `bool`) or several at once ([`lanes`], one truth value a lane).
    /// Also gives the x and the R it computed, which the specular factor goes on with.
    #[inline(always)]
    pub fn highlight_may_show<V: Vector>(
        &self,
        normal: V,
        to_viewer: V,
    ) -> (<V::Lane as Lane>::Mask, V::Lane, V) {
        let to_light = self.lighting.to_light;
        let lane = normal.any_lane();
        let lit = normal
            .dot(normal.splat(to_light))
            .greater_than(lane.splat(0.0));
        let reflection = phong::reflect(normal.splat(-to_light), normal);
        let off = to_viewer - reflection;
        let x = lane.splat(0.5) * off.dot(off);
        let shows = lane.and(lit, x.less_than(lane.splat(self.highlight_cutoff)));
        (shows, x, reflection)
    }

    /// The specular factor max(V·R, 0)^shininess of the one light where
    /// [`Shader::highlight_may_show`] says it can show, 0 elsewhere: [`phong::specular_factor`]'s
    /// steps in the same order, all lanes at once, the lobe ([`phong::lobe`]) only where some
    /// lane's highlight shows.
    #[inline(always)]
    fn specular_where_it_shows<V: Vector>(&self, normal: V, to_viewer: V) -> V::Lane {
        let (shows, x, reflection) = self.highlight_may_show(normal, to_viewer);
        let lane = x;
        let shininess = self.lighting.shininess;
        if shininess == 0.0 {
            // (1 − x)⁰ = 1 wherever lit, before the V·R test, as specular_factor has it.
            return lane.select(shows, lane.splat(1.0), lane.splat(0.0));
        }
        let facing = to_viewer.dot(reflection).greater_than(lane.splat(0.0));
        let visible = lane.and(shows, facing);
        if !lane.any(visible) {
            return lane.splat(0.0);
        }
        lane.select(
            visible,
            phong::lobe(x, lane.splat(shininess)),
            lane.splat(0.0),
        )
    }

    /// Whether the frame is lit by the lecture's one directional light with Phong's specular
    /// term, seen from infinitely far away: then [`Shader::lit_by_one_light`] is its colour and
    /// the per-pixel passes may shade several pixels at once.
    #[inline]
    pub fn one_light_from_afar(&self) -> bool {
        self.many.is_none() && self.viewer.is_none()
    }

    /// V: the unit vector from `position` towards the viewer.
    #[inline]
    pub fn to_viewer(&self, position: Vec3) -> Vec3 {
        match self.viewer {
            None => self.view_dir,
            Some(eye) => crate::scene::unit(eye - position),
        }
    }

    /// fragColour at a surface point with unit normal `normal`, before clamping. Several lights or
    /// Blinn–Phong go through [`SceneLights::shade`]; the lecture's single directional light is
    /// its sum of three terms ([`TermColours::terms`], [`phong::PhongTerms::frag_colour`]), with
    /// the per-frame colours hoisted and the specular power skipped where
    /// [`Shader::highlight_may_show`] says it cannot show.
    #[inline(always)]
    pub fn shade(&self, position: Vec3, normal: Vec3) -> Vec3 {
        let to_viewer = self.to_viewer(position);
        if let Some(many) = &self.many {
            return many.shade(position, normal, to_viewer);
        }
        self.lit_by_one_light(normal, to_viewer)
    }

    /// fragColour under the lecture's one directional light, at one point (`Vec3`) or at several
    /// at once ([`lanes`]): [`TermColours::terms`]'s sum with the per-frame colours hoisted and
    /// the specular power computed only where [`Shader::highlight_may_show`] says it can show
    /// (the lobe, [`phong::lobe`], by the same operations in every path).
    #[inline(always)]
    pub fn lit_by_one_light<V: Vector>(&self, normal: V, to_viewer: V) -> V {
        let l = self.lighting.to_light;
        let specular = self.specular_where_it_shows(normal, to_viewer);
        let diffuse = phong::diffuse_factor(normal, normal.splat(l));
        self.colours
            .terms_at(normal, diffuse, specular)
            .frag_colour(normal.splat(self.lighting.object_colour))
    }

    /// The 8-bit output of a shaded value: brought into [0, 1] by the tone map (by default
    /// clamped) and written as round(255·c), after sRGB encoding in linear mode.
    #[inline]
    pub fn encode(&self, colour: Vec3) -> [u8; 3] {
        self.levels(colour).to_array().map(round_to_level)
    }

    /// [`Shader::encode`] before the rounding, 255·c with c the
    /// [`output_value`](Shader::output_value), for one colour (`Vec3`) or several at once
    /// ([`lanes`]; [`Lane::levels`] rounds them).
    #[inline(always)]
    pub fn levels<V: Vector>(&self, colour: V) -> V {
        self.output_value(colour) * colour.any_lane().splat(255.0)
    }

    /// A shaded value as it is written, before scaling to levels and rounding: brought into
    /// [0, 1] by the tone map (by default clamped) and sRGB-encoded in linear mode. What
    /// [`Shader::levels`] scales and [`Shader::encode`] rounds, and what measurements before
    /// rounding compare (`tradeoff`'s `rmse_float`).
    #[inline(always)]
    pub fn output_value<V: Vector>(&self, colour: V) -> V {
        let c = self.tone.apply(colour, self.white);
        if self.linear {
            // An always-inlined closure, not the function itself: passed by name, the function
            // is called as a function of its own, without the caller's target features, and
            // every vector operation in it becomes a call (measured: 1.7× the instructions of
            // the C library's powf per lane that this replaced).
            #[allow(clippy::redundant_closure)]
            c.map(
                #[inline(always)]
                |channel| linear_to_srgb(channel),
            )
        } else {
            c
        }
    }
}
/// The cutoff on x = 1 − V·R beyond which the specular term adds less than
/// [`NEGLIGIBLE_SPECULAR_LEVELS`] to every channel: (1 − x)^s · peak < ε ⟺ x > 1 − (ε/peak)^(1/s),
/// with peak the term's largest value in output levels (times sRGB's steepest slope, 12.92, in
/// linear mode, a safe bound).
fn highlight_cutoff(lighting: &Lighting, linear: bool) -> f32 {
    let channel = (lighting.light_colour * lighting.object_colour).max_element() as f64;
    let slope = if linear { 12.92 } else { 1.0 };
    let peak = 255.0 * lighting.specular_strength as f64 * channel * slope;
    let shininess = lighting.shininess as f64;
    if peak <= NEGLIGIBLE_SPECULAR_LEVELS {
        -1.0 // never visible
    } else if shininess == 0.0 {
        f32::INFINITY // (1 − x)⁰ = 1 wherever lit
    } else {
        (1.0 - (NEGLIGIBLE_SPECULAR_LEVELS / peak).powf(1.0 / shininess)) as f32
    }
}

/// The sRGB transfer function's inverse: a stored value in [0, 1] to linear light.
pub fn srgb_to_linear(c: f32) -> f32 {
    if c <= 0.04045 {
        c / 12.92
    } else {
        ((c + 0.055) / 1.055).powf(2.4)
    }
}

/// The sRGB transfer function: linear light in [0, 1] to a stored value, for one value (`f32`)
/// or several at once ([`lanes`]): 12.92·c up to 0.0031308, 1.055·c^(1/2.4) − 0.055 above, the
/// power as e^(ln(c)/2.4) by [`exp_ln`]'s functions (within 1.5·10⁻⁷ of the f64 curve; the test
/// allows 2·10⁻⁷).
#[inline(always)]
pub fn linear_to_srgb<L: Lane>(c: L) -> L {
    let curve =
        c.splat(1.055) * exp_ln::exp_non_positive(exp_ln::ln(c) / c.splat(2.4)) - c.splat(0.055);
    c.select(
        c.greater_than(c.splat(0.003_130_8)),
        curve,
        c.splat(12.92) * c,
    )
}

/// The exact sphere normal seen at world (x, y), for the analytic reference. Points beyond the
/// silhouette (only ever anti-aliasing coverage there) take the normal of the nearest rim point.
pub fn analytic_sphere_normal(xy: Vec2) -> Vec3 {
    sphere_normal_at(xy.x, xy.y)
}

/// [`analytic_sphere_normal`] at world (x, y), for one point (`Vec3`) or several at once
/// ([`lanes`]): inside the unit disc (x, y, √(1 − x² − y²)), beyond it (x, y)/|(x, y)| (glam's
/// `normalize_or(Vec2::X)`: 1/|(x, y)|, where finite and positive) with z = 0.
#[inline(always)]
pub fn sphere_normal_at<V: Vector>(x: V::Lane, y: V::Lane) -> V {
    let r2 = x * x + y * y;
    let (zero, one) = (x.splat(0.0), x.splat(1.0));
    let rcp = one / r2.sqrt();
    let finite = x.and(
        rcp.greater_than(zero),
        rcp.less_than(x.splat(f32::INFINITY)),
    );
    let rim = V::from_lanes(
        x.select(finite, x * rcp, one),
        x.select(finite, y * rcp, zero),
        zero,
    );
    let inside = r2.less_than(one);
    let any = rim; // any vector of the lane type, to select with
    any.select(inside, V::from_lanes(x, y, (one - r2).sqrt()), rim)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_srgb_curve_is_within_2e_7_of_the_exact_one() {
        // Every 61st float of [0, 1], both sides of the 0.0031308 knee, and the ends.
        let mut worst = 0.0f64;
        for c in (0..=1.0f32.to_bits())
            .step_by(61)
            .map(f32::from_bits)
            .chain([0.0, 0.003_130_8, 0.003_130_8f32.next_up(), 0.5, 1.0])
        {
            let c64 = c as f64;
            let exact = if c <= 0.003_130_8 {
                12.92 * c64
            } else {
                1.055 * c64.powf(1.0 / 2.4) - 0.055
            };
            let error = (linear_to_srgb(c) as f64 - exact).abs();
            assert!(error < 2e-7, "sRGB({c:e}) off by {error:e}");
            worst = worst.max(error);
        }
        eprintln!("sRGB curve: worst error {worst:e}");
    }

    #[test]
    fn srgb_round_trips() {
        for i in 0..=255 {
            let c = i as f32 / 255.0;
            assert!((linear_to_srgb(srgb_to_linear(c)) - c).abs() < 1e-5);
        }
        assert_eq!(srgb_to_linear(0.0), 0.0);
        assert!((srgb_to_linear(1.0) - 1.0).abs() < 1e-6);
        // Mid-grey 0.5 in sRGB is about 21.4 % linear light.
        assert!((srgb_to_linear(0.5) - 0.214).abs() < 1e-3);
    }

    #[test]
    fn skipping_the_highlight_changes_no_pixel_by_more_than_one_level() {
        // Over many normals: the shortcut and the full formula differ by at most the negligible
        // amount in float, so by at most one level after rounding.
        for shininess in [1.0, 8.0, 32.0, 256.0] {
            let mut scene = Scene::default();
            scene.material.shininess = shininess;
            let shader = Shader::new(&scene);
            let mut skipped = 0;
            for k in 0..4000 {
                let (a, b) = (k as f32 * 0.618_034, k as f32 / 4000.0);
                let normal = Vec3::new(a.cos() * b.sqrt(), a.sin() * b.sqrt(), (1.0 - b).sqrt());
                let full = shader.lighting.frag_colour(normal, Vec3::Z);
                let fast = shader.shade(normal, normal);
                let gap = 255.0 * (full - fast).abs().max_element();
                let shows = shader.highlight_may_show(normal, Vec3::Z).0;
                // Where the highlight is computed, the sum is the lecture's, to rounding.
                let allowed = if shows {
                    1e-3
                } else {
                    NEGLIGIBLE_SPECULAR_LEVELS as f32 + 1e-4
                };
                assert!(gap < allowed, "{shininess}: {gap}");
                skipped += usize::from(!shows);
            }
            assert!(skipped > 0, "shininess {shininess}: nothing was skipped");
        }
    }

    #[test]
    fn the_specular_where_it_shows_is_specular_factor_bit_for_bit() {
        // Over normals of the whole sphere (lit and unlit, V·R of both signs), viewers along +z
        // and oblique, every shininess regime: 0 where the highlight cannot show, else exactly
        // phong::specular_factor.
        for shininess in [0.0, 0.5, 1.0, 32.0, 256.0, 1e6, 1e7] {
            for light in [
                Vec3::new(-1.0, 1.0, -1.0),
                Vec3::new(0.0, 0.0, -1.0),
                Vec3::X,
            ] {
                let mut scene = Scene::default();
                scene.material.shininess = shininess;
                scene.light.direction = light;
                let shader = Shader::new(&scene);
                for k in 0..8000 {
                    let (a, b) = (k as f32 * 0.618_034, 2.0 * k as f32 / 8000.0 - 1.0);
                    let r = (1.0 - b * b).sqrt();
                    let normal = Vec3::new(a.cos() * r, a.sin() * r, b);
                    for to_viewer in [Vec3::Z, Vec3::new(0.0, -0.6, 0.8)] {
                        let shows = shader.highlight_may_show(normal, to_viewer).0;
                        let want = if shows {
                            phong::specular_factor(
                                normal,
                                shader.lighting.to_light,
                                to_viewer,
                                shininess,
                            )
                        } else {
                            0.0
                        };
                        let got = shader.specular_where_it_shows(normal, to_viewer);
                        assert_eq!(got.to_bits(), want.to_bits(), "{shininess} {normal}");
                    }
                }
            }
        }
    }

    #[test]
    fn rounding_to_levels_matches_f32_round() {
        let mut v = 0.0f32;
        while v <= 255.0 {
            assert_eq!(round_to_level(v), v.round() as u8, "{v}");
            // Every value near each half-step, and a sweep between.
            v = if (v.fract() - 0.5).abs() < 1e-3 {
                v.next_up()
            } else {
                v + 0.000_37
            };
        }
        for v in [
            0.5f32.next_down(),
            0.5,
            127.5f32.next_down(),
            127.5,
            254.5,
            255.0,
        ] {
            assert_eq!(round_to_level(v), v.round() as u8, "{v}");
        }
    }

    #[test]
    fn the_sphere_normal_is_glams_formula_bit_for_bit() {
        // sphere_normal_at (written for lanes) against the formula it replaced, inside the disc,
        // on and beyond the rim, at the centre and far out.
        let glam = |xy: Vec2| {
            let r2 = xy.length_squared();
            if r2 < 1.0 {
                xy.extend((1.0 - r2).sqrt())
            } else {
                xy.normalize_or(Vec2::X).extend(0.0)
            }
        };
        let mut points = vec![Vec2::ZERO, Vec2::X, Vec2::NEG_Y, Vec2::splat(1e20)];
        for k in 0..20_000 {
            let (a, r) = (k as f32 * 0.618_034, 1.2 * (k as f32 / 20_000.0).sqrt());
            points.push(r * Vec2::new(a.cos(), a.sin()));
        }
        for p in points {
            let (want, got) = (glam(p), analytic_sphere_normal(p));
            assert_eq!(
                want.to_array().map(f32::to_bits),
                got.to_array().map(f32::to_bits),
                "{p}"
            );
        }
    }

    #[test]
    fn encode_clamps_and_rounds() {
        let shader = Shader::new(&Scene::default());
        assert_eq!(shader.encode(Vec3::new(-1.0, 0.5, 2.0)), [0, 128, 255]);
        assert_eq!(shader.encode(Vec3::splat(f32::NAN)).len(), 3);
    }
}
