//! Checked categories: the only way into search, isomorphism, skeletons and equivalence.
//!
//! A [`FiniteCategory`] is a composition table that is well-formed as data (ids in range, one
//! identity per object) but may break the axioms: it is what a reader produces and what
//! `catcheck check` reports on. A [`Category`] is a table that [`check_category`] has accepted.
//!
//! # The invariant
//!
//! Its field is private and its constructors, [`Category::new`] and [`Category::check_with`],
//! run the full check, or, for a table with an isomorphism from a `Category` onto it,
//! [`Category::isomorphic_image_until`] checks the isomorphism (which implies the axioms), so a
//! function that takes a `Category` can rely
//! on the table being total on composable pairs, well-typed, unital and associative without
//! checking again. There is no mutable access: [`Category::table`] and `Deref` give
//! `&FiniteCategory` only, and [`Category::into_table`] gives the guarantee up. A [`Preorder`]
//! is always a category (its arrows are a reflexive-transitive closure), so it needs no
//! wrapper; [`Checked`] holds either kind, and [`AnyCategory::check`](crate::AnyCategory::check)
//! makes one from either.
//!
//! # Design decisions
//!
//! * [`Category::new`] uses Light's associativity test ([`AssocMethod::Generators`]), which is
//!   exact (the proof is in [`crate::axioms`]) and tested against the reference loop;
//!   [`Category::check_with`] lets a caller ask for the reference loop instead.
//! * The error, [`InvalidCategory`], hands the table back with the report, so a caller can
//!   describe the counterexample with the table's names ([`crate::Violation::describe`]). It
//!   is boxed because a table can be large and `Result<Category, _>` should stay small.
//!
//! ```
//! use catcheck_core::{Category, FiniteCategory, ArrowId, ObjId};
//! // One object, two arrows: the identity and an idempotent e (e∘e = e).
//! let mut t = FiniteCategory::new(1, vec![ObjId::from_u32(0); 2], vec![ObjId::from_u32(0); 2],
//!     vec![ArrowId::from_u32(0)]).unwrap();
//! t.fill_identity_composites();
//! let e = ArrowId::from_u32(1);
//! t.set_composite(e, e, e).unwrap();
//! let c = Category::new(t).expect("a monoid is a category");
//! assert_eq!(c.n_arrows(), 2);
//! ```

use crate::axioms::{check_category, check_category_until, AssocMethod, Report, Stopped};
use crate::explicit::FiniteCategory;
use crate::functor::{check_isomorphism_until, CheckStopped, IsoWitness, WitnessError};
use crate::thin::Preorder;
use std::fmt;
use std::ops::Deref;

/// An explicit finite category whose axioms have been checked (see the module doc for the
/// invariant). Derefs to the [`FiniteCategory`] it wraps, read-only.
#[derive(Debug, Clone)]
pub struct Category {
    table: FiniteCategory,
}

/// A table that is not a category: the table back, and the check's report (at least one
/// violation). Its `Display` is the first violation, with the table's names.
#[derive(Debug, Clone, PartialEq, Eq)]
#[non_exhaustive]
pub struct InvalidCategory {
    /// The table that was rejected.
    pub table: FiniteCategory,
    /// The violations found (at most the limit asked for; `truncated` when there are more).
    pub report: Report,
}

impl fmt::Display for InvalidCategory {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self.report.violations.first() {
            Some(v) => write!(f, "not a category: {}", v.describe(&self.table)),
            None => write!(f, "not a category"),
        }
    }
}

impl std::error::Error for InvalidCategory {}

impl Category {
    /// Checks `table` (Light's associativity test, which is exact; see [`crate::axioms`]) and
    /// returns it as a category, or the table back with the first violation.
    pub fn new(table: FiniteCategory) -> Result<Category, Box<InvalidCategory>> {
        Category::check_with(table, AssocMethod::Generators, 1)
    }

