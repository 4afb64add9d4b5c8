//! The lecture's four types of light, as data: their kinds, geometry and colour. What each
//! delivers at a surface point is the shading's (`crate::shading::lights`); the `--light`
//! syntax is [`light_syntax`](super::light_syntax).

use glam::{Vec2, Vec3};

/// The fall-off of a positioned light with distance d: 1 / (c + l·d + q·d²).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Attenuation {
    /// c, the constant term.
    pub constant: f32,
    /// l, the linear term.
    pub linear: f32,
    /// q, the quadratic term.
    pub quadratic: f32,
}

impl Attenuation {
    /// No fall-off: intensity 1 at every distance.
    pub const NONE: Attenuation = Attenuation {
        constant: 1.0,
        linear: 0.0,
        quadratic: 0.0,
    };
}

impl Default for Attenuation {
    /// 1, 0.09, 0.032: the common table entry for a light reaching about 50 units, which at this
    /// scene's scale (a unit sphere, lights a few units away) dims by about a third.
    fn default() -> Self {
        Attenuation {
            constant: 1.0,
            linear: 0.09,
            quadratic: 0.032,
        }
    }
}

/// What kind of light, with its geometry.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum LightKind {
    /// Parallel rays from infinitely far away, travelling along `direction` (not normalised).
    Directional {
        /// The direction the light travels.
        direction: Vec3,
    },
    /// A bulb at `position` shining in all directions.
    Point {
        /// Where the light is.
        position: Vec3,
        /// How it falls off with distance.
        attenuation: Attenuation,
    },
    /// A point light cut down to a cone around `direction`.
    Spot {
        /// Where the light is.
        position: Vec3,
        /// The cone's axis, the direction the light points (not normalised).
        direction: Vec3,
        /// Half-angle from the axis, in degrees, inside which the light is at full strength.
        inner_deg: f32,
        /// Half-angle from the axis, in degrees, beyond which there is no light.
        outer_deg: f32,
        /// How it falls off with distance.
        attenuation: Attenuation,
    },
    /// A lit rectangle centred at `position`, facing along `normal`.
    Area {
        /// The rectangle's centre.
        position: Vec3,
        /// The side it emits towards (not normalised).
        normal: Vec3,
        /// Width (along the rectangle's horizontal axis, see
        /// `area_axes`) and height.
        size: Vec2,
        /// How each sample falls off with distance.
        attenuation: Attenuation,
    },
}

/// One light of a scene: its kind and its colour.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Light {
    /// The kind and its geometry.
    pub kind: LightKind,
    /// lightColour, each channel in [0, ∞).
    pub colour: Vec3,
}

impl Light {
    /// A white directional light travelling along `direction`.
    pub fn directional(direction: Vec3) -> Self {
        Light {
            kind: LightKind::Directional { direction },
            colour: Vec3::ONE,
        }
    }

    /// The kind's name as `--light` spells it.
    pub fn kind_name(&self) -> &'static str {
        match self.kind {
            LightKind::Directional { .. } => "directional",
            LightKind::Point { .. } => "point",
            LightKind::Spot { .. } => "spot",
            LightKind::Area { .. } => "area",
        }
    }
}
