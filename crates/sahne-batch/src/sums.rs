//! A rendered picture or band as its tiles' linear sums: what a worker stores and the
//! submitter puts together. In bytes: `SAHNE-SUMS 1\n`, a little-endian header and each tile's
//! rectangle, sample count and sums as `f32`s (exactly the film's numbers, so the picture put
//! together is the one rendered in one piece, to the bit).

use sahne_core::film::tone::{Display, ToneMap};
use sahne_core::film::{Film, Tile, TileSums};
use sahne_core::integrator::CatcherSample;
use sahne_core::math::Rgb;
use sahne_io::ImageFormat;
use sahne_scene::Built;

const MAGIC: &[u8] = b"SAHNE-SUMS 1\n";
/// The most pixels a picture of sums may claim (the format's largest image, 16384 squared).
const MAX_PIXELS: u64 = 1 << 28;

/// Tiles of sums, with what the picture needs to be shown.
#[derive(Clone, Debug, PartialEq)]
pub struct Sums {
    /// The whole picture's width, pixels.
    pub width: u32,
    /// Its height.
    pub height: u32,
    /// Camera rays that escape give alpha 0.
    pub transparent: bool,
    /// Exposure and tone mapping of 8-bit output.
    pub display: Display,
    /// The tiles.
    pub tiles: Vec<TileSums>,
}

impl Sums {
    /// The tiles of a picture of `built`.
    pub fn new(built: &Built, tiles: Vec<TileSums>) -> Self {
        let s = &built.settings;
        Sums {
            width: s.width,
            height: s.height,
            transparent: built.transparent,
            display: built.display,
            tiles,
        }
    }

    /// The bytes.
    pub fn to_bytes(&self) -> Vec<u8> {
        let mut b = MAGIC.to_vec();
        let tone = match self.display.tone_map {
            ToneMap::None => 0u32,
            ToneMap::Aces => 1,
            ToneMap::Neutral => 2,
        };
        for v in [self.width, self.height, self.transparent as u32, tone, self.tiles.len() as u32] {
            b.extend_from_slice(&v.to_le_bytes());
        }
        b.extend_from_slice(&self.display.exposure.to_le_bytes());
        for t in &self.tiles {
            let r = t.tile;
            for v in [r.x0, r.y0, r.x1, r.y1, t.samples, !t.catcher.is_empty() as u32] {
                b.extend_from_slice(&v.to_le_bytes());
            }
            let mut put = |f: f32| b.extend_from_slice(&f.to_le_bytes());
            t.sums.iter().for_each(|c| [c.r, c.g, c.b].into_iter().for_each(&mut put));
            t.squares.iter().copied().for_each(&mut put);
            t.alpha.iter().copied().for_each(&mut put);
            for c in &t.catcher {
                [c.behind, c.with, c.without]
                    .iter()
                    .for_each(|v| [v.r, v.g, v.b].into_iter().for_each(&mut put));
                put(c.matte);
            }
        }
        b
    }

    /// Reads bytes made by [`Sums::to_bytes`]; anything else, or tiles outside the picture, is
    /// refused with a reason.
    pub fn from_bytes(bytes: &[u8]) -> Result<Sums, String> {
        let mut r = Reader { bytes, at: 0 };
        if r.take(MAGIC.len())? != MAGIC {
            return Err("not a Sahne sums file".into());
        }
        let (width, height, transparent, tone, count) =
            (r.u32()?, r.u32()?, r.u32()?, r.u32()?, r.u32()?);
        let exposure = r.f32()?;
        if width == 0 || height == 0 || width as u64 * height as u64 > MAX_PIXELS {
            return Err(format!("a picture of {width}x{height} pixels is out of bounds"));
        }
        let tone_map = match tone {
            0 => ToneMap::None,
            1 => ToneMap::Aces,
            2 => ToneMap::Neutral,
            t => return Err(format!("unknown tone mapper {t}")),
        };
        let mut tiles = Vec::new();
        for _ in 0..count {
            let tile = Tile { x0: r.u32()?, y0: r.u32()?, x1: r.u32()?, y1: r.u32()? };
            if tile.x0 >= tile.x1 || tile.y0 >= tile.y1 || tile.x1 > width || tile.y1 > height {
                return Err(format!("a tile {tile:?} outside the {width}x{height} picture"));
            }
            let (samples, catcher) = (r.u32()?, r.u32()? != 0);
            let n = tile.area();
            // the tile's numbers must all be there before any memory is given to them
            let floats = n * if catcher { 15 } else { 5 };
            if r.bytes.len() - r.at < floats * 4 {
                return Err("the sums end early".into());
            }
            let mut t = TileSums::new(tile);
            t.samples = samples;
            for c in t.sums.iter_mut() {
                *c = Rgb::new(r.f32()?, r.f32()?, r.f32()?);
            }
            for v in t.squares.iter_mut() {
                *v = r.f32()?;
            }
            for v in t.alpha.iter_mut() {
                *v = r.f32()?;
            }
            if catcher {
                for _ in 0..n {
                    let mut rgb = || Ok::<_, String>(Rgb::new(r.f32()?, r.f32()?, r.f32()?));
                    let (behind, with, without) = (rgb()?, rgb()?, rgb()?);
                    t.catcher.push(CatcherSample { behind, with, without, matte: r.f32()? });
                }
            }
            tiles.push(t);
        }
        if r.at != bytes.len() {
            return Err("bytes after the last tile".into());
        }
        let display = Display { exposure, tone_map };
        Ok(Sums { width, height, transparent: transparent != 0, display, tiles })
    }
}

