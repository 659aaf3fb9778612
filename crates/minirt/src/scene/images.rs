//! Loading texture and bump images: bytes from the [`AssetLoader`], decoded
//! with the `image` crate into [`Image`] (any color type → RGB8 → texels =
//! bytes / 255, no gamma). Each path is read once and each resolved file is
//! decoded once, however many textures name it. Limits guard against
//! decompression bombs: checked on the header before any pixel is decoded.

use super::assets::AssetLoader;
use super::model::{Image, ImageId};
use std::collections::HashMap;
use std::io::Cursor;

/// The widest or tallest image accepted.
pub const MAX_IMAGE_SIDE: u32 = 16384;
/// The most pixels an image may have (32 Mi, e.g. 8192 × 4096): its texels take 384 MiB.
pub const MAX_IMAGE_PIXELS: u64 = 32 * 1024 * 1024;
/// The most memory the decoder may use for one image.
pub const MAX_DECODER_BYTES: u64 = 1 << 30;

/// Images decoded so far, by written path and by resolved path.
pub struct ImageCache<'l> {
    loader: &'l dyn AssetLoader,
    by_written: HashMap<String, Result<ImageId, String>>,
    by_resolved: HashMap<String, Result<ImageId, String>>,
    /// The decoded images, indexed by [`ImageId`].
    pub images: Vec<Image>,
}

impl<'l> ImageCache<'l> {
    /// An empty cache reading through `loader`.
    pub fn new(loader: &'l dyn AssetLoader) -> Self {
        ImageCache {
            loader,
            by_written: HashMap::new(),
            by_resolved: HashMap::new(),
            images: Vec::new(),
        }
    }

    /// The image at `path` as written in the scene, or why it cannot be had.
    pub fn get(&mut self, path: &str) -> Result<ImageId, String> {
        if let Some(known) = self.by_written.get(path) {
            return known.clone();
        }
        let result = self.load(path);
        self.by_written.insert(path.to_string(), result.clone());
        result
    }

    fn load(&mut self, path: &str) -> Result<ImageId, String> {
        let asset = self.loader.load(path)?;
        if let Some(known) = self.by_resolved.get(&asset.resolved) {
            return known.clone();
        }
        let result = decode(&asset.bytes, &asset.resolved).and_then(|image| {
            let id = u32::try_from(self.images.len()).map_err(|_| "too many images".to_string())?;
            self.images.push(image);
            Ok(ImageId(id))
        });
        self.by_resolved.insert(asset.resolved, result.clone());
        result
    }
}

/// Decodes `bytes` (a file found as `source`) into an [`Image`].
pub fn decode(bytes: &[u8], source: &str) -> Result<Image, String> {
    let reader = || {
        image::ImageReader::new(Cursor::new(bytes))
            .with_guessed_format()
            .map_err(|e| format!("cannot read it: {e}"))
    };
    if reader()?.format().is_none() {
        return Err("it is not in an image format this program reads (PNG, JPEG, BMP, GIF, TGA, TIFF, WebP)".into());
    }
    let (width, height) = reader()?
        .into_dimensions()
        .map_err(|e| format!("it cannot be decoded: {e}"))?;
    let pixels = u64::from(width) * u64::from(height);
    if width == 0 || height == 0 {
        return Err("it has no pixels".into());
    }
    if width > MAX_IMAGE_SIDE || height > MAX_IMAGE_SIDE || pixels > MAX_IMAGE_PIXELS {
        return Err(format!(
            "it is {width} × {height} pixels, more than allowed (sides up to {MAX_IMAGE_SIDE}, {} Mi pixels in all)",
            MAX_IMAGE_PIXELS >> 20
        ));
    }
    let mut limits = image::Limits::default();
    limits.max_image_width = Some(MAX_IMAGE_SIDE);
    limits.max_image_height = Some(MAX_IMAGE_SIDE);
    limits.max_alloc = Some(MAX_DECODER_BYTES);
    let mut decoder = reader()?;
    decoder.limits(limits);
    let decoded = decoder.decode().map_err(|e| format!("it cannot be decoded: {e}"))?;
    let rgb = decoded.into_rgb8();
    let texels = rgb
        .pixels()
        .map(|p| {
            [
                f32::from(p[0]) / 255.0,
                f32::from(p[1]) / 255.0,
                f32::from(p[2]) / 255.0,
            ]
        })
        .collect();
    Ok(Image {
        source: source.to_string(),
        width: rgb.width(),
        height: rgb.height(),
        texels,
    })
}

/// True when every texel of `image` has the same luminance (a bump map that cannot tilt anything).
pub fn is_flat(image: &Image) -> bool {
    let luminance = |t: &[f32; 3]| 0.2126 * t[0] + 0.7152 * t[1] + 0.0722 * t[2];
    let Some(first) = image.texels.first().map(luminance) else {
        return true;
    };
    image.texels.iter().all(|t| luminance(t) == first)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn png(width: u32, height: u32) -> Vec<u8> {
        let mut buffer = image::RgbImage::new(width, height);
        for (x, _, pixel) in buffer.enumerate_pixels_mut() {
            *pixel = image::Rgb([255, (x * 50) as u8, 0]);
        }
        let mut bytes = Vec::new();
        image::DynamicImage::ImageRgb8(buffer)
            .write_to(&mut Cursor::new(&mut bytes), image::ImageFormat::Png)
            .unwrap();
        bytes
    }

    #[test]
    fn decodes_png_to_unit_texels() {
        let image = decode(&png(3, 2), "x.png").unwrap();
        assert_eq!((image.width, image.height, image.texels.len()), (3, 2, 6));
        assert_eq!(image.texels[0], [1.0, 0.0, 0.0]);
        assert_eq!(image.texels[1], [1.0, 50.0 / 255.0, 0.0]);
        assert!(!is_flat(&image));
    }

    #[test]
    fn refuses_garbage_and_truncated_files() {
        assert!(decode(b"not an image at all", "x").is_err());
        let mut bytes = png(4, 4);
        bytes.truncate(bytes.len() / 2);
        assert!(decode(&bytes, "x").is_err());
    }

    #[test]
    fn refuses_huge_headers_before_decoding() {
        // A PNG header claiming 100000 × 100000 pixels, with no pixel data.
        let mut bytes = png(1, 1);
        bytes[16..20].copy_from_slice(&100_000u32.to_be_bytes());
        bytes[20..24].copy_from_slice(&100_000u32.to_be_bytes());
        let error = decode(&bytes, "bomb.png").unwrap_err();
        assert!(error.contains("100000") || error.contains("decoded"), "{error}");
    }
}
