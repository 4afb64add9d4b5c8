//! The diagrams against the shading code: an arrow's tip is the vector the shading uses
//! (`reflect`), a printed factor is its `diffuse_factor`/`specular_factor` (moved from
//! `tests/integration/diagrams.rs`: the shading functions are private).

use crate::diagram::draw::{BLUE, VERMILLION};
use crate::diagram::{self, Drawing, Options, Shape};
use crate::shading::phong::{diffuse_factor, reflect, specular_factor};
use crate::tiny_skia::Pixmap;
use glam::{Vec2, Vec3};
fn options(size: u32) -> Options {
    Options {
        size,
        ..Options::default()
    }
}

fn arrow<'a>(d: &'a Drawing, name: &str) -> &'a diagram::ArrowRecord {
    d.arrows
        .iter()
        .find(|a| a.name == name)
        .expect("arrow drawn")
}

fn texts(d: &Drawing) -> Vec<String> {
    let text = |s: &Shape| match s {
        Shape::Text { line, .. } => Some(line.text.clone()),
        _ => None,
    };
    d.items.iter().filter_map(|i| text(&i.shape)).collect()
}

/// Whether pixel `q` is within 40 of `colour` in every channel and nearly opaque.
fn is_colour(p: &Pixmap, q: Vec2, colour: [u8; 4]) -> bool {
    let c = p.pixel(q.x as u32, q.y as u32).unwrap().demultiply();
    let rgb = [c.red(), c.green(), c.blue()];
    c.alpha() > 200 && rgb.iter().zip(colour).all(|(&a, b)| a.abs_diff(b) < 40)
}

/// How far along the ray from `tail` in direction `dir` the ink reaches (within `max`): the
/// last pixel that is not the white background (by more than 24 in some channel).
fn ink_reach(p: &Pixmap, tail: Vec2, dir: Vec2, max: f32) -> f32 {
    let mut reach = 0.0;
    let mut t = 0.0;
    while t <= max {
        let q = tail + t * dir;
        let c = p.pixel(q.x as u32, q.y as u32).unwrap().demultiply();
        if [c.red(), c.green(), c.blue()].iter().any(|&v| v < 231) {
            reach = t;
        }
        t += 0.25;
    }
    reach
}

#[test]
fn arrow_tips_are_the_projected_vectors() {
    let size = 256;
    // Not 90°: there L runs along the surface line, whose ink continues past the tip.
    for theta in [0.0f32, 30.0, 45.0, 60.0, 120.0] {
        let d = diagram::diffuse::figure(&[theta], &options(size)).unwrap();
        let pixmap = d.to_pixmap().unwrap();
        let t = theta.to_radians();
        // L = (−sin θ, cos θ) in the diagram plane (y up), i.e. (−sin θ, −cos θ) on screen.
        for (name, colour, v) in [
            ("N", BLUE, Vec2::new(0.0, -1.0)),
            ("L", VERMILLION, Vec2::new(-t.sin(), -t.cos())),
        ] {
            let a = arrow(&d, name);
            let drawn = a.tip - a.tail;
            // Unit vectors are drawn 0.4 panels long, 0.3 when the figure also reaches below.
            let unit = if theta > 90.0 { 0.3 } else { 0.4 } * size as f32;
            assert!(
                (drawn - unit * v).length() < 1e-3,
                "{name} at {theta}°: {drawn}"
            );
            // The shaft is the arrow's colour (at θ = 0 N lies under L)...
            let hidden = name == "N" && theta == 0.0;
            let mid = a.tail + 0.75 * unit * v; // beyond the θ arc, before the head
            let c = pixmap.pixel(mid.x as u32, mid.y as u32).unwrap();
            assert!(
                hidden || is_colour(&pixmap, mid, colour),
                "{name} at {theta}°: {c:?}"
            );
            // ...and the ink ends at the tip, the head's apex (sampled at pixel corners: 1 px).
            let reach = ink_reach(&pixmap, a.tail, v, unit + 3.0);
            assert!(
                (reach - unit).abs() <= 1.0,
                "{name} at {theta}°: ink to {reach}, tip {unit}"
            );
        }
    }
    // Specular: R is the shading code's reflect(−L, N), drawn at the same scale.
    let d = diagram::specular::figure(45.0, 20.0, &[32.0], &options(size)).unwrap();
    let l = Vec3::new(-(45f32.to_radians().sin()), 45f32.to_radians().cos(), 0.0);
    let r = reflect(-l, Vec3::Y);
    let a = arrow(&d, "R");
    let expected = 0.4 * size as f32 * Vec2::new(r.x, -r.y);
    assert!((a.tip - a.tail - expected).length() < 1e-3);
}

#[test]
fn printed_factors_are_the_shading_codes_values() {
    for theta in [0.0f32, 10.0, 45.0, 60.0, 90.0, 135.0] {
        let d = diagram::diffuse::figure(&[theta], &options(160)).unwrap();
        let t = theta.to_radians();
        let l = Vec3::new(-t.sin(), t.cos(), 0.0);
        let f = diffuse_factor(Vec3::Y, l);
        let line = format!("diffuse = max(N·L, 0) = {}", diagram::format_factor(f));
        assert!(
            texts(&d).contains(&line),
            "{theta}°: {:?} lacks {line}",
            texts(&d)
        );
    }
    assert!(
        texts(&diagram::diffuse::figure(&[45.0], &options(160)).unwrap())
            .contains(&"θ = 45°, N·L = 0.71".to_string())
    );
    for shininess in [1.0f32, 8.0, 32.0, 128.0] {
        let d = diagram::specular::figure(30.0, 10.0, &[shininess], &options(160)).unwrap();
        let (l, v) = (
            Vec3::new(-0.5, 0.75f32.sqrt(), 0.0),
            Vec3::new(10f32.to_radians().sin(), 10f32.to_radians().cos(), 0.0),
        );
        let f = specular_factor(Vec3::Y, l, v, shininess);
        let value = format!("= {}", diagram::format_factor(f));
        let found = texts(&d)
            .iter()
            .any(|s| s.starts_with("specular") && s.ends_with(&value));
        assert!(
            found,
            "shininess {shininess}: {:?} lacks {value}",
            texts(&d)
        );
    }
}
