//! numpy's default generator, bit for bit: `PCG64(SeedSequence(seed))`
//! and its `uniform`, the draws gymnasium's `np_random` makes. With it a
//! seed gives the same terrain, push and engine noise as in gymnasium, so
//! episodes can be compared one by one, not only in distribution.

use rand_core::RngCore;
use rand_pcg::Pcg64;

/// numpy's `SeedSequence` constants (its `bit_generator.pyx`).
const POOL_SIZE: usize = 4;
const INIT_A: u32 = 0x43b0_d7e5;
const MULT_A: u32 = 0x931e_8875;
const INIT_B: u32 = 0x8b51_f9dd;
const MULT_B: u32 = 0x58f3_8ded;
const MIX_MULT_L: u32 = 0xca01_f9dd;
const MIX_MULT_R: u32 = 0x4973_f715;
const XSHIFT: u32 = 16;

/// numpy's generator as gymnasium seeds it: `np.random.Generator(
/// np.random.PCG64(np.random.SeedSequence(seed)))`.
#[derive(Debug, Clone)]
pub struct NumpyRandom {
    pcg: Pcg64,
}

impl NumpyRandom {
    /// The generator of `seed` (gymnasium's `reset(seed=seed)`).
    pub fn new(seed: u64) -> Self {
        let state = seed_sequence_state(seed);
        let join = |hi: u64, lo: u64| (u128::from(hi) << 64) | u128::from(lo);
        // numpy's pcg64_set_seed: the first two words are the state (high
        // word first), the last two the stream. rand_pcg's `new` then
        // seeds exactly as PCG's reference `srandom` does, which is what
        // numpy runs.
        let pcg = Pcg64::new(join(state[0], state[1]), join(state[2], state[3]));
        Self { pcg }
    }

    /// The next 64 random bits.
    pub fn next_u64(&mut self) -> u64 {
        self.pcg.next_u64()
    }

    /// numpy's `random()`: the top 53 bits as a double in `[0, 1)`.
    pub fn random(&mut self) -> f64 {
        (self.next_u64() >> 11) as f64 * (1.0 / 9_007_199_254_740_992.0)
    }

    /// numpy's `uniform(low, high)`: `low + (high − low) · random()`.
    pub fn uniform(&mut self, low: f64, high: f64) -> f64 {
        low + (high - low) * self.random()
    }
}

/// One word of numpy's `hashmix`, advancing the hash constant.
fn hashmix(value: u32, hash_const: &mut u32) -> u32 {
    let mut v = value ^ *hash_const;
    *hash_const = hash_const.wrapping_mul(MULT_A);
    v = v.wrapping_mul(*hash_const);
    v ^ (v >> XSHIFT)
}

fn mix(x: u32, y: u32) -> u32 {
    let r = MIX_MULT_L
        .wrapping_mul(x)
        .wrapping_sub(MIX_MULT_R.wrapping_mul(y));
    r ^ (r >> XSHIFT)
}

/// `SeedSequence(seed).generate_state(4, np.uint64)`.
fn seed_sequence_state(seed: u64) -> [u64; 4] {
    // The entropy as numpy splits an integer: 32-bit words, least
    // significant first, as many as the value needs (at least one).
    let entropy: Vec<u32> = if seed >> 32 == 0 {
        vec![seed as u32]
    } else {
        vec![seed as u32, (seed >> 32) as u32]
    };
    let mut pool = [0u32; POOL_SIZE];
    let mut hash_const = INIT_A;
    for (i, p) in pool.iter_mut().enumerate() {
        *p = hashmix(entropy.get(i).copied().unwrap_or(0), &mut hash_const);
    }
    for src in 0..POOL_SIZE {
        for dst in 0..POOL_SIZE {
            if src != dst {
                let h = hashmix(pool[src], &mut hash_const);
                pool[dst] = mix(pool[dst], h);
            }
        }
    }
    // Entropy beyond the pool (none for a u64 seed) would be mixed in
    // here; a u64 has at most two words and the pool holds four.
    let mut hash_const = INIT_B;
    let mut words = [0u32; 2 * POOL_SIZE];
    for (i, w) in words.iter_mut().enumerate() {
        let mut v = pool[i % POOL_SIZE] ^ hash_const;
        hash_const = hash_const.wrapping_mul(MULT_B);
        v = v.wrapping_mul(hash_const);
        *w = v ^ (v >> XSHIFT);
    }
    // Viewed as little-endian uint64: pairs of words, low word first.
    std::array::from_fn(|i| u64::from(words[2 * i]) | (u64::from(words[2 * i + 1]) << 32))
}

#[cfg(test)]
mod tests {
    use super::*;

    /// (seed, numpy's first two raw draws, then its `uniform(-1, 1)`),
    /// from `np.random.Generator(np.random.PCG64(np.random.SeedSequence(
    /// seed)))` with numpy 2.4.6: one-word, two-word and extreme seeds.
    const NUMPY: [(u64, [u64; 2], f64); 4] = [
        (
            0,
            [11749869230777074271, 4976686463289251617],
            -0.9180529521276106,
        ),
        (
            7,
            [11530976094092348043, 16550673365885938325],
            0.551371380490387,
        ),
        (
            4_294_967_301,
            [14281546376153053393, 8683300866460616067],
            0.39176068868422975,
        ),
        (
            u64::MAX,
            [12544278110101001871, 15593249672699323225],
            -0.9851938368014799,
        ),
    ];

    #[test]
    fn draws_are_numpys() {
        for (seed, raw, uniform) in NUMPY {
            let mut g = NumpyRandom::new(seed);
            assert_eq!([g.next_u64(), g.next_u64()], raw, "seed {seed}");
            assert_eq!(g.uniform(-1.0, 1.0), uniform, "seed {seed}");
        }
    }

    #[test]
    fn random_is_in_the_unit_interval() {
        let mut g = NumpyRandom::new(3);
        for _ in 0..10_000 {
            let x = g.random();
            assert!((0.0..1.0).contains(&x));
        }
    }
}
