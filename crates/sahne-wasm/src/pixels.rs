//! The page's film, pixel by pixel: the floats the page keeps for each pixel between a tile's
//! passes, and hands back for the next one. Three colour sums; in a scene with a shadow catcher
//! also the catcher's ten sums (what lies behind it, the direct light with and without the
//! shadows, the matte), since its shadow ratio is taken over all of a pixel's samples, as the
//! core's film takes it (`Film::resolve`), not pass by pass.

use sahne_core::film::Film;
use sahne_core::integrator::CatcherSample;
use sahne_core::math::Rgb;

/// Floats a pixel: the colour sums alone.
pub const PLAIN: usize = 3;
/// Floats a pixel with a shadow catcher's sums: colour (3), behind (3), with (3), without (3),
/// matte (1).
pub const WITH_CATCHER: usize = 13;

/// The floats a pixel of this many floats in all, for `pixels` pixels: [`PLAIN`] or
/// [`WITH_CATCHER`], else `None`.
pub fn stride_of(len: usize, pixels: usize) -> Option<usize> {
    [PLAIN, WITH_CATCHER].into_iter().find(|&s| len == s * pixels)
}

/// One pixel's colour sum and catcher sums from its `stride` floats.
pub fn read(px: &[f32]) -> (Rgb, Option<CatcherSample>) {
    let rgb = |i: usize| Rgb::new(px[i], px[i + 1], px[i + 2]);
    let catcher = (px.len() >= WITH_CATCHER).then(|| CatcherSample {
        behind: rgb(3),
        with: rgb(6),
        without: rgb(9),
        matte: px[12],
    });
    (rgb(0), catcher)
}

/// Appends one pixel's floats: `stride` of them, the catcher's zeros where it has none.
pub fn write(out: &mut Vec<f32>, sum: Rgb, catcher: Option<&CatcherSample>, stride: usize) {
    out.extend_from_slice(&sum.to_array());
    if stride == WITH_CATCHER {
        let c = catcher.copied().unwrap_or_default();
        for v in [c.behind, c.with, c.without] {
            out.extend_from_slice(&v.to_array());
        }
        out.push(c.matte);
    }
}

/// The pixel's mean colour after `n` samples, as the core's film resolves it.
pub fn mean(px: &[f32], n: u32) -> Rgb {
    let (sum, catcher) = read(px);
    Film::resolve(sum, 0.0, catcher.as_ref(), n).0
}

/// The colour sum the film's error estimate reads (the catcher's part in it), as
/// `Film::relative_error` does.
pub fn estimate_sum(px: &[f32]) -> Rgb {
    let (sum, catcher) = read(px);
    catcher.map_or(sum, |c| sum + c.colour())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_pixel_written_reads_back_as_it_was() {
        let c = CatcherSample {
            behind: Rgb::new(0.1, 0.2, 0.3),
            with: Rgb::new(1.0, 2.0, 3.0),
            without: Rgb::new(2.0, 2.0, 4.0),
            matte: 1.0,
        };
        let mut v = Vec::new();
        write(&mut v, Rgb::new(5.0, 6.0, 7.0), Some(&c), WITH_CATCHER);
        assert_eq!(v.len(), WITH_CATCHER);
        assert_eq!(read(&v), (Rgb::new(5.0, 6.0, 7.0), Some(c)));
        // the mean is the film's: the ratio of the sums, not of one pass
        assert_eq!(mean(&v, 4), Film::resolve(Rgb::new(5.0, 6.0, 7.0), 0.0, Some(&c), 4).0);
        let mut plain = Vec::new();
        write(&mut plain, Rgb::new(5.0, 6.0, 7.0), Some(&c), PLAIN);
        assert_eq!(read(&plain), (Rgb::new(5.0, 6.0, 7.0), None));
        assert_eq!(stride_of(26, 2), Some(WITH_CATCHER));
        assert_eq!(stride_of(6, 2), Some(PLAIN));
        assert_eq!(stride_of(7, 2), None);
    }
}
