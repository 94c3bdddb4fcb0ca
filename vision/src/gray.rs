//! A grey-scale image, 0 (black) to 1 (white), row by row: what the camera renders and the
//! detectors read. PNG and JPEG in and out through the `image` crate.

use std::path::Path;

/// Why an image could not be read or written.
#[derive(Debug, thiserror::Error)]
#[error("{path}: {reason}")]
pub struct ImageError {
    /// The file.
    pub path: String,
    /// What went wrong.
    pub reason: String,
}

/// A grey-scale image.
#[derive(Debug, Clone, PartialEq)]
pub struct GrayImage {
    width: usize,
    height: usize,
    pixels: Vec<f32>,
}

impl GrayImage {
    /// A black image.
    pub fn new(width: usize, height: usize) -> Self {
        Self {
            width,
            height,
            pixels: vec![0.0; width * height],
        }
    }

    /// An image from its pixels, row by row; `None` when their number is not `width * height`.
    pub fn from_pixels(width: usize, height: usize, pixels: Vec<f32>) -> Option<Self> {
        (pixels.len() == width * height).then_some(Self {
            width,
            height,
            pixels,
        })
    }

    /// Width, px.
    pub fn width(&self) -> usize {
        self.width
    }

    /// Height, px.
    pub fn height(&self) -> usize {
        self.height
    }

    /// The pixels, row by row.
    pub fn pixels(&self) -> &[f32] {
        &self.pixels
    }

    /// The pixels, row by row, to write.
    pub fn pixels_mut(&mut self) -> &mut [f32] {
        &mut self.pixels
    }

    /// The pixel at column `x`, row `y`.
    pub fn get(&self, x: usize, y: usize) -> f32 {
        self.pixels[y * self.width + x]
    }

    /// Sets the pixel at column `x`, row `y`.
    pub fn set(&mut self, x: usize, y: usize, v: f32) {
        self.pixels[y * self.width + x] = v;
    }

    /// Reads a PNG or JPEG file (colour is turned to grey).
    pub fn load(path: &Path) -> Result<Self, ImageError> {
        let err = |reason: String| ImageError {
            path: path.display().to_string(),
            reason,
        };
        let img = image::ImageReader::open(path)
            .map_err(|e| err(e.to_string()))?
            .with_guessed_format()
            .map_err(|e| err(e.to_string()))?
            .decode()
            .map_err(|e| err(format!("not a PNG or JPEG image it can read ({e})")))?
            .into_luma8();
        let (w, h) = (img.width() as usize, img.height() as usize);
        let pixels = img
            .into_raw()
            .into_iter()
            .map(|v| f32::from(v) / 255.0)
            .collect();
        Ok(Self {
            width: w,
            height: h,
            pixels,
        })
    }

    /// The image as 8-bit grey levels.
    pub fn to_luma8(&self) -> Vec<u8> {
        self.pixels
            .iter()
            .map(|v| (v.clamp(0.0, 1.0) * 255.0).round() as u8)
            .collect()
    }

    /// Writes a PNG file.
    pub fn save_png(&self, path: &Path) -> Result<(), ImageError> {
        let err = |reason: String| ImageError {
            path: path.display().to_string(),
            reason,
        };
        let (w, h) = (
            u32::try_from(self.width).map_err(|e| err(e.to_string()))?,
            u32::try_from(self.height).map_err(|e| err(e.to_string()))?,
        );
        image::save_buffer_with_format(
            path,
            &self.to_luma8(),
            w,
            h,
            image::ExtendedColorType::L8,
            image::ImageFormat::Png,
        )
        .map_err(|e| err(e.to_string()))
    }

    /// The image encoded as a PNG file's bytes.
    pub fn to_png(&self) -> Result<Vec<u8>, image::ImageError> {
        use image::ImageEncoder;
        let mut bytes = Vec::new();
        // Fast: a frame is encoded in the simulation's loop (a third of the default's size
        // more, at a tenth of its time).
        image::codecs::png::PngEncoder::new_with_quality(
            &mut bytes,
            image::codecs::png::CompressionType::Fast,
            image::codecs::png::FilterType::Sub,
        )
        .write_image(
            &self.to_luma8(),
            self.width as u32,
            self.height as u32,
            image::ExtendedColorType::L8,
        )?;
        Ok(bytes)
    }

