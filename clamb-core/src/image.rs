//! The grey image as the IPU receives it (ICD image record: 8-bit or 16-bit grey, row-major).

use thiserror::Error;

/// Significant bits per pixel of an image record (ICD: `format` 0 = 8-bit, 1 = 16-bit).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum BitDepth {
    /// 8 significant bits (values 0 to 255).
    Eight,
    /// 16 significant bits.
    Sixteen,
}

impl BitDepth {
    /// The largest pixel value (the saturation level).
    pub fn max_value(self) -> u16 {
        match self {
            BitDepth::Eight => u8::MAX as u16,
            BitDepth::Sixteen => u16::MAX,
        }
    }
}

/// Why pixels do not make an image.
#[derive(Debug, Error, PartialEq, Eq)]
#[non_exhaustive]
pub enum ImageError {
    /// The width or height is zero.
    #[error("image size {width} x {height} is empty")]
    Empty {
        /// Width given.
        width: usize,
        /// Height given.
        height: usize,
    },
    /// The pixel count is not `width * height`.
    #[error("image of {width} x {height} needs {expected} pixels, got {actual}")]
    WrongPixelCount {
        /// Width given.
        width: usize,
        /// Height given.
        height: usize,
        /// `width * height`.
        expected: usize,
        /// Pixels given.
        actual: usize,
    },
    /// An 8-bit image holds a value above 255.
    #[error("pixel value {value} exceeds the 8-bit range")]
    ValueOutOfRange {
        /// The first such value.
        value: u16,
    },
}

/// A row-major grey image. Pixel (x, y) is column x, row y; the centre of pixel (0, 0) is (0.0, 0.0).
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct GrayImage {
    width: usize,
    height: usize,
    bit_depth: BitDepth,
    pixels: Vec<u16>,
}

impl GrayImage {
    /// Wraps `pixels` (row-major, `width * height` values) checking size and, for 8-bit, range.
    pub fn new(
        width: usize,
        height: usize,
        bit_depth: BitDepth,
        pixels: Vec<u16>,
    ) -> Result<Self, ImageError> {
        if width == 0 || height == 0 {
            return Err(ImageError::Empty { width, height });
        }
        let expected = width.saturating_mul(height);
        if pixels.len() != expected {
            return Err(ImageError::WrongPixelCount {
                width,
                height,
                expected,
                actual: pixels.len(),
            });
        }
        if bit_depth == BitDepth::Eight
            && let Some(&value) = pixels.iter().find(|&&v| v > u8::MAX as u16)
        {
            return Err(ImageError::ValueOutOfRange { value });
        }
        Ok(Self {
            width,
            height,
            bit_depth,
            pixels,
        })
    }

    /// An 8-bit image from bytes.
    pub fn from_u8(width: usize, height: usize, bytes: &[u8]) -> Result<Self, ImageError> {
        Self::new(
            width,
            height,
            BitDepth::Eight,
            bytes.iter().map(|&b| b as u16).collect(),
        )
    }

    /// Columns.
    pub fn width(&self) -> usize {
        self.width
    }

    /// Rows.
    pub fn height(&self) -> usize {
        self.height
    }

    /// Significant bits per pixel.
    pub fn bit_depth(&self) -> BitDepth {
        self.bit_depth
    }

    /// Row-major pixel values.
    pub fn pixels(&self) -> &[u16] {
        &self.pixels
    }

    /// The pixel buffer, for reuse.
    pub fn into_pixels(self) -> Vec<u16> {
        self.pixels
    }

    /// The pixel samples as the image record carries them (ICD ST[13]): one byte per pixel for
    /// 8-bit, two big-endian bytes for 16-bit. PGM files store them the same way.
    pub fn sample_bytes(&self) -> Vec<u8> {
        match self.bit_depth {
            BitDepth::Eight => self.pixels.iter().map(|&v| v as u8).collect(),
            BitDepth::Sixteen => self.pixels.iter().flat_map(|v| v.to_be_bytes()).collect(),
        }
    }

    /// The value of pixel (x, y). Panics if out of bounds (a caller contract violation).
    pub fn get(&self, x: usize, y: usize) -> u16 {
        assert!(
            x < self.width && y < self.height,
            "pixel ({x}, {y}) outside image"
        );
        self.pixels[y * self.width + x]
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn rejects_wrong_sizes_and_ranges() {
        assert_eq!(
            GrayImage::new(0, 4, BitDepth::Eight, vec![]),
            Err(ImageError::Empty {
                width: 0,
                height: 4
            })
        );
        assert_eq!(
            GrayImage::new(2, 2, BitDepth::Eight, vec![0; 3]),
            Err(ImageError::WrongPixelCount {
                width: 2,
                height: 2,
                expected: 4,
                actual: 3
            })
        );
        assert_eq!(
            GrayImage::new(1, 1, BitDepth::Eight, vec![256]),
            Err(ImageError::ValueOutOfRange { value: 256 })
        );
        let img = GrayImage::new(2, 1, BitDepth::Sixteen, vec![7, 65535]).unwrap();
        assert_eq!(img.get(1, 0), 65535);
        assert_eq!(img.bit_depth().max_value(), 65535);
    }
}
