//! What a scene draws, as data: the object and its parameters (the ellipsoid's scale and normal
//! transform, the terrain's preset and seed, the solids' scale) and where its mesh's vertices go.
//! The meshes, normals and exact surfaces are `crate::object`'s.

use std::fmt;
use std::str::FromStr;

use glam::Vec3;

use crate::Error;

/// What the scene draws.
#[derive(Clone, Copy, Debug, PartialEq, Default)]
pub enum Object {
    /// The unit sphere at the origin.
    #[default]
    Sphere,
    /// The unit sphere scaled by `scale` (the model matrix), normals transformed by `normals`.
    Ellipsoid {
        /// sx, sy, sz: the semi-axes.
        scale: Vec3,
        /// The normal matrix (correct) or the model matrix itself (the lecture's mistake).
        normals: NormalTransform,
    },
    /// A heightfield z = h(x, y) over [−1, 1]², seen from straight above or, with
    /// [`crate::scene::View`], obliquely (`crate::oblique`).
    Terrain {
        /// Which formula.
        preset: TerrainPreset,
        /// Where the `hills` preset's randomness comes from.
        seed: u64,
    },
    /// The cube [−1, 1]³ under the model matrix scale(`scale`), seen by the oblique camera
    /// (`crate::solid`).
    Cube {
        /// sx, sy, sz: the half-edges.
        scale: Vec3,
    },
    /// The cylinder of radius 1 and height 2 (axis z, both caps) under scale(`scale`), seen by
    /// the oblique camera.
    Cylinder {
        /// sx, sy, sz.
        scale: Vec3,
    },
}

/// Which [`Object`] a scene draws, without its parameters (`--object`).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, Default)]
#[cfg_attr(feature = "cli", derive(clap::ValueEnum))]
pub enum ObjectKind {
    /// The unit sphere.
    #[default]
    Sphere,
    /// The unit sphere under the model matrix scale(--scale).
    Ellipsoid,
    /// A heightfield over a square, from above.
    Terrain,
    /// The cube [-1, 1]³ under scale(--scale), seen obliquely (default elevation 30, azimuth 35).
    Cube,
    /// The cylinder of radius 1 and height 2 with both caps, under scale(--scale), seen obliquely.
    Cylinder,
}

impl ObjectKind {
    /// The object of this kind with the given parameters, each used only where the kind has it;
    /// a scale not given is the ellipsoid's 2,1,0.5 or the solids' 1,1,1.
    pub fn object(
        self,
        scale: Option<Vec3>,
        normals: NormalTransform,
        terrain: TerrainPreset,
        seed: u64,
    ) -> Object {
        match self {
            ObjectKind::Sphere => Object::Sphere,
            ObjectKind::Ellipsoid => Object::Ellipsoid {
                scale: scale.unwrap_or(Vec3::new(2.0, 1.0, 0.5)),
                normals,
            },
            ObjectKind::Terrain => Object::Terrain {
                preset: terrain,
                seed,
            },
            ObjectKind::Cube => Object::Cube {
                scale: scale.unwrap_or(Vec3::ONE),
            },
            ObjectKind::Cylinder => Object::Cylinder {
                scale: scale.unwrap_or(Vec3::ONE),
            },
        }
    }
}

/// Where a mesh's vertices go (`--mesh`).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, Default)]
#[cfg_attr(feature = "cli", derive(clap::ValueEnum))]
pub enum MeshKind {
    /// The object's uniform pattern.
    #[default]
    #[cfg_attr(feature = "cli", value(help = "The uniform pattern"))]
    Uniform,
    /// Error-driven insertion where the shading changes fastest
    /// (`crate::geometry::adaptive`), same vertex budget.
    #[cfg_attr(feature = "cli", value(help = "Error-driven refinement"))]
    Adaptive,
}

impl MeshKind {
    /// The name used on the command line.
    pub fn name(self) -> &'static str {
        match self {
            MeshKind::Uniform => "uniform",
            MeshKind::Adaptive => "adaptive",
        }
    }
}

impl Object {
    /// Which object this is, without its parameters.
    pub fn kind(&self) -> ObjectKind {
        match self {
            Object::Sphere => ObjectKind::Sphere,
            Object::Ellipsoid { .. } => ObjectKind::Ellipsoid,
            Object::Terrain { .. } => ObjectKind::Terrain,
            Object::Cube { .. } => ObjectKind::Cube,
            Object::Cylinder { .. } => ObjectKind::Cylinder,
        }
    }

