//! The oblique terrain view: the terrain seen from `--elevation`/`--azimuth`, where triangles hide
//! one another.
//!
//! Lighting stays in world space: colours, normals and surface points are computed on the world
//! mesh exactly as for the top-down map, with V the camera direction. Only rasterising happens in
//! view space ([`ViewTransform`]). Hidden surfaces:
//!
//! * flat: the triangles in an exact back-to-front order ([`depth::back_to_front`]), filled over
//!   one another, so it works with any fill, including path fills;
//! * Gouraud and Phong: a depth buffer in the per-pixel pass ([`depth::draw_depth`]);
//! * analytic: the same depth buffer on a dense mesh (about one vertex per 2 × 2 pixels of the
//!   image, at least [`MIN_ANALYTIC_VERTICES`]) finds the surface point seen at each pixel
//!   (interpolated (x, y)); the exact height h(x, y) and the exact gradient normal are then
//!   evaluated at that (x, y). Where the dense mesh and h differ by less than its sampling error
//!   the pixel may show the point next door; occlusion edges are the dense mesh's.
//!
//! The outline is the union of the projected triangles ([`depth::union_mask`]); the fringe
//! pixels it touches outside every triangle take a drawn neighbour's colour
//! ([`depth::fill_fringe`]).

use std::time::Instant;

use glam::{DVec2, Vec3};

use crate::frame::StageTimes;
use crate::geometry::terrain::{self, Terrain};
use crate::geometry::view::ViewTransform;
use crate::raster::per_pixel::Planes;
use crate::raster::{self, PixelProgram, Region, depth};
use crate::shading::Shader;
use crate::triangulate::{self, Mesh};
use crate::{Error, Scene, ShadingMode, object};

/// The fewest vertices of the analytic mode's dense depth mesh.
pub const MIN_ANALYTIC_VERTICES: u32 = 4096;

/// The vertices of the analytic mode's dense depth mesh at `size` px: about one per 2 × 2
/// pixels.
pub(crate) fn analytic_depth_vertices(size: u32) -> u32 {
    (size * size / 4).max(MIN_ANALYTIC_VERTICES)
}

/// The mesh a scene's oblique view draws, in world space, with face and (unless flat) vertex
/// normals: the scene's own mesh, or for the analytic mode the dense depth mesh.
#[cfg(test)]
pub fn oblique_mesh(scene: &Scene, shader: &Shader) -> Result<(Mesh, Vec<Vec3>, Vec<Vec3>), Error> {
    timed_oblique_mesh(scene, shader, &mut StageTimes::default())
}

/// The mesh a scene's oblique view draws, in world space, with face and (unless flat) vertex
/// normals (`oblique_mesh` in the tests), timing its stages into `times` (the dense mesh of the
/// analytic mode counts as triangulation; it has no normals).
pub(crate) fn timed_oblique_mesh(
    scene: &Scene,
    shader: &Shader,
    times: &mut StageTimes,
) -> Result<(Mesh, Vec<Vec3>, Vec<Vec3>), Error> {
    if scene.shading == ShadingMode::Analytic {
        let start = Instant::now();
        let t = terrain_of(scene)?;
        let n = analytic_depth_vertices(scene.size);
        let mesh = triangulate::triangulate(&terrain::grid_samples(n), |p| t.point(p))?;
        times.triangulate = start.elapsed();
        return Ok((mesh, Vec::new(), Vec::new()));
    }
    object::timed_world_mesh(scene, shader, times)
}

fn terrain_of(scene: &Scene) -> Result<Terrain, Error> {
    object::terrain_of(&scene.object).ok_or_else(|| {
        Error::invalid(
            "elevation",
            scene.view().elevation,
            "an oblique view is for --object terrain",
        )
    })
}

/// The view's regions (one per triangle, no skirts) and each vertex's view depth.
pub fn view_regions(scene: &Scene, mesh: &Mesh) -> Result<(Vec<Region>, Vec<f32>), Error> {
    let transform = ViewTransform::of_terrain(scene.view(), &terrain_of(scene)?);
    Ok(project(scene.camera(), mesh, &transform))
}

