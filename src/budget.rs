//! Memory: what a whole figure needs at peak, estimated from its panels before anything is
//! allocated, and what this process may use (available memory, its cgroup's limit, its
//! address-space limit). A figure that does not fit is refused with one line, instead of
//! running for minutes and then aborting.
//!
//! The estimate is an upper bound on the heap's peak, checked on small figures by
//! `tests/memory_peak.rs` (a counting allocator).

use crate::Error;
use crate::figure::{Figure, Overlays};
use crate::scene::Scene;

/// Bytes a rendered panel keeps per pixel until the sheet is composed: its RGBA pixmap.
pub const PANEL_BYTES_PER_PIXEL: u64 = 4;
/// Bytes per pixel a panel needs only while it renders: the silhouette mask (1), depth or
/// band buffers (4 for the oblique view's depth buffer) and headroom for tiny-skia's fill.
pub const RENDER_BYTES_PER_PIXEL: u64 = 8;
/// Bytes per pixel of the composed sheet: its pixmap (4) plus the PNG bytes in memory before
/// they are written (at most about 4 for an incompressible image, and a `Vec` may hold twice
/// what it uses while it grows).
pub const SHEET_BYTES_PER_PIXEL: u64 = 12;
/// Bytes per mesh vertex while a panel renders (positions, normals, the triangulation, the
/// regions and their bins), generously.
pub const BYTES_PER_VERTEX: u64 = 1024;
/// Bytes per mesh vertex of the oblique view (the mesh lifted into 3D, its triangles ordered by
/// depth or its depth planes, the outline's union): the heap's peak measured 1.0–1.3 KB a
/// vertex at 64 px (1,000 to 5,000 vertices, `tests/memory_peak.rs`), against about 0.2–0.35 KB
/// for the top-down views.
pub const OBLIQUE_BYTES_PER_VERTEX: u64 = 2048;
/// Bytes per mesh vertex more when the mesh is drawn over the panel (`--wireframe`,
/// `--normals`): tiny-skia's stroked paths of every edge. Measured at about 6.6 KB per vertex
/// (`tests/memory_peak.rs`).
pub const OVERLAY_BYTES_PER_VERTEX: u64 = 8192;
/// Fixed overhead of one run: fonts, glyph caches, thread pools.
pub const BASE_BYTES: u64 = 16 << 20;

/// The figure's peak heap use, in bytes, when rendered with `threads` threads and encoded as a
/// PNG: every panel's pixmap (they are all kept until the sheet is composed), the working
/// buffers of as many panels as render at once, and the sheet with its PNG bytes.
pub fn figure_bytes(figure: &Figure, threads: usize) -> Result<u64, Error> {
    let grid = figure.grid()?;
    let panel_pixels = grid.panel as u64 * grid.panel as u64;
    let count = figure.panels.len() as u64;
    let largest_mesh = figure
        .panels
        .iter()
        .map(|p| {
            let overlays = p.overlays.unwrap_or(figure.overlays);
            mesh_bytes(&p.scene, overlays.wireframe || overlays.normals.is_some())
        })
        .max()
        .unwrap_or(0);
    let at_once = count.min(threads.max(1) as u64);
    let sheet = grid.width as u64 * grid.height as u64;
    Ok(BASE_BYTES
        + count * panel_pixels * PANEL_BYTES_PER_PIXEL
        + at_once * (panel_pixels * RENDER_BYTES_PER_PIXEL + largest_mesh)
        + sheet * SHEET_BYTES_PER_PIXEL)
}

/// One scene rendered alone (`render`) with `overlays` and encoded: its pixmap, working
/// buffers and PNG bytes.
pub fn scene_bytes(scene: &Scene, overlays: Overlays) -> u64 {
    let pixels = scene.size as u64 * scene.size as u64;
    BASE_BYTES
        + pixels * (RENDER_BYTES_PER_PIXEL + SHEET_BYTES_PER_PIXEL)
        + mesh_bytes(scene, overlays.wireframe || overlays.normals.is_some())
}

/// A scene's mesh while it renders, at `--vertices` (the analytic mode needs none, but its
/// overlays may still draw the mesh, so it is counted; the analytic oblique view also meshes about
/// one vertex per 2 × 2 pixels for its depth test, counted beside it), with the overlay's paths
/// if `drawn` (the overlays draw the scene's own mesh).
fn mesh_bytes(scene: &Scene, drawn: bool) -> u64 {
    let overlay = if drawn { OVERLAY_BYTES_PER_VERTEX } else { 0 };
    scene.vertices as u64 * (bytes_per_vertex(scene) + overlay) + dense_mesh_bytes(scene)
}

