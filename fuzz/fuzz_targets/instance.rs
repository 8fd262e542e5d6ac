//! Instance parser: `somkit_assign::Instance::from_json` and `from_csv`, and the round trip
//! through `to_json` / `to_csv` of an instance that parses.
//!
//! Input: one option byte (bit 0: CSV rather than JSON), then the text (invalid UTF-8 is
//! replaced, so that every input reaches the parser).
#![no_main]

use libfuzzer_sys::fuzz_target;
use somkit_assign::Instance;

fuzz_target!(|input: &[u8]| {
    let [c, text @ ..] = input else {
        return;
    };
    let text = String::from_utf8_lossy(text);
    let parsed = if c & 1 != 0 {
        Instance::from_csv(&text)
    } else {
        Instance::from_json(&text)
    };
    let inst = match parsed {
        Ok(inst) => inst,
        Err(e) => {
            let _ = e.to_string();
            return;
        }
    };
    assert!(inst.num_robots() > 0 && inst.num_targets() > 0);
    if let Some(d) = inst.demands() {
        assert_eq!(d.len(), inst.num_targets());
    }
    let _ = inst.check_cover();
    let _ = inst.total_demand();
    let _ = inst.bounding_box();
    if inst.num_targets() <= 256 {
        let _ = inst.min_target_separation();
    }
    assert_eq!(
        Instance::from_json(&inst.to_json()).expect("own JSON"),
        inst
    );
    assert_eq!(Instance::from_csv(&inst.to_csv()).expect("own CSV"), inst);
});
