//! What a figure shows: plain data with defaults, and the checks it must pass before any work.
//!
//! The scene is deliberately small. One unit sphere at the origin, one directional light, one
//! material, an orthographic camera looking down −z (x right, y up, z towards the viewer). That is
//! all the lecture's pictures need, so it is all that is modelled.

use glam::{Vec2, Vec3};

use crate::Error;

pub mod light;
pub mod light_syntax;
pub mod object;
pub mod view;

pub use light::{Attenuation, Light, LightKind};
pub use object::{
    MIN_SCALE_RATIO, MeshKind, NormalTransform, Object, ObjectKind, SOLID_SUN_DEG, TERRAIN_SUN_DEG,
    TerrainPreset, to_sun, validate_scale,
};
pub use view::View;

/// How a surface's colour is computed across each triangle (the lecture's "flat" vs "Phong
/// shading", plus Gouraud and an exact reference).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, Default)]
#[cfg_attr(feature = "cli", derive(clap::ValueEnum))]
pub enum ShadingMode {
    /// One colour per triangle, lit with the face normal.
    #[cfg_attr(
        feature = "cli",
        value(help = "One colour per triangle, from its face normal")
    )]
    Flat,
    /// Lit at the vertices with the averaged normals; colours interpolated across each triangle.
    #[cfg_attr(
        feature = "cli",
        value(help = "Lit at the vertices, colour interpolated")
    )]
    Gouraud,
    /// Averaged vertex normals interpolated across each triangle, renormalised, lit per pixel.
    #[default]
    #[cfg_attr(feature = "cli", value(help = "Normals interpolated, lit per pixel"))]
    Phong,
    /// The exact sphere normal at every pixel: the reference every other mode is measured against.
    #[cfg_attr(
        feature = "cli",
        value(help = "The exact sphere normal per pixel (the reference)")
    )]
    Analytic,
}

impl ShadingMode {
    /// Every mode, in the order the lecture introduces them.
    pub const ALL: [ShadingMode; 4] = [
        ShadingMode::Flat,
        ShadingMode::Gouraud,
        ShadingMode::Phong,
        ShadingMode::Analytic,
    ];

    /// The name used on the command line (`flat`, `gouraud`, `phong`, `analytic`).
    pub fn name(self) -> &'static str {
        match self {
            ShadingMode::Flat => "flat",
            ShadingMode::Gouraud => "gouraud",
            ShadingMode::Phong => "phong",
            ShadingMode::Analytic => "analytic",
        }
    }

    /// Whether the mode needs a mesh at all (the analytic reference does not).
    pub fn uses_mesh(self) -> bool {
        self != ShadingMode::Analytic
    }
}

/// How shaded values are brought into [0, 1] before 8-bit encoding (`--tone`).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, Default)]
#[cfg_attr(feature = "cli", derive(clap::ValueEnum))]
pub enum ToneMap {
    /// clamp(c, 0, 1), the lecture's shader arithmetic. The default, so that every figure shows
    /// the formula the students are taught.
    #[default]
    #[cfg_attr(
        feature = "cli",
        value(help = "clamp(c, 0, 1), as the lecture's shader writes it")
    )]
    Clamp,
    /// Reinhard's operator with a white point, per channel: c·(1 + c/w²)/(1 + c), where w is the
    /// largest value the frame can produce (see
    /// `white_point`). Values at w map to 1; when w ≤ 1
    /// nothing can clip and the operator is the identity, so it differs from `Clamp` only where
    /// clamping would have flattened something.
    #[cfg_attr(
        feature = "cli",
        value(help = "Reinhard with the frame's largest possible value as white")
    )]
    Reinhard,
}

impl ToneMap {
    /// The name used on the command line.
    pub fn name(self) -> &'static str {
        match self {
            ToneMap::Clamp => "clamp",
            ToneMap::Reinhard => "reinhard",
        }
    }
}

/// Which specular term a scene uses (`--specular-model`).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, Default)]
#[cfg_attr(feature = "cli", derive(clap::ValueEnum))]
pub enum SpecularModel {
    /// The lecture's max(V·R, 0)^shininess, R = reflect(−L, N).
    #[default]
    #[cfg_attr(feature = "cli", value(help = "The lecture's reflection vector"))]
    Phong,
    /// Blinn–Phong's max(N·H, 0)^shininess, H = normalize(L + V).
    #[cfg_attr(feature = "cli", value(help = "Blinn–Phong's halfway vector"))]
    Blinn,
}

