//! [`Rgb`]: a color as the scene text writes it, three bytes. The parse
//! stage reads it; the scene model and the renderer use it as it is
//! (`minirt::scene::Rgb` is the same type).

/// A color as written in the file: three bytes.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Default)]
pub struct Rgb(pub [u8; 3]);

impl Rgb {
    /// White, the default light color.
    pub const WHITE: Rgb = Rgb([255, 255, 255]);

    /// The color as linear values in [0, 1] (the file's values divided by 255).
    pub fn to_unit(self) -> glam::Vec3 {
        glam::Vec3::new(self.0[0] as f32, self.0[1] as f32, self.0[2] as f32) / 255.0
    }
}