    /// Checks `table` with the given associativity method, keeping at most `limit` violations
    /// in the error (at least one; `report.truncated` says whether there are more). Both
    /// methods accept exactly the same tables.
    pub fn check_with(
        table: FiniteCategory,
        method: AssocMethod,
        limit: usize,
    ) -> Result<Category, Box<InvalidCategory>> {
        let report = check_category(&table, method, limit);
        if report.is_valid() {
            Ok(Category { table })
        } else {
            Err(Box::new(InvalidCategory { table, report }))
        }
    }

    /// [`Category::check_with`] that asks `stop` as it goes ([`check_category_until`]):
    /// `Err` with how far the check got when it said stop, before any verdict.
    pub fn check_until(
        table: FiniteCategory,
        method: AssocMethod,
        limit: usize,
        stop: &dyn Fn() -> bool,
    ) -> Result<Result<Category, Box<InvalidCategory>>, Stopped> {
        let report = check_category_until(&table, method, limit, stop)?;
        Ok(if report.is_valid() {
            Ok(Category { table })
        } else {
            Err(Box::new(InvalidCategory { table, report }))
        })
    }

    /// `table` as a category, because `w` is an isomorphism from the checked category `source`
    /// onto it: the witness is checked here, by [`check_isomorphism_until`] asking `stop`, and
    /// the axioms are not checked again, since they follow. (The forward functor `F` is typed
    /// and maps every composable pair of `source` to a pair of `table` whose composite is
    /// defined and is `F` of theirs; the backward functor `G` is typed and the round trips are
    /// identities, so `F` is a bijection on objects and on arrows and every composable pair of
    /// `table` is `F` of one of `source`; so the composition of `table` is that of `source`
    /// carried across by `F`, total, well-typed, unital and associative. This is how the
    /// canonical form builds its relabelled category: one kernel check instead of two.)
    ///
    /// `Err` when `stop` said stop; `Ok(Err)`, with the table back and the reason, when `w` is
    /// not an isomorphism.
    pub fn isomorphic_image_until(
        source: &Category,
        table: FiniteCategory,
        w: &IsoWitness,
        stop: &dyn Fn() -> bool,
    ) -> Result<Result<Category, Box<(FiniteCategory, WitnessError)>>, CheckStopped> {
        Ok(match check_isomorphism_until(source, &table, w, stop)? {
            Ok(()) => Ok(Category { table }),
            Err(e) => Err(Box::new((table, e))),
        })
    }

    /// The checked table.
    pub fn table(&self) -> &FiniteCategory {
        &self.table
    }

    /// The table, giving up the guarantee (to modify it, for instance; it must be checked
    /// again to become a `Category`).
    pub fn into_table(self) -> FiniteCategory {
        self.table
    }
}

impl Deref for Category {
    type Target = FiniteCategory;
    fn deref(&self) -> &FiniteCategory {
        &self.table
    }
}

impl AsRef<FiniteCategory> for Category {
    fn as_ref(&self) -> &FiniteCategory {
        &self.table
    }
}

/// A checked category in either representation.
#[derive(Debug, Clone)]
pub enum Checked {
    /// An explicit category that passed the check.
    Explicit(Category),
    /// A thin category (always valid).
    Thin(Preorder),
}

impl Checked {
    /// The number of objects.
    pub fn n_objects(&self) -> usize {
        match self {
            Checked::Explicit(c) => c.n_objects(),
            Checked::Thin(p) => p.n_objects(),
        }
    }

    /// "explicit" or "thin".
    pub fn kind(&self) -> &'static str {
        match self {
            Checked::Explicit(_) => "explicit",
            Checked::Thin(_) => "thin",
        }
    }

    /// A borrowed view, for the functions that accept either kind checked or not.
    pub fn view(&self) -> crate::CategoryRef<'_> {
        match self {
            Checked::Explicit(c) => crate::CategoryRef::Explicit(c.table()),
            Checked::Thin(p) => crate::CategoryRef::Thin(p),
        }
    }
}