impl SpecularModel {
    /// The name used on the command line (`phong`, `blinn`).
    pub fn name(self) -> &'static str {
        match self {
            SpecularModel::Phong => "phong",
            SpecularModel::Blinn => "blinn",
        }
    }
}

/// A light without a position: parallel rays from infinitely far away, like the sun.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct DirectionalLight {
    /// The direction the light travels (not normalised; must not be zero).
    pub direction: Vec3,
    /// The light's colour, each channel in [0, ∞).
    pub colour: Vec3,
}

impl DirectionalLight {
    /// L: the unit vector from the surface towards the light, the same at every point.
    pub fn to_light(&self) -> Vec3 {
        -unit(self.direction)
    }
}

impl Default for DirectionalLight {
    fn default() -> Self {
        DirectionalLight {
            direction: Vec3::new(1.0, -1.0, -1.0),
            colour: Vec3::ONE,
        }
    }
}

/// `v` scaled to length 1 without overflow or underflow: a vector whose squared length does not
/// fit in an `f32` (`-1e20,-1e20,-1e20`) is first divided by its largest component. Ordinary
/// vectors take glam's `normalize`, bit for bit.
pub fn unit(v: Vec3) -> Vec3 {
    let squared = v.length_squared();
    if squared.is_finite() && squared > 1e-30 {
        v.normalize()
    } else {
        let largest = v.abs().max_element();
        (v / largest).normalize()
    }
}

/// The object's colour and how strongly it shows each Phong term.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Material {
    /// objectColour, each channel in [0, ∞) (values above 1 are allowed and clamp at output).
    pub colour: Vec3,
    /// ambientStrength.
    pub ambient: f32,
    /// diffuseStrength.
    pub diffuse: f32,
    /// specularStrength.
    pub specular: f32,
    /// The specular exponent: higher is a smaller, sharper highlight.
    pub shininess: f32,
}

impl Default for Material {
    fn default() -> Self {
        Material {
            colour: Vec3::new(1.0, 0.5, 0.31),
            ambient: 0.1,
            diffuse: 1.0,
            specular: 0.5,
            shininess: 32.0,
        }
    }
}

/// What is behind the sphere.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Background {
    /// An opaque colour (sRGB values in [0, 1]).
    Colour(Vec3),
    /// Fully transparent, so the figure can sit on any slide.
    Transparent,
}

impl Default for Background {
    fn default() -> Self {
        Background::Colour(Vec3::ONE)
    }
}

impl Background {
    /// The opaque colour as 8-bit values (clamped, rounded), or `None` if transparent: the one
    /// rounding every output (PNG compositing, figure sheets, diagrams, SVG) uses.
    pub fn rgb8(self) -> Option<[u8; 3]> {
        match self {
            Background::Colour(c) => Some(
                (255.0 * c.clamp(Vec3::ZERO, Vec3::ONE))
                    .round()
                    .to_array()
                    .map(|v| v as u8),
            ),
            Background::Transparent => None,
        }
    }
}