    /// The name used on the command line (`sphere`, `ellipsoid`, `terrain`).
    pub fn name(&self) -> &'static str {
        match self {
            Object::Sphere => "sphere",
            Object::Ellipsoid { .. } => "ellipsoid",
            Object::Terrain { .. } => "terrain",
            Object::Cube { .. } => "cube",
            Object::Cylinder { .. } => "cylinder",
        }
    }

    /// Where the sun stands, (azimuth, altitude) in degrees as `--sun-azimuth`/`--sun-altitude`
    /// give them, when a scene of this object is given no light: the terrain's [`TERRAIN_SUN_DEG`]
    /// (a hillshade map's light from the north-west), the solids' [`SOLID_SUN_DEG`]; `None` for
    /// the sphere and the ellipsoid, which keep the lecture's light travelling along (1, −1, −1).
    /// [`Scene::of`](crate::Scene::of) lights a scene so; the command line does the same.
    pub fn default_sun(&self) -> Option<(f32, f32)> {
        match self {
            Object::Terrain { .. } => Some(TERRAIN_SUN_DEG),
            Object::Cube { .. } | Object::Cylinder { .. } => Some(SOLID_SUN_DEG),
            Object::Sphere | Object::Ellipsoid { .. } => None,
        }
    }

    /// Whether it is one of the solids (the cube or the cylinder), seen by the oblique camera.
    pub fn is_solid(&self) -> bool {
        matches!(self, Object::Cube { .. } | Object::Cylinder { .. })
    }

    /// Whether `p` lies strictly inside the object seen from `view` (the ellipsoid's fit depends
    /// on it, [`fitted_in`]), where a light would light nothing that is seen (the terrain is a
    /// surface with no inside: never).
    pub fn contains(&self, p: Vec3, view: crate::scene::view::View) -> bool {
        match *self {
            Object::Sphere => p.length_squared() < 1.0,
            Object::Ellipsoid { scale, .. } => (p / fitted_in(scale, view)).length_squared() < 1.0,
            Object::Cube { scale } => (p / scale).abs().max_element() < 1.0,
            Object::Cylinder { scale } => {
                let q = p / scale;
                q.truncate().length_squared() < 1.0 && q.z.abs() < 1.0
            }
            Object::Terrain { .. } => false,
        }
    }

    /// Checks the object's parameters (the scale: see [`validate_scale`]).
    pub fn validate(&self) -> Result<(), Error> {
        match self {
            Object::Ellipsoid { scale, .. }
            | Object::Cube { scale }
            | Object::Cylinder { scale } => validate_scale(*scale),
            _ => Ok(()),
        }
    }
}

/// The ellipsoid's semi-axes as drawn: `scale` / max(sx, sy) (the figure fits its longest
/// on-screen semi-axis to the sphere's radius; the lights are given in this fitted space).
pub fn fitted(scale: Vec3) -> Vec3 {
    scale / scale.x.max(scale.y)
}

/// The ellipsoid's semi-axes as drawn from `view`: `scale` divided by the largest half-extent its
/// outline has on screen over a full turn of azimuth at that elevation,
/// max(m, √(m²·sin²el + c²·cos²el)) with m = max(a, b). So an orbit keeps its size, the outline
/// fits the frame from every view, and straight down (or whenever c ≤ m) it is [`fitted`].
pub fn fitted_in(scale: Vec3, view: crate::scene::view::View) -> Vec3 {
    let m = scale.x.max(scale.y);
    if scale.z <= m || view.elevation >= 90.0 {
        return fitted(scale);
    }
    let el = (view.elevation as f64).to_radians();
    let (m, c) = (m as f64, scale.z as f64);
    let r = (m * m * el.sin().powi(2) + c * c * el.cos().powi(2))
        .sqrt()
        .max(m);
    (scale.as_dvec3() / r).as_vec3()
}

/// The terrain's default sun, (azimuth, altitude) in degrees: north-west, 45° up, light from the
/// top left as maps are drawn.
pub const TERRAIN_SUN_DEG: (f32, f32) = (315.0, 45.0);

/// The solids' default sun, (azimuth, altitude) in degrees: on the camera's side, from the upper
/// left of the default view, so the three faces of the cube in sight get three different shares
/// of diffuse light (0.60, 0.22, 0.77); the scene's default light would light the top and right
/// faces alike.
pub const SOLID_SUN_DEG: (f32, f32) = (70.0, 50.0);

