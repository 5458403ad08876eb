//! Default strategy parameters of one run (Hansen's tutorial, arXiv:1604.00772, Table 1 and
//! eqs. (49)–(55)), including the active (negative) recombination weights.

/// Multiplier of the tutorial's lazy eigendecomposition gap `1 / (10 n (c1 + cmu))`: at
/// n = 55 with the default population the decomposition happens every third generation, so
/// that it no longer dominates the optimizer's cost while `C` changes by less than 1%
/// between two decompositions.
const LAZY_GAP_FACTOR: f64 = 3.0;

/// Default strategy parameters of the tutorial (Table 1, eq. (49)–(55)) for `n` and `λ`.
#[derive(Debug, Clone)]
pub(crate) struct Params {
    /// Population size λ.
    pub(crate) lambda: usize,
    /// Parent number μ = ⌊λ / 2⌋: the candidates with positive weights.
    pub(crate) mu: usize,
    /// Recombination weights by rank: μ positive summing to 1, then the negative ones.
    pub(crate) weights: Vec<f64>,
    /// Sum of all the weights (negative ones included), for the decay of `C`.
    pub(crate) weights_sum: f64,
    /// Variance-effective selection mass of the positive weights.
    pub(crate) mueff: f64,
    /// Learning rate of the covariance path `p_c`.
    pub(crate) cc: f64,
    /// Learning rate of the step-size path `p_σ`.
    pub(crate) cs: f64,
    /// Learning rate of the rank-one update.
    pub(crate) c1: f64,
    /// Learning rate of the rank-μ update.
    pub(crate) cmu: f64,
    /// Damping of the step-size change.
    pub(crate) damps: f64,
    /// E‖N(0, I)‖, approximated as in the tutorial.
    pub(crate) chi_n: f64,
    /// Generations between two eigendecompositions.
    pub(crate) lazy_gap: f64,
    /// History length of `TolFun` and `TolFunHist`: `10 + ⌈30 n / λ⌉`.
    pub(crate) hist_len: usize,
    /// Shortest stagnation window: `120 + ⌈30 n / λ⌉`.
    pub(crate) stagnation_min: usize,
}

impl Params {
    pub(crate) fn new(n: usize, lambda: usize) -> Self {
        let nf = n as f64;
        let lf = lambda as f64;
        let mu = lambda / 2;
        let raw: Vec<f64> = (1..=lambda)
            .map(|i| ((lf + 1.0) / 2.0).ln() - (i as f64).ln())
            .collect();
        let (pos, neg) = raw.split_at(mu);
        let sum_pos: f64 = pos.iter().sum();
        let sum_pos_sq: f64 = pos.iter().map(|w| w * w).sum();
        let mueff = sum_pos * sum_pos / sum_pos_sq;
        let sum_neg: f64 = neg.iter().sum();
        let sum_neg_sq: f64 = neg.iter().map(|w| w * w).sum();
        let mueff_neg = if sum_neg_sq > 0.0 {
            sum_neg * sum_neg / sum_neg_sq
        } else {
            0.0
        };

        let cc = (4.0 + mueff / nf) / (nf + 4.0 + 2.0 * mueff / nf);
        let cs = (mueff + 2.0) / (nf + mueff + 5.0);
        let c1 = 2.0 / ((nf + 1.3) * (nf + 1.3) + mueff);
        let cmu = (1.0 - c1)
            .min(2.0 * (mueff - 2.0 + 1.0 / mueff) / ((nf + 2.0) * (nf + 2.0) + mueff))
            .max(0.0);
        let damps = 1.0 + 2.0 * (((mueff - 1.0) / (nf + 1.0)).sqrt() - 1.0).max(0.0) + cs;

        let alpha_mueff = 1.0 + 2.0 * mueff_neg / (mueff + 2.0);
        let alpha_neg = if cmu > 0.0 {
            let alpha_mu = 1.0 + c1 / cmu;
            let alpha_posdef = (1.0 - c1 - cmu) / (nf * cmu);
            alpha_mu.min(alpha_mueff).min(alpha_posdef)
        } else {
            0.0
        };
        let neg_scale = if sum_neg < 0.0 {
            alpha_neg / -sum_neg
        } else {
            0.0
        };
        let weights: Vec<f64> = pos
            .iter()
            .map(|w| w / sum_pos)
            .chain(neg.iter().map(|w| w * neg_scale))
            .collect();
        let weights_sum = weights.iter().sum();

        let chi_n = nf.sqrt() * (1.0 - 1.0 / (4.0 * nf) + 1.0 / (21.0 * nf * nf));
        let lazy_gap = (LAZY_GAP_FACTOR / (10.0 * nf * (c1 + cmu))).max(1.0);
        let tail = (30.0 * nf / lf).ceil() as usize;
        Self {
            lambda,
            mu,
            weights,
            weights_sum,
            mueff,
            cc,
            cs,
            c1,
            cmu,
            damps,
            chi_n,
            lazy_gap,
            hist_len: 10 + tail,
            stagnation_min: 120 + tail,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn weights_follow_the_tutorial() {
        let p = Params::new(10, 10);
        assert_eq!(p.mu, 5);
        let pos: f64 = p.weights[..5].iter().sum();
        assert!((pos - 1.0).abs() < 1e-12);
        assert!(p.weights[5..].iter().all(|&w| w <= 0.0));
        assert!(p.weights.windows(2).all(|w| w[0] >= w[1]));
        assert!(p.mueff > 3.0 && p.mueff < 3.3);
    }
}
