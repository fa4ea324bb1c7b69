//! Crossover cycles of two `R_a` curves.
//!
//! The paper: "until the time cycle of 375, `R_a` decreased most rapidly with `S_min = 5`",
//! i.e. the coarser curve is the lower one until the finer one overtakes it for good. The
//! crossover of `coarse` by `fine` is therefore the first cycle `t` from which `fine < coarse`
//! at every later cycle of the horizon, provided `fine > coarse` somewhere before (otherwise
//! there is nothing to cross). Defined on the mean curves; its uncertainty over runs is
//! estimated by resampling runs ([`crate::gripper::accuracy`]).

/// The crossover cycle of `coarse` by `fine` (see the module doc), or `None`.
pub fn crossover(coarse: &[f64], fine: &[f64]) -> Option<usize> {
    crossover_of(coarse, fine)
}

/// The same, on integer sums (equal run counts), which avoids any rounding.
pub(crate) fn crossover_int(coarse: &[i128], fine: &[i128]) -> Option<usize> {
    crossover_of(coarse, fine)
}

fn crossover_of<T: PartialOrd>(coarse: &[T], fine: &[T]) -> Option<usize> {
    let len = coarse.len().min(fine.len());
    // Last cycle at which fine is not below coarse.
    let last_not_below = (0..len).rev().find(|&t| fine[t] >= coarse[t])?;
    if last_not_below + 1 >= len {
        return None;
    }
    // Fine must have been strictly above at some point.
    if (0..=last_not_below).any(|t| fine[t] > coarse[t]) {
        Some(last_not_below + 1)
    } else {
        None
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn crossing_found() {
        let coarse = [5.0, 4.0, 3.0, 2.5, 2.4, 2.4];
        let fine = [5.0, 4.0, 3.5, 2.4, 2.0, 1.0];
        assert_eq!(crossover(&coarse, &fine), Some(3));
        // identical curves: no crossing
        assert_eq!(crossover(&coarse, &coarse), None);
        // fine never above: no crossing
        assert_eq!(crossover(&[5.0, 4.0], &[5.0, 3.0]), None);
        // fine above at the end: none
        assert_eq!(crossover(&[5.0, 4.0], &[5.0, 4.5]), None);
        let ci: Vec<i128> = vec![5, 4, 3, 3, 3];
        let fi: Vec<i128> = vec![5, 4, 4, 3, 2];
        assert_eq!(crossover_int(&ci, &fi), Some(4));
    }
}