/// Bytes per vertex of a scene's own mesh while it renders: more for the oblique view.
fn bytes_per_vertex(scene: &Scene) -> u64 {
    if crate::oblique::is_oblique(scene) {
        OBLIQUE_BYTES_PER_VERTEX
    } else {
        BYTES_PER_VERTEX
    }
}

/// Bytes per vertex of the analytic oblique view's dense depth mesh (its sample grid, the
/// triangulation, the lifted mesh and its regions): the heap's peak measured 1.13 KB a vertex
/// at 256 px (16,384 vertices, `tests/memory_peak.rs`), the process's peak RSS about 0.8 KB at
/// 2048 px (1,048,576 vertices, 900 MB).
pub const DENSE_BYTES_PER_VERTEX: u64 = 1536;

/// The analytic oblique view's dense depth mesh, if `scene` draws one.
fn dense_mesh_bytes(scene: &Scene) -> u64 {
    if scene.shading == crate::ShadingMode::Analytic && crate::oblique::is_oblique(scene) {
        crate::oblique::analytic_depth_vertices(scene.size) as u64 * DENSE_BYTES_PER_VERTEX
    } else {
        0
    }
}

/// Bytes per pixel of a `tradeoff` run: the frames, the float colours of the reference and of
/// each mode (12 B each) and the masks. Its peak RSS measured 36 B per pixel at 1024 px.
pub const TRADEOFF_BYTES_PER_PIXEL: u64 = 64;

/// A `tradeoff` measurement of `scene` (one frame at a time, the reference kept; the reference
/// is the analytic render, whose oblique view meshes densely).
pub fn tradeoff_bytes(scene: &Scene, largest_mesh: u32) -> u64 {
    let pixels = scene.size as u64 * scene.size as u64;
    let reference = dense_mesh_bytes(&Scene {
        shading: crate::ShadingMode::Analytic,
        ..scene.clone()
    });
    BASE_BYTES
        + pixels * TRADEOFF_BYTES_PER_PIXEL
        + largest_mesh as u64 * bytes_per_vertex(scene)
        + reference
}

/// How much memory this process may still use, and which limit that is.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Available {
    /// Bytes.
    pub bytes: u64,
    /// The limit that sets it: `available memory`, `the cgroup's memory.max` or `the
    /// address-space limit (ulimit -v)`.
    pub limit: &'static str,
}

/// The tightest of: `MemAvailable` (/proc/meminfo), the cgroup's `memory.max` less what the
/// cgroup uses, and the address-space limit (`RLIMIT_AS`) less the address space in use. Where
/// none can be read, 4 GiB.
pub fn available() -> Available {
    let mut best = Available {
        bytes: 4 << 30,
        limit: "memory (assumed, /proc/meminfo unreadable)",
    };
    let mut consider = |bytes: Option<u64>, limit: &'static str, first: bool| {
        if let Some(bytes) = bytes
            && (first || bytes < best.bytes)
        {
            best = Available { bytes, limit };
        }
    };
    consider(meminfo_available(), "available memory (MemAvailable)", true);
    consider(cgroup_room(), "the cgroup's memory.max", false);
    consider(
        address_space_room(),
        "the address-space limit (ulimit -v)",
        false,
    );
    best
}

fn meminfo_available() -> Option<u64> {
    let info = std::fs::read_to_string("/proc/meminfo").ok()?;
    kib_field(&info, "MemAvailable:")
}

/// `field:   1234 kB` as bytes.
fn kib_field(text: &str, field: &str) -> Option<u64> {
    let rest = text.lines().find_map(|l| l.strip_prefix(field))?;
    let kib: u64 = rest.trim().trim_end_matches("kB").trim().parse().ok()?;
    Some(kib * 1024)
}

