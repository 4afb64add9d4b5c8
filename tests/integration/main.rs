//! Integration tests: one binary, a module per topic.

mod accuracy;
mod cli;
mod raster;
mod tradeoff;
