//! Rectangles of pixels, the unit of rendering work.

/// A rectangle of pixels `[x0, x1) x [y0, y1)`.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub struct Tile {
    /// First column.
    pub x0: u32,
    /// First row.
    pub y0: u32,
    /// One past the last column.
    pub x1: u32,
    /// One past the last row.
    pub y1: u32,
}

impl Tile {
    /// Width in pixels.
    pub fn width(&self) -> u32 {
        self.x1 - self.x0
    }

    /// Height in pixels.
    pub fn height(&self) -> u32 {
        self.y1 - self.y0
    }

    /// Number of pixels.
    pub fn area(&self) -> usize {
        self.width() as usize * self.height() as usize
    }

    /// The image cut into tiles of `size x size` pixels (smaller at the right and bottom edges),
    /// row by row from the top left.
    pub fn grid(width: u32, height: u32, size: u32) -> Vec<Tile> {
        let size = size.max(1);
        let mut tiles = Vec::new();
        for y0 in (0..height).step_by(size as usize) {
            for x0 in (0..width).step_by(size as usize) {
                tiles.push(Tile {
                    x0,
                    y0,
                    x1: (x0 + size).min(width),
                    y1: (y0 + size).min(height),
                });
            }
        }
        tiles
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn tiles_cover_the_image_exactly_once() {
        let tiles = Tile::grid(37, 20, 16);
        assert_eq!(tiles.len(), 3 * 2);
        assert_eq!(tiles.iter().map(Tile::area).sum::<usize>(), 37 * 20);
        assert_eq!(tiles.last().unwrap(), &Tile { x0: 32, y0: 16, x1: 37, y1: 20 });
    }
}