/// Each triangle of a world mesh as a screen region through `transform` (no skirts), and each
/// vertex's view depth (larger is nearer).
pub(crate) fn project(
    camera: crate::Camera,
    mesh: &Mesh,
    transform: &ViewTransform,
) -> (Vec<Region>, Vec<f32>) {
    let view: Vec<Vec3> = mesh.positions.iter().map(|&p| transform.apply(p)).collect();
    let regions = (0..mesh.num_triangles())
        .map(|t| Region {
            corners: mesh.triangles[t].map(|v| camera.project(view[v as usize])),
            triangle: t,
            carriers: mesh.triangles[t],
        })
        .collect();
    (regions, view.iter().map(|v| v.z).collect())
}

/// Phong shading in the oblique view: the world normals and world surface point interpolated.
pub struct ObliquePhong<'a> {
    /// The world mesh.
    pub mesh: &'a Mesh,
    /// One averaged unit normal per vertex.
    pub vertex_normals: &'a [Vec3],
    /// The lighting (V = the camera direction).
    pub shader: &'a Shader,
}

impl PixelProgram for ObliquePhong<'_> {
    type Setup = Planes<6>;
    fn setup(&self, region: &Region) -> Option<Planes<6>> {
        let values = region.carriers.map(|v| {
            let (n, p) = (
                self.vertex_normals[v as usize],
                self.mesh.positions[v as usize],
            );
            [n.x, n.y, n.z, p.x, p.y, p.z]
        });
        Planes::new(region.corners, values)
    }
    fn colour(&self, planes: &Planes<6>, i: u32, j: u32) -> Vec3 {
        let [nx, ny, nz, x, y, z] = planes.at(glam::Vec2::new(i as f32 + 0.5, j as f32 + 0.5));
        let normal = Vec3::new(nx, ny, nz).normalize_or(Vec3::Z);
        self.shader.shade(Vec3::new(x, y, z), normal)
    }
    fn pixel(&self, planes: &Planes<6>, i: u32, j: u32) -> [u8; 3] {
        self.shader.encode(self.colour(planes, i, j))
    }
}

/// The world (x, y) of the surface point a pixel sees, interpolated on the mesh; `colour` gives
/// the point itself (x, y, mesh z).
pub struct SeenPoint<'a> {
    /// The world mesh.
    pub mesh: &'a Mesh,
}

impl PixelProgram for SeenPoint<'_> {
    type Setup = Planes<3>;
    fn setup(&self, region: &Region) -> Option<Planes<3>> {
        let values = region
            .carriers
            .map(|v| self.mesh.positions[v as usize].to_array());
        Planes::new(region.corners, values)
    }
    fn colour(&self, planes: &Planes<3>, i: u32, j: u32) -> Vec3 {
        Vec3::from_array(planes.at(glam::Vec2::new(i as f32 + 0.5, j as f32 + 0.5)))
    }
    fn pixel(&self, _: &Planes<3>, _: u32, _: u32) -> [u8; 3] {
        [0; 3]
    }
}

/// The analytic mode: the exact height and normal at the (x, y) the dense mesh's depth test
/// found, drawn through the depth buffer ([`ObliqueRaster::draw_depth`], or its float pass).
pub(crate) struct ExactTerrain<'a> {
    seen: SeenPoint<'a>,
    terrain: Terrain,
    shader: &'a Shader,
}

impl<'a> ExactTerrain<'a> {
    /// The analytic program of the scene's terrain on `mesh`, its dense depth mesh.
    pub(crate) fn new(scene: &Scene, mesh: &'a Mesh, shader: &'a Shader) -> Result<Self, Error> {
        Ok(ExactTerrain {
            seen: SeenPoint { mesh },
            terrain: terrain_of(scene)?,
            shader,
        })
    }
}

impl PixelProgram for ExactTerrain<'_> {
    type Setup = Planes<3>;
    fn setup(&self, region: &Region) -> Option<Planes<3>> {
        self.seen.setup(region)
    }
    fn colour(&self, planes: &Planes<3>, i: u32, j: u32) -> Vec3 {
        let p = self.seen.colour(planes, i, j).truncate().as_dvec2();
        let p = p.clamp(DVec2::NEG_ONE, DVec2::ONE);
        let (point, normal) = self.terrain.surface(p);
        self.shader.shade(point, normal)
    }
    fn pixel(&self, planes: &Planes<3>, i: u32, j: u32) -> [u8; 3] {
        self.shader.encode(self.colour(planes, i, j))
    }
}

