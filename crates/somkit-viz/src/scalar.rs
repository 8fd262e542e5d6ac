//! Numbers the pictures accept as data.

/// A number that can be drawn: every picture reads its data as `f64`.
///
/// Implemented for the float and integer types, so that a codebook of `f32`, a U-matrix of
/// `f64` and a hit map of `u64` counts can be passed as they are.
pub trait Scalar: Copy {
    /// The value as `f64` (large integers round to the nearest `f64`).
    fn to_f64(self) -> f64;
}

macro_rules! scalar_as {
    ($($t:ty),*) => {
        $(impl Scalar for $t {
            fn to_f64(self) -> f64 {
                self as f64
            }
        })*
    };
}

scalar_as!(f32, f64, u8, u16, u32, u64, usize, i8, i16, i32, i64, isize);
