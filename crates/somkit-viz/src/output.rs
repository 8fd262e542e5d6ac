//! Where pictures go: the format chosen by the file name, the bundled font, and atomic
//! writes (a picture is rendered to a temporary file in the target folder, then renamed, so
//! that a reader never sees a half-written file).

use std::fs::{self, OpenOptions};
use std::io::Write;
use std::path::{Path, PathBuf};
use std::sync::atomic::{AtomicU64, Ordering};
use std::sync::OnceLock;

use plotters::coord::Shift;
use plotters::prelude::*;
use plotters::style::{register_font, FontStyle};

use crate::error::{Result, VizError};

/// DejaVu Sans, from Debian's `fonts-dejavu-core` (licence in `assets/`).
static FONT_BYTES: &[u8] = include_bytes!("../assets/DejaVuSans.ttf");

/// The family name every picture asks plotters for.
pub(crate) const FONT_FAMILY: &str = "sans-serif";

/// Largest width or height accepted, in pixels.
pub const MAX_SIDE: u32 = 16_384;

/// Largest number of pixels accepted (width × height).
pub const MAX_PIXELS: u64 = 50_000_000;

/// A picture file format.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Format {
    /// Portable Network Graphics (raster, RGB).
    Png,
    /// Scalable Vector Graphics (text stays text, drawn in the viewer's sans-serif font).
    Svg,
}

impl Format {
    /// The format named by the path's extension (`.png` or `.svg`, any letter case).
    pub fn from_path(path: &Path) -> Result<Format> {
        let ext = path
            .extension()
            .and_then(|e| e.to_str())
            .map(str::to_ascii_lowercase);
        match ext.as_deref() {
            Some("png") => Ok(Format::Png),
            Some("svg") => Ok(Format::Svg),
            _ => Err(VizError::UnsupportedFormat {
                path: path.to_path_buf(),
            }),
        }
    }
}

/// Something that draws itself onto any plotters backend.
pub(crate) trait Scene {
    /// Draws the picture on `root` (already filled white).
    fn draw<DB: DrawingBackend>(&self, root: &DrawingArea<DB, Shift>) -> Result<()>;
}

/// Registers the bundled font with plotters, once per process.
pub(crate) fn ensure_font() -> Result<()> {
    static REGISTERED: OnceLock<bool> = OnceLock::new();
    let ok = *REGISTERED
        .get_or_init(|| register_font(FONT_FAMILY, FontStyle::Normal, FONT_BYTES).is_ok());
    if ok {
        Ok(())
    } else {
        Err(VizError::Font)
    }
}

/// Checks a picture size against the limits.
pub(crate) fn check_size((w, h): (u32, u32)) -> Result<()> {
    if w < 16 || h < 16 || w > MAX_SIDE || h > MAX_SIDE || u64::from(w) * u64::from(h) > MAX_PIXELS
    {
        return Err(VizError::InvalidInput {
            what: "size",
            reason: format!(
                "{w} x {h} pixels; each side must be 16..={MAX_SIDE} and the area at most {MAX_PIXELS} pixels"
            ),
        });
    }
    Ok(())
}

/// Renders `scene` at `size` pixels and writes it to `path` atomically.
pub(crate) fn render<S: Scene>(path: &Path, size: (u32, u32), scene: &S) -> Result<()> {
    let format = Format::from_path(path)?;
    check_size(size)?;
    ensure_font()?;
    let bytes = match format {
        Format::Png => {
            let mut buf = vec![0u8; size.0 as usize * size.1 as usize * 3];
            {
                let root = BitMapBackend::with_buffer(&mut buf, size).into_drawing_area();
                root.fill(&WHITE)?;
                scene.draw(&root)?;
                root.present()?;
            }
            encode_png(path, &buf, size)?
        }
        Format::Svg => {
            let mut text = String::new();
            {
                let root = SVGBackend::with_string(&mut text, size).into_drawing_area();
                root.fill(&WHITE)?;
                scene.draw(&root)?;
                root.present()?;
            }
            text.into_bytes()
        }
    };
    write_atomic(path, &bytes)
}

