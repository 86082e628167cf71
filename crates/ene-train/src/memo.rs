//! Scores carried from one generation to the next.
//!
//! The evolver passes part of each population on unchanged (on heart
//! disease, pop 100, about 36 genomes a generation; on digits, pop 26,
//! about 5), and a genome's score on all the scoring rows is a function
//! of its chromosomes alone. Those genomes keep their score instead of
//! being scored again. A batch generation (a new draw of rows) is scored
//! in full.
//!
//! The price is memory: the previous generation is held until the next
//! one is scored, where it used to be dropped as soon as it was evolved.
//!
//! The bookkeeping runs on one thread between two parallel sections, so
//! it is kept to one cheap hash per genome: a longer pause lets the
//! thread pool fall asleep, and waking it costs more than a heart-disease
//! genome's score.

use ene_evolve::{Chromosomes, Genome};
use multiversion::multiversion;

use crate::error::TrainError;
use crate::run::{PopulationScorer, Score};

/// The previous generation's genomes and scores, when it was scored on
/// all rows.
pub(crate) struct ScoreMemo<G> {
    last: Vec<(G, Score)>,
    /// `(fingerprint, index in last)`, sorted.
    sorted: Vec<(u64, usize)>,
    /// The fingerprints of the generation last given to [`ScoreMemo::score`],
    /// for [`ScoreMemo::keep`]; empty after a batch generation, which is
    /// therefore not kept.
    prints: Vec<u64>,
}

impl<G: Genome> ScoreMemo<G> {
    pub(crate) fn new() -> Self {
        Self {
            last: Vec::new(),
            sorted: Vec::new(),
            prints: Vec::new(),
        }
    }

    /// Scores `population` on `rows` (all when `None`) with `scorer`,
    /// scoring only the genomes not in the generation last kept. The
    /// scores are those `scorer` would give.
    pub(crate) fn score(
        &mut self,
        scorer: &mut impl PopulationScorer<G>,
        population: &[G],
        rows: Option<&[usize]>,
    ) -> Result<Vec<Score>, TrainError> {
        self.prints.clear();
        if rows.is_some() {
            let all: Vec<&G> = population.iter().collect();
            return scorer.score(&all, rows);
        }
        // Each genome's score, or its index among the unseen.
        let mut known: Vec<Result<Score, usize>> = Vec::with_capacity(population.len());
        let mut unseen: Vec<&G> = Vec::new();
        for g in population {
            let print = fingerprint(g.chromosomes());
            self.prints.push(print);
            known.push(self.find(print, g.chromosomes()).ok_or_else(|| {
                unseen.push(g);
                unseen.len() - 1
            }));
        }
        let fresh = match unseen.is_empty() {
            true => Vec::new(),
            false => scorer.score(&unseen, None)?,
        };
        Ok(known
            .into_iter()
            .map(|k| k.unwrap_or_else(|u| fresh[u]))
            .collect())
    }

    /// The kept score of chromosomes `c` of fingerprint `print`.
    fn find(&self, print: u64, c: &Chromosomes) -> Option<Score> {
        let from = self.sorted.partition_point(|&(p, _)| p < print);
        self.sorted[from..]
            .iter()
            .take_while(|&&(p, _)| p == print)
            .map(|&(_, i)| &self.last[i])
            .find(|(g, _)| same_bits(g.chromosomes(), c))
            .map(|&(_, score)| score)
    }

    /// Keeps the generation last given to [`ScoreMemo::score`], with its
    /// scores, for the next call; forgets the one before. A batch
    /// generation is not kept.
    pub(crate) fn keep(&mut self, population: Vec<G>, scores: Vec<Score>) {
        self.last.clear();
        self.sorted.clear();
        if self.prints.len() == population.len() {
            self.sorted.extend(self.prints.iter().copied().zip(0..));
            self.sorted.sort_unstable();
            self.last.extend(population.into_iter().zip(scores));
        }
    }
}

/// A hash of the chromosomes' shapes, weight bits and activations (FxHash's
/// step). Not collision-resistant, and need not be: equal fingerprints are
/// compared bit for bit.
fn fingerprint(c: &Chromosomes) -> u64 {
    let mix = |h: u64, v: u64| (h.rotate_left(5) ^ v).wrapping_mul(0x517c_c1b7_2722_0a95);
    let mut h = 0;
    for m in c.matrices() {
        h = mix(mix(h, m.rows() as u64), m.cols() as u64);
        h = lanes_hash(bits(m))
            .into_iter()
            .fold(h, |h, l| mix(h, l.into()));
    }
    c.activations()
        .as_slice()
        .iter()
        .fold(h, |h, a| mix(h, a.index() as u64))
}

/// The same step in 16 independent 32-bit lanes, so that it vectorises
/// over the weights.
#[multiversion(targets = "simd")]
fn lanes_hash(bits: &[u32]) -> [u32; 16] {
    const K: u32 = 0x9e37_79b9;
    let mut lanes = [0u32; 16];
    for chunk in bits.chunks(16) {
        for (l, &v) in lanes.iter_mut().zip(chunk) {
            *l = (l.rotate_left(5) ^ v).wrapping_mul(K);
        }
    }
    lanes
}

/// Whether two chromosomes are the same bit for bit (`==` on floats would
/// take `-0.0` for `0.0`).
fn same_bits(a: &Chromosomes, b: &Chromosomes) -> bool {
    a.activations() == b.activations()
        && a.matrices().len() == b.matrices().len()
        && a.matrices()
            .iter()
            .zip(b.matrices())
            .all(|(x, y)| (x.rows(), x.cols()) == (y.rows(), y.cols()) && bits(x) == bits(y))
}