/// Everything one rendered panel depends on. `Scene::default()` is the lecture's example.
#[derive(Clone, Debug, PartialEq)]
pub struct Scene {
    /// Width and height of the square image in pixels.
    pub size: u32,
    /// The approximate number of mesh vertices on the visible hemisphere.
    pub vertices: u32,
    /// How colours are computed across triangles.
    pub shading: ShadingMode,
    /// The one directional light.
    pub light: DirectionalLight,
    /// The sphere's material.
    pub material: Material,
    /// Where the viewer is; `None` is a viewer at infinity along +z (V = (0, 0, 1) everywhere).
    pub viewer: Option<Vec3>,
    /// What is behind the sphere.
    pub background: Background,
    /// Resolution written into the PNG, so the figure lands in a document at a known size.
    pub dpi: f32,
    /// Compute in linear light (colours are read as sRGB, decoded, lit, and encoded back), instead
    /// of the lecture's shader arithmetic on the stored values.
    pub linear: bool,
    /// How shaded values above 1 are brought into range (clamped by default, as the lecture's
    /// shader does).
    pub tone: ToneMap,
    /// Every light (`--light`, repeated), their contributions summed; empty means the one
    /// directional [`light`](Scene::light) of the single-light flags.
    pub lights: Vec<Light>,
    /// The specular term: Phong's reflection vector or Blinn–Phong's halfway vector.
    pub specular_model: SpecularModel,
    /// Sample points per area light (fixed pattern: more is smoother and slower).
    pub area_samples: u32,
    /// What is drawn: the unit sphere, an ellipsoid, or a terrain.
    pub object: Object,
    /// Where the mesh's vertices go: a uniform pattern or adaptively.
    pub mesh: MeshKind,
    /// Where the camera is (`--elevation`, `--azimuth`), as given; `None` is the object's default
    /// ([`Scene::view`]: straight down for the sphere, the ellipsoid and the terrain,
    /// [`view::SOLID_VIEW`] for the cube and the cylinder). A given view is always
    /// honoured, straight down included.
    pub view: Option<View>,
    /// `--crease`: split vertex normals where faces meet at more than this many degrees
    /// (`crate::normals::split_at_creases`); `None` averages over every face, as the lecture does.
    pub crease: Option<f32>,
}

/// The most lights one scene may have (`--light`, repeated, or `light = [...]`): each costs a
/// full lighting sum at every pixel.
pub const MAX_LIGHTS: usize = 256;
/// The lowest `--dpi` (below it the PNG's pHYs rounds towards 0 and an SVG is metres wide).
pub const MIN_DPI: f32 = 10.0;
/// The highest `--dpi`.
pub const MAX_DPI: f32 = 10_000.0;

/// The `--dpi` check: a number in [[`MIN_DPI`], [`MAX_DPI`]].
pub fn validate_dpi(dpi: f32) -> Result<(), Error> {
    if dpi.is_finite() && (MIN_DPI..=MAX_DPI).contains(&dpi) {
        Ok(())
    } else {
        Err(Error::invalid(
            "dpi",
            dpi,
            format!("must be between {MIN_DPI} and {MAX_DPI} dots per inch"),
        ))
    }
}

/// The default `--area-samples`.
pub const DEFAULT_AREA_SAMPLES: u32 = 16;
/// The most `--area-samples` allowed (the shading cost grows linearly with it).
pub const MAX_AREA_SAMPLES: u32 = 4096;

impl Default for Scene {
    fn default() -> Self {
        Scene {
            size: 512,
            vertices: 400,
            shading: ShadingMode::Phong,
            light: DirectionalLight::default(),
            material: Material::default(),
            viewer: None,
            background: Background::default(),
            dpi: 300.0,
            linear: false,
            tone: ToneMap::Clamp,
            lights: Vec::new(),
            specular_model: SpecularModel::Phong,
            area_samples: DEFAULT_AREA_SAMPLES,
            object: Object::Sphere,
            mesh: MeshKind::Uniform,
            view: None,
            crease: None,
        }
    }
}

/// The fewest vertices that mesh the disc: the centre and four on the silhouette (four triangles).
pub const MIN_VERTICES: u32 = 5;
/// The most vertices a mesh may have: about 200 MB of triangulation, far beyond any visible detail.
pub const MAX_VERTICES: u32 = 2_000_000;
/// Bytes of memory a rendered pixel needs at peak: the colour pixmap (4), the silhouette mask (1),
/// and the PNG encoder's row buffers and compressed output (at most about 5).
pub const BYTES_PER_PIXEL: u64 = 10;

/// The view the camera has when none is given: straight down for the sphere, the ellipsoid and
/// the terrain (the map), [`view::SOLID_VIEW`] for the cube and the cylinder (three
/// faces in sight).
pub fn default_view(object: &Object) -> View {
    if object.is_solid() {
        view::SOLID_VIEW
    } else {
        View::default()
    }
}

/// The view of `--elevation`/`--azimuth` as given for `object`: `None` if neither is, else the
/// one given with the other from the object's [`default_view`].
pub fn given_view(object: &Object, elevation: Option<f32>, azimuth: Option<f32>) -> Option<View> {
    let default = default_view(object);
    (elevation.is_some() || azimuth.is_some()).then(|| View {
        elevation: elevation.unwrap_or(default.elevation),
        azimuth: azimuth.unwrap_or(default.azimuth),
    })
}

