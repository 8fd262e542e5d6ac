//! Colour maps: a number in [0, 1] to a colour, by linear interpolation between anchors.
//!
//! The perceptual maps (viridis, magma, inferno) use the nine anchor colours that R's
//! `viridisLite` package gives for `n = 9`; linear interpolation between them stays within
//! a few units of the full 256-entry tables.

/// A sequential colour map.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum Colourmap {
    /// Dark blue through green to yellow (perceptually uniform; the default).
    #[default]
    Viridis,
    /// Black through purple and orange to pale yellow.
    Magma,
    /// Black through purple and red to yellow.
    Inferno,
    /// Black (low) to white (high).
    Grey,
    /// White (low) to black (high).
    GreyReversed,
}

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

const MAGMA: [[u8; 3]; 9] = [
    [0x00, 0x00, 0x04],
    [0x1D, 0x11, 0x47],
    [0x51, 0x12, 0x7C],
    [0x82, 0x26, 0x81],
    [0xB6, 0x36, 0x79],
    [0xE6, 0x51, 0x64],
    [0xFB, 0x88, 0x61],
    [0xFE, 0xC2, 0x87],
    [0xFC, 0xFD, 0xBF],
];

const INFERNO: [[u8; 3]; 9] = [
    [0x00, 0x00, 0x04],
    [0x1F, 0x0C, 0x48],
    [0x55, 0x0F, 0x6D],
    [0x88, 0x22, 0x6A],
    [0xBA, 0x36, 0x55],
    [0xE3, 0x59, 0x32],
    [0xF9, 0x8C, 0x0A],
    [0xF9, 0xC9, 0x32],
    [0xFC, 0xFF, 0xA4],
];

const GREY: [[u8; 3]; 2] = [[0, 0, 0], [255, 255, 255]];
const GREY_REVERSED: [[u8; 3]; 2] = [[255, 255, 255], [0, 0, 0]];

impl Colourmap {
    fn anchors(self) -> &'static [[u8; 3]] {
        match self {
            Colourmap::Viridis => &VIRIDIS,
            Colourmap::Magma => &MAGMA,
            Colourmap::Inferno => &INFERNO,
            Colourmap::Grey => &GREY,
            Colourmap::GreyReversed => &GREY_REVERSED,
        }
    }

    /// The colour at `t`, clamped to [0, 1]; NaN gives the low end.
    pub fn rgb(self, t: f64) -> [u8; 3] {
        let anchors = self.anchors();
        let t = if t.is_nan() { 0.0 } else { t.clamp(0.0, 1.0) };
        let pos = t * (anchors.len() - 1) as f64;
        let i = (pos.floor() as usize).min(anchors.len() - 2);
        let f = pos - i as f64;
        let (a, b) = (anchors[i], anchors[i + 1]);
        let mix =
            |k: usize| (f64::from(a[k]) + f * (f64::from(b[k]) - f64::from(a[k]))).round() as u8;
        [mix(0), mix(1), mix(2)]
    }
}

/// A linear map from a value range onto [0, 1], safe for a constant range.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct Normaliser {
    /// Low end of the range.
    pub lo: f64,
    /// High end of the range (equal to `lo` for constant data).
    pub hi: f64,
}

impl Normaliser {
    /// The range of the finite values in `values`; `None` when there are none.
    pub fn of(values: impl IntoIterator<Item = f64>) -> Option<Normaliser> {
        let mut range: Option<(f64, f64)> = None;
        for v in values.into_iter().filter(|v| v.is_finite()) {
            range = Some(match range {
                None => (v, v),
                Some((lo, hi)) => (lo.min(v), hi.max(v)),
            });
        }
        range.map(|(lo, hi)| Normaliser { lo, hi })
    }

    /// Where `v` falls in the range, clamped to [0, 1]; 0.5 when the range is a point.
    pub fn unit(&self, v: f64) -> f64 {
        let span = self.hi - self.lo;
        if !span.is_finite() || span <= 0.0 {
            0.5
        } else {
            ((v - self.lo) / span).clamp(0.0, 1.0)
        }
    }

    /// The range with a constant range widened so that axes have a non-empty extent.
    pub fn axis_range(&self) -> (f64, f64) {
        if self.hi > self.lo {
            (self.lo, self.hi)
        } else {
            let pad = if self.lo == 0.0 {
                0.5
            } else {
                self.lo.abs() * 0.05
            };
            (self.lo - pad, self.hi + pad)
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn ends_are_the_anchor_colours() {
        assert_eq!(Colourmap::Viridis.rgb(0.0), VIRIDIS[0]);
        assert_eq!(Colourmap::Viridis.rgb(1.0), VIRIDIS[8]);
        assert_eq!(Colourmap::Viridis.rgb(2.0), VIRIDIS[8]);
        assert_eq!(Colourmap::Viridis.rgb(f64::NAN), VIRIDIS[0]);
        assert_eq!(Colourmap::Grey.rgb(0.5), [128, 128, 128]);
        assert_eq!(Colourmap::GreyReversed.rgb(0.0), [255, 255, 255]);
    }

    #[test]
    fn viridis_gets_brighter() {
        let lum = |c: [u8; 3]| 0.2126 * c[0] as f64 + 0.7152 * c[1] as f64 + 0.0722 * c[2] as f64;
        let mut last = -1.0;
        for i in 0..=100 {
            let l = lum(Colourmap::Viridis.rgb(i as f64 / 100.0));
            assert!(l >= last - 0.5);
            last = l;
        }
    }

    #[test]
    fn constant_ranges_do_not_divide_by_zero() {
        let n = Normaliser::of([3.0, 3.0, f64::NAN]).unwrap();
        assert_eq!(n.unit(3.0), 0.5);
        let (lo, hi) = n.axis_range();
        assert!(lo < 3.0 && hi > 3.0);
        assert!(Normaliser::of([f64::NAN]).is_none());
        let z = Normaliser::of([0.0]).unwrap().axis_range();
        assert!(z.0 < 0.0 && z.1 > 0.0);
    }
}
