//! Visiting the dynamic state of the pipeline's blocks, field by field, in a fixed order.
//!
//! FMU state serialisation (`fmi2SerializeFMUstate`, `src/instance/serialized.rs`) stores the
//! parameter values and, per block, only what evolves in time: filter states, adaptive
//! parameters, the last demand. Deserialising rebuilds the blocks from the parameters
//! (`Pipeline::new`) and then overwrites that dynamic state through the same visit, so a
//! writer and a reader see the fields in the same order by construction.
//!
//! What a block does **not** visit must be a pure function of the parameters (its
//! coefficients) or a cache recomputed on demand from them (a discretisation for the last
//! step size): rebuilding gives it back bit for bit. Every implementation destructures its
//! struct naming all fields (`field: _` for those skipped), so a field added later does not
//! compile until it is visited or knowingly skipped; the FMU-state round-trip tests of
//! `src/instance/serialized.rs` and `tests/python/test_state.py` check the choice.
//!
//! This module knows no block: each state type implements [`VisitState`] beside its own
//! definition (in a `state_visit` module of its file), so the dependencies run one way,
//! from the blocks to these traits.

use nalgebra::SMatrix;

/// Receives every dynamic-state field once, by mutable reference: a writer reads it, a
/// reader overwrites it.
pub trait StateVisitor {
    fn f64(&mut self, x: &mut f64);
    fn bool(&mut self, x: &mut bool);
    fn u32(&mut self, x: &mut u32);

    /// A tag that must be `expected` (for example the variant of an enum): written as a
    /// `u32`; a reader that finds another value [`refuses`](StateVisitor::refuse) the data.
    fn tag(&mut self, what: &'static str, expected: u32) {
        let mut t = expected;
        self.u32(&mut t);
        if t != expected {
            self.refuse(what);
        }
    }

    /// The data does not fit this state (a reader reports it; a writer never calls it).
    fn refuse(&mut self, _what: &'static str) {}
}

/// A block whose dynamic state can be visited.
pub trait VisitState {
    /// Visits every field that changes with time, always in the same order.
    fn visit_state(&mut self, v: &mut dyn StateVisitor);
}

impl VisitState for f64 {
    fn visit_state(&mut self, v: &mut dyn StateVisitor) {
        v.f64(self);
    }
}

impl VisitState for bool {
    fn visit_state(&mut self, v: &mut dyn StateVisitor) {
        v.bool(self);
    }
}

impl<T: VisitState, const N: usize> VisitState for [T; N] {
    fn visit_state(&mut self, v: &mut dyn StateVisitor) {
        for x in self.iter_mut() {
            x.visit_state(v);
        }
    }
}

/// Every element, in column-major order (vectors are one-column matrices).
impl<const R: usize, const C: usize> VisitState for SMatrix<f64, R, C> {
    fn visit_state(&mut self, v: &mut dyn StateVisitor) {
        for x in self.iter_mut() {
            v.f64(x);
        }
    }
}

#[cfg(test)]
pub(crate) mod test_support {
    use super::*;

    /// Collects the visited fields as bit patterns (for comparing two states exactly).
    #[derive(Default)]
    pub struct Bits(pub Vec<u64>);

    impl StateVisitor for Bits {
        fn f64(&mut self, x: &mut f64) {
            self.0.push(x.to_bits());
        }
        fn bool(&mut self, x: &mut bool) {
            self.0.push(u64::from(*x));
        }
        fn u32(&mut self, x: &mut u32) {
            self.0.push(u64::from(*x));
        }
    }

    /// Overwrites every visited field with a distinct value (to check that a reader reaches
    /// every field a writer sees).
    pub struct Fill(pub f64);

    impl StateVisitor for Fill {
        fn f64(&mut self, x: &mut f64) {
            self.0 += 1.0;
            *x = self.0;
        }
        fn bool(&mut self, x: &mut bool) {
            *x = !*x;
        }
        fn u32(&mut self, _x: &mut u32) {}
    }

    pub fn bits(s: &mut dyn VisitState) -> Vec<u64> {
        let mut b = Bits::default();
        s.visit_state(&mut b);
        b.0
    }
}

#[cfg(test)]
mod tests {
    use super::test_support::*;
    use super::*;

    #[test]
    fn matrices_visit_every_element_in_column_major_order() {
        let mut m = SMatrix::<f64, 2, 3>::new(1.0, 2.0, 3.0, 4.0, 5.0, 6.0);
        let got: Vec<f64> = bits(&mut m).into_iter().map(f64::from_bits).collect();
        assert_eq!(got, [1.0, 4.0, 2.0, 5.0, 3.0, 6.0]);
    }
}