impl Scene {
    /// Where the camera is: the view given, or the object's [`default_view`].
    pub fn view(&self) -> View {
        self.view.unwrap_or_else(|| default_view(&self.object))
    }

    /// The lecture's scene ([`Scene::default`]) of `object`, lit as that object is by default: by
    /// a white sun at [`Object::default_sun`] for the terrain and the solids, by the lecture's
    /// light for the sphere and the ellipsoid. The command line starts from the same light when
    /// no `--light-dir`, `--sun-*` or `--light` is given.
    pub fn of(object: Object) -> Scene {
        let mut scene = Scene {
            object,
            ..Scene::default()
        };
        if let Some((azimuth, altitude)) = object.default_sun() {
            scene.light.direction = -to_sun(azimuth, altitude);
        }
        scene
    }

    /// The orthographic framing of this scene's image.
    pub fn camera(&self) -> Camera {
        Camera { size: self.size }
    }

    /// Checks every parameter before any work is done, so bad input fails fast with a message that
    /// names the flag, the value and what is allowed.
    pub fn validate(&self) -> Result<(), Error> {
        validate_size(self.size, max_size())?;
        if self.vertices < MIN_VERTICES || self.vertices > MAX_VERTICES {
            return Err(Error::invalid(
                "vertices",
                self.vertices,
                format!(
                    "must be between {MIN_VERTICES} (the fewest that mesh a disc) and {MAX_VERTICES}"
                ),
            ));
        }
        let d = self.light.direction;
        if !d.is_finite() {
            return Err(Error::invalid(
                "light-dir",
                triple(d),
                "each component must be a finite number",
            ));
        }
        if d.length_squared() < 1e-12 {
            return Err(Error::invalid(
                "light-dir",
                triple(d),
                "the light direction must not be zero",
            ));
        }
        colour("light-colour", self.light.colour)?;
        colour("colour", self.material.colour)?;
        strength("ambient", self.material.ambient)?;
        strength("diffuse", self.material.diffuse)?;
        strength("specular", self.material.specular)?;
        strength("shininess", self.material.shininess)?;
        if let Some(v) = self.viewer {
            if !v.is_finite() {
                return Err(Error::invalid(
                    "viewer",
                    triple(v),
                    "each component must be a finite number",
                ));
            }
            if v.length() <= 1.0 + 1e-6 {
                return Err(Error::invalid(
                    "viewer",
                    triple(v),
                    "the viewer must be outside the unit sphere (|viewer| > 1)",
                ));
            }
        }
        if let Background::Colour(c) = self.background
            && (!c.is_finite() || c.min_element() < 0.0 || c.max_element() > 1.0)
        {
            return Err(Error::invalid(
                "background",
                triple(c),
                "each channel must be in [0, 1], or the word 'transparent'",
            ));
        }
        if self.lights.len() > MAX_LIGHTS {
            return Err(Error::invalid(
                "light",
                format!("({} lights)", self.lights.len()),
                format!("at most {MAX_LIGHTS} lights"),
            ));
        }
        for light in &self.lights {
            light
                .validate()
                .map_err(|message| Error::invalid("light", light, message))?;
        }
        if self.area_samples == 0 || self.area_samples > MAX_AREA_SAMPLES {
            return Err(Error::invalid(
                "area-samples",
                self.area_samples,
                format!("must be between 1 and {MAX_AREA_SAMPLES}"),
            ));
        }
        self.object.validate()?;
        for light in &self.lights {
            let position = match light.kind {
                LightKind::Point { position, .. }
                | LightKind::Spot { position, .. }
                | LightKind::Area { position, .. } => position,
                LightKind::Directional { .. } => continue,
            };
            if self.object.contains(position, self.view()) {
                return Err(Error::invalid(
                    "light",
                    light,
                    format!(
                        "the light is inside the {}, where it lights nothing that is seen; \
                         place it outside",
                        self.object.name()
                    ),
                ));
            }
        }
        if self.mesh == MeshKind::Adaptive && matches!(self.object, Object::Ellipsoid { .. }) {
            return Err(Error::invalid(
                "mesh",
                "adaptive",
                "adaptive meshes are for the sphere and the terrain; use --mesh uniform for the ellipsoid",
            ));
        }
        if let Some(c) = self.crease
            && !(0.0..=180.0).contains(&c)
        {
            return Err(Error::invalid(
                "crease",
                c,
                "must be an angle in degrees between 0 and 180 (edges sharper than it keep split normals)",
            ));
        }
        if self.mesh == MeshKind::Adaptive && self.object.is_solid() {
            return Err(Error::invalid(
                "mesh",
                "adaptive",
                "adaptive meshes are for the sphere and the terrain; use --mesh uniform for the cube and the cylinder",
            ));
        }
        let view = self.view();
        view.validate()?;
        if self.object.is_solid()
            && let Some(v) = self.viewer
        {
            return Err(Error::invalid(
                "viewer",
                triple(v),
                "the cube and the cylinder are seen by the orthographic oblique camera (V is the camera direction); drop --viewer",
            ));
        }
        if !view.is_top_down() && !self.object.is_solid() {
            if let Some(v) = self
                .viewer
                .filter(|_| matches!(self.object, Object::Terrain { .. }))
            {
                return Err(Error::invalid(
                    "viewer",
                    triple(v),
                    "the oblique terrain view is orthographic (V is the camera direction); drop --viewer",
                ));
            }
            if let Some(v) = self
                .viewer
                .filter(|_| matches!(self.object, Object::Ellipsoid { .. }))
            {
                return Err(Error::invalid(
                    "viewer",
                    triple(v),
                    "the ellipsoid seen from the side is drawn by the orthographic oblique camera (V is the camera direction); drop --viewer, or view it from straight above",
                ));
            }
        }
        validate_dpi(self.dpi)
    }
}

