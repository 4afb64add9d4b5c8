//! Integration tests: one binary, a module per topic.

mod accuracy;
mod cli;
mod cli_objects;
mod diagrams;
mod edges;
mod figures;
mod formats;
mod golden;
mod grazing;
mod highlight;
mod layers;
mod lecturer;
mod light_types;
mod objects;
mod oblique;
mod panels;
mod properties;
mod raster;
mod reference;
mod safety;
mod serve;
mod simd;
mod solids;
mod support;
mod tradeoff;
mod views;
