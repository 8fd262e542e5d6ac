//! Local search over five neighbourhoods, each restricted to moves that make a city
//! adjacent to one of its nearest neighbours:
//!
//! - **2-opt**: reverse a stretch of one route;
//! - **Or-opt / relocate**: move a string of 1–3 cities, either way round, next to a
//!   neighbour, in the same route (Or-opt) or another (relocate);
//! - **swap / cross-exchange**: exchange a string of 1–3 cities of one route with a string
//!   of 1–3 cities of another (1 and 1: a swap), each placed either way round;
//! - **2-opt\***: cut two routes and join the head of each to the tail of the other, or the
//!   two heads and the two tails.
//!
//! A move is taken when it is strictly better in the objective (see [`Cost::better_than`])
//! and keeps every route within the size bounds, so the search never worsens a solution.
//! Cities whose surroundings changed go back on a work list ("don't look bits"); the
//! search stops when the list is empty: no move anchored at any city improves.

use std::collections::VecDeque;

use super::neighbours::Neighbours;
use super::tours::{Cost, Tours};

/// Longest string moved by Or-opt and cross-exchange.
const MAX_STRING: usize = 3;

/// A move, with positions in the routes as they were when it was found.
#[derive(Debug, Clone, Copy)]
enum Move {
    /// Reverse routes[r][i..=j].
    Reverse { r: usize, i: usize, j: usize },
    /// Take routes[ra][i..i+l] (reversed when `flip`) and insert it after position `after`
    /// of route rb (−1: at the start).
    Relocate {
        ra: usize,
        i: usize,
        l: usize,
        rb: usize,
        after: isize,
        flip: bool,
    },
    /// Exchange routes[ra][ia..ia+la] with routes[rb][ib..ib+lb]; each string is reversed
    /// in its new place when its flip is set.
    Exchange {
        ra: usize,
        ia: usize,
        la: usize,
        flip_a: bool,
        rb: usize,
        ib: usize,
        lb: usize,
        flip_b: bool,
    },
    /// Cut route ra after position i and rb after j (−1: before the first city); straight:
    /// (head a + tail b, head b + tail a); crossed: (head a + reversed head b, reversed
    /// tail a + tail b).
    Tails {
        ra: usize,
        i: isize,
        rb: usize,
        j: isize,
        crossed: bool,
    },
}

/// Runs the local search from `start` (every city when `None`) until no move improves.
/// Returns the number of moves taken.
pub(crate) fn descend(t: &mut Tours, nb: &Neighbours, start: Option<&[usize]>) -> usize {
    let n = t.inst.num_nodes();
    let mut queued = vec![false; n];
    let mut work: VecDeque<usize> = VecDeque::new();
    let push = |c: usize, work: &mut VecDeque<usize>, queued: &mut Vec<bool>| {
        if c != 0 && !queued[c] {
            queued[c] = true;
            work.push_back(c);
        }
    };
    match start {
        Some(cities) => cities.iter().for_each(|&c| push(c, &mut work, &mut queued)),
        None => (1..n).for_each(|c| push(c, &mut work, &mut queued)),
    }
    let mut moves = 0;
    let mut touched = Vec::with_capacity(16);
    while let Some(a) = work.pop_front() {
        queued[a] = false;
        if let Some(mv) = find_move(t, nb, a) {
            touched.clear();
            apply(t, mv, &mut touched);
            moves += 1;
            push(a, &mut work, &mut queued);
            for &c in &touched {
                push(c, &mut work, &mut queued);
            }
        }
    }
    moves
}

/// The first improving move anchored at city `a`.
fn find_move(t: &Tours, nb: &Neighbours, a: usize) -> Option<Move> {
    let cur = t.cost();
    for &b in nb.of(a) {
        let found = if t.route_of[a] == t.route_of[b] {
            two_opt(t, a, b, cur)
        } else {
            tails(t, a, b, cur).or_else(|| exchange(t, a, b, cur))
        };
        if let Some(mv) = found.or_else(|| relocate(t, a, b, cur)) {
            return Some(mv);
        }
    }
    None
}