/// The `--size` check against a given maximum (normally [`max_size`]): 1 to `max` pixels.
pub fn validate_size(size: u32, max: u32) -> Result<(), Error> {
    if size == 0 || size > max {
        return Err(Error::invalid(
            "size",
            size,
            format!(
                "must be between 1 and {max} pixels (the largest image that fits in the available memory at {BYTES_PER_PIXEL} bytes per pixel)"
            ),
        ));
    }
    Ok(())
}

fn triple(v: Vec3) -> String {
    format!("{},{},{}", v.x, v.y, v.z)
}

fn colour(name: &'static str, c: Vec3) -> Result<(), Error> {
    if c.is_finite() && c.min_element() >= 0.0 {
        Ok(())
    } else {
        Err(Error::invalid(
            name,
            triple(c),
            "each channel must be a finite number ≥ 0",
        ))
    }
}

fn strength(name: &'static str, s: f32) -> Result<(), Error> {
    if s.is_finite() && s >= 0.0 {
        Ok(())
    } else {
        Err(Error::invalid(name, s, "must be a finite number ≥ 0"))
    }
}

/// The largest `--size` allowed: half the memory available now, at [`BYTES_PER_PIXEL`], and never
/// more than 32768 (a 4 GiB colour buffer).
pub fn max_size() -> u32 {
    let budget = available_memory_bytes() / 2;
    let side = ((budget / BYTES_PER_PIXEL) as f64).sqrt() as u64;
    side.clamp(1, 32_768) as u32
}

/// `MemAvailable` from `/proc/meminfo`; 4 GiB where that cannot be read.
fn available_memory_bytes() -> u64 {
    std::fs::read_to_string("/proc/meminfo")
        .ok()
        .and_then(|info| {
            info.lines()
                .find_map(|line| line.strip_prefix("MemAvailable:"))
                .and_then(|rest| {
                    rest.trim()
                        .trim_end_matches("kB")
                        .trim()
                        .parse::<u64>()
                        .ok()
                })
        })
        .map_or(4 << 30, |kib| kib * 1024)
}

/// The orthographic framing contract: the unit sphere is centred in a square image of `size`
/// pixels and its silhouette has radius 0.45·size pixels. Pixel (i, j), i to the right and j
/// downwards, is sampled at its centre.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Camera {
    /// Width and height of the image in pixels.
    pub size: u32,
}

impl Camera {
    /// Pixels per world unit: the silhouette radius in pixels.
    pub fn scale(&self) -> f32 {
        0.45 * self.size as f32
    }