/// cgroup v2 (`memory.max` − `memory.current` of this process's cgroup) or v1
/// (`memory.limit_in_bytes` − `memory.usage_in_bytes`); `None` when unlimited or unreadable.
fn cgroup_room() -> Option<u64> {
    let groups = std::fs::read_to_string("/proc/self/cgroup").ok()?;
    let read =
        |path: String| -> Option<u64> { std::fs::read_to_string(path).ok()?.trim().parse().ok() };
    for line in groups.lines() {
        let mut parts = line.splitn(3, ':');
        let (_, controllers, path) = (parts.next()?, parts.next()?, parts.next()?);
        if controllers.is_empty() {
            let dir = format!("/sys/fs/cgroup{path}");
            if let Some(max) = read(format!("{dir}/memory.max")) {
                let used = read(format!("{dir}/memory.current")).unwrap_or(0);
                return Some(max.saturating_sub(used));
            }
        } else if controllers.split(',').any(|c| c == "memory") {
            let dir = format!("/sys/fs/cgroup/memory{path}");
            if let Some(max) = read(format!("{dir}/memory.limit_in_bytes")) {
                // v1 reports "no limit" as a huge number.
                if max < 1 << 60 {
                    let used = read(format!("{dir}/memory.usage_in_bytes")).unwrap_or(0);
                    return Some(max.saturating_sub(used));
                }
            }
        }
    }
    None
}

/// `RLIMIT_AS` less the address space mapped now (`VmSize`); `None` when unlimited.
fn address_space_room() -> Option<u64> {
    let limit = rustix::process::getrlimit(rustix::process::Resource::As).current?;
    let status = std::fs::read_to_string("/proc/self/status").ok();
    let used = status
        .as_deref()
        .and_then(|s| kib_field(s, "VmSize:"))
        .unwrap_or(0);
    Some(limit.saturating_sub(used))
}

/// Refuses `need` bytes if they do not fit in what is [`available`], naming `flag` (the flag
/// the user gave that sets the size) and `value`, and saying what the figure is.
pub fn check(
    need: u64,
    flag: &'static str,
    value: impl std::fmt::Display,
    what: &str,
) -> Result<(), Error> {
    let room = available();
    if need <= room.bytes {
        return Ok(());
    }
    Err(Error::invalid(
        flag,
        value,
        format!(
            "{what} needs about {} of memory, but {} leaves {}; give a smaller size or fewer panels",
            gib(need),
            room.limit,
            gib(room.bytes)
        ),
    ))
}

/// Refuses a figure that does not fit ([`figure_bytes`] against [`available`]); the message
/// names `--size` (or `flag`, where the panel size came from another flag).
pub fn check_figure(
    figure: &Figure,
    threads: usize,
    flag: &'static str,
    value: Option<String>,
) -> Result<(), Error> {
    let need = figure_bytes(figure, threads)?;
    let grid = figure.grid()?;
    let what = format!(
        "the figure ({} panel{} of {}×{} px, {}×{} px in all)",
        figure.panels.len(),
        if figure.panels.len() == 1 { "" } else { "s" },
        grid.panel,
        grid.panel,
        grid.width,
        grid.height
    );
    check(need, flag, value.unwrap_or(grid.panel.to_string()), &what)
}

/// Refuses one scene rendered alone that does not fit ([`scene_bytes`]).
pub fn check_scene(scene: &Scene, overlays: Overlays) -> Result<(), Error> {
    let what = format!("a {}×{} px image", scene.size, scene.size);
    check(scene_bytes(scene, overlays), "size", scene.size, &what)
}

fn gib(bytes: u64) -> String {
    format!("{:.2} GiB", bytes as f64 / (1u64 << 30) as f64)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_limits_are_read_and_the_tightest_wins() {
        let room = available();
        assert!(room.bytes > 0, "{room:?}");
        if let Some(mem) = meminfo_available() {
            assert!(room.bytes <= mem);
        }
        assert_eq!(kib_field("VmSize:\t  2048 kB\n", "VmSize:"), Some(2 << 20));
    }

    #[test]
    fn a_figure_needs_more_than_its_pixels() {
        let scene = Scene {
            size: 64,
            ..Scene::default()
        };
        let layout = crate::figure::Layout {
            size: crate::figure::PanelSize::Pixels(64),
            columns: None,
            dpi: 300.0,
            caption_pt: 9.0,
        };
        let one = crate::figure::compare(
            &scene,
            &[crate::ShadingMode::Phong],
            layout,
            Default::default(),
        );
        let three = crate::figure::compare(
            &scene,
            &crate::ShadingMode::ALL[..3],
            layout,
            Default::default(),
        );
        let (a, b) = (
            figure_bytes(&one, 2).unwrap(),
            figure_bytes(&three, 2).unwrap(),
        );
        assert!(a > 64 * 64 * 4 && b > a, "{a} {b}");
        assert!(check(u64::MAX, "size", 1, "x").is_err());
    }
}
