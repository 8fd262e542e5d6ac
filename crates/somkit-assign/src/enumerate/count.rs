//! Counting arrangements and walking set partitions.
//!
//! An arrangement (each robot one target, every target at least one robot) is a surjection
//! from K robots onto M targets; there are M!·S(K, M) of them, S being the Stirling number
//! of the second kind. A surjection is a set partition of the robots into M blocks (written
//! as a restricted growth string) together with a bijection from blocks to targets.

/// The Stirling number of the second kind S(k, m), or `None` when it exceeds `u128`.
///
/// ```
/// use somkit_assign::enumerate::stirling2;
/// assert_eq!(stirling2(4, 2), Some(7));
/// assert_eq!(stirling2(5, 0), Some(0));
/// assert_eq!(stirling2(0, 0), Some(1));
/// ```
pub fn stirling2(k: usize, m: usize) -> Option<u128> {
    if m > k {
        return Some(0);
    }
    if m == 0 {
        return Some(u128::from(k == 0));
    }
    // row[j] = S(n, j) for j in 0..=m; every value used lies on a path to S(k, m) and is at
    // most S(k, m), so an overflow anywhere means S(k, m) overflows.
    let mut row = vec![0u128; m + 1];
    row[0] = 1;
    for n in 1..=k {
        let jmax = n.min(m);
        for j in (1..=jmax).rev() {
            let keep = (j as u128).checked_mul(row[j])?;
            row[j] = keep.checked_add(row[j - 1])?;
        }
        row[0] = 0;
    }
    Some(row[m])
}

/// n!, or `None` when it exceeds `u128`.
pub fn factorial(n: usize) -> Option<u128> {
    (1..=n as u128).try_fold(1u128, |a, b| a.checked_mul(b))
}

/// The number of arrangements of K robots onto M targets with every target covered:
/// M!·S(K, M), or `None` when it exceeds `u128`.
///
/// ```
/// use somkit_assign::enumerate::arrangement_count;
/// // M = 2 and K = 2, 4, 8, 16, 20 (Table 1.1 of the course report, see the workspace README).
/// let counts: Vec<u128> = [2, 4, 8, 16, 20].iter().map(|&k| arrangement_count(k, 2).unwrap()).collect();
/// assert_eq!(counts, vec![2, 14, 254, 65534, 1048574]);
/// assert_eq!(arrangement_count(12, 12), Some(479_001_600));
/// ```
pub fn arrangement_count(k: usize, m: usize) -> Option<u128> {
    stirling2(k, m)?.checked_mul(factorial(m)?)
}

/// The number of arrangements when target j needs at least `demands[j]` robots: maps of K
/// robots onto the targets giving target j at least n_j of them, or `None` when it exceeds
/// `u128`. With every demand 1 it is [`arrangement_count`].
///
/// ```
/// use somkit_assign::enumerate::{arrangement_count, arrangement_count_with_demands};
/// // 3 robots, target 0 needs 2 and target 1 needs 1: choose target 1's robot.
/// assert_eq!(arrangement_count_with_demands(3, &[2, 1]), Some(3));
/// assert_eq!(arrangement_count_with_demands(6, &[1, 1, 1]), arrangement_count(6, 3));
/// assert_eq!(arrangement_count_with_demands(2, &[2, 1]), Some(0));
/// ```
pub fn arrangement_count_with_demands(k: usize, demands: &[usize]) -> Option<u128> {
    let total: usize = demands.iter().sum();
    if total > k {
        return Some(0);
    }
    // ways[r]: maps of r labelled robots onto the targets seen so far that meet their
    // demands. Only r ≤ k − (demands still to come) can lead to a full arrangement, and each
    // such value is at most the final count, so an overflow there means the count overflows.
    let mut ways = vec![0u128; k + 1];
    ways[0] = 1;
    let mut later = total;
    for &need in demands {
        later -= need;
        let mut next = vec![0u128; k + 1];
        for (r, slot) in next.iter_mut().enumerate().take(k - later + 1) {
            for s in need..=r {
                if ways[r - s] == 0 {
                    continue;
                }
                let term = binomial(r, s)?.checked_mul(ways[r - s])?;
                *slot = slot.checked_add(term)?;
            }
        }
        ways = next;
    }
    Some(ways[k])
}

/// The binomial coefficient C(n, k), or `None` when it exceeds `u128`.
fn binomial(n: usize, k: usize) -> Option<u128> {
    let k = k.min(n - k);
    (0..k as u128).try_fold(1u128, |acc, i| {
        // acc · (n − i) / (i + 1) is exact: acc = C(n, i) and C(n, i + 1) is an integer.
        Some(acc.checked_mul(n as u128 - i)? / (i + 1))
    })
}

/// Number of completions of restricted growth strings: `w[rem][b]` is the number of ways to
/// fill `rem` more positions when `b` blocks are in use so that exactly `m` blocks are used
/// at the end (saturating at `u128::MAX`).
pub(crate) struct PartitionTable {
    k: usize,
    m: usize,
    w: Vec<u128>,
}

impl PartitionTable {
    pub(crate) fn new(k: usize, m: usize) -> Self {
        let mut w = vec![0u128; (k + 1) * (m + 1)];
        w[m] = 1; // rem = 0, b = m
        for rem in 1..=k {
            for b in 0..=m {
                let stay = if b > 0 {
                    (b as u128).saturating_mul(w[(rem - 1) * (m + 1) + b])
                } else {
                    0
                };
                let open = if b < m {
                    w[(rem - 1) * (m + 1) + b + 1]
                } else {
                    0
                };
                w[rem * (m + 1) + b] = stay.saturating_add(open);
            }
        }
        PartitionTable { k, m, w }
    }

    fn get(&self, rem: usize, b: usize) -> u128 {
        if b > self.m {
            0
        } else {
            self.w[rem * (self.m + 1) + b]
        }
    }

    /// The restricted growth string of rank `index` (lexicographic order), with `m` blocks.
    pub(crate) fn unrank(&self, mut index: u128, out: &mut [usize]) {
        let mut b = 0;
        for (pos, slot) in out.iter_mut().enumerate().take(self.k) {
            let rem = self.k - pos - 1;
            let per = self.get(rem, b); // completions after taking an existing label
            let existing = if per == 0 { 0 } else { b as u128 };
            if per > 0 && index < existing * per {
                *slot = (index / per) as usize;
                index %= per;
            } else {
                index -= existing * per;
                *slot = b;
                b += 1;
            }
        }
    }
}

/// Advances a restricted growth string with exactly `m` blocks to its lexicographic
/// successor; returns `false` after the last one.
pub(crate) fn next_partition(a: &mut [usize], m: usize, used: &mut Vec<usize>) -> bool {
    let k = a.len();
    // used[i] = max(a[0..i]) + 1 = number of blocks used by the prefix of length i.
    used.clear();
    used.resize(k + 1, 0);
    for i in 0..k {
        used[i + 1] = used[i].max(a[i] + 1);
    }
    for i in (1..k).rev() {
        let cand = a[i] + 1;
        if cand > used[i] || cand >= m {
            continue;
        }
        let blocks = used[i].max(cand + 1);
        let rest = k - i - 1;
        if blocks + rest < m {
            continue;
        }
        a[i] = cand;
        // Smallest completion: zeros, then the missing labels in increasing order.
        let missing = m - blocks;
        for (off, slot) in a[i + 1..].iter_mut().enumerate() {
            *slot = if off < rest - missing {
                0
            } else {
                blocks + off - (rest - missing)
            };
        }
        return true;
    }
    false
}
