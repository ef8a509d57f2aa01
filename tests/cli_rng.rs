//! The sweep's random generator (`src/bin/slidemode/rng.rs`): SplitMix64 against its
//! reference outputs, the per-sample streams, and the uniform and normal draws.

// The module is compiled here whole; not every item is used by the tests.
#![allow(dead_code)]

#[path = "../src/bin/slidemode/rng.rs"]
mod rng;

use rng::SplitMix;

#[test]
fn splitmix64_gives_its_reference_outputs() {
    // The first outputs from seed 0 of the reference splitmix64.c (Vigna), also the
    // published test vector of SplittableRandom-style generators.
    let mut g = SplitMix::new(0);
    let got: Vec<u64> = (0..4).map(|_| g.next_u64()).collect();
    assert_eq!(
        got,
        [
            0xe220_a839_7b1d_cdaf,
            0x6e78_9e6a_a1b9_65f4,
            0x06c4_5d18_8009_454f,
            0xf88b_b8a8_724c_81ec
        ]
    );
}

#[test]
fn a_samples_stream_is_seeded_from_the_seed_and_its_index() {
    // Sample i's state is next_u64(seed) ^ i·0xD1B54A32D192ED03; these first outputs were
    // computed by an independent implementation of that rule (Python, 64-bit wrapping).
    assert_eq!(SplitMix::for_sample(0, 0).next_u64(), 0xa706_dd2f_4d19_7e6f);
    assert_eq!(SplitMix::for_sample(0, 1).next_u64(), 0xf161_3462_2437_0df2);
    assert_eq!(
        SplitMix::for_sample(42, 7).next_u64(),
        0x0d44_71d7_a7c7_c61c
    );
    // The same (seed, index) gives the same stream; neighbours differ.
    let first = |s, i| SplitMix::for_sample(s, i).next_u64();
    assert_eq!(first(9, 1000), first(9, 1000));
    let firsts: std::collections::BTreeSet<u64> = (0..1000).map(|i| first(9, i)).collect();
    assert_eq!(firsts.len(), 1000);
}

#[test]
fn uniform_draws_fill_the_unit_interval() {
    let mut g = SplitMix::new(1);
    let n = 100_000;
    let draws: Vec<f64> = (0..n).map(|_| g.next_f64()).collect();
    assert!(draws.iter().all(|&u| (0.0..1.0).contains(&u)));
    // Mean 1/2 and variance 1/12, each within about 5 standard errors.
    let mean = draws.iter().sum::<f64>() / n as f64;
    let var = draws.iter().map(|u| (u - mean).powi(2)).sum::<f64>() / n as f64;
    assert!((mean - 0.5).abs() < 5e-3, "mean {mean}");
    assert!((var - 1.0 / 12.0).abs() < 2e-3, "variance {var}");
    // The top 53 bits of the next output, scaled by 2⁻⁵³.
    let mut a = SplitMix::new(0);
    assert_eq!(
        a.next_f64(),
        (0xe220_a839_7b1d_cdafu64 >> 11) as f64 / 2f64.powi(53)
    );
}

#[test]
fn normal_draws_have_zero_mean_and_unit_variance() {
    let mut g = SplitMix::new(2);
    let n = 100_000;
    let draws: Vec<f64> = (0..n).map(|_| g.next_normal()).collect();
    assert!(draws.iter().all(|z| z.is_finite()));
    let mean = draws.iter().sum::<f64>() / n as f64;
    let var = draws.iter().map(|z| (z - mean).powi(2)).sum::<f64>() / n as f64;
    // Standard errors: 1/√n ≈ 0.003 for the mean, √(2/n) ≈ 0.0045 for the variance.
    assert!(mean.abs() < 0.015, "mean {mean}");
    assert!((var - 1.0).abs() < 0.025, "variance {var}");
    // Symmetric: as many draws below 0 as above, and about 68.3 % within one σ.
    let below = draws.iter().filter(|&&z| z < 0.0).count() as f64 / n as f64;
    let within = draws.iter().filter(|z| z.abs() < 1.0).count() as f64 / n as f64;
    assert!((below - 0.5).abs() < 0.008, "below 0: {below}");
    assert!((within - 0.6827).abs() < 0.008, "within 1σ: {within}");
}
