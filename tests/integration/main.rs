//! Integration tests: one binary, a module per topic.

mod accuracy;
mod cli;
mod diagrams;
mod edges;
mod figures;
mod grazing;
mod highlight;
mod properties;
mod raster;
mod reference;
mod tradeoff;
