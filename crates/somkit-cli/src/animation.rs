//! Animated GIFs assembled from PNG frames (`simulate` and `forage` draw their frames as
//! pictures first, then add them here in order).

use anyhow::{bail, Context, Result};

/// An animated GIF built from PNG frames of one size.
pub(crate) struct GifWriter {
    encoder: gif::Encoder<Vec<u8>>,
    size: (u16, u16),
}

impl GifWriter {
    /// An empty animation of frames of `size` pixels, looping forever.
    pub(crate) fn new(size: (u32, u32)) -> Result<Self> {
        let size = (size.0 as u16, size.1 as u16);
        let mut encoder =
            gif::Encoder::new(Vec::new(), size.0, size.1, &[]).context("cannot start the GIF")?;
        encoder
            .set_repeat(gif::Repeat::Infinite)
            .context("cannot start the GIF")?;
        Ok(GifWriter { encoder, size })
    }

    /// Appends the PNG at `path`, shown for `delay` hundredths of a second.
    pub(crate) fn add_png(&mut self, path: &std::path::Path, delay: u16) -> Result<()> {
        let file = std::fs::File::open(path)
            .with_context(|| format!("cannot read frame {}", path.display()))?;
        let mut decoder = png::Decoder::new(std::io::BufReader::new(file));
        decoder.set_transformations(png::Transformations::EXPAND | png::Transformations::STRIP_16);
        let mut reader = decoder
            .read_info()
            .with_context(|| format!("cannot decode frame {}", path.display()))?;
        let mut buf = vec![0; reader.output_buffer_size()];
        let info = reader
            .next_frame(&mut buf)
            .with_context(|| format!("cannot decode frame {}", path.display()))?;
        if (info.width, info.height) != (self.size.0 as u32, self.size.1 as u32) {
            bail!(
                "frame {} is {} x {}, not {} x {}",
                path.display(),
                info.width,
                info.height,
                self.size.0,
                self.size.1
            );
        }
        let pixels = &buf[..info.line_size * info.height as usize];
        let rgb: Vec<u8> = match info.color_type {
            png::ColorType::Rgb => pixels.to_vec(),
            png::ColorType::Rgba => pixels
                .chunks_exact(4)
                .flat_map(|p| [p[0], p[1], p[2]])
                .collect(),
            png::ColorType::Grayscale => pixels.iter().flat_map(|&g| [g, g, g]).collect(),
            png::ColorType::GrayscaleAlpha => pixels
                .chunks_exact(2)
                .flat_map(|p| [p[0], p[0], p[0]])
                .collect(),
            other => bail!("frame {} has colour type {other:?}", path.display()),
        };
        let mut frame = gif::Frame::from_rgb_speed(self.size.0, self.size.1, &rgb, 10);
        frame.delay = delay;
        self.encoder
            .write_frame(&frame)
            .context("cannot write a GIF frame")?;
        Ok(())
    }

    /// The GIF's bytes.
    pub(crate) fn finish(self) -> Result<Vec<u8>> {
        self.encoder.into_inner().context("cannot finish the GIF")
    }
}
