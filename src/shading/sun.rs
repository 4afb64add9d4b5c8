//! The sun as cartographers give it: an azimuth and an altitude (`--sun-azimuth`,
//! `--sun-altitude`), turned into a directional light.
//!
//! Azimuth is measured clockwise from north, and north is up the image (+y): 0° north, 90° east
//! (+x), 315° north-west, the usual hillshade default. Altitude is the angle above the horizon
//! (the z = 0 plane): 90° is straight overhead. The unit vector towards the sun is
//!
//! ```text
//! L = (sin az · cos alt,  cos az · cos alt,  sin alt)
//! ```
//!
//! and the light travels along −L.

use super::lights::Light;
use crate::Error;

/// The default `--sun-azimuth` (the terrain's, [`crate::scene::TERRAIN_SUN_DEG`]): north-west,
/// light from the top left as maps are drawn.
pub const DEFAULT_AZIMUTH_DEG: f32 = crate::scene::TERRAIN_SUN_DEG.0;
/// The default `--sun-altitude`.
pub const DEFAULT_ALTITUDE_DEG: f32 = crate::scene::TERRAIN_SUN_DEG.1;

pub use crate::scene::to_sun;

/// The scene's single white directional light from a sun at this azimuth and altitude, as
/// `--sun-azimuth/--sun-altitude` set it (a terrain's default: [`DEFAULT_AZIMUTH_DEG`],
/// [`DEFAULT_ALTITUDE_DEG`]).
pub fn sun_directional(azimuth_deg: f32, altitude_deg: f32) -> crate::DirectionalLight {
    crate::DirectionalLight {
        direction: -to_sun(azimuth_deg, altitude_deg),
        ..crate::DirectionalLight::default()
    }
}

/// A white directional light from a sun at this azimuth and altitude.
pub fn sun_light(azimuth_deg: f32, altitude_deg: f32) -> Light {
    Light::directional(-to_sun(azimuth_deg, altitude_deg))
}

/// Checks `--sun-azimuth` (any finite angle; taken modulo 360) and `--sun-altitude` (in
/// (0, 90]: a sun on or below the horizon lights nothing). The message names the flag.
pub fn validate_sun(azimuth_deg: f32, altitude_deg: f32) -> Result<(), Error> {
    if !azimuth_deg.is_finite() {
        return Err(Error::invalid(
            "sun-azimuth",
            azimuth_deg,
            "must be a finite angle in degrees",
        ));
    }
    if !(altitude_deg > 0.0 && altitude_deg <= 90.0) {
        return Err(Error::invalid(
            "sun-altitude",
            altitude_deg,
            "must be in (0, 90] degrees above the horizon",
        ));
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::geometry::terrain::{Terrain, TerrainPreset};
    use crate::scene::Material;
    use crate::shading::blinn::SpecularModel;
    use glam::DVec2;
    use glam::Vec3;

    #[test]
    fn compass_directions() {
        let close = |a: Vec3, b: Vec3| (a - b).length() < 1e-6;
        assert!(close(to_sun(0.0, 0.0), Vec3::Y), "north is up the image");
        assert!(close(to_sun(90.0, 0.0), Vec3::X), "east is right");
        assert!(close(to_sun(180.0, 0.0), -Vec3::Y));
        assert!(close(to_sun(123.0, 90.0), Vec3::Z), "overhead");
        let nw = to_sun(315.0, 45.0);
        assert!(close(
            nw,
            Vec3::new(-0.5, 0.5, std::f32::consts::FRAC_1_SQRT_2)
        ));
        assert!(validate_sun(315.0, 45.0).is_ok());
        for (az, alt, flag) in [
            (315.0, 0.0, "sun-altitude"),
            (315.0, 95.0, "sun-altitude"),
            (f32::NAN, 45.0, "sun-azimuth"),
        ] {
            match validate_sun(az, alt) {
                Err(Error::InvalidParameter { name, .. }) => assert_eq!(name, flag),
                other => panic!("{az}/{alt}: {other:?}"),
            }
        }
    }

    /// The standard hillshade from slope and aspect (Burrough and McDonnell's formula, as GIS
    /// tools compute it), written without normals or dot products:
    /// cos(zenith)·cos(slope) + sin(zenith)·sin(slope)·cos(azimuth − aspect), clamped at 0, with
    /// slope = atan |∇h| and aspect the compass direction the surface faces downhill.
    fn hillshade(gradient: DVec2, azimuth_deg: f64, altitude_deg: f64) -> f64 {
        let zenith = (90.0 - altitude_deg).to_radians();
        let slope = gradient.length().atan();
        // Downhill is −∇h; its compass bearing is atan2(east, north).
        let aspect = (-gradient.x).atan2(-gradient.y);
        let shade = zenith.cos() * slope.cos()
            + zenith.sin() * slope.sin() * (azimuth_deg.to_radians() - aspect).cos();
        shade.max(0.0)
    }

    #[test]
    fn top_down_diffuse_only_shading_is_the_standard_hillshade() {
        let material = Material {
            colour: Vec3::ONE,
            ambient: 0.0,
            diffuse: 1.0,
            specular: 0.0,
            shininess: 32.0,
        };
        for (az, alt) in [(315.0, 45.0), (90.0, 30.0), (200.0, 60.0), (10.0, 15.0)] {
            let light = sun_light(az, alt).prepare(1);
            for preset in TerrainPreset::ALL {
                let terrain = Terrain::new(preset, 11);
                for j in 0..=16 {
                    for i in 0..=16 {
                        let p = DVec2::new(i as f64, j as f64) / 8.0 - 1.0;
                        let point = terrain.point(p);
                        let normal = terrain.normal(p);
                        let terms =
                            light.terms(&material, SpecularModel::Phong, point, normal, Vec3::Z);
                        let expected = hillshade(terrain.gradient(p), az as f64, alt as f64);
                        let got = terms.frag_colour(material.colour);
                        assert!(
                            (got - Vec3::splat(expected as f32)).abs().max_element() < 1e-5,
                            "{preset} sun {az}/{alt} at {p}: {got} vs {expected}"
                        );
                    }
                }
            }
        }
    }
}
