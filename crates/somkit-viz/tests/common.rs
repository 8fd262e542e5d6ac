//! Helpers shared by the tests: a scratch folder and checks on written pictures.

use std::fs::File;
use std::path::{Path, PathBuf};

/// A scratch folder removed when dropped.
pub struct Scratch(tempfile::TempDir);

impl Scratch {
    pub fn new() -> Self {
        Scratch(tempfile::tempdir().expect("temporary folder"))
    }

    pub fn path(&self, name: &str) -> PathBuf {
        self.0.path().join(name)
    }

    /// Names of the files in the folder, sorted.
    pub fn files(&self) -> Vec<String> {
        let mut names: Vec<String> = std::fs::read_dir(self.0.path())
            .unwrap()
            .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
            .collect();
        names.sort();
        names
    }
}

/// Checks that `path` is a PNG of `size` pixels with more than `min_colours` distinct
/// colours (so that something was drawn), and returns its RGB bytes.
pub fn check_png(path: &Path, size: (u32, u32), min_colours: usize) -> Vec<u8> {
    let decoder = png::Decoder::new(File::open(path).expect("png exists"));
    let mut reader = decoder.read_info().expect("png header");
    let mut buf = vec![0; reader.output_buffer_size()];
    let info = reader.next_frame(&mut buf).expect("png data");
    assert_eq!((info.width, info.height), size, "{path:?}");
    assert_eq!(info.color_type, png::ColorType::Rgb);
    buf.truncate(info.buffer_size());
    let mut colours: Vec<[u8; 3]> = buf.chunks(3).map(|c| [c[0], c[1], c[2]]).collect();
    colours.sort_unstable();
    colours.dedup();
    assert!(
        colours.len() > min_colours,
        "{path:?} has only {} colours",
        colours.len()
    );
    buf
}

/// Checks that `path` is an SVG document of `size` pixels holding at least `min_bytes`.
pub fn check_svg(path: &Path, size: (u32, u32), min_bytes: usize) -> String {
    let text = std::fs::read_to_string(path).expect("svg exists");
    assert!(
        text.len() >= min_bytes,
        "{path:?} is only {} bytes",
        text.len()
    );
    assert!(
        text.starts_with(&format!("<svg width=\"{}\" height=\"{}\"", size.0, size.1)),
        "{path:?} starts {:?}",
        &text[..text.len().min(80)]
    );
    assert!(text.trim_end().ends_with("</svg>"));
    text
}

/// Checks both formats written by `draw(path)` for a picture of `size`.
pub fn check_both(
    scratch: &Scratch,
    name: &str,
    size: (u32, u32),
    draw: impl Fn(&Path) -> somkit_viz::Result<()>,
) -> (Vec<u8>, String) {
    let png = scratch.path(&format!("{name}.png"));
    let svg = scratch.path(&format!("{name}.svg"));
    draw(&png).unwrap_or_else(|e| panic!("{name}.png: {e}"));
    draw(&svg).unwrap_or_else(|e| panic!("{name}.svg: {e}"));
    (check_png(&png, size, 2), check_svg(&svg, size, 400))
}

/// Pixel at (x, y) of an RGB buffer `width` pixels wide.
pub fn pixel(rgb: &[u8], width: u32, (x, y): (u32, u32)) -> [u8; 3] {
    let i = ((y * width + x) * 3) as usize;
    [rgb[i], rgb[i + 1], rgb[i + 2]]
}

/// A smooth colour field over a grid.
pub fn field(grid: &somkit::Grid) -> Vec<[f32; 3]> {
    (0..grid.len())
        .map(|u| {
            let (r, c) = grid.coords(u);
            let (y, x) = (
                r as f32 / grid.rows().max(2) as f32,
                c as f32 / grid.cols().max(2) as f32,
            );
            [x, y, 1.0 - x * y]
        })
        .collect()
}
