//! A work meter over a [`Budget`]: phases whose steps differ widely in cost (a colour
//! refinement round over `m` arrows with `m` composites each, a certificate of `m²` cells)
//! count their elementary steps and read the clock every [`METER_EVERY`] of them, about a
//! millisecond of work, instead of every [`super::budget::TICK_EVERY`] iterations of a loop
//! whose iterations may each cost milliseconds.

use super::budget::Budget;

/// [`Meter::spend`] reads the clock every this many steps.
pub const METER_EVERY: u64 = 1 << 16;

/// Counts elementary steps against a [`Budget`]'s deadline.
#[derive(Debug)]
pub struct Meter<'a> {
    budget: &'a Budget,
    work: u64,
    next: u64,
}

impl<'a> Meter<'a> {
    /// A meter with no work counted yet.
    pub fn new(budget: &'a Budget) -> Self {
        Meter {
            budget,
            work: 0,
            next: METER_EVERY,
        }
    }

    /// Counts `steps` more; whether the budget has expired ([`Budget::expired`], read only
    /// when the count passes a multiple of [`METER_EVERY`]).
    #[inline]
    pub fn spend(&mut self, steps: u64) -> bool {
        self.work = self.work.saturating_add(steps);
        if self.work >= self.next {
            self.next = self.work.saturating_add(METER_EVERY);
            self.budget.expired()
        } else {
            false
        }
    }

    /// The budget metered.
    pub fn budget(&self) -> &'a Budget {
        self.budget
    }
}
