//! Images prepared for sampling: bilinear lookups of colors or heights at
//! texture coordinates where one copy of the image spans [0, 1] × [0, 1],
//! row 0 at v = 0 (the top of the image, the north of a sphere). The
//! horizontal direction always wraps; the vertical one wraps or clamps.

use crate::scene::Image;
use glam::Vec3;

/// What happens to v outside one copy of the image.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum VerticalEdge {
    /// Repeat the image (tiling planes).
    Wrap,
    /// Stretch the first and last rows (spheres, cylinders, cones, triangles).
    Clamp,
}

/// A grid of texels of type `T` (a color or a height), row-major, ≥ 1 × 1.
#[derive(Debug, Clone, PartialEq)]
pub struct TexelGrid<T> {
    width: usize,
    height: usize,
    texels: Vec<T>,
}

/// Linear RGB texels in [0, 1], as the file's bytes divided by 255.
pub type ColorMap = TexelGrid<Vec3>;
/// Heights in [0, 1]: the luminance of each texel.
pub type HeightMap = TexelGrid<f32>;

/// Rec. 709 / sRGB luminance weights (the brief allows Rec. 601 too; this one is documented).
pub const LUMINANCE_WEIGHTS: Vec3 = Vec3::new(0.2126, 0.7152, 0.0722);

impl<T: Copy + Default> TexelGrid<T> {
    /// Converts every texel of `image` with `convert`. An image whose texel
    /// count does not match its size (never produced by the resolver) becomes
    /// a single default texel rather than a panic later.
    fn from_image(image: &Image, convert: impl Fn([f32; 3]) -> T) -> Self {
        let width = image.width as usize;
        let height = image.height as usize;
        if width == 0 || height == 0 || image.texels.len() != width * height {
            return TexelGrid {
                width: 1,
                height: 1,
                texels: vec![T::default()],
            };
        }
        TexelGrid {
            width,
            height,
            texels: image.texels.iter().map(|&texel| convert(texel)).collect(),
        }
    }

    /// Width in texels.
    pub fn width(&self) -> usize {
        self.width
    }

    /// Height in texels.
    pub fn height(&self) -> usize {
        self.height
    }

    /// The texel at column `x` (wrapped) and row `y` (wrapped or clamped).
    fn texel(&self, x: i64, y: i64, edge: VerticalEdge) -> T {
        let column = x.rem_euclid(self.width as i64) as usize;
        let row = match edge {
            VerticalEdge::Wrap => y.rem_euclid(self.height as i64) as usize,
            VerticalEdge::Clamp => y.clamp(0, self.height as i64 - 1) as usize,
        };
        self.texels[row * self.width + column]
    }
}

impl ColorMap {
    /// The colors of `image`, unchanged.
    pub fn colors(image: &Image) -> Self {
        TexelGrid::from_image(image, Vec3::from_array)
    }

    /// Bilinear color at texture coordinates (u, v).
    pub fn sample(&self, u: f32, v: f32, edge: VerticalEdge) -> Vec3 {
        let (x, y) = self.to_texel_space(u, v);
        self.bilinear_at(x, y, edge)
    }

    fn bilinear_at(&self, x: f32, y: f32, edge: VerticalEdge) -> Vec3 {
        let (x0, y0, fx, fy) = split(x, y);
        let top = self.texel(x0, y0, edge).lerp(self.texel(x0 + 1, y0, edge), fx);
        let bottom = self.texel(x0, y0 + 1, edge).lerp(self.texel(x0 + 1, y0 + 1, edge), fx);
        top.lerp(bottom, fy)
    }
}

impl HeightMap {
    /// The luminance of `image` (weights [`LUMINANCE_WEIGHTS`]), in [0, 1].
    pub fn luminance(image: &Image) -> Self {
        TexelGrid::from_image(image, |texel| {
            Vec3::from_array(texel).dot(LUMINANCE_WEIGHTS).clamp(0.0, 1.0)
        })
    }

    /// Bilinear height at a point in texel space.
    fn bilinear_at(&self, x: f32, y: f32, edge: VerticalEdge) -> f32 {
        let (x0, y0, fx, fy) = split(x, y);
        let top = lerp(self.texel(x0, y0, edge), self.texel(x0 + 1, y0, edge), fx);
        let bottom = lerp(self.texel(x0, y0 + 1, edge), self.texel(x0 + 1, y0 + 1, edge), fx);
        lerp(top, bottom, fy)
    }

    /// Gradient of the height with respect to (u, v) at (u, v), by central
    /// differences one texel each side of the bilinear height field. Exactly
    /// zero for a flat image.
    pub fn gradient(&self, u: f32, v: f32, edge: VerticalEdge) -> (f32, f32) {
        let (x, y) = self.to_texel_space(u, v);
        let along_u = self.bilinear_at(x + 1.0, y, edge) - self.bilinear_at(x - 1.0, y, edge);
        let along_v = self.bilinear_at(x, y + 1.0, edge) - self.bilinear_at(x, y - 1.0, edge);
        // Per texel: difference / 2; per unit of u: times the width in texels.
        (along_u * 0.5 * self.width as f32, along_v * 0.5 * self.height as f32)
    }
}

