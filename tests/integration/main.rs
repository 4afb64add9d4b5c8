//! Integration tests: one binary, a module per topic.

mod accuracy;
mod api;
mod cli;
mod cli_objects;
mod diagrams;
mod ellipsoid_views;
mod figures;
mod formats;
mod golden;
mod highlight;
mod layers;
mod lecturer;
mod light_types;
mod panels;
mod raster;
mod readme;
mod reference;
mod safety;
mod serve;
mod simd;
mod solids;
mod support;
mod tradeoff;
mod views;