/// 2-opt moves that make a and b (same route) adjacent.
fn two_opt(t: &Tours, a: usize, b: usize, cur: Cost) -> Option<Move> {
    let r = t.route_of[a];
    let (lo, hi) = {
        let (pa, pb) = (t.pos_of[a] as isize, t.pos_of[b] as isize);
        (pa.min(pb), pa.max(pb))
    };
    let (x, y) = (t.at(r, lo), t.at(r, hi));
    // Reverse [lo+1, hi]: edges (x, x+) and (y, y+) become (x, y) and (x+, y+).
    if hi > lo + 1 {
        let (xn, yn) = (t.at(r, lo + 1), t.at(r, hi + 1));
        let delta = t.d(x, y) + t.d(xn, yn) - t.d(x, xn) - t.d(y, yn);
        if accept_one(t, r, delta, cur) {
            return Some(Move::Reverse {
                r,
                i: (lo + 1) as usize,
                j: hi as usize,
            });
        }
    }
    // Reverse [lo, hi-1]: edges (x-, x) and (y-, y) become (x-, y-) and (x, y).
    if hi - 1 > lo {
        let (xp, yp) = (t.at(r, lo - 1), t.at(r, hi - 1));
        let delta = t.d(xp, yp) + t.d(x, y) - t.d(xp, x) - t.d(yp, y);
        if accept_one(t, r, delta, cur) {
            return Some(Move::Reverse {
                r,
                i: lo as usize,
                j: (hi - 1) as usize,
            });
        }
    }
    None
}

#[inline]
fn accept_one(t: &Tours, r: usize, delta: f64, cur: Cost) -> bool {
    delta < 0.0 && {
        let l = t.len[r] + delta;
        t.cost_with(r, l, r, l).better_than(cur, t.objective)
    }
}

/// The strings of 1..=MAX_STRING cities of a's route with a at one end: (first, last
/// position, whether a is the first).
fn strings_at(t: &Tours, a: usize) -> impl Iterator<Item = (usize, usize, bool)> {
    let pa = t.pos_of[a];
    let n = t.routes[t.route_of[a]].len();
    (1..=MAX_STRING).flat_map(move |l| {
        let fwd = (pa + l <= n).then_some((pa, pa + l - 1, true));
        let bwd = (l > 1 && pa + 1 >= l).then(|| (pa + 1 - l, pa, false));
        fwd.into_iter().chain(bwd)
    })
}

/// Or-opt and relocate: move a string ending at a next to b.
fn relocate(t: &Tours, a: usize, b: usize, cur: Cost) -> Option<Move> {
    let (ra, rb) = (t.route_of[a], t.route_of[b]);
    let pb = t.pos_of[b] as isize;
    for (i, j, a_first) in strings_at(t, a) {
        let l = j - i + 1;
        if ra != rb && (!t.size_ok(t.routes[ra].len() - l) || !t.size_ok(t.routes[rb].len() + l)) {
            continue;
        }
        if ra == rb && (i as isize..=j as isize).contains(&pb) {
            continue;
        }
        let o = if a_first {
            t.routes[ra][j]
        } else {
            t.routes[ra][i]
        };
        let (p, q) = (t.at(ra, i as isize - 1), t.at(ra, j as isize + 1));
        // What leaving the string saves on its edges, and its own length.
        let removal = t.d(p, t.routes[ra][i]) + t.d(t.routes[ra][j], q) - t.d(p, q);
        let inner = t.cum[ra][j] - t.cum[ra][i];
        for before in [true, false] {
            let after = if before { pb - 1 } else { pb };
            if ra == rb && (after == i as isize - 1 || after == j as isize) {
                continue; // the insertion edge touches the string
            }
            let (u, v) = (t.at(rb, after), t.at(rb, after + 1));
            // before b: u, o..a, b; after b: b, a..o, v.
            let ins = if before {
                t.d(u, o) + t.d(a, v) - t.d(u, v)
            } else {
                t.d(u, a) + t.d(o, v) - t.d(u, v)
            };
            let new = if ra == rb {
                let l2 = t.len[ra] - removal + ins;
                t.cost_with(ra, l2, ra, l2)
            } else {
                t.cost_with(ra, t.len[ra] - removal - inner, rb, t.len[rb] + ins + inner)
            };
            if new.better_than(cur, t.objective) {
                return Some(Move::Relocate {
                    ra,
                    i,
                    l,
                    rb,
                    after,
                    flip: before == a_first,
                });
            }
        }
    }
    None
}

