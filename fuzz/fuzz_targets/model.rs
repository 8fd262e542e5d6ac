//! Model loader: `somkit::Som::from_bytes`, then a few calls on a map that loads.
//!
//! Input: one option byte, then the model file. Byte 0, bit 0: replace the file's last four
//! bytes by the right CRC-32 of the rest, so that mutations get past the checksum and reach
//! the header and payload checks.
#![no_main]

use libfuzzer_sys::fuzz_target;
use somkit::{Samples, Som};

fuzz_target!(|input: &[u8]| {
    let [c, file @ ..] = input else {
        return;
    };
    let mut bytes = file.to_vec();
    if c & 1 != 0 && bytes.len() >= 4 {
        let n = bytes.len() - 4;
        let crc = crc32fast::hash(&bytes[..n]);
        bytes[n..].copy_from_slice(&crc.to_le_bytes());
    }
    let som = match Som::from_bytes(&bytes) {
        Ok(som) => som,
        Err(e) => {
            let _ = e.to_string();
            return;
        }
    };
    // A map that loads is a valid map: nothing below may panic.
    let (units, dim) = (som.units(), som.dim());
    assert_eq!(som.codebook().len(), units * dim);
    let u = som.u_matrix();
    assert_eq!(u.len(), units);
    let zero = vec![0.0f32; dim];
    let bmu = som.bmu(&zero).expect("a vector of the map's dimension");
    assert!(bmu.unit < units);
    let first = som.weights(0).to_vec();
    assert!(som.bmu(&first).expect("a codebook vector").unit < units);
    assert!(som.bmu(&vec![0.0f32; dim + 1]).is_err());
    if units * units * dim <= 1 << 16 {
        let samples = Samples::new(som.codebook(), dim).expect("the codebook as samples");
        let hits = som.hit_map(&samples).expect("hit map of the codebook");
        assert_eq!(hits.iter().sum::<u64>(), units as u64);
        let _ = som.quantization_error(&samples);
        let _ = som.topographic_error(&samples);
        // Without any vote (all counts zero) classifying is an error, not a panic.
        if let Ok(classes) = som.classify(&samples) {
            assert_eq!(classes.len(), units);
        }
    }
    let _ = som.component_plane(0).expect("feature 0 exists");
    // The save format round-trips exactly.
    let again = Som::from_bytes(&som.to_bytes()).expect("a saved map loads");
    assert_eq!(again, som);
});
