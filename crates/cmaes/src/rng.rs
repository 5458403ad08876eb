//! Small, self-contained random number generators, so that results never depend on a
//! dependency's version.
//!
//! [`SplitMix64`] is public: it seeds the optimizer's own generator, and it is small and good
//! enough for seeded test data, random restarts or Monte Carlo draws in code that uses this
//! crate, so that such code needs no copy of its own. The optimizer samples its candidates
//! with `xoshiro256**` (Blackman & Vigna 2018), seeded by four SplitMix64 outputs, and draws
//! normal deviates by Marsaglia's polar method; that generator is internal.
//!
//! Neither generator is cryptographically secure.

/// SplitMix64 (Steele, Lea & Flood 2014, "Fast splittable pseudorandom number
/// generators"), exactly as in Vigna's reference `splitmix64.c`: a Weyl sequence with
/// increment `0x9E37_79B9_7F4A_7C15` scrambled by the variant-13 finalizer of MurmurHash3
/// (multipliers `0xBF58_476D_1CE4_E5B9` and `0x94D0_49BB_1331_11EB`, shifts 30, 27, 31).
///
/// Its state is a single `u64`; every seed, zero included, gives a full-period stream of
/// 2⁶⁴ outputs. The same seed always gives the same stream, on every platform.
///
/// ```
/// use bipop_cmaes::rng::SplitMix64;
///
/// let mut rng = SplitMix64::new(1_234_567);
/// assert_eq!(rng.next_u64(), 6_457_827_717_110_365_317);
/// let u = rng.uniform();
/// assert!((0.0..1.0).contains(&u));
/// let x = rng.uniform_in(-5.0, 5.0);
/// assert!((-5.0..=5.0).contains(&x));
/// ```
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct SplitMix64 {
    state: u64,
}

impl SplitMix64 {
    /// A generator whose state is `seed`; its first output is the mix of
    /// `seed + 0x9E37_79B9_7F4A_7C15`.
    pub fn new(seed: u64) -> Self {
        Self { state: seed }
    }

    /// The next 64 random bits.
    pub fn next_u64(&mut self) -> u64 {
        self.state = self.state.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = self.state;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        z ^ (z >> 31)
    }

    /// Uniform on [0, 1): the top 53 bits of [`next_u64`](Self::next_u64) divided by 2⁵³,
    /// so every value is a multiple of 2⁻⁵³ and the conversion is exact.
    pub fn uniform(&mut self) -> f64 {
        unit_f64(self.next_u64())
    }

    /// `a + (b − a) · u` with `u` from [`uniform`](Self::uniform): uniform on [a, b) for
    /// `a < b` (rounding of the product may return `b` itself when `a` and `b` differ
    /// greatly in magnitude). One output of the stream per call.
    pub fn uniform_in(&mut self, a: f64, b: f64) -> f64 {
        a + (b - a) * self.uniform()
    }
}

/// The top 53 bits of `bits` as a multiple of 2⁻⁵³ in [0, 1).
fn unit_f64(bits: u64) -> f64 {
    (bits >> 11) as f64 * (1.0 / (1u64 << 53) as f64)
}

/// xoshiro256** (Blackman & Vigna 2018, "Scrambled linear pseudorandom number generators"),
/// seeded by four consecutive [`SplitMix64`] outputs, with standard normal deviates by
/// Marsaglia's polar method. The optimizer's only source of randomness.
#[derive(Debug, Clone)]
pub(crate) struct Xoshiro256 {
    s: [u64; 4],
    /// Second deviate of the last polar-method pair, returned by the next `normal` call.
    spare: Option<f64>,
}

impl Xoshiro256 {
    pub(crate) fn new(seed: u64) -> Self {
        let mut seeder = SplitMix64::new(seed);
        let s = [
            seeder.next_u64(),
            seeder.next_u64(),
            seeder.next_u64(),
            seeder.next_u64(),
        ];
        Self { s, spare: None }
    }

