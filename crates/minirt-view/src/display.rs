//! From the film to the window: 8-bit `0x00RRGGBB` pixels (the bytes the PNG
//! gets), scaled to the window by nearest neighbour; the window's first size
//! is the scene's resolution, scaled down to fit the screen.

use minirt::render::Film;

/// The largest share of the screen the first window may cover.
const SCREEN_SHARE: f64 = 0.9;

/// The window size for an image of `image` pixels on a screen of `screen`
/// pixels: the image size, or scaled down (same aspect) to fit.
pub fn fit_window(image: (u32, u32), screen: Option<(u32, u32)>) -> (u32, u32) {
    let (width, height) = (image.0.max(1), image.1.max(1));
    let Some((screen_width, screen_height)) = screen.filter(|s| s.0 > 0 && s.1 > 0) else {
        return (width, height);
    };
    let scale = (screen_width as f64 * SCREEN_SHARE / width as f64)
        .min(screen_height as f64 * SCREEN_SHARE / height as f64)
        .min(1.0);
    (
        ((width as f64 * scale).round() as u32).max(1),
        ((height as f64 * scale).round() as u32).max(1),
    )
}

/// Fills `buffer` (`width × height`, row-major) with `film` scaled to it.
pub fn blit(film: &Film, buffer: &mut [u32], width: u32, height: u32) {
    if film.width == 0 || film.height == 0 || width == 0 {
        buffer.fill(0);
        return;
    }
    for (row, line) in buffer.chunks_mut(width as usize).enumerate().take(height as usize) {
        let source_y = (row as u64 * film.height as u64 / height as u64) as u32;
        for (column, pixel) in line.iter_mut().enumerate() {
            let source_x = (column as u64 * film.width as u64 / width as u64) as u32;
            let [r, g, b] = film
                .pixel(source_x, source_y)
                .to_array()
                .map(|value| film.encoding.to_u8(value));
            *pixel = (u32::from(r) << 16) | (u32::from(g) << 8) | u32::from(b);
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use glam::Vec3;

    #[test]
    fn windows_shrink_to_the_screen_keeping_the_aspect() {
        assert_eq!(fit_window((400, 300), Some((1920, 1080))), (400, 300));
        assert_eq!(fit_window((4000, 1000), Some((2000, 2000))), (1800, 450));
        assert_eq!(fit_window((400, 300), None), (400, 300));
    }

    #[test]
    fn blit_scales_and_packs_rgb() {
        let mut film = Film::new(2, 1);
        film.pixels[0] = Vec3::new(1.0, 0.0, 0.0);
        film.pixels[1] = Vec3::new(0.0, 0.5, 1.0);
        let mut buffer = vec![7u32; 4 * 2];
        blit(&film, &mut buffer, 4, 2);
        assert_eq!(
            buffer,
            vec![0xFF0000, 0xFF0000, 0x0080FF, 0x0080FF, 0xFF0000, 0xFF0000, 0x0080FF, 0x0080FF]
        );
        // A path-mode film shows its sRGB bytes, as its PNG holds them (0.5 → 188).
        let film = film.encoded(minirt::render::film::Encoding::Srgb);
        blit(&film, &mut buffer, 2, 1);
        assert_eq!(buffer[..2], [0xFF0000, 0x00BCFF]);
    }
}
