//! What one camera sample brings to the film: colour, coverage, and the shadow catcher's part.

use crate::math::Rgb;

/// One camera ray's estimate: its colour (premultiplied by its coverage) and coverage (alpha,
/// 1 where the ray met something, 0 where it escaped to a transparent background), and, where
/// it met a shadow catcher, the catcher's terms, which the film combines over all the pixel's
/// samples ([`CatcherSample`]).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Sample {
    /// Linear RGB radiance, premultiplied by `alpha`; without the catcher's part.
    pub rgb: Rgb,
    /// Coverage in [0, 1], without the catcher's part.
    pub alpha: f32,
    /// The shadow catcher's terms, where the camera ray met one.
    pub catcher: Option<CatcherSample>,
}

/// What a camera ray that meets a shadow catcher brings, kept apart so that the film can take
/// the shadow ratio over all of a pixel's samples, as Blender Cycles' shadow catcher does: the
/// pixel gains `behind * R` in colour and `matte * (1 - Y(R))` in alpha, with
/// `R = sum(with) / sum(without)` per channel (1 where `sum(without)` is 0) and `Y(R)` the same
/// ratio of luminances.
///
/// `with` and `without` estimate the catcher's direct irradiance (over pi: the light a white
/// Lambertian surface sends back) from the same light samples, `with` counting the occlusion by
/// the scene's other objects and `without` not: where nothing is in the way they are equal to
/// the bit, and the catcher shows exactly what lies behind it.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct CatcherSample {
    /// What the camera ray would bring without the catcher there (the background or the
    /// visible environment), linear RGB; black on a transparent background.
    pub behind: Rgb,
    /// Direct light reaching the catcher, occluded by the other objects.
    pub with: Rgb,
    /// Direct light reaching the catcher, unoccluded.
    pub without: Rgb,
    /// 1 on a transparent background (the shadow becomes alpha), 0 on an opaque one.
    pub matte: f32,
}

impl CatcherSample {
    /// The shadow ratio of these sums, per channel: `with / without`, 1 where nothing arrives.
    #[inline]
    pub fn ratio(&self) -> Rgb {
        let r = |w: f32, wo: f32| if wo > 0.0 { (w / wo).clamp(0.0, 1.0) } else { 1.0 };
        Rgb::new(
            r(self.with.r, self.without.r),
            r(self.with.g, self.without.g),
            r(self.with.b, self.without.b),
        )
    }

    /// The shadow ratio of the luminances of these sums, in [0, 1]: 1 where nothing arrives.
    #[inline]
    pub fn luminance_ratio(&self) -> f32 {
        let (w, wo) = (crate::film::luminance(self.with), crate::film::luminance(self.without));
        if wo > 0.0 {
            (w / wo).clamp(0.0, 1.0)
        } else {
            1.0
        }
    }

    /// The colour these (summed) terms add to a pixel's summed colour: `behind * ratio`.
    #[inline]
    pub fn colour(&self) -> Rgb {
        self.behind * self.ratio()
    }

    /// The coverage these (summed) terms add to a pixel's summed alpha.
    #[inline]
    pub fn alpha(&self) -> f32 {
        self.matte * (1.0 - self.luminance_ratio())
    }

    /// Adds another sample's (or sum's) terms.
    #[inline]
    pub fn add(&mut self, o: &CatcherSample) {
        self.behind += o.behind;
        self.with += o.with;
        self.without += o.without;
        self.matte += o.matte;
    }
}

impl Sample {
    /// A sample of colour `rgb` at full coverage, no catcher.
    #[inline]
    pub fn opaque(rgb: Rgb) -> Sample {
        Sample { rgb, alpha: 1.0, catcher: None }
    }

    /// The sample's colour on its own, the catcher's ratio taken from this one sample: what
    /// [`super::Integrator::radiance`] returns. Exactly `rgb` without a catcher.
    #[inline]
    pub fn flattened(&self) -> Rgb {
        match &self.catcher {
            None => self.rgb,
            Some(c) => self.rgb + c.colour(),
        }
    }

    /// The sample's coverage on its own, as [`Sample::flattened`].
    #[inline]
    pub fn flattened_alpha(&self) -> f32 {
        match &self.catcher {
            None => self.alpha,
            Some(c) => self.alpha + c.alpha(),
        }
    }

    /// True when every number of the sample is finite (a NaN or infinity from a degenerate
    /// surface must not spread over the image).
    #[inline]
    pub fn is_finite(&self) -> bool {
        let f = |c: Rgb| c.r.is_finite() && c.g.is_finite() && c.b.is_finite();
        f(self.rgb)
            && self.alpha.is_finite()
            && self.catcher.as_ref().is_none_or(|c| f(c.behind) && f(c.with) && f(c.without))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn an_unshadowed_catcher_shows_what_is_behind_it_and_no_alpha() {
        let c = CatcherSample {
            behind: Rgb::new(0.2, 0.4, 0.6),
            with: Rgb::splat(3.0),
            without: Rgb::splat(3.0),
            matte: 1.0,
        };
        assert_eq!(c.colour(), c.behind);
        assert_eq!(c.alpha(), 0.0);
        let s = Sample { rgb: Rgb::BLACK, alpha: 0.0, catcher: Some(c) };
        assert_eq!(s.flattened(), c.behind);
    }

    #[test]
    fn a_half_shadowed_catcher_halves_the_colour_and_gains_half_alpha() {
        let c = CatcherSample {
            behind: Rgb::splat(0.8),
            with: Rgb::new(1.0, 1.0, 0.0),
            without: Rgb::new(2.0, 2.0, 0.0),
            matte: 1.0,
        };
        assert_eq!(c.ratio(), Rgb::new(0.5, 0.5, 1.0), "no light in blue: nothing to shadow");
        assert_eq!(c.colour(), Rgb::new(0.4, 0.4, 0.8));
        assert!((c.alpha() - 0.5).abs() < 1e-6);
        let opaque = Sample { rgb: Rgb::BLACK, alpha: 1.0, catcher: Some(c) };
        assert!(opaque.is_finite());
        assert!(!Sample::opaque(Rgb::new(f32::NAN, 0.0, 0.0)).is_finite());
    }
}