impl crate::AnyCategory {
    /// Checks an explicit category with [`Category::new`] (a thin one is always valid) and
    /// returns it checked, or the table back with its first violation.
    pub fn check(self) -> Result<Checked, Box<InvalidCategory>> {
        match self {
            crate::AnyCategory::Explicit(t) => Category::new(t).map(Checked::Explicit),
            crate::AnyCategory::Thin(p) => Ok(Checked::Thin(p)),
        }
    }

    /// [`AnyCategory::check`](crate::AnyCategory::check) with [`Category::check_until`]'s
    /// stop predicate.
    pub fn check_until(
        self,
        stop: &dyn Fn() -> bool,
    ) -> Result<Result<Checked, Box<InvalidCategory>>, Stopped> {
        Ok(match self {
            crate::AnyCategory::Explicit(t) => {
                Category::check_until(t, AssocMethod::Generators, 1, stop)?.map(Checked::Explicit)
            }
            crate::AnyCategory::Thin(p) => Ok(Checked::Thin(p)),
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::functor::Functor;
    use crate::ids::{ArrowId, ObjId};

    /// The cyclic group of order 3 with its arrows numbered by `perm` (`perm[k]` is the id of
    /// the element k), composition `i + j mod 3` carried across, or broken when `broken`.
    fn z3(perm: [u32; 3], broken: bool) -> FiniteCategory {
        let o = ObjId::from_u32(0);
        let a = |k: u32| ArrowId::from_u32(perm[k as usize]);
        let mut t = FiniteCategory::new(1, vec![o; 3], vec![o; 3], vec![a(0)]).unwrap();
        for i in 0..3 {
            for j in 0..3 {
                let k = if broken && i == 1 && j == 1 {
                    1
                } else {
                    (i + j) % 3
                };
                t.set_composite(a(i), a(j), a(k)).unwrap();
            }
        }
        t
    }

    fn witness(f: [u32; 3]) -> IsoWitness {
        let mut g = [0u32; 3];
        for (i, &x) in f.iter().enumerate() {
            g[x as usize] = i as u32;
        }
        let o = vec![ObjId::from_u32(0)];
        IsoWitness {
            forward: Functor {
                objects: o.clone(),
                arrows: f.iter().map(|&x| ArrowId::from_u32(x)).collect(),
            },
            backward: Functor {
                objects: o,
                arrows: g.iter().map(|&x| ArrowId::from_u32(x)).collect(),
            },
        }
    }

    #[test]
    fn an_isomorphic_image_is_a_category_and_a_wrong_witness_or_table_is_refused() {
        let source = Category::new(z3([0, 1, 2], false)).unwrap();
        let never = || false;
        // Arrows renumbered 0 -> 0, 1 -> 2, 2 -> 1, with the witness of that renumbering (an
        // automorphism of Z3: the kernel accepts it as an isomorphism onto that table).
        let image = Category::isomorphic_image_until(
            &source,
            z3([0, 2, 1], false),
            &witness([0, 2, 1]),
            &never,
        )
        .unwrap()
        .unwrap();
        assert!(Category::new(image.into_table()).is_ok());
        // The same table with a witness that is not a functor onto it (a bijection that does
        // not keep the identity).
        let bad = witness([1, 0, 2]);
        let t = z3([0, 2, 1], false);
        assert!(Category::isomorphic_image_until(&source, t, &bad, &never)
            .unwrap()
            .is_err());
        // A table that is not a category (1 + 1 = 1: not associative, not a group) has no
        // isomorphism from a category, whatever the witness.
        let broken = z3([0, 1, 2], true);
        assert!(Category::new(broken.clone()).is_err());
        for f in [[0, 1, 2], [0, 2, 1]] {
            let r = Category::isomorphic_image_until(&source, broken.clone(), &witness(f), &never);
            assert!(r.unwrap().is_err(), "{f:?}");
        }
        // A stop predicate that says stop stops it.
        let r = Category::isomorphic_image_until(
            &source,
            z3([0, 1, 2], false),
            &witness([0, 1, 2]),
            &|| true,
        );
        assert!(r.is_err());
    }
}