/// The world surface point seen at each pixel (row-major, `None` outside the terrain), by the
/// depth test on the mesh the scene's mode draws: for checking hidden surfaces.
#[cfg(test)]
pub fn seen_points(scene: &Scene) -> Result<Vec<Option<Vec3>>, Error> {
    let shader = Shader::new(scene);
    let (mesh, _, _) = oblique_mesh(scene, &shader)?;
    let (regions, depths) = view_regions(scene, &mesh)?;
    let points = depth::shade_float_depth(
        scene.camera(),
        &regions,
        &depths,
        &SeenPoint { mesh: &mesh },
    );
    Ok(points
        .into_iter()
        .map(|p| p.is_finite().then_some(p))
        .collect())
}

/// The oblique view's rasteriser: the mesh's triangles in view space (regions) and their depths.
pub(crate) struct ObliqueRaster {
    regions: Vec<Region>,
    depths: Vec<f32>,
}

impl ObliqueRaster {
    /// Projects `mesh` (the world mesh) into the scene's view.
    pub(crate) fn new(scene: &Scene, mesh: &Mesh) -> Result<Self, Error> {
        let (regions, depths) = view_regions(scene, mesh)?;
        Ok(ObliqueRaster { regions, depths })
    }

    /// Flat: the triangles in an exact back-to-front order, filled over one another.
    pub(crate) fn draw_flat(
        &self,
        pixmap: &mut tiny_skia::Pixmap,
        scene: &Scene,
        mesh: &Mesh,
        colours: &[Vec3],
        shader: &Shader,
    ) {
        let order = depth::back_to_front(mesh, scene.view().horizontal());
        self.draw_flat_in(pixmap, &order, colours, shader);
    }

    /// A mesh from `transform`'s camera: its regions and depths.
    pub(crate) fn through(camera: crate::Camera, mesh: &Mesh, transform: &ViewTransform) -> Self {
        let (regions, depths) = project(camera, mesh, transform);
        ObliqueRaster { regions, depths }
    }

    /// Flat fills in the given order of triangles (far to near), over one another.
    pub(crate) fn draw_flat_in(
        &self,
        pixmap: &mut tiny_skia::Pixmap,
        order: &[usize],
        colours: &[Vec3],
        shader: &Shader,
    ) {
        let ordered: Vec<Region> = order.iter().map(|&t| self.regions[t]).collect();
        raster::draw_flat_regions(pixmap, &ordered, colours, shader);
    }

    /// Each vertex's view depth (larger is nearer).
    pub(crate) fn depths(&self) -> &[f32] {
        &self.depths
    }

    /// A per-pixel program (Gouraud's colours, Phong's world normals and points) through the
    /// depth buffer.
    pub(crate) fn draw_depth<P: PixelProgram>(&self, pixmap: &mut tiny_skia::Pixmap, program: &P) {
        depth::draw_depth(pixmap, &self.regions, &self.depths, program);
    }

    /// [`ObliqueRaster::draw_depth`]'s colours before rounding (the float pass).
    pub(crate) fn shade_float<P: PixelProgram>(
        &self,
        camera: crate::Camera,
        program: &P,
    ) -> Vec<Vec3> {
        depth::shade_float_depth(camera, &self.regions, &self.depths, program)
    }

    /// The union of the projected triangles, after giving its fringe pixels a drawn neighbour's
    /// colour.
    pub(crate) fn outline(
        &self,
        pixmap: &mut tiny_skia::Pixmap,
        camera: crate::Camera,
    ) -> Result<tiny_skia::Mask, Error> {
        let mask = depth::union_mask(camera, &self.regions)?;
        depth::fill_fringe(pixmap, &mask);
        Ok(mask)
    }
}

/// Whether a scene is drawn by an oblique camera: a terrain seen other than straight down, or
/// the cube or the cylinder ([`crate::solid`]), always.
pub fn is_oblique(scene: &Scene) -> bool {
    scene.object.solid().is_some()
        || (!scene.view().is_top_down() && matches!(scene.object, object::Object::Terrain { .. }))
}
