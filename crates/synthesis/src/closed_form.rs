//! The admissible set in closed form, derived from Davies' condition, and its counts.
//!
//! # The theorem
//!
//! Write `s_i = N_i − (λ − f_i)` for what finger `i` adds to the mobility of any chain it is in,
//! so that the whole hand has `F = λ + Σ s_i` (Eq. 2) and the subchain of base, object and a set
//! `S` of fingers has `λ + Σ_{i∈S} s_i` (Eq. 6c). Let `n ≥ 2`.
//!
//! * **Subsets of size `n − 1`.** The subchain without finger `i` has mobility `F − s_i`, so
//!   Davies asks `s_i ≤ 0`: *no finger has more joints than its contact has constraints*,
//!   `N_i ≤ λ − f_i`.
//! * **Subsets of size 1.** The chain of finger `i` alone has `λ + s_i ≥ F`, which is the
//!   report's Eq. 9, `N_i ≥ F − f_i`.
//! * **Nothing else binds.** If every `s_i ≤ 0`, any proper subset `S` has
//!   `λ + Σ_S s_i ≥ λ + Σ_all s_i = F`. So the size-`(n − 1)` conditions imply all of Davies'
//!   conditions, Eq. 9 among them.
//!
//! Write the *deficit* of finger `i` as `e_i = (λ − f_i) − N_i ≥ 0`. Then the admissible
//! structures with mobility `F` and `n ≥ 2` fingers are exactly those with
//!
//! ```text
//!     N_i = (λ − f_i) − e_i,   e_i ≥ 0,   Σ e_i = λ − F,   N_min ≤ N_i (≤ N_max),
//!     Σ (λ − f_i) ≥ λ + 1                                   (force closure, Eq. 5a)
//! ```
//!
//! In particular `F ≤ λ`, and for uniform contacts the structures of a cell `(F, n, f)` are in
//! one-to-one correspondence with the partitions of `λ − F` into at most `n` parts, each at most
//! `λ − f − N_min`. In the report's space (`λ = 6`, `3 ≤ F ≤ 6`, `N_min = 1`) a hand of mobility
//! `F` is the full hand `N_i = 6 − f` with `6 − F ∈ {3, 2, 1, 0}` joints taken away from its
//! fingers: Table 4 lists the partitions of 3 (three of them), of 2 (two), of 1 and of 0 (one
//! each), fewer where a finger would drop below one joint.
//!
//! The functions here compute that set directly, by a different route from the search in
//! [`crate::enumerate`]; tests check each against the other and both against brute force.

use crate::Error;
use crate::contact::Space;
use crate::enumerate::{Query, Structure};
use crate::mobility::Finger;

/// The admissible structures of `query` from the closed form, in [`crate::enumerate`]'s order.
pub fn closed_form(query: &Query) -> Result<Vec<Structure>, Error> {
    query.validate()?;
    let lambda = query.space.lambda();
    let limits = &query.limits;
    let mut out = Vec::new();
    for mobility in limits.mobility.iter().filter(|&f| f <= lambda) {
        let deficit = lambda - mobility;
        for n in limits.fingers.iter().filter(|&n| n >= 2) {
            let alphabets: Vec<Vec<(u32, u32)>> = if query.mixed {
                vec![alphabet(query, query.contact_dofs.iter())]
            } else {
                query
                    .contact_dofs
                    .iter()
                    .map(|f| alphabet(query, std::iter::once(f)))
                    .collect()
            };
            for letters in alphabets {
                let mut chosen = Vec::with_capacity(n as usize);
                multisets(
                    &letters,
                    0,
                    n as usize,
                    deficit,
                    &mut chosen,
                    &mut |pairs| {
                        let constraints: u32 = pairs.iter().map(|&(f, _)| lambda - f).sum();
                        if constraints >= query.space.closure_constraints() {
                            let mut fingers: Vec<Finger> = pairs
                                .iter()
                                .map(|&(f, e)| Finger::new(lambda - f - e, f))
                                .collect();
                            fingers.sort_unstable();
                            out.push(Structure { mobility, fingers });
                        }
                    },
                );
            }
        }
    }
    out.sort_by_cached_key(Structure::sort_key);
    Ok(out)
}

/// The `(f, e)` pairs a finger may take: contact freedom `f` and deficit `e` within the joint
/// bounds, `N_min ≤ (λ − f) − e ≤ N_max`.
fn alphabet(query: &Query, dofs: impl Iterator<Item = u32>) -> Vec<(u32, u32)> {
    let lambda = query.space.lambda();
    let mut letters = Vec::new();
    for f in dofs {
        let c = lambda - f;
        let Some(most) = c.checked_sub(query.limits.min_joints) else {
            continue;
        };
        let least = query.limits.max_joints.map_or(0, |m| c.saturating_sub(m));
        letters.extend((least..=most).map(|e| (f, e)));
    }
    letters
}