    /// Where a world point lands in the image, in pixels (x right, y down; pixel (i, j) spans
    /// [i, i+1] × [j, j+1]).
    pub fn project(&self, p: Vec3) -> Vec2 {
        let half = 0.5 * self.size as f32;
        Vec2::new(half + p.x * self.scale(), half - p.y * self.scale())
    }

    /// The world (x, y) seen at the centre of pixel (i, j):
    /// x = (i + 0.5 − N/2)/(0.45·N), y = (N/2 − j − 0.5)/(0.45·N).
    pub fn pixel_centre(&self, i: u32, j: u32) -> Vec2 {
        let half = 0.5 * self.size as f32;
        Vec2::new(
            (i as f32 + 0.5 - half) / self.scale(),
            (half - j as f32 - 0.5) / self.scale(),
        )
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn default_scene_is_valid() {
        Scene::default().validate().unwrap();
    }

    #[test]
    fn each_object_has_its_default_light() {
        assert_eq!(Scene::of(Object::Sphere), Scene::default());
        let terrain = Object::Terrain {
            preset: TerrainPreset::Crater,
            seed: 1,
        };
        let lit = Scene::of(terrain);
        // North-west and 45° up: the light travels south-east and down.
        let d = lit.light.direction;
        let expected = Vec3::new(0.5, -0.5, -std::f32::consts::FRAC_1_SQRT_2);
        assert!((d - expected).length() < 1e-6, "{d}");
        assert_eq!((lit.object, lit.light.colour), (terrain, Vec3::ONE));
        let cube = Scene::of(Object::Cube { scale: Vec3::ONE });
        assert_eq!(cube.light.direction, -to_sun(70.0, 50.0));
        for scene in [lit, cube] {
            scene.validate().unwrap();
        }
    }

    #[test]
    fn framing_contract() {
        let camera = Camera { size: 100 };
        // The centre pixel straddles the origin; the silhouette is 45 px from the centre.
        assert_eq!(camera.project(Vec3::ZERO), Vec2::new(50.0, 50.0));
        assert_eq!(camera.project(Vec3::X), Vec2::new(95.0, 50.0));
        assert_eq!(camera.project(Vec3::Y), Vec2::new(50.0, 5.0));
        let c = camera.pixel_centre(0, 0);
        assert!((c - Vec2::new(-49.5 / 45.0, 49.5 / 45.0)).length() < 1e-6);
        // project inverts pixel_centre.
        let p = camera.project(c.extend(0.0));
        assert!((p - Vec2::new(0.5, 0.5)).length() < 1e-5);
    }

    #[test]
    fn rejects_each_bad_parameter_by_name() {
        type BreakIt = Box<dyn Fn(&mut Scene)>;
        let cases: Vec<(&str, BreakIt)> = vec![
            ("size", Box::new(|s| s.size = 0)),
            ("size", Box::new(|s| s.size = u32::MAX)),
            ("vertices", Box::new(|s| s.vertices = 4)),
            ("light-dir", Box::new(|s| s.light.direction = Vec3::ZERO)),
            (
                "light-dir",
                Box::new(|s| s.light.direction = Vec3::new(f32::NAN, 0.0, 1.0)),
            ),
            (
                "light-colour",
                Box::new(|s| s.light.colour = Vec3::new(-1.0, 0.0, 0.0)),
            ),
            (
                "colour",
                Box::new(|s| s.material.colour = Vec3::splat(f32::INFINITY)),
            ),
            ("ambient", Box::new(|s| s.material.ambient = -0.1)),
            ("shininess", Box::new(|s| s.material.shininess = f32::NAN)),
            (
                "viewer",
                Box::new(|s| s.viewer = Some(Vec3::new(0.0, 0.0, 0.5))),
            ),
            ("viewer", Box::new(|s| s.viewer = Some(Vec3::Z))),
            ("dpi", Box::new(|s| s.dpi = 0.0)),
        ];
        for (flag, break_it) in cases {
            let mut scene = Scene::default();
            break_it(&mut scene);
            match scene.validate() {
                Err(Error::InvalidParameter { name, .. }) => assert_eq!(name, flag),
                other => panic!("expected an error for --{flag}, got {other:?}"),
            }
        }
    }
}
