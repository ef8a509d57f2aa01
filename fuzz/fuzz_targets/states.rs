//! The states file of `slidemode dynamics`: any text, for any robot size 1..=12 (the
//! first input byte), gives validated states or a typed `StatesError`, never a panic.
#![no_main]

use libfuzzer_sys::fuzz_target;

#[allow(dead_code)]
#[path = "../../src/bin/slidemode/states.rs"]
mod states;

fuzz_target!(|data: &[u8]| {
    let Some((&first, rest)) = data.split_first() else {
        return;
    };
    let Ok(text) = std::str::from_utf8(rest) else {
        return;
    };
    let dof = 1 + usize::from(first % 12);
    if let Ok(s) = states::parse_states(text, dof) {
        // What is accepted has the robot's shape everywhere.
        for rows in [&s.q, &s.v, &s.a, &s.tau2] {
            assert!(rows.iter().all(|r| r.len() == dof));
        }
    }
});