/// Swap and cross-exchange: a string ending at a goes next to b (a beside b), the string
/// it displaces there takes its place in a's route.
fn exchange(t: &Tours, a: usize, b: usize, cur: Cost) -> Option<Move> {
    let (ra, rb) = (t.route_of[a], t.route_of[b]);
    let (na, nb) = (t.routes[ra].len(), t.routes[rb].len());
    let pb = t.pos_of[b] as isize;
    for (i, j, a_first) in strings_at(t, a) {
        let l1 = j - i + 1;
        let o = if a_first {
            t.routes[ra][j]
        } else {
            t.routes[ra][i]
        };
        let (p, q) = (t.at(ra, i as isize - 1), t.at(ra, j as isize + 1));
        let out_a = t.d(p, t.routes[ra][i]) + t.d(t.routes[ra][j], q);
        let inner_a = t.cum[ra][j] - t.cum[ra][i];
        for l2 in 1..=MAX_STRING {
            if l2 > nb || !t.size_ok(na - l1 + l2) || !t.size_ok(nb - l2 + l1) {
                continue;
            }
            for after_b in [true, false] {
                // The displaced string [i2, j2] of rb, and w beyond it.
                let (i2, j2) = if after_b {
                    (pb + 1, pb + l2 as isize)
                } else {
                    (pb - l2 as isize, pb - 1)
                };
                if i2 < 0 || j2 >= nb as isize {
                    continue;
                }
                let (s2f, s2l) = (t.routes[rb][i2 as usize], t.routes[rb][j2 as usize]);
                let inner_b = t.cum[rb][j2 as usize] - t.cum[rb][i2 as usize];
                let delta_b = if after_b {
                    let w = t.at(rb, j2 + 1);
                    t.d(b, a) + t.d(o, w) - t.d(b, s2f) - t.d(s2l, w)
                } else {
                    let w = t.at(rb, i2 - 1);
                    t.d(w, o) + t.d(a, b) - t.d(w, s2f) - t.d(s2l, b)
                };
                let keep = t.d(p, s2f) + t.d(s2l, q);
                let turn = t.d(p, s2l) + t.d(s2f, q);
                let delta_a = keep.min(turn) - out_a + inner_b - inner_a;
                let new = t.cost_with(
                    ra,
                    t.len[ra] + delta_a,
                    rb,
                    t.len[rb] + delta_b + inner_a - inner_b,
                );
                if new.better_than(cur, t.objective) {
                    return Some(Move::Exchange {
                        ra,
                        ia: i,
                        la: l1,
                        // after b: a..o (a first keeps order); before b: o..a.
                        flip_a: after_b != a_first,
                        rb,
                        ib: i2 as usize,
                        lb: l2,
                        flip_b: turn < keep,
                    });
                }
            }
        }
    }
    None
}

