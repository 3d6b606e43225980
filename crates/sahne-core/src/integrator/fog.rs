//! Constant fog (an addition for POV-Ray's `fog`, read by the Whitted integrator): light that
//! crosses a distance `d` of fog keeps the fraction `k = max(exp(-d / distance), transmit)`,
//! filtered by the fog's colour as much as `filter` says, and the fog's colour fills the rest:
//! `C' = k C (1 - filter + filter F) + (1 - k) F`. A ray that leaves the scene has crossed an
//! infinite distance (`k = transmit`). These are POV-Ray 3.7's results, checked value by value
//! against its pictures of a box in fog for filter 0, 0.5 and 1 and transmit 0 and 0.3.

use crate::math::Rgb;

/// A uniform fog filling the whole scene.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Fog {
    /// F, the colour of the fog.
    pub color: Rgb,
    /// The distance over which light falls to 1/e (scene units, > 0).
    pub distance: f32,
    /// How much of the light that passes is tinted by the fog's colour, in [0, 1].
    pub filter: f32,
    /// The least fraction of light that passes, however far, in [0, 1].
    pub transmit: f32,
}

impl Fog {
    /// The colour `c` seen at distance `d` through the fog (`f32::INFINITY`: a ray that hit
    /// nothing).
    #[inline]
    pub fn apply(&self, c: Rgb, d: f32) -> Rgb {
        let k = (-d / self.distance).exp().max(self.transmit);
        let pass = Rgb::splat(1.0 - self.filter) + self.color * self.filter;
        c * pass * k + self.color * (1.0 - k)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn fog(filter: f32, transmit: f32) -> Fog {
        Fog { color: Rgb::new(0.3, 0.5, 0.2), distance: 10.0, filter, transmit }
    }

    #[test]
    fn fog_matches_povray_at_one_distance_for_each_filter() {
        // POV-Ray 3.7's linear values for a surface of colour (1, 0.2, 0.6) at distance 10
        let c = Rgb::new(1.0, 0.2, 0.6);
        for (f, want) in [
            (0.0, [0.5583, 0.3916, 0.3467]),
            (0.5, [0.4287, 0.3712, 0.2582]),
            (1.0, [0.3005, 0.3515, 0.1714]),
        ] {
            let got = fog(f, 0.0).apply(c, 10.0);
            for (g, w) in [got.r, got.g, got.b].iter().zip(want) {
                assert!((g - w).abs() < 0.005, "filter {f}: {got:?}");
            }
        }
    }

    #[test]
    fn far_away_is_the_fog_colour_unless_some_light_is_transmitted() {
        let bg = Rgb::new(0.5, 1.0, 1.0);
        assert_eq!(fog(1.0, 0.0).apply(bg, f32::INFINITY), Rgb::new(0.3, 0.5, 0.2));
        let got = fog(0.0, 0.3).apply(bg, f32::INFINITY);
        assert!((got.r - 0.3613).abs() < 0.005 && (got.g - 0.6514).abs() < 0.005, "{got:?}");
        // near, the transmit floor does not matter
        assert_eq!(fog(0.0, 0.3).apply(bg, 1.0), fog(0.0, 0.0).apply(bg, 1.0));
    }
}
