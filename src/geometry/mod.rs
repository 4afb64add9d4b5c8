//! The analytic surfaces the figures show, and how they are sampled.
//!
//! A surface here is exact: [`sphere::lift_from_map`] lifts a sample point onto it and
//! [`sphere::normal`] gives its true normal. The mesh is built from samples of it and is only ever
//! an approximation; the analytic shading mode uses the surface itself.

pub mod adaptive;
pub mod solid;
pub mod sphere;
pub mod terrain;
pub mod view;

pub use sphere::sphere_mesh;
