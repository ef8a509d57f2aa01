//! The URDF loader: any text gives a description or a typed `UrdfError`, never a
//! panic, an abort (deep nesting) or unbounded work.
#![no_main]

use libfuzzer_sys::fuzz_target;
use slidemode::dynamics::{DynamicChain, load_urdf_str};

fuzz_target!(|data: &[u8]| {
    let Ok(xml) = std::str::from_utf8(data) else {
        return;
    };
    if let Ok(desc) = load_urdf_str(xml, "fuzz.urdf") {
        // What loads must also build (or be refused by the validator) and evaluate.
        if let Ok(chain) = DynamicChain::<f64>::from_description(&desc) {
            let mut ws = chain.workspace();
            let q = vec![0.1; chain.dof()];
            let _ = chain.aba(&mut ws, &q, &q, &q);
        }
    }
});