impl<T> TexelGrid<T> {
    /// Continuous texel coordinates of (u, v): texel (i, j) has its center at
    /// ((i + 0.5) / width, (j + 0.5) / height). u is reduced to one copy first
    /// so that large planar coordinates keep their precision.
    fn to_texel_space(&self, u: f32, v: f32) -> (f32, f32) {
        let u = u - u.floor();
        let v = if v.is_finite() { v } else { 0.0 };
        (u * self.width as f32 - 0.5, v * self.height as f32 - 0.5)
    }
}

/// Integer corner and fractions of a texel-space point.
fn split(x: f32, y: f32) -> (i64, i64, f32, f32) {
    let x_floor = if x.is_finite() { x.floor() } else { 0.0 };
    let y_floor = if y.is_finite() { y.floor() } else { 0.0 };
    (x_floor as i64, y_floor as i64, x - x_floor, y - y_floor)
}

fn lerp(a: f32, b: f32, t: f32) -> f32 {
    a + (b - a) * t
}

#[cfg(test)]
mod tests {
    use super::*;

    fn image(width: u32, height: u32, texel: impl Fn(u32, u32) -> [f32; 3]) -> Image {
        let mut texels = Vec::new();
        for y in 0..height {
            for x in 0..width {
                texels.push(texel(x, y));
            }
        }
        Image {
            source: "test".into(),
            width,
            height,
            texels,
        }
    }

    #[test]
    fn texel_centers_return_their_texel() {
        let map = ColorMap::colors(&image(4, 2, |x, y| [x as f32, y as f32, 0.0]));
        for y in 0..2 {
            for x in 0..4 {
                let u = (x as f32 + 0.5) / 4.0;
                let v = (y as f32 + 0.5) / 2.0;
                let color = map.sample(u, v, VerticalEdge::Clamp);
                assert_eq!(color, Vec3::new(x as f32, y as f32, 0.0), "texel {x},{y}");
            }
        }
    }

    #[test]
    fn halfway_between_centers_is_the_average() {
        let map = ColorMap::colors(&image(4, 1, |x, _| [x as f32, 0.0, 0.0]));
        let color = map.sample(0.25, 0.5, VerticalEdge::Clamp); // between texels 0 and 1
        assert!((color.x - 0.5).abs() < 1e-6);
    }

    #[test]
    fn u_wraps_across_the_seam() {
        let map = ColorMap::colors(&image(4, 1, |x, _| [x as f32, 0.0, 0.0]));
        // u = 0 is halfway between the last texel (3) and the first (0).
        assert!((map.sample(0.0, 0.5, VerticalEdge::Clamp).x - 1.5).abs() < 1e-6);
        assert!((map.sample(1.0, 0.5, VerticalEdge::Clamp).x - 1.5).abs() < 1e-6);
        assert!((map.sample(-3.0, 0.5, VerticalEdge::Clamp).x - 1.5).abs() < 1e-6);
    }

    #[test]
    fn v_clamps_or_wraps() {
        let map = ColorMap::colors(&image(1, 4, |_, y| [y as f32, 0.0, 0.0]));
        assert_eq!(map.sample(0.5, 0.0, VerticalEdge::Clamp).x, 0.0);
        assert_eq!(map.sample(0.5, 1.0, VerticalEdge::Clamp).x, 3.0);
        assert!((map.sample(0.5, 0.0, VerticalEdge::Wrap).x - 1.5).abs() < 1e-6);
        assert!((map.sample(0.5, 2.125, VerticalEdge::Wrap).x - 0.0).abs() < 1e-6);
    }

    #[test]
    fn luminance_uses_rec709_weights() {
        let map = HeightMap::luminance(&image(3, 1, |x, _| {
            let mut texel = [0.0; 3];
            texel[x as usize] = 1.0;
            texel
        }));
        assert_eq!(map.texels, vec![0.2126, 0.7152, 0.0722]);
    }

    #[test]
    fn gradient_of_a_ramp_is_its_slope() {
        // Height rises by 1/8 per texel along u: slope 1/8 per texel = 1 per unit of u... times 8 texels.
        let map = HeightMap::luminance(&image(8, 8, |x, _| [x as f32 / 8.0; 3]));
        let (du, dv) = map.gradient(0.5, 0.5, VerticalEdge::Clamp);
        assert!((du - 1.0).abs() < 1e-5, "du = {du}");
        assert_eq!(dv, 0.0);
    }

    #[test]
    fn flat_image_has_zero_gradient_everywhere() {
        let map = HeightMap::luminance(&image(5, 3, |_, _| [0.37, 0.37, 0.37]));
        for &(u, v) in &[(0.0, 0.0), (0.999, 1.0), (12.3, -4.5), (0.5, 0.5)] {
            for edge in [VerticalEdge::Clamp, VerticalEdge::Wrap] {
                assert_eq!(map.gradient(u, v, edge), (0.0, 0.0));
            }
        }
    }

    #[test]
    fn malformed_image_becomes_one_texel() {
        let broken = Image {
            source: "broken".into(),
            width: 3,
            height: 3,
            texels: vec![[1.0; 3]],
        };
        let map = ColorMap::colors(&broken);
        assert_eq!((map.width(), map.height()), (1, 1));
        assert_eq!(map.sample(0.3, 0.3, VerticalEdge::Clamp), Vec3::ZERO);
    }
}
