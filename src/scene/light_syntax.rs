//! The `--light` syntax: the kind first, then `key=value` fields after colons.
//!
//! ```text
//! directional:dir=X,Y,Z                                  the direction the light travels
//! point:pos=X,Y,Z[:atten=C,L,Q]                          attenuation 1/(c + l·d + q·d²)
//! spot:pos=X,Y,Z:dir=X,Y,Z[:cone=INNER,OUTER][:atten=C,L,Q]   half-angles in degrees
//! area:pos=X,Y,Z:normal=X,Y,Z:size=W,H[:atten=C,L,Q]     a rectangle emitting towards normal
//! ```
//!
//! Every kind also takes `colour=R,G,B` (or `color=`). Defaults: `atten=1,0.09,0.032`,
//! `cone=12.5,17.5`, `colour=1,1,1`. [`Light`]'s `Display` writes the same syntax back, so a
//! parsed light prints as a command-line argument that reproduces it.

use std::fmt;
use std::str::FromStr;

use glam::{Vec2, Vec3};

use super::light::{Attenuation, Light, LightKind};

const KINDS: &str = "directional, point, spot, area";
/// The spot cone of LearnOpenGL's flashlight: full strength to 12.5°, dark beyond 17.5°.
pub const DEFAULT_CONE: (f32, f32) = (12.5, 17.5);

impl FromStr for Light {
    type Err = String;

    /// Parses `kind:key=value:...`; every error is one line naming the field and what is allowed.
    fn from_str(s: &str) -> Result<Self, String> {
        let mut parts = s.split(':');
        let kind = parts.next().unwrap_or("").trim();
        let allowed: &[&str] = match kind {
            "directional" => &["dir"],
            "point" => &["pos", "atten"],
            "spot" => &["pos", "dir", "cone", "atten"],
            "area" => &["pos", "normal", "size", "atten"],
            "" => {
                return Err(format!(
                    "empty light: expected kind:key=value:..., kind one of {KINDS}"
                ));
            }
            other => return Err(format!("unknown light kind '{other}': allowed are {KINDS}")),
        };
        let mut fields = Fields {
            kind,
            allowed,
            given: Vec::new(),
        };
        for part in parts {
            fields.add(part)?;
        }
        let kind = match kind {
            "directional" => LightKind::Directional {
                direction: fields
                    .triple("dir")?
                    .ok_or_else(|| fields.missing("dir=X,Y,Z"))?,
            },
            "point" => LightKind::Point {
                position: fields
                    .triple("pos")?
                    .ok_or_else(|| fields.missing("pos=X,Y,Z"))?,
                attenuation: fields.attenuation()?,
            },
            "spot" => {
                let (inner_deg, outer_deg) = match fields.numbers::<2>("cone", "INNER,OUTER")? {
                    Some([inner, outer]) => (inner, outer),
                    None => DEFAULT_CONE,
                };
                LightKind::Spot {
                    position: fields
                        .triple("pos")?
                        .ok_or_else(|| fields.missing("pos=X,Y,Z"))?,
                    direction: fields
                        .triple("dir")?
                        .ok_or_else(|| fields.missing("dir=X,Y,Z"))?,
                    inner_deg,
                    outer_deg,
                    attenuation: fields.attenuation()?,
                }
            }
            _ => LightKind::Area {
                position: fields
                    .triple("pos")?
                    .ok_or_else(|| fields.missing("pos=X,Y,Z"))?,
                normal: fields
                    .triple("normal")?
                    .ok_or_else(|| fields.missing("normal=X,Y,Z"))?,
                size: fields
                    .numbers::<2>("size", "W,H")?
                    .map(Vec2::from_array)
                    .ok_or_else(|| fields.missing("size=W,H"))?,
                attenuation: fields.attenuation()?,
            },
        };
        let colour = fields.triple("colour")?.unwrap_or(Vec3::ONE);
        let light = Light { kind, colour };
        light.validate()?;
        Ok(light)
    }
}

/// The `key=value` fields of one `--light`, checked against the kind's allowed keys.
struct Fields<'a> {
    kind: &'a str,
    allowed: &'static [&'static str],
    given: Vec<(&'a str, &'a str)>,
}

impl<'a> Fields<'a> {
    fn add(&mut self, part: &'a str) -> Result<(), String> {
        let kind = self.kind;
        let (key, value) = part
            .split_once('=')
            .ok_or_else(|| format!("{kind} light: expected key=value after ':', got '{part}'"))?;
        let key = match key.trim() {
            "color" => "colour",
            k => k,
        };
        if key != "colour" && !self.allowed.contains(&key) {
            return Err(format!(
                "{kind} light: unknown field '{key}': allowed are {}, colour",
                self.allowed.join(", ")
            ));
        }
        if self.given.iter().any(|(k, _)| *k == key) {
            return Err(format!("{kind} light: field '{key}' is given twice"));
        }
        self.given.push((key, value.trim()));
        Ok(())
    }

    fn missing(&self, what: &str) -> String {
        format!("{} light: missing {what}", self.kind)
    }