/// 2-opt* moves that make a and b (different routes) adjacent.
fn tails(t: &Tours, a: usize, b: usize, cur: Cost) -> Option<Move> {
    let (ra, rb) = (t.route_of[a], t.route_of[b]);
    let (na, nb) = (t.routes[ra].len() as isize, t.routes[rb].len() as isize);
    let (pa, pb) = (t.pos_of[a] as isize, t.pos_of[b] as isize);
    // (i, j, crossed): cut ra after i, rb after j.
    let cuts = [
        (pa, pb - 1, false),
        (pa - 1, pb, false),
        (pa, pb, true),
        (pa - 1, pb - 1, true),
    ];
    for (i, j, crossed) in cuts {
        let (sa, sb) = if crossed {
            ((i + 1) + (j + 1), (na - i - 1) + (nb - j - 1))
        } else {
            ((i + 1) + (nb - j - 1), (j + 1) + (na - i - 1))
        };
        if !t.size_ok(sa as usize) || !t.size_ok(sb as usize) {
            continue;
        }
        let (x, xn) = (t.at(ra, i), t.at(ra, i + 1));
        let (y, yn) = (t.at(rb, j), t.at(rb, j + 1));
        let (la, lb) = if crossed {
            (
                t.head(ra, i) + t.d(x, y) + t.head(rb, j),
                t.tail(ra, i) + t.d(xn, yn) + t.tail(rb, j),
            )
        } else {
            (
                t.head(ra, i) + t.d(x, yn) + t.tail(rb, j),
                t.head(rb, j) + t.d(y, xn) + t.tail(ra, i),
            )
        };
        if t.cost_with(ra, la, rb, lb).better_than(cur, t.objective) {
            return Some(Move::Tails {
                ra,
                i,
                rb,
                j,
                crossed,
            });
        }
    }
    None
}

/// Applies a move and lists the cities whose neighbours changed.
fn apply(t: &mut Tours, mv: Move, touched: &mut Vec<usize>) {
    let mut mark = |t: &Tours, r: usize, i: isize| touched.push(t.at(r, i));
    match mv {
        Move::Reverse { r, i, j } => {
            for p in [i as isize - 1, i as isize, j as isize, j as isize + 1] {
                mark(t, r, p);
            }
            t.routes[r][i..=j].reverse();
            t.refresh(r);
        }
        Move::Relocate {
            ra,
            i,
            l,
            rb,
            after,
            flip,
        } => {
            for (r, p) in [
                (ra, i as isize - 1),
                (ra, i as isize),
                (ra, (i + l) as isize - 1),
                (ra, (i + l) as isize),
                (rb, after),
                (rb, after + 1),
            ] {
                mark(t, r, p);
            }
            let mut s: Vec<usize> = t.routes[ra].drain(i..i + l).collect();
            if flip {
                s.reverse();
            }
            let at = if ra == rb && after >= i as isize {
                after - l as isize + 1
            } else {
                after + 1
            } as usize;
            t.routes[rb].splice(at..at, s);
            t.refresh2(ra, rb);
        }
        Move::Exchange {
            ra,
            ia,
            la,
            flip_a,
            rb,
            ib,
            lb,
            flip_b,
        } => {
            for (r, p, l) in [(ra, ia, la), (rb, ib, lb)] {
                for q in [
                    p as isize - 1,
                    p as isize,
                    (p + l) as isize - 1,
                    (p + l) as isize,
                ] {
                    mark(t, r, q);
                }
            }
            let mut sa: Vec<usize> = t.routes[ra][ia..ia + la].to_vec();
            let mut sb: Vec<usize> = t.routes[rb][ib..ib + lb].to_vec();
            if flip_a {
                sa.reverse();
            }
            if flip_b {
                sb.reverse();
            }
            t.routes[ra].splice(ia..ia + la, sb);
            t.routes[rb].splice(ib..ib + lb, sa);
            t.refresh2(ra, rb);
        }
        Move::Tails {
            ra,
            i,
            rb,
            j,
            crossed,
        } => {
            for (r, p) in [(ra, i), (ra, i + 1), (rb, j), (rb, j + 1)] {
                mark(t, r, p);
            }
            let ta: Vec<usize> = t.routes[ra].split_off((i + 1) as usize);
            let tb: Vec<usize> = t.routes[rb].split_off((j + 1) as usize);
            if crossed {
                let mut hb = std::mem::take(&mut t.routes[rb]);
                hb.reverse();
                t.routes[ra].extend(hb);
                let mut new_b: Vec<usize> = ta.into_iter().rev().collect();
                new_b.extend(tb);
                t.routes[rb] = new_b;
            } else {
                t.routes[ra].extend(tb);
                t.routes[rb].extend(ta);
            }
            t.refresh2(ra, rb);
        }
    }
}