/// L, the unit vector towards a sun at `azimuth_deg` (clockwise from north = +y) and
/// `altitude_deg` above the horizon: (sin az · cos alt, cos az · cos alt, sin alt).
pub fn to_sun(azimuth_deg: f32, altitude_deg: f32) -> Vec3 {
    let (az, alt) = (
        (azimuth_deg as f64).to_radians(),
        (altitude_deg as f64).to_radians(),
    );
    glam::DVec3::new(az.sin() * alt.cos(), az.cos() * alt.cos(), alt.sin()).as_vec3()
}

/// The named heightfields of `--terrain`.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, Default)]
#[cfg_attr(feature = "cli", derive(clap::ValueEnum))]
pub enum TerrainPreset {
    /// A sum of six Gaussian hills placed by the seed.
    #[default]
    #[cfg_attr(feature = "cli", value(help = "Six Gaussian hills"))]
    Hills,
    /// A product of sines: a regular egg-box of bumps and dips.
    #[cfg_attr(feature = "cli", value(help = "A product of sines"))]
    Waves,
    /// A raised rim around a sunken bowl.
    #[cfg_attr(feature = "cli", value(help = "A rim around a bowl"))]
    Crater,
}

impl TerrainPreset {
    /// Every preset, in the order `--help` lists them.
    pub const ALL: [TerrainPreset; 3] = [
        TerrainPreset::Hills,
        TerrainPreset::Waves,
        TerrainPreset::Crater,
    ];

    /// The name used on the command line.
    pub fn name(self) -> &'static str {
        match self {
            TerrainPreset::Hills => "hills",
            TerrainPreset::Waves => "waves",
            TerrainPreset::Crater => "crater",
        }
    }
}

impl fmt::Display for TerrainPreset {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.name())
    }
}

impl FromStr for TerrainPreset {
    type Err = String;

    fn from_str(s: &str) -> Result<Self, String> {
        Self::ALL
            .into_iter()
            .find(|p| p.name() == s)
            .ok_or_else(|| format!("unknown terrain '{s}': allowed are hills, waves, crater"))
    }
}

/// The flattest scale accepted: the smallest component over the largest (the inverse of the
/// normal matrix's condition number).
///
/// The limit is about what a figure can show, not about rounding: the f32 normal matrix stays
/// within 2·10⁻⁷ rad of the exact normal at every ratio down to 10⁻¹⁵ (measured, with a rotation),
/// and only near 10⁻¹⁹ does a transformed normal's squared length overflow to inf. But below 10⁻⁴
/// the thinnest axis of the scaled unit sphere spans under 1.5 pixels even at the largest image
/// (0.45 · 32768 · 10⁻⁴ ≈ 1.5): its normals turn through 90° inside one pixel and the picture of
/// "an ellipsoid" is a line or a flat disc. Such a scale is refused as nearly singular.
pub const MIN_SCALE_RATIO: f32 = 1e-4;

/// Which matrix transforms the normals.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, Default)]
#[cfg_attr(feature = "cli", derive(clap::ValueEnum))]
pub enum NormalTransform {
    /// `mat3(transpose(inverse(model)))`: normals stay perpendicular to the surface.
    #[default]
    #[cfg_attr(
        feature = "cli",
        value(help = "mat3(transpose(inverse(model)))", name = "correct")
    )]
    NormalMatrix,
    /// The model matrix's own linear part, `mat3(model)`: the lecture's wrongly skewed normals.
    #[cfg_attr(
        feature = "cli",
        value(help = "mat3(model): the wrongly skewed normals")
    )]
    Naive,
}

/// Checks a scale before any matrix is inverted: every component finite and > 0, the smallest at
/// least [`MIN_SCALE_RATIO`] of the largest. Errors name the flag `scale`.
pub fn validate_scale(scale: Vec3) -> Result<(), Error> {
    let value = format!("{},{},{}", scale.x, scale.y, scale.z);
    if !scale.is_finite() || scale.min_element() < 0.0 {
        return Err(Error::invalid(
            "scale",
            value,
            "each component must be a finite number > 0",
        ));
    }
    if scale.min_element() == 0.0 {
        return Err(Error::invalid(
            "scale",
            value,
            "a zero component flattens the sphere to a disc: the model matrix is singular and has no normal matrix (inverse)",
        ));
    }
    let ratio = scale.min_element() / scale.max_element();
    if ratio < MIN_SCALE_RATIO {
        return Err(Error::invalid(
            "scale",
            value,
            format!(
                "nearly singular: the smallest component must be at least {MIN_SCALE_RATIO} × the largest (here {ratio:e}), or the normal matrix (its inverse) turns rounding into wrong normals"
            ),
        ));
    }
    Ok(())
}