/// Every multiset of `size` letters from `letters[from..]` whose deficits add up to `deficit`.
fn multisets(
    letters: &[(u32, u32)],
    from: usize,
    size: usize,
    deficit: u32,
    chosen: &mut Vec<(u32, u32)>,
    emit: &mut impl FnMut(&[(u32, u32)]),
) {
    if size == 0 {
        if deficit == 0 {
            emit(chosen);
        }
        return;
    }
    for (i, &(f, e)) in letters.iter().enumerate().skip(from) {
        if e <= deficit {
            chosen.push((f, e));
            multisets(letters, i, size - 1, deficit - e, chosen, emit);
            chosen.pop();
        }
    }
}

/// The number of partitions of `total` into at most `parts` parts, each at most `largest`
/// (the Gaussian binomial coefficient's coefficient of `q^total`).
pub fn bounded_partitions(total: u32, parts: u32, largest: u32) -> u64 {
    // ways[t] over partitions into parts ≤ largest counted by number of parts: a standard
    // DP over (parts used, sum), parts taken in non-increasing order.
    let t = total as usize;
    let mut ways = vec![vec![0u64; t + 1]; parts as usize + 1];
    ways[0][0] = 1;
    for size in 1..=largest.min(total) as usize {
        // Add parts of value `size`, any number of them, keeping the part count ≤ parts.
        for used in (0..parts as usize).rev() {
            for sum in (0..=t).rev() {
                let mut k = 1;
                while used + k <= parts as usize && sum + k * size <= t {
                    ways[used + k][sum + k * size] += ways[used][sum];
                    k += 1;
                }
            }
        }
    }
    ways.iter().map(|row| row[t]).sum()
}

/// The count of one uniform cell `(F, n, f)` from the closed form: partitions of `λ − F` into
/// at most `n` parts, each at most `λ − f − N_min` (no maximum joint count), or 0 where force
/// closure fails, `n < 2` or `F > λ`.
pub fn uniform_cell_count(
    space: Space,
    mobility: u32,
    fingers: u32,
    contact_dof: u32,
    min_joints: u32,
) -> u64 {
    let lambda = space.lambda();
    let c = lambda.saturating_sub(contact_dof);
    if fingers < 2
        || mobility > lambda
        || u64::from(fingers) * u64::from(c) < space.closure_constraints().into()
    {
        return 0;
    }
    match c.checked_sub(min_joints) {
        Some(largest) => bounded_partitions(lambda - mobility, fingers, largest),
        None => 0,
    }
}

/// The closed form and its derivation in words, for `handsynth synthesize --explain`.
pub fn explanation(space: Space) -> String {
    let l = space.lambda();
    format!(
        "\
The admissible set in closed form ({space}, λ = {l})

Let s_i = N_i − ({l} − f_i): what finger i adds to the mobility of any chain it
is in. The hand has F = {l} + Σ s_i (Eq. 2); the subchain of base, object and a
set S of fingers has {l} + Σ_S s_i (Eq. 6c). For n ≥ 2 fingers:

  • Davies on the n − 1 fingers other than i:  F − s_i ≥ F,  so  N_i ≤ {l} − f_i.
  • Davies on finger i alone (Eq. 9):  {l} + s_i ≥ F,  so  N_i ≥ F − f_i.
  • If every s_i ≤ 0, any proper subset S has {l} + Σ_S s_i ≥ {l} + Σ s_i = F:
    the n − 1 conditions imply all the others, Eq. 9 included.

So, with deficits e_i = ({l} − f_i) − N_i, a hand is admissible exactly when
  e_i ≥ 0,   Σ e_i = {l} − F,   N_min ≤ N_i (≤ N_max),   Σ ({l} − f_i) ≥ {closure},
and F ≤ {l}. For uniform contacts the structures of a cell (F, n, f) are the
partitions of {l} − F into at most n parts, each at most {l} − f − N_min: take the
full hand N_i = {l} − f and remove {l} − F joints, leaving every finger one.
",
        space = space.name(),
        closure = space.closure_constraints(),
    )
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn bounded_partitions_small_cases() {
        // Partitions of 3: 3, 2+1, 1+1+1.
        assert_eq!(bounded_partitions(3, 3, 5), 3);
        assert_eq!(bounded_partitions(3, 3, 2), 2);
        assert_eq!(bounded_partitions(3, 2, 5), 2);
        assert_eq!(bounded_partitions(3, 3, 1), 1);
        assert_eq!(bounded_partitions(0, 4, 0), 1);
        assert_eq!(bounded_partitions(6, 6, 6), 11);
    }

    #[test]
    fn table_2_cell_counts() {
        let counts: Vec<u64> = (0..=3)
            .map(|f| uniform_cell_count(Space::Spatial, 3, 3, f, 1))
            .collect();
        assert_eq!(counts, [3, 3, 3, 2]);
    }
}
