//! The page's colours: a sequential map for continuous values and a categorical palette
//! for clusters and labels. The page draws with exactly these tables (they are embedded in
//! it), so a cell's colour can be checked against [`sequential_index`] and [`SEQUENTIAL`].

/// Entries of the sequential table.
pub const LEVELS: usize = 256;

/// The nine anchors of viridis (R's viridisLite for n = 9), interpolated linearly into the
/// 256 entries of [`SEQUENTIAL`].
const VIRIDIS: [[u8; 3]; 9] = [
    [0x44, 0x01, 0x54],
    [0x47, 0x2D, 0x7B],
    [0x3B, 0x52, 0x8B],
    [0x2C, 0x72, 0x8E],
    [0x21, 0x90, 0x8C],
    [0x27, 0xAD, 0x81],
    [0x5D, 0xC8, 0x63],
    [0xAA, 0xDC, 0x32],
    [0xFD, 0xE7, 0x25],
];

/// The sequential table, dark blue (low) to yellow (high).
pub static SEQUENTIAL: std::sync::LazyLock<[[u8; 3]; LEVELS]> = std::sync::LazyLock::new(|| {
    let mut table = [[0u8; 3]; LEVELS];
    for (i, entry) in table.iter_mut().enumerate() {
        let x = i as f64 / (LEVELS - 1) as f64 * (VIRIDIS.len() - 1) as f64;
        let lo = (x.floor() as usize).min(VIRIDIS.len() - 2);
        let f = x - lo as f64;
        for c in 0..3 {
            let (a, b) = (VIRIDIS[lo][c] as f64, VIRIDIS[lo + 1][c] as f64);
            entry[c] = (a + (b - a) * f).round() as u8;
        }
    }
    table
});

/// Categorical colours (Tableau 10, then their lighter partners): cluster or class `i`
/// takes entry `i % 20`.
pub const CATEGORICAL: [[u8; 3]; 20] = [
    [0x1f, 0x77, 0xb4],
    [0xff, 0x7f, 0x0e],
    [0x2c, 0xa0, 0x2c],
    [0xd6, 0x27, 0x28],
    [0x94, 0x67, 0xbd],
    [0x8c, 0x56, 0x4b],
    [0xe3, 0x77, 0xc2],
    [0x7f, 0x7f, 0x7f],
    [0xbc, 0xbd, 0x22],
    [0x17, 0xbe, 0xcf],
    [0xae, 0xc7, 0xe8],
    [0xff, 0xbb, 0x78],
    [0x98, 0xdf, 0x8a],
    [0xff, 0x98, 0x96],
    [0xc5, 0xb0, 0xd5],
    [0xc4, 0x9c, 0x94],
    [0xf7, 0xb6, 0xd2],
    [0xc7, 0xc7, 0xc7],
    [0xdb, 0xdb, 0x8d],
    [0x9e, 0xda, 0xe5],
];

/// The colour of a unit that has no value in a categorical view (a unit without samples
/// when colouring by label).
pub const EMPTY: [u8; 3] = [0xee, 0xee, 0xee];

/// The sequential entry for `value` on the range `lo..=hi`:
/// ⌊(value − lo)/(hi − lo)·255 + ½⌋, clamped to the table; the middle entry when the range
/// is empty. The page computes the same formula in its script.
///
/// ```
/// use somkit_explore::palette::sequential_index;
/// assert_eq!(sequential_index(0.0, 0.0, 2.0), 0);
/// assert_eq!(sequential_index(1.0, 0.0, 2.0), 128);
/// assert_eq!(sequential_index(2.0, 0.0, 2.0), 255);
/// assert_eq!(sequential_index(5.0, 5.0, 5.0), 128);
/// ```
pub fn sequential_index(value: f64, lo: f64, hi: f64) -> usize {
    let t = if hi > lo {
        (value - lo) / (hi - lo)
    } else {
        0.5
    };
    ((t * (LEVELS - 1) as f64 + 0.5).floor().max(0.0) as usize).min(LEVELS - 1)
}

/// `#rrggbb`.
pub fn hex([r, g, b]: [u8; 3]) -> String {
    format!("#{r:02x}{g:02x}{b:02x}")
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_table_runs_through_the_anchors() {
        assert_eq!(SEQUENTIAL[0], VIRIDIS[0]);
        assert_eq!(SEQUENTIAL[LEVELS - 1], VIRIDIS[8]);
        assert_eq!(hex(SEQUENTIAL[0]), "#440154");
    }
}
