//! Which parameter a sweep varies, and the value lists it accepts.
//!
//! A value list is comma-separated items, each a number (`32`), a doubling range (`1..1024`:
//! 1, 2, 4, … 1024, the natural steps for a specular exponent) or an evenly spaced range with a
//! count (`0..1:5`: 0, 0.25, 0.5, 0.75, 1).

use glam::Vec3;

use crate::shading::sun;
use crate::{Error, Scene};

/// The most panels one sweep may have.
pub const MAX_VALUES: usize = 64;

/// A parameter a sweep can vary: a material strength, the sun's angles or the camera's.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum SweepParam {
    /// ambientStrength.
    Ambient,
    /// diffuseStrength.
    Diffuse,
    /// specularStrength.
    Specular,
    /// The specular exponent.
    Shininess,
    /// The sun's azimuth (degrees clockwise from north, up the image), its altitude kept.
    SunAzimuth,
    /// The sun's altitude above the horizon (degrees), its azimuth kept.
    SunAltitude,
    /// The camera's azimuth around the object (degrees, as the sun's); the lights stay fixed in
    /// the world, so the highlight moves as the viewer does.
    Azimuth,
    /// The camera's elevation above the horizon (degrees, 90 straight down).
    Elevation,
}

impl SweepParam {
    /// Every sweepable parameter.
    pub const ALL: [SweepParam; 8] = [
        SweepParam::Ambient,
        SweepParam::Diffuse,
        SweepParam::Specular,
        SweepParam::Shininess,
        SweepParam::SunAzimuth,
        SweepParam::SunAltitude,
        SweepParam::Azimuth,
        SweepParam::Elevation,
    ];

    /// The name used in captions, on the command line and in file names.
    pub fn name(self) -> &'static str {
        match self {
            SweepParam::Ambient => "ambient",
            SweepParam::Diffuse => "diffuse",
            SweepParam::Specular => "specular",
            SweepParam::Shininess => "shininess",
            SweepParam::SunAzimuth => "sun-azimuth",
            SweepParam::SunAltitude => "sun-altitude",
            SweepParam::Azimuth => "azimuth",
            SweepParam::Elevation => "elevation",
        }
    }

    /// Whether this parameter is the camera's (an orbit).
    pub fn is_camera(self) -> bool {
        matches!(self, SweepParam::Azimuth | SweepParam::Elevation)
    }

    /// Checks that `scene` can be swept in this parameter: the sun's angles move the one
    /// shorthand light (not a `--light` list); the camera orbits every object (a terrain, a solid
    /// or the ellipsoid seen obliquely, the sphere by turning its lights into the camera's frame).
    pub fn check(self, scene: &Scene) -> Result<(), Error> {
        let name = self.name();
        match self {
            SweepParam::SunAzimuth | SweepParam::SunAltitude if !scene.lights.is_empty() => {
                Err(Error::invalid(
                    "sweep",
                    name,
                    "the sun's angles move the single light of --light-dir/--sun-*, not a --light list",
                ))
            }
            _ => Ok(()),
        }
    }

    /// The parameter called `name`, if any.
    pub fn from_name(name: &str) -> Option<SweepParam> {
        SweepParam::ALL.into_iter().find(|p| p.name() == name)
    }

    /// Sets this parameter of `scene` to `value` (idempotent: setting twice is setting once).
    pub fn set(self, scene: &mut Scene, value: f32) {
        let m = &mut scene.material;
        match self {
            SweepParam::Ambient => m.ambient = value,
            SweepParam::Diffuse => m.diffuse = value,
            SweepParam::Specular => m.specular = value,
            SweepParam::Shininess => m.shininess = value,
            SweepParam::SunAzimuth | SweepParam::SunAltitude => {
                let (mut az, mut alt) = sun_angles(scene.light.to_light());
                if self == SweepParam::SunAzimuth {
                    az = value;
                } else {
                    alt = value;
                }
                scene.light.direction = -sun::to_sun(az, alt);
            }
            SweepParam::Azimuth | SweepParam::Elevation => {
                let mut view = scene.view();
                if self == SweepParam::Azimuth {
                    view.azimuth = value;
                } else {
                    view.elevation = value;
                }
                // The lights stay in the world: the pipeline turns them for the sphere
                // (crate::viewpoint::seen), so a frame is the same as `render --azimuth`.
                scene.view = Some(view);
            }
        }
    }

    /// This parameter's value in `scene`.
    pub fn get(self, scene: &Scene) -> f32 {
        let m = &scene.material;
        match self {
            SweepParam::Ambient => m.ambient,
            SweepParam::Diffuse => m.diffuse,
            SweepParam::Specular => m.specular,
            SweepParam::Shininess => m.shininess,
            SweepParam::SunAzimuth => sun_angles(scene.light.to_light()).0,
            SweepParam::SunAltitude => sun_angles(scene.light.to_light()).1,
            SweepParam::Azimuth => scene.view().azimuth,
            SweepParam::Elevation => scene.view().elevation,
        }
    }
}