/// A matrix's values as bits.
fn bits(m: &plan_core::Matrix) -> &[u32] {
    bytemuck::cast_slice(m.as_slice())
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::plan_genome::PlanGenome;
    use plan_activations::{Activation, Potentiation};
    use plan_core::Matrix;
    use proptest::prelude::*;
    use rand::SeedableRng;
    use rand_chacha::ChaCha8Rng;

    /// Scores a genome by its weights and length, and counts the genomes
    /// it was asked to score.
    #[derive(Default)]
    struct Counting {
        scored: usize,
    }

    fn direct(g: &PlanGenome) -> Score {
        let w = g.weights().as_slice();
        Score {
            fitness: w.iter().map(|&v| f64::from(v)).sum::<f64>() + g.potentiation().len() as f64,
            accuracy: f64::from(w[0]),
            loss: f64::from(w[w.len() - 1]),
        }
    }

    impl PopulationScorer<PlanGenome> for Counting {
        fn score(
            &mut self,
            population: &[&PlanGenome],
            _rows: Option<&[usize]>,
        ) -> Result<Vec<Score>, TrainError> {
            self.scored += population.len();
            Ok(population.iter().map(|g| direct(g)).collect())
        }

        fn genome_len(&self, genome: &PlanGenome) -> usize {
            genome.potentiation().len()
        }
    }

    fn genomes(n: usize, seed: u64) -> Vec<PlanGenome> {
        let mut rng = ChaCha8Rng::seed_from_u64(seed);
        (0..n)
            .map(|_| PlanGenome::random(3, 4, &mut rng).unwrap())
            .collect()
    }

    fn generation(
        memo: &mut ScoreMemo<PlanGenome>,
        s: &mut Counting,
        p: &[PlanGenome],
    ) -> Vec<Score> {
        let scores = memo.score(s, p, None).unwrap();
        memo.keep(p.to_vec(), scores.clone());
        scores
    }

    #[test]
    fn genomes_passed_on_unchanged_are_not_scored_again() {
        let (mut memo, mut s) = (ScoreMemo::new(), Counting::default());
        let first = genomes(6, 1);
        generation(&mut memo, &mut s, &first);
        assert_eq!(s.scored, 6);
        // Two survivors (in new places) and four newcomers.
        let mut second = genomes(4, 2);
        second.insert(1, first[5].clone());
        second.push(first[0].clone());
        let scores = generation(&mut memo, &mut s, &second);
        assert_eq!(s.scored, 6 + 4);
        assert_eq!(scores, second.iter().map(direct).collect::<Vec<_>>());
        // Only the generation just before is remembered.
        let third = vec![first[1].clone(), second[0].clone()];
        generation(&mut memo, &mut s, &third);
        assert_eq!(s.scored, 10 + 1);
    }

    #[test]
    fn batch_generations_are_scored_in_full_and_not_kept() {
        let (mut memo, mut s) = (ScoreMemo::new(), Counting::default());
        let p = genomes(4, 3);
        let scores = memo.score(&mut s, &p, Some(&[0, 2])).unwrap();
        memo.keep(p.clone(), scores);
        assert_eq!(s.scored, 4);
        generation(&mut memo, &mut s, &p);
        assert_eq!(s.scored, 8);
        memo.score(&mut s, &p, Some(&[1])).unwrap();
        assert_eq!(s.scored, 12);
    }

    #[test]
    fn a_sign_of_zero_or_an_activation_makes_another_genome() {
        let pot = |a: Activation| Potentiation::new(vec![a]).unwrap();
        let w = |v: f32| Matrix::new(1, 2, vec![1.0, v]).unwrap();
        let base = PlanGenome::new(w(0.0), &pot(Activation::Linear));
        let negative_zero = PlanGenome::new(w(-0.0), &pot(Activation::Linear));
        let other_activation = PlanGenome::new(w(0.0), &pot(Activation::Tanh));
        let (mut memo, mut s) = (ScoreMemo::new(), Counting::default());
        generation(&mut memo, &mut s, std::slice::from_ref(&base));
        generation(
            &mut memo,
            &mut s,
            &[base.clone(), negative_zero.clone(), other_activation],
        );
        assert_eq!(s.scored, 1 + 2);
        // A fingerprint shared by other chromosomes does not find them.
        let print = fingerprint(base.chromosomes());
        assert!(memo.find(print, base.chromosomes()).is_some());
        assert!(memo.find(print, negative_zero.chromosomes()).is_none());
    }

    proptest! {
        /// Any sequence of generations drawn from a small set of genomes
        /// gets exactly the scores of scoring every genome afresh.
        #[test]
        fn scores_are_those_of_scoring_afresh(
            picks in prop::collection::vec(prop::collection::vec(0usize..8, 1..10), 1..6),
        ) {
            let pool = genomes(8, 4);
            let (mut memo, mut s) = (ScoreMemo::new(), Counting::default());
            for pick in picks {
                let p: Vec<PlanGenome> = pick.iter().map(|&i| pool[i].clone()).collect();
                let scores = generation(&mut memo, &mut s, &p);
                prop_assert_eq!(scores, p.iter().map(direct).collect::<Vec<_>>());
            }
        }
    }
}
