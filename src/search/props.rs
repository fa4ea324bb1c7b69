//! Local properties of arrows that every functor preserves: being an identity, an isomorphism,
//! an idempotent, and the relation `a^(s+p) = a^s` satisfied by the powers of an endomorphism.
//!
//! A functor sends isomorphisms to isomorphisms, idempotents to idempotents, and an
//! endomorphism whose powers satisfy `a^(s+p) = a^s` to one whose powers satisfy the same
//! relation. For the image `b`, with its own index `s'` and period `p'`, that holds exactly when
//! `s ≥ s'` and `p'` divides `p`. The search uses these as filters on the candidate images of a
//! generator before any propagation.

use crate::core::functor::inverse;
use crate::core::{ArrowId, FiniteCategory};
use hashbrown::HashMap;

/// The local properties of one arrow.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Default)]
pub struct ArrowProps {
    /// It is the identity of its object.
    pub identity: bool,
    /// `dom = cod`.
    pub endo: bool,
    /// It has an inverse.
    pub iso: bool,
    /// `a∘a = a` (endomorphisms only).
    pub idempotent: bool,
    /// For an endomorphism, the least `s ≥ 1` and `p ≥ 1` with `a^(s+p) = a^s`; `(0, 0)`
    /// otherwise.
    pub power: (u32, u32),
}

impl ArrowProps {
    /// Whether a functor may send an arrow with properties `self` to one with `image`.
    pub fn admits(&self, image: &ArrowProps) -> bool {
        if self.iso && !image.iso {
            return false;
        }
        if self.idempotent && !image.idempotent {
            return false;
        }
        if self.endo {
            if !image.endo {
                // The image of an endomorphism is an endomorphism when objects map to objects;
                // the typing check decides, this filter only applies to endomorphisms.
                return true;
            }
            let (s, p) = self.power;
            let (s2, p2) = image.power;
            if s2 > s || p2 == 0 || p % p2 != 0 {
                return false;
            }
        }
        true
    }
}

/// The properties of every arrow of `c` (a category: the callers hold a checked one).
///
/// Complexity: `O(Σ_a |hom(cod a, dom a)| + Σ_endo |End|)`.
pub(crate) fn arrow_props(c: &FiniteCategory) -> Vec<ArrowProps> {
    let budget = super::budget::Budget::unlimited();
    arrow_props_metered(c, &mut super::meter::Meter::new(&budget)).unwrap_or_default()
}

/// [`arrow_props`] counting its work on `meter` (an arrow costs its hom-set back and its
/// powers): `Err(k)` when the deadline passed after `k` arrows.
pub(crate) fn arrow_props_metered(
    c: &FiniteCategory,
    meter: &mut super::meter::Meter<'_>,
) -> Result<Vec<ArrowProps>, usize> {
    let mut out = Vec::with_capacity(c.n_arrows());
    let mut seen: HashMap<ArrowId, u32> = HashMap::new();
    for a in c.arrows() {
        let (x, y) = (c.dom(a), c.cod(a));
        let w = c.outgoing(y).len() + if x == y { c.outgoing(x).len() } else { 0 } + 1;
        if meter.spend(w as u64) {
            return Err(out.len());
        }
        let endo = x == y;
        let mut p = ArrowProps {
            identity: c.identity(x) == a,
            endo,
            iso: inverse(c, a).is_some(),
            ..ArrowProps::default()
        };
        if endo {
            p.idempotent = c.compose(a, a) == Some(a);
            seen.clear();
            let mut cur = a;
            let mut k = 1u32;
            loop {
                if let Some(&s) = seen.get(&cur) {
                    p.power = (s, k - s);
                    break;
                }
                seen.insert(cur, k);
                match c.compose(a, cur) {
                    Some(n) => cur = n,
                    None => {
                        p.power = (0, 0);
                        break;
                    }
                }
                k += 1;
            }
        }
        out.push(p);
    }
    Ok(out)
}
