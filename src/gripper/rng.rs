//! The random stream of a run: xoshiro256++ (Blackman and Vigna, "Scrambled linear
//! pseudorandom number generators", 2021), seeded through SplitMix64 from `(seed, run)`.
//!
//! Implemented here rather than taken from `rand` for two reasons. Reproducibility: `StdRng` is
//! documented as free to change its algorithm between `rand` versions, and a run's output should
//! not change with a dependency update. Speed: the simulator draws one number per particle that
//! lands, and xoshiro256++ costs a handful of instructions where ChaCha12 costs several times
//! more (measured with callgrind). Statistical quality is ample for this use (it passes BigCrush).
//! It implements `rand::RngCore`, so `rand`'s uniform ranges (`gen_range`) are used on top.

use rand::RngCore;

/// SplitMix64's step: a bijective mix of 64 bits.
pub fn splitmix64(mut z: u64) -> u64 {
    z = z.wrapping_add(0x9E37_79B9_7F4A_7C15);
    z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
    z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
    z ^ (z >> 31)
}

/// xoshiro256++.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Xoshiro256pp {
    s: [u64; 4],
}

impl Xoshiro256pp {
    /// The stream of run `run` under `seed` (the state is filled by SplitMix64, never all zero).
    pub fn for_run(seed: u64, run: u64) -> Xoshiro256pp {
        let mut z = seed ^ splitmix64(run ^ 0x5EED_0FC0_FFEE_0000);
        let mut s = [0u64; 4];
        for v in &mut s {
            z = z.wrapping_add(0x9E37_79B9_7F4A_7C15);
            *v = splitmix64(z);
        }
        if s == [0; 4] {
            s[0] = 1;
        }
        Xoshiro256pp { s }
    }
}

impl RngCore for Xoshiro256pp {
    #[inline]
    fn next_u64(&mut self) -> u64 {
        let s = &mut self.s;
        let result = s[0].wrapping_add(s[3]).rotate_left(23).wrapping_add(s[0]);
        let t = s[1] << 17;
        s[2] ^= s[0];
        s[3] ^= s[1];
        s[1] ^= s[2];
        s[0] ^= s[3];
        s[2] ^= t;
        s[3] = s[3].rotate_left(45);
        result
    }

    #[inline]
    fn next_u32(&mut self) -> u32 {
        (self.next_u64() >> 32) as u32
    }

    fn fill_bytes(&mut self, dest: &mut [u8]) {
        for chunk in dest.chunks_mut(8) {
            let v = self.next_u64().to_le_bytes();
            chunk.copy_from_slice(&v[..chunk.len()]);
        }
    }

    fn try_fill_bytes(&mut self, dest: &mut [u8]) -> Result<(), rand::Error> {
        self.fill_bytes(dest);
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn reference_vector() {
        // xoshiro256++ from the state [1, 2, 3, 4]: the reference implementation's first outputs.
        let mut r = Xoshiro256pp { s: [1, 2, 3, 4] };
        let got: Vec<u64> = (0..3).map(|_| r.next_u64()).collect();
        assert_eq!(got, vec![41943041, 58720359, 3588806011781223]);
        // different runs, different streams
        let a = Xoshiro256pp::for_run(1, 0).next_u64();
        let b = Xoshiro256pp::for_run(1, 1).next_u64();
        assert_ne!(a, b);
    }
}