struct Reader<'a> {
    bytes: &'a [u8],
    at: usize,
}

impl Reader<'_> {
    fn take(&mut self, n: usize) -> Result<&[u8], String> {
        let end = self
            .at
            .checked_add(n)
            .filter(|&e| e <= self.bytes.len())
            .ok_or("the sums end early")?;
        let s = &self.bytes[self.at..end];
        self.at = end;
        Ok(s)
    }

    fn u32(&mut self) -> Result<u32, String> {
        let b = self.take(4)?;
        Ok(u32::from_le_bytes([b[0], b[1], b[2], b[3]]))
    }

    fn f32(&mut self) -> Result<f32, String> {
        self.u32().map(f32::from_bits)
    }
}

/// The picture that the parts make together (bands of one frame, or one whole frame), encoded
/// as `format` as `sahne render` encodes it. Refused when the parts are of different pictures,
/// overlap or leave pixels out.
pub fn assemble(parts: &[Sums], format: ImageFormat) -> Result<Vec<u8>, String> {
    let first = parts.first().ok_or("no parts")?;
    let mut film = Film::new(first.width, first.height);
    let mut covered = 0usize;
    for p in parts {
        if (p.width, p.height, p.transparent, p.display)
            != (first.width, first.height, first.transparent, first.display)
        {
            return Err("the parts are of different pictures".into());
        }
        for t in &p.tiles {
            if !film.store(t) {
                return Err(format!("a tile {:?} that does not fit", t.tile));
            }
            covered += t.tile.area();
        }
    }
    if covered != first.width as usize * first.height as usize || film.sample_range().0 == 0 {
        return Err("the parts do not cover the picture once".into());
    }
    format.encode_film(film, first.transparent, &first.display).map_err(|e| e.to_string())
}

#[cfg(test)]
mod tests {
    use super::*;

    fn sample() -> Sums {
        let mut a = TileSums::new(Tile { x0: 0, y0: 0, x1: 2, y1: 1 });
        a.samples = 3;
        a.sums = vec![Rgb::new(0.5, 1.0, 1.5), Rgb::new(3.0, 0.0, -0.0)];
        a.squares = vec![1.0, 2.0];
        a.alpha = vec![3.0, 2.5];
        let mut b = TileSums::new(Tile { x0: 0, y0: 1, x1: 2, y1: 2 });
        b.samples = 3;
        b.alpha = vec![3.0, 3.0];
        b.catcher = vec![
            CatcherSample {
                behind: Rgb::splat(0.25),
                with: Rgb::splat(1.0),
                without: Rgb::splat(2.0),
                matte: 1.0
            };
            2
        ];
        let display = Display { exposure: 0.5, tone_map: ToneMap::Neutral };
        Sums { width: 2, height: 2, transparent: true, display, tiles: vec![a, b] }
    }

    #[test]
    fn sums_come_back_from_their_bytes_to_the_bit() {
        let s = sample();
        let back = Sums::from_bytes(&s.to_bytes()).unwrap();
        assert_eq!(back, s);
        assert_eq!(back.tiles[0].sums[1].b.to_bits(), (-0.0f32).to_bits());
    }

    #[test]
    fn damaged_sums_are_refused_and_never_panic() {
        let bytes = sample().to_bytes();
        for cut in 0..bytes.len() {
            assert!(Sums::from_bytes(&bytes[..cut]).is_err(), "cut at {cut}");
        }
        let mut huge = bytes.clone();
        huge[MAGIC.len()..MAGIC.len() + 4].copy_from_slice(&u32::MAX.to_le_bytes());
        assert!(Sums::from_bytes(&huge).unwrap_err().contains("out of bounds"));
        let mut outside = bytes.clone();
        let x1 = MAGIC.len() + 24 + 8;
        outside[x1..x1 + 4].copy_from_slice(&9u32.to_le_bytes());
        assert!(Sums::from_bytes(&outside).unwrap_err().contains("outside"));
        assert!(Sums::from_bytes(&[bytes.clone(), vec![0]].concat()).is_err());
    }

    #[test]
    fn parts_that_do_not_make_the_picture_are_refused() {
        let s = sample();
        let png = ImageFormat::Png;
        assert!(assemble(std::slice::from_ref(&s), png).is_ok());
        let mut half = s.clone();
        half.tiles.pop();
        assert!(assemble(&[half.clone()], png).unwrap_err().contains("cover"));
        assert!(assemble(&[s.clone(), half], png).unwrap_err().contains("cover"), "overlap");
        let mut other = s.clone();
        other.transparent = false;
        assert!(assemble(&[s, other], png).unwrap_err().contains("different"));
    }
}
