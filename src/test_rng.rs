//! The deterministic pseudo-random numbers the unit tests lay out clouds and offsets with
//! (Knuth's MMIX linear congruential generator, top 53 bits). Test-only; not in SPHysics.

/// Uniform numbers in [0, 1) from `seed`, the same sequence on every platform.
pub fn uniform(mut seed: u64) -> impl FnMut() -> f64 {
    move || {
        seed = seed
            .wrapping_mul(6364136223846793005)
            .wrapping_add(1442695040888963407);
        (seed >> 11) as f64 / (1u64 << 53) as f64
    }
}
