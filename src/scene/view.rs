//! Where the oblique camera looks from (`--elevation`, `--azimuth`), as data with its checks.
//! The camera's basis and framing are `crate::geometry::view`'s.

use crate::Error;

/// The default `--elevation`: straight down, the top-down hillshade map.
pub const DEFAULT_ELEVATION_DEG: f32 = 90.0;
/// The default `--azimuth`: the camera in the south, so north is up the image.
pub const DEFAULT_AZIMUTH_DEG: f32 = 180.0;

/// The solids' default view: three faces of the cube and the cylinder's top cap in sight.
pub const SOLID_VIEW: View = View {
    elevation: 30.0,
    azimuth: 35.0,
};

/// Where the orthographic camera looks at the terrain from, in degrees.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct View {
    /// Above the horizon, (0, 90]; 90 is straight down.
    pub elevation: f32,
    /// Clockwise from north (+y), any finite angle (taken modulo 360).
    pub azimuth: f32,
}

impl Default for View {
    fn default() -> Self {
        View {
            elevation: DEFAULT_ELEVATION_DEG,
            azimuth: DEFAULT_AZIMUTH_DEG,
        }
    }
}

impl View {
    /// Whether this is the top-down map (elevation 90, north up), drawn without a depth test.
    pub fn is_top_down(&self) -> bool {
        self.elevation == DEFAULT_ELEVATION_DEG
            && self.azimuth.rem_euclid(360.0) == DEFAULT_AZIMUTH_DEG
    }

    /// Checks `--elevation` (in (0, 90]) and `--azimuth` (finite).
    pub fn validate(&self) -> Result<(), Error> {
        if !(self.elevation > 0.0 && self.elevation <= 90.0) {
            return Err(Error::invalid(
                "elevation",
                self.elevation,
                "must be above the horizon and at most straight down: 0 < elevation ≤ 90 degrees",
            ));
        }
        if !self.azimuth.is_finite() {
            return Err(Error::invalid(
                "azimuth",
                self.azimuth,
                "must be a finite angle in degrees (clockwise from north, taken modulo 360)",
            ));
        }
        Ok(())
    }
}
