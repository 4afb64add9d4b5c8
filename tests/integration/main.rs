//! Integration tests: one binary, a module per topic.

mod accuracy;
mod cli;
mod diagrams;
mod figures;
mod raster;