/// The sun's azimuth and altitude in degrees of the unit vector towards it ([`sun::to_sun`]
/// inverted).
fn sun_angles(to_sun: Vec3) -> (f32, f32) {
    let az = to_sun.x.atan2(to_sun.y).to_degrees().rem_euclid(360.0);
    let alt = to_sun.z.clamp(-1.0, 1.0).asin().to_degrees();
    (az, alt)
}

/// Parses one item of a value list: `32`, `1..1024` (doubling) or `0..1:5` (evenly spaced).
pub fn parse_item(item: &str) -> Result<Vec<f32>, String> {
    let number = |t: &str| {
        t.trim()
            .parse::<f32>()
            .ok()
            .filter(|v| v.is_finite())
            .ok_or_else(|| format!("'{}' is not a finite number", t.trim()))
    };
    let Some((from, rest)) = item.split_once("..") else {
        return Ok(vec![number(item)?]);
    };
    let (to, count) = match rest.split_once(':') {
        Some((to, n)) => (to, Some(n)),
        None => (rest, None),
    };
    let (a, b) = (number(from)?, number(to)?);
    if b < a {
        return Err(format!("the range {item} runs backwards"));
    }
    match count {
        Some(n) => {
            let n: usize = n
                .trim()
                .parse()
                .ok()
                .filter(|n| (2..=MAX_VALUES).contains(n))
                .ok_or_else(|| {
                    format!("the count in {item} must be a whole number from 2 to {MAX_VALUES}")
                })?;
            let step = (b - a) / (n - 1) as f32;
            Ok((0..n)
                .map(|k| if k + 1 == n { b } else { a + step * k as f32 })
                .collect())
        }
        None => {
            if a <= 0.0 {
                return Err(format!(
                    "a doubling range must start above 0, as in 1..1024 (got {item}); use {item}:N for N evenly spaced values"
                ));
            }
            let mut values = vec![a];
            while let Some(&last) = values.last() {
                let next = last * 2.0;
                if next > b * (1.0 + 1e-6) {
                    break;
                }
                if values.len() >= MAX_VALUES {
                    return Err(format!(
                        "the range {item} doubles to more than {MAX_VALUES} values (one panel each)"
                    ));
                }
                values.push(next);
            }
            Ok(values)
        }
    }
}

/// Parses a whole list, `1,8,64` or `1..1024` or a mix.
pub fn parse_values(text: &str) -> Result<Vec<f32>, String> {
    let mut values = Vec::new();
    for item in text.split(',') {
        values.extend(parse_item(item)?);
    }
    if values.len() > MAX_VALUES {
        return Err(format!(
            "at most {MAX_VALUES} values (got {})",
            values.len()
        ));
    }
    Ok(values)
}

/// A value as captions and file names show it: whole numbers without a point, others with at
/// most three decimals (`32`, `0.25`, `0.333`).
pub fn format_value(v: f32) -> String {
    if v.fract() == 0.0 && v.abs() < 1e9 {
        format!("{v:.0}")
    } else {
        let s = format!("{v:.3}");
        s.trim_end_matches('0').trim_end_matches('.').to_string()
    }
}

/// The file `--each` writes for one value: `shininess-32.png`.
pub fn file_name(param: SweepParam, v: f32) -> String {
    format!("{}-{}.png", param.name(), format_value(v))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn value_lists() {
        assert_eq!(parse_values("1,8,64").unwrap(), [1.0, 8.0, 64.0]);
        let doubling = parse_values("1..1024").unwrap();
        assert_eq!(doubling.len(), 11);
        assert_eq!((doubling[0], doubling[10]), (1.0, 1024.0));
        assert_eq!(parse_values("0..1:5").unwrap(), [0.0, 0.25, 0.5, 0.75, 1.0]);
        assert_eq!(parse_values("3..20").unwrap(), [3.0, 6.0, 12.0]);
        for bad in [
            "", "x", "0..8", "8..1", "0..1:1", "0..1:x", "1,inf", "1..1e30",
        ] {
            assert!(
                parse_values(bad).is_err() || parse_values(bad).unwrap().len() <= MAX_VALUES,
                "{bad}"
            );
        }
        assert_eq!(parse_values("1..9.223372e18").unwrap().len(), MAX_VALUES);
        for bad in [
            "", "x", "0..8", "8..1", "0..1:1", "0..1:x", "1,inf", "1..1e30",
        ] {
            assert!(parse_values(bad).is_err(), "{bad}");
        }
    }

    #[test]
    fn names_and_formats() {
        assert_eq!(format_value(32.0), "32");
        assert_eq!(format_value(0.25), "0.25");
        assert_eq!(format_value(1.0 / 3.0), "0.333");
        assert_eq!(file_name(SweepParam::Shininess, 128.0), "shininess-128.png");
        for p in SweepParam::ALL {
            assert_eq!(SweepParam::from_name(p.name()), Some(p));
            let mut scene = Scene::default();
            p.set(&mut scene, 7.0);
            assert!((p.get(&scene) - 7.0).abs() < 1e-3, "{p:?}");
        }
    }
}