    /// The field `key` as exactly N comma-separated numbers, if given.
    fn numbers<const N: usize>(&self, key: &str, shape: &str) -> Result<Option<[f32; N]>, String> {
        let Some((_, value)) = self.given.iter().find(|(k, _)| *k == key) else {
            return Ok(None);
        };
        let bad = || {
            format!(
                "{} light: field '{key}' needs {shape} ({N} numbers separated by commas), got '{value}'",
                self.kind
            )
        };
        let numbers: Vec<f32> = value
            .split(',')
            .map(|n| n.trim().parse::<f32>())
            .collect::<Result<_, _>>()
            .map_err(|_| bad())?;
        numbers.try_into().map(Some).map_err(|_| bad())
    }

    fn triple(&self, key: &str) -> Result<Option<Vec3>, String> {
        let shape = if key == "colour" { "R,G,B" } else { "X,Y,Z" };
        Ok(self.numbers::<3>(key, shape)?.map(Vec3::from_array))
    }

    fn attenuation(&self) -> Result<Attenuation, String> {
        Ok(match self.numbers::<3>("atten", "C,L,Q")? {
            Some([constant, linear, quadratic]) => Attenuation {
                constant,
                linear,
                quadratic,
            },
            None => Attenuation::default(),
        })
    }
}

impl Light {
    /// Checks the light can be rendered; the message names the kind, the field, the value and
    /// what is allowed.
    pub fn validate(&self) -> Result<(), String> {
        let kind = self.kind_name();
        let finite = |key: &str, v: &[f32]| {
            if v.iter().all(|x| x.is_finite()) {
                Ok(())
            } else {
                Err(format!(
                    "{kind} light: field '{key}' must be finite numbers, got {}",
                    list(v)
                ))
            }
        };
        let nonzero = |key: &str, v: Vec3| {
            finite(key, &v.to_array())?;
            if v.length_squared() > 1e-12 {
                Ok(())
            } else {
                Err(format!(
                    "{kind} light: field '{key}' must not be the zero vector"
                ))
            }
        };
        let attenuation = |a: &Attenuation| {
            let v = [a.constant, a.linear, a.quadratic];
            finite("atten", &v)?;
            if v.iter().all(|&x| x >= 0.0) && v.iter().any(|&x| x > 0.0) {
                Ok(())
            } else {
                Err(format!(
                    "{kind} light: field 'atten' needs c,l,q ≥ 0, not all 0, got {}",
                    list(&v)
                ))
            }
        };
        finite("colour", &self.colour.to_array())?;
        if self.colour.min_element() < 0.0 {
            return Err(format!(
                "{kind} light: field 'colour' needs r,g,b ≥ 0, got {}",
                list(&self.colour.to_array())
            ));
        }
        match &self.kind {
            LightKind::Directional { direction } => nonzero("dir", *direction),
            LightKind::Point {
                position,
                attenuation: a,
            } => {
                finite("pos", &position.to_array())?;
                attenuation(a)
            }
            LightKind::Spot {
                position,
                direction,
                inner_deg,
                outer_deg,
                attenuation: a,
            } => {
                finite("pos", &position.to_array())?;
                nonzero("dir", *direction)?;
                let (inner, outer) = (*inner_deg, *outer_deg);
                if !(inner >= 0.0 && inner <= outer && outer > 0.0 && outer < 90.0) {
                    return Err(format!(
                        "{kind} light: field 'cone' needs inner,outer half-angles in degrees with 0 ≤ inner ≤ outer < 90 and outer > 0, got {inner},{outer}"
                    ));
                }
                attenuation(a)
            }
            LightKind::Area {
                position,
                normal,
                size,
                attenuation: a,
            } => {
                finite("pos", &position.to_array())?;
                nonzero("normal", *normal)?;
                finite("size", &size.to_array())?;
                if size.min_element() <= 0.0 {
                    return Err(format!(
                        "{kind} light: field 'size' needs w,h > 0, got {}",
                        list(&size.to_array())
                    ));
                }
                attenuation(a)
            }
        }
    }
}

fn list(v: &[f32]) -> String {
    v.iter()
        .map(|x| x.to_string())
        .collect::<Vec<_>>()
        .join(",")
}

impl fmt::Display for Light {
    /// The `--light` argument that parses back to this light (every field written out).
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let v3 = |v: Vec3| list(&v.to_array());
        let att = |a: &Attenuation| list(&[a.constant, a.linear, a.quadratic]);
        match &self.kind {
            LightKind::Directional { direction } => {
                write!(f, "directional:dir={}", v3(*direction))?
            }
            LightKind::Point {
                position,
                attenuation,
            } => write!(f, "point:pos={}:atten={}", v3(*position), att(attenuation))?,
            LightKind::Spot {
                position,
                direction,
                inner_deg,
                outer_deg,
                attenuation,
            } => write!(
                f,
                "spot:pos={}:dir={}:cone={inner_deg},{outer_deg}:atten={}",
                v3(*position),
                v3(*direction),
                att(attenuation)
            )?,
            LightKind::Area {
                position,
                normal,
                size,
                attenuation,
            } => write!(
                f,
                "area:pos={}:normal={}:size={}:atten={}",
                v3(*position),
                v3(*normal),
                list(&size.to_array()),
                att(attenuation)
            )?,
        }
        write!(f, ":colour={}", v3(self.colour))
    }
}

#[cfg(test)]
#[path = "light_syntax_tests.rs"]
mod tests;