/// Encodes an RGB buffer as PNG.
fn encode_png(path: &Path, rgb: &[u8], (w, h): (u32, u32)) -> Result<Vec<u8>> {
    let encode_err = |e: png::EncodingError| VizError::Encode {
        path: path.to_path_buf(),
        message: e.to_string(),
    };
    let mut out = Vec::with_capacity(rgb.len() / 4);
    {
        let mut encoder = png::Encoder::new(&mut out, w, h);
        encoder.set_color(png::ColorType::Rgb);
        encoder.set_depth(png::BitDepth::Eight);
        let mut writer = encoder.write_header().map_err(encode_err)?;
        writer.write_image_data(rgb).map_err(encode_err)?;
        writer.finish().map_err(encode_err)?;
    }
    Ok(out)
}

/// Removes a temporary file on drop unless it was renamed into place.
struct TempGuard {
    path: Option<PathBuf>,
}

impl Drop for TempGuard {
    fn drop(&mut self) {
        if let Some(p) = self.path.take() {
            let _ = fs::remove_file(p);
        }
    }
}

/// Writes `bytes` to `path` through a temporary file in the same folder and a rename.
pub(crate) fn write_atomic(path: &Path, bytes: &[u8]) -> Result<()> {
    static COUNTER: AtomicU64 = AtomicU64::new(0);
    let io_err = |error| VizError::Io {
        path: path.to_path_buf(),
        error,
    };
    let name = path
        .file_name()
        .ok_or_else(|| VizError::UnsupportedFormat {
            path: path.to_path_buf(),
        })?
        .to_string_lossy()
        .into_owned();
    let dir = match path.parent() {
        Some(d) if !d.as_os_str().is_empty() => d,
        _ => Path::new("."),
    };
    let mut attempt = 0;
    let (tmp, mut file) = loop {
        let n = COUNTER.fetch_add(1, Ordering::Relaxed);
        let tmp = dir.join(format!(".{name}.{}.{n}.tmp", std::process::id()));
        match OpenOptions::new().write(true).create_new(true).open(&tmp) {
            Ok(f) => break (tmp, f),
            Err(e) if e.kind() == std::io::ErrorKind::AlreadyExists && attempt < 64 => {
                attempt += 1;
            }
            Err(e) => return Err(io_err(e)),
        }
    };
    let mut guard = TempGuard {
        path: Some(tmp.clone()),
    };
    file.write_all(bytes).map_err(io_err)?;
    file.sync_all().map_err(io_err)?;
    drop(file);
    fs::rename(&tmp, path).map_err(io_err)?;
    guard.path = None;
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn format_follows_the_extension() {
        assert_eq!(
            Format::from_path(Path::new("a/b.png")).unwrap(),
            Format::Png
        );
        assert_eq!(Format::from_path(Path::new("b.SVG")).unwrap(), Format::Svg);
        for bad in ["b.jpg", "b", "png", "b.png.txt"] {
            assert!(matches!(
                Format::from_path(Path::new(bad)),
                Err(VizError::UnsupportedFormat { .. })
            ));
        }
    }

    #[test]
    fn sizes_are_bounded() {
        assert!(check_size((100, 100)).is_ok());
        assert!(check_size((0, 100)).is_err());
        assert!(check_size((MAX_SIDE + 1, 100)).is_err());
        assert!(check_size((MAX_SIDE, MAX_SIDE)).is_err());
    }

    #[test]
    fn atomic_write_leaves_only_the_target() {
        let dir = std::env::temp_dir().join(format!("somkit-viz-aw-{}", std::process::id()));
        fs::create_dir_all(&dir).unwrap();
        let target = dir.join("x.svg");
        write_atomic(&target, b"one").unwrap();
        write_atomic(&target, b"two").unwrap();
        assert_eq!(fs::read(&target).unwrap(), b"two");
        let names: Vec<_> = fs::read_dir(&dir)
            .unwrap()
            .map(|e| e.unwrap().file_name())
            .collect();
        assert_eq!(names.len(), 1);
        let missing = dir.join("no/such/dir/x.svg");
        assert!(matches!(
            write_atomic(&missing, b"x"),
            Err(VizError::Io { .. })
        ));
        fs::remove_dir_all(&dir).unwrap();
    }

    #[test]
    fn the_bundled_font_loads() {
        ensure_font().unwrap();
    }
}