    fn next_u64(&mut self) -> u64 {
        let result = self.s[1].wrapping_mul(5).rotate_left(7).wrapping_mul(9);
        let t = self.s[1] << 17;
        self.s[2] ^= self.s[0];
        self.s[3] ^= self.s[1];
        self.s[1] ^= self.s[2];
        self.s[0] ^= self.s[3];
        self.s[2] ^= t;
        self.s[3] = self.s[3].rotate_left(45);
        result
    }

    /// Uniform on [0, 1) with 53 random bits.
    pub(crate) fn uniform(&mut self) -> f64 {
        unit_f64(self.next_u64())
    }

    /// Standard normal deviate (Marsaglia's polar method, the second deviate is cached).
    pub(crate) fn normal(&mut self) -> f64 {
        if let Some(v) = self.spare.take() {
            return v;
        }
        loop {
            let u = 2.0 * self.uniform() - 1.0;
            let v = 2.0 * self.uniform() - 1.0;
            let s = u * u + v * v;
            if s > 0.0 && s < 1.0 {
                let f = (-2.0 * s.ln() / s).sqrt();
                self.spare = Some(v * f);
                return u * f;
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Outputs of Vigna's reference `splitmix64.c`, as published with the Rosetta Code task
    /// (seed 1234567) and in the tests of the `rand_xoshiro` crate (seed
    /// 1477776061723855037).
    #[test]
    fn splitmix64_matches_the_reference_outputs() {
        let cases: [(u64, [u64; 5]); 2] = [
            (
                1_234_567,
                [
                    6457827717110365317,
                    3203168211198807973,
                    9817491932198370423,
                    4593380528125082431,
                    16408922859458223821,
                ],
            ),
            (
                1_477_776_061_723_855_037,
                [
                    1985237415132408290,
                    2979275885539914483,
                    13511426838097143398,
                    8488337342461049707,
                    15141737807933549159,
                ],
            ),
        ];
        for (seed, expected) in cases {
            let mut rng = SplitMix64::new(seed);
            let got: Vec<u64> = (0..5).map(|_| rng.next_u64()).collect();
            assert_eq!(got, expected, "seed {seed}");
        }
    }

    #[test]
    fn splitmix64_uniforms_use_one_output_each() {
        let mut bits = SplitMix64::new(99);
        let mut unit = SplitMix64::new(99);
        let mut range = SplitMix64::new(99);
        for _ in 0..10_000 {
            let b = bits.next_u64();
            let u = unit.uniform();
            assert_eq!(u, (b >> 11) as f64 / (1u64 << 53) as f64);
            assert!((0.0..1.0).contains(&u));
            assert_eq!(range.uniform_in(-2.0, 3.0), -2.0 + 5.0 * u);
        }
        // Extremes: all-zero and all-one top bits.
        assert_eq!(unit_f64(0), 0.0);
        assert_eq!(unit_f64(u64::MAX), 1.0 - f64::EPSILON / 2.0);
    }

    #[test]
    fn xoshiro_is_seeded_by_splitmix64() {
        let mut seeder = SplitMix64::new(42);
        let rng = Xoshiro256::new(42);
        assert_eq!(rng.s, [(); 4].map(|()| seeder.next_u64()));
    }

    #[test]
    fn normal_deviates_are_reproducible_and_standard() {
        let mut a = Xoshiro256::new(42);
        let mut b = Xoshiro256::new(42);
        let n = 200_000;
        let mut sum = 0.0;
        let mut sq = 0.0;
        for _ in 0..n {
            let x = a.normal();
            assert_eq!(x.to_bits(), b.normal().to_bits());
            sum += x;
            sq += x * x;
        }
        let mean = sum / n as f64;
        let var = sq / n as f64 - mean * mean;
        assert!(
            mean.abs() < 0.01 && (var - 1.0).abs() < 0.01,
            "{mean} {var}"
        );
    }
}
