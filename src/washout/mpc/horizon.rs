//! The horizon (docs/algorithms.md §12.4, §12.6 and §12.7): the move-blocked intervals, the
//! decay of the reference over them, and the preview looked up over the blocks at a solve.

use crate::math;
use crate::motion::VehicleMotion;
use crate::preview::Table;

/// Block lengths (s): `blocks` whole multiples of `ts` summing to `horizon`, the first one
/// `ts`, growing geometrically (ratio found by bisection, boundaries rounded, each ≥ 1).
pub fn block_lengths(ts: f64, horizon: f64, blocks: usize) -> Vec<f64> {
    let total = (horizon / ts).round().max(blocks as f64) as i64;
    let sum = |r: f64| (0..blocks).map(|k| r.powi(k as i32)).sum::<f64>();
    let (mut lo, mut hi) = (1.0f64, 2.0f64);
    while sum(hi) < total as f64 {
        hi *= 2.0;
    }
    for _ in 0..100 {
        let mid = 0.5 * (lo + hi);
        if sum(mid) < total as f64 {
            lo = mid;
        } else {
            hi = mid;
        }
    }
    let r = 0.5 * (lo + hi);
    // Floors of r^k (≥ 1, non-decreasing); the few samples they lose go one each to the
    // last blocks, which keeps the lengths non-decreasing.
    let mut len: Vec<i64> = (0..blocks)
        .map(|k| (r.powi(k as i32) + 1e-9).floor().max(1.0) as i64)
        .collect();
    let mut deficit = total - len.iter().sum::<i64>();
    let mut k = blocks;
    while deficit > 0 {
        k = if k == 0 { blocks - 1 } else { k - 1 };
        len[k] += 1;
        deficit -= 1;
    }
    while deficit < 0 {
        // Only if rounding made the floors too long: take from the last blocks.
        k = if k == 0 { blocks - 1 } else { k - 1 };
        if len[k] > 1 {
            len[k] -= 1;
            deficit += 1;
        }
    }
    let out: Vec<f64> = len.iter().map(|&l| l as f64 * ts).collect();
    out
}

/// The blocks' start times (from now) and the reference decay e^{−s/τ_r} over them.
pub(super) struct Decays {
    /// Block starts, s.
    pub(super) start: Vec<f64>,
    /// d_k: the mean of the decay over block k.
    pub(super) mean: Vec<f64>,
    /// The decay at the end of block k.
    pub(super) end: Vec<f64>,
}

/// The [`Decays`] of the blocks `tau` (s) for τ_r = `reference_tau` (s).
pub(super) fn reference_decays(tau: &[f64], reference_tau: f64) -> Decays {
    let nb = tau.len();
    let mut start = Vec::with_capacity(nb);
    let mut decay = Vec::with_capacity(nb);
    let mut decay_end = Vec::with_capacity(nb);
    let mut t0 = 0.0;
    for &t in tau {
        start.push(t0);
        let (a, b) = (
            math::exp(-t0 / reference_tau),
            math::exp(-(t0 + t) / reference_tau),
        );
        decay.push(reference_tau * (a - b) / t);
        decay_end.push(b);
        t0 += t;
    }
    Decays {
        start,
        mean: decay,
        end: decay_end,
    }
}

/// The preview over the blocks of the horizon at the time of a solve (docs/algorithms.md
/// §12.7); derived from the table at every solve, not state; its buffers are allocated at
/// initialisation.
#[derive(Clone, Debug)]
pub(super) struct Lookahead {
    /// Block starts (from now) and lengths, s.
    start: Vec<f64>,
    tau: Vec<f64>,
    /// τ_r, s: past the table's end its last value decays with it.
    reference_tau: f64,
    /// The preview now, its mean over each block, its value at each block's end.
    pub(super) now: VehicleMotion,
    pub(super) mean: Vec<VehicleMotion>,
    pub(super) end: Vec<VehicleMotion>,
}

impl Lookahead {
    pub(super) fn new(tau: &[f64], reference_tau: f64) -> Self {
        let mut start = Vec::with_capacity(tau.len());
        let mut t0 = 0.0;
        for &t in tau {
            start.push(t0);
            t0 += t;
        }
        Lookahead {
            start,
            tau: tau.to_vec(),
            reference_tau,
            now: VehicleMotion::default(),
            mean: vec![VehicleMotion::default(); tau.len()],
            end: vec![VehicleMotion::default(); tau.len()],
        }
    }

    /// The preview of `table` over the horizon from time `t` (allocates nothing).
    pub(super) fn fill(&mut self, table: &Table, t: f64) {
        let tr = self.reference_tau;
        self.now = table.at_held(t, tr);
        for k in 0..self.tau.len() {
            let a = t + self.start[k];
            let b = a + self.tau[k];
            self.mean[k] = table.mean_held(a, b, tr);
            self.end[k] = table.at_held(b, tr);
        }
    }
}