    /// The part of the image in the box `[x, y, width, height]`, clipped to the image.
    pub fn crop(&self, [x, y, w, h]: [usize; 4]) -> GrayImage {
        let (x0, y0) = (x.min(self.width), y.min(self.height));
        let (x1, y1) = (
            x.saturating_add(w).min(self.width),
            y.saturating_add(h).min(self.height),
        );
        let pixels = (y0..y1)
            .flat_map(|row| self.pixels[row * self.width + x0..row * self.width + x1].iter())
            .copied()
            .collect();
        GrayImage {
            width: x1 - x0,
            height: y1 - y0,
            pixels,
        }
    }

    /// The value below which a fraction `q` of the pixels lie.
    pub fn quantile(&self, q: f64) -> f32 {
        if self.pixels.is_empty() {
            return 0.0;
        }
        // A 256-bin histogram: exact to 8 bits, which is what images hold.
        let mut bins = [0usize; 256];
        for v in &self.pixels {
            bins[(v.clamp(0.0, 1.0) * 255.0 + 0.5) as usize] += 1;
        }
        let target = (q.clamp(0.0, 1.0) * self.pixels.len() as f64) as usize;
        let mut seen = 0;
        for (i, n) in bins.iter().enumerate() {
            seen += n;
            if seen > target {
                return i as f32 / 255.0;
            }
        }
        1.0
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn an_image_goes_through_a_png_file_to_8_bits() {
        let mut img = GrayImage::new(4, 3);
        img.set(1, 2, 0.5);
        img.set(3, 0, 1.0);
        let path = std::env::temp_dir().join(format!("aquachat-gray-{}.png", std::process::id()));
        img.save_png(&path).expect("written");
        let back = GrayImage::load(&path).expect("read");
        let _ = std::fs::remove_file(&path);
        assert_eq!((back.width(), back.height()), (4, 3));
        assert!((back.get(1, 2) - 0.5).abs() < 1.0 / 255.0);
        assert_eq!(back.get(3, 0), 1.0);
        assert_eq!(back.get(0, 0), 0.0);
    }

    #[test]
    fn a_crop_is_clipped_to_the_image_and_encodes_as_png() {
        let img = GrayImage::from_pixels(4, 3, (0..12).map(|i| i as f32 / 11.0).collect())
            .expect("12 px");
        let c = img.crop([2, 1, 5, 5]);
        assert_eq!((c.width(), c.height()), (2, 2));
        assert_eq!(
            c.pixels(),
            &[img.get(2, 1), img.get(3, 1), img.get(2, 2), img.get(3, 2)]
        );
        assert_eq!(img.crop([9, 9, 2, 2]).pixels(), &[] as &[f32]);
        let png = c.to_png().expect("encoded");
        assert_eq!(&png[1..4], b"PNG");
        let back = image::load_from_memory(&png).expect("decoded").to_luma8();
        assert_eq!(back.dimensions(), (2, 2));
    }

    #[test]
    fn a_jpeg_is_read_too_and_colour_turns_grey() {
        let path = std::env::temp_dir().join(format!("aquachat-gray-{}.jpg", std::process::id()));
        // A mid-grey 16 x 16 colour picture: equal red, green and blue stay that grey.
        let rgb = vec![128u8; 16 * 16 * 3];
        image::save_buffer_with_format(
            &path,
            &rgb,
            16,
            16,
            image::ExtendedColorType::Rgb8,
            image::ImageFormat::Jpeg,
        )
        .expect("written");
        let back = GrayImage::load(&path).expect("read");
        let _ = std::fs::remove_file(&path);
        assert_eq!((back.width(), back.height()), (16, 16));
        assert!((back.get(8, 8) - 128.0 / 255.0).abs() < 3.0 / 255.0);
    }

    #[test]
    fn a_file_that_is_no_image_is_named_in_the_error() {
        let path =
            std::env::temp_dir().join(format!("aquachat-gray-{}.png", std::process::id() + 1));
        std::fs::write(&path, b"not an image").expect("written");
        let e = GrayImage::load(&path).expect_err("refused");
        let _ = std::fs::remove_file(&path);
        assert!(e.to_string().contains(&path.display().to_string()), "{e}");
    }

    #[test]
    fn a_quantile_is_read_to_8_bits() {
        let img =
            GrayImage::from_pixels(3, 2, vec![0.0, 0.1, 0.2, 0.3, 0.4, 0.5]).expect("6 pixels");
        assert!((img.quantile(0.5) - 0.3).abs() < 0.01);
        assert_eq!(img.quantile(0.0), 0.0);
    }
}
