//! Integration tests: one binary, a module per topic.

mod accuracy;
mod cli;
mod cli_objects;
mod diagrams;
mod edges;
mod figures;
mod formats;
mod grazing;
mod highlight;
mod light_types;
mod objects;
mod oblique;
mod properties;
mod raster;
mod reference;
mod support;
mod tradeoff;
